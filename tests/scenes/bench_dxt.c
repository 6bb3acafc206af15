/* bench_dxt (benchmark): S3TC textures. A 512 x 512 DXT1 texture (blocks made here, uploaded
 * once with glCompressedTexImage2D) on a full-screen quad, LINEAR, MODULATE with smooth
 * vertex colors, scrolled with the frame number; over it a 256 x 256 DXT5 texture whose
 * blocks change every frame (re-uploaded whole with glCompressedTexSubImage2D, as streamed
 * video or a texture atlas would be), blended with its interpolated alpha. 1024x768, depth 24,
 * dither off. So each frame pays 2 full-screen texture layers and the decoding of 4096 DXT5
 * blocks. */
#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>

void scene_config(int *width, int *height, int *depth_bits, int *stencil_bits, int *accum_bits)
{
    *width = 1024;
    *height = 768;
    *depth_bits = 24;
    *stencil_bits = 0;
    *accum_bits = 0;
}

enum { B1 = 128, B5 = 64 }; /* blocks per side */
static unsigned char dxt1[B1 * B1 * 8], dxt5[B5 * B5 * 16];
static GLuint tex[2];

/* A 5:6:5 color from a block position (smooth over the image). */
static unsigned rgb565(int x, int y, int k)
{
    unsigned r = (x * 31 / (B1 - 1) + k) & 31, g = (y * 63 / (B1 - 1) + 2 * k) & 63, b = ((x + y + k) / 4) & 31;
    return r << 11 | g << 5 | b;
}

static void color_block(unsigned char *p, unsigned c0, unsigned c1, unsigned bits)
{
    p[0] = c0 & 255, p[1] = c0 >> 8, p[2] = c1 & 255, p[3] = c1 >> 8;
    p[4] = bits & 255, p[5] = bits >> 8 & 255, p[6] = bits >> 16 & 255, p[7] = bits >> 24;
}

static void fill_dxt5(int frame)
{
    for (int y = 0; y < B5; y++)
        for (int x = 0; x < B5; x++) {
            unsigned char *p = dxt5 + 16 * (y * B5 + x);
            unsigned h = (unsigned)(x * 2654435761u ^ y * 40503u ^ frame * 97u);
            p[0] = (unsigned char)(160 + (x + frame) % 96), p[1] = (unsigned char)(30 + y % 64);
            for (int k = 2; k < 8; k++) p[k] = (unsigned char)(h >> (k * 3));
            color_block(p + 8, rgb565(2 * x, 2 * y, frame), rgb565(2 * y, 2 * x, 7), h * 2246822519u);
        }
}

static void build(void)
{
    for (int y = 0; y < B1; y++)
        for (int x = 0; x < B1; x++) {
            unsigned c0 = rgb565(x, y, 0), c1 = rgb565(B1 - 1 - y, x, 3);
            /* 4-color mode needs color0 > color1: order them (equal ones stay 3-color). */
            if (c0 < c1) {
                unsigned t = c0;
                c0 = c1, c1 = t;
            }
            color_block(dxt1 + 8 * (y * B1 + x), c0, c1, (unsigned)(x * 0x9E3779B9u ^ y * 0x85EBCA6Bu));
        }
    glGenTextures(2, tex);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 4 * B1, 4 * B1, 0, sizeof dxt1, dxt1);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    fill_dxt5(0);
    glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGBA_S3TC_DXT5_EXT, 4 * B5, 4 * B5, 0, sizeof dxt5, dxt5);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
}

void scene_draw(int frame)
{
    if (!tex[0])
        build();
    glDisable(GL_DITHER);
    glViewport(0, 0, 1024, 768);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glShadeModel(GL_SMOOTH);

    glBindTexture(GL_TEXTURE_2D, tex[0]);
    float o = 0.01f * frame;
    glBegin(GL_QUADS);
    glColor3f(1, 1, 1);
    glTexCoord2f(o, 0);
    glVertex2f(-1, -1);
    glColor3f(1, 0.8f, 0.6f);
    glTexCoord2f(o + 1.5f, 0);
    glVertex2f(1, -1);
    glColor3f(0.7f, 0.9f, 1);
    glTexCoord2f(o + 1.5f, 1.125f);
    glVertex2f(1, 1);
    glColor3f(0.9f, 1, 0.7f);
    glTexCoord2f(o, 1.125f);
    glVertex2f(-1, 1);
    glEnd();

    glBindTexture(GL_TEXTURE_2D, tex[1]);
    fill_dxt5(frame);
    glCompressedTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 4 * B5, 4 * B5, GL_COMPRESSED_RGBA_S3TC_DXT5_EXT, sizeof dxt5, dxt5);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glColor4f(1, 1, 1, 1);
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0);
    glVertex2f(-1, -1);
    glTexCoord2f(1, 0);
    glVertex2f(1, -1);
    glTexCoord2f(1, 1);
    glVertex2f(1, 1);
    glTexCoord2f(0, 1);
    glVertex2f(-1, 1);
    glEnd();
    glDisable(GL_BLEND);
    glDisable(GL_TEXTURE_2D);
}
