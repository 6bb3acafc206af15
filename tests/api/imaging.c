/* GL_ARB_imaging: color tables (every base format, the three tables, proxies, scale and
 * bias, sub-tables, copies), convolution (1D, 2D, separable; each border mode, the REDUCE
 * size change, filter scale/bias, post-convolution scale/bias), the color matrix and its
 * stack, histogram and minmax (sinks, resets), in glDrawPixels, glReadPixels, glCopyPixels,
 * glTexImage and glCopyTexImage; errors, queries, glPushAttrib and display lists.
 *
 * Every expected image is computed here in f64 from the ARB_imaging / GL 1.5 (3.6.3)
 * formulas applied to the input values, then rounded to the 8-bit buffer; comparisons print
 * their figures (% exact, % within 1, max difference). Mesa 22 does not offer ARB_imaging
 * (its commands raise GL_INVALID_OPERATION), so on Mesa the test stops after the extension
 * check. */
#define GL_GLEXT_PROTOTYPES
#include "check.h"
#include <GL/glext.h>

/* A float internal format (ARB_texture_float), which ARB_imaging does not take. */
#define GL_RGBA32F_FAKE_0 0x8814

#define W 32
#define H 32
static unsigned char buf[W * H * 4];

static double clamp01(double v) { return v < 0 ? 0 : v > 1 ? 1 : v; }
static int to8(double v) { return (int)floor(clamp01(v) * 255.0 + 0.5); }

/* Compare n bytes of `got` with `want`, print the figures, pass when every byte is within tol. */
static void compare(const char *name, const unsigned char *got, const int *want, int n, int tol) {
    int exact = 0, within1 = 0, maxd = 0;
    for (int i = 0; i < n; i++) {
        int d = abs((int)got[i] - want[i]);
        exact += d == 0;
        within1 += d <= 1;
        if (d > maxd) maxd = d;
    }
    printf("  %s: %d bytes, %.1f%% exact, %.1f%% within 1, max diff %d\n", name, n, 100.0 * exact / n,
           100.0 * within1 / n, maxd);
    check(maxd <= tol, name, "every byte within %d of the f64 reference, max diff %d", tol, maxd);
}

static void clear(void) {
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
}

/* The 8 x 8 RGBA test image: distinct values per pixel and component. */
static unsigned char img[8 * 8 * 4];
static void make_image(void) {
    for (int i = 0; i < 64; i++) {
        img[i * 4 + 0] = (unsigned char)(i * 4);
        img[i * 4 + 1] = (unsigned char)(255 - i * 3);
        img[i * 4 + 2] = (unsigned char)((i * 37) & 255);
        img[i * 4 + 3] = (unsigned char)(128 + (i * 13) % 128);
    }
}
static double in(int x, int y, int c) { return img[(y * 8 + x) * 4 + c] / 255.0; }

/* Draw the 8x8 image at (0, 0) and read the whole window back. */
static void draw_image(void) {
    glRasterPos2i(0, 0);
    glDrawPixels(8, 8, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glFinish();
}

static void read_window(unsigned char *out) { glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, out); }

/* glReadPixels goes through the color matrix too: read the window with an identity one. */
static void read_window_plain(unsigned char *out) {
    GLint mode;
    glGetIntegerv(GL_MATRIX_MODE, &mode);
    glMatrixMode(GL_COLOR);
    glPushMatrix();
    glLoadIdentity();
    glPushAttrib(GL_PIXEL_MODE_BIT);
    glPixelTransferf(GL_POST_COLOR_MATRIX_ALPHA_SCALE, 1);
    glPixelTransferf(GL_POST_COLOR_MATRIX_RED_BIAS, 0);
    read_window(out);
    glPopAttrib();
    glPopMatrix();
    glMatrixMode(mode);
}

/* ---------------------------------------------------------------- color tables */

static float table[256 * 4];
static void make_table(int n) {
    for (int i = 0; i < n; i++) {
        table[i * 4 + 0] = (float)((i * 7 % n) / (double)(n - 1));
        table[i * 4 + 1] = (float)(1.0 - i / (double)(n - 1));
        table[i * 4 + 2] = (float)((i * i % n) / (double)(n - 1));
        table[i * 4 + 3] = (float)(0.25 + 0.5 * i / (double)(n - 1));
    }
}

/* The lookup of table 3.16 for a table of `base` holding `table` (as RGBA input groups: L and
 * I from R, A from A), width n, entries quantized to 8 bits. */
static double entry(int n, double c, int comp) {
    int i = (int)floor(clamp01(c) * (n - 1) + 0.5);
    return to8(table[i * 4 + comp]) / 255.0;
}
static void lookup_ref(GLenum base, int n, const double g[4], double out[4]) {
    for (int c = 0; c < 4; c++) out[c] = g[c];
    switch (base) {
    case GL_ALPHA: out[3] = entry(n, g[3], 3); break;
    case GL_LUMINANCE: for (int c = 0; c < 3; c++) out[c] = entry(n, g[c], 0); break;
    case GL_LUMINANCE_ALPHA:
        for (int c = 0; c < 3; c++) out[c] = entry(n, g[c], 0);
        out[3] = entry(n, g[3], 3);
        break;
    case GL_INTENSITY: for (int c = 0; c < 4; c++) out[c] = entry(n, g[c], 0); break;
    case GL_RGB: for (int c = 0; c < 3; c++) out[c] = entry(n, g[c], c); break;
    default: for (int c = 0; c < 4; c++) out[c] = entry(n, g[c], c); break;
    }
}

