/* matrix_stack: colored quads placed with glPushMatrix/glPopMatrix and composed
 * glRotated/glScalef/glTranslated/glMultMatrixf/glLoadTransposeMatrixf/glLoadMatrixd, on
 * both the modelview and the projection stack. Top row: a rotated+scaled quad, a nested
 * push/pop pair, a 3D rotation about (1,1,1). Middle row: a shear by glMultMatrixf, a
 * glLoadTransposeMatrixf placement, a projection-stack push with a different glOrtho.
 * Bottom: a five-segment "arm" built by chained translate/rotate/scale with a push/pop per
 * joint, and a glLoadMatrixd placement. 256x256, no depth buffer. */
#include <GL/gl.h>
#include <math.h>

void scene_config(int *width, int *height, int *depth_bits, int *stencil_bits, int *accum_bits)
{
    *width = 256;
    *height = 256;
    *depth_bits = 0;
    *stencil_bits = 0;
    *accum_bits = 0;
}

/* The square [-1,1]^2 with a smooth gradient from a darker to a lighter shade of (r,g,b). */
static void quad(float r, float g, float b)
{
    glBegin(GL_QUADS);
    glColor3f(0.3f * r, 0.3f * g, 0.3f * b);
    glVertex2f(-1.0f, -1.0f);
    glColor3f(r, 0.6f * g, b);
    glVertex2f(1.0f, -1.0f);
    glColor3f(r, g, b);
    glVertex2f(1.0f, 1.0f);
    glColor3f(0.6f * r, g, 0.6f * b);
    glVertex2f(-1.0f, 1.0f);
    glEnd();
}

void scene_draw(int frame)
{
    (void)frame;
    glViewport(0, 0, 256, 256);
    glDisable(GL_DITHER);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glShadeModel(GL_SMOOTH);
    glClearColor(0.12f, 0.12f, 0.12f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-8.0, 8.0, -8.0, 8.0, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.05f, -0.03f, 0.0f); /* a global offset every draw below inherits */

    /* Top row. */
    glPushMatrix();
    glTranslated(-5.3, 5.2, 0.0);
    glRotated(30.0, 0.0, 0.0, 1.0);
    glScalef(1.6f, 0.8f, 1.0f);
    quad(1.0f, 0.3f, 0.3f);
    glPopMatrix();

    glPushMatrix();
    glTranslated(0.0, 5.4, 0.0);
    glScalef(1.8f, 1.8f, 1.0f);
    quad(0.3f, 1.0f, 0.3f);
    glPushMatrix();
    glRotated(45.0, 0.0, 0.0, 1.0);
    glScalef(0.5f, 0.5f, 1.0f);
    quad(1.0f, 1.0f, 0.3f);
    glPopMatrix();
    glTranslated(0.9, -0.9, 0.0);
    glScalef(0.25f, 0.25f, 1.0f);
    quad(0.3f, 0.3f, 1.0f);
    glPopMatrix();

    glPushMatrix();
    glTranslated(5.2, 5.3, 0.0);
    glRotated(50.0, 1.0, 1.0, 1.0);
    glScalef(1.5f, 1.5f, 1.5f);
    quad(1.0f, 0.3f, 1.0f);
    glPopMatrix();

    /* Middle row: a shear (column-major, x += 0.6 y) by glMultMatrixf. */
    glPushMatrix();
    {
        static const GLfloat shear[16] = {1, 0, 0, 0, 0.6f, 1, 0, 0, 0, 0, 1, 0, -5.5f, 0, 0, 1};
        glMultMatrixf(shear);
        glScalef(1.3f, 1.3f, 1.0f);
        quad(0.3f, 1.0f, 1.0f);
    }
    glPopMatrix();

    /* Row-major matrix: rotate ~20 degrees, scale 1.4, translate (0.2, -0.4). Replaces the
     * whole modelview matrix, including the global offset. */
    glPushMatrix();
    {
        const double a = 20.0 * 3.14159265358979 / 180.0;
        const GLfloat c = (GLfloat)(1.4 * cos(a)), s = (GLfloat)(1.4 * sin(a));
        const GLfloat rm[16] = {c, -s, 0, 0.2f, s, c, 0, -0.4f, 0, 0, 1, 0, 0, 0, 0, 1};
        glLoadTransposeMatrixf(rm);
        quad(1.0f, 0.6f, 0.2f);
    }
    glPopMatrix();

    /* Projection stack: a different glOrtho for one quad, then back. */
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glLoadIdentity();
    glOrtho(-4.0, 4.0, -4.0, 4.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    glLoadIdentity();
    glTranslated(2.7, 0.1, 0.0);
    glRotated(-15.0, 0.0, 0.0, 1.0);
    glScalef(0.7f, 1.0f, 1.0f);
    quad(0.6f, 0.4f, 1.0f);
    glPopMatrix();
    glMatrixMode(GL_PROJECTION);
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);

    /* Bottom: a five-segment arm, one push per joint, popped all at the end. */
    glPushMatrix();
    glTranslated(-6.5, -6.0, 0.0);
    for (int i = 0; i < 5; i++) {
        glRotated(14.0 + 4.0 * i, 0.0, 0.0, 1.0);
        glPushMatrix();
        glTranslated(1.0, 0.0, 0.0);
        glScalef(1.0f, 0.35f, 1.0f);
        quad(1.0f - 0.15f * i, 0.3f + 0.15f * i, 0.5f);
        glPopMatrix();
        glTranslated(2.0, 0.0, 0.0);
        glScalef(0.9f, 0.9f, 1.0f);
        glPushMatrix(); /* left pushed: popped below */
    }
    for (int i = 0; i < 5; i++)
        glPopMatrix();
    glPopMatrix();

    /* glLoadMatrixd (column-major) of a scale by 1.1 and translation (5.5, -5.5). */
    glPushMatrix();
    {
        static const GLdouble m[16] = {1.1, 0, 0, 0, 0, 1.1, 0, 0, 0, 0, 1, 0, 5.5, -5.5, 0, 1};
        glLoadMatrixd(m);
        quad(0.9f, 0.9f, 0.9f);
    }
    glPopMatrix();

    /* After balanced pushes and pops this is the global offset again. */
    glTranslated(0.0, -7.0, 0.0);
    glScalef(0.5f, 0.5f, 1.0f);
    quad(1.0f, 0.2f, 0.6f);
}
