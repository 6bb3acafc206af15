/* near_clip: primitives crossing the near plane and vertices behind the eye, glFrustum
 * (near 1, far 50), depth test. A floor quad runs from behind the eye to the far
 * distance; a triangle (left) has one vertex between the eye and the near plane; another
 * (right, pink) has a vertex behind the eye; a narrow wall leans over the viewer with its
 * top edge behind the eye. Two red triangles lie entirely behind the eye / entirely
 * between the eye and the near plane and must not appear. 128x128, depth 24. */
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
    glClearColor(0.15f, 0.2f, 0.3f, 1.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0, 1.0, -1.0, 1.0, 1.0, 50.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glRotatef(8.0f, 0.0f, 0.0f, 1.0f);

    /* Floor from z=+6 (behind the eye) to z=-45, colors varying along it. */
    glBegin(GL_QUADS);
    glColor3f(1.0f, 0.2f, 0.2f);
    glVertex3f(-12.0f, -1.5f, 6.0f);
    glColor3f(1.0f, 1.0f, 0.2f);
    glVertex3f(12.0f, -1.5f, 6.0f);
    glColor3f(0.2f, 1.0f, 0.2f);
    glVertex3f(12.0f, -1.5f, -45.0f);
    glColor3f(0.2f, 0.2f, 1.0f);
    glVertex3f(-12.0f, -1.5f, -45.0f);
    glEnd();

    glBegin(GL_TRIANGLES);
    /* One vertex between the eye and the near plane. */
    glColor3f(1.0f, 0.5f, 0.0f);
    glVertex3f(-0.4f, 0.6f, -0.5f);
    glColor3f(0.0f, 1.0f, 1.0f);
    glVertex3f(-3.0f, -0.8f, -4.0f);
    glColor3f(1.0f, 0.0f, 1.0f);
    glVertex3f(-0.3f, -0.9f, -3.0f);
    /* One vertex behind the eye (w < 0). */
    glColor3f(1.0f, 1.0f, 1.0f);
    glVertex3f(0.8f, 0.3f, 2.0f);
    glColor3f(0.1f, 0.6f, 0.1f);
    glVertex3f(3.5f, -1.0f, -6.0f);
    glColor3f(0.6f, 0.1f, 0.6f);
    glVertex3f(1.0f, 2.0f, -7.0f);
    /* Entirely behind the eye: must not appear. */
    glColor3f(1.0f, 0.0f, 0.0f);
    glVertex3f(-2.0f, -1.0f, 3.0f);
    glColor3f(1.0f, 0.0f, 0.0f);
    glVertex3f(2.0f, -1.0f, 3.0f);
    glColor3f(1.0f, 0.0f, 0.0f);
    glVertex3f(0.0f, 2.0f, 3.0f);
    /* Entirely between the eye and the near plane: must not appear. */
    glColor3f(1.0f, 0.0f, 0.0f);
    glVertex3f(-0.3f, -0.3f, -0.6f);
    glColor3f(1.0f, 0.0f, 0.0f);
    glVertex3f(0.3f, -0.3f, -0.6f);
    glColor3f(1.0f, 0.0f, 0.0f);
    glVertex3f(0.0f, 0.3f, -0.6f);
    glEnd();

    /* A wall leaning over the viewer: its top edge is behind the eye. */
    glBegin(GL_QUADS);
    glColor3f(0.9f, 0.9f, 0.3f);
    glVertex3f(-1.5f, -1.5f, -9.0f);
    glColor3f(0.3f, 0.9f, 0.9f);
    glVertex3f(-0.5f, -1.5f, -9.0f);
    glColor3f(0.9f, 0.3f, 0.9f);
    glVertex3f(-0.5f, 6.0f, 1.5f);
    glColor3f(0.3f, 0.3f, 0.9f);
    glVertex3f(-1.5f, 6.0f, 1.5f);
    glEnd();
}
