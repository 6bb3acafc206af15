/* tex_floor: a checkerboard floor in perspective. 256x256 RGB texture (8x8 checks of
 * 32 texels, two colors) with mipmaps built by GL_GENERATE_MIPMAP, GL_LINEAR_MIPMAP_LINEAR
 * min filter, LINEAR mag, REPEAT, texture coordinates 0..16 over the floor so the far part is
 * strongly minified. MODULATE with white. glFrustum, depth test, dither off. 256x256. */
#include <GL/gl.h>

void scene_config(int *width, int *height, int *depth_bits, int *stencil_bits, int *accum_bits)
{
    *width = 256;
    *height = 256;
    *depth_bits = 24;
    *stencil_bits = 0;
    *accum_bits = 0;
}

static unsigned char tex[256 * 256 * 3];
static GLuint name;

void scene_draw(int frame)
{
    (void)frame;
    glViewport(0, 0, 256, 256);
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
    glClearColor(0.3f, 0.4f, 0.6f, 1.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    if (!name) {
        for (int y = 0; y < 256; y++)
            for (int x = 0; x < 256; x++) {
                int c = ((x >> 5) ^ (y >> 5)) & 1;
                unsigned char *p = tex + 3 * (y * 256 + x);
                p[0] = c ? 230 : 40;
                p[1] = c ? 220 : 60;
                p[2] = c ? 200 : 120;
            }
        glGenTextures(1, &name);
    }
    glBindTexture(GL_TEXTURE_2D, name);
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, 256, 256, 0, GL_RGB, GL_UNSIGNED_BYTE, tex);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);

    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 60.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glRotatef(20.0f, 0.0f, 1.0f, 0.0f);

    glColor4f(1, 1, 1, 1);
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0), glVertex3f(-20, -1, -1);
    glTexCoord2f(16, 0), glVertex3f(20, -1, -1);
    glTexCoord2f(16, 16), glVertex3f(20, -1, -50);
    glTexCoord2f(0, 16), glVertex3f(-20, -1, -50);
    glEnd();
    glDisable(GL_TEXTURE_2D);
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_FALSE);
}