static void test_color_tables(void) {
    static const GLenum bases[] = {GL_ALPHA, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_INTENSITY, GL_RGB, GL_RGBA};
    static const char *names[] = {"ALPHA", "LUMINANCE", "LUMINANCE_ALPHA", "INTENSITY", "RGB", "RGBA"};
    static const GLenum targets[] = {GL_COLOR_TABLE, GL_POST_CONVOLUTION_COLOR_TABLE,
                                     GL_POST_COLOR_MATRIX_COLOR_TABLE};
    static unsigned char out[W * H * 4];
    static int want[8 * 8 * 4];
    for (int t = 0; t < 3; t++) {
        for (int b = 0; b < 6; b++) {
            int n = (b & 1) ? 16 : 256; /* also the rounding of the index into a short table */
            make_table(n);
            glColorTable(targets[t], bases[b], n, GL_RGBA, GL_FLOAT, table);
            check_error(N("ColorTable target %d %s: no error", t, names[b]), GL_NO_ERROR);
            glEnable(targets[t]);
            clear();
            draw_image();
            glDisable(targets[t]);
            read_window(out);
            unsigned char got[8 * 8 * 4];
            for (int y = 0; y < 8; y++) memcpy(got + y * 32, out + y * W * 4, 32);
            for (int y = 0; y < 8; y++)
                for (int x = 0; x < 8; x++) {
                    double g[4] = {in(x, y, 0), in(x, y, 1), in(x, y, 2), in(x, y, 3)}, o[4];
                    lookup_ref(bases[b], n, g, o);
                    for (int c = 0; c < 4; c++) want[(y * 8 + x) * 4 + c] = to8(o[c]);
                }
            compare(N("DrawPixels through table %d, %s, width %d", t, names[b], n), got, want, 256, 0);
            GLint v = -1;
            glGetColorTableParameteriv(targets[t], GL_COLOR_TABLE_WIDTH, &v);
            check_int(N("table %d %s: COLOR_TABLE_WIDTH", t, names[b]), n, v);
            glGetColorTableParameteriv(targets[t], GL_COLOR_TABLE_FORMAT, &v);
            check_int(N("table %d %s: COLOR_TABLE_FORMAT", t, names[b]), bases[b], v);
        }
    }
    /* Sizes of a sized format, GetColorTable round trip. */
    make_table(4);
    glColorTable(GL_COLOR_TABLE, GL_LUMINANCE4_ALPHA4, 4, GL_RGBA, GL_FLOAT, table);
    GLint sz[6];
    GLenum pn[6] = {GL_COLOR_TABLE_RED_SIZE, GL_COLOR_TABLE_GREEN_SIZE, GL_COLOR_TABLE_BLUE_SIZE,
                    GL_COLOR_TABLE_ALPHA_SIZE, GL_COLOR_TABLE_LUMINANCE_SIZE, GL_COLOR_TABLE_INTENSITY_SIZE};
    for (int i = 0; i < 6; i++) glGetColorTableParameteriv(GL_COLOR_TABLE, pn[i], &sz[i]);
    check(sz[0] == 0 && sz[3] == 4 && sz[4] == 4 && sz[5] == 0, "LUMINANCE4_ALPHA4 sizes",
          "R0 A4 L4 I0, got R%d A%d L%d I%d", sz[0], sz[3], sz[4], sz[5]);
    float back[4 * 4];
    glGetColorTable(GL_COLOR_TABLE, GL_RGBA, GL_FLOAT, back);
    check_error("GetColorTable: no error", GL_NO_ERROR);
    int ok = 1;
    for (int i = 0; i < 4; i++) {
        /* L into R (G = B = 0), A kept, 4 bits each. */
        double l = floor(table[i * 4] * 15 + 0.5) / 15, a = floor(table[i * 4 + 3] * 15 + 0.5) / 15;
        ok &= fabs(back[i * 4] - l) < 1e-6 && back[i * 4 + 1] == 0 && back[i * 4 + 2] == 0 &&
              fabs(back[i * 4 + 3] - a) < 1e-6;
    }
    check(ok, "GetColorTable: L in R, A, at 4 bits", "the 4-bit entries");

    /* Scale and bias: entries scaled, biased, clamped at specification. */
    const float sc[4] = {0.5f, 2.0f, 1.0f, 1.0f}, bi[4] = {0.25f, 0.0f, -0.5f, 0.0f};
    glColorTableParameterfv(GL_COLOR_TABLE, GL_COLOR_TABLE_SCALE, sc);
    glColorTableParameterfv(GL_COLOR_TABLE, GL_COLOR_TABLE_BIAS, bi);
    const float one[4] = {0.8f, 0.8f, 0.2f, 0.6f};
    glColorTable(GL_COLOR_TABLE, GL_RGBA32F_FAKE_0, 1, GL_RGBA, GL_FLOAT, one);
    check_error("ColorTable with a float internal format (not ARB_imaging's): INVALID_ENUM", GL_INVALID_ENUM);
    glColorTable(GL_COLOR_TABLE, GL_RGBA16, 1, GL_RGBA, GL_FLOAT, one);
    glGetColorTable(GL_COLOR_TABLE, GL_RGBA, GL_FLOAT, back);
    check(fabs(back[0] - 0.65) < 1e-4 && back[1] == 1.0f && back[2] == 0.0f && fabs(back[3] - 0.6) < 1e-4,
          "COLOR_TABLE_SCALE/BIAS then clamping", "0.65 1 0 0.6, got %g %g %g %g", back[0], back[1], back[2], back[3]);
    float q[4];
    glGetColorTableParameterfv(GL_COLOR_TABLE, GL_COLOR_TABLE_SCALE, q);
    check(q[0] == 0.5f && q[1] == 2.0f, "GetColorTableParameter SCALE", "0.5 2, got %g %g", q[0], q[1]);
    const float unit[4] = {1, 1, 1, 1}, zero[4] = {0, 0, 0, 0};
    glColorTableParameterfv(GL_COLOR_TABLE, GL_COLOR_TABLE_SCALE, unit);
    glColorTableParameterfv(GL_COLOR_TABLE, GL_COLOR_TABLE_BIAS, zero);

    /* ColorSubTable and its range error. */
    make_table(8);
    glColorTable(GL_COLOR_TABLE, GL_RGBA, 8, GL_RGBA, GL_FLOAT, table);
    const float sub[8] = {1, 0, 0, 1, 0, 1, 0, 1};
    glColorSubTable(GL_COLOR_TABLE, 6, 2, GL_RGBA, GL_FLOAT, sub);
    check_error("ColorSubTable: no error", GL_NO_ERROR);
    float all[8 * 4];
    glGetColorTable(GL_COLOR_TABLE, GL_RGBA, GL_FLOAT, all);
    check(all[24] == 1 && all[25] == 0 && all[29] == 1 && fabs(all[0] - to8(table[0]) / 255.0) < 1e-6,
          "ColorSubTable replaced entries 6 and 7", "the new entries");
    glColorSubTable(GL_COLOR_TABLE, 7, 2, GL_RGBA, GL_FLOAT, sub);
    check_error("ColorSubTable past the end: INVALID_VALUE", GL_INVALID_VALUE);

    /* From a pixel unpack buffer, and glGetColorTable into a pack buffer
     * (ARB_pixel_buffer_object, core in GL 2.1; softgl lists the extension). */
    {
        GLuint pb[2];
        glGenBuffers(2, pb);
        glBindBuffer(GL_PIXEL_UNPACK_BUFFER_ARB, pb[0]);
        glBufferData(GL_PIXEL_UNPACK_BUFFER_ARB, sizeof sub + 16, NULL, GL_STATIC_DRAW);
        glBufferSubData(GL_PIXEL_UNPACK_BUFFER_ARB, 16, sizeof sub, sub);
        glColorTable(GL_COLOR_TABLE, GL_RGBA, 2, GL_RGBA, GL_FLOAT, (const void *)16);
        glBindBuffer(GL_PIXEL_UNPACK_BUFFER_ARB, 0);
        check_error("ColorTable from an unpack buffer: no error", GL_NO_ERROR);
        glBindBuffer(GL_PIXEL_PACK_BUFFER_ARB, pb[1]);
        glBufferData(GL_PIXEL_PACK_BUFFER_ARB, 8 * 4, NULL, GL_STREAM_READ);
        glGetColorTable(GL_COLOR_TABLE, GL_RGBA, GL_FLOAT, (void *)0);
        float pk[8] = {0};
        glGetBufferSubData(GL_PIXEL_PACK_BUFFER_ARB, 0, sizeof pk, pk);
        glGetColorTable(GL_COLOR_TABLE, GL_RGBA, GL_FLOAT, (void *)4);
        check_error("GetColorTable past the pack buffer's end: INVALID_OPERATION", GL_INVALID_OPERATION);
        glBindBuffer(GL_PIXEL_PACK_BUFFER_ARB, 0);
        check(memcmp(pk, sub, sizeof pk) == 0, "ColorTable through unpack and pack buffers", "the entries back");
        glDeleteBuffers(2, pb);
        glColorTable(GL_COLOR_TABLE, GL_RGBA, 8, GL_RGBA, GL_FLOAT, table);
        glColorSubTable(GL_COLOR_TABLE, 6, 2, GL_RGBA, GL_FLOAT, sub);
    }

    /* CopyColorTable from a framebuffer row. */
    clear();
    draw_image();
    glCopyColorTable(GL_COLOR_TABLE, GL_RGB, 0, 2, 8);
    check_error("CopyColorTable: no error", GL_NO_ERROR);
    unsigned char row[8 * 3];
    glGetColorTable(GL_COLOR_TABLE, GL_RGB, GL_UNSIGNED_BYTE, row);
    ok = 1;
    for (int x = 0; x < 8; x++)
        for (int c = 0; c < 3; c++) ok &= row[x * 3 + c] == img[(2 * 8 + x) * 4 + c];
    check(ok, "CopyColorTable: the row's colors", "row 2 of the image");

    /* Proxies and errors. */
    GLint pw = -1;
    glColorTable(GL_PROXY_COLOR_TABLE, GL_RGBA, 64, GL_RGBA, GL_FLOAT, NULL);
    glGetColorTableParameteriv(GL_PROXY_COLOR_TABLE, GL_COLOR_TABLE_WIDTH, &pw);
    check_int("proxy table of 64", 64, pw);
    glColorTable(GL_PROXY_COLOR_TABLE, GL_RGBA, 4096, GL_RGBA, GL_FLOAT, NULL);
    glGetColorTableParameteriv(GL_PROXY_COLOR_TABLE, GL_COLOR_TABLE_WIDTH, &pw);
    check_int("proxy table too large: width 0", 0, pw);
    check_error("proxy table too large: no error", GL_NO_ERROR);
    glColorTable(GL_COLOR_TABLE, GL_RGBA, 4096, GL_RGBA, GL_FLOAT, NULL);
    check_error("table too large: TABLE_TOO_LARGE", GL_TABLE_TOO_LARGE);
    glColorTable(GL_COLOR_TABLE, GL_RGBA, 3, GL_RGBA, GL_FLOAT, table);
    check_error("width 3: INVALID_VALUE", GL_INVALID_VALUE);
    glColorTable(GL_TEXTURE_2D, GL_RGBA, 4, GL_RGBA, GL_FLOAT, table);
    check_error("bad target: INVALID_ENUM", GL_INVALID_ENUM);
    glColorTable(GL_COLOR_TABLE, 3, 4, GL_RGBA, GL_FLOAT, table);
    check_error("internal format 3: INVALID_ENUM", GL_INVALID_ENUM);
    glColorTable(GL_COLOR_TABLE, GL_RGBA, 4, GL_COLOR_INDEX, GL_FLOAT, table);
    check_error("COLOR_INDEX data: INVALID_ENUM", GL_INVALID_ENUM);
    glColorTableParameterfv(GL_PROXY_COLOR_TABLE, GL_COLOR_TABLE_SCALE, unit);
    check_error("ColorTableParameter of a proxy: INVALID_ENUM", GL_INVALID_ENUM);
    glGetColorTableParameterfv(GL_PROXY_COLOR_TABLE, GL_COLOR_TABLE_SCALE, q);
    check_error("GetColorTableParameter SCALE of a proxy: INVALID_ENUM", GL_INVALID_ENUM);
    glGetColorTable(GL_PROXY_COLOR_TABLE, GL_RGBA, GL_FLOAT, all);
    check_error("GetColorTable of a proxy: INVALID_ENUM", GL_INVALID_ENUM);
}

