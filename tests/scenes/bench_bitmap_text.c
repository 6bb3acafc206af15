/* bench_bitmap_text (benchmark): a screen of bitmap text, the way GLUT programs draw it:
 * 96 lines of 120 characters, each character one glBitmap of an 8x13 glyph (generated from
 * the character code) at the advancing raster position, colors per line. 11520 glBitmap
 * calls per frame. 1024x768. */
#include <GL/gl.h>

void scene_config(int *width, int *height, int *depth_bits, int *stencil_bits, int *accum_bits)
{
    *width = 1024;
    *height = 768;
    *depth_bits = 0;
    *stencil_bits = 0;
    *accum_bits = 0;
}

static GLubyte glyphs[128][13];

void scene_draw(int frame)
{
    static int ready;
    if (!ready) {
        for (int c = 0; c < 128; c++)
            for (int r = 0; r < 13; r++)
                glyphs[c][r] = (GLubyte)((c * 37 + r * 11) ^ (r & 1 ? 0x55 : 0xAA)) & 0x7E;
        ready = 1;
    }
    glViewport(0, 0, 1024, 768);
    glDisable(GL_DITHER);
    glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 1024, 0, 768, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (int line = 0; line < 96; line++) {
        glColor3f(0.5f + 0.5f * (line % 3 == 0), 0.5f + 0.5f * (line % 3 == 1), 0.5f + 0.5f * (line % 3 == 2));
        glRasterPos2i(4, 760 - 8 * line - 13);
        for (int k = 0; k < 120; k++)
            glBitmap(8, 13, 0, 0, 8, 0, glyphs[(k + line + frame) & 127]);
    }
}
