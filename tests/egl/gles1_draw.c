/* An OpenGL ES 1.1 program on a pbuffer, built against the system GLES/gl.h and EGL
 * headers and linked with -lEGL -lGLESv1_CM. It draws with fixed-point calls (glOrthox,
 * glTranslatex, glRotatex, glColor4x, GL_FIXED vertex and color arrays,
 * glPointSizePointerOES with GL_FIXED sizes) and compares every pixel with an f64
 * reference of the same fixed-point arithmetic: each shape's pixels are those whose
 * centres lie inside it (edges fall on integers or, after the rotation, within 1e-6 of
 * them, never near a centre), colours are the fixed values times 255 rounded.
 * It also draws three OES_draw_texture rectangles (crop rectangles scaled and mirrored,
 * an untextured one showing the unlit current color), in the same reference.
 * Then the ES errors: desktop-only commands and enums (src/context/es1.rs's tables, each
 * family rejected and its ES forms accepted), GL_FIXED accepted, ES strings, fixed-point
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

/* OES_draw_texture's commands are not exported by libGLESv1_CM: eglGetProcAddress. */
static PFNGLDRAWTEXIOESPROC p_glDrawTexiOES;
static PFNGLDRAWTEXFOESPROC p_glDrawTexfOES;
static PFNGLDRAWTEXXVOESPROC p_glDrawTexxvOES;
#define glDrawTexiOES p_glDrawTexiOES
#define glDrawTexfOES p_glDrawTexfOES
#define glDrawTexxvOES p_glDrawTexxvOES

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

/* The OES_draw_texture texture's texel (i, j), RGB (the test's 4x4 image). */
static const unsigned char *dt_texel(int i, int j) {
    static unsigned char t[3];
    t[0] = (unsigned char)(40 + 60 * i); t[1] = (unsigned char)(30 + 70 * j); t[2] = (unsigned char)(200 - 30 * i - 20 * j);
    return t;
}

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
    p_glDrawTexiOES = (PFNGLDRAWTEXIOESPROC)eglGetProcAddress("glDrawTexiOES");
    p_glDrawTexfOES = (PFNGLDRAWTEXFOESPROC)eglGetProcAddress("glDrawTexfOES");
    p_glDrawTexxvOES = (PFNGLDRAWTEXXVOESPROC)eglGetProcAddress("glDrawTexxvOES");
    if (!p_glDrawTexiOES || !p_glDrawTexfOES || !p_glDrawTexxvOES) { printf("no glDrawTex*OES\n"); return 2; }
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

    /* 5: OES_draw_texture. A 4x4 RGBA texture (texel (i, j) = dt_texel(i, j)), GL_NEAREST,
     * GL_REPLACE, drawn (a) by glDrawTexiOES at (44, 4) 16x16 with the crop rectangle
     * (1, 1, 2, 2): each of the inner 2x2 texels 8x8 pixels; (b) by glDrawTexxvOES at (48, 24)
     * 8x8 with (4, 0, -4, 4): the whole texture mirrored left-right, 2x2 pixels a texel;
     * (c) with texturing off and lighting on, by glDrawTexfOES at (0, 56) 8x8: the current
     * color, unlit. A modelview translation is in effect: DrawTex ignores it. */
    GLubyte dtex[4 * 4 * 4];
    for (int j = 0; j < 4; j++)
        for (int i = 0; i < 4; i++) {
            GLubyte *t = dtex + 4 * (4 * j + i);
            t[0] = (GLubyte)(40 + 60 * i); t[1] = (GLubyte)(30 + 70 * j); t[2] = (GLubyte)(200 - 30 * i - 20 * j); t[3] = 255;
        }
    GLuint tex2;
    glGenTextures(1, &tex2);
    glBindTexture(GL_TEXTURE_2D, tex2);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, dtex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    glPushMatrix();
    glTranslatex(FX(5), FX(7), 0);
    const GLint crop1[4] = {1, 1, 2, 2};
    glTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_CROP_RECT_OES, crop1);
    glDrawTexiOES(44, 4, 0, 16, 16);
    const GLint crop2[4] = {4, 0, -4, 4};
    glTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_CROP_RECT_OES, crop2);
    const GLfixed dt2[5] = {FX(48), FX(24), 0, FX(8), FX(8)};
    glDrawTexxvOES(dt2);
    glDisable(GL_TEXTURE_2D);
    const GLfixed col3[4] = {26214 /* 102/255 */, FX(1), 13107 /* 51/255 */, FX(1)};
    glColor4x(col3[0], col3[1], col3[2], col3[3]);
    glEnable(GL_LIGHTING);
    /* Mesa 22.3 draws with the current color last flushed from its vertex module (here the
     * points' white) unless something flushes it first, as this query does. */
    GLfixed cur[4];
    glGetFixedv(GL_CURRENT_COLOR, cur);
    glDrawTexfOES(0, 56, 0.5f, 8, 8);
    CHECK("glDrawTex*OES: no error", glGetError() == GL_NO_ERROR);
    CHECK("glDrawTex*OES: lighting still enabled", glIsEnabled(GL_LIGHTING));
    glDisable(GL_LIGHTING);
    glPopMatrix();
    GLint crop_back[4] = {0};
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_CROP_RECT_OES, crop_back);
    CHECK("GL_TEXTURE_CROP_RECT_OES reads back", crop_back[0] == 4 && crop_back[1] == 0 && crop_back[2] == -4 && crop_back[3] == 4);
    GLint vp_back[4] = {0};
    glGetIntegerv(GL_VIEWPORT, vp_back);
    CHECK("glDrawTex*OES: viewport restored", vp_back[0] == 0 && vp_back[2] == W && vp_back[3] == H);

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
            /* OES_draw_texture: s = (Ucr + (X - Xs) Wcr / Ws) / Wt, the texel floor(s Wt). */
            if (cx > 44 && cx < 60 && cy > 4 && cy < 20) {
                int ti = (int)floor(1 + (cx - 44) * 2 / 16), tj = (int)floor(1 + (cy - 4) * 2 / 16);
                memcpy(p, dt_texel(ti, tj), 3);
            }
            if (cx > 48 && cx < 56 && cy > 24 && cy < 32) {
                int ti = (int)floor(4 + (cx - 48) * -4 / 8), tj = (int)floor((cy - 24) * 4 / 8);
                memcpy(p, dt_texel(ti, tj), 3);
            }
            if (cx < 8 && cy > 56) {
                p[0] = to8(col3[0]); p[1] = to8(col3[1]); p[2] = to8(col3[2]);
            }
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

    /* ES 1.1's enum tables (src/context/es1.rs): desktop-only values INVALID_ENUM (or the
     * spec's INVALID_VALUE / INVALID_OPERATION), the ES forms accepted. */
    glGetError();
