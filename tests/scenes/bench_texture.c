/* bench_texture (benchmark): 1024x768, four full-screen perspective quads (a floor, a ceiling
 * and two walls of a corridor, together covering the whole viewport) with a 256x256 RGB
 * texture, GL_LINEAR_MIPMAP_LINEAR (trilinear, mipmaps uploaded once with
 * GL_GENERATE_MIPMAP), REPEAT, MODULATE with smooth vertex colors. The corridor scrolls with
 * the frame number. Depth test GL_LESS, dither off. 1024x768, depth 24. */
#include <GL/gl.h>

void scene_config(int *width, int *height, int *depth_bits, int *stencil_bits, int *accum_bits)
{
    *width = 1024;
    *height = 768;
    *depth_bits = 24;
    *stencil_bits = 0;
    *accum_bits = 0;
}

static unsigned char tex[256 * 256 * 3];
static GLuint name;

static void face(const float v[4][3], float s1, float t1, float off)
{
    static const float col[4][3] = {{1, 1, 1}, {1, 0.8f, 0.6f}, {0.7f, 0.9f, 1}, {0.9f, 1, 0.7f}};
    const float st[4][2] = {{0, 0}, {s1, 0}, {s1, t1}, {0, t1}};
    glBegin(GL_QUADS);
    for (int i = 0; i < 4; i++) {
        glColor3fv(col[i]);
        glTexCoord2f(st[i][0], st[i][1] + off);
        glVertex3fv(v[i]);
    }
    glEnd();
}

void scene_draw(int frame)
{
    glViewport(0, 0, 1024, 768);
    glDisable(GL_DITHER);
    glDisable(GL_CULL_FACE);
    glDisable(GL_LIGHTING);
    glDisable(GL_BLEND);
    glDisable(GL_FOG);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glShadeModel(GL_SMOOTH);
    glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST);
    glClearColor(0, 0, 0, 1);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    if (!name) {
        for (int y = 0; y < 256; y++)
            for (int x = 0; x < 256; x++) {
                unsigned char *p = tex + 3 * (y * 256 + x);
                int c = ((x >> 4) ^ (y >> 4)) & 1;
                p[0] = (unsigned char)(c ? 220 : x);
                p[1] = (unsigned char)(c ? 200 : y);
                p[2] = (unsigned char)(c ? 90 : 255 - x);
            }
        glGenTextures(1, &name);
        glBindTexture(GL_TEXTURE_2D, name);
        glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
        glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
        glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, 256, 256, 0, GL_RGB, GL_UNSIGNED_BYTE, tex);
        glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_FALSE);
    }
    glBindTexture(GL_TEXTURE_2D, name);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);

    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.667, 0.667, -0.5, 0.5, 1.0, 200.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    float off = 0.05f * (float)frame;
    /* corridor of half-width 2, half-height 1.5, from z = -1 (all four edges outside the
     * near-plane frustum section) to z = -190. */
    const float floor_[4][3] = {{-2, -1.5f, 0}, {2, -1.5f, 0}, {2, -1.5f, -190}, {-2, -1.5f, -190}};
    const float ceil_[4][3] = {{-2, 1.5f, 0}, {-2, 1.5f, -190}, {2, 1.5f, -190}, {2, 1.5f, 0}};
    const float left[4][3] = {{-2, -1.5f, 0}, {-2, -1.5f, -190}, {-2, 1.5f, -190}, {-2, 1.5f, 0}};
    const float right[4][3] = {{2, -1.5f, 0}, {2, 1.5f, 0}, {2, 1.5f, -190}, {2, -1.5f, -190}};
    face(floor_, 2, 95, off);
    face(ceil_, 95, 2, off);
    face(left, 95, 1.5f, off);
    face(right, 1.5f, 95, off);
    /* the far end */
    glDisable(GL_TEXTURE_2D);
    glColor3f(0, 0, 0);
    glBegin(GL_QUADS);
    glVertex3f(-2, -1.5f, -190), glVertex3f(2, -1.5f, -190), glVertex3f(2, 1.5f, -190), glVertex3f(-2, 1.5f, -190);
    glEnd();
}
