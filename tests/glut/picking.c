/* Picking with gluPickMatrix: a grid of squares, each with a name; scripted clicks select
 * through GL_SELECT and the program prints the names hit (the test compares them with the
 * squares under the clicked pixels), then recolours the picked square. */
#include <GL/glut.h>
#include <stdio.h>

static int picked = -1;

static void squares(GLenum mode)
{
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 3; j++) {
            int id = 3 * i + j;
            if (mode == GL_SELECT)
                glLoadName(id);
            glColor3f(id == picked ? 1.0f : 0.2f, 0.3f + 0.05f * id, 0.6f);
            glRecti(20 + 70 * i, 20 + 70 * j, 80 + 70 * i, 80 + 70 * j);
        }
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    squares(GL_RENDER);
    glutSwapBuffers();
}

static void mouse(int button, int state, int x, int y)
{
    if (button != GLUT_LEFT_BUTTON || state != GLUT_DOWN)
        return;
    GLuint buf[64];
    GLint vp[4];
    glGetIntegerv(GL_VIEWPORT, vp);
    glSelectBuffer(64, buf);
    glRenderMode(GL_SELECT);
    glInitNames();
    glPushName(0);
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glLoadIdentity();
    gluPickMatrix((double)x, (double)(vp[3] - y), 5.0, 5.0, vp);
    gluOrtho2D(0, 300, 0, 230);
    squares(GL_SELECT);
    glMatrixMode(GL_PROJECTION);
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);
    int hits = glRenderMode(GL_RENDER);
    printf("click %d %d: %d hit(s)", x, y, hits);
    GLuint *p = buf;
    for (int h = 0; h < hits; h++) {
        GLuint n = p[0];
        for (GLuint k = 0; k < n; k++)
            printf(" %u", p[3 + k]);
        picked = n ? (int)p[3 + n - 1] : -1;
        p += 3 + n;
    }
    printf("\n");
    glutPostRedisplay();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
    glutInitWindowSize(300, 230);
    glutCreateWindow("picking");
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glMatrixMode(GL_PROJECTION);
    gluOrtho2D(0, 300, 0, 230);
    glMatrixMode(GL_MODELVIEW);
    glutDisplayFunc(display);
    glutMouseFunc(mouse);
    glutMainLoop();
    return 0;
}
