/* Depth of field with the accumulation buffer (the Red Book technique): the scene is drawn
 * eight times with the eye jittered around a focal plane and accumulated. */
#include <GL/glut.h>
#include <math.h>

static void frustum_jitter(double fovy, double aspect, double n, double f, double dx, double dy, double focus)
{
    double top = n * tan(fovy * 3.14159265358979 / 360.0), right = top * aspect;
    double sx = dx * n / focus, sy = dy * n / focus;
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-right - sx, right - sx, -top - sy, top - sy, n, f);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslated(-dx, -dy, 0.0);
}

static void objects(void)
{
    const float colors[5][4] = {{0.9f, 0.2f, 0.2f, 1}, {0.2f, 0.9f, 0.2f, 1}, {0.2f, 0.3f, 0.9f, 1},
                                {0.9f, 0.9f, 0.2f, 1}, {0.8f, 0.3f, 0.8f, 1}};
    for (int k = 0; k < 5; k++) {
        glPushMatrix();
        glTranslatef(-2.0f + 1.0f * k, -0.5f + 0.25f * k, -4.0f - 1.5f * k);
        glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, colors[k]);
        glutSolidTorus(0.2, 0.5, 12, 24);
        glPopMatrix();
    }
}

static void display(void)
{
    static const double jitter[8][2] = {{-0.334818, 0.435331}, {0.286438, -0.393495}, {0.459462, 0.141540},
                                         {-0.414498, -0.192829}, {-0.183790, 0.082102}, {-0.079263, -0.317383},
                                         {0.102254, 0.299133}, {0.164216, -0.054399}};
    glClear(GL_ACCUM_BUFFER_BIT);
    for (int j = 0; j < 8; j++) {
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        frustum_jitter(45.0, 4.0 / 3.0, 1.0, 20.0, 0.15 * jitter[j][0], 0.15 * jitter[j][1], 7.0);
        objects();
        glAccum(GL_ACCUM, 0.125f);
    }
    glAccum(GL_RETURN, 1.0f);
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH | GLUT_ACCUM);
    glutInitWindowSize(320, 240);
    glutCreateWindow("depth of field");
    glClearColor(0.05f, 0.05f, 0.08f, 1.0f);
    glClearAccum(0, 0, 0, 0);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    const float pos[] = {0.0f, 3.0f, 3.0f, 0.0f};
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
