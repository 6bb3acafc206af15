/* ARB_point_sprite / NV_point_sprite: the GL_POINT_SPRITE enable, GL_COORD_REPLACE per texture
 * unit through glTexEnv(GL_POINT_SPRITE, ...), their queries, errors, attribute groups
 * (POINT_BIT for everything, ENABLE_BIT for the enable) and display lists; rendering: a sprite
 * is the square of pixels whose centres lie in [x_w - size/2, x_w + size/2) x [y_w - size/2,
 * y_w + size/2) (antialiasing ignored), and with COORD_REPLACE each fragment's (s, t, r, q)
 * is (1/2 + (x_f + 1/2 - x_w) / size, 1/2 - (y_f + 1/2 - y_w) / size, 0, 1)
 * (ARB_point_sprite, section 3.3.1). Expected pixels are computed here from that formula on
 * NEAREST 8 x 8 textures whose texels are all distinct. NV_point_sprite's R mode (r = 0, the
 * vertex's s, or its r) is checked only where the extension is listed (Mesa 22.3 does not
 * list it). */
#define GL_GLEXT_PROTOTYPES
#include "check.h"
#include <GL/glext.h>

enum { W = 64, H = 64, TS = 8 };

static unsigned char texel_r(int i) { return (unsigned char)(10 + 30 * i); }
static unsigned char texel_g(int j) { return (unsigned char)(5 + 31 * j); }

static unsigned char px[W * H * 4];
static int clampi_(double v) { return v < 0 ? 0 : v > TS - 1 ? TS - 1 : (int)v; }

static void read_all(void) { glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, px); }
static const unsigned char *at(int x, int y) { return px + 4 * (y * W + x); }

/* Texel (i, j) of the 8 x 8 texture: red from the column, green from the row, blue 200. */
static void make_texture(void) {
    unsigned char img[TS * TS * 4];
    for (int j = 0; j < TS; j++)
        for (int i = 0; i < TS; i++) {
            unsigned char *p = img + 4 * (j * TS + i);
            p[0] = texel_r(i), p[1] = texel_g(j), p[2] = 200, p[3] = 255;
        }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, TS, TS, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

static void point_at(float x, float y) {
    glBegin(GL_POINTS);
    glTexCoord4f(0.3f, 0.6f, 0.0f, 1.0f);
    glVertex2f(x, y);
    glEnd();
}

/* Draw one sprite of `size` at window (xw, yw) on a cleared window and check every pixel:
 * inside the square the texel the formula gives (or, without replacement, the texel of
 * (0.3, 0.6)), outside the clear color. */
static void check_sprite(const char *what, float xw, float yw, float size, int replace) {
    glClear(GL_COLOR_BUFFER_BIT);
    glPointSize(size);
    point_at(xw, yw);
    read_all();
    int bad = 0, inside = 0, first = -1;
    double lo_x = xw - size / 2.0, hi_x = xw + size / 2.0, lo_y = yw - size / 2.0, hi_y = yw + size / 2.0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            double cx = x + 0.5, cy = y + 0.5;
            int in = cx >= lo_x && cx < hi_x && cy >= lo_y && cy < hi_y;
            unsigned char e[3] = {0, 0, 0};
            if (in) {
                double s = replace ? 0.5 + (x + 0.5 - xw) / size : 0.3;
                double t = replace ? 0.5 - (y + 0.5 - yw) / size : 0.6;
                int i = clampi_(floor(s * TS)), j = clampi_(floor(t * TS));
                e[0] = texel_r(i), e[1] = texel_g(j), e[2] = 200;
                inside++;
            }
            const unsigned char *p = at(x, y);
            if (p[0] != e[0] || p[1] != e[1] || p[2] != e[2]) {
                if (first < 0) first = y * W + x;
                bad++;
            }
        }
    check(bad == 0, N("%s: size %.2f at (%.2f, %.2f), %d pixels in the square", what, size, xw, yw, inside),
          "%d pixels differ, first at (%d, %d): (%d, %d, %d)", bad, first % W, first / W, first >= 0 ? px[4 * first] : 0,
          first >= 0 ? px[4 * first + 1] : 0, first >= 0 ? px[4 * first + 2] : 0);
}



