/* Red Book (1.2 edition) minmax.c, minimal: minmax (GL_ARB_imaging) of the image
 * glDrawPixels draws, printed per component. Generated image (imaging_image.h) instead of
 * Data/leeds.bin; run on softgl by the render example. */
#include <GL/glut.h>
#include <stdio.h>
#include "imaging_image.h"

static GLubyte *pixels;
static GLsizei width, height;

static void init(void)
{
    require_imaging();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glClearColor(0.0, 0.0, 0.0, 0.0);
    glMinmax(GL_MINMAX, GL_RGB, GL_FALSE);
    glEnable(GL_MINMAX);
}

static void display(void)
{
    GLubyte values[6];
    glClear(GL_COLOR_BUFFER_BIT);
    glRasterPos2i(1, 1);
    glDrawPixels(width, height, GL_RGB, GL_UNSIGNED_BYTE, pixels);
    glGetMinmax(GL_MINMAX, GL_TRUE, GL_RGB, GL_UNSIGNED_BYTE, values);
    glFlush();
    printf(" Red   : min = %d  max = %d\n", values[0], values[3]);
    printf(" Green : min = %d  max = %d\n", values[1], values[4]);
    printf(" Blue  : min = %d  max = %d\n", values[2], values[5]);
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
    (void)x, (void)y;
    if (key == 27)
        exit(0);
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
