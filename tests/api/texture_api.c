/* Texture API rules piglit found softgl breaking: the target checks of the sub-image and copy
 * commands (3.8.1, 3.8.2), CopyTexImage's internal formats, glGetTexImage's luminance (6.1.4)
 * GL_TEXTURE_INTERNAL_FORMAT of generic compressed formats (3.8.3) and COLOR_INDEX images of
 * type GL_BITMAP (3.6.4), and a cube map's level of detail (3.8.8). */
#define GL_GLEXT_PROTOTYPES
#include "check.h"

#define W 16
#define H 16

static void expect(const char *name, GLenum e) { check_error(name, e); }

/* Each sub-image and copy command takes only targets of its own dimension; proxies never
 * (3.8.1: TexSubImage/CopyTexSubImage "target must be" the real targets of that dimension). */
static void test_targets(void) {
    static float px[16 * 16 * 4];
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 16, 0, GL_RGBA, GL_FLOAT, px);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16, 16, 0, GL_RGBA, GL_FLOAT, px);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 4, 4, 4, 0, GL_RGBA, GL_FLOAT, px);
    expect("setup_images", GL_NO_ERROR);

    glTexSubImage1D(GL_TEXTURE_2D, 0, 0, 4, GL_RGBA, GL_FLOAT, px);
    expect("TexSubImage1D_TEXTURE_2D", GL_INVALID_ENUM);
    glTexSubImage1D(GL_TEXTURE_3D, 0, 0, 4, GL_RGBA, GL_FLOAT, px);
    expect("TexSubImage1D_TEXTURE_3D", GL_INVALID_ENUM);
    glTexSubImage1D(GL_PROXY_TEXTURE_1D, 0, 0, 4, GL_RGBA, GL_FLOAT, px);
    expect("TexSubImage1D_PROXY_TEXTURE_1D", GL_INVALID_ENUM);
    glTexSubImage2D(GL_TEXTURE_1D, 0, 0, 0, 4, 1, GL_RGBA, GL_FLOAT, px);
    expect("TexSubImage2D_TEXTURE_1D", GL_INVALID_ENUM);
    glTexSubImage2D(GL_TEXTURE_3D, 0, 0, 0, 4, 4, GL_RGBA, GL_FLOAT, px);
    expect("TexSubImage2D_TEXTURE_3D", GL_INVALID_ENUM);
    glTexSubImage2D(GL_PROXY_TEXTURE_2D, 0, 0, 0, 4, 4, GL_RGBA, GL_FLOAT, px);
    expect("TexSubImage2D_PROXY_TEXTURE_2D", GL_INVALID_ENUM);
    glTexSubImage3D(GL_TEXTURE_2D, 0, 0, 0, 0, 4, 4, 1, GL_RGBA, GL_FLOAT, px);
    expect("TexSubImage3D_TEXTURE_2D", GL_INVALID_ENUM);
    glCopyTexSubImage1D(GL_TEXTURE_2D, 0, 0, 0, 0, 4);
    expect("CopyTexSubImage1D_TEXTURE_2D", GL_INVALID_ENUM);
    glCopyTexSubImage2D(GL_TEXTURE_1D, 0, 0, 0, 0, 0, 4, 1);
    expect("CopyTexSubImage2D_TEXTURE_1D", GL_INVALID_ENUM);
    glCopyTexSubImage2D(GL_TEXTURE_3D, 0, 0, 0, 0, 0, 4, 4);
    expect("CopyTexSubImage2D_TEXTURE_3D", GL_INVALID_ENUM);
    glCopyTexSubImage3D(GL_TEXTURE_2D, 0, 0, 0, 0, 0, 0, 4, 4);
    expect("CopyTexSubImage3D_TEXTURE_2D", GL_INVALID_ENUM);
    glCopyTexImage1D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 4, 0);
    expect("CopyTexImage1D_TEXTURE_2D", GL_INVALID_ENUM);
    glCopyTexImage2D(GL_TEXTURE_1D, 0, GL_RGBA, 0, 0, 4, 4, 0);
    expect("CopyTexImage2D_TEXTURE_1D", GL_INVALID_ENUM);
    glCopyTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 0, 0, 4, 4, 0);
    expect("CopyTexImage2D_PROXY_TEXTURE_2D", GL_INVALID_ENUM);

    /* The right targets still work, and the wrong ones changed nothing. */
    float one[4] = {1, 0.5f, 0.25f, 1};
    glTexSubImage1D(GL_TEXTURE_1D, 0, 3, 1, GL_RGBA, GL_FLOAT, one);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 3, 2, 1, 1, GL_RGBA, GL_FLOAT, one);
    expect("TexSubImage_right_targets", GL_NO_ERROR);
    unsigned char back[16 * 16 * 4];
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back);
    check_int("TexSubImage2D_texel", 255, back[(2 * 16 + 3) * 4]);
    check_int("TexSubImage2D_untouched_texel", 0, back[0]);
}

