/* tex_modes: six smooth-colored quads (corner colors red/green/blue/white, alpha 0.25..1),
 * each textured with a 16x16 RGBA texture (color stripes, alpha ramp) in pixel ortho at a
 * 1:4 magnification with NEAREST filtering (texel edges land between pixel centres), using
 * MODULATE, DECAL, BLEND (env color (0.2, 0.9, 0.4, 0.6)), REPLACE, ADD, and BLEND on a
 * LUMINANCE texture. No depth test, dither off. 256x192. */
#include <GL/gl.h>

void scene_config(int *width, int *height, int *depth_bits, int *stencil_bits, int *accum_bits)
{
    *width = 256;
    *height = 192;
    *depth_bits = 0;
    *stencil_bits = 0;
    *accum_bits = 0;
}

static GLuint names[2];

static void quad(float x, float y)
{
    glBegin(GL_QUADS);
    glColor4f(1, 0, 0, 1.0f), glTexCoord2f(0, 0), glVertex2f(x, y);
    glColor4f(0, 1, 0, 0.75f), glTexCoord2f(1, 0), glVertex2f(x + 64, y);
    glColor4f(1, 1, 1, 0.25f), glTexCoord2f(1, 1), glVertex2f(x + 64, y + 64);
    glColor4f(0, 0, 1, 0.5f), glTexCoord2f(0, 1), glVertex2f(x, y + 64);
    glEnd();
}

void scene_draw(int frame)
{
    (void)frame;
    glViewport(0, 0, 256, 192);
    glDisable(GL_DITHER);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glDisable(GL_LIGHTING);
    glDisable(GL_BLEND);
    glDisable(GL_ALPHA_TEST);
    glDisable(GL_FOG);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glShadeModel(GL_SMOOTH);
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);

    if (!names[0]) {
        unsigned char rgba[16 * 16 * 4], lum[16 * 16];
        for (int y = 0; y < 16; y++)
            for (int x = 0; x < 16; x++) {
                unsigned char *p = rgba + 4 * (y * 16 + x);
                p[0] = (unsigned char)((x & 4) ? 240 : 30);
                p[1] = (unsigned char)(y * 16 + 8);
                p[2] = (unsigned char)(((x + y) & 3) * 80);
                p[3] = (unsigned char)(x * 17);
                lum[y * 16 + x] = (unsigned char)(((x ^ y) & 1) ? 220 : (x * 12));
            }
        glGenTextures(2, names);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glBindTexture(GL_TEXTURE_2D, names[0]);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
        glBindTexture(GL_TEXTURE_2D, names[1]);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE8, 16, 16, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, lum);
    }
    for (int i = 0; i < 2; i++) {
        glBindTexture(GL_TEXTURE_2D, names[i]);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    }
    GLfloat envc[4] = {0.2f, 0.9f, 0.4f, 0.6f};
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, envc);

    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 256, 0, 192, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_TEXTURE_2D);

    const GLenum modes[6] = {GL_MODULATE, GL_DECAL, GL_BLEND, GL_REPLACE, GL_ADD, GL_BLEND};
    for (int i = 0; i < 6; i++) {
        glBindTexture(GL_TEXTURE_2D, names[i == 5]);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, modes[i]);
        quad(16.0f + 80.0f * (i % 3), 16.0f + 96.0f * (i / 3));
    }
    glDisable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
}
