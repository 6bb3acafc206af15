/* A lit Bezier surface through evaluators (glMap2f, glMapGrid2f, glEvalMesh2) with
 * GL_AUTO_NORMAL, plus its control net as points and a curve through glEvalMesh1. */
#include <GL/glut.h>

static GLfloat ctl[4][4][3];
static GLfloat curve[4][3] = {{-4, -3, 0}, {-2, 3, 0}, {2, -3, 0}, {4, 3, 0}};

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPushMatrix();
    glRotatef(35.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(20.0f, 0.0f, 1.0f, 0.0f);
    glEnable(GL_LIGHTING);
    glEnable(GL_MAP2_VERTEX_3);
    glMapGrid2f(24, 0.0f, 1.0f, 24, 0.0f, 1.0f);
    glEvalMesh2(GL_FILL, 0, 24, 0, 24);
    glDisable(GL_LIGHTING);
    glPointSize(5.0f);
    glColor3f(1.0f, 1.0f, 0.0f);
    glBegin(GL_POINTS);
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++)
            glVertex3fv(ctl[i][j]);
    glEnd();
    glPopMatrix();
    glColor3f(0.4f, 0.9f, 1.0f);
    glEnable(GL_MAP1_VERTEX_3);
    glMapGrid1f(40, 0.0f, 1.0f);
    glEvalMesh1(GL_LINE, 0, 40);
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-5.0, 5.0, -5.0 * h / w, 5.0 * h / w, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

int main(int argc, char **argv)
{
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            ctl[i][j][0] = 2.0f * (j - 1.5f);
            ctl[i][j][1] = 2.0f * (i - 1.5f);
            ctl[i][j][2] = ((i == 1 || i == 2) && (j == 1 || j == 2)) ? 3.0f : -1.0f;
        }
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(320, 320);
    glutCreateWindow("bezier");
    glClearColor(0.0f, 0.0f, 0.1f, 1.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHT0);
    glEnable(GL_AUTO_NORMAL);
    glEnable(GL_NORMALIZE);
    const GLfloat diffuse[] = {0.7f, 0.5f, 0.9f, 1.0f}, pos[] = {0.0f, 0.0f, 5.0f, 0.0f};
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 4, 0, 1, 12, 4, &ctl[0][0][0]);
    glMap1f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, 3, 4, &curve[0][0]);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
