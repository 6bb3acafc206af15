/* Mipmap level selection of cube maps (3.8.6, 3.8.8): λ comes from the derivatives of the
 * selected face's (s, t) in [0, 1]. Each level of each face of a 32 x 32 cube map holds its
 * own value; a quad of d x d window pixels mapping one face (direction coordinates +-0.99,
 * so ρ = 32 * 0.99 / d) with NEAREST_MIPMAP_NEAREST must show level log2(32 / d) on every
 * pixel: λ = log2(32 / d) + log2(0.99), whose nearest level is that one. */
#include "check.h"

/* The corners of each face, as piglit's cube_face_texcoords (major axis +-1). */
static const GLfloat tc[6][4][3] = {
    {{1.0, 0.99, 0.99}, {1.0, 0.99, -0.99}, {1.0, -0.99, -0.99}, {1.0, -0.99, 0.99}},
    {{-1.0, 0.99, -0.99}, {-1.0, 0.99, 0.99}, {-1.0, -0.99, 0.99}, {-1.0, -0.99, -0.99}},
    {{-0.99, 1.0, -0.99}, {0.99, 1.0, -0.99}, {0.99, 1.0, 0.99}, {-0.99, 1.0, 0.99}},
    {{-0.99, -1.0, 0.99}, {-0.99, -1.0, -0.99}, {0.99, -1.0, -0.99}, {0.99, -1.0, 0.99}},
    {{-0.99, 0.99, 1.0}, {-0.99, -0.99, 1.0}, {0.99, -0.99, 1.0}, {0.99, 0.99, 1.0}},
    {{0.99, 0.99, -1.0}, {-0.99, 0.99, -1.0}, {-0.99, -0.99, -1.0}, {0.99, -0.99, -1.0}},
};

int main(void) {
    enum { W = 200, H = 100 };
    static unsigned char buf[W * H * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H)) return 2;
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_CUBE_MAP, tex);
    for (int f = 0; f < 6; f++) {
        for (int l = 0, d = 32; d > 0; d /= 2, l++) {
            static unsigned char p[32 * 32 * 4];
            for (int i = 0; i < d * d; i++) {
                p[4 * i] = (unsigned char)(f * 10 + l);
                p[4 * i + 1] = p[4 * i + 2] = 0;
                p[4 * i + 3] = 255;
            }
            glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, l, GL_RGBA, d, d, 0, GL_RGBA, GL_UNSIGNED_BYTE, p);
        }
    }
    pixel_ortho(W, H);
    glEnable(GL_TEXTURE_CUBE_MAP);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    for (int f = 0; f < 6; f++) {
        int x = 1 + f * 33, y = 1;
        for (int d = 32; d > 0; d /= 2) {
            glBegin(GL_QUADS);
            glTexCoord3fv(tc[f][0]);
            glVertex2f(x, y);
            glTexCoord3fv(tc[f][1]);
            glVertex2f(x + d, y);
            glTexCoord3fv(tc[f][2]);
            glVertex2f(x + d, y + d);
            glTexCoord3fv(tc[f][3]);
            glVertex2f(x, y + d);
            glEnd();
            y += d + 1;
        }
    }
    glFinish();
    for (int f = 0; f < 6; f++) {
        int x = 1 + f * 33, y = 1, l = 0;
        for (int d = 32; d > 2; d /= 2, l++) {
            int wrong = 0;
            for (int j = y; j < y + d; j++)
                for (int i = x; i < x + d; i++)
                    wrong += buf[(j * W + i) * 4] != f * 10 + l;
            check_int(N("face %d, %d x %d quad: pixels not from level %d", f, d, d, l), 0, wrong);
            y += d + 1;
        }
    }
    return api_done();
}