/* ---------------------------------------------------------------- color matrix */

static void test_color_matrix(void) {
    GLint d = 0, m = 0;
    glGetIntegerv(GL_MAX_COLOR_MATRIX_STACK_DEPTH, &m);
    check_true("MAX_COLOR_MATRIX_STACK_DEPTH >= 2", m >= 2, "at least 2");
    glMatrixMode(GL_COLOR);
    check_error("MatrixMode(COLOR): no error", GL_NO_ERROR);
    GLint mode = 0;
    glGetIntegerv(GL_MATRIX_MODE, &mode);
    check_int("MATRIX_MODE is COLOR", GL_COLOR, mode);
    /* R' = B, G' = 0.5 G + 0.25 A, B' = R, A' = A, column-major. */
    const float cm[16] = {0, 0, 1, 0, 0, 0.5f, 0, 0, 1, 0, 0, 0, 0, 0.25f, 0, 1};
    glLoadMatrixf(cm);
    float back[16];
    glGetFloatv(GL_COLOR_MATRIX, back);
    check(memcmp(back, cm, sizeof cm) == 0, "GetFloatv(COLOR_MATRIX)", "the loaded matrix");
    glGetFloatv(GL_TRANSPOSE_COLOR_MATRIX, back);
    check(back[1] == cm[4] && back[4] == cm[1] && back[7] == cm[13], "TRANSPOSE_COLOR_MATRIX", "the transpose");
    glPixelTransferf(GL_POST_COLOR_MATRIX_ALPHA_SCALE, 0.5f);
    glPixelTransferf(GL_POST_COLOR_MATRIX_RED_BIAS, 0.1f);
    float v = 0;
    glGetFloatv(GL_POST_COLOR_MATRIX_ALPHA_SCALE, &v);
    check(v == 0.5f, "GetFloatv(POST_COLOR_MATRIX_ALPHA_SCALE)", "0.5, got %g", v);
    clear();
    draw_image();
    static unsigned char out[W * H * 4];
    read_window_plain(out);
    unsigned char got[256];
    int want[256];
    for (int y = 0; y < 8; y++) memcpy(got + y * 32, out + y * W * 4, 32);
    for (int y = 0; y < 8; y++)
        for (int x = 0; x < 8; x++) {
            double r = in(x, y, 0), g = in(x, y, 1), b = in(x, y, 2), a = in(x, y, 3);
            int *w = want + (y * 8 + x) * 4;
            w[0] = to8(b + 0.1);
            w[1] = to8(0.5 * g + 0.25 * a);
            w[2] = to8(r);
            w[3] = to8(0.5 * a);
        }
    compare("DrawPixels through the color matrix and post-color-matrix scale/bias", got, want, 256, 1);

    /* glReadPixels applies it too: read the identity-drawn image through the matrix. */
    glMatrixMode(GL_COLOR);
    glPushMatrix();
    glLoadIdentity();
    glPixelTransferf(GL_POST_COLOR_MATRIX_ALPHA_SCALE, 1);
    glPixelTransferf(GL_POST_COLOR_MATRIX_RED_BIAS, 0);
    clear();
    draw_image();
    glGetIntegerv(GL_COLOR_MATRIX_STACK_DEPTH, &d);
    check_int("COLOR_MATRIX_STACK_DEPTH after PushMatrix", 2, d);
    glPopMatrix();
    glGetFloatv(GL_COLOR_MATRIX, back);
    check(memcmp(back, cm, sizeof cm) == 0, "PopMatrix restores the color matrix", "the loaded matrix");
    unsigned char rp[8 * 8 * 4];
    glReadPixels(0, 0, 8, 8, GL_RGBA, GL_UNSIGNED_BYTE, rp);
    for (int i = 0; i < 64; i++) {
        double r = img[i * 4] / 255.0, g = img[i * 4 + 1] / 255.0, a = img[i * 4 + 3] / 255.0, b = img[i * 4 + 2] / 255.0;
        want[i * 4 + 0] = to8(b);
        want[i * 4 + 1] = to8(0.5 * g + 0.25 * a);
        want[i * 4 + 2] = to8(r);
        want[i * 4 + 3] = to8(a);
    }
    compare("ReadPixels through the color matrix", rp, want, 256, 1);

    /* glTexImage2D through it (read back with glGetTexImage, no transfer there). */
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    unsigned char ti[256];
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, ti);
    compare("TexImage2D through the color matrix", ti, want, 256, 1);
    /* glCopyTexImage2D through it: the framebuffer holds the image (drawn with identity). */
    glMatrixMode(GL_COLOR);
    glPushMatrix();
    glLoadIdentity();
    clear();
    draw_image();
    glPopMatrix();
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 0, 0, 8, 8, 0);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, ti);
    compare("CopyTexImage2D through the color matrix", ti, want, 256, 1);
    /* glCopyPixels through it: copy the image to (8, 8) */
    glRasterPos2i(8, 8);
    glCopyPixels(0, 0, 8, 8, GL_COLOR);
    glFinish();
    read_window_plain(out);
    for (int y = 0; y < 8; y++) memcpy(got + y * 32, out + ((y + 8) * W + 8) * 4, 32);
    compare("CopyPixels through the color matrix", got, want, 256, 1);
    glDeleteTextures(1, &tex);

    /* Stack limits. */
    glLoadIdentity();
    for (int i = 1; i < m; i++) glPushMatrix();
    check_error("pushing to MAX_COLOR_MATRIX_STACK_DEPTH: no error", GL_NO_ERROR);
    glPushMatrix();
    check_error("one more: STACK_OVERFLOW", GL_STACK_OVERFLOW);
    for (int i = 1; i < m; i++) glPopMatrix();
    glPopMatrix();
    check_error("popping the last: STACK_UNDERFLOW", GL_STACK_UNDERFLOW);
    glMatrixMode(GL_MODELVIEW);
}

