/* EXT_texture_compression_s3tc (with S3_s3tc's names): hand-built blocks whose decoding is
 * known from the spec's formulas (bit-replicated 5:6:5 endpoints, DXT1's 3-color mode when
 * color0 <= color1, DXT3's 4-bit alpha, DXT5's 8- and 6-value alpha), read back with
 * glGetTexImage. The spec's interpolated values are exact fractions ((2*c0 + c1) / 3 ...)
 * whose rounding it leaves open; the expected values here round as Mesa 22.3 llvmpipe does
 * (L(a, b, w) = a + floor((b - a) * w / 256) with w = floor(255 * fraction), the midpoint
 * (a + b + 1) / 2), each within 1 of the exact fraction (checked here too); glGetCompressedTexImage returning the blocks; the
 * queries; the errors Mesa 22.3 gives; proxies; display lists; pixel buffer objects; and
 * glTexImage2D of uncompressed data into S3TC formats (compressed on upload). */
#define GL_GLEXT_PROTOTYPES
#include "check.h"
#include <GL/glext.h>

/* One DXT1 color block: color0, color1 (5:6:5 words), texel t's 2-bit index idx[t]. */
static void color_block(unsigned char *b, unsigned c0, unsigned c1, const int idx[16]) {
    unsigned bits = 0;
    for (int t = 0; t < 16; t++) bits |= (unsigned)idx[t] << (2 * t);
    b[0] = c0 & 255, b[1] = c0 >> 8, b[2] = c1 & 255, b[3] = c1 >> 8;
    for (int k = 0; k < 4; k++) b[4 + k] = (bits >> (8 * k)) & 255;
}

static const int IDX[16] = {0, 1, 2, 3, 0, 1, 2, 3, 3, 2, 1, 0, 0, 0, 3, 3};

/* Texel t of a 4x4 readback (RGBA bytes). */
static int px_is(const unsigned char *p, int t, int r, int g, int b, int a) {
    p += 4 * t;
    return p[0] == r && p[1] == g && p[2] == b && p[3] == a;
}

static void check_px(const char *name, const unsigned char *p, int t, int r, int g, int b, int a) {
    const unsigned char *q = p + 4 * t;
    check(px_is(p, t, r, g, b, a), name, "expected (%d,%d,%d,%d), got (%d,%d,%d,%d)", r, g, b, a, q[0], q[1], q[2],
          q[3]);
}

static GLint level_param(GLenum target, int level, GLenum pname) {
    GLint v = -1;
    glGetTexLevelParameteriv(target, level, pname, &v);
    return v;
}

