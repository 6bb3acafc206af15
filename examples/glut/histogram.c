/* Red Book (1.2 edition) histogram.c, minimal: the histogram (GL_ARB_imaging) of the image
 * glDrawPixels draws, plotted as three line strips; 's' toggles the sink (the image is then
 * not drawn). Generated image (imaging_image.h) instead of Data/leeds.bin; run on softgl by
 * the render example. */
#include <GL/glut.h>
#include <stdio.h>
#include "imaging_image.h"

#define HISTOGRAM_SIZE 256 /* Must be a power of 2 */

static GLubyte *pixels;
static GLsizei width, height;

static void init(void)
{
    require_imaging();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glClearColor(0.0, 0.0, 0.0, 0.0);
    glHistogram(GL_HISTOGRAM, HISTOGRAM_SIZE, GL_RGB, GL_FALSE);
    glEnable(GL_HISTOGRAM);
}

static void display(void)
{
    GLushort values[HISTOGRAM_SIZE][3];
    glClear(GL_COLOR_BUFFER_BIT);
    glRasterPos2i(1, 1);
    glDrawPixels(width, height, GL_RGB, GL_UNSIGNED_BYTE, pixels);
    glGetHistogram(GL_HISTOGRAM, GL_TRUE, GL_RGB, GL_UNSIGNED_SHORT, values);
    /* Plot the histogram: bin i at x = i, its count scaled into the window's height. */
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glLoadIdentity();
    glOrtho(0, 256, 0, 10000, -1.0, 1.0);
    glBegin(GL_LINE_STRIP);
    glColor3f(1.0, 0.0, 0.0);
    for (int i = 0; i < HISTOGRAM_SIZE; i++)
        glVertex2s((GLshort)i, (GLshort)(values[i][0] > 10000 ? 10000 : values[i][0]));
    glEnd();
    glBegin(GL_LINE_STRIP);
    glColor3f(0.0, 1.0, 0.0);
    for (int i = 0; i < HISTOGRAM_SIZE; i++)
        glVertex2s((GLshort)i, (GLshort)(values[i][1] > 10000 ? 10000 : values[i][1]));
    glEnd();
    glBegin(GL_LINE_STRIP);
    glColor3f(0.0, 0.0, 1.0);
    for (int i = 0; i < HISTOGRAM_SIZE; i++)
        glVertex2s((GLshort)i, (GLshort)(values[i][2] > 10000 ? 10000 : values[i][2]));
    glEnd();
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);
    glFlush();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, (GLsizei)w, (GLsizei)h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, w, 0, h, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
}

static void keyboard(unsigned char key, int x, int y)
{
    static GLboolean sink = GL_FALSE;
    (void)x, (void)y;
    switch (key) {
    case 's':
        sink = !sink;
        glHistogram(GL_HISTOGRAM, HISTOGRAM_SIZE, GL_RGB, sink);
        break;
    case 27:
        exit(0);
    }
    glutPostRedisplay();
}

int main(int argc, char **argv)
{
    pixels = readImage(&width, &height);
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(width, height);
    glutInitWindowPosition(100, 100);
    glutCreateWindow(argv[0]);
    init();
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