/* CopyTexImage takes TexImage's internal formats "except that internalformat may not be
 * specified as 1, 2, 3, or 4" (3.8.2); Mesa and later specs say GL_INVALID_ENUM. */
static void test_copy_internal_formats(void) {
    for (int f = 1; f <= 4; f++) {
        glCopyTexImage2D(GL_TEXTURE_2D, 0, f, 0, 0, 4, 4, 0);
        expect(N("CopyTexImage2D_internal_%d", f), GL_INVALID_ENUM);
        glCopyTexImage1D(GL_TEXTURE_1D, 0, f, 0, 0, 4, 0);
        expect(N("CopyTexImage1D_internal_%d", f), GL_INVALID_ENUM);
        glCopyTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, f, 0, 0, 4, 4, 0);
        expect(N("CopyTexImage2D_cube_internal_%d", f), GL_INVALID_ENUM);
    }
    glCopyTexImage2D(GL_TEXTURE_2D, 0, 0x1234, 0, 0, 4, 4, 0);
    expect("CopyTexImage2D_internal_0x1234", GL_INVALID_ENUM);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGB5, 0, 0, 4, 4, 0);
    expect("CopyTexImage2D_internal_RGB5", GL_NO_ERROR);
}

/* glGetTexImage of an RGBA texture as LUMINANCE gives R (the texture's components in the
 * slots of table 6.1, no R + G + B sum as glReadPixels does); a LUMINANCE texture as RGBA
 * gives (L, 0, 0, 1). */
static void test_get_luminance(void) {
    static const float rgba[4] = {0.5f, 0.25f, 0.125f, 1.0f};
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_FLOAT, rgba);
    float l[4] = {-1, -1, -1, -1};
    glGetTexImage(GL_TEXTURE_2D, 0, GL_LUMINANCE, GL_FLOAT, l);
    check_near("RGBA_as_LUMINANCE", 0.5, l[0], 1.0 / 255);
    check_near("RGBA_as_LUMINANCE_tail_untouched", -1, l[1], 0);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_LUMINANCE_ALPHA, GL_FLOAT, l);
    check_near("RGBA_as_LUMINANCE_ALPHA_L", 0.5, l[0], 1.0 / 255);
    check_near("RGBA_as_LUMINANCE_ALPHA_A", 1.0, l[1], 0);

    static const float lum[1] = {0.25f};
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 1, 1, 0, GL_LUMINANCE, GL_FLOAT, lum);
    float c[4];
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_FLOAT, c);
    check_near("LUMINANCE_as_RGBA_R", 0.25, c[0], 1.0 / 255);
    check_near("LUMINANCE_as_RGBA_G", 0, c[1], 0);
    check_near("LUMINANCE_as_RGBA_B", 0, c[2], 0);
    check_near("LUMINANCE_as_RGBA_A", 1, c[3], 0);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_LUMINANCE, GL_FLOAT, l);
    check_near("LUMINANCE_as_LUMINANCE", 0.25, l[0], 1.0 / 255);
    expect("get_luminance_no_error", GL_NO_ERROR);
}

