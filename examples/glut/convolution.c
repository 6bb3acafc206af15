/* Red Book (1.2 edition) convolution.c, minimal: a 3 x 3 LUMINANCE convolution filter
 * (GL_ARB_imaging) on the image glDrawPixels draws; 'h' horizontal edges, 'v' vertical,
 * 'l' Laplacian (the book's three filters). Generated image (imaging_image.h) instead of
 * Data/leeds.bin; run on softgl by the render example. */
#include <GL/glut.h>
#include <stdio.h>
#include "imaging_image.h"

static GLubyte *pixels;
static GLsizei width, height;

static GLfloat horizontal[3][3] = {{0, -1, 0}, {0, 1, 0}, {0, 0, 0}};
static GLfloat vertical[3][3] = {{0, 0, 0}, {-1, 1, 0}, {0, 0, 0}};
static GLfloat laplacian[3][3] = {
    {-0.125, -0.125, -0.125}, {-0.125, 1.0, -0.125}, {-0.125, -0.125, -0.125}};

static void init(void)
{
    require_imaging();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glClearColor(0.0, 0.0, 0.0, 0.0);
    printf("Using horizontal filter\n");
    glConvolutionFilter2D(GL_CONVOLUTION_2D, GL_LUMINANCE, 3, 3, GL_LUMINANCE, GL_FLOAT, horizontal);
    glEnable(GL_CONVOLUTION_2D);
}

static void display(void)
{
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
    glOrtho(0, w, 0, h, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x, (void)y;
    switch (key) {
    case 'h':
        printf("Using horizontal filter\n");
        glConvolutionFilter2D(GL_CONVOLUTION_2D, GL_LUMINANCE, 3, 3, GL_LUMINANCE, GL_FLOAT, horizontal);
        break;
    case 'v':
        printf("Using vertical filter\n");
        glConvolutionFilter2D(GL_CONVOLUTION_2D, GL_LUMINANCE, 3, 3, GL_LUMINANCE, GL_FLOAT, vertical);
        break;
    case 'l':
        printf("Using laplacian filter\n");
        glConvolutionFilter2D(GL_CONVOLUTION_2D, GL_LUMINANCE, 3, 3, GL_LUMINANCE, GL_FLOAT, laplacian);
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
