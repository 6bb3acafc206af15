/* s3tc_decode: the S3TC decoder against Mesa's. Four 128 x 128 textures of pseudo-random
 * blocks (RGB_DXT1, RGBA_DXT1, DXT3, DXT5: 1024 blocks each, every mode and index), uploaded
 * with glCompressedTexImage2D and drawn texel for texel (NEAREST, one texel per pixel) side by
 * side: the top row shows each texel's RGB (GL_REPLACE), the bottom row its alpha as gray
 * (GL_COMBINE, REPLACE of the texture's SRC_ALPHA). So the image is the decoded texels, and
 * tests/compare_mesa.rs requires it to be identical to llvmpipe's. 512 x 256, dither off. */
#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>

void scene_config(int *width, int *height, int *depth_bits, int *stencil_bits, int *accum_bits)
{
    *width = 512;
    *height = 256;
    *depth_bits = 0;
    *stencil_bits = 0;
    *accum_bits = 0;
}

static const GLenum FORMATS[4] = {GL_COMPRESSED_RGB_S3TC_DXT1_EXT, GL_COMPRESSED_RGBA_S3TC_DXT1_EXT,
                                  GL_COMPRESSED_RGBA_S3TC_DXT3_EXT, GL_COMPRESSED_RGBA_S3TC_DXT5_EXT};
static GLuint tex[4];
static unsigned char blocks[32 * 32 * 16];

static unsigned next(unsigned *s)
{
    *s ^= *s << 13;
    *s ^= *s >> 17;
    *s ^= *s << 5;
    return *s;
}

static void build(void)
{
    unsigned seed = 12345;
    glGenTextures(4, tex);
    for (int f = 0; f < 4; f++) {
        int bb = f < 2 ? 8 : 16;
        for (int i = 0; i < 32 * 32 * bb; i++) blocks[i] = (unsigned char)next(&seed);
        glBindTexture(GL_TEXTURE_2D, tex[f]);
        glCompressedTexImage2D(GL_TEXTURE_2D, 0, FORMATS[f], 128, 128, 0, 32 * 32 * bb, blocks);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    }
}

void scene_draw(int frame)
{
    (void)frame;
    if (!tex[0])
        build();
    glDisable(GL_DITHER);
    glViewport(0, 0, 512, 256);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 512, 0, 256, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_TEXTURE_2D);
    for (int row = 0; row < 2; row++) {
        if (row == 0) {
            glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
        } else {
            glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
            glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_REPLACE);
            glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_TEXTURE);
            glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_RGB, GL_SRC_ALPHA);
        }
        for (int f = 0; f < 4; f++) {
            float x = 128.0f * f, y = row ? 0.0f : 128.0f;
            glBindTexture(GL_TEXTURE_2D, tex[f]);
            glBegin(GL_QUADS);
            glTexCoord2f(0, 0);
            glVertex2f(x, y);
            glTexCoord2f(1, 0);
            glVertex2f(x + 128, y);
            glTexCoord2f(1, 1);
            glVertex2f(x + 128, y + 128);
            glTexCoord2f(0, 1);
            glVertex2f(x, y + 128);
            glEnd();
        }
    }
    glDisable(GL_TEXTURE_2D);
}
