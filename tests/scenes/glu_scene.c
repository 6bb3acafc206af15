/* The system GLU (libGLU from libglu1-mesa) on top of the implementation: gluPerspective and
 * gluLookAt, lit quadrics (gluSphere, gluCylinder, gluDisk, gluPartialDisk), a texture built
 * by gluBuild2DMipmaps from a non-power-of-two image (GLU rescales it), a concave star
 * filled through the tessellator, a NURBS surface (GLU renders it through evaluators), and a
 * gluOrtho2D overlay. Nothing here is softgl's code but the GL underneath. */
#include <GL/gl.h>
#include <GL/glu.h>
#include <math.h>

void scene_config(int *width, int *height, int *depth_bits, int *stencil_bits, int *accum_bits)
{
    *width = 320;
    *height = 240;
    *depth_bits = 24;
    *stencil_bits = 0;
    *accum_bits = 0;
}

#ifndef CALLBACK
#define CALLBACK
#endif

static void CALLBACK tess_vertex(void *data) { glVertex3dv((const GLdouble *)data); }
static void CALLBACK tess_begin(GLenum mode) { glBegin(mode); }
static void CALLBACK tess_end(void) { glEnd(); }

void scene_draw(int frame)
{
    (void)frame;
    glViewport(0, 0, 320, 240);
    glDisable(GL_DITHER);
    glClearColor(0.1f, 0.12f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, 320.0 / 240.0, 1.0, 50.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 2.0, 9.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);

    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    const float lp[4] = {3.0f, 5.0f, 6.0f, 0.0f};
    glLightfv(GL_LIGHT0, GL_POSITION, lp);
    glEnable(GL_COLOR_MATERIAL);

    GLUquadric *q = gluNewQuadric();
    gluQuadricNormals(q, GLU_SMOOTH);
    glPushMatrix();
    glTranslatef(-2.5f, 1.0f, 0.0f);
    glColor3f(0.9f, 0.3f, 0.2f);
    gluSphere(q, 1.0, 24, 16);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(0.0f, 0.2f, 0.0f);
    glRotatef(-90.0f, 1.0f, 0.0f, 0.0f);
    glColor3f(0.2f, 0.7f, 0.3f);
    gluCylinder(q, 0.7, 0.4, 1.8, 20, 4);
    glTranslatef(0.0f, 0.0f, 1.8f);
    gluDisk(q, 0.0, 0.4, 20, 2);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(2.5f, 1.0f, 0.0f);
    glColor3f(0.3f, 0.4f, 0.9f);
    gluPartialDisk(q, 0.3, 1.0, 24, 3, 30.0, 250.0);
    glPopMatrix();
    gluDeleteQuadric(q);

    /* NURBS: a bicubic Bezier-knotted patch. */
    static GLfloat ctl[4][4][3];
    for (int u = 0; u < 4; u++)
        for (int v = 0; v < 4; v++) {
            ctl[u][v][0] = 0.8f * (u - 1.5f);
            ctl[u][v][1] = ((u == 1 || u == 2) && (v == 1 || v == 2)) ? 1.2f : -0.3f;
            ctl[u][v][2] = 0.8f * (v - 1.5f);
        }
    static GLfloat knots[8] = {0, 0, 0, 0, 1, 1, 1, 1};
    GLUnurbs *nurb = gluNewNurbsRenderer();
    gluNurbsProperty(nurb, GLU_SAMPLING_TOLERANCE, 25.0f);
    gluNurbsProperty(nurb, GLU_DISPLAY_MODE, GLU_FILL);
    glPushMatrix();
    glTranslatef(-2.0f, -1.8f, 0.5f);
    glColor3f(0.9f, 0.8f, 0.3f);
    glEnable(GL_AUTO_NORMAL);
    gluBeginSurface(nurb);
    gluNurbsSurface(nurb, 8, knots, 8, knots, 4 * 3, 3, &ctl[0][0][0], 4, 4, GL_MAP2_VERTEX_3);
    gluEndSurface(nurb);
    glDisable(GL_AUTO_NORMAL);
    glPopMatrix();
    gluDeleteNurbsRenderer(nurb);
    glDisable(GL_LIGHTING);

    /* A 48x40 checker through gluBuild2DMipmaps (rescaled to powers of two). */
    static GLubyte img[40][48][3];
    for (int y = 0; y < 40; y++)
        for (int x = 0; x < 48; x++) {
            int c = ((x / 6) + (y / 5)) & 1;
            img[y][x][0] = c ? 230 : 40;
            img[y][x][1] = c ? 200 : 60;
            img[y][x][2] = c ? 90 : 160;
        }
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    gluBuild2DMipmaps(GL_TEXTURE_2D, GL_RGB, 48, 40, GL_RGB, GL_UNSIGNED_BYTE, img);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glEnable(GL_TEXTURE_2D);
    glColor3f(1, 1, 1);
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0); glVertex3f(0.5f, -2.6f, 0.0f);
    glTexCoord2f(3, 0); glVertex3f(3.5f, -2.6f, 0.0f);
    glTexCoord2f(3, 2); glVertex3f(3.5f, -0.8f, -1.5f);
    glTexCoord2f(0, 2); glVertex3f(0.5f, -0.8f, -1.5f);
    glEnd();
    glDisable(GL_TEXTURE_2D);
    glDeleteTextures(1, &tex);

    /* Overlay: a concave star through the tessellator, in gluOrtho2D pixels. */
    glDisable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0, 320, 0, 240);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    static GLdouble star[10][3];
    for (int k = 0; k < 10; k++) {
        double a = 3.14159265358979 / 2 + k * 3.14159265358979 / 5, r = (k & 1) ? 14.0 : 34.0;
        star[k][0] = 270 + r * cos(a), star[k][1] = 195 + r * sin(a), star[k][2] = 0;
    }
    GLUtesselator *t = gluNewTess();
    gluTessCallback(t, GLU_TESS_BEGIN, (void (CALLBACK *)(void))tess_begin);
    gluTessCallback(t, GLU_TESS_VERTEX, (void (CALLBACK *)(void))tess_vertex);
    gluTessCallback(t, GLU_TESS_END, (void (CALLBACK *)(void))tess_end);
    glColor3f(1.0f, 0.85f, 0.2f);
    gluTessBeginPolygon(t, NULL);
    gluTessBeginContour(t);
    for (int k = 0; k < 10; k++)
        gluTessVertex(t, star[k], star[k]);
    gluTessEndContour(t);
    gluTessEndPolygon(t);
    gluDeleteTess(t);
}
