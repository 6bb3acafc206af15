/* tri_smooth: several overlapping, interpenetrating smooth-shaded triangles with a
 * GL_LESS depth test under glOrtho. 128x128, depth 24. */
#include <GL/gl.h>
#include <math.h>

void scene_config(int *width, int *height, int *depth_bits, int *stencil_bits, int *accum_bits)
{
    *width = 128;
    *height = 128;
    *depth_bits = 24;
    *stencil_bits = 0;
    *accum_bits = 0;
}

/* x, y, z, r, g, b per vertex; three vertices per triangle. Under glOrtho(.., -1, 1)
 * a larger z is nearer (window depth = (1 - z) / 2). */
static const float tris[][6] = {
    /* large background triangle, far */
    {-0.95f, -0.90f, -0.80f, 1.0f, 0.0f, 0.0f},
    {0.90f, -0.85f, -0.80f, 0.0f, 1.0f, 0.0f},
    {0.05f, 0.95f, -0.80f, 0.0f, 0.0f, 1.0f},
    /* tilted in depth: crosses the next one */
    {-0.80f, 0.60f, 0.70f, 1.0f, 1.0f, 0.0f},
    {0.70f, 0.40f, -0.70f, 0.0f, 1.0f, 1.0f},
    {-0.30f, -0.75f, -0.10f, 1.0f, 0.0f, 1.0f},
    {0.85f, 0.75f, 0.60f, 1.0f, 0.5f, 0.0f},
    {-0.60f, -0.20f, -0.60f, 0.2f, 0.2f, 0.9f},
    {0.50f, -0.90f, 0.20f, 0.9f, 0.9f, 0.9f},
    /* small, near, fractional coordinates */
    {-0.213f, 0.137f, 0.90f, 0.1f, 0.9f, 0.3f},
    {0.311f, 0.071f, 0.90f, 0.9f, 0.1f, 0.3f},
    {0.047f, 0.533f, 0.90f, 0.3f, 0.1f, 0.9f},
    /* thin sliver */
    {-0.97f, -0.55f, 0.30f, 1.0f, 1.0f, 1.0f},
    {0.96f, -0.48f, 0.30f, 0.0f, 0.0f, 0.0f},
    {0.96f, -0.44f, -0.30f, 0.5f, 0.8f, 0.2f},
    /* wound clockwise (culling is off, so it must draw) */
    {-0.90f, 0.95f, 0.50f, 0.6f, 0.3f, 0.1f},
    {-0.20f, 0.95f, -0.50f, 0.1f, 0.6f, 0.3f},
    {-0.90f, 0.20f, 0.00f, 0.3f, 0.1f, 0.6f},
};

void scene_draw(int frame)
{
    (void)frame;
    glViewport(0, 0, 128, 128);
    glDisable(GL_DITHER);
    glDisable(GL_CULL_FACE);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glShadeModel(GL_SMOOTH);
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    glBegin(GL_TRIANGLES);
    for (unsigned i = 0; i < sizeof tris / sizeof tris[0]; i++) {
        glColor3f(tris[i][3], tris[i][4], tris[i][5]);
        glVertex3f(tris[i][0], tris[i][1], tris[i][2]);
    }
    glEnd();
}
