/* stencil_mask: a stencil mask built with several ops, then colored geometry drawn only where
 * the stencil test passes. 256x256, depth 16, stencil 8, color writes off while building.
 *   1. clear stencil 0; disc (r = 90) with ALWAYS/REPLACE ref 1 -> 1 inside;
 *   2. horizontal bar with INCR -> 2 where it overlaps the disc, 1 outside it;
 *   3. triangle with INVERT -> 255/254/253 inside it (from 0/1/2);
 *   4. square with DECR (on 0 it stays 0) and a second, masked INCR_WRAP band
 *      (glStencilMask(0x01)) over the lower part.
 * Then a smooth background is drawn where stencil EQUAL 0, a green-blue gradient where
 * EQUAL 1, orange where EQUAL 2, yellow where ref 250 LESS stencil (the inverted values), and a
 * magenta diagonal stripe NOTEQUAL 1 with value mask 0x03 on top (blended 50%). Dither off. */
#include <GL/gl.h>
#include <math.h>

void scene_config(int *width, int *height, int *depth_bits, int *stencil_bits, int *accum_bits)
{
    *width = 256;
    *height = 256;
    *depth_bits = 16;
    *stencil_bits = 8;
    *accum_bits = 0;
}

static void rect(float x0, float y0, float x1, float y1)
{
    glBegin(GL_QUADS);
    glVertex2f(x0, y0);
    glVertex2f(x1, y0);
    glVertex2f(x1, y1);
    glVertex2f(x0, y1);
    glEnd();
}

static void grad_rect(const float *c0, const float *c1)
{
    glBegin(GL_QUADS);
    glColor4fv(c0);
    glVertex2f(0, 0);
    glVertex2f(256, 0);
    glColor4fv(c1);
    glVertex2f(256, 256);
    glVertex2f(0, 256);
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
    glDisable(GL_FOG);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_COLOR_LOGIC_OP);
    glShadeModel(GL_SMOOTH);
    glDepthMask(GL_TRUE);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 256.0, 0.0, 256.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glStencilMask(0xFF);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClearStencil(0);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);

    /* Build the mask. */
    glEnable(GL_STENCIL_TEST);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glStencilFunc(GL_ALWAYS, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glBegin(GL_TRIANGLE_FAN);
    glVertex2f(128.0f, 128.0f);
    for (int i = 0; i <= 64; i++) {
        float a = 6.2831853f * i / 64;
        glVertex2f(128.0f + 90.0f * cosf(a), 128.0f + 90.0f * sinf(a));
    }
    glEnd();
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
    rect(10.0f, 100.0f, 246.0f, 150.0f);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INVERT);
    glBegin(GL_TRIANGLES);
    glVertex2f(150.0f, 20.0f);
    glVertex2f(250.0f, 60.0f);
    glVertex2f(200.0f, 200.0f);
    glEnd();
    glStencilOp(GL_KEEP, GL_KEEP, GL_DECR);
    rect(20.0f, 180.0f, 90.0f, 250.0f);
    glStencilMask(0x01);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR_WRAP);
    rect(30.0f, 30.0f, 120.0f, 70.0f);
    glStencilMask(0xFF);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);

    /* Draw where the stencil passes. */
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    static const float bg0[4] = {0.1f, 0.1f, 0.3f, 1}, bg1[4] = {0.3f, 0.1f, 0.1f, 1};
    static const float g0[4] = {0.0f, 0.8f, 0.3f, 1}, g1[4] = {0.0f, 0.3f, 0.9f, 1};
    static const float o0[4] = {1.0f, 0.5f, 0.0f, 1}, o1[4] = {0.8f, 0.3f, 0.1f, 1};
    static const float y0[4] = {1.0f, 1.0f, 0.2f, 1}, y1[4] = {0.9f, 0.7f, 0.1f, 1};
    glStencilFunc(GL_EQUAL, 0, 0xFF);
    grad_rect(bg0, bg1);
    glStencilFunc(GL_EQUAL, 1, 0xFF);
    grad_rect(g0, g1);
    glStencilFunc(GL_EQUAL, 2, 0xFF);
    grad_rect(o0, o1);
    glStencilFunc(GL_LESS, 250, 0xFF); /* 250 < stencil */
    grad_rect(y0, y1);

    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glStencilFunc(GL_NOTEQUAL, 1, 0x03);
    glBegin(GL_QUADS);
    glColor4f(1.0f, 0.0f, 1.0f, 0.5f);
    glVertex2f(0.0f, 20.0f);
    glVertex2f(20.0f, 0.0f);
    glVertex2f(256.0f, 236.0f);
    glVertex2f(236.0f, 256.0f);
    glEnd();
    glDisable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ZERO);
    glStencilFunc(GL_ALWAYS, 0, 0xFF);
    glDisable(GL_STENCIL_TEST);
}
