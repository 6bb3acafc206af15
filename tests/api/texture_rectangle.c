/* ARB_texture_rectangle: GL_TEXTURE_RECTANGLE_ARB textures of any size, addressed by
 * unnormalized coordinates (s in [0, w], t in [0, h]), with level 0 only, no border, the
 * clamping wraps only (initially CLAMP_TO_EDGE), NEAREST/LINEAR minification (initially
 * LINEAR), enable precedence cube map > rectangle > 3D > 2D > 1D, proxies and
 * GL_MAX_RECTANGLE_TEXTURE_SIZE. Expected pixels are computed here from 3.8.8 on texel
 * coordinates: NEAREST takes texel floor(u) clamped as the wrap mode says. */
#define GL_GLEXT_PROTOTYPES
#include "check.h"
#include <GL/glext.h>

enum { W = 64, H = 64, TW = 5, TH = 3 };

static unsigned char tr(int i) { return (unsigned char)(30 + 50 * i); }
static unsigned char tg(int j) { return (unsigned char)(20 + 90 * j); }

static void quad_tc(float x0, float y0, float x1, float y1, float s0, float t0, float s1, float t1) {
    glBegin(GL_QUADS);
    glTexCoord2f(s0, t0);
    glVertex2f(x0, y0);
    glTexCoord2f(s1, t0);
    glVertex2f(x1, y0);
    glTexCoord2f(s1, t1);
    glVertex2f(x1, y1);
    glTexCoord2f(s0, t1);
    glVertex2f(x0, y1);
    glEnd();
}

static int clampi(int v, int lo, int hi) { return v < lo ? lo : v > hi ? hi : v; }

