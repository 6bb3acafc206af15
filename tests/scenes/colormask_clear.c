/* colormask_clear: glClearColor/glClear under glColorMask variations, and partially masked
 * draws. The whole image is cleared to blue-gray, then cleared again with only red (and
 * alpha) writable, so the background is pink-ish. Then, in a 2x2 grid of quads drawn in
 * a smooth white->color gradient: bottom-left all channels, bottom-right green only,
 * top-left red+blue, top-right none (invisible). A diagonal triangle with blue only is
 * drawn over everything, and a final glClear with the color mask all off must change
 * nothing. 128x128, depth 16. */
#include <GL/gl.h>
#include <math.h>

void scene_config(int *width, int *height, int *depth_bits, int *stencil_bits, int *accum_bits)
{
    *width = 128;
    *height = 128;
    *depth_bits = 16;
    *stencil_bits = 0;
    *accum_bits = 0;
}

static void quad(float x0, float y0, float x1, float y1)
{
    glBegin(GL_QUADS);
    glColor4f(1.0f, 1.0f, 1.0f, 1.0f);
    glVertex2f(x0, y0);
    glColor4f(0.8f, 0.2f, 0.1f, 0.6f);
    glVertex2f(x1, y0);
    glColor4f(0.1f, 0.7f, 0.3f, 0.3f);
    glVertex2f(x1, y1);
    glColor4f(0.2f, 0.3f, 0.9f, 0.8f);
    glVertex2f(x0, y1);
    glEnd();
}

void scene_draw(int frame)
{
    (void)frame;
    glViewport(0, 0, 128, 128);
    glDisable(GL_DITHER);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glShadeModel(GL_SMOOTH);
    glDepthMask(GL_TRUE);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 128.0, 0.0, 128.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    /* Full clear. The clear values are multiples of 0.2, which convert to 8 bits exactly. */
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glClearColor(0.2f, 0.4f, 0.6f, 1.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    /* Red and alpha only. */
    glColorMask(GL_TRUE, GL_FALSE, GL_FALSE, GL_TRUE);
    glClearColor(0.8f, 0.0f, 0.0f, 0.4f);
    glClear(GL_COLOR_BUFFER_BIT);
    /* A depth-only clear with a different clear color must not touch color. */
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glClearColor(1.0f, 1.0f, 1.0f, 1.0f);
    glClear(GL_DEPTH_BUFFER_BIT);

    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    quad(6.0f, 6.0f, 60.0f, 60.0f);
    glColorMask(GL_FALSE, GL_TRUE, GL_FALSE, GL_FALSE);
    quad(68.0f, 6.0f, 122.0f, 60.0f);
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE);
    quad(6.0f, 68.0f, 60.0f, 122.0f);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    quad(68.0f, 68.0f, 122.0f, 122.0f);

    glColorMask(GL_FALSE, GL_FALSE, GL_TRUE, GL_FALSE);
    glBegin(GL_TRIANGLES);
    glColor3f(0.0f, 0.0f, 0.0f);
    glVertex2f(20.0f, 40.0f);
    glColor3f(1.0f, 1.0f, 1.0f);
    glVertex2f(110.0f, 90.0f);
    glColor3f(0.5f, 0.5f, 0.5f);
    glVertex2f(30.0f, 100.0f);
    glEnd();

    /* Everything masked: this clear must do nothing. */
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glClearColor(0.0f, 1.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
}
