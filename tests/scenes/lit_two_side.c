/* lit_two_side: an open wavy half cylinder (a 60 x 30 quad grid as triangles), rotated so
 * both its inside (back faces) and outside (front faces) are visible. GL_LIGHT_MODEL_TWO_SIDE
 * on, orange front material and blue back material (different shininess), one directional
 * and one positional light, local viewer off. Depth test, smooth, dither off. 256x256. */
#include <GL/gl.h>
#include <math.h>

#define NU 60
#define NV 30

void scene_config(int *width, int *height, int *depth_bits, int *stencil_bits, int *accum_bits)
{
    *width = 256;
    *height = 256;
    *depth_bits = 24;
    *stencil_bits = 0;
    *accum_bits = 0;
}

static float pos[NU + 1][NV + 1][3], nrm[NU + 1][NV + 1][3];
static int ready;

static void surf(float u, float v, float *p)
{
    /* half cylinder around the y axis, radius modulated along v: u in [0,pi], v in [-1,1] */
    float r = 0.8f + 0.08f * sinf(6.0f * v);
    p[0] = r * cosf(u);
    p[1] = 1.1f * v;
    p[2] = r * sinf(u);
}

static void build(void)
{
    const float pi = 3.14159265f;
    for (int i = 0; i <= NU; i++)
        for (int j = 0; j <= NV; j++) {
            float u = pi * (float)i / NU, v = -1.0f + 2.0f * (float)j / NV, e = 1e-3f;
            float a[3], b[3], c[3];
            surf(u, v, pos[i][j]);
            surf(u + e, v, a);
            surf(u, v + e, b);
            float du[3], dv[3];
            for (int k = 0; k < 3; k++)
                du[k] = a[k] - pos[i][j][k], dv[k] = b[k] - pos[i][j][k];
            /* outward normal = dv x du (points away from the axis) */
            c[0] = dv[1] * du[2] - dv[2] * du[1];
            c[1] = dv[2] * du[0] - dv[0] * du[2];
            c[2] = dv[0] * du[1] - dv[1] * du[0];
            float l = sqrtf(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
            for (int k = 0; k < 3; k++)
                nrm[i][j][k] = c[k] / l;
        }
    ready = 1;
}

static void vert(int i, int j)
{
    glNormal3fv(nrm[i][j]);
    glVertex3fv(pos[i][j]);
}

static void lightv(GLenum l, GLenum p, float a, float b, float c, float d)
{
    GLfloat v[4] = {a, b, c, d};
    glLightfv(l, p, v);
}

static void matv(GLenum f, GLenum p, float a, float b, float c, float d)
{
    GLfloat v[4] = {a, b, c, d};
    glMaterialfv(f, p, v);
}

void scene_draw(int frame)
{
    (void)frame;
    if (!ready)
        build();
    glViewport(0, 0, 256, 256);
    glDisable(GL_DITHER);
    glDisable(GL_CULL_FACE);
    glFrontFace(GL_CCW);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glShadeModel(GL_SMOOTH);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    GLfloat gamb[4] = {0.15f, 0.15f, 0.15f, 1.0f};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, gamb);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_FALSE);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
    glDisable(GL_COLOR_MATERIAL);
    glDisable(GL_NORMALIZE);
    glDisable(GL_RESCALE_NORMAL);
    for (int i = 0; i < 8; i++)
        glDisable(GL_LIGHT0 + i);

    lightv(GL_LIGHT0, GL_POSITION, 0.4f, 0.6f, 1.0f, 0.0f);
    lightv(GL_LIGHT0, GL_AMBIENT, 0.0f, 0.0f, 0.0f, 1.0f);
    lightv(GL_LIGHT0, GL_DIFFUSE, 0.8f, 0.8f, 0.8f, 1.0f);
    lightv(GL_LIGHT0, GL_SPECULAR, 1.0f, 1.0f, 1.0f, 1.0f);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 180.0f);
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 1.0f);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.0f);
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.0f);
    lightv(GL_LIGHT1, GL_POSITION, -0.3f, -0.2f, -2.6f, 1.0f); /* inside the half pipe */
    lightv(GL_LIGHT1, GL_AMBIENT, 0.0f, 0.0f, 0.0f, 1.0f);
    lightv(GL_LIGHT1, GL_DIFFUSE, 0.7f, 0.7f, 0.6f, 1.0f);
    lightv(GL_LIGHT1, GL_SPECULAR, 0.7f, 0.7f, 0.7f, 1.0f);
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 180.0f);
    glLightf(GL_LIGHT1, GL_CONSTANT_ATTENUATION, 0.5f);
    glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.3f);
    glLightf(GL_LIGHT1, GL_QUADRATIC_ATTENUATION, 0.0f);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glEnable(GL_LIGHTING);

    matv(GL_FRONT, GL_AMBIENT, 1.0f, 0.5f, 0.1f, 1.0f);
    matv(GL_FRONT, GL_DIFFUSE, 0.9f, 0.45f, 0.1f, 1.0f);
    matv(GL_FRONT, GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1.0f);
    matv(GL_FRONT, GL_EMISSION, 0.0f, 0.0f, 0.0f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);
    matv(GL_BACK, GL_AMBIENT, 0.1f, 0.3f, 1.0f, 1.0f);
    matv(GL_BACK, GL_DIFFUSE, 0.15f, 0.35f, 0.9f, 1.0f);
    matv(GL_BACK, GL_SPECULAR, 0.9f, 0.9f, 0.9f, 1.0f);
    matv(GL_BACK, GL_EMISSION, 0.02f, 0.02f, 0.05f, 1.0f);
    glMaterialf(GL_BACK, GL_SHININESS, 80.0f);

    glTranslatef(0.0f, 0.0f, -3.6f);
    glRotatef(25.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(-115.0f, 0.0f, 1.0f, 0.0f);
    glRotatef(10.0f, 0.0f, 0.0f, 1.0f);

    glBegin(GL_TRIANGLES);
    for (int i = 0; i < NU; i++)
        for (int j = 0; j < NV; j++) {
            vert(i, j), vert(i, j + 1), vert(i + 1, j + 1);
            vert(i, j), vert(i + 1, j + 1), vert(i + 1, j);
        }
    glEnd();
    glDisable(GL_LIGHTING);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
}
