/* bench_vertex_calls (benchmark): the cost of one immediate-mode call. One glBegin(GL_POINTS)
 * with 1,000,000 glVertex3f calls at a point outside the view volume (so nothing is
 * rasterized: the time is the call, the capture into the batch, the transform and the
 * rejection), after a glColor3f. ms/frame divided by 10^6 is the time per glVertex3f in us.
 * 256x256, no depth buffer. */
#include <GL/gl.h>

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
    glViewport(0, 0, 256, 256);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glColor3f(1.0f, (float)(frame & 1), 0.0f);
    glBegin(GL_POINTS);
    for (int i = 0; i < 1000000; i++)
        glVertex3f(2.0f, 2.0f, 0.0f);
    glEnd();
    /* One visible point so the image is not empty. */
    glBegin(GL_POINTS);
    glVertex3f(0.0f, 0.0f, 0.0f);
    glEnd();
}