int main(void) {
    static unsigned char buf[32 * 32 * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, 32, 32)) return 2;
    const char *ext = (const char *)glGetString(GL_EXTENSIONS);
    check_true("GL_EXT_texture_compression_s3tc listed", strstr(ext, "GL_EXT_texture_compression_s3tc ") != NULL,
               "listed");
    check_true("GL_S3_s3tc listed", strstr(ext, "GL_S3_s3tc ") != NULL, "listed");
    check_true("GL_EXT_texture_compression_dxt1 listed", strstr(ext, "GL_EXT_texture_compression_dxt1 ") != NULL,
               "listed");

    /* GL_COMPRESSED_TEXTURE_FORMATS: Mesa lists RGB_DXT1, DXT3, DXT5 (not RGBA_DXT1). */
    GLint n = 0, fmts[64];
    glGetIntegerv(GL_NUM_COMPRESSED_TEXTURE_FORMATS, &n);
    check_true("NUM_COMPRESSED_TEXTURE_FORMATS >= 3", n >= 3 && n < 64, "at least the three S3TC formats");
    memset(fmts, 0, sizeof fmts);
    glGetIntegerv(GL_COMPRESSED_TEXTURE_FORMATS, fmts);
    int seen = 0, rgba1 = 0;
    for (int i = 0; i < n && i < 64; i++) {
        seen |= (fmts[i] == GL_COMPRESSED_RGB_S3TC_DXT1_EXT) | (fmts[i] == GL_COMPRESSED_RGBA_S3TC_DXT3_EXT) << 1 |
                (fmts[i] == GL_COMPRESSED_RGBA_S3TC_DXT5_EXT) << 2;
        rgba1 |= fmts[i] == GL_COMPRESSED_RGBA_S3TC_DXT1_EXT;
    }
    check_int("COMPRESSED_TEXTURE_FORMATS has RGB_DXT1, DXT3, DXT5", 7, seen);
    check_int("COMPRESSED_TEXTURE_FORMATS leaves out RGBA_DXT1", 0, rgba1);
    check_error("no error after the queries", GL_NO_ERROR);

    unsigned char out[16 * 4], blk[64], back[64];
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);

    /* DXT1, 4-color mode: color0 = 0xF800 (255,0,0) > color1 = 0x07E0 (0,255,0):
     * c2 = L(255, 0, 85) = 170 red, L(0, 255, 85) = 84 green (exact: 170, 85);
     * c3 = L(255, 0, 170) = 85 red, L(0, 255, 170) = 169 green (exact: 85, 170). */
    color_block(blk, 0xF800, 0x07E0, IDX);
    glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 4, 4, 0, 8, blk);
    check_error("CompressedTexImage2D RGB_DXT1 4x4", GL_NO_ERROR);
    check_hex("INTERNAL_FORMAT RGB_DXT1", GL_COMPRESSED_RGB_S3TC_DXT1_EXT,
              level_param(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT));
    check_int("TEXTURE_COMPRESSED", 1, level_param(GL_TEXTURE_2D, 0, GL_TEXTURE_COMPRESSED));
    check_int("COMPRESSED_IMAGE_SIZE 8", 8, level_param(GL_TEXTURE_2D, 0, GL_TEXTURE_COMPRESSED_IMAGE_SIZE));
    check_int("RED_SIZE 4 (as Mesa)", 4, level_param(GL_TEXTURE_2D, 0, GL_TEXTURE_RED_SIZE));
    check_int("ALPHA_SIZE 0 for RGB_DXT1", 0, level_param(GL_TEXTURE_2D, 0, GL_TEXTURE_ALPHA_SIZE));
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
    check_px("dxt1 4-color index 0 = color0", out, 0, 255, 0, 0, 255);
    check_px("dxt1 4-color index 1 = color1", out, 1, 0, 255, 0, 255);
    check_px("dxt1 4-color index 2 = (2c0+c1)/3", out, 2, 170, 84, 0, 255);
    check_px("dxt1 4-color index 3 = (c0+2c1)/3", out, 3, 85, 169, 0, 255);
    check_true("index 2 within 1 of the exact third", abs(out[9] - 85) <= 1 && abs(out[8] - 170) <= 1, "85 +- 1");
    check_px("dxt1 texel (2, 2) index 1", out, 10, 0, 255, 0, 255);
    memset(back, 0xEE, sizeof back);
    glGetCompressedTexImage(GL_TEXTURE_2D, 0, back);
    check_error("GetCompressedTexImage", GL_NO_ERROR);
    check_true("GetCompressedTexImage returns the block", memcmp(back, blk, 8) == 0 && back[8] == 0xEE,
               "the 8 bytes given, nothing past them");

    /* DXT1, 3-color mode: color0 = 0x001F (0,0,255) <= color1 = 0xFFE0 (255,255,0):
     * c2 = ((0+255+1)/2, ...) = 128 (exact 127.5); c3 black, transparent in RGBA_DXT1. */
    color_block(blk, 0x001F, 0xFFE0, IDX);
    glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 4, 4, 0, 8, blk);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
    check_px("dxt1 3-color index 2 = (c0+c1)/2", out, 2, 128, 128, 128, 255);
    check_px("RGB_DXT1 3-color index 3 = opaque black", out, 3, 0, 0, 0, 255);
    glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGBA_S3TC_DXT1_EXT, 4, 4, 0, 8, blk);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
    check_px("RGBA_DXT1 3-color index 3 = transparent black", out, 3, 0, 0, 0, 0);
    check_px("RGBA_DXT1 index 0 opaque", out, 0, 0, 0, 255, 255);
    check_int("ALPHA_SIZE 4 for RGBA_DXT1 (as Mesa)", 4, level_param(GL_TEXTURE_2D, 0, GL_TEXTURE_ALPHA_SIZE));

    /* DXT3: alpha nibble t = t (a = 17 t); the color block in 4-color mode even though
     * color0 < color1 (c0 black, c1 white): index 2 = L(0, 255, 85) = 84, index 3 = 169. */
    for (int t = 0; t < 8; t++) blk[t] = (unsigned char)((2 * t) | (2 * t + 1) << 4);
    color_block(blk + 8, 0x0000, 0xFFFF, IDX);
    glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGBA_S3TC_DXT3_EXT, 4, 4, 0, 16, blk);
    check_error("CompressedTexImage2D DXT3", GL_NO_ERROR);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
    check_px("dxt3 texel 0: c0, alpha 0", out, 0, 0, 0, 0, 0);
    check_px("dxt3 texel 2: 4-color (2c0+c1)/3, alpha 34", out, 2, 84, 84, 84, 34);
    check_px("dxt3 texel 3: (c0+2c1)/3, alpha 51", out, 3, 169, 169, 169, 51);
    check_px("dxt3 texel 10: c1, alpha 170", out, 10, 255, 255, 255, 170);
    check_px("dxt3 texel 15: index 3, alpha 255", out, 15, 169, 169, 169, 255);

    /* DXT5: a0 = 200 > a1 = 100, codes t % 8: 200, 100, then L(200, 100, w) for
     * w = floor(255 j / 7) = 36, 72, 109, 145, 182, 218: 185, 171, 157, 143, 128, 114 (exact
     * sevenths 185.7 ... 114.3). Then a0 = 100 <= a1 = 200: 100, 200, w = 51, 102, 153, 204:
     * 119, 139, 159, 179 (exact 120, 140, 160, 180), 0, 255. */
    {
        unsigned long long bits = 0;
        for (int t = 0; t < 16; t++) bits |= (unsigned long long)(t % 8) << (3 * t);
        blk[0] = 200, blk[1] = 100;
        for (int k = 0; k < 6; k++) blk[2 + k] = (bits >> (8 * k)) & 255;
        int white[16] = {0};
        color_block(blk + 8, 0xFFFF, 0x0000, white);
        glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGBA_S3TC_DXT5_EXT, 4, 4, 0, 16, blk);
        glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
        static const int a8[8] = {200, 100, 185, 171, 157, 143, 128, 114};
        int ok = 1;
        for (int t = 0; t < 16; t++) ok &= px_is(out, t, 255, 255, 255, a8[t % 8]);
        check_true("dxt5 8-value alpha", ok, "200 100 185 171 157 143 128 114");
        blk[0] = 100, blk[1] = 200;
        glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGBA_S3TC_DXT5_EXT, 4, 4, 0, 16, blk);
        glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
        static const int a6[8] = {100, 200, 119, 139, 159, 179, 0, 255};
        ok = 1;
        for (int t = 0; t < 16; t++) ok &= px_is(out, t, 255, 255, 255, a6[t % 8]);
        check_true("dxt5 6-value alpha with 0 and 255", ok, "100 200 119 139 159 179 0 255");
    }

    /* Non-multiple-of-4 sizes: ceil(w/4) * ceil(h/4) blocks. */
    glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGBA_S3TC_DXT5_EXT, 5, 3, 0, 32, NULL);
    check_error("5x3 DXT5 takes 2 blocks (32 bytes)", GL_NO_ERROR);
    check_int("5x3 COMPRESSED_IMAGE_SIZE", 32, level_param(GL_TEXTURE_2D, 0, GL_TEXTURE_COMPRESSED_IMAGE_SIZE));
    glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 1, 1, 0, 8, blk);
    check_error("1x1 DXT1 is one block", GL_NO_ERROR);

    /* Errors (Mesa 22.3's, in its order). */
    glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 4, 4, 0, 7, blk);
    check_error("imageSize too small: INVALID_VALUE", GL_INVALID_VALUE);
    glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 4, 4, 0, -1, blk);
    check_error("negative imageSize: INVALID_VALUE", GL_INVALID_VALUE);
    glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 4, 4, 1, 8, blk);
    check_error("border 1: INVALID_OPERATION", GL_INVALID_OPERATION);
    glCompressedTexImage2D(GL_TEXTURE_2D, -1, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 4, 4, 1, 8, blk);
    check_error("level -1 before border: INVALID_VALUE", GL_INVALID_VALUE);
    glCompressedTexImage2D(GL_TEXTURE_2D, -1, 0x1234, 4, 4, 0, 8, blk);
    check_error("bad format before level: INVALID_ENUM", GL_INVALID_ENUM);
    glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, 16, blk);
    check_error("uncompressed format: INVALID_ENUM", GL_INVALID_ENUM);
    glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGBA, 4, 4, 0, 16, blk);
    check_error("generic compressed format: INVALID_ENUM", GL_INVALID_ENUM);
    glCompressedTexImage2D(GL_TEXTURE_3D, 0, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 4, 4, 0, 8, blk);
    check_error("2D command, 3D target: INVALID_ENUM", GL_INVALID_ENUM);
    glCompressedTexImage1D(GL_TEXTURE_1D, 0, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 4, 0, 8, blk);
    check_error("CompressedTexImage1D: INVALID_ENUM", GL_INVALID_ENUM);
    glCompressedTexImage3D(GL_TEXTURE_3D, 0, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 4, 4, 1, 0, 8, blk);
    check_error("CompressedTexImage3D of a 3D texture: INVALID_ENUM", GL_INVALID_ENUM);
    glCompressedTexImage2D(GL_TEXTURE_RECTANGLE_ARB, 0, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 4, 4, 0, 8, blk);
    check_error("rectangle target: INVALID_ENUM", GL_INVALID_ENUM);
    glCompressedTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 8, 4, 0, 16, blk);
    check_error("non-square cube face: INVALID_VALUE", GL_INVALID_VALUE);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
    check_error("TexImage1D with an S3TC format: INVALID_ENUM", GL_INVALID_ENUM);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGBA_S3TC_DXT5_EXT, 6, 6, 1, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    check_error("TexImage2D S3TC with a border: INVALID_OPERATION", GL_INVALID_OPERATION);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA_DXT5_S3TC, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    check_error("TexImage2D RGBA_DXT5_S3TC (Mesa does not take it): INVALID_VALUE", GL_INVALID_VALUE);

    /* Sub-images: 16x16 DXT1 image, blocks of 8 bytes. */
    static unsigned char big[128];
    for (int i = 0; i < 16; i++) color_block(big + 8 * i, 0xF800, 0x001F, IDX);
    glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 16, 16, 0, 128, big);
    int zero[16] = {0};
    color_block(blk, 0x07E0, 0x0000, zero); /* all green */
    glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 4, 8, 4, 4, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 8, blk);
    check_error("CompressedTexSubImage2D aligned", GL_NO_ERROR);
    {
        static unsigned char img[16 * 16 * 4];
        glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
        check_px("sub-image block (1, 2) green", img, 9 * 16 + 5, 0, 255, 0, 255);
        check_px("block (0, 2) untouched", img, 8 * 16 + 0, 255, 0, 0, 255);
        unsigned char all[128];
        glGetCompressedTexImage(GL_TEXTURE_2D, 0, all);
        check_true("compressed readback has the new block at index 9",
                   memcmp(all + 8 * 9, blk, 8) == 0 && memcmp(all, big, 8) == 0, "block 9 replaced");
    }
    glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 2, 0, 4, 4, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 8, blk);
    check_error("sub-image x offset 2: INVALID_OPERATION", GL_INVALID_OPERATION);
    glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 3, 4, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 8, blk);
    check_error("sub-image width 3 inside: INVALID_OPERATION", GL_INVALID_OPERATION);
    glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 12, 12, 4, 4, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 8, blk);
    check_error("sub-image at the corner", GL_NO_ERROR);
    glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 16, 0, 4, 4, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 8, blk);
    check_error("sub-image outside: INVALID_VALUE", GL_INVALID_VALUE);
    glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 2, 0, 4, 4, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 9, blk);
    check_error("size before alignment: INVALID_VALUE", GL_INVALID_VALUE);
    glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 4, 4, GL_COMPRESSED_RGBA_S3TC_DXT1_EXT, 8, blk);
    check_error("format other than the image's: INVALID_OPERATION", GL_INVALID_OPERATION);
    glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 4, 4, 0x1234, 8, blk);
    check_error("junk format: INVALID_OPERATION (Mesa)", GL_INVALID_OPERATION);
    glCompressedTexSubImage2D(GL_TEXTURE_2D, 3, 0, 0, 4, 4, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 8, blk);
    check_error("level without an image: INVALID_OPERATION", GL_INVALID_OPERATION);
    glCompressedTexSubImage1D(GL_TEXTURE_1D, 0, 0, 4, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 8, blk);
    check_error("CompressedTexSubImage1D: INVALID_ENUM", GL_INVALID_ENUM);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 4, 4, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, out);
    check_error("TexSubImage2D aligned into DXT1", GL_NO_ERROR);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 2, 4, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, out);
    check_error("TexSubImage2D misaligned: INVALID_OPERATION", GL_INVALID_OPERATION);
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 2, 4, 0, 0, 4, 4);
    check_error("CopyTexSubImage2D misaligned: INVALID_OPERATION", GL_INVALID_OPERATION);

    /* glGetCompressedTexImage errors. */
    glGetCompressedTexImage(GL_TEXTURE_2D, 5, back);
    check_error("GetCompressedTexImage of a missing level: INVALID_VALUE", GL_INVALID_VALUE);
    glGetCompressedTexImage(GL_PROXY_TEXTURE_2D, 0, back);
    check_error("GetCompressedTexImage of a proxy: INVALID_ENUM", GL_INVALID_ENUM);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
    glGetCompressedTexImage(GL_TEXTURE_2D, 0, back);
    check_error("GetCompressedTexImage of RGBA8: INVALID_OPERATION", GL_INVALID_OPERATION);
    check_int("RGBA8 not compressed", 0, level_param(GL_TEXTURE_2D, 0, GL_TEXTURE_COMPRESSED));
    level_param(GL_TEXTURE_2D, 0, GL_TEXTURE_COMPRESSED_IMAGE_SIZE);
    check_error("COMPRESSED_IMAGE_SIZE of RGBA8: INVALID_OPERATION", GL_INVALID_OPERATION);

    /* Uploads of uncompressed data: compressed on upload, the specific and S3_s3tc enums,
     * and the generic formats as Mesa maps them. A solid color 5:6:5 represents exactly
     * comes back exactly. */
    {
        static unsigned char solid[8 * 8 * 4];
        for (int i = 0; i < 64; i++) solid[4 * i] = 255, solid[4 * i + 1] = 0, solid[4 * i + 2] = 255, solid[4 * i + 3] = 255;
        static const struct {
            GLenum in, stored;
            int size;
        } up[] = {
            {GL_COMPRESSED_RGB_S3TC_DXT1_EXT, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 32},
            {GL_COMPRESSED_RGBA_S3TC_DXT1_EXT, GL_COMPRESSED_RGBA_S3TC_DXT1_EXT, 32},
            {GL_COMPRESSED_RGBA_S3TC_DXT3_EXT, GL_COMPRESSED_RGBA_S3TC_DXT3_EXT, 64},
            {GL_COMPRESSED_RGBA_S3TC_DXT5_EXT, GL_COMPRESSED_RGBA_S3TC_DXT5_EXT, 64},
            {GL_RGB_S3TC, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 32},
            {GL_RGB4_S3TC, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 32},
            {GL_RGBA_S3TC, GL_COMPRESSED_RGBA_S3TC_DXT3_EXT, 64},
            {GL_RGBA4_S3TC, GL_COMPRESSED_RGBA_S3TC_DXT3_EXT, 64},
            {GL_COMPRESSED_RGB, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 32},
            {GL_COMPRESSED_RGBA, GL_COMPRESSED_RGBA_S3TC_DXT5_EXT, 64},
        };
        for (unsigned k = 0; k < sizeof up / sizeof up[0]; k++) {
            glTexImage2D(GL_TEXTURE_2D, 0, up[k].in, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, solid);
            check_error(N("TexImage2D 0x%x", up[k].in), GL_NO_ERROR);
            check_hex(N("0x%x: INTERNAL_FORMAT", up[k].in), up[k].stored,
                      level_param(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT));
            check_int(N("0x%x: COMPRESSED_IMAGE_SIZE", up[k].in), up[k].size,
                      level_param(GL_TEXTURE_2D, 0, GL_TEXTURE_COMPRESSED_IMAGE_SIZE));
            static unsigned char img[8 * 8 * 4];
            glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
            check_true(N("0x%x: solid magenta decodes exactly", up[k].in), memcmp(img, solid, sizeof img) == 0,
                       "255,0,255,255 everywhere");
        }
        /* Generic formats elsewhere: 1D stays uncompressed; luminance/alpha ones have no
         * S3TC format (Mesa picks LATC for luminance, which it has and softgl has not, so
         * only the RGB ones are checked). */
        glTexImage1D(GL_TEXTURE_1D, 0, GL_COMPRESSED_RGB, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, solid);
        check_hex("1D COMPRESSED_RGB stays RGB", GL_RGB, level_param(GL_TEXTURE_1D, 0, GL_TEXTURE_INTERNAL_FORMAT));
        glTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_ALPHA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, solid);
        check_hex("COMPRESSED_ALPHA stays ALPHA", GL_ALPHA, level_param(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT));
    }

    /* Proxies. */
    glCompressedTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_COMPRESSED_RGBA_S3TC_DXT5_EXT, 8, 8, 0, 64, NULL);
    check_error("proxy CompressedTexImage2D", GL_NO_ERROR);
    check_hex("proxy INTERNAL_FORMAT", GL_COMPRESSED_RGBA_S3TC_DXT5_EXT,
              level_param(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT));
    check_int("proxy COMPRESSED", 1, level_param(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_COMPRESSED));
    check_int("proxy WIDTH", 8, level_param(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH));
    glCompressedTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_COMPRESSED_RGBA_S3TC_DXT5_EXT, 1 << 20, 4, 0,
                           (1 << 18) * 16, NULL);
    check_error("proxy too wide: no error", GL_NO_ERROR);
    check_int("proxy too wide: cleared", 0, level_param(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH));
    glCompressedTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_COMPRESSED_RGBA_S3TC_DXT5_EXT, 8, 8, 0, 63, NULL);
    check_error("proxy with a wrong imageSize: INVALID_VALUE", GL_INVALID_VALUE);
    glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_COMPRESSED_RGB, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    check_hex("proxy TexImage2D COMPRESSED_RGB reports DXT1", GL_COMPRESSED_RGB_S3TC_DXT1_EXT,
              level_param(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT));

    /* Display lists: compiled with a copy of the blocks; proxies execute at once (5.4). */
    {
        color_block(blk, 0xF800, 0xF800, zero);
        GLuint list = glGenLists(1);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
        glNewList(list, GL_COMPILE);
        glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 4, 4, 0, 8, blk);
        glCompressedTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_COMPRESSED_RGBA_S3TC_DXT1_EXT, 4, 4, 0, 8, NULL);
        glEndList();
        check_error("list compiled", GL_NO_ERROR);
        check_hex("compiling did not execute", GL_RGBA8, level_param(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT));
        check_hex("the proxy executed while compiling", GL_COMPRESSED_RGBA_S3TC_DXT1_EXT,
                  level_param(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT));
        memset(blk, 0, 8); /* the list has its own copy */
        glCallList(list);
        check_hex("list call uploads DXT1", GL_COMPRESSED_RGB_S3TC_DXT1_EXT,
                  level_param(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT));
        glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
        check_px("list's copy of the block: red", out, 5, 255, 0, 0, 255);
    }

    /* Pixel buffer objects: blocks from the unpack buffer, to the pack buffer. */
    {
        color_block(blk, 0x001F, 0x001F, zero);
        GLuint pb[2];
        glGenBuffers(2, pb);
        glBindBuffer(GL_PIXEL_UNPACK_BUFFER, pb[0]);
        unsigned char data[40] = {0};
        memcpy(data + 32, blk, 8);
        glBufferData(GL_PIXEL_UNPACK_BUFFER, 40, data, GL_STATIC_DRAW);
        glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 4, 4, 0, 8, (void *)32);
        check_error("CompressedTexImage2D from the unpack buffer", GL_NO_ERROR);
        glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 4, 4, 0, 8, (void *)36);
        check_error("unpack buffer range past its end: INVALID_OPERATION", GL_INVALID_OPERATION);
        glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
        glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, out);
        check_px("block from the buffer: blue", out, 0, 0, 0, 255, 255);
        glBindBuffer(GL_PIXEL_PACK_BUFFER, pb[1]);
        glBufferData(GL_PIXEL_PACK_BUFFER, 16, NULL, GL_STREAM_READ);
        glGetCompressedTexImage(GL_TEXTURE_2D, 0, (void *)8);
        check_error("GetCompressedTexImage into the pack buffer", GL_NO_ERROR);
        glGetCompressedTexImage(GL_TEXTURE_2D, 0, (void *)12);
        check_error("pack buffer range past its end: INVALID_OPERATION", GL_INVALID_OPERATION);
        unsigned char got[16];
        glGetBufferSubData(GL_PIXEL_PACK_BUFFER, 0, 16, got);
        check_true("pack buffer holds the block at offset 8", memcmp(got + 8, blk, 8) == 0, "the block");
        glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
        glDeleteBuffers(2, pb);
    }

    /* Automatic mipmaps of a compressed image are compressed. */
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
    glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGBA_S3TC_DXT1_EXT, 8, 8, 0, 32, NULL);
    check_hex("generated level 2 is RGBA_DXT1", GL_COMPRESSED_RGBA_S3TC_DXT1_EXT,
              level_param(GL_TEXTURE_2D, 2, GL_TEXTURE_INTERNAL_FORMAT));
    check_int("generated level 3 (1x1) is one block", 8,
              level_param(GL_TEXTURE_2D, 3, GL_TEXTURE_COMPRESSED_IMAGE_SIZE));
    check_error("no error at the end", GL_NO_ERROR);
    return api_done();
}
