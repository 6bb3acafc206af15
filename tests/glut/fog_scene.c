/* A fogged scene: rows of lit GLUT objects (teapots, spheres, tori) receding into linear
 * and exponential fog. */
#include <GL/glut.h>

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (int half = 0; half < 2; half++) {
        glFogi(GL_FOG_MODE, half ? GL_EXP : GL_LINEAR);
        for (int k = 0; k < 6; k++) {
            glPushMatrix();
            glTranslatef(half ? 1.5f : -1.5f, -0.5f, -3.0f - 2.5f * k);
            glRotatef(30.0f * k, 0.2f, 1.0f, 0.1f);
            if (k & 1)
                glutSolidSphere(0.6, 20, 14);
            else if (k % 4 == 0)
                glutSolidTeapot(0.5);
            else
                glutSolidTorus(0.2, 0.55, 12, 24);
            glPopMatrix();
        }
    }
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(50.0, (double)w / h, 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(320, 240);
    glutCreateWindow("fog");
    const float fog[] = {0.5f, 0.55f, 0.6f, 1.0f}, mat[] = {0.8f, 0.4f, 0.2f, 1.0f}, pos[] = {1, 2, 3, 0};
    glClearColor(fog[0], fog[1], fog[2], fog[3]);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, mat);
    glEnable(GL_FOG);
    glFogfv(GL_FOG_COLOR, fog);
    glFogf(GL_FOG_START, 3.0f);
    glFogf(GL_FOG_END, 16.0f);
    glFogf(GL_FOG_DENSITY, 0.15f);
    glHint(GL_FOG_HINT, GL_NICEST);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
