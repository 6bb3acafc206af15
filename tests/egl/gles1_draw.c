/* An OpenGL ES 1.1 program on a pbuffer, built against the system GLES/gl.h and EGL
 * headers and linked with -lEGL -lGLESv1_CM. It draws with fixed-point calls (glOrthox,
 * glTranslatex, glRotatex, glColor4x, GL_FIXED vertex and color arrays,
 * glPointSizePointerOES with GL_FIXED sizes) and compares every pixel with an f64
 * reference of the same fixed-point arithmetic: each shape's pixels are those whose
 * centres lie inside it (edges fall on integers or, after the rotation, within 1e-6 of
 * them, never near a centre), colours are the fixed values times 255 rounded.
 * Then the ES errors: desktop-only enums, GL_FIXED accepted, ES strings, fixed-point
 * queries. Prints "check NAME ok|FAIL", "exact P% within1 P% maxdiff D" and writes the
 * image (u32 w, u32 h, RGBA rows) to argv[1] if given.
 *
 * Usage: gles1_draw [out.rgba] */
#include <EGL/egl.h>
#include <GLES/gl.h>
#include <GLES/glext.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define W 64
#define H 64
static int failures;
#define CHECK(name, cond)                                                   \
    do {                                                                    \
        int ok_ = (cond);                                                   \
        printf("check %s %s\n", name, ok_ ? "ok" : "FAIL");                 \
        if (!ok_) failures++;                                               \
    } while (0)

#define FX(v) ((GLfixed)((v) * 65536))

/* The reference of one shape: an axis-aligned or rotated rectangle given by its four
 * window-space corners (convex, counter-clockwise), or a square point. */
static int inside(const double (*p)[2], int n, double x, double y) {
    for (int i = 0; i < n; i++) {
        const double *a = p[i], *b = p[(i + 1) % n];
        if ((b[0] - a[0]) * (y - a[1]) - (b[1] - a[1]) * (x - a[0]) < 0) return 0;
    }
    return 1;
}

static unsigned char to8(GLfixed c) { return (unsigned char)floor(c / 65536.0 * 255.0 + 0.5); }