/* ---------------------------------------------------------------- convolution */

static double filt[3 * 3] = {0.0625, 0.125, 0.0625, 0.125, 0.25, 0.125, 0.0625, 0.125, -0.0625};

/* The f64 2D convolution of the image by `f` (fw x fh, weights the same for R, G, B, A). */
static void conv_ref(const double *f, int fw, int fh, GLenum mode, const double border[4], int *ow, int *oh,
                     double *out) {
    int cw = fw / 2, ch = fh / 2;
    int reduce = mode == GL_REDUCE;
    *ow = reduce ? 8 - fw + 1 : 8;
    *oh = reduce ? 8 - fh + 1 : 8;
    for (int j = 0; j < *oh; j++)
        for (int i = 0; i < *ow; i++)
            for (int c = 0; c < 4; c++) {
                double s = 0;
                for (int n = 0; n < fh; n++)
                    for (int m = 0; m < fw; m++) {
                        int x = reduce ? i + m : i + m - cw, y = reduce ? j + n : j + n - ch;
                        double v;
                        if (x >= 0 && x < 8 && y >= 0 && y < 8) v = in(x, y, c);
                        else if (mode == GL_REPLICATE_BORDER)
                            v = in(x < 0 ? 0 : x > 7 ? 7 : x, y < 0 ? 0 : y > 7 ? 7 : y, c);
                        else v = border[c];
                        s += v * f[n * fw + m];
                    }
                out[(j * *ow + i) * 4 + c] = s;
            }
}

