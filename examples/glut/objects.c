/* A GLUT program of the Red Book kind: the GLUT objects lit by two lights, rotating on a
 * timer, with a stroke-font caption. Built against the system GL/glut.h and linked with
 * -lglut -lGL; `cargo run --release --example render` runs it on softgl and on Mesa with
 * `softgl compare`. */
#include <GL/glut.h>
#include <string.h>

static float spin = 0.0f;

static void caption(const char *s)
{
    glDisable(GL_LIGHTING);
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glLoadIdentity();
    glOrtho(0, 640, 0, 480, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    glLoadIdentity();
    glTranslatef(20.0f, 20.0f, 0.0f);
    glScalef(0.2f, 0.2f, 1.0f);
    glColor3f(1.0f, 1.0f, 0.6f);
    glLineWidth(2.0f);
    for (const char *c = s; *c; c++)
        glutStrokeCharacter(GLUT_STROKE_ROMAN, *c);
    glPopMatrix();
    glMatrixMode(GL_PROJECTION);
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);
    glEnable(GL_LIGHTING);
}

static void object(int k)
{
    switch (k) {
    case 0: glutSolidTorus(0.3, 0.7, 16, 32); break;
    case 1: glutSolidSphere(0.9, 32, 24); break;
    case 2: glutSolidCube(1.3); break;
    case 3: glRotatef(-90, 1, 0, 0); glutSolidCone(0.8, 1.6, 24, 6); break;
    case 4: glScalef(0.9f, 0.9f, 0.9f); glutSolidDodecahedron(); break;
    case 5: glutSolidIcosahedron(); break;
    case 6: glutSolidOctahedron(); break;
    default: glScalef(0.7f, 0.7f, 0.7f); glutSolidTetrahedron(); break;
    }
}

static void display(void)
{
    static const float colors[8][4] = {
        {0.9f, 0.3f, 0.2f, 1}, {0.2f, 0.8f, 0.3f, 1}, {0.3f, 0.4f, 0.9f, 1}, {0.9f, 0.8f, 0.2f, 1},
        {0.8f, 0.3f, 0.8f, 1}, {0.3f, 0.8f, 0.8f, 1}, {0.9f, 0.6f, 0.3f, 1}, {0.7f, 0.7f, 0.7f, 1},
    };
    static const float white[4] = {1, 1, 1, 1};
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (int k = 0; k < 8; k++) {
        glPushMatrix();
        glTranslatef(-4.5f + 3.0f * (k % 4), 1.6f - 3.2f * (k / 4), -12.0f);
        glRotatef(spin + 30.0f * k, 0.4f, 1.0f, 0.2f);
        glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, colors[k]);
        glMaterialfv(GL_FRONT, GL_SPECULAR, white);
        glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);
        object(k);
        glPopMatrix();
    }
    caption("softgl: GLUT objects");
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.5 * w / h, 0.5 * w / h, -0.5, 0.5, 1.0, 40.0);
    glMatrixMode(GL_MODELVIEW);
}

static void timer(int n)
{
    spin += 12.0f;
    glutPostRedisplay();
    if (n < 10)
        glutTimerFunc(50, timer, n + 1);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGBA | GLUT_DOUBLE | GLUT_DEPTH);
    glutInitWindowSize(640, 480);
    glutCreateWindow("objects");
    glClearColor(0.08f, 0.08f, 0.12f, 1.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glEnable(GL_NORMALIZE);
    static const float p0[4] = {4, 6, 8, 0}, p1[4] = {-6, -2, 4, 0}, dim[4] = {0.3f, 0.3f, 0.4f, 1};
    glLightfv(GL_LIGHT0, GL_POSITION, p0);
    glLightfv(GL_LIGHT1, GL_POSITION, p1);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, dim);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutTimerFunc(50, timer, 1);
    glutMainLoop();
    return 0;
}
