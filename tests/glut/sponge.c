/* freeglut's Sierpinski sponge through GL_FEEDBACK: glutSolid/WireSierpinskiSponge at levels
 * -1..2 with an offset and a scale, under glOrtho(-10, 10) on a 200x200 viewport (window x =
 * 100 + 10 x, y = 100 + 10 y, depth = (1 - z / 10) / 2). Prints every polygon (P) and line
 * segment (R: first of a loop, L: the others) in window coordinates, and for a lit pass the
 * color of each polygon's first vertex, then exits from the first display. The test checks
 * the counts and geometry against hand-computed values and compares the whole output with
 * the system freeglut's. */
#include <GL/freeglut.h>
#include <stdio.h>
#include <stdlib.h>

#define N (1 << 18)
static GLfloat buf[N];

static void dump(const char *what, int levels, int wire, int lit)
{
    double off[3] = {0.5, -0.25, 2.0};
    glFeedbackBuffer(N, lit ? GL_3D_COLOR : GL_3D, buf);
    glRenderMode(GL_FEEDBACK);
    if (wire)
        glutWireSierpinskiSponge(levels, off, 2.0);
    else
        glutSolidSierpinskiSponge(levels, off, 2.0);
    int n = glRenderMode(GL_RENDER);
    int stride = lit ? 7 : 3, count = 0;
    for (int i = 0; i < n; count++) {
        int tok = (int)buf[i++];
        i += tok == GL_POLYGON_TOKEN ? 1 + (int)buf[i] * stride : 2 * stride;
    }
    printf("%s %d: %d\n", what, levels, count);
    for (int i = 0; i < n;) {
        int tok = (int)buf[i++];
        int k = 2;
        if (tok == GL_POLYGON_TOKEN) {
            k = (int)buf[i++];
            printf("P");
        } else if (tok == GL_LINE_RESET_TOKEN) {
            printf("R");
        } else if (tok == GL_LINE_TOKEN) {
            printf("L");
        } else {
            printf("token %d\n", tok);
            exit(2);
        }
        for (int j = 0; j < k; j++, i += stride) {
            if (lit) {
                if (j == 0) printf(" %.4f %.4f %.4f", buf[i + 3], buf[i + 4], buf[i + 5]);
            } else {
                printf(" %.4f %.4f %.5f", buf[i], buf[i + 1], buf[i + 2]);
            }
        }
        printf("\n");
    }
}

static void display(void)
{
    glViewport(0, 0, 200, 200);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-10, 10, -10, 10, -10, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    for (int l = -1; l <= 2; l++) dump("solid", l, 0, 0);
    for (int l = 0; l <= 1; l++) dump("wire", l, 1, 0);
    /* Lit, without GL_NORMALIZE: the colors depend on the normals and their lengths. */
    const float dir[] = {-0.3f, 0.5f, 0.8f, 0.0f}, white[] = {1, 1, 1, 1}, none[] = {0, 0, 0, 1};
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, dir);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, none);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, none);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, white);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    dump("lit", 1, 0, 1);
    exit(0);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB);
    glutInitWindowSize(200, 200);
    glutCreateWindow("sponge");
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
