/* lines_wide_stipple: non-antialiased wide lines of widths 1..5 in a fan of directions
 * (bottom half), and stippled GL_LINE_STRIPs and GL_LINE_LOOPs with several patterns and
 * repeat factors, at widths 1 to 3 (top half). The stippled vertices lie on pixel centres:
 * the counter advances per fragment (3.4.2) and a segment's fragment count is then exactly
 * its major-axis length, so the phase at every joint is unambiguous (llvmpipe advances it
 * by the segment's length, which agrees only then). Smooth per-vertex colors, pixel ortho.
 * 256x256, no depth buffer, dither off. */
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
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_LIGHTING);
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);
    glDisable(GL_LINE_SMOOTH);
    glDisable(GL_LINE_STIPPLE);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glShadeModel(GL_SMOOTH);
    glClearColor(0.05f, 0.05f, 0.05f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 256.0, 0.0, 256.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    /* Wide lines: five fans (one per width), 7 directions each, from a common centre. */
    for (int w = 1; w <= 5; w++) {
        glLineWidth((float)w);
        float cx = 8.3f + 49.0f * (float)(w - 1), cy = 10.6f;
        glBegin(GL_LINES);
        for (int k = 0; k < 7; k++) {
            float a = 0.12f + 1.5f * (float)k / 6.0f;
            glColor3f(1.0f, 0.3f + 0.1f * (float)k, 0.2f);
            glVertex2f(cx, cy);
            glColor3f(0.2f, 0.5f, 1.0f - 0.1f * (float)k);
            glVertex2f(cx + 40.0f * cosf(a), cy + 100.0f * sinf(a));
        }
        glEnd();
    }

    /* Stippled strips: zigzags with different patterns and factors. */
    glEnable(GL_LINE_STIPPLE);
    static const struct {
        int factor;
        unsigned short pattern;
        float width;
    } st[6] = {{1, 0x00FF, 1}, {2, 0x0F0F, 1}, {3, 0xAAAA, 1}, {1, 0x3F07, 3}, {4, 0x00FF, 1}, {2, 0xF0F0, 3}};
    for (int s = 0; s < 6; s++) {
        glLineStipple(st[s].factor, st[s].pattern);
        glLineWidth(st[s].width);
        glBegin(GL_LINE_STRIP);
        for (int i = 0; i < 9; i++) {
            float x = 6.5f + 15.0f * (float)i;
            float y = 130.5f + 19.0f * (float)s + ((i & 1) ? (float)(7 + i) : 0.0f);
            glColor3f(0.3f + 0.08f * (float)i, 1.0f - 0.1f * (float)s, 0.4f);
            glVertex2f(x, y);
        }
        glEnd();
    }
    /* Stippled loops: polygons whose closing edge continues the pattern. */
    for (int s = 0; s < 4; s++) {
        glLineStipple(1 + s, (unsigned short)(0x1F3F >> s | 0x8001));
        glLineWidth(s == 3 ? 2.0f : 1.0f);
        float cx = 175.0f + 40.0f * (float)(s % 2), cy = 150.0f + 55.0f * (float)(s / 2);
        glBegin(GL_LINE_LOOP);
        for (int i = 0; i < 5 + s; i++) {
            float a = 0.2f + 6.2831853f * (float)i / (float)(5 + s);
            glColor3f(0.9f, 0.2f + 0.12f * (float)i, 0.9f - 0.1f * (float)i);
            glVertex2f(floorf(cx + 17.0f * cosf(a)) + 0.5f, floorf(cy + 22.0f * sinf(a)) + 0.5f);
        }
        glEnd();
    }
    glDisable(GL_LINE_STIPPLE);
    glLineWidth(1.0f);
}
