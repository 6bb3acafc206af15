/* EXT_texture_swizzle / ARB_texture_swizzle: GL_TEXTURE_SWIZZLE_R/G/B/A and _RGBA texture
 * parameters (GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA, GL_ZERO, GL_ONE; anything else
 * GL_INVALID_ENUM), per texture object, saved by glPushAttrib(GL_TEXTURE_BIT), compiled into
 * display lists; each sampled texel's R, G, B, A after its base-format expansion (and the
 * border color, and a depth texture's DEPTH_TEXTURE_MODE expansion) come from the named
 * components. Expected pixels: the texel values set here, swizzled by hand, under REPLACE. */
#define GL_GLEXT_PROTOTYPES
#include "check.h"
#include <GL/glext.h>

enum { W = 32, H = 32 };

static unsigned char px[W * H * 4];

static void draw_quad(void) {
    glBegin(GL_QUADS);
    glTexCoord3f(0.25f, 0.25f, 0.5f), glVertex2f(0, 0);
    glTexCoord3f(0.75f, 0.25f, 0.5f), glVertex2f(W, 0);
    glTexCoord3f(0.75f, 0.75f, 0.5f), glVertex2f(W, H);
    glTexCoord3f(0.25f, 0.75f, 0.5f), glVertex2f(0, H);
    glEnd();
}

/* Draw and compare the centre pixel with `e` (+-1). */
static void expect(const char *name, const int e[4]) {
    glClear(GL_COLOR_BUFFER_BIT);
    draw_quad();
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, px);
    const unsigned char *p = px + 4 * ((H / 2) * W + W / 2);
    int ok = 1;
    for (int i = 0; i < 4; i++) ok &= abs(p[i] - e[i]) <= 1;
    check(ok, name, "expected (%d, %d, %d, %d), got (%d, %d, %d, %d)", e[0], e[1], e[2], e[3], p[0], p[1], p[2], p[3]);
}

static int comp(GLenum s, const int c[4]) {
    switch (s) {
    case GL_RED: return c[0];
    case GL_GREEN: return c[1];
    case GL_BLUE: return c[2];
    case GL_ALPHA: return c[3];
    case GL_ZERO: return 0;
    default: return 255;
    }
}

