/* lines_smooth: antialiased lines (GL_LINE_SMOOTH, 3.4.4) blended with SRC_ALPHA /
 * ONE_MINUS_SRC_ALPHA: six fans of 24 segments, each fan one width (1, 1.5, 2, 2.5, 3.5,
 * 5), the segments at 7.5 degree steps from a centre placed off the pixel grid, with smooth
 * per-vertex colors; below them a row of short horizontal, vertical and 45 degree segments
 * at fractional offsets. Pixel ortho. 256x256, no depth buffer, dither off. */
#include <GL/gl.h>
#include <math.h>

void scene_config(int *width, int *height, int *depth_bits, int *stencil_bits, int *accum_bits)
{
    *width = 256;
    *height = 256;
    *depth_bits = 0;
    *stencil_bits = 0;
    *accum_bits = 0;
}

void scene_draw(int frame)
{
    (void)frame;
    glViewport(0, 0, 256, 256);
    glDisable(GL_DITHER);
    glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 256, 0, 256, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_LINE_SMOOTH);
    glHint(GL_LINE_SMOOTH_HINT, GL_NICEST);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    static const float widths[6] = {1.0f, 1.5f, 2.0f, 2.5f, 3.5f, 5.0f};
    for (int f = 0; f < 6; f++) {
        float cx = 43.3f + (f % 3) * 85.0f, cy = 200.6f - (f / 3) * 85.0f;
        glLineWidth(widths[f]);
        glBegin(GL_LINES);
        for (int k = 0; k < 24; k++) {
            float a = (float)k * 7.5f * 3.14159265f / 180.0f;
            float r0 = 6.0f, r1 = 38.0f;
            glColor4f(1.0f, 0.9f, 0.3f, 1.0f);
            glVertex2f(cx + r0 * cosf(a), cy + r0 * sinf(a));
            glColor4f(0.2f + 0.03f * k, 0.5f, 1.0f - 0.03f * k, 1.0f);
            glVertex2f(cx + r1 * cosf(a), cy + r1 * sinf(a));
        }
        glEnd();
    }
    /* Short segments at fractional offsets: horizontal, vertical, diagonal. */
    for (int i = 0; i < 12; i++) {
        float w = 1.0f + 0.5f * (i % 6);
        float x = 10.0f + i * 20.0f + 0.125f * i, y = 12.0f + 0.37f * i;
        glLineWidth(w);
        glBegin(GL_LINES);
        glColor4f(1.0f, 1.0f, 1.0f, 1.0f);
        glVertex2f(x, y);
        glVertex2f(x + 12.0f, y);
        glVertex2f(x + 0.5f, y + 8.0f);
        glVertex2f(x + 0.5f, y + 26.0f);
        glVertex2f(x + 4.0f, y + 30.0f);
        glVertex2f(x + 16.0f, y + 42.0f);
        glEnd();
    }
    glDisable(GL_BLEND);
    glDisable(GL_LINE_SMOOTH);
    glLineWidth(1.0f);
}
