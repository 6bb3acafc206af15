/* blend_fog: alpha-blended quads over a fogged background, 256x256, depth 24.
 * Background (perspective, depth test on): a receding floor of colored tiles with GL_LINEAR
 * fog (start 2, end 14) and a row of pillars with GL_EXP fog (density 0.12), fog color a pale
 * blue-gray that is also the clear color. Then, with depth test still on, a tilted
 * semi-transparent red quad in the world (fog applied before blending, GL_EXP2 density 0.08).
 * Overlay (ortho, depth test and fog off): four SRC_ALPHA/ONE_MINUS_SRC_ALPHA quads with
 * alpha 0.25..1 and an alpha ramp, one ONE/ONE additive quad and one
 * GL_FUNC_REVERSE_SUBTRACT quad. All state set explicitly; dither off. */
#include <GL/gl.h>

void scene_config(int *width, int *height, int *depth_bits, int *stencil_bits, int *accum_bits)
{
    *width = 256;
    *height = 256;
    *depth_bits = 24;
    *stencil_bits = 0;
    *accum_bits = 0;
}

static void set_common_state(void)
{
    glViewport(0, 0, 256, 256);
    glDisable(GL_DITHER);
    glDisable(GL_CULL_FACE);
    glDisable(GL_ALPHA_TEST);
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_COLOR_LOGIC_OP);
    glDisable(GL_BLEND);
    glBlendEquation(GL_FUNC_ADD);
    glBlendFunc(GL_ONE, GL_ZERO);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
    glShadeModel(GL_SMOOTH);
    glHint(GL_FOG_HINT, GL_NICEST);
    glFogi(GL_FOG_COORD_SRC, GL_FRAGMENT_DEPTH);
}

void scene_draw(int frame)
{
    (void)frame;
    static const GLfloat fogc[4] = {0.6f, 0.65f, 0.75f, 1.0f};
    set_common_state();
    glClearColor(0.6f, 0.65f, 0.75f, 1.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.1, 0.1, -0.1, 0.1, 0.1, 40.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);

    /* Floor: linear fog. */
    glEnable(GL_FOG);
    glFogfv(GL_FOG_COLOR, fogc);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 2.0f);
    glFogf(GL_FOG_END, 14.0f);
    glBegin(GL_QUADS);
    for (int i = 0; i < 16; i++)
        for (int j = 0; j < 8; j++) {
            float x0 = -4.03f + j, z0 = -1.01f - i * 1.23f;
            int odd = (i + j) & 1;
            glColor3f(odd ? 0.9f : 0.2f, odd ? 0.5f : 0.7f, odd ? 0.1f : 0.3f);
            glVertex3f(x0, -1.0f, z0);
            glVertex3f(x0 + 1, -1.0f, z0);
            glColor3f(odd ? 0.7f : 0.1f, odd ? 0.3f : 0.9f, odd ? 0.2f : 0.5f);
            glVertex3f(x0 + 1, -1.0f, z0 - 1.23f);
            glVertex3f(x0, -1.0f, z0 - 1.23f);
        }
    glEnd();

    /* Pillars: exponential fog. */
    glFogi(GL_FOG_MODE, GL_EXP);
    glFogf(GL_FOG_DENSITY, 0.12f);
    glBegin(GL_QUADS);
    for (int k = 0; k < 6; k++) {
        float z = -3.0f - 3.0f * k, x = (k & 1) ? 1.6f : -2.0f;
        glColor3f(0.95f, 0.9f, 0.85f);
        glVertex3f(x, -1.0f, z);
        glVertex3f(x + 0.5f, -1.0f, z);
        glColor3f(0.4f, 0.2f, 0.6f);
        glVertex3f(x + 0.5f, 1.5f, z);
        glVertex3f(x, 1.5f, z);
    }
    glEnd();

    /* A blended, fogged quad in the world (fog before blending). */
    glFogi(GL_FOG_MODE, GL_EXP2);
    glFogf(GL_FOG_DENSITY, 0.08f);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glDepthMask(GL_FALSE);
    glBegin(GL_QUADS);
    glColor4f(1.0f, 0.1f, 0.1f, 0.6f);
    glVertex3f(-1.5f, -0.8f, -2.5f);
    glVertex3f(1.5f, -0.8f, -9.0f);
    glColor4f(1.0f, 0.8f, 0.1f, 0.3f);
    glVertex3f(1.5f, 0.8f, -9.0f);
    glVertex3f(-1.5f, 0.8f, -2.5f);
    glEnd();
    glDepthMask(GL_TRUE);
    glDisable(GL_FOG);

    /* Overlay. */
    glDisable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 256.0, 0.0, 256.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    static const float a[4] = {0.25f, 0.5f, 0.75f, 1.0f};
    glBegin(GL_QUADS);
    for (int i = 0; i < 4; i++) {
        float x = 12.0f + 60.0f * i;
        glColor4f(0.1f, 0.3f + 0.2f * i, 0.9f, a[i]);
        glVertex2f(x, 200.0f);
        glVertex2f(x + 50.0f, 200.0f);
        glVertex2f(x + 50.0f, 244.0f);
        glVertex2f(x, 244.0f);
    }
    /* alpha ramp */
    glColor4f(1.0f, 1.0f, 1.0f, 0.0f);
    glVertex2f(12.0f, 170.0f);
    glColor4f(0.0f, 0.0f, 0.0f, 1.0f);
    glVertex2f(244.0f, 170.0f);
    glVertex2f(244.0f, 190.0f);
    glColor4f(1.0f, 1.0f, 1.0f, 0.0f);
    glVertex2f(12.0f, 190.0f);
    glEnd();
    /* additive */
    glBlendFunc(GL_ONE, GL_ONE);
    glBegin(GL_TRIANGLES);
    glColor4f(0.5f, 0.0f, 0.0f, 1.0f);
    glVertex2f(20.0f, 20.0f);
    glColor4f(0.0f, 0.5f, 0.0f, 1.0f);
    glVertex2f(120.0f, 20.0f);
    glColor4f(0.0f, 0.0f, 0.5f, 1.0f);
    glVertex2f(70.0f, 110.0f);
    glEnd();
    /* reverse subtract: dst - src */
    glBlendEquation(GL_FUNC_REVERSE_SUBTRACT);
    glBegin(GL_QUADS);
    glColor4f(0.3f, 0.3f, 0.3f, 1.0f);
    glVertex2f(140.0f, 20.0f);
    glVertex2f(236.0f, 20.0f);
    glColor4f(0.0f, 0.6f, 0.6f, 1.0f);
    glVertex2f(236.0f, 110.0f);
    glVertex2f(140.0f, 110.0f);
    glEnd();
    glBlendEquation(GL_FUNC_ADD);
    glBlendFunc(GL_ONE, GL_ZERO);
    glDisable(GL_BLEND);
}
