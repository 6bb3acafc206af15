/* A GLU quadric scene in a GLUT window: lit gluSphere, gluCylinder with gluDisk caps, and a
 * gluPartialDisk drawn as lines, under gluPerspective/gluLookAt. */
#include <GL/glut.h>

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    GLUquadric *q = gluNewQuadric();
    gluQuadricNormals(q, GLU_SMOOTH);
    glPushMatrix();
    glTranslatef(-1.8f, 0.0f, 0.0f);
    glColor3f(0.9f, 0.4f, 0.2f);
    gluSphere(q, 1.0, 32, 24);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(1.4f, -1.0f, 0.0f);
    glRotatef(-90.0f, 1.0f, 0.0f, 0.0f);
    glColor3f(0.3f, 0.8f, 0.4f);
    gluCylinder(q, 0.8, 0.5, 2.0, 24, 6);
    gluQuadricOrientation(q, GLU_INSIDE);
    gluDisk(q, 0.0, 0.8, 24, 2);
    gluQuadricOrientation(q, GLU_OUTSIDE);
    glTranslatef(0.0f, 0.0f, 2.0f);
    gluDisk(q, 0.0, 0.5, 24, 2);
    glPopMatrix();
    glDisable(GL_LIGHTING);
    gluQuadricDrawStyle(q, GLU_LINE);
    glColor3f(0.6f, 0.7f, 1.0f);
    glPushMatrix();
    glTranslatef(0.0f, 1.8f, 0.0f);
    gluPartialDisk(q, 0.3, 0.9, 20, 3, 0.0, 270.0);
    glPopMatrix();
    glEnable(GL_LIGHTING);
    gluDeleteQuadric(q);
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (double)w / h, 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 1.0, 8.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(320, 240);
    glutCreateWindow("quadrics");
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_COLOR_MATERIAL);
    const float pos[] = {2.0f, 4.0f, 5.0f, 0.0f};
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
