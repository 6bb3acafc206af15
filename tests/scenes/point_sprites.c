/* point_sprites: ARB_point_sprite with point parameters. 20 sprites in perspective, each in
 * its own viewport on the view axis at eye distances 2.2 to 19.3, size 40 attenuated by
 * 1 / (0.1 + 0.03 d^2) and clamped to [2, 48] (about 12 to 48 pixels, fractional), with
 * COORD_REPLACE texture coordinates on a 16 x 16 RGBA texture (a ring, a cross and a
 * border; LINEAR filtering, MODULATE with the vertex colors). A row of small sprites at
 * fractional sizes (1.5 to 7.7) and positions uses NEAREST filtering, a second row is drawn
 * with GL_POINT_SMOOTH on (which sprites ignore), and one 37.3-pixel sprite LINEAR. No
 * depth test, dither off. 256x256. */
#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>
#include <math.h>

void scene_config(int *width, int *height, int *depth_bits, int *stencil_bits, int *accum_bits)
{
    *width = 256;
    *height = 256;
    *depth_bits = 0;
    *stencil_bits = 0;
    *accum_bits = 0;
}

static GLuint tex;

void scene_draw(int frame)
{
    (void)frame;
    glViewport(0, 0, 256, 256);
    glDisable(GL_DITHER);
    glDisable(GL_DEPTH_TEST);
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    if (!tex) {
        unsigned char img[16 * 16 * 4];
        for (int y = 0; y < 16; y++)
            for (int x = 0; x < 16; x++) {
                unsigned char *p = img + 4 * (y * 16 + x);
                float dx = x - 7.5f, dy = y - 7.5f, r = sqrtf(dx * dx + dy * dy);
                int ring = r > 4.5f && r < 6.5f, cross = x == 7 || y == 8, border = x == 0 || y == 0 || x == 15 || y == 15;
                p[0] = (unsigned char)(ring ? 250 : border ? 40 : 20 + 10 * x);
                p[1] = (unsigned char)(cross ? 240 : border ? 200 : 15 * y);
                p[2] = (unsigned char)(ring ? 60 : 180);
                p[3] = 255;
            }
        glGenTextures(1, &tex);
        glBindTexture(GL_TEXTURE_2D, tex);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    }
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_POINT_SPRITE_ARB);
    glTexEnvi(GL_POINT_SPRITE_ARB, GL_COORD_REPLACE_ARB, GL_TRUE);

    /* Attenuated sprites: 5 x 4 cells of 48 x 48 pixels, each its own viewport with the
     * point on the view axis at eye depth 2.2 to 19.3, so the eye distance is |z| whichever
     * distance an implementation takes (Mesa takes |z_eye|, softgl the Euclidean distance:
     * docs/COVERAGE.md). Derived sizes 40 / sqrt(0.1 + 0.03 d^2) clamped to [2, 48]. */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -1, 1, 2, 20);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    GLfloat att[3] = {0.1f, 0.0f, 0.03f};
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, att);
    glPointParameterf(GL_POINT_SIZE_MIN, 2.0f);
    glPointParameterf(GL_POINT_SIZE_MAX, 48.0f);
    glPointSize(40.0f);
    for (int j = 0; j < 4; j++)
        for (int i = 0; i < 5; i++) {
            int k = j * 5 + i;
            glViewport(8 + 48 * i, 64 + 48 * j, 48, 48);
            glColor3f(0.4f + 0.1f * i, 1.0f - 0.1f * j, 0.6f + 0.05f * (i ^ j));
            glBegin(GL_POINTS);
            glTexCoord2f(0.9f, 0.1f);
            glVertex3f(0.0f, 0.0f, -2.2f - 0.9f * k);
            glEnd();
        }
    glViewport(0, 0, 256, 256);
    att[0] = 1.0f, att[2] = 0.0f;
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, att);
    glPointParameterf(GL_POINT_SIZE_MIN, 0.0f);

    /* Pixel ortho: fractional sizes and positions, NEAREST; then with POINT_SMOOTH. */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 256, 0, 256, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glColor3f(1, 1, 1);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    for (int row = 0; row < 2; row++) {
        if (row == 1)
            glEnable(GL_POINT_SMOOTH);
        for (int i = 0; i < 12; i++) {
            glPointSize(1.5f + 0.5625f * i);
            glBegin(GL_POINTS);
            glVertex2f(12.3f + 20.17f * i, 30.6f - 18.0f * row + 0.13f * i);
            glEnd();
        }
    }
    glDisable(GL_POINT_SMOOTH);
    /* A large sprite at a fractional size on LINEAR, its texel edges between centres. */
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glPointSize(37.3f);
    glBegin(GL_POINTS);
    glVertex2f(220.4f, 220.7f);
    glEnd();
    glDisable(GL_POINT_SPRITE_ARB);
    glDisable(GL_TEXTURE_2D);
}
