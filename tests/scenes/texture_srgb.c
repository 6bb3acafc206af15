/* texture_srgb: EXT_texture_sRGB textures against Mesa's decoding. 512 x 256, dither off,
 * four 128 x 128 panels per row:
 * - top left: SRGB8, a 16 x 16 texture holding every byte value once in R (G and B the
 *   reversed and a shuffled order), NEAREST, GL_REPLACE: the decoding table itself;
 * - top, second: SRGB8_ALPHA8 pseudo-random 8 x 8 texels magnified LINEAR (decode before
 *   filtering), GL_MODULATE with a vertex color, blended by the texture's linear alpha;
 * - top, third: SLUMINANCE8_ALPHA8 of the same bytes, LINEAR, GL_REPLACE, blended;
 * - top right: SRGB8_ALPHA8 with CLAMP_TO_BORDER around it (texcoords -0.25..1.25), a border
 *   color that would change if it were decoded;
 * - bottom: a 256 x 256 SRGB8 texture with generated mipmaps (GL_GENERATE_MIPMAP: decode,
 *   average, re-encode) drawn at exactly 1/2 and 1/4 (levels 1 and 2, NEAREST_MIPMAP_NEAREST:
 *   lambda is exactly 1 and 2), and the same two at LINEAR_MIPMAP_NEAREST. */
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

static GLuint tex[5];
static unsigned char all[16 * 16 * 3], rnd[8 * 8 * 4], big[256 * 256 * 3];

static unsigned next(unsigned *s)
{
    *s ^= *s << 13;
    *s ^= *s >> 17;
    *s ^= *s << 5;
    return *s;
}

static void params(GLenum filter, GLenum wrap)
{
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrap);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrap);
}

static void build(void)
{
    unsigned seed = 777;
    glGenTextures(5, tex);
    for (int i = 0; i < 256; i++) {
        all[3 * i] = (unsigned char)i;
        all[3 * i + 1] = (unsigned char)(255 - i);
        all[3 * i + 2] = (unsigned char)(i * 37 + 11);
    }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_SRGB8_EXT, 16, 16, 0, GL_RGB, GL_UNSIGNED_BYTE, all);
    params(GL_NEAREST, GL_CLAMP_TO_EDGE);
    for (int i = 0; i < 8 * 8 * 4; i++) rnd[i] = (unsigned char)next(&seed);
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_SRGB8_ALPHA8_EXT, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, rnd);
    params(GL_LINEAR, GL_REPEAT);
    glBindTexture(GL_TEXTURE_2D, tex[2]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_SLUMINANCE8_ALPHA8_EXT, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, rnd);
    params(GL_LINEAR, GL_CLAMP_TO_EDGE);
    glBindTexture(GL_TEXTURE_2D, tex[3]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_SRGB8_ALPHA8_EXT, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, rnd);
    params(GL_LINEAR, GL_CLAMP_TO_BORDER);
    static const GLfloat border[4] = {0.25f, 0.5f, 0.75f, 1.0f};
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
    /* Smooth gradients plus noise, so every level has detail. */
    for (int y = 0; y < 256; y++)
        for (int x = 0; x < 256; x++) {
            unsigned char *p = big + 3 * (y * 256 + x);
            unsigned n = next(&seed);
            p[0] = (unsigned char)(x ^ y);
            p[1] = (unsigned char)((x + (n & 63)) & 255);
            p[2] = (unsigned char)(((x / 16 + y / 16) & 1) ? 230 : 20);
        }
    glBindTexture(GL_TEXTURE_2D, tex[4]);
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_SRGB8_EXT, 256, 256, 0, GL_RGB, GL_UNSIGNED_BYTE, big);
    params(GL_NEAREST_MIPMAP_NEAREST, GL_REPEAT);
}

static void panel(float x, float y, float w, float h, float s0, float s1)
{
    glBegin(GL_QUADS);
    glTexCoord2f(s0, s0);
    glVertex2f(x, y);
    glTexCoord2f(s1, s0);
    glVertex2f(x + w, y);
    glTexCoord2f(s1, s1);
    glVertex2f(x + w, y + h);
    glTexCoord2f(s0, s1);
    glVertex2f(x, y + h);
    glEnd();
}

void scene_draw(int frame)
{
    (void)frame;
    if (!tex[0])
        build();
    glDisable(GL_DITHER);
    glViewport(0, 0, 512, 256);
    glClearColor(0.2f, 0.1f, 0.3f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 512, 0, 256, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    panel(0, 128, 128, 128, 0, 1);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glColor4f(1.0f, 0.8f, 0.6f, 1.0f);
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    panel(128, 128, 128, 128, 0, 1);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glBindTexture(GL_TEXTURE_2D, tex[2]);
    panel(256, 128, 128, 128, 0, 1);
    glDisable(GL_BLEND);
    glBindTexture(GL_TEXTURE_2D, tex[3]);
    panel(384, 128, 128, 128, -0.25f, 1.25f);
    glBindTexture(GL_TEXTURE_2D, tex[4]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
    panel(0, 0, 128, 128, 0, 1);
    panel(128, 0, 64, 64, 0, 1);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST);
    panel(256, 0, 128, 128, 0, 1);
    panel(384, 0, 64, 64, 0, 1);
    glDisable(GL_TEXTURE_2D);
    glColor4f(1, 1, 1, 1);
}