/* With no specific compressed format (GL_NUM_COMPRESSED_TEXTURE_FORMATS 0), a generic
 * compressed internal format "is instead replaced by the corresponding base internal format"
 * (3.8.3); every other internal format reads back as given. */
static void test_internal_format_query(void) {
    static const GLenum generic[][2] = {
        {GL_COMPRESSED_ALPHA, GL_ALPHA},         {GL_COMPRESSED_LUMINANCE, GL_LUMINANCE},
        {GL_COMPRESSED_LUMINANCE_ALPHA, GL_LUMINANCE_ALPHA}, {GL_COMPRESSED_INTENSITY, GL_INTENSITY},
        {GL_COMPRESSED_RGB, GL_RGB},             {GL_COMPRESSED_RGBA, GL_RGBA},
    };
    static unsigned char px[4 * 4 * 4];
    GLint n = -1;
    glGetIntegerv(GL_NUM_COMPRESSED_TEXTURE_FORMATS, &n);
    for (unsigned i = 0; i < sizeof generic / sizeof generic[0]; i++) {
        GLint f = -1, compressed = -1;
        glTexImage2D(GL_TEXTURE_2D, 0, generic[i][0], 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
        glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_COMPRESSED, &compressed);
        glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT, &f);
        /* A GL with compressed formats (Mesa) may compress: then any specific format is fine. */
        if (n == 0 || !compressed)
            check_hex(N("internal_format_0x%x", generic[i][0]), generic[i][1], f);
        glTexImage2D(GL_PROXY_TEXTURE_2D, 0, generic[i][0], 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
        glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT, &f);
        if (n == 0)
            check_hex(N("proxy_internal_format_0x%x", generic[i][0]), generic[i][1], f);
    }
    static const GLenum asis[] = {1, 2, 3, 4, GL_RGB5, GL_RGBA8, GL_LUMINANCE12_ALPHA4, GL_INTENSITY16, GL_R3_G3_B2};
    for (unsigned i = 0; i < sizeof asis / sizeof asis[0]; i++) {
        GLint f = -1;
        glTexImage2D(GL_TEXTURE_2D, 0, asis[i], 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
        glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT, &f);
        check_hex(N("internal_format_as_given_0x%x", asis[i]), asis[i], f);
    }
    expect("internal_format_no_error", GL_NO_ERROR);
}

/* glTexImage/glTexSubImage with COLOR_INDEX + GL_BITMAP (3.6.4: one bit per index, rows of
 * ceil(width / 8) bytes padded to GL_UNPACK_ALIGNMENT, GL_UNPACK_LSB_FIRST choosing the bit
 * order), converted to RGBA through the PIXEL_MAP_I_TO_* maps (3.6.5). */
