/* A classic GLUT program, written for the tests: a lit scene of GLUT objects (cube, sphere,
 * torus, cone, icosahedron) rotating on a timer, keys that change state, a mouse click, a
 * menu, a reshape. It prints one line per callback so the test can check the order and the
 * arguments GLUT passed, and the virtual time glutGet(GLUT_ELAPSED_TIME) reports. Built
 * against the system GL/glut.h and linked against the system libglut and libGL; the test
 * runs it on softgl's drop-in libraries. */
#include <GL/glut.h>
#include <stdio.h>
#include <stdlib.h>

static float angle = 0.0f;
static int wire = 0, width = 0, height = 0, frames = 0;

static void display(void)
{
    frames++;
    printf("display %d t=%d\n", frames, glutGet(GLUT_ELAPSED_TIME));
    glClearColor(0.1f, 0.1f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -8.0f);
    glRotatef(angle, 0.3f, 1.0f, 0.0f);
    const float red[] = {0.9f, 0.2f, 0.1f, 1}, green[] = {0.2f, 0.8f, 0.3f, 1}, blue[] = {0.2f, 0.3f, 0.9f, 1};
    const float gold[] = {0.9f, 0.7f, 0.2f, 1}, white[] = {0.9f, 0.9f, 0.9f, 1};
    glPushMatrix();
    glTranslatef(-2.0f, 1.2f, 0.0f);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, red);
    if (wire) glutWireCube(1.4); else glutSolidCube(1.4);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(0.0f, 1.2f, 0.0f);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, green);
    if (wire) glutWireSphere(0.8, 24, 16); else glutSolidSphere(0.8, 24, 16);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(2.0f, 1.2f, 0.0f);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, blue);
    if (wire) glutWireTorus(0.25, 0.6, 12, 24); else glutSolidTorus(0.25, 0.6, 12, 24);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(-1.0f, -1.3f, 0.0f);
    glRotatef(-90.0f, 1.0f, 0.0f, 0.0f);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, gold);
    if (wire) glutWireCone(0.7, 1.5, 20, 4); else glutSolidCone(0.7, 1.5, 20, 4);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(1.2f, -1.2f, 0.0f);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, white);
    if (wire) glutWireIcosahedron(); else glutSolidIcosahedron();
    glPopMatrix();
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    width = w, height = h;
    printf("reshape %d %d\n", w, h);
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0 * w / h, 1.0 * w / h, -1.0, 1.0, 2.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
}

static void timer(int value)
{
    printf("timer %d t=%d\n", value, glutGet(GLUT_ELAPSED_TIME));
    angle += 15.0f;
    glutPostRedisplay();
    if (value < 4)
        glutTimerFunc(100, timer, value + 1);
}

static void keyboard(unsigned char key, int x, int y)
{
    printf("key %d mods=%d\n", key, glutGetModifiers());
    if (key == 'w') {
        wire = !wire;
        glutPostRedisplay();
    }
    if (key == 27) {
        printf("exit frames=%d\n", frames);
        exit(0);
    }
    (void)x, (void)y;
}

static void special(int key, int x, int y)
{
    printf("special %d\n", key);
    if (key == GLUT_KEY_LEFT) {
        angle -= 30.0f;
        glutPostRedisplay();
    }
    (void)x, (void)y;
}

static void mouse(int button, int state, int x, int y)
{
    printf("mouse %d %d %d %d\n", button, state, x, y);
}

static void menu(int value)
{
    printf("menu %d\n", value);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH);
    glutInitWindowSize(320, 240);
    glutCreateWindow("spin scene");
    printf("window %d size %dx%d depth %d double %d\n", glutGetWindow(), glutGet(GLUT_WINDOW_WIDTH),
           glutGet(GLUT_WINDOW_HEIGHT), glutGet(GLUT_WINDOW_DEPTH_SIZE) > 0, glutGet(GLUT_WINDOW_DOUBLEBUFFER));
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE);
    const float pos[] = {3.0f, 4.0f, 5.0f, 0.0f};
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutSpecialFunc(special);
    glutMouseFunc(mouse);
    glutCreateMenu(menu);
    glutAddMenuEntry("one", 1);
    glutAddMenuEntry("seven", 7);
    glutAttachMenu(GLUT_RIGHT_BUTTON);
    glutTimerFunc(100, timer, 1);
    glutMainLoop();
    return 0;
}
