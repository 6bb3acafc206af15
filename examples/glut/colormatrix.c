/* Red Book (1.2 edition) colormatrix.c, minimal: the color matrix (GL_ARB_imaging) rotates
 * the components (R <- G, G <- B, B <- R) of the image glDrawPixels draws. Generated image
 * (imaging_image.h) instead of Data/leeds.bin; run on softgl by the render example. */
#include <GL/glut.h>
#include <stdio.h>
#include "imaging_image.h"

static GLubyte *pixels;
static GLsizei width, height;

static void init(void)
{
    require_imaging();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glClearColor(0, 0, 0, 0);
}

static void display(void)
{
    GLfloat m[16] = {0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0};
    glMatrixMode(GL_COLOR);
    glLoadMatrixf(m);
    glMatrixMode(GL_MODELVIEW);
    glClear(GL_COLOR_BUFFER_BIT);
    glRasterPos2i(1, 1);
    glDrawPixels(width, height, GL_RGB, GL_UNSIGNED_BYTE, pixels);
    glFlush();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, (GLsizei)w, (GLsizei)h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, w, 0, h, -1, 1);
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