static void test_convolution(void) {
    static const GLenum modes[] = {GL_REDUCE, GL_CONSTANT_BORDER, GL_REPLICATE_BORDER};
    static const char *mnames[] = {"REDUCE", "CONSTANT_BORDER", "REPLICATE_BORDER"};
    float ff[9 * 4];
    for (int i = 0; i < 9; i++)
        for (int c = 0; c < 4; c++) ff[i * 4 + c] = (float)filt[i];
    /* Post-convolution scale and bias apply after the sum. */
    const double pscale = 1.5, pbias = 0.05;
    glPixelTransferf(GL_POST_CONVOLUTION_RED_SCALE, (float)pscale);
    glPixelTransferf(GL_POST_CONVOLUTION_GREEN_BIAS, (float)pbias);
    const float bc[4] = {0.5f, 0.25f, 1.0f, 0.75f};
    static unsigned char out[W * H * 4];
    for (int sep = 0; sep < 2; sep++)
        for (int mi = 0; mi < 3; mi++) {
            double f2[9];
            GLenum target = sep ? GL_SEPARABLE_2D : GL_CONVOLUTION_2D;
            if (sep) {
                /* row (0.25 0.5 0.25) x column (1 0.5 -1): the 2D filter their product */
                float row[12], col[12];
                const double r[3] = {0.25, 0.5, 0.25}, k[3] = {1, 0.5, -1};
                for (int i = 0; i < 3; i++)
                    for (int c = 0; c < 4; c++) row[i * 4 + c] = (float)r[i], col[i * 4 + c] = (float)k[i];
                for (int n = 0; n < 3; n++)
                    for (int m = 0; m < 3; m++) f2[n * 3 + m] = r[m] * k[n];
                glSeparableFilter2D(GL_SEPARABLE_2D, GL_RGBA, 3, 3, GL_RGBA, GL_FLOAT, row, col);
            } else {
                memcpy(f2, filt, sizeof f2);
                glConvolutionFilter2D(GL_CONVOLUTION_2D, GL_RGBA, 3, 3, GL_RGBA, GL_FLOAT, ff);
            }
            check_error(N("%s filter: no error", sep ? "separable" : "2D"), GL_NO_ERROR);
            glConvolutionParameteri(target, GL_CONVOLUTION_BORDER_MODE, modes[mi]);
            glConvolutionParameterfv(target, GL_CONVOLUTION_BORDER_COLOR, bc);
            glEnable(target);
            clear();
            draw_image();
            glDisable(target);
            read_window(out);
            double ref[8 * 8 * 4], border[4] = {bc[0], bc[1], bc[2], bc[3]};
            int ow, oh;
            conv_ref(f2, 3, 3, modes[mi], border, &ow, &oh, ref);
            unsigned char got[8 * 8 * 4];
            int want[8 * 8 * 4], outside = 0;
            for (int j = 0; j < oh; j++)
                for (int i = 0; i < ow; i++)
                    for (int c = 0; c < 4; c++) {
                        double v = ref[(j * ow + i) * 4 + c];
                        if (c == 0) v = v * pscale;
                        if (c == 1) v = v + pbias;
                        want[(j * ow + i) * 4 + c] = to8(v);
                        got[(j * ow + i) * 4 + c] = out[(j * W + i) * 4 + c];
                    }
            /* Outside the (possibly reduced) image the window keeps the clear color. */
            for (int j = 0; j < 8; j++)
                for (int i = 0; i < 8; i++)
                    if (i >= ow || j >= oh) outside |= out[(j * W + i) * 4] | out[(j * W + i) * 4 + 3];
            compare(N("%s convolution, %s", sep ? "separable" : "2D", mnames[mi]), got, want, ow * oh * 4, 1);
            check(!outside, N("%s %s: drawn size %dx%d", sep ? "separable" : "2D", mnames[mi], ow, oh),
                  "nothing outside");
        }
    glPixelTransferf(GL_POST_CONVOLUTION_RED_SCALE, 1);
    glPixelTransferf(GL_POST_CONVOLUTION_GREEN_BIAS, 0);

    /* Separable = product of the 2D: the same filter both ways gives the same bytes. */
    {
        float row[12], col[12], f2d[36];
        const double r[3] = {0.2, 0.6, 0.2}, k[3] = {0.5, 1, 0.5};
        for (int i = 0; i < 3; i++)
            for (int c = 0; c < 4; c++) row[i * 4 + c] = (float)r[i], col[i * 4 + c] = (float)k[i];
        for (int n = 0; n < 3; n++)
            for (int m = 0; m < 3; m++)
                for (int c = 0; c < 4; c++) f2d[(n * 3 + m) * 4 + c] = (float)(r[m] * k[n]);
        static unsigned char a[W * H * 4], b[W * H * 4];
        glSeparableFilter2D(GL_SEPARABLE_2D, GL_RGBA, 3, 3, GL_RGBA, GL_FLOAT, row, col);
        glConvolutionParameteri(GL_SEPARABLE_2D, GL_CONVOLUTION_BORDER_MODE, GL_REPLICATE_BORDER);
        glEnable(GL_SEPARABLE_2D);
        clear();
        draw_image();
        glDisable(GL_SEPARABLE_2D);
        read_window(a);
        glConvolutionFilter2D(GL_CONVOLUTION_2D, GL_RGBA, 3, 3, GL_RGBA, GL_FLOAT, f2d);
        glConvolutionParameteri(GL_CONVOLUTION_2D, GL_CONVOLUTION_BORDER_MODE, GL_REPLICATE_BORDER);
        glEnable(GL_CONVOLUTION_2D);
        clear();
        draw_image();
        glDisable(GL_CONVOLUTION_2D);
        read_window(b);
        int diff = 0;
        for (int i = 0; i < W * H * 4; i++) diff = abs(a[i] - b[i]) > diff ? abs(a[i] - b[i]) : diff;
        printf("  separable vs its 2D product: max diff %d\n", diff);
        check(diff <= 1, "separable filter = the 2D filter of its product", "max diff <= 1, got %d", diff);
        float gr[12], gc[12];
        glGetSeparableFilter(GL_SEPARABLE_2D, GL_RGBA, GL_FLOAT, gr, gc, NULL);
        check(gr[4] == row[4] && gc[8] == col[8], "GetSeparableFilter", "the row and column");
    }

    /* Filter scale and bias (not clamped), a LUMINANCE filter leaves alpha alone, and the
     * 1D filter on a 1D texture with REDUCE (width 8 - 3 + 1 = 6). */
    {
        const float fs[4] = {2, 2, 2, 2}, fb[4] = {-0.5f, -0.5f, -0.5f, -0.5f};
        glConvolutionParameterfv(GL_CONVOLUTION_1D, GL_CONVOLUTION_FILTER_SCALE, fs);
        glConvolutionParameterfv(GL_CONVOLUTION_1D, GL_CONVOLUTION_FILTER_BIAS, fb);
        const float l[3] = {0.5f, 0.5f, 0.75f}; /* 2 l - 0.5: 0.5, 0.5, 1 */
        glConvolutionFilter1D(GL_CONVOLUTION_1D, GL_LUMINANCE, 3, GL_LUMINANCE, GL_FLOAT, l);
        check_error("ConvolutionFilter1D: no error", GL_NO_ERROR);
        float gf[3];
        glGetConvolutionFilter(GL_CONVOLUTION_1D, GL_LUMINANCE, GL_FLOAT, gf);
        check(gf[0] == 0.5f && gf[2] == 1.0f, "GetConvolutionFilter: scaled and biased", "0.5 .. 1, got %g .. %g",
              gf[0], gf[2]);
        glConvolutionParameteri(GL_CONVOLUTION_1D, GL_CONVOLUTION_BORDER_MODE, GL_REDUCE);
        glEnable(GL_CONVOLUTION_1D);
        GLuint tex;
        glGenTextures(1, &tex);
        glBindTexture(GL_TEXTURE_1D, tex);
        const float t1[8 * 4] = {0.1f, 0, 0, 0.9f, 0.2f, 0, 0, 0.8f, 0.3f, 0, 0, 0.7f, 0.1f, 0.5f, 0, 0.6f,
                                 0.0f, 0, 0, 0.5f, 0.2f, 0, 0, 0.4f, 0.1f, 0, 0, 0.3f, 0.1f, 0, 0, 0.2f};
        glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 8, 0, GL_RGBA, GL_FLOAT, t1);
        glDisable(GL_CONVOLUTION_1D);
        check_error("TexImage1D with REDUCE: no error", GL_NO_ERROR);
        GLint tw = 0;
        glGetTexLevelParameteriv(GL_TEXTURE_1D, 0, GL_TEXTURE_WIDTH, &tw);
        check_int("TexImage1D with REDUCE of a 3-tap filter: width 6", 6, tw);
        float tb[6 * 4];
        glGetTexImage(GL_TEXTURE_1D, 0, GL_RGBA, GL_FLOAT, tb);
        int ok = 1;
        for (int i = 0; i < 6; i++) {
            double r = 0.5 * t1[i * 4] + 0.5 * t1[(i + 1) * 4] + 1.0 * t1[(i + 2) * 4];
            double a = t1[(i + 1) * 4 + 3]; /* the centre tap's alpha, unfiltered */
            ok &= fabs(tb[i * 4] - clamp01(r)) < 0.5 / 255 + 1e-6 && fabs(tb[i * 4 + 3] - a) < 0.5 / 255 + 1e-6;
        }
        check(ok, "1D REDUCE convolution of a LUMINANCE filter: RGB filtered, alpha the centre's", "the f64 values");
        glDeleteTextures(1, &tex);
    }

    /* A filter of no taps (height 0) convolves nothing: the image is drawn as it is. */
    {
        glConvolutionFilter2D(GL_CONVOLUTION_2D, GL_RGBA, 3, 0, GL_RGBA, GL_FLOAT, NULL);
        check_error("3 x 0 filter: no error", GL_NO_ERROR);
        glEnable(GL_CONVOLUTION_2D);
        clear();
        draw_image();
        glDisable(GL_CONVOLUTION_2D);
        unsigned char px[4];
        glReadPixels(3, 2, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
        check(memcmp(px, img + (2 * 8 + 3) * 4, 4) == 0, "a filter of no taps leaves the image", "the image");
    }

    /* Queries and errors. */
    GLint v = 0;
    glConvolutionFilter2D(GL_CONVOLUTION_2D, GL_RGBA, 3, 3, GL_RGBA, GL_FLOAT, ff);
    glConvolutionParameteri(GL_CONVOLUTION_2D, GL_CONVOLUTION_BORDER_MODE, GL_REPLICATE_BORDER);
    glGetConvolutionParameteriv(GL_CONVOLUTION_2D, GL_MAX_CONVOLUTION_WIDTH, &v);
    check_true("MAX_CONVOLUTION_WIDTH >= 3", v >= 3, "at least 3");
    int maxw = v;
    glGetConvolutionParameteriv(GL_CONVOLUTION_2D, GL_CONVOLUTION_WIDTH, &v);
    check_int("CONVOLUTION_WIDTH", 3, v);
    glGetConvolutionParameteriv(GL_CONVOLUTION_2D, GL_CONVOLUTION_BORDER_MODE, &v);
    check_int("CONVOLUTION_BORDER_MODE", GL_REPLICATE_BORDER, v);
    glGetConvolutionParameteriv(GL_CONVOLUTION_2D, GL_CONVOLUTION_FORMAT, &v);
    check_int("CONVOLUTION_FORMAT", GL_RGBA, v);
    glConvolutionFilter2D(GL_CONVOLUTION_2D, GL_RGBA, maxw + 1, 3, GL_RGBA, GL_FLOAT, ff);
    check_error("filter wider than MAX_CONVOLUTION_WIDTH: INVALID_VALUE", GL_INVALID_VALUE);
    glConvolutionFilter2D(GL_CONVOLUTION_1D, GL_RGBA, 3, 3, GL_RGBA, GL_FLOAT, ff);
    check_error("ConvolutionFilter2D(CONVOLUTION_1D): INVALID_ENUM", GL_INVALID_ENUM);
    glConvolutionParameteri(GL_CONVOLUTION_2D, GL_CONVOLUTION_BORDER_MODE, GL_CLAMP);
    check_error("border mode CLAMP: INVALID_ENUM", GL_INVALID_ENUM);
    glGetConvolutionFilter(GL_SEPARABLE_2D, GL_RGBA, GL_FLOAT, ff);
    check_error("GetConvolutionFilter(SEPARABLE_2D): INVALID_ENUM", GL_INVALID_ENUM);
    glConvolutionFilter2D(GL_CONVOLUTION_2D, GL_RGBA, 3, 3, GL_STENCIL_INDEX, GL_FLOAT, ff);
    check_error("STENCIL_INDEX filter: INVALID_ENUM", GL_INVALID_ENUM);
}