static void test_bitmap_index(void) {
    static const float r[2] = {0.25f, 1}, g[2] = {0.5f, 0}, b[2] = {0.75f, 0}, a[2] = {1, 0.5f};
    glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 2, r);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_G, 2, g);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_B, 2, b);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_A, 2, a);
    /* Rows 0xa6 and 0x0f: with alignment 1 row 1 is the next byte, with 4 the fifth. */
    static const unsigned char bits[8] = {0xa6, 0x0f, 0, 0, 0x81, 0, 0, 0};
    static const struct {
        int align, lsb;
        unsigned char row[2];
    } cases[] = {{1, 0, {0xa6, 0x0f}}, {4, 0, {0xa6, 0x81}}, {1, 1, {0x65, 0xf0}}};
    unsigned char out[8 * 2 * 4];
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    for (unsigned k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        glPixelStorei(GL_UNPACK_ALIGNMENT, cases[k].align);
        glPixelStorei(GL_UNPACK_LSB_FIRST, cases[k].lsb);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 2, 0, GL_COLOR_INDEX, GL_BITMAP, bits);
        expect(N("bitmap_align%d_lsb%d_no_error", cases[k].align, cases[k].lsb), GL_NO_ERROR);
        glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
        int bad = -1;
        for (int y = 0; y < 2 && bad < 0; y++)
            for (int x = 0; x < 8 && bad < 0; x++) {
                /* The bits in the order they are read: the high bit first (lsb: the low bit). */
                int bit = (cases[k].row[y] >> (7 - x)) & 1;
                static const unsigned char want[2][4] = {{64, 128, 191, 255}, {255, 0, 0, 128}};
                if (memcmp(out + (y * 8 + x) * 4, want[bit], 4) != 0)
                    bad = y * 8 + x;
            }
        check(bad < 0, N("bitmap_align%d_lsb%d_texels", cases[k].align, cases[k].lsb),
              "texel %d = (%d, %d, %d, %d)", bad, bad < 0 ? 0 : out[bad * 4], bad < 0 ? 0 : out[bad * 4 + 1],
              bad < 0 ? 0 : out[bad * 4 + 2], bad < 0 ? 0 : out[bad * 4 + 3]);
    }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_UNPACK_LSB_FIRST, 0);
    /* A sub-image: one bit set at x = 2 of row 1 (0x20), the rest index 0. */
    static const unsigned char one[1] = {0x20};
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 2, 0, GL_COLOR_INDEX, GL_BITMAP, bits);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 1, 8, 1, GL_COLOR_INDEX, GL_BITMAP, one);
    expect("bitmap_sub_image_no_error", GL_NO_ERROR);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
    check_int("bitmap_sub_image_set_bit", 255, out[(8 + 2) * 4]);
    check_int("bitmap_sub_image_clear_bit", 64, out[(8 + 3) * 4]);
    check_int("bitmap_sub_image_row0_kept", 255, out[0]);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 8, 0, GL_COLOR_INDEX, GL_BITMAP, bits);
    expect("bitmap_1d_no_error", GL_NO_ERROR);
    /* BITMAP goes only with COLOR_INDEX among the texture formats (3.6.4). */
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 2, 0, GL_RGBA, GL_BITMAP, bits);
    expect("bitmap_with_RGBA", GL_INVALID_ENUM);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 2, 0, GL_LUMINANCE, GL_BITMAP, bits);
    expect("bitmap_with_LUMINANCE", GL_INVALID_ENUM);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 8, 2, 0, GL_COLOR_INDEX, GL_BITMAP, bits);
    expect("bitmap_into_depth_texture", GL_INVALID_OPERATION);
    static const float ident[1] = {0};
    glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 1, ident);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_G, 1, ident);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_B, 1, ident);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_A, 1, ident);
}

/* A cube map's level of detail comes from the derivatives of the face coordinates (3.8.6,
 * 3.8.8): a quad showing a whole face of a 32x32 base level at n x n pixels has rho = 32/n,
 * so with GL_NEAREST_MIPMAP_NEAREST it shows level log2(32/n), each level a color of its own.
 * The quads sit at odd offsets so that 2x2 quads straddle their edges. */
