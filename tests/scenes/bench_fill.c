/* bench_fill (benchmark): 50 overlapping full-screen Gouraud-shaded quads, each at its own
 * depth, drawn back to front with GL_LESS so every fragment passes (50 x 1024 x 768 =
 * 39.3 Mpix per frame), after a color+depth glClear. 1024x768, depth 24. */
#include <GL/gl.h>
#include <math.h>

#define QUADS 50

void scene_config(int *width, int *height, int *depth_bits, int *stencil_bits, int *accum_bits)
{
    *width = 1024;
    *height = 768;
    *depth_bits = 24;
    *stencil_bits = 0;
    *accum_bits = 0;
}

/* Per quad: four corner colors. */
static float colors[QUADS][4][3];
static int ready;

static void build(void)
{
    for (int q = 0; q < QUADS; q++)
        for (int c = 0; c < 4; c++)
            for (int k = 0; k < 3; k++)
                colors[q][c][k] = 0.5f + 0.5f * sinf(0.37f * q + 1.7f * c + 2.1f * k);
    ready = 1;
}

void scene_draw(int frame)
{
    if (!ready)
        build();
    glViewport(0, 0, 1024, 768);
    glDisable(GL_DITHER);
    glDisable(GL_CULL_FACE);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glShadeModel(GL_SMOOTH);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    /* Under glOrtho(.., -1, 1) window depth is (1 - z) / 2: quad 0 is at z = -0.9 (depth
     * 0.95, the farthest), each later one nearer, so all of them pass GL_LESS. */
    glBegin(GL_QUADS);
    for (int i = 0; i < QUADS; i++) {
        const float(*c)[3] = colors[(i + frame) % QUADS]; /* colors cycle with the frame */
        float z = -0.9f + 1.8f * (float)i / QUADS;
        glColor3fv(c[0]);
        glVertex3f(-1.0f, -1.0f, z);
        glColor3fv(c[1]);
        glVertex3f(1.0f, -1.0f, z);
        glColor3fv(c[2]);
        glVertex3f(1.0f, 1.0f, z);
        glColor3fv(c[3]);
        glVertex3f(-1.0f, 1.0f, z);
    }
    glEnd();
}
