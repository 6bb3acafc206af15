/* Text with GLUT's bitmap fonts: every font via glutBitmapString and glutBitmapCharacter,
 * centred with glutBitmapLength, multi-line strings, and stroke text; prints the font
 * metrics GLUT reports so the test can check them. */
#include <GL/glut.h>
#include <GL/freeglut_ext.h>
#include <stdio.h>

static void *fonts[] = {GLUT_BITMAP_8_BY_13, GLUT_BITMAP_9_BY_15, GLUT_BITMAP_TIMES_ROMAN_10,
                        GLUT_BITMAP_TIMES_ROMAN_24, GLUT_BITMAP_HELVETICA_10, GLUT_BITMAP_HELVETICA_12,
                        GLUT_BITMAP_HELVETICA_18};
static const char *names[] = {"8x13", "9x15", "Times 10", "Times 24", "Helvetica 10", "Helvetica 12", "Helvetica 18"};

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    int y = 220;
    for (int f = 0; f < 7; f++) {
        const unsigned char *s = (const unsigned char *)names[f];
        int len = glutBitmapLength(fonts[f], s);
        glColor3f(1.0f, 0.9f - 0.1f * f, 0.3f + 0.1f * f);
        glRasterPos2i(160 - len / 2, y);
        glutBitmapString(fonts[f], s);
        y -= glutBitmapHeight(fonts[f]) + 4;
    }
    glColor3f(0.6f, 1.0f, 0.6f);
    glRasterPos2i(8, 40);
    for (const char *c = "char by char: 0123456789 !@#$%"; *c; c++)
        glutBitmapCharacter(GLUT_BITMAP_8_BY_13, *c);
    glRasterPos2i(8, 24);
    glutBitmapString(GLUT_BITMAP_HELVETICA_10, (const unsigned char *)"two\nlines");
    glPushMatrix();
    glTranslatef(200.0f, 10.0f, 0.0f);
    glScalef(0.15f, 0.15f, 1.0f);
    glColor3f(0.5f, 0.8f, 1.0f);
    glutStrokeString(GLUT_STROKE_ROMAN, (const unsigned char *)"Stroke");
    glPopMatrix();
    glutSwapBuffers();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
    glutInitWindowSize(320, 240);
    glutCreateWindow("text");
    for (int f = 0; f < 7; f++)
        printf("%s: height %d, width(M) %d, length %d\n", names[f], glutBitmapHeight(fonts[f]),
               glutBitmapWidth(fonts[f], 'M'), glutBitmapLength(fonts[f], (const unsigned char *)names[f]));
    printf("stroke: height %.2f, width(M) %d, mono width(i) %d\n", glutStrokeHeight(GLUT_STROKE_ROMAN),
           glutStrokeWidth(GLUT_STROKE_ROMAN, 'M'), glutStrokeWidth(GLUT_STROKE_MONO_ROMAN, 'i'));
    glClearColor(0.1f, 0.1f, 0.2f, 1.0f);
    glMatrixMode(GL_PROJECTION);
    gluOrtho2D(0, 320, 0, 240);
    glMatrixMode(GL_MODELVIEW);
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
