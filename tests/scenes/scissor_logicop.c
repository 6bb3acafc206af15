/* scissor_logicop: scissor boxes and glLogicOp drawing. 256x256, depth 16.
 *   1. full clear, smooth background quad;
 *   2. three scissored glClear boxes in different colors, one partly outside the window;
 *   3. a smooth triangle drawn with the scissor box limiting it to a band;
 *   4. GL_COLOR_LOGIC_OP with GL_XOR: two overlapping gradient quads (the second XOR cancels
 *      the first where they overlap back to the background), a quad drawn twice with XOR
 *      (invisible), GL_INVERT on a strip, GL_AND and GL_OR quads, and a scissored XOR quad.
 * Dither off, blending off (logic op replaces it anyway). */
#include <GL/gl.h>

void scene_config(int *width, int *height, int *depth_bits, int *stencil_bits, int *accum_bits)
{
    *width = 256;
    *height = 256;
    *depth_bits = 16;
    *stencil_bits = 0;
    *accum_bits = 0;
}

static void quad(float x0, float y0, float x1, float y1, const float *c0, const float *c1)
{
    glBegin(GL_QUADS);
    glColor3fv(c0);
    glVertex2f(x0, y0);
    glColor3fv(c1);
    glVertex2f(x1, y0);
    glVertex2f(x1, y1);
    glColor3fv(c0);
    glVertex2f(x0, y1);
    glEnd();
}

void scene_draw(int frame)
{
    (void)frame;
    glViewport(0, 0, 256, 256);
    glDisable(GL_DITHER);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glDisable(GL_BLEND);
    glDisable(GL_ALPHA_TEST);
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_FOG);
    glDisable(GL_COLOR_LOGIC_OP);
    glDisable(GL_SCISSOR_TEST);
    glLogicOp(GL_COPY);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glShadeModel(GL_SMOOTH);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 256.0, 0.0, 256.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    glScissor(0, 0, 256, 256);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    static const float bg0[3] = {0.2f, 0.2f, 0.25f}, bg1[3] = {0.35f, 0.3f, 0.2f};
    quad(0, 0, 256, 256, bg0, bg1);

    glEnable(GL_SCISSOR_TEST);
    glScissor(10, 10, 60, 40);
    glClearColor(0.8f, 0.2f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glScissor(40, 30, 50, 50);
    glClearColor(0.2f, 0.8f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glScissor(220, 200, 100, 100); /* extends past the window */
    glClearColor(0.2f, 0.2f, 0.8f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);

    glScissor(0, 100, 256, 40);
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.9f, 0.1f);
    glVertex2f(5.0f, 60.0f);
    glColor3f(0.1f, 0.9f, 1.0f);
    glVertex2f(250.0f, 90.0f);
    glColor3f(1.0f, 0.1f, 0.9f);
    glVertex2f(120.0f, 250.0f);
    glEnd();
    glDisable(GL_SCISSOR_TEST);

    glEnable(GL_COLOR_LOGIC_OP);
    glLogicOp(GL_XOR);
    static const float a0[3] = {1.0f, 0.0f, 0.5f}, a1[3] = {0.0f, 1.0f, 0.5f};
    static const float b0[3] = {0.5f, 0.5f, 1.0f}, b1[3] = {1.0f, 0.25f, 0.0f};
    quad(110, 10, 200, 80, a0, a1);
    quad(150, 40, 240, 95, a0, a1); /* same colors at different x: overlap XORs partially */
    quad(20, 150, 90, 240, b0, b1);
    quad(20, 150, 90, 240, b0, b1); /* XOR twice: back to the original */
    glLogicOp(GL_INVERT);
    quad(100, 150, 116, 250, b0, b1);
    glLogicOp(GL_AND);
    quad(125, 150, 165, 250, b0, b1);
    glLogicOp(GL_OR);
    quad(175, 150, 215, 250, a0, b1);
    glEnable(GL_SCISSOR_TEST);
    glScissor(225, 150, 20, 40);
    glLogicOp(GL_XOR);
    quad(220, 140, 250, 250, b0, a1);
    glDisable(GL_SCISSOR_TEST);
    glScissor(0, 0, 256, 256);
    glLogicOp(GL_COPY);
    glDisable(GL_COLOR_LOGIC_OP);
}
