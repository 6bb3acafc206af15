/* GLUT's teapot: a lit solid teapot (glFrontFace(GL_CW) with back faces culled, as GLUT's
 * documentation says to do for its clockwise teapot) and a wire teapot beside it, under
 * gluPerspective/gluLookAt. */
#include <GL/glut.h>

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPushMatrix();
    glTranslatef(-1.1f, 0.0f, 0.0f);
    glRotatef(30.0f, 0.0f, 1.0f, 0.0f);
    glEnable(GL_LIGHTING);
    glEnable(GL_CULL_FACE);
    glFrontFace(GL_CW);
    glColor3f(0.9f, 0.6f, 0.3f);
    glutSolidTeapot(0.8);
    glFrontFace(GL_CCW);
    glDisable(GL_CULL_FACE);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(1.2f, 0.2f, 0.0f);
    glRotatef(-40.0f, 0.0f, 1.0f, 0.0f);
    glDisable(GL_LIGHTING);
    glColor3f(0.6f, 0.8f, 1.0f);
    glutWireTeapot(0.6);
    glPopMatrix();
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, (double)w / h, 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 1.5, 6.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(320, 240);
    glutCreateWindow("teapot");
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHT0);
    glEnable(GL_COLOR_MATERIAL);
    const float pos[] = {2.0f, 4.0f, 5.0f, 0.0f};
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