static void test_cube_lod(void) {
    /* s and t of each face span [-1, 1] over the quad: directions per table 3.19. */
    static const float dirs[6][4][3] = {
        {{1, 1, 1}, {1, 1, -1}, {1, -1, -1}, {1, -1, 1}},     {{-1, 1, -1}, {-1, 1, 1}, {-1, -1, 1}, {-1, -1, -1}},
        {{-1, 1, -1}, {1, 1, -1}, {1, 1, 1}, {-1, 1, 1}},     {{-1, -1, 1}, {1, -1, 1}, {1, -1, -1}, {-1, -1, -1}},
        {{-1, 1, 1}, {1, 1, 1}, {1, -1, 1}, {-1, -1, 1}},     {{1, 1, -1}, {-1, 1, -1}, {-1, -1, -1}, {1, -1, -1}},
    };
    static unsigned char img[32 * 32 * 4];
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_CUBE_MAP, tex);
    for (int level = 0, n = 32; n >= 1; level++, n /= 2)
        for (int f = 0; f < 6; f++) {
            for (int i = 0; i < n * n; i++)
                img[4 * i] = (unsigned char)(40 * level), img[4 * i + 1] = (unsigned char)(40 * f),
                        img[4 * i + 2] = 255, img[4 * i + 3] = 255;
            glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, level, GL_RGBA, n, n, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
        }
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_CUBE_MAP);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    pixel_ortho(W, H);
    for (int f = 0; f < 6; f++)
        for (int level = 2, n = 8; n >= 2; level++, n /= 2) {
            glClear(GL_COLOR_BUFFER_BIT);
            float x = 1, y = 1;
            glBegin(GL_QUADS);
            glTexCoord3fv(dirs[f][0]), glVertex2f(x, y);
            glTexCoord3fv(dirs[f][1]), glVertex2f(x + n, y);
            glTexCoord3fv(dirs[f][2]), glVertex2f(x + n, y + n);
            glTexCoord3fv(dirs[f][3]), glVertex2f(x, y + n);
            glEnd();
            unsigned char px[4 * W * H];
            glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, px);
            int bad = -1;
            for (int j = 1; j < 1 + n && bad < 0; j++)
                for (int i = 1; i < 1 + n && bad < 0; i++) {
                    const unsigned char *p = px + 4 * (j * W + i);
                    if (p[0] != 40 * level || p[1] != 40 * f)
                        bad = j * W + i;
                }
            check(bad < 0, N("cube_face%d_%dx%d_shows_level_%d", f, n, n, level),
                  "pixel (%d,%d) of level %d, face %d", bad % W, bad / W, bad < 0 ? 0 : px[4 * bad] / 40,
                  bad < 0 ? 0 : px[4 * bad + 1] / 40);
        }
    glDisable(GL_TEXTURE_CUBE_MAP);
    glDeleteTextures(1, &tex);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

/* GL_STENCIL_INDEX is no texture format (3.8.1: "not allowed", no error named): Mesa gives
 * GL_INVALID_OPERATION, for color and depth internal formats and any pixel type, and nothing
 * is specified; an unknown type stays GL_INVALID_ENUM. */
static const unsigned char buf_zero[4 * 4 * 4];

static void test_stencil_index_format(void) {
    static const GLenum internal[] = {GL_RGBA8, GL_DEPTH_COMPONENT16, GL_LUMINANCE};
    static const GLenum types[] = {GL_UNSIGNED_BYTE, GL_INT, GL_FLOAT, GL_BITMAP};
    GLuint t;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    for (int i = 0; i < 3; i++)
        for (int k = 0; k < 4; k++) {
            glTexImage2D(GL_TEXTURE_2D, 0, internal[i], 4, 4, 0, GL_STENCIL_INDEX, types[k], NULL);
            check_error(N("glTexImage2D(0x%x, STENCIL_INDEX, 0x%x)", internal[i], types[k]), GL_INVALID_OPERATION);
        }
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 4, 4, 0, GL_STENCIL_INDEX, 0x1234, NULL);
    check_error("glTexImage2D(STENCIL_INDEX, bad type)", GL_INVALID_ENUM);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 4, 4, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, buf_zero);
    check_error("glTexSubImage2D(STENCIL_INDEX)", GL_INVALID_OPERATION);
    glDeleteTextures(1, &t);
}

int main(void) {
    static unsigned char buf[W * H * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!check(ctx && OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H), "setup", "a current context"))
        return api_done();
    glClearColor(0.2f, 0.4f, 0.6f, 0.8f);
    glClear(GL_COLOR_BUFFER_BIT);
    drain_errors();
    test_targets();
    test_copy_internal_formats();
    test_get_luminance();
    test_internal_format_query();
    test_bitmap_index();
    test_cube_lod();
    test_stencil_index_format();
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(ctx);
    return api_done();
}