int main(void) {
    static unsigned char buf[W * H * 4], px[W * H * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H)) return 2;
    const char *ext = (const char *)glGetString(GL_EXTENSIONS);
    check_true("GL_ARB_texture_rectangle listed", strstr(ext, "GL_ARB_texture_rectangle ") != NULL, "listed");
    check_true("GL_NV_texture_rectangle listed", strstr(ext, "GL_NV_texture_rectangle ") != NULL, "listed");
    pixel_ortho(W, H);
    glDisable(GL_DITHER);
    GLint v = 0;
    glGetIntegerv(GL_MAX_RECTANGLE_TEXTURE_SIZE_ARB, &v);
    check_true("MAX_RECTANGLE_TEXTURE_SIZE >= 64", v >= 64, "at least the minimum");
    GLint maxsize = v;

    GLuint t[3];
    glGenTextures(3, t);
    glBindTexture(GL_TEXTURE_RECTANGLE_ARB, t[0]);
    glGetIntegerv(GL_TEXTURE_BINDING_RECTANGLE_ARB, &v);
    check_int("TEXTURE_BINDING_RECTANGLE", (GLint)t[0], v);
    glGetTexParameteriv(GL_TEXTURE_RECTANGLE_ARB, GL_TEXTURE_WRAP_S, &v);
    check_hex("initial WRAP_S CLAMP_TO_EDGE", GL_CLAMP_TO_EDGE, v);
    glGetTexParameteriv(GL_TEXTURE_RECTANGLE_ARB, GL_TEXTURE_MIN_FILTER, &v);
    check_hex("initial MIN_FILTER LINEAR", GL_LINEAR, v);

    static unsigned char img[TW * TH * 4];
    for (int j = 0; j < TH; j++)
        for (int i = 0; i < TW; i++) {
            unsigned char *p = img + 4 * (j * TW + i);
            p[0] = tr(i), p[1] = tg(j), p[2] = 0, p[3] = 255;
        }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_RECTANGLE_ARB, 0, GL_RGBA8, TW, TH, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    check_error("5 x 3 rectangle image", GL_NO_ERROR);
    glTexImage2D(GL_TEXTURE_RECTANGLE_ARB, 1, GL_RGBA8, 2, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    check_error("level 1", GL_INVALID_VALUE);
    glTexImage2D(GL_TEXTURE_RECTANGLE_ARB, 0, GL_RGBA8, TW + 2, TH + 2, 1, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    check_error("border 1", GL_INVALID_VALUE);
    glTexImage2D(GL_TEXTURE_RECTANGLE_ARB, 0, GL_RGBA8, maxsize + 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    check_error("wider than MAX_RECTANGLE_TEXTURE_SIZE", GL_INVALID_VALUE);
    glTexParameteri(GL_TEXTURE_RECTANGLE_ARB, GL_TEXTURE_WRAP_S, GL_REPEAT);
    check_error("WRAP_S REPEAT", GL_INVALID_ENUM);
    glTexParameteri(GL_TEXTURE_RECTANGLE_ARB, GL_TEXTURE_WRAP_T, GL_MIRRORED_REPEAT);
    check_error("WRAP_T MIRRORED_REPEAT", GL_INVALID_ENUM);
    glTexParameteri(GL_TEXTURE_RECTANGLE_ARB, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    check_error("a mipmap MIN_FILTER", GL_INVALID_ENUM);
    glTexParameteri(GL_TEXTURE_RECTANGLE_ARB, GL_TEXTURE_BASE_LEVEL, 1);
    check_error("BASE_LEVEL 1", GL_INVALID_OPERATION);
    glGenerateMipmapEXT(GL_TEXTURE_RECTANGLE_ARB);
    check_error("glGenerateMipmapEXT", GL_INVALID_ENUM);
    glTexImage2D(GL_PROXY_TEXTURE_RECTANGLE_ARB, 0, GL_RGBA8, 33, 7, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_RECTANGLE_ARB, 0, GL_TEXTURE_WIDTH, &v);
    check_int("proxy 33 x 7", 33, v);
    glTexImage2D(GL_PROXY_TEXTURE_RECTANGLE_ARB, 0, GL_RGBA8, maxsize * 2, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_RECTANGLE_ARB, 0, GL_TEXTURE_WIDTH, &v);
    check_int("proxy too wide: 0", 0, v);
    check_error("after proxies", GL_NO_ERROR);
    glTexSubImage2D(GL_TEXTURE_RECTANGLE_ARB, 1, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, img);
    check_error("glTexSubImage2D level 1", GL_INVALID_VALUE);
    v = -7;
    glGetTexLevelParameteriv(GL_TEXTURE_RECTANGLE_ARB, 1, GL_TEXTURE_WIDTH, &v);
    check_error("glGetTexLevelParameteriv level 1", GL_INVALID_VALUE);
    check_int("  leaves the result alone", -7, v);
    glCopyTexImage2D(GL_TEXTURE_RECTANGLE_ARB, 1, GL_RGBA8, 0, 0, 4, 4, 0);
    check_error("glCopyTexImage2D level 1", GL_INVALID_VALUE);

    /* NEAREST, unnormalized coordinates: 40 x 24 pixels over s in [-1, 7], t in [-0.5, 3.5]:
     * CLAMP_TO_EDGE repeats the edge texels outside. */
    glTexParameteri(GL_TEXTURE_RECTANGLE_ARB, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_RECTANGLE_ARB, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_RECTANGLE_ARB);
    check_true("glIsEnabled(TEXTURE_RECTANGLE)", glIsEnabled(GL_TEXTURE_RECTANGLE_ARB), "enabled");
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    quad_tc(0, 0, 40, 24, -1, -0.5f, 7, 3.5f);
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, px);
    int bad = 0;
    for (int y = 0; y < 24; y++)
        for (int x = 0; x < 40; x++) {
            double s = -1 + (x + 0.5) / 40 * 8, tt = -0.5 + (y + 0.5) / 24 * 4;
            int i = clampi((int)floor(s), 0, TW - 1), j = clampi((int)floor(tt), 0, TH - 1);
            const unsigned char *p = px + 4 * (y * W + x);
            bad += p[0] != tr(i) || p[1] != tg(j);
        }
    check_int("NEAREST CLAMP_TO_EDGE, wrong pixels of 960", 0, bad);

    /* CLAMP_TO_BORDER: outside [0, w] x [0, h] the border color. */
    const GLfloat border[4] = {0, 0, 1, 1};
    glTexParameteri(GL_TEXTURE_RECTANGLE_ARB, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
    glTexParameterfv(GL_TEXTURE_RECTANGLE_ARB, GL_TEXTURE_BORDER_COLOR, border);
    glClear(GL_COLOR_BUFFER_BIT);
    quad_tc(0, 0, 40, 24, -1, -0.5f, 7, 3.5f);
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, px);
    bad = 0;
    for (int y = 0; y < 24; y++)
        for (int x = 0; x < 40; x++) {
            double s = -1 + (x + 0.5) / 40 * 8, tt = -0.5 + (y + 0.5) / 24 * 4;
            int i = (int)floor(s), j = clampi((int)floor(tt), 0, TH - 1);
            const unsigned char *p = px + 4 * (y * W + x);
            if (i < 0 || i >= TW)
                bad += p[0] != 0 || p[1] != 0 || p[2] != 255;
            else
                bad += p[0] != tr(i) || p[1] != tg(j);
        }
    check_int("NEAREST CLAMP_TO_BORDER in s, wrong pixels of 960", 0, bad);

    /* LINEAR at texel centres returns the texels; halfway between two, their mean. */
    glTexParameteri(GL_TEXTURE_RECTANGLE_ARB, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_RECTANGLE_ARB, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_RECTANGLE_ARB, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glClear(GL_COLOR_BUFFER_BIT);
    /* One pixel per half texel: pixel x's centre is at s = (x + 0.5) / 2. */
    quad_tc(0, 0, 2 * TW, 2 * TH, 0, 0, TW, TH);
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, px);
    bad = 0;
    for (int x = 1; x < 2 * TW - 1; x++) {
        /* s = (x + 0.5) / 2: u - 1/2 = x / 2 - 1/4 -> i0 = floor, alpha = frac. */
        double u = (x + 0.5) / 2 - 0.5;
        int i0 = (int)floor(u);
        double a = u - i0;
        double want = (1 - a) * tr(i0) + a * tr(i0 + 1);
        bad += fabs(px[4 * (2 * W + x)] - want) > 1.0;
    }
    check_int("LINEAR along s, pixels off by more than 1", 0, bad);

    /* Enable precedence: a complete 2D texture on the same unit is ignored while the
     * rectangle target is enabled, and a cube map wins over both. */
    static const unsigned char green[4] = {0, 255, 0, 255}, blue[4] = {0, 0, 255, 255};
    glBindTexture(GL_TEXTURE_2D, t[1]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, green);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_2D);
    glClear(GL_COLOR_BUFFER_BIT);
    quad_tc(0, 0, 8, 8, 0.5f, 0.5f, 0.5f, 0.5f);
    glReadPixels(4, 4, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    check(px[0] == tr(0) && px[1] == tg(0), "rectangle over 2D", "got %d %d %d", px[0], px[1], px[2]);
    glBindTexture(GL_TEXTURE_CUBE_MAP, t[2]);
    for (int f = 0; f < 6; f++)
        glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, 0, GL_RGBA8, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, blue);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_CUBE_MAP);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_QUADS);
    glTexCoord3f(1, 0, 0);
    glVertex2f(0, 0);
    glVertex2f(8, 0);
    glVertex2f(8, 8);
    glVertex2f(0, 8);
    glEnd();
    glReadPixels(4, 4, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    check(px[2] == 255 && px[0] == 0, "cube map over rectangle", "got %d %d %d", px[0], px[1], px[2]);
    glDisable(GL_TEXTURE_CUBE_MAP);
    glDisable(GL_TEXTURE_2D);

    /* glCopyTexSubImage2D and glGetTexImage on the rectangle target. */
    glDisable(GL_TEXTURE_RECTANGLE_ARB);
    glClearColor(1, 0, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glBindTexture(GL_TEXTURE_RECTANGLE_ARB, t[0]);
    glCopyTexSubImage2D(GL_TEXTURE_RECTANGLE_ARB, 0, 1, 1, 0, 0, 2, 1);
    check_error("glCopyTexSubImage2D", GL_NO_ERROR);
    static unsigned char back[TW * TH * 4];
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTexImage(GL_TEXTURE_RECTANGLE_ARB, 0, GL_RGBA, GL_UNSIGNED_BYTE, back);
    const unsigned char *c = back + 4 * (1 * TW + 2), *k = back + 4 * (1 * TW + 3);
    check(c[0] == 255 && c[1] == 0 && c[2] == 255 && k[0] == tr(3) && k[1] == tg(1), "copied texels, neighbours kept",
          "got %d %d %d / %d %d", c[0], c[1], c[2], k[0], k[1]);
    check_error("end", GL_NO_ERROR);
    OSMesaDestroyContext(ctx);
    return api_done();
}
