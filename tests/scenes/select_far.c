/* select_far: picking (5.2) as a program does it, then drawing what was picked. Four
 * overlapping squares in glOrtho(0, 128, 0, 128, -1, 1): a backdrop lying on the far plane
 * (z = -1, window z 1), and three others at window z 0.25, 0.5 and a tilted one from 0.6 to
 * the far plane. The program selects through a 3 x 3 pick region at several points (the
 * projection narrowed to it, like gluPickMatrix) and takes the hit with the smallest minimum
 * depth as the picked one; the squares are then drawn, the picked ones brighter, and each
 * pick's records are drawn as a row of bars whose heights are the top bits of their depth
 * words. Mesa writes a depth of 1 as the word 0 (its f32 product 2^32 wraps), so the
 * backdrop wins every pick it is part of; softgl writes what Mesa writes. 128x128, no depth
 * buffer, dither off. */
#include <GL/gl.h>

void scene_config(int *width, int *height, int *depth_bits, int *stencil_bits, int *accum_bits)
{
    *width = 128;
    *height = 128;
    *depth_bits = 0;
    *stencil_bits = 0;
    *accum_bits = 0;
}

static void square(float x0, float y0, float x1, float y1, float z0, float z1)
{
    glBegin(GL_QUADS);
    glVertex3f(x0, y0, z0);
    glVertex3f(x1, y0, z1);
    glVertex3f(x1, y1, z1);
    glVertex3f(x0, y1, z0);
    glEnd();
}

/* Window z w in glOrtho(..., -1, 1) is at z_obj = 1 - 2 w. */
static void object(int k)
{
    switch (k) {
    case 0: square(4, 40, 124, 124, -1.0f, -1.0f); break; /* the backdrop, window z 1 */
    case 1: square(20, 60, 60, 100, 0.5f, 0.5f); break;   /* 0.25 */
    case 2: square(50, 50, 90, 90, 0.0f, 0.0f); break;    /* 0.5 */
    case 3: square(70, 70, 110, 110, -0.2f, -1.0f); break; /* 0.6 .. 1 */
    }
}

static const float colors[4][3] = {{0.3f, 0.3f, 0.4f}, {0.6f, 0.2f, 0.2f}, {0.2f, 0.6f, 0.2f}, {0.2f, 0.2f, 0.6f}};

void scene_draw(int frame)
{
    (void)frame;
    glViewport(0, 0, 128, 128);
    glDisable(GL_DITHER);
    glDisable(GL_DEPTH_TEST);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    static const float picks[6][2] = {{30, 80}, {55, 70}, {100, 100}, {80, 80}, {10, 120}, {40, 45}};
    int picked[4] = {0, 0, 0, 0};
    GLuint words[6][16];
    int nwords[6];
    for (int p = 0; p < 6; p++) {
        GLuint buf[64];
        glSelectBuffer(64, buf);
        glRenderMode(GL_SELECT);
        glInitNames();
        glPushName(~0u);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        /* The 3 x 3 pixels around the pick point fill the view volume. */
        glOrtho(picks[p][0] - 1.5, picks[p][0] + 1.5, picks[p][1] - 1.5, picks[p][1] + 1.5, -1, 1);
        glMatrixMode(GL_MODELVIEW);
        for (int k = 0; k < 4; k++) {
            glLoadName(k);
            object(k);
        }
        int hits = glRenderMode(GL_RENDER);
        int best = -1;
        GLuint best_z = 0xFFFFFFFFu;
        nwords[p] = 0;
        for (int h = 0, i = 0; h < hits && i + 3 < 64; h++) {
            GLuint n = buf[i], zmin = buf[i + 1], zmax = buf[i + 2], name = buf[i + 3];
            if (zmin <= best_z) {
                best_z = zmin;
                best = (int)name;
            }
            if (nwords[p] + 2 <= 16) {
                words[p][nwords[p]++] = zmin;
                words[p][nwords[p]++] = zmax;
            }
            i += 3 + (int)n;
        }
        if (best >= 0 && best < 4)
            picked[best] = 1;
    }

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 128, 0, 128, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    for (int k = 0; k < 4; k++) {
        float s = picked[k] ? 1.6f : 1.0f;
        glColor3f(colors[k][0] * s, colors[k][1] * s, colors[k][2] * s);
        object(k);
    }
    /* The depth words: 6 rows of bars below the squares, heights from the top 5 bits. */
    for (int p = 0; p < 6; p++)
        for (int i = 0; i < nwords[p]; i++) {
            float h = (float)(words[p][i] >> 27);
            float x = 4.0f + (float)i * 7.0f;
            float y = 2.0f + (float)p * 6.0f;
            glColor3f(0.9f, 0.8f * (float)(i & 1), 0.3f);
            glRectf(x, y, x + 5.0f, y + 1.0f + h * 0.15f);
        }
}
