/* EXT_texture_filter_anisotropic / ARB_texture_filter_anisotropic: GL_TEXTURE_MAX_ANISOTROPY_EXT
 * (initial 1, GL_INVALID_VALUE below 1 and the value kept, clamped to the maximum above it and
 * for NaN, as Mesa 22.3 measured), its f/i/fv/iv forms (the integer query rounds), every
 * texture target, texture objects, glPushAttrib(GL_TEXTURE_BIT), display lists (the error at
 * execution), GL_MAX_TEXTURE_MAX_ANISOTROPY_EXT = 16, and what anisotropy draws:
 * - a face-on quad (equal axes: one probe) draws the same image, bit for bit, at every max
 *   anisotropy;
 * - a texture of alternating black and white rows squeezed 8:1 across the rows' direction
 *   (∂u/∂x = 8 texels, ∂v/∂y = 1): isotropic filtering picks level 3 (λ = 3), where the
 *   rows are averaged to gray; with max anisotropy 8 the 8 probes along x filter level 0
 *   (λ' = log2(8 / 8) = 0), on which every probe sits on its row's texel centre, so the rows
 *   stay black and white; with 4, level 1 (λ' = 1), gray again. The mipmap levels are built
 *   here with exact box averages. */
#define GL_GLEXT_PROTOTYPES
#include "check.h"
#include <GL/glext.h>

#define W 32
#define H 32
static unsigned char buf[W * H * 4];

static GLfloat getf(GLenum pname) {
    GLfloat f = -1;
    glGetTexParameterfv(GL_TEXTURE_2D, pname, &f);
    return f;
}

static GLint geti(GLenum pname) {
    GLint i = -1;
    glGetTexParameteriv(GL_TEXTURE_2D, pname, &i);
    return i;
}

/* 256 x 32 luminance texture, rows alternating 0 / 255, with box-filtered mipmaps. */
static void rows_texture(void) {
    static unsigned char lv[256 * 32], nx[256 * 32];
    int w = 256, h = 32;
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++)
            lv[y * w + x] = (y & 1) ? 255 : 0;
    for (int level = 0;; level++) {
        glTexImage2D(GL_TEXTURE_2D, level, GL_LUMINANCE8, w, h, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, lv);
        if (w == 1 && h == 1)
            break;
        int nw = w > 1 ? w / 2 : 1, nh = h > 1 ? h / 2 : 1;
        for (int y = 0; y < nh; y++)
            for (int x = 0; x < nw; x++) {
                int x1 = w > 1 ? 2 * x + 1 : 2 * x, y1 = h > 1 ? 2 * y + 1 : 2 * y;
                int s = lv[2 * y * w + 2 * x] + lv[2 * y * w + x1] + lv[y1 * w + 2 * x] + lv[y1 * w + x1];
                nx[y * nw + x] = (unsigned char)((s + 2) / 4);
            }
        memcpy(lv, nx, (size_t)nw * nh);
        w = nw;
        h = nh;
    }
}

static void draw(float aniso) {
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY_EXT, aniso);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0);
    glVertex2f(0, 0);
    glTexCoord2f(1, 0);
    glVertex2f(W, 0);
    glTexCoord2f(1, 1);
    glVertex2f(W, H);
    glTexCoord2f(0, 1);
    glVertex2f(0, H);
    glEnd();
    glFinish();
}

/* Largest |pixel red - expected| over the window, expected black / white by row parity
 * (`rows`) or `gray` everywhere. */
static int max_dev(int rows, int gray) {
    int m = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            int want = rows ? ((y & 1) ? 255 : 0) : gray;
            int d = abs(buf[(y * W + x) * 4] - want);
            m = d > m ? d : m;
        }
    return m;
}