#define ERR(name, call, want)                                                   \
    do {                                                                        \
        call;                                                                   \
        GLenum e_ = glGetError();                                               \
        if (e_ != (want)) printf("  (%s: got 0x%x)\n", name, e_);               \
        CHECK(name, e_ == (want));                                              \
    } while (0)
    /* glEnable / glIsEnabled capabilities. */
    ERR("glEnable(GL_TEXTURE_1D) INVALID_ENUM", glEnable(0x0DE0), GL_INVALID_ENUM);
    ERR("glEnable(GL_TEXTURE_3D) INVALID_ENUM", glEnable(0x806F), GL_INVALID_ENUM);
    ERR("glEnable(GL_TEXTURE_GEN_S) INVALID_ENUM", glEnable(0x0C60), GL_INVALID_ENUM);
    ERR("glEnable(GL_LINE_STIPPLE) INVALID_ENUM", glEnable(0x0B24), GL_INVALID_ENUM);
    ERR("glEnable(GL_POLYGON_OFFSET_LINE) INVALID_ENUM", glEnable(0x2A02), GL_INVALID_ENUM);
    ERR("glDisable(GL_AUTO_NORMAL) INVALID_ENUM", glDisable(0x0D80), GL_INVALID_ENUM);
    ERR("glIsEnabled(GL_POLYGON_STIPPLE) INVALID_ENUM", glIsEnabled(0x0B42), GL_INVALID_ENUM);
    ERR("glEnable(GL_RESCALE_NORMAL) accepted", glEnable(GL_RESCALE_NORMAL), GL_NO_ERROR);
    ERR("glEnable(GL_POINT_SPRITE_OES) accepted", glEnable(GL_POINT_SPRITE_OES), GL_NO_ERROR);
    ERR("glEnable(GL_COLOR_LOGIC_OP) accepted", glEnable(GL_COLOR_LOGIC_OP), GL_NO_ERROR);
    CHECK("glIsEnabled(GL_RESCALE_NORMAL) true", glIsEnabled(GL_RESCALE_NORMAL) == GL_TRUE);
    glDisable(GL_RESCALE_NORMAL);
    glDisable(GL_POINT_SPRITE_OES);
    glDisable(GL_COLOR_LOGIC_OP);
    /* glGet of desktop-only names. */
    GLint gv[16];
    ERR("glGetIntegerv(GL_LIST_BASE) INVALID_ENUM", glGetIntegerv(0x0B32, gv), GL_INVALID_ENUM);
    ERR("glGetIntegerv(GL_POLYGON_MODE) INVALID_ENUM", glGetIntegerv(0x0B40, gv), GL_INVALID_ENUM);
    ERR("glGetIntegerv(GL_TEXTURE_BINDING_1D) INVALID_ENUM", glGetIntegerv(0x8068, gv), GL_INVALID_ENUM);
    ERR("glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE) INVALID_ENUM", glGetIntegerv(0x8073, gv), GL_INVALID_ENUM);
    ERR("glGetFloatv(GL_CURRENT_RASTER_POSITION) INVALID_ENUM", glGetFloatv(0x0B07, (GLfloat *)gv), GL_INVALID_ENUM);
    ERR("glGetFixedv(GL_ACCUM_RED_BITS) INVALID_ENUM", glGetFixedv(0x0D58, gv), GL_INVALID_ENUM);
    ERR("glGetIntegerv(GL_MAX_TEXTURE_UNITS) accepted", glGetIntegerv(GL_MAX_TEXTURE_UNITS, gv), GL_NO_ERROR);
    ERR("glGetIntegerv(GL_ALIASED_POINT_SIZE_RANGE) accepted", glGetIntegerv(GL_ALIASED_POINT_SIZE_RANGE, gv), GL_NO_ERROR);
    ERR("glGetIntegerv(GL_GENERATE_MIPMAP_HINT) accepted", glGetIntegerv(GL_GENERATE_MIPMAP_HINT, gv), GL_NO_ERROR);
    ERR("glGetBooleanv(GL_LIGHTING) accepted", glGetBooleanv(GL_LIGHTING, (GLboolean *)gv), GL_NO_ERROR);
    /* Primitives and index types. */
    static const GLubyte idx[4] = {0, 1, 2, 3};
    glVertexPointer(2, GL_FIXED, 0, quad);
    ERR("glDrawArrays(GL_QUADS) INVALID_ENUM", glDrawArrays(0x0007, 0, 4), GL_INVALID_ENUM);
    ERR("glDrawArrays(GL_QUAD_STRIP) INVALID_ENUM", glDrawArrays(0x0008, 0, 4), GL_INVALID_ENUM);
    ERR("glDrawArrays(GL_POLYGON) INVALID_ENUM", glDrawArrays(0x0009, 0, 4), GL_INVALID_ENUM);
    ERR("glDrawElements(GL_QUADS) INVALID_ENUM", glDrawElements(0x0007, 4, GL_UNSIGNED_BYTE, idx), GL_INVALID_ENUM);
    ERR("glDrawArrays(GL_TRIANGLE_FAN) accepted", glDrawArrays(GL_TRIANGLE_FAN, 0, 4), GL_NO_ERROR);
    ERR("glDrawElements(GL_LINE_LOOP, GL_UNSIGNED_BYTE) accepted", glDrawElements(GL_LINE_LOOP, 4, GL_UNSIGNED_BYTE, idx), GL_NO_ERROR);
    /* Texture targets, images and parameters. */
    static const GLubyte texel[16] = {0};
    ERR("glBindTexture(GL_TEXTURE_1D) INVALID_ENUM", glBindTexture(0x0DE0, tex), GL_INVALID_ENUM);
    ERR("glTexImage2D(internal GL_RGBA8) INVALID_VALUE", glTexImage2D(GL_TEXTURE_2D, 0, 0x8058, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel), GL_INVALID_VALUE);
    ERR("glTexImage2D(internal RGB, format RGBA) INVALID_OPERATION", glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel), GL_INVALID_OPERATION);
    ERR("glTexImage2D(RGBA, UNSIGNED_SHORT_5_6_5) INVALID_OPERATION", glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, texel), GL_INVALID_OPERATION);
    /* Format GL_BGR is no ES format (INVALID_ENUM) and differs from the internal format
     * (INVALID_OPERATION): either error may be the one recorded (2.5). */
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 1, 1, 0, 0x80E0, GL_UNSIGNED_BYTE, texel);
    GLenum bgr_err = glGetError();
    CHECK("glTexImage2D(internal RGB, format GL_BGR) INVALID_ENUM or INVALID_OPERATION",
          bgr_err == GL_INVALID_ENUM || bgr_err == GL_INVALID_OPERATION);
    ERR("glTexImage2D(type GL_UNSIGNED_INT) INVALID_ENUM", glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_INT, texel), GL_INVALID_ENUM);
    ERR("glTexImage2D(internal = format = PALETTE4_RGB8) INVALID_VALUE", glTexImage2D(GL_TEXTURE_2D, 0, GL_PALETTE4_RGB8_OES, 1, 1, 0, GL_PALETTE4_RGB8_OES, GL_UNSIGNED_BYTE, texel), GL_INVALID_VALUE);
    ERR("glTexImage2D(GL_PROXY_TEXTURE_2D) INVALID_ENUM", glTexImage2D(0x8064, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel), GL_INVALID_ENUM);
    ERR("glTexImage2D(LUMINANCE_ALPHA) accepted", glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE_ALPHA, 1, 1, 0, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, texel), GL_NO_ERROR);
    ERR("glTexImage2D(RGB, 5_6_5) accepted", glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 1, 1, 0, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, texel), GL_NO_ERROR);
    ERR("glTexImage2D(RGBA, 4_4_4_4) accepted", glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4, texel), GL_NO_ERROR);
    ERR("glTexSubImage2D(format GL_BGR) INVALID_ENUM", glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, 0x80E0, GL_UNSIGNED_BYTE, texel), GL_INVALID_ENUM);
    ERR("glCopyTexImage2D(internal GL_RGB8) INVALID_VALUE", glCopyTexImage2D(GL_TEXTURE_2D, 0, 0x8051, 0, 0, 1, 1, 0), GL_INVALID_VALUE);
    ERR("glCopyTexImage2D(GL_RGB) accepted", glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 0, 0, 1, 1, 0), GL_NO_ERROR);
    ERR("glTexParameteri(WRAP_S, GL_CLAMP) INVALID_ENUM", glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, 0x2900), GL_INVALID_ENUM);
    ERR("glTexParameteri(WRAP_S, GL_CLAMP_TO_BORDER) INVALID_ENUM", glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, 0x812D), GL_INVALID_ENUM);
    ERR("glTexParameterf(GL_TEXTURE_PRIORITY) INVALID_ENUM", glTexParameterf(GL_TEXTURE_2D, 0x8066, 1.0f), GL_INVALID_ENUM);
    ERR("glTexParameteri(GL_TEXTURE_MAX_LEVEL) INVALID_ENUM", glTexParameteri(GL_TEXTURE_2D, 0x813D, 2), GL_INVALID_ENUM);
    ERR("glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_R) INVALID_ENUM", glTexParameteri(GL_TEXTURE_2D, 0x8072, GL_REPEAT), GL_INVALID_ENUM);
    ERR("glGetTexParameteriv(GL_TEXTURE_BORDER_COLOR) INVALID_ENUM", glGetTexParameteriv(GL_TEXTURE_2D, 0x1004, gv), GL_INVALID_ENUM);
    ERR("glTexParameteri(WRAP_T, CLAMP_TO_EDGE) accepted", glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE), GL_NO_ERROR);
    ERR("glTexParameteri(GL_GENERATE_MIPMAP) accepted", glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_FALSE), GL_NO_ERROR);
    ERR("glTexEnvf(GL_TEXTURE_FILTER_CONTROL, LOD_BIAS) INVALID_ENUM", glTexEnvf(0x8500, 0x8501, 0.5f), GL_INVALID_ENUM);
    ERR("glTexEnvi(GL_POINT_SPRITE_OES, COORD_REPLACE) accepted", glTexEnvi(GL_POINT_SPRITE_OES, GL_COORD_REPLACE_OES, GL_FALSE), GL_NO_ERROR);
    /* Hints, light model, fog, matrix mode, pixel store, read pixels. */
    ERR("glHint(GL_TEXTURE_COMPRESSION_HINT) INVALID_ENUM", glHint(0x84EF, GL_NICEST), GL_INVALID_ENUM);
    ERR("glHint(GL_GENERATE_MIPMAP_HINT) accepted", glHint(GL_GENERATE_MIPMAP_HINT, GL_NICEST), GL_NO_ERROR);
    ERR("glLightModelf(GL_LIGHT_MODEL_LOCAL_VIEWER) INVALID_ENUM", glLightModelf(0x0B51, 1.0f), GL_INVALID_ENUM);
    ERR("glLightModelf(GL_LIGHT_MODEL_COLOR_CONTROL) INVALID_ENUM", glLightModelf(0x81F8, (GLfloat)0x81FA), GL_INVALID_ENUM);
    ERR("glLightModelx(GL_LIGHT_MODEL_TWO_SIDE) accepted", glLightModelx(GL_LIGHT_MODEL_TWO_SIDE, 0), GL_NO_ERROR);
    ERR("glFogf(GL_FOG_COORD_SRC) INVALID_ENUM", glFogf(0x8450, (GLfloat)0x8451), GL_INVALID_ENUM);
    ERR("glFogf(GL_FOG_INDEX) INVALID_ENUM", glFogf(0x0B61, 1.0f), GL_INVALID_ENUM);
    ERR("glMatrixMode(GL_COLOR) INVALID_ENUM", glMatrixMode(0x1800), GL_INVALID_ENUM);
    glMatrixMode(GL_MODELVIEW);
    ERR("glPixelStorei(GL_UNPACK_ROW_LENGTH) INVALID_ENUM", glPixelStorei(0x0CF2, 4), GL_INVALID_ENUM);
    ERR("glPixelStorei(GL_PACK_ALIGNMENT) accepted", glPixelStorei(GL_PACK_ALIGNMENT, 4), GL_NO_ERROR);
    GLubyte rp[16];
    ERR("glReadPixels(GL_DEPTH_COMPONENT) INVALID_ENUM", glReadPixels(0, 0, 1, 1, 0x1902, GL_FLOAT, rp), GL_INVALID_ENUM);
    /* Only GL_RGBA / GL_UNSIGNED_BYTE and the OES_read_format pair (4.3.1). */
    GLint rf = 0, rt = 0;
    glGetIntegerv(GL_IMPLEMENTATION_COLOR_READ_FORMAT_OES, &rf);
    glGetIntegerv(GL_IMPLEMENTATION_COLOR_READ_TYPE_OES, &rt);
    printf("read format pair 0x%x 0x%x\n", rf, rt);
    ERR("glReadPixels(GL_RGB, UNSIGNED_BYTE) INVALID_OPERATION unless the read pair",
        glReadPixels(0, 0, 1, 1, GL_RGB, GL_UNSIGNED_BYTE, rp),
        rf == GL_RGB && rt == GL_UNSIGNED_BYTE ? GL_NO_ERROR : GL_INVALID_OPERATION);
    ERR("glReadPixels(GL_LUMINANCE) INVALID_ENUM", glReadPixels(0, 0, 1, 1, GL_LUMINANCE, GL_UNSIGNED_BYTE, rp), GL_INVALID_ENUM);
    ERR("glReadPixels(GL_RGBA, UNSIGNED_BYTE) accepted", glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, rp), GL_NO_ERROR);
    /* OES_draw_texture errors. */
    ERR("glDrawTexiOES(width 0) INVALID_VALUE", glDrawTexiOES(0, 0, 0, 0, 8), GL_INVALID_VALUE);
    ERR("glDrawTexfOES(height -1) INVALID_VALUE", glDrawTexfOES(0, 0, 0, 8, -1), GL_INVALID_VALUE);
    ERR("glTexParameteri(GL_TEXTURE_CROP_RECT_OES) (a vector) INVALID_ENUM", glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_CROP_RECT_OES, 1), GL_INVALID_ENUM);
    CHECK("GL_OES_draw_texture listed", strstr(ext, "GL_OES_draw_texture") != NULL);
    /* glPolygonMode does not exist in ES (a desktop-only entry point). */
    void (*polygon_mode)(GLenum, GLenum) = (void (*)(GLenum, GLenum))eglGetProcAddress("glPolygonMode");
    if (polygon_mode) polygon_mode(GL_FRONT_AND_BACK, 0x1B01 /* GL_LINE */);
    CHECK("glPolygonMode (desktop-only) INVALID_OPERATION", polygon_mode && glGetError() == GL_INVALID_OPERATION);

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
