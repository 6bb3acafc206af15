/* ARB_texture_non_power_of_two: any size is a valid texture size (1D, 2D, 3D and cube maps),
 * mipmap level i is max(1, floor(size / 2^i)) per dimension for completeness, and every wrap
 * mode and filter applies. Expected values are computed here from 3.8.8's formulas:
 * NEAREST at a pixel centre samples texel floor(u) after the wrap (REPEAT: u mod size;
 * MIRRORED_REPEAT: the mirrored coordinate). */
#define GL_GLEXT_PROTOTYPES
#include "check.h"
#include <GL/glext.h>

enum { W = 64, H = 64, TW = 3, TH = 5 };

static unsigned char texel_r(int i) { return (unsigned char)(40 + 80 * i); }
static unsigned char texel_g(int j) { return (unsigned char)(10 + 50 * j); }

/* The texel index NEAREST takes for coordinate s (in texture units) of a size-n axis. */
static int wrap_index(GLenum mode, double s, int n) {
    double f = floor(s);
    if (mode == GL_MIRRORED_REPEAT) {
        double fr = s - f;
        s = ((long)f & 1) ? 1.0 - fr : fr;
        int i = (int)floor(s * n);
        return i < 0 ? 0 : i > n - 1 ? n - 1 : i;
    }
    int i = (int)floor(s * n) % n;
    return i < 0 ? i + n : i;
}

static void textured_quad(float x0, float y0, float x1, float y1, float s1, float t1) {
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0);
    glVertex2f(x0, y0);
    glTexCoord2f(s1, 0);
    glVertex2f(x1, y0);
    glTexCoord2f(s1, t1);
    glVertex2f(x1, y1);
    glTexCoord2f(0, t1);
    glVertex2f(x0, y1);
    glEnd();
}

static void test_wrap(GLenum mode, const char *name) {
    static unsigned char px[W * H * 4];
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, mode);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, mode);
    glClear(GL_COLOR_BUFFER_BIT);
    /* 24 x 40 pixels showing the texture 2.5 times across in s and 1.5 times in t. */
    textured_quad(0, 0, 24, 40, 2.5f, 1.5f);
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, px);
    int bad = 0, first = -1;
    for (int y = 0; y < 40; y++)
        for (int x = 0; x < 24; x++) {
            double s = (x + 0.5) / 24 * 2.5, t = (y + 0.5) / 40 * 1.5;
            int i = wrap_index(mode, s, TW), j = wrap_index(mode, t, TH);
            const unsigned char *p = px + 4 * (y * W + x);
            if (p[0] != texel_r(i) || p[1] != texel_g(j)) {
                bad++;
                if (first < 0)
                    first = y * W + x;
            }
        }
    check(bad == 0, N("%s: 3 x 5 texture, NEAREST, every pixel", name), "%d pixels wrong, first at (%d, %d)", bad,
          first % W, first / W);
}

/* The left-bottom pixel of a quad magnifying a 5 x 3 mipmapped texture: level 0's red when
 * the texture is complete, the fragment's white when it is not (3.8.10). */
static int complete_color(void) {
    unsigned char p[4];
    glClear(GL_COLOR_BUFFER_BIT);
    textured_quad(0, 0, 20, 12, 1, 1);
    glReadPixels(2, 2, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
    return p[0] == 255 && p[1] == 0 ? 1 : p[0] == 255 && p[1] == 255 ? 0 : -1;
}

static void level(int l, int w, int h, unsigned char r, unsigned char g, unsigned char b) {
    static unsigned char data[5 * 3 * 4];
    for (int i = 0; i < w * h; i++) {
        data[4 * i] = r;
        data[4 * i + 1] = g;
        data[4 * i + 2] = b;
        data[4 * i + 3] = 255;
    }
    glTexImage2D(GL_TEXTURE_2D, l, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, data);
}

int main(void) {
    static unsigned char buf[W * H * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H)) return 2;
    check_true("GL_ARB_texture_non_power_of_two listed",
               strstr((const char *)glGetString(GL_EXTENSIONS), "GL_ARB_texture_non_power_of_two ") != NULL,
               "listed");
    pixel_ortho(W, H);
    glDisable(GL_DITHER);
    glClearColor(0, 0, 0, 1);
    glColor3f(1, 1, 1);

    /* Every target takes an NPOT size. */
    GLuint t[4];
    glGenTextures(4, t);
    glBindTexture(GL_TEXTURE_1D, t[1]);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA8, 7, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    check_error("glTexImage1D 7", GL_NO_ERROR);
    glBindTexture(GL_TEXTURE_3D, t[2]);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA8, 3, 5, 7, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    check_error("glTexImage3D 3 x 5 x 7", GL_NO_ERROR);
    glBindTexture(GL_TEXTURE_CUBE_MAP, t[3]);
    glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X, 0, GL_RGBA8, 6, 6, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    check_error("cube face 6 x 6", GL_NO_ERROR);
    GLint v = 0;
    glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA8, 100, 3, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &v);
    check_int("proxy 100 x 3 accepted", 100, v);

    static unsigned char img[TW * TH * 4];
    for (int j = 0; j < TH; j++)
        for (int i = 0; i < TW; i++) {
            unsigned char *p = img + 4 * (j * TW + i);
            p[0] = texel_r(i);
            p[1] = texel_g(j);
            p[2] = 0;
            p[3] = 255;
        }
    glBindTexture(GL_TEXTURE_2D, t[0]);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, TW, TH, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    test_wrap(GL_REPEAT, "REPEAT");
    test_wrap(GL_MIRRORED_REPEAT, "MIRRORED_REPEAT");

    /* Mipmap completeness with floor halving: 5 x 3 -> 2 x 1 -> 1 x 1. */
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
    level(0, 5, 3, 255, 0, 0);
    level(1, 2, 1, 0, 255, 0);
    check_int("levels 0-1 only: incomplete", 0, complete_color());
    level(2, 1, 1, 0, 0, 255);
    check_int("5x3, 2x1, 1x1: complete", 1, complete_color());
    level(1, 3, 1, 0, 255, 0);
    check_int("level 1 of 3 x 1 (not floor(5 / 2)): incomplete", 0, complete_color());
    level(1, 2, 1, 0, 255, 0);
    /* glGenerateMipmapEXT makes the same chain. */
    level(0, 5, 3, 255, 0, 0);
    glDeleteTextures(1, &t[0]);
    glGenTextures(1, &t[0]);
    glBindTexture(GL_TEXTURE_2D, t[0]);
    level(0, 5, 3, 255, 0, 0);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
    glGenerateMipmapEXT(GL_TEXTURE_2D);
    GLint w1 = 0, h1 = 0, w2 = 0;
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 1, GL_TEXTURE_WIDTH, &w1);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 1, GL_TEXTURE_HEIGHT, &h1);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 2, GL_TEXTURE_WIDTH, &w2);
    check(w1 == 2 && h1 == 1 && w2 == 1, "glGenerateMipmapEXT of 5 x 3: 2 x 1, 1 x 1", "got %d x %d, %d", w1, h1, w2);
    check_int("generated chain complete", 1, complete_color());
    check_error("end", GL_NO_ERROR);
    OSMesaDestroyContext(ctx);
    return api_done();
}
