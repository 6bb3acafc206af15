/* Concave and self-intersecting polygons through the GLU tessellator: a star (odd winding)
 * and a square with a square hole, filled and outlined. */
#include <GL/glut.h>
#include <math.h>

#ifndef CALLBACK
#define CALLBACK
#endif

static void CALLBACK vertex_cb(void *d) { glVertex3dv((GLdouble *)d); }
static void CALLBACK begin_cb(GLenum m) { glBegin(m); }
static void CALLBACK end_cb(void) { glEnd(); }
static void CALLBACK combine_cb(GLdouble c[3], void *d[4], GLfloat w[4], void **out)
{
    static GLdouble pool[64][3];
    static int next;
    GLdouble *v = pool[next++ & 63];
    v[0] = c[0], v[1] = c[1], v[2] = c[2];
    (void)d, (void)w;
    *out = v;
}

static GLdouble star[5][3], square[8][3];

static void tess(GLenum winding, void (*contours)(GLUtesselator *))
{
    GLUtesselator *t = gluNewTess();
    gluTessCallback(t, GLU_TESS_VERTEX, (void (CALLBACK *)(void))vertex_cb);
    gluTessCallback(t, GLU_TESS_BEGIN, (void (CALLBACK *)(void))begin_cb);
    gluTessCallback(t, GLU_TESS_END, (void (CALLBACK *)(void))end_cb);
    gluTessCallback(t, GLU_TESS_COMBINE, (void (CALLBACK *)(void))combine_cb);
    gluTessProperty(t, GLU_TESS_WINDING_RULE, winding);
    gluTessBeginPolygon(t, NULL);
    contours(t);
    gluTessEndPolygon(t);
    gluDeleteTess(t);
}

static void star_contour(GLUtesselator *t)
{
    gluTessBeginContour(t);
    for (int k = 0; k < 5; k++)
        gluTessVertex(t, star[k], star[k]);
    gluTessEndContour(t);
}

static void holed_contours(GLUtesselator *t)
{
    for (int c = 0; c < 2; c++) {
        gluTessBeginContour(t);
        for (int k = 0; k < 4; k++)
            gluTessVertex(t, square[4 * c + k], square[4 * c + k]);
        gluTessEndContour(t);
    }
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1.0f, 0.8f, 0.2f);
    tess(GLU_TESS_WINDING_ODD, star_contour);
    glColor3f(0.3f, 0.8f, 1.0f);
    tess(GLU_TESS_WINDING_ODD, holed_contours);
    glColor3f(1.0f, 1.0f, 1.0f);
    glBegin(GL_LINE_LOOP);
    for (int k = 0; k < 5; k++)
        glVertex3dv(star[k]);
    glEnd();
    glFlush();
}

int main(int argc, char **argv)
{
    for (int k = 0; k < 5; k++) {
        double a = 1.5707963 + k * 4.0 * 3.14159265 / 5.0;
        star[k][0] = 80 + 60 * cos(a), star[k][1] = 120 + 60 * sin(a), star[k][2] = 0;
    }
    double outer[4][2] = {{170, 60}, {300, 60}, {300, 190}, {170, 190}};
    double inner[4][2] = {{200, 90}, {200, 160}, {270, 160}, {270, 90}};
    for (int k = 0; k < 4; k++) {
        square[k][0] = outer[k][0], square[k][1] = outer[k][1], square[k][2] = 0;
        square[4 + k][0] = inner[k][0], square[4 + k][1] = inner[k][1], square[4 + k][2] = 0;
    }
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(320, 240);
    glutCreateWindow("tessellation");
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glMatrixMode(GL_PROJECTION);
    gluOrtho2D(0, 320, 0, 240);
    glMatrixMode(GL_MODELVIEW);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
