/* multitex: GL 1.3 multitexture and GL 1.4 color sum. Left: a base texture (16x16 RGB
 * checker stripes) on unit 0 with MODULATE, times a light map (8x8 LUMINANCE blob) on unit 1
 * with MODULATE, its own coordinates (glMultiTexCoord2f) rotated against unit 0's. Middle:
 * unit 0 REPLACE then unit 1 ADD. Right: unit 0 MODULATE on smooth colors, unit 1 disabled,
 * GL_COLOR_SUM adding a smooth secondary color. Pixel ortho; unit 0 NEAREST at 1:4
 * (axis-aligned, texel edges between pixel centres), the rotated light map LINEAR at about
 * 1:8 (NEAREST there would put texel edges on pixel centres, an implementation choice), no
 * depth, dither off. 256x96. */
#include <GL/gl.h>

void scene_config(int *width, int *height, int *depth_bits, int *stencil_bits, int *accum_bits)
{
    *width = 256;
    *height = 96;
    *depth_bits = 0;
    *stencil_bits = 0;
    *accum_bits = 0;
}

static GLuint names[2];

static void make(void)
{
    unsigned char rgb[16 * 16 * 3], lum[8 * 8];
    for (int y = 0; y < 16; y++)
        for (int x = 0; x < 16; x++) {
            unsigned char *p = rgb + 3 * (y * 16 + x);
            p[0] = (unsigned char)(((x ^ y) & 2) ? 230 : 60);
            p[1] = (unsigned char)(16 * x);
            p[2] = (unsigned char)(255 - 16 * y);
        }
    for (int y = 0; y < 8; y++)
        for (int x = 0; x < 8; x++) {
            int dx = 2 * x - 7, dy = 2 * y - 7;
            int v = 255 - 4 * (dx * dx + dy * dy);
            lum[y * 8 + x] = (unsigned char)(v < 40 ? 40 : v);
        }
    glGenTextures(2, names);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, names[0]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, 16, 16, 0, GL_RGB, GL_UNSIGNED_BYTE, rgb);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, names[1]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE8, 8, 8, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, lum);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glActiveTexture(GL_TEXTURE0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
}

static void quad(float x)
{
    static const float s1[4][2] = {{0.1f, 0.0f}, {1.0f, 0.1f}, {0.9f, 1.0f}, {0.0f, 0.9f}};
    static const float c[4][3] = {{1, 0.8f, 0.6f}, {0.6f, 1, 0.8f}, {0.8f, 0.6f, 1}, {1, 1, 1}};
    static const float pos[4][2] = {{0, 0}, {64, 0}, {64, 64}, {0, 64}};
    glBegin(GL_QUADS);
    for (int i = 0; i < 4; i++) {
        glColor3fv(c[i]);
        glSecondaryColor3f(0.3f * (i & 1), 0.2f * (i >> 1), 0.25f);
        glTexCoord2f(pos[i][0] / 64, pos[i][1] / 64);
        glMultiTexCoord2fv(GL_TEXTURE1, s1[i]);
        glVertex2f(x + pos[i][0], 16 + pos[i][1]);
    }
    glEnd();
}

void scene_draw(int frame)
{
    (void)frame;
    glViewport(0, 0, 256, 96);
    glDisable(GL_DITHER);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_LIGHTING);
    glShadeModel(GL_SMOOTH);
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    if (!names[0])
        make();
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 256, 0, 96, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    glActiveTexture(GL_TEXTURE0);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glActiveTexture(GL_TEXTURE1);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    quad(8);

    glActiveTexture(GL_TEXTURE0);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glActiveTexture(GL_TEXTURE1);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD);
    quad(96);

    glDisable(GL_TEXTURE_2D);
    glActiveTexture(GL_TEXTURE0);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_COLOR_SUM);
    quad(184);
    glDisable(GL_COLOR_SUM);
    glDisable(GL_TEXTURE_2D);
}