int main(void) {
    static unsigned char buf[W * H * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H)) return 2;
    const char *ext = (const char *)glGetString(GL_EXTENSIONS);
    check_true("GL_EXT_texture_swizzle listed", strstr(ext, "GL_EXT_texture_swizzle ") != NULL, "listed");
    check_true("GL_ARB_texture_swizzle listed", strstr(ext, "GL_ARB_texture_swizzle ") != NULL, "listed");
    pixel_ortho(W, H);
    glDisable(GL_DITHER);
    glClearColor(0, 0, 0, 0);

    GLuint t[2];
    glGenTextures(2, t);
    glBindTexture(GL_TEXTURE_2D, t[0]);
    GLint v[4] = {-1, -1, -1, -1};
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_RGBA_EXT, v);
    check_true("initial swizzle RGBA", v[0] == GL_RED && v[1] == GL_GREEN && v[2] == GL_BLUE && v[3] == GL_ALPHA,
               "(RED, GREEN, BLUE, ALPHA)");
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_G_EXT, GL_ONE);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_G_EXT, v);
    check_int("SWIZZLE_G set to ONE", GL_ONE, v[0]);
    GLfloat f = 0;
    glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_G_EXT, &f);
    check_int("glGetTexParameterfv(SWIZZLE_G)", GL_ONE, (int)f);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_B_EXT, GL_RGBA);
    check_error("SWIZZLE_B RGBA: INVALID_ENUM", GL_INVALID_ENUM);
    GLint bad[4] = {GL_ALPHA, GL_BLUE, GL_LUMINANCE, GL_RED};
    glTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_RGBA_EXT, bad);
    check_error("SWIZZLE_RGBA with LUMINANCE: INVALID_ENUM", GL_INVALID_ENUM);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_RGBA_EXT, v);
    check_true("failed SWIZZLE_RGBA changes nothing (a command with an error has no effect; Mesa sets the components before the bad one)", v[0] == GL_RED && v[1] == GL_ONE && v[2] == GL_BLUE && v[3] == GL_ALPHA,
               "(RED, ONE, BLUE, ALPHA)");
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_RGBA_EXT, GL_RED);
    check_error("glTexParameteri(SWIZZLE_RGBA): INVALID_ENUM", GL_INVALID_ENUM);
    GLfloat fs[4] = {GL_ZERO, GL_ALPHA, GL_GREEN, GL_ONE};
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_RGBA_EXT, fs);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_RGBA_EXT, v);
    check_true("glTexParameterfv(SWIZZLE_RGBA)", v[0] == GL_ZERO && v[1] == GL_ALPHA && v[2] == GL_GREEN && v[3] == GL_ONE,
               "(ZERO, ALPHA, GREEN, ONE)");
    glBindTexture(GL_TEXTURE_2D, t[1]);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_R_EXT, v);
    check_int("swizzle is per object", GL_RED, v[0]);
    glBindTexture(GL_TEXTURE_2D, t[0]);
    glPushAttrib(GL_TEXTURE_BIT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_R_EXT, GL_BLUE);
    glPopAttrib();
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_R_EXT, v);
    check_int("TEXTURE_BIT restores SWIZZLE_R", GL_ZERO, v[0]);
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_A_EXT, GL_RED);
    glEndList();
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_A_EXT, v);
    check_int("compiled, not executed", GL_ONE, v[0]);
    glCallList(list);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_A_EXT, v);
    check_int("glCallList sets SWIZZLE_A", GL_RED, v[0]);
    check_error("api", GL_NO_ERROR);

    /* Rendering: an RGBA8 texture (the fast sampler's kind: 2D, REPEAT, power of two). */
    const int c[4] = {40, 100, 160, 220};
    unsigned char img[4 * 4 * 4];
    for (int i = 0; i < 16; i++)
        for (int k = 0; k < 4; k++) img[4 * i + k] = (unsigned char)c[k];
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    const GLenum terms[6] = {GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA, GL_ZERO, GL_ONE};
    int fails = 0;
    for (int r = 0; r < 6; r++)
        for (int g = 0; g < 6; g++) {
            GLint sw[4] = {terms[r], terms[g], terms[(r + g) % 6], terms[(r * 5 + g) % 6]};
            glTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_RGBA_EXT, sw);
            int e[4];
            for (int k = 0; k < 4; k++) e[k] = comp(sw[k], c);
            glClear(GL_COLOR_BUFFER_BIT);
            draw_quad();
            glReadPixels(W / 2, H / 2, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
            for (int k = 0; k < 4; k++) fails += abs(px[k] - e[k]) > 1;
        }
    check_int("RGBA8 texture, 36 swizzles, components wrong", 0, fails);
    GLint id[4] = {GL_RED, GL_GREEN, GL_BLUE, GL_ALPHA};
    glTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_RGBA_EXT, id);
    expect("identity again", c);
    /* LINEAR + mipmaps, MODULATE with white: the general path's filter, same values. */
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    GLint abgr[4] = {GL_ALPHA, GL_BLUE, GL_GREEN, GL_RED};
    glTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_RGBA_EXT, abgr);
    expect("LINEAR, ABGR", (int[4]){220, 160, 100, 40});

    /* LUMINANCE_ALPHA: expanded to (L, L, L, A) first. */
    unsigned char la[4 * 4 * 2];
    for (int i = 0; i < 16; i++) la[2 * i] = 90, la[2 * i + 1] = 30;
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE_ALPHA, 4, 4, 0, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, la);
    GLint aone[4] = {GL_ALPHA, GL_ONE, GL_RED, GL_GREEN};
    glTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_RGBA_EXT, aone);
    expect("LUMINANCE_ALPHA, (A, 1, R, G)", (int[4]){30, 255, 90, 90});
    glDisable(GL_TEXTURE_2D);
    check_error("2D rendering", GL_NO_ERROR);

    /* Border color (CLAMP_TO_BORDER, coordinates outside): swizzled like texels, 1D. */
    GLuint t1;
    glGenTextures(1, &t1);
    glBindTexture(GL_TEXTURE_1D, t1);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA8, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
    GLfloat border[4] = {0.2f, 0.4f, 0.6f, 0.8f};
    glTexParameterfv(GL_TEXTURE_1D, GL_TEXTURE_BORDER_COLOR, border);
    GLint gbar[4] = {GL_GREEN, GL_BLUE, GL_ALPHA, GL_RED};
    glTexParameteriv(GL_TEXTURE_1D, GL_TEXTURE_SWIZZLE_RGBA_EXT, gbar);
    glEnable(GL_TEXTURE_1D);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_QUADS);
    glTexCoord1f(3.0f), glVertex2f(0, 0);
    glTexCoord1f(3.0f), glVertex2f(W, 0);
    glTexCoord1f(3.0f), glVertex2f(W, H);
    glTexCoord1f(3.0f), glVertex2f(0, H);
    glEnd();
    glReadPixels(W / 2, H / 2, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    check(abs(px[0] - 102) <= 1 && abs(px[1] - 153) <= 1 && abs(px[2] - 204) <= 1 && abs(px[3] - 51) <= 1,
          "1D border color, (G, B, A, R)", "expected (102, 153, 204, 51), got (%d, %d, %d, %d)", px[0], px[1], px[2],
          px[3]);
    glDisable(GL_TEXTURE_1D);
    check_error("1D rendering", GL_NO_ERROR);

    /* 3D texture. */
    GLuint t3;
    glGenTextures(1, &t3);
    glBindTexture(GL_TEXTURE_3D, t3);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA8, 2, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    GLint bzoa[4] = {GL_BLUE, GL_ZERO, GL_ONE, GL_ALPHA};
    glTexParameteriv(GL_TEXTURE_3D, GL_TEXTURE_SWIZZLE_RGBA_EXT, bzoa);
    glEnable(GL_TEXTURE_3D);
    expect("3D, (B, 0, 1, A)", (int[4]){160, 0, 255, 220});
    glDisable(GL_TEXTURE_3D);
    check_error("3D rendering", GL_NO_ERROR);

    /* Depth texture: DEPTH_TEXTURE_MODE's expansion, then the swizzle. */
    GLuint td;
    glGenTextures(1, &td);
    glBindTexture(GL_TEXTURE_2D, td);
    float depth[16];
    for (int i = 0; i < 16; i++) depth[i] = 0.5f;
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 4, 4, 0, GL_DEPTH_COMPONENT, GL_FLOAT, depth);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_ALPHA);
    GLint azzr[4] = {GL_ALPHA, GL_ZERO, GL_ONE, GL_RED};
    glTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_RGBA_EXT, azzr);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    /* ALPHA mode: (0, 0, 0, 0.5); swizzled (0.5, 0, 1, 0); REPLACE on an ALPHA base keeps
     * the fragment color (white) and takes the texture's alpha: 0. */
    glColor4f(1, 1, 1, 1);
    expect("depth ALPHA mode, (A, 0, 1, R), REPLACE", (int[4]){255, 255, 255, 0});
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_INTENSITY);
    GLint rz1g[4] = {GL_RED, GL_ZERO, GL_ONE, GL_GREEN};
    glTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_RGBA_EXT, rz1g);
    /* INTENSITY: (0.5, 0.5, 0.5, 0.5); swizzled (0.5, 0, 1, 0.5). */
    expect("depth INTENSITY mode, (R, 0, 1, G), REPLACE", (int[4]){128, 0, 255, 128});
    glDisable(GL_TEXTURE_2D);
    check_error("end", GL_NO_ERROR);
    OSMesaDestroyContext(ctx);
    return api_done();
}