int main(void) {
    static unsigned char buf[W * H * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H)) return 2;
    const char *ext = (const char *)glGetString(GL_EXTENSIONS);
    check_true("GL_ARB_point_sprite listed", strstr(ext, "GL_ARB_point_sprite ") != NULL, "listed");
    int nv = strstr(ext, "GL_NV_point_sprite ") != NULL;
    printf("GL_NV_point_sprite %s\n", nv ? "listed" : "not listed");
    pixel_ortho(W, H);
    glDisable(GL_DITHER);

    /* Initial state and queries. */
    GLint v = -1;
    GLboolean b = 1;
    check_int("POINT_SPRITE initially disabled", 0, glIsEnabled(GL_POINT_SPRITE_ARB));
    glGetBooleanv(GL_POINT_SPRITE_ARB, &b);
    check_int("glGetBooleanv(POINT_SPRITE) initially", 0, b);
    for (int u = 0; u < 4; u++) {
        glActiveTexture(GL_TEXTURE0 + u);
        v = -1;
        glGetTexEnviv(GL_POINT_SPRITE_ARB, GL_COORD_REPLACE_ARB, &v);
        check_int(N("COORD_REPLACE of unit %d initially", u), GL_FALSE, v);
    }
    check_error("initial queries", GL_NO_ERROR);
    glActiveTexture(GL_TEXTURE2);
    glTexEnvi(GL_POINT_SPRITE_ARB, GL_COORD_REPLACE_ARB, GL_TRUE);
    check_error("glTexEnvi(COORD_REPLACE, TRUE)", GL_NO_ERROR);
    GLfloat f = -1;
    glGetTexEnvfv(GL_POINT_SPRITE_ARB, GL_COORD_REPLACE_ARB, &f);
    check_near("glGetTexEnvfv(COORD_REPLACE) of unit 2", 1.0, f, 0);
    glActiveTexture(GL_TEXTURE1);
    glGetTexEnviv(GL_POINT_SPRITE_ARB, GL_COORD_REPLACE_ARB, &v);
    check_int("COORD_REPLACE is per unit (unit 1 still FALSE)", GL_FALSE, v);
    glActiveTexture(GL_TEXTURE2);
    glTexEnvf(GL_POINT_SPRITE_ARB, GL_COORD_REPLACE_ARB, 0.0f);
    glGetTexEnviv(GL_POINT_SPRITE_ARB, GL_COORD_REPLACE_ARB, &v);
    check_int("glTexEnvf(COORD_REPLACE, 0) clears it", GL_FALSE, v);
    check_error("after the COORD_REPLACE calls", GL_NO_ERROR);

    /* Errors. */
    glTexEnvi(GL_POINT_SPRITE_ARB, GL_COORD_REPLACE_ARB, 2);
    check_error("COORD_REPLACE 2: INVALID_VALUE", GL_INVALID_VALUE);
    glGetTexEnviv(GL_POINT_SPRITE_ARB, GL_COORD_REPLACE_ARB, &v);
    check_int("COORD_REPLACE unchanged by the error", GL_FALSE, v);
    glTexEnvi(GL_POINT_SPRITE_ARB, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    check_error("glTexEnv(POINT_SPRITE, TEXTURE_ENV_MODE): INVALID_ENUM", GL_INVALID_ENUM);
    glGetTexEnviv(GL_POINT_SPRITE_ARB, GL_TEXTURE_ENV_MODE, &v);
    check_error("glGetTexEnv(POINT_SPRITE, TEXTURE_ENV_MODE): INVALID_ENUM", GL_INVALID_ENUM);
    glTexEnvi(GL_TEXTURE_ENV, GL_COORD_REPLACE_ARB, GL_TRUE);
    check_error("glTexEnv(TEXTURE_ENV, COORD_REPLACE): INVALID_ENUM", GL_INVALID_ENUM);
    glBegin(GL_POINTS);
    glTexEnvi(GL_POINT_SPRITE_ARB, GL_COORD_REPLACE_ARB, GL_TRUE);
    glEnd();
    check_error("glTexEnv between glBegin and glEnd: INVALID_OPERATION", GL_INVALID_OPERATION);

    /* Attribute groups: POINT_BIT holds the enable and COORD_REPLACE, ENABLE_BIT the enable,
     * TEXTURE_BIT neither. */
    glActiveTexture(GL_TEXTURE0);
    glPushAttrib(GL_POINT_BIT);
    glEnable(GL_POINT_SPRITE_ARB);
    glTexEnvi(GL_POINT_SPRITE_ARB, GL_COORD_REPLACE_ARB, GL_TRUE);
    check_int("enabled", 1, glIsEnabled(GL_POINT_SPRITE_ARB));
    glPopAttrib();
    glGetTexEnviv(GL_POINT_SPRITE_ARB, GL_COORD_REPLACE_ARB, &v);
    check_int("POINT_BIT restores COORD_REPLACE", GL_FALSE, v);
    check_int("POINT_BIT restores the enable", 0, glIsEnabled(GL_POINT_SPRITE_ARB));
    glPushAttrib(GL_ENABLE_BIT);
    glEnable(GL_POINT_SPRITE_ARB);
    glTexEnvi(GL_POINT_SPRITE_ARB, GL_COORD_REPLACE_ARB, GL_TRUE);
    glPopAttrib();
    check_int("ENABLE_BIT restores the enable", 0, glIsEnabled(GL_POINT_SPRITE_ARB));
    glGetTexEnviv(GL_POINT_SPRITE_ARB, GL_COORD_REPLACE_ARB, &v);
    check_int("ENABLE_BIT keeps COORD_REPLACE", GL_TRUE, v);
    glPushAttrib(GL_TEXTURE_BIT);
    glTexEnvi(GL_POINT_SPRITE_ARB, GL_COORD_REPLACE_ARB, GL_FALSE);
    glPopAttrib();
    glGetTexEnviv(GL_POINT_SPRITE_ARB, GL_COORD_REPLACE_ARB, &v);
    check_int("TEXTURE_BIT does not restore COORD_REPLACE", GL_FALSE, v);
    check_error("attribute stacks", GL_NO_ERROR);

    /* Display lists: both commands are compiled, not executed. */
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glEnable(GL_POINT_SPRITE_ARB);
    glTexEnvi(GL_POINT_SPRITE_ARB, GL_COORD_REPLACE_ARB, GL_TRUE);
    glEndList();
    check_int("compiled glEnable not executed", 0, glIsEnabled(GL_POINT_SPRITE_ARB));
    glGetTexEnviv(GL_POINT_SPRITE_ARB, GL_COORD_REPLACE_ARB, &v);
    check_int("compiled glTexEnv not executed", GL_FALSE, v);
    glCallList(list);
    check_int("glCallList enables", 1, glIsEnabled(GL_POINT_SPRITE_ARB));
    glGetTexEnviv(GL_POINT_SPRITE_ARB, GL_COORD_REPLACE_ARB, &v);
    check_int("glCallList sets COORD_REPLACE", GL_TRUE, v);
    check_error("display list", GL_NO_ERROR);

    /* GL_POINT_SPRITE_COORD_ORIGIN is GL 2.0 (Mesa takes it from 2.0 on): in a 1.x context
     * it is an unknown pname. Only checked on a 1.x context. */
    const char *ver = (const char *)glGetString(GL_VERSION);
    if (ver[0] == '1') {
        glPointParameteri(GL_POINT_SPRITE_COORD_ORIGIN, GL_LOWER_LEFT);
        check_error("POINT_SPRITE_COORD_ORIGIN in GL 1.x: INVALID_ENUM", GL_INVALID_ENUM);
        glGetIntegerv(GL_POINT_SPRITE_COORD_ORIGIN, &v);
        check_error("glGet(POINT_SPRITE_COORD_ORIGIN) in GL 1.x: INVALID_ENUM", GL_INVALID_ENUM);
    }

    /* Rendering, COORD_REPLACE on unit 0. */
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    make_texture();
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glClearColor(0, 0, 0, 0);
    /* Texel-aligned: an 8-pixel sprite on a pixel corner maps pixel k to texel k. */
    check_sprite("aligned", 20.0f, 30.0f, 8.0f, 1);
    check_sprite("aligned, 16 pixels", 32.0f, 32.0f, 16.0f, 1);
    /* Off the grid, odd and fractional sizes (texel boundaries away from pixel centres). */
    check_sprite("offset", 21.3f, 17.7f, 8.0f, 1);
    check_sprite("fractional size", 30.2f, 30.6f, 10.5f, 1);
    check_sprite("odd size", 40.3f, 20.4f, 7.0f, 1);
    check_sprite("small", 10.1f, 50.9f, 3.25f, 1);
    /* The square's sides through pixel centres: left and bottom ones in, right and top out. */
    check_sprite("sides on centres", 40.0f, 20.0f, 7.0f, 1);
    /* POINT_SMOOTH is ignored with sprites: the same square, opaque. */
    glEnable(GL_POINT_SMOOTH);
    check_sprite("smooth ignored", 21.3f, 17.7f, 8.0f, 1);
    glDisable(GL_POINT_SMOOTH);
    /* COORD_REPLACE off: the vertex's coordinates on every fragment of the square. */
    glTexEnvi(GL_POINT_SPRITE_ARB, GL_COORD_REPLACE_ARB, GL_FALSE);
    check_sprite("no replacement", 30.2f, 30.6f, 10.5f, 0);
    /* Replacement on another unit than the one sampled changes nothing on unit 0. */
    glActiveTexture(GL_TEXTURE1);
    glTexEnvi(GL_POINT_SPRITE_ARB, GL_COORD_REPLACE_ARB, GL_TRUE);
    glActiveTexture(GL_TEXTURE0);
    check_sprite("replacement on unit 1 only", 30.2f, 30.6f, 10.5f, 0);
    glActiveTexture(GL_TEXTURE1);
    glTexEnvi(GL_POINT_SPRITE_ARB, GL_COORD_REPLACE_ARB, GL_FALSE);
    glActiveTexture(GL_TEXTURE0);
    glTexEnvi(GL_POINT_SPRITE_ARB, GL_COORD_REPLACE_ARB, GL_TRUE);

    /* Point parameters: the derived size (here size * sqrt(1 / 4) = 6 at distance 0 with
     * a = 4) is the sprite's side. */
    GLfloat att[3] = {4.0f, 0.0f, 0.0f};
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, att);
    glClear(GL_COLOR_BUFFER_BIT);
    glPointSize(12.0f);
    point_at(20.0f, 20.0f);
    read_all();
    int count = 0;
    for (int i = 0; i < W * H; i++) count += px[4 * i + 2] == 200;
    check_int("attenuated sprite: 6 x 6 pixels", 36, count);
    check_true("attenuated sprite: texel (0, 0) at its upper-left pixel",
               at(17, 22)[0] == texel_r(0) && at(17, 22)[1] == texel_g(0), "texel (0, 0)");
    att[0] = 1.0f;
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, att);

    /* Disabled again: an ordinary (rounded, vertex-texcoord) point. */
    glDisable(GL_POINT_SPRITE_ARB);
    check_sprite("sprite disabled", 20.0f, 30.0f, 8.0f, 0);

    /* Feedback reports the vertex's own texture coordinates (replacement is rasterization). */
    glEnable(GL_POINT_SPRITE_ARB);
    GLfloat fb[16];
    glFeedbackBuffer(16, GL_3D_COLOR_TEXTURE, fb);
    glRenderMode(GL_FEEDBACK);
    point_at(20.0f, 20.0f);
    GLint n = glRenderMode(GL_RENDER);
    check_int("feedback: one point (token + 3 + 4 + 4)", 12, n);
    check_true("feedback: the vertex's texture coordinates",
               n == 12 && fb[0] == GL_POINT_TOKEN && fabsf(fb[8] - 0.3f) < 1e-6f && fabsf(fb[9] - 0.6f) < 1e-6f &&
                   fb[10] == 0.0f && fb[11] == 1.0f,
               "(0.3, 0.6, 0, 1)");

    if (nv) {
        glGetIntegerv(GL_POINT_SPRITE_R_MODE_NV, &v);
        check_int("POINT_SPRITE_R_MODE_NV initially ZERO", GL_ZERO, v);
        glPointParameteri(GL_POINT_SPRITE_R_MODE_NV, GL_S);
        glGetIntegerv(GL_POINT_SPRITE_R_MODE_NV, &v);
        check_int("R mode S", GL_S, v);
        glPointParameteri(GL_POINT_SPRITE_R_MODE_NV, GL_T);
        check_error("R mode T: INVALID_VALUE", GL_INVALID_VALUE);
        glPushAttrib(GL_POINT_BIT);
        glPointParameteri(GL_POINT_SPRITE_R_MODE_NV, GL_R);
        glPopAttrib();
        glGetIntegerv(GL_POINT_SPRITE_R_MODE_NV, &v);
        check_int("POINT_BIT restores the R mode", GL_S, v);

        /* A 1 x 1 x 4 3D texture, slice k of color (60 k + 20, 0, 100): r selects the slice. */
        unsigned char vol[4 * 4];
        for (int k = 0; k < 4; k++) vol[4 * k] = (unsigned char)(60 * k + 20), vol[4 * k + 1] = 0, vol[4 * k + 2] = 100, vol[4 * k + 3] = 255;
        GLuint t3;
        glGenTextures(1, &t3);
        glBindTexture(GL_TEXTURE_3D, t3);
        glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA8, 1, 1, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, vol);
        glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glEnable(GL_TEXTURE_3D);
        const GLenum modes[3] = {GL_ZERO, GL_S, GL_R};
        const int slice[3] = {0, 1, 3}; /* r = 0, s = 0.3 (slice 1), r = 0.8 (slice 3) */
        for (int m = 0; m < 3; m++) {
            glPointParameteri(GL_POINT_SPRITE_R_MODE_NV, modes[m]);
            glClear(GL_COLOR_BUFFER_BIT);
            glPointSize(4.0f);
            glBegin(GL_POINTS);
            glTexCoord4f(0.3f, 0.6f, 0.8f, 1.0f);
            glVertex2f(20.0f, 20.0f);
            glEnd();
            read_all();
            check_int(N("R mode %d: slice %d", m, slice[m]), 60 * slice[m] + 20, at(19, 19)[0]);
        }
        glDisable(GL_TEXTURE_3D);
        glPointParameteri(GL_POINT_SPRITE_R_MODE_NV, GL_ZERO);
    } else {
        glGetIntegerv(GL_POINT_SPRITE_R_MODE_NV, &v);
        check_error("POINT_SPRITE_R_MODE_NV without NV_point_sprite: INVALID_ENUM", GL_INVALID_ENUM);
    }
    check_error("end", GL_NO_ERROR);
    OSMesaDestroyContext(ctx);
    return api_done();
}