int main(int argc, char **argv) {
    EGLDisplay d = eglGetDisplay(EGL_DEFAULT_DISPLAY);
    EGLint maj, min;
    if (!eglInitialize(d, &maj, &min)) { printf("eglInitialize failed\n"); return 2; }
    const EGLint want[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_ES_BIT,
                           EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_NONE};
    EGLConfig cfg; EGLint n = 0;
    if (!eglChooseConfig(d, want, &cfg, 1, &n) || n < 1) { printf("no ES config\n"); return 2; }
    const EGLint pb[] = {EGL_WIDTH, W, EGL_HEIGHT, H, EGL_NONE};
    EGLSurface s = eglCreatePbufferSurface(d, cfg, pb);
    eglBindAPI(EGL_OPENGL_ES_API);
    const EGLint ca[] = {EGL_CONTEXT_CLIENT_VERSION, 1, EGL_NONE};
    EGLContext c = eglCreateContext(d, cfg, EGL_NO_CONTEXT, ca);
    if (c == EGL_NO_CONTEXT || !eglMakeCurrent(d, s, s, c)) { printf("no ES 1 context (0x%x)\n", eglGetError()); return 2; }
    printf("renderer %s\nversion %s\n", glGetString(GL_RENDERER), glGetString(GL_VERSION));
    CHECK("GL_VERSION is OpenGL ES-CM 1.1", strncmp((const char *)glGetString(GL_VERSION), "OpenGL ES-CM 1.1", 16) == 0);
    const char *ext = (const char *)glGetString(GL_EXTENSIONS);
    CHECK("GL_OES_fixed_point listed", strstr(ext, "GL_OES_fixed_point ") != NULL);
    CHECK("GL_OES_point_size_array listed", strstr(ext, "GL_OES_point_size_array") != NULL);
    CHECK("no desktop names listed", strstr(ext, "GL_ARB_") == NULL);

    glViewport(0, 0, W, H);
    glDisable(GL_DITHER);
    glClearColorx(0, 0, 0, FX(1));
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrthox(0, FX(W), 0, FX(H), FX(-1), FX(1));
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    /* 1: a 16x16 quad of GL_FIXED vertices at (8,8), colour by glColor4x. */
    static const GLfixed quad[] = {0, 0, FX(16), 0, 0, FX(16), FX(16), FX(16)};
    const GLfixed col1[4] = {FX(1), 13107 /* 51/255 */, 39321 /* 153/255 */, FX(1)};
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(2, GL_FIXED, 0, quad);
    glPushMatrix();
    glTranslatex(FX(8), FX(8), 0);
    glColor4x(col1[0], col1[1], col1[2], col1[3]);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    glPopMatrix();

    /* 2: a 16x8 quad rotated by 90 degrees about (40,8), colour from a GL_FIXED array. */
    static const GLfixed quad2[] = {0, 0, FX(16), 0, 0, FX(8), FX(16), FX(8)};
    const GLfixed green[4] = {0, FX(1), 26214 /* 102/255 */, FX(1)};
    GLfixed cols[16];
    for (int i = 0; i < 4; i++) memcpy(cols + 4 * i, green, sizeof green);
    glPushMatrix();
    glTranslatex(FX(40), FX(8), 0);
    glRotatex(FX(90), 0, 0, FX(1));
    glVertexPointer(2, GL_FIXED, 0, quad2);
    glEnableClientState(GL_COLOR_ARRAY);
    glColorPointer(4, GL_FIXED, 0, cols);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    glDisableClientState(GL_COLOR_ARRAY);
    glPopMatrix();

    /* 3: two points with GL_FIXED sizes 4 and 8 from the point size array. */
    static const GLfixed pts[] = {FX(16), FX(48), FX(48), FX(48)};
    static const GLfixed sizes[] = {FX(4), FX(8)};
    glColor4x(FX(1), FX(1), FX(1), FX(1));
    glVertexPointer(2, GL_FIXED, 0, pts);
    glEnableClientState(GL_POINT_SIZE_ARRAY_OES);
    glPointSizePointerOES(GL_FIXED, 0, sizes);
    glDrawArrays(GL_POINTS, 0, 2);
    glDisableClientState(GL_POINT_SIZE_ARRAY_OES);
    /* 4: a 4x4 OES_compressed_paletted_texture (PALETTE4_RGB8, 3 levels: 4x4, 2x2, 1x1)
     * on a 16x16 quad at (24,28), GL_NEAREST, GL_REPLACE: each texel 4x4 pixels. */
    static unsigned char pal[16 * 3 + 8 + 2 + 1];
    for (int i = 0; i < 16; i++) { pal[3 * i] = 16 * i; pal[3 * i + 1] = 255 - 16 * i; pal[3 * i + 2] = (i * 73) & 255; }
    for (int k = 0; k < 8; k++) pal[48 + k] = (unsigned char)(((2 * k) % 16) << 4 | ((2 * k + 5) % 16));
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexParameterx(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameterx(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glCompressedTexImage2D(GL_TEXTURE_2D, -2, GL_PALETTE4_RGB8_OES, 4, 4, 0, sizeof pal, pal);
    CHECK("paletted upload (3 levels): no error", glGetError() == GL_NO_ERROR);
    glTexEnvx(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    static const GLfixed tq[] = {FX(24), FX(28), FX(40), FX(28), FX(24), FX(44), FX(40), FX(44)};
    static const GLfixed tc[] = {0, 0, FX(1), 0, 0, FX(1), FX(1), FX(1)};
    glVertexPointer(2, GL_FIXED, 0, tq);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glTexCoordPointer(2, GL_FIXED, 0, tc);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    glDisable(GL_TEXTURE_2D);
    CHECK("draws: no error", glGetError() == GL_NO_ERROR);

    static unsigned char img[W * H * 4], ref[W * H * 4];
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, img);

    /* The f64 reference. Quad 2: corners (x, y) -> (40 + x cos - y sin, 8 + x sin + y cos)
     * with the angle as glRotatex gets it (90.0 exactly). */
    double q1[4][2] = {{8, 8}, {24, 8}, {24, 24}, {8, 24}};
    double a = 90.0 * M_PI / 180.0, cs = cos(a), sn = sin(a), q2[4][2];
    const double c2[4][2] = {{0, 0}, {16, 0}, {16, 8}, {0, 8}};
    for (int i = 0; i < 4; i++) {
        q2[i][0] = 40 + c2[i][0] * cs - c2[i][1] * sn;
        q2[i][1] = 8 + c2[i][0] * sn + c2[i][1] * cs;
    }
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            unsigned char *p = ref + 4 * (y * W + x);
            double cx = x + 0.5, cy = y + 0.5;
            const GLfixed *col = NULL;
            static const GLfixed white[4] = {FX(1), FX(1), FX(1), FX(1)};
            if (inside((const double (*)[2])q1, 4, cx, cy)) col = col1;
            if (inside((const double (*)[2])q2, 4, cx, cy)) col = green;
            /* An aliased point of even size s at (px, py) covers the s x s pixels whose
             * centres are within s/2 of it on each axis (3.3). */
            if (fabs(cx - 16) < 2 && fabs(cy - 48) < 2) col = white;
            if (fabs(cx - 48) < 4 && fabs(cy - 48) < 4) col = white;
            p[0] = col ? to8(col[0]) : 0;
            p[1] = col ? to8(col[1]) : 0;
            p[2] = col ? to8(col[2]) : 0;
            p[3] = 255;
            if (cx > 24 && cx < 40 && cy > 28 && cy < 44) {
                /* Texel (i, j) = palette[index j * 4 + i], indices high nibble first. */
                int i = (int)floor((cx - 24) / 16 * 4), j = (int)floor((cy - 28) / 16 * 4), t = j * 4 + i;
                int idx = t % 2 ? pal[48 + t / 2] & 15 : pal[48 + t / 2] >> 4;
                memcpy(p, pal + 3 * idx, 3);
            }
        }
    int exact = 0, within1 = 0, maxdiff = 0;
    for (int i = 0; i < W * H; i++) {
        int m = 0;
        for (int k = 0; k < 3; k++) {
            int dd = abs(img[4 * i + k] - ref[4 * i + k]);
            if (dd > m) m = dd;
        }
        exact += m == 0;
        within1 += m <= 1;
        if (m > maxdiff) maxdiff = m;
    }
    printf("vs f64 reference: exact %.2f%% within1 %.2f%% maxdiff %d\n", 100.0 * exact / (W * H),
           100.0 * within1 / (W * H), maxdiff);
    /* Measured: 100% exact on softgl and on Mesa's llvmpipe (the images are equal). */
    CHECK("image equals the f64 reference within 1", within1 == W * H);

    /* Errors and queries of ES 1.1. */
    GLfixed fv[16];
    glGetFixedv(GL_MATRIX_MODE, fv);
    /* Mesa converts enums as integers too (i << 16). */
    CHECK("glGetFixedv(GL_MATRIX_MODE) = GL_MODELVIEW << 16", fv[0] == GL_MODELVIEW << 16);
    glGetFixedv(GL_COLOR_CLEAR_VALUE, fv);
    CHECK("glGetFixedv(GL_COLOR_CLEAR_VALUE) alpha 1.0", fv[3] == FX(1) && fv[0] == 0);
    glLineWidthx(FX(2));
    glGetFixedv(GL_LINE_WIDTH, fv);
    CHECK("glLineWidthx(2) reads back 2.0 fixed", fv[0] == FX(2));
    glGetFixedv(GL_MAX_LIGHTS, fv);
    CHECK("glGetFixedv(GL_MAX_LIGHTS) = 8 << 16", fv[0] == FX(8));
    GLint iv[2];
    glGetIntegerv(GL_IMPLEMENTATION_COLOR_READ_FORMAT_OES, iv);
    glGetIntegerv(GL_IMPLEMENTATION_COLOR_READ_TYPE_OES, iv + 1);
    CHECK("OES_read_format: a valid RGBA/RGB pair", (iv[0] == GL_RGBA || iv[0] == GL_RGB || iv[0] == GL_BGRA_EXT) && iv[1] != 0);
    CHECK("no error from the queries", glGetError() == GL_NO_ERROR);
    glVertexPointer(2, 0x140A /* GL_DOUBLE */, 0, quad);
    CHECK("glVertexPointer(GL_DOUBLE) INVALID_ENUM", glGetError() == GL_INVALID_ENUM);
    glVertexPointer(2, GL_FIXED, 0, quad);
    CHECK("glVertexPointer(GL_FIXED) accepted", glGetError() == GL_NO_ERROR);
    glColorPointer(3, GL_FIXED, 0, cols);
    CHECK("glColorPointer(size 3) INVALID_VALUE", glGetError() == GL_INVALID_VALUE);
    glPointSizePointerOES(GL_SHORT, 0, sizes);
    CHECK("glPointSizePointerOES(GL_SHORT) INVALID_ENUM", glGetError() == GL_INVALID_ENUM);
    GLfloat eq[4] = {1, 0, 0, -2}, back[4] = {0};
    glClipPlanef(GL_CLIP_PLANE0, eq);
    glGetClipPlanef(GL_CLIP_PLANE0, back);
    CHECK("glClipPlanef/glGetClipPlanef round trip", back[0] == 1 && back[3] == -2);
    GLfixed bx[4];
    glGetClipPlanex(GL_CLIP_PLANE0, bx);
    CHECK("glGetClipPlanex", bx[0] == FX(1) && bx[3] == FX(-2));
    glGetClipPlanex(GL_CLIP_PLANE0 + 6, bx);
    /* ES 1.1 2.11; Mesa 22.3 sets no error here (the one check it fails). */
    CHECK("glGetClipPlanex(bad plane) INVALID_ENUM", glGetError() == GL_INVALID_ENUM);
    glTexEnvx(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
    GLfixed mode = 0;
    glGetTexEnvxv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &mode);
    CHECK("glTexEnvx(GL_DECAL) enum unscaled", mode == GL_DECAL && glGetError() == GL_NO_ERROR);
    glFogx(GL_FOG_MODE, GL_LINEAR);
    glFogx(GL_FOG_END, FX(3));
    GLfloat fend = 0;
    glGetFloatv(GL_FOG_END, &fend);
    GLint fmode = 0;
    glGetIntegerv(GL_FOG_MODE, &fmode);
    CHECK("glFogx: mode unscaled, end scaled", fmode == GL_LINEAR && fend == 3.0f);

    glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_PALETTE4_RGB8_OES, 4, 4, 0, sizeof pal - 1, pal);
    CHECK("paletted: wrong imageSize INVALID_VALUE", glGetError() == GL_INVALID_VALUE);
    glCompressedTexImage2D(GL_TEXTURE_2D, 1, GL_PALETTE4_RGB8_OES, 2, 2, 0, 16 * 3 + 2, pal);
    CHECK("paletted: level 1 INVALID_VALUE", glGetError() == GL_INVALID_VALUE);
    glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 4, 4, GL_PALETTE4_RGB8_OES, 16 * 3 + 8, pal);
    /* The extension says INVALID_OPERATION; Mesa 22.3 sets another error. */
    CHECK("paletted: glCompressedTexSubImage2D INVALID_OPERATION", glGetError() == GL_INVALID_OPERATION);
    GLint nf = 0;
    glGetIntegerv(GL_NUM_COMPRESSED_TEXTURE_FORMATS, &nf);
    CHECK("GL_NUM_COMPRESSED_TEXTURE_FORMATS >= 10", nf >= 10);
    CHECK("GL_OES_compressed_paletted_texture listed", strstr(ext, "GL_OES_compressed_paletted_texture") != NULL);

    /* A desktop-only command reached through eglGetProcAddress: Mesa's ES dispatch makes
     * it a no-op with GL_INVALID_OPERATION. */
    void (*begin)(GLenum) = (void (*)(GLenum))eglGetProcAddress("glBegin");
    GLboolean (*is_list)(GLuint) = (GLboolean (*)(GLuint))eglGetProcAddress("glIsList");
    glGetError();
    if (begin) begin(GL_POINTS);
    CHECK("glBegin (desktop-only) INVALID_OPERATION", begin && glGetError() == GL_INVALID_OPERATION);
    CHECK("glIsList (desktop-only) INVALID_OPERATION", is_list && !is_list(1) && glGetError() == GL_INVALID_OPERATION);
    /* An OpenGL alias of an ES command shares its dispatch slot in Mesa: it works. */
    void (*active_arb)(GLenum) = (void (*)(GLenum))eglGetProcAddress("glActiveTextureARB");
    if (active_arb) active_arb(GL_TEXTURE0);
    CHECK("glActiveTextureARB (alias of an ES command) works", active_arb && glGetError() == GL_NO_ERROR);
    glClear(GL_COLOR_BUFFER_BIT);
    CHECK("glClear still works after them", glGetError() == GL_NO_ERROR);

    if (argc > 1) {
        FILE *f = fopen(argv[1], "wb");
        uint32_t wh[2] = {W, H};
        fwrite(wh, 4, 2, f);
        for (int y = H - 1; y >= 0; y--) fwrite(img + 4 * y * W, 4, W, f);
        fclose(f);
    }
    eglMakeCurrent(d, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(d, c);
    eglTerminate(d);
    printf("failures %d\n", failures);
    return failures != 0;
}
