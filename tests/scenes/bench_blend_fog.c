/* bench_blend_fog (benchmark): 20 full-screen alpha-blended quads (SRC_ALPHA /
 * ONE_MINUS_SRC_ALPHA) with GL_LINEAR fog, drawn back to front under a perspective-free ortho
 * with depth test LEQUAL (all pass), after a color+depth glClear. Each quad is tilted in z so
 * the fog factor varies across it (20 x 1024 x 768 = 15.7 Mpix blended and fogged per
 * frame). 1024x768, depth 24. */
#include <GL/gl.h>
#include <math.h>

#define QUADS 20

void scene_config(int *width, int *height, int *depth_bits, int *stencil_bits, int *accum_bits)
{
    *width = 1024;
    *height = 768;
    *depth_bits = 24;
    *stencil_bits = 0;
    *accum_bits = 0;
}

void scene_draw(int frame)
{
    static const GLfloat fogc[4] = {0.5f, 0.55f, 0.6f, 1.0f};
    glViewport(0, 0, 1024, 768);
    glDisable(GL_DITHER);
    glDisable(GL_CULL_FACE);
    glDisable(GL_ALPHA_TEST);
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_COLOR_LOGIC_OP);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glShadeModel(GL_SMOOTH);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.0, 1.0, -1.0, 1.0, 0.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    glEnable(GL_FOG);
    glFogi(GL_FOG_COORD_SRC, GL_FRAGMENT_DEPTH);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 1.0f);
    glFogf(GL_FOG_END, 28.0f);
    glFogfv(GL_FOG_COLOR, fogc);
    glHint(GL_FOG_HINT, GL_DONT_CARE);
    glEnable(GL_BLEND);
    glBlendEquation(GL_FUNC_ADD);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);

    glBegin(GL_QUADS);
    for (int i = 0; i < QUADS; i++) {
        int k = (i + frame) % QUADS;
        float zf = -27.0f + 1.2f * i, zn = zf + 1.0f; /* far edge (left) and near edge (right) */
        float r = 0.5f + 0.5f * sinf(0.7f * k), g = 0.5f + 0.5f * sinf(0.7f * k + 2.1f),
              b = 0.5f + 0.5f * sinf(0.7f * k + 4.2f);
        glColor4f(r, g, b, 0.35f);
        glVertex3f(-1.0f, -1.0f, zf);
        glColor4f(g, b, r, 0.65f);
        glVertex3f(1.0f, -1.0f, zn);
        glColor4f(b, r, g, 0.5f);
        glVertex3f(1.0f, 1.0f, zn);
        glColor4f(r, b, g, 0.2f);
        glVertex3f(-1.0f, 1.0f, zf);
    }
    glEnd();
    glDisable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ZERO);
    glDisable(GL_FOG);
}
