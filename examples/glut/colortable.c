/* Red Book (OpenGL Programming Guide, 1.2 edition) colortable.c, minimal: an inverting color
 * table (GL_ARB_imaging) applied by glDrawPixels. The image is generated (imaging_image.h)
 * instead of read from Data/leeds.bin. Built against the system GL/glut.h and -lglut -lGL;
 * `cargo run --release --example render` runs it on softgl (Mesa 22 has no ARB_imaging). */
#include <GL/glut.h>
#include <stdio.h>
#include "imaging_image.h"

static GLubyte *pixels;
static GLsizei width, height;

static void init(void)
{
    GLubyte colorTable[256][3];
    require_imaging();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glClearColor(0, 0, 0, 0);
    /* An inverting color table. */
    for (int i = 0; i < 256; ++i)
        colorTable[i][0] = colorTable[i][1] = colorTable[i][2] = (GLubyte)(255 - i);
    glColorTable(GL_COLOR_TABLE, GL_RGB, 256, GL_RGB, GL_UNSIGNED_BYTE, colorTable);
    glEnable(GL_COLOR_TABLE);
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