int main(void) {
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    if (!check(ctx && OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H), "setup", "a current context"))
        return api_done();
    const char *ext = (const char *)glGetString(GL_EXTENSIONS);
    check(ext && strstr(ext, "GL_EXT_texture_filter_anisotropic "), "listed_ext", "the EXT name in GL_EXTENSIONS");
    check(ext && strstr(ext, "GL_ARB_texture_filter_anisotropic "), "listed_arb", "the ARB name in GL_EXTENSIONS");

    GLint mi = -1;
    GLfloat mf = -1;
    GLdouble md = -1;
    GLboolean mb = 9;
    glGetIntegerv(GL_MAX_TEXTURE_MAX_ANISOTROPY_EXT, &mi);
    glGetFloatv(GL_MAX_TEXTURE_MAX_ANISOTROPY_EXT, &mf);
    glGetDoublev(GL_MAX_TEXTURE_MAX_ANISOTROPY, &md);
    glGetBooleanv(GL_MAX_TEXTURE_MAX_ANISOTROPY_EXT, &mb);
    check_int("max_i", 16, mi);
    check_near("max_f", 16, mf, 0);
    check_near("max_d_arb_name", 16, md, 0);
    check_int("max_b", GL_TRUE, mb);
    check_error("max_no_error", GL_NO_ERROR);

    check_near("initial", 1, getf(GL_TEXTURE_MAX_ANISOTROPY_EXT), 0);
    check_error("initial_no_error", GL_NO_ERROR);

    static const float bad[] = {0.5f, 0.0f, -1.0f, 0.999f};
    for (int k = 0; k < 4; k++) {
        glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY_EXT, bad[k]);
        check_error(N("set_%g_invalid_value", bad[k]), GL_INVALID_VALUE);
        check_near(N("set_%g_kept", bad[k]), 1, getf(GL_TEXTURE_MAX_ANISOTROPY_EXT), 0);
    }
    static const float good[] = {1.0f, 2.5f, 16.0f, 17.0f, 1000.0f, INFINITY, NAN};
    static const float got[] = {1.0f, 2.5f, 16.0f, 16.0f, 16.0f, 16.0f, 16.0f};
    for (int k = 0; k < 7; k++) {
        glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY_EXT, good[k]);
        check_error(N("set_%g_no_error", good[k]), GL_NO_ERROR);
        check_near(N("set_%g_reads", good[k]), got[k], getf(GL_TEXTURE_MAX_ANISOTROPY_EXT), 0);
    }
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY_EXT, 2.5f);
    check_int("get_i_rounds_2.5", 3, geti(GL_TEXTURE_MAX_ANISOTROPY_EXT));
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY_EXT, 2.4f);
    check_int("get_i_rounds_2.4", 2, geti(GL_TEXTURE_MAX_ANISOTROPY_EXT));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY_EXT, 0);
    check_error("seti_0_invalid_value", GL_INVALID_VALUE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY_EXT, 4);
    check_error("seti_4", GL_NO_ERROR);
    check_near("seti_4_reads", 4, getf(GL_TEXTURE_MAX_ANISOTROPY_EXT), 0);
    GLint iv[1] = {8};
    glTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY, iv);
    check_error("setiv_8_arb_name", GL_NO_ERROR);
    check_int("setiv_8_reads", 8, geti(GL_TEXTURE_MAX_ANISOTROPY_EXT));
    GLfloat fv[1] = {3};
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY_EXT, fv);
    check_error("setfv_3", GL_NO_ERROR);
    check_near("setfv_3_reads", 3, getf(GL_TEXTURE_MAX_ANISOTROPY_EXT), 0);
    fv[0] = 0.25f;
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY_EXT, fv);
    check_error("setfv_0.25_invalid_value", GL_INVALID_VALUE);

    static const GLenum targets[] = {GL_TEXTURE_1D, GL_TEXTURE_3D, GL_TEXTURE_CUBE_MAP, GL_TEXTURE_RECTANGLE_ARB};
    for (int k = 0; k < 4; k++) {
        glTexParameterf(targets[k], GL_TEXTURE_MAX_ANISOTROPY_EXT, 4.0f + k);
        check_error(N("target_0x%x", targets[k]), GL_NO_ERROR);
        GLfloat f = -1;
        glGetTexParameterfv(targets[k], GL_TEXTURE_MAX_ANISOTROPY_EXT, &f);
        check_near(N("target_0x%x_reads", targets[k]), 4.0 + k, f, 0);
    }
    check_near("other_targets_leave_2d", 3, getf(GL_TEXTURE_MAX_ANISOTROPY_EXT), 0);

    /* Errors: not a level parameter, not a glGet state, not inside glBegin/glEnd. */
    GLfloat lf = -1;
    glGetTexLevelParameterfv(GL_TEXTURE_2D, 0, GL_TEXTURE_MAX_ANISOTROPY_EXT, &lf);
    check_error("level_parameter_invalid_enum", GL_INVALID_ENUM);
    GLint gi = -1;
    glGetIntegerv(GL_TEXTURE_MAX_ANISOTROPY_EXT, &gi);
    check_error("get_integer_invalid_enum", GL_INVALID_ENUM);
    glBegin(GL_POINTS);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY_EXT, 2.0f);
    glEnd();
    check_error("inside_begin_invalid_operation", GL_INVALID_OPERATION);
    check_near("inside_begin_unchanged", 3, getf(GL_TEXTURE_MAX_ANISOTROPY_EXT), 0);

    /* GL_TEXTURE_BIT saves the bound objects' parameters. */
    glPushAttrib(GL_TEXTURE_BIT);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY_EXT, 9.0f);
    check_near("pushed_then_set", 9, getf(GL_TEXTURE_MAX_ANISOTROPY_EXT), 0);
    glPopAttrib();
    check_near("popped", 3, getf(GL_TEXTURE_MAX_ANISOTROPY_EXT), 0);
    glPushAttrib(GL_ENABLE_BIT);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY_EXT, 6.0f);
    glPopAttrib();
    check_near("enable_bit_keeps", 6, getf(GL_TEXTURE_MAX_ANISOTROPY_EXT), 0);

    /* Display lists: compiled, the error when executed. */
    glNewList(1, GL_COMPILE);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY_EXT, 0.5f);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY_EXT, 5.0f);
    glEndList();
    check_error("list_compile_no_error", GL_NO_ERROR);
    check_near("list_compile_not_executed", 6, getf(GL_TEXTURE_MAX_ANISOTROPY_EXT), 0);
    glCallList(1);
    check_error("list_call_invalid_value", GL_INVALID_VALUE);
    check_near("list_call_sets", 5, getf(GL_TEXTURE_MAX_ANISOTROPY_EXT), 0);

    /* Per texture object. */
    GLuint tex[2];
    glGenTextures(2, tex);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    check_near("new_object_initial", 1, getf(GL_TEXTURE_MAX_ANISOTROPY_EXT), 0);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY_EXT, 7.0f);
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    check_near("second_object_initial", 1, getf(GL_TEXTURE_MAX_ANISOTROPY_EXT), 0);
    glBindTexture(GL_TEXTURE_2D, 0);
    check_near("default_object_kept", 5, getf(GL_TEXTURE_MAX_ANISOTROPY_EXT), 0);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    check_near("object_kept", 7, getf(GL_TEXTURE_MAX_ANISOTROPY_EXT), 0);
    check_error("objects_no_error", GL_NO_ERROR);

    /* Drawing. */
    pixel_ortho(W, H);
    rows_texture();
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    check_error("draw_setup", GL_NO_ERROR);

    draw(1.0f);
    check_int("squeezed_aniso1_gray", 1, max_dev(0, 128) <= 1);
    printf("  aniso 1: max |red - 128| = %d\n", max_dev(0, 128));
    draw(8.0f);
    printf("  aniso 8: max |red - row value| = %d\n", max_dev(1, 0));
    check_int("squeezed_aniso8_rows_kept", 1, max_dev(1, 0) <= 1);
    draw(16.0f);
    check_int("squeezed_aniso16_rows_kept", 1, max_dev(1, 0) <= 1);
    draw(4.0f);
    printf("  aniso 4: max |red - 128| = %d\n", max_dev(0, 128));
    check_int("squeezed_aniso4_gray", 1, max_dev(0, 128) <= 1);

    /* A face-on mapping (64 x 64 texels on 32 x 32 pixels): one probe, the isotropic image. */
    static unsigned char iso[W * H * 4];
    static unsigned char noise[64 * 64 * 4];
    unsigned s = 12345;
    for (int k = 0; k < 64 * 64 * 4; k++) {
        s = s * 1103515245u + 12345u;
        noise[k] = (unsigned char)(s >> 16);
    }
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 64, 64, 0, GL_RGBA, GL_UNSIGNED_BYTE, noise);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
    draw(1.0f);
    memcpy(iso, buf, sizeof buf);
    draw(16.0f);
    /* The same image, bit for bit (one probe is the isotropic lookup). */
    int exact = 0, maxd = 0;
    for (int k = 0; k < W * H * 4; k++) {
        int d = abs(iso[k] - buf[k]);
        exact += d == 0;
        maxd = d > maxd ? d : maxd;
    }
    printf("  face-on aniso 16 vs 1: %.1f%% exact, max diff %d\n", 100.0 * exact / (W * H * 4), maxd);
    check_int("face_on_same_image", 0, maxd);
    check_error("draw_no_error", GL_NO_ERROR);

    glDeleteTextures(2, tex);
    OSMesaDestroyContext(ctx);
    return api_done();
}