/* ---------------------------------------------------------------- histogram, minmax */

static void test_histogram_minmax(void) {
    glHistogram(GL_HISTOGRAM, 8, GL_RGBA, GL_FALSE);
    check_error("Histogram: no error", GL_NO_ERROR);
    glMinmax(GL_MINMAX, GL_RGB, GL_FALSE);
    check_error("Minmax: no error", GL_NO_ERROR);
    glEnable(GL_HISTOGRAM);
    glEnable(GL_MINMAX);
    clear();
    draw_image();
    glDisable(GL_HISTOGRAM);
    glDisable(GL_MINMAX);
    GLuint counts[8 * 4], want[8 * 4] = {0};
    glGetHistogram(GL_HISTOGRAM, GL_FALSE, GL_RGBA, GL_UNSIGNED_INT, counts);
    check_error("GetHistogram: no error", GL_NO_ERROR);
    double mn[3] = {1e9, 1e9, 1e9}, mx[3] = {-1e9, -1e9, -1e9};
    for (int i = 0; i < 64; i++)
        for (int c = 0; c < 4; c++) {
            double v = img[i * 4 + c] / 255.0;
            want[(int)floor(v * 7 + 0.5) * 4 + c]++;
            if (c < 3) {
                if (v < mn[c]) mn[c] = v;
                if (v > mx[c]) mx[c] = v;
            }
        }
    check(memcmp(counts, want, sizeof want) == 0, "histogram counts = the f64 reference", "equal counts");
    /* The image was drawn too (no sink). */
    unsigned char px[4];
    glReadPixels(1, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    check(px[0] == img[4], "no sink: the image is drawn", "drawn");
    float m[2 * 3];
    glGetMinmax(GL_MINMAX, GL_TRUE, GL_RGB, GL_FLOAT, m);
    check(fabs(m[0] - mn[0]) < 1e-6 && fabs(m[3] - mx[0]) < 1e-6 && fabs(m[2] - mn[2]) < 1e-6 &&
              fabs(m[5] - mx[2]) < 1e-6,
          "minmax = the f64 reference", "min %g max %g, got %g %g", mn[0], mx[0], m[0], m[3]);
    /* Counts in UNSIGNED_BYTE saturate at 255; reset with the Get. */
    GLubyte cb[8 * 4];
    glGetHistogram(GL_HISTOGRAM, GL_TRUE, GL_RGBA, GL_UNSIGNED_BYTE, cb);
    check_int("UNSIGNED_BYTE counts", want[0], cb[0]);
    glGetHistogram(GL_HISTOGRAM, GL_FALSE, GL_RGBA, GL_UNSIGNED_INT, counts);
    GLuint sum = 0;
    for (int i = 0; i < 32; i++) sum += counts[i];
    check_int("GetHistogram with reset: counts 0", 0, sum);

    /* A LUMINANCE histogram counts R; a sink draws nothing. */
    glHistogram(GL_HISTOGRAM, 4, GL_LUMINANCE, GL_TRUE);
    glEnable(GL_HISTOGRAM);
    clear();
    draw_image();
    glDisable(GL_HISTOGRAM);
    glReadPixels(1, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    check(px[0] == 0 && px[3] == 0, "histogram sink: nothing drawn", "the clear color, got %d %d", px[0], px[3]);
    GLuint lc[4];
    glGetHistogram(GL_HISTOGRAM, GL_FALSE, GL_LUMINANCE, GL_UNSIGNED_INT, lc);
    GLuint lw[4] = {0};
    for (int i = 0; i < 64; i++) lw[(int)floor(img[i * 4] / 255.0 * 3 + 0.5)]++;
    check(memcmp(lc, lw, sizeof lw) == 0, "LUMINANCE histogram counts R", "%u %u %u %u, got %u %u %u %u", lw[0], lw[1],
          lw[2], lw[3], lc[0], lc[1], lc[2], lc[3]);
    GLint v = 0;
    glGetHistogramParameteriv(GL_HISTOGRAM, GL_HISTOGRAM_SINK, &v);
    check_int("HISTOGRAM_SINK", GL_TRUE, v);
    glGetHistogramParameteriv(GL_HISTOGRAM, GL_HISTOGRAM_LUMINANCE_SIZE, &v);
    check_true("HISTOGRAM_LUMINANCE_SIZE > 0", v > 0, "counter bits");
    glResetHistogram(GL_HISTOGRAM);
    glGetHistogram(GL_HISTOGRAM, GL_FALSE, GL_LUMINANCE, GL_UNSIGNED_INT, lc);
    check_int("ResetHistogram", 0, lc[0] + lc[1] + lc[2] + lc[3]);

    /* Proxy and errors. */
    glHistogram(GL_PROXY_HISTOGRAM, 1024, GL_RGBA, GL_FALSE);
    check_error("proxy histogram too large: no error", GL_NO_ERROR);
    glGetHistogramParameteriv(GL_PROXY_HISTOGRAM, GL_HISTOGRAM_WIDTH, &v);
    check_int("proxy histogram too large: width 0", 0, v);
    glHistogram(GL_PROXY_HISTOGRAM, 64, GL_RGB, GL_FALSE);
    glGetHistogramParameteriv(GL_PROXY_HISTOGRAM, GL_HISTOGRAM_WIDTH, &v);
    check_int("proxy histogram of 64", 64, v);
    glHistogram(GL_HISTOGRAM, 3, GL_RGBA, GL_FALSE);
    check_error("histogram width 3: INVALID_VALUE", GL_INVALID_VALUE);
    glHistogram(GL_HISTOGRAM, 8, GL_INTENSITY, GL_FALSE);
    check_error("INTENSITY histogram: INVALID_ENUM", GL_INVALID_ENUM);
    glMinmax(GL_HISTOGRAM, GL_RGBA, GL_FALSE);
    check_error("Minmax(HISTOGRAM): INVALID_ENUM", GL_INVALID_ENUM);
    glGetMinmax(GL_MINMAX, GL_FALSE, GL_DEPTH_COMPONENT, GL_FLOAT, m);
    check_error("GetMinmax of DEPTH_COMPONENT: INVALID_ENUM", GL_INVALID_ENUM);

    /* A minmax sink draws nothing; GetMinmaxParameter. */
    glMinmax(GL_MINMAX, GL_RGBA, GL_TRUE);
    glEnable(GL_MINMAX);
    clear();
    draw_image();
    glDisable(GL_MINMAX);
    glReadPixels(1, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    check(px[0] == 0, "minmax sink: nothing drawn", "the clear color");
    glGetMinmaxParameteriv(GL_MINMAX, GL_MINMAX_FORMAT, &v);
    check_int("MINMAX_FORMAT", GL_RGBA, v);
}

/* ---------------------------------------------------------------- state */

static void test_state(void) {
    check_true("COLOR_TABLE initially off", !glIsEnabled(GL_COLOR_TABLE), "off");
    glEnable(GL_COLOR_TABLE);
    check_error("Enable(COLOR_TABLE): no error", GL_NO_ERROR);
    glPixelTransferf(GL_POST_CONVOLUTION_BLUE_SCALE, 3);
    const float sc[4] = {0.5f, 0.5f, 0.5f, 0.5f};
    glColorTableParameterfv(GL_COLOR_TABLE, GL_COLOR_TABLE_SCALE, sc);
    make_table(4);
    glColorTable(GL_COLOR_TABLE, GL_RGBA, 4, GL_RGBA, GL_FLOAT, table);
    glPushAttrib(GL_PIXEL_MODE_BIT);
    glDisable(GL_COLOR_TABLE);
    glPixelTransferf(GL_POST_CONVOLUTION_BLUE_SCALE, 1);
    glColorTableParameterfv(GL_COLOR_TABLE, GL_COLOR_TABLE_SCALE, table);
    glColorTable(GL_COLOR_TABLE, GL_RGBA, 2, GL_RGBA, GL_FLOAT, table);
    glPopAttrib();
    float v = 0, s[4];
    glGetFloatv(GL_POST_CONVOLUTION_BLUE_SCALE, &v);
    glGetColorTableParameterfv(GL_COLOR_TABLE, GL_COLOR_TABLE_SCALE, s);
    GLint w = 0;
    glGetColorTableParameteriv(GL_COLOR_TABLE, GL_COLOR_TABLE_WIDTH, &w);
    check(glIsEnabled(GL_COLOR_TABLE) && v == 3 && s[0] == 0.5f, "PopAttrib(PIXEL_MODE_BIT) restores enables, scales",
          "restored");
    check_int("the table itself is not attribute state (width stays 2)", 2, w);
    glDisable(GL_COLOR_TABLE);
    glPushAttrib(GL_ENABLE_BIT);
    glEnable(GL_HISTOGRAM);
    glPopAttrib();
    check_true("PopAttrib(ENABLE_BIT) restores HISTOGRAM", !glIsEnabled(GL_HISTOGRAM), "off");
    glPixelTransferf(GL_POST_CONVOLUTION_BLUE_SCALE, 1);
    const float unit[4] = {1, 1, 1, 1};
    glColorTableParameterfv(GL_COLOR_TABLE, GL_COLOR_TABLE_SCALE, unit);

    /* Display lists: compiled, executed by glCallList; a proxy and the Gets run at once. */
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glColorTable(GL_COLOR_TABLE, GL_RGB, 8, GL_RGBA, GL_FLOAT, table);
    glColorTable(GL_PROXY_COLOR_TABLE, GL_RGBA, 16, GL_RGBA, GL_FLOAT, NULL);
    glGetColorTableParameteriv(GL_COLOR_TABLE, GL_COLOR_TABLE_WIDTH, &w);
    glEndList();
    check_int("Get while compiling runs now (width still 2)", 2, w);
    glGetColorTableParameteriv(GL_PROXY_COLOR_TABLE, GL_COLOR_TABLE_WIDTH, &w);
    check_int("proxy while compiling runs now", 16, w);
    glCallList(list);
    glGetColorTableParameteriv(GL_COLOR_TABLE, GL_COLOR_TABLE_WIDTH, &w);
    check_int("ColorTable compiled, run by CallList", 8, w);
    glDeleteLists(list, 1);
}

int main(void) {
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    if (!check(ctx && OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H), "setup", "a current context"))
        return api_done();
    const char *ext = (const char *)glGetString(GL_EXTENSIONS);
    if (!ext || !strstr(ext, "GL_ARB_imaging ")) {
        check(0, "extension string lists GL_ARB_imaging", "listed");
        return api_done();
    }
    check(1, "extension string lists GL_ARB_imaging", "listed");
    pixel_ortho(W, H);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    make_image();
    test_color_tables();
    test_color_matrix();
    test_convolution();
    test_histogram_minmax();
    test_state();
    check_error("no stray error", GL_NO_ERROR);
    return api_done();
}
