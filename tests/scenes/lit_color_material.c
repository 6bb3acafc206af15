/* lit_color_material: GL_COLOR_MATERIAL (GL_FRONT, GL_AMBIENT_AND_DIFFUSE) driven by
 * per-vertex colors, GL_SEPARATE_SPECULAR_COLOR and GL_LIGHT_MODEL_LOCAL_VIEWER on.
 * Left: a smooth-shaded bumpy sheet (48 x 48 quads as triangles) with a color gradient per
 * vertex. Right: a flat-shaded faceted sphere (24 x 12) with one color per facet (the
 * provoking vertex, the last of each triangle, carries the lit colors). Then the color
 * material mode is switched to GL_EMISSION for a small smooth strip along the bottom.
 * Two positional lights with white specular (shininess 25) so the separate specular
 * highlights are added on top of saturated colors. Depth test, dither off. 256x256. */
#include <GL/gl.h>
#include <math.h>

#define N 48
#define SL 24
#define ST 12

void scene_config(int *width, int *height, int *depth_bits, int *stencil_bits, int *accum_bits)
{
    *width = 256;
    *height = 256;
    *depth_bits = 24;
    *stencil_bits = 0;
    *accum_bits = 0;
}

static float sheet[N + 1][N + 1][9]; /* pos, normal, color */
static float sph[SL + 1][ST + 1][3];
static int ready;

static void build(void)
{
    for (int i = 0; i <= N; i++)
        for (int j = 0; j <= N; j++) {
            float u = -1.0f + 2.0f * (float)i / N, v = -1.0f + 2.0f * (float)j / N;
            float h = 0.12f * sinf(4.0f * u) * cosf(3.0f * v);
            float dhdu = 0.48f * cosf(4.0f * u) * cosf(3.0f * v);
            float dhdv = -0.36f * sinf(4.0f * u) * sinf(3.0f * v);
            float *s = sheet[i][j];
            float nx = -dhdu, ny = -dhdv, nz = 1.0f, l = sqrtf(nx * nx + ny * ny + nz * nz);
            s[0] = u, s[1] = v, s[2] = h;
            s[3] = nx / l, s[4] = ny / l, s[5] = nz / l;
            s[6] = 0.5f + 0.5f * u, s[7] = 0.5f + 0.5f * v, s[8] = 0.8f - 0.3f * u * v;
        }
    const float pi = 3.14159265f;
    for (int i = 0; i <= SL; i++)
        for (int j = 0; j <= ST; j++) {
            float lon = 2.0f * pi * (float)i / SL, lat = pi * (float)j / ST - 0.5f * pi;
            sph[i][j][0] = cosf(lat) * cosf(lon);
            sph[i][j][1] = sinf(lat);
            sph[i][j][2] = cosf(lat) * sinf(lon);
        }
    ready = 1;
}

static void sv(int i, int j)
{
    const float *s = sheet[i][j];
    glColor3f(s[6], s[7], s[8]);
    glNormal3f(s[3], s[4], s[5]);
    glVertex3f(s[0], s[1], s[2]);
}

static void pv(int i, int j)
{
    glNormal3fv(sph[i][j]);
    glVertex3fv(sph[i][j]);
}

static void lightv(GLenum l, GLenum p, float a, float b, float c, float d)
{
    GLfloat v[4] = {a, b, c, d};
    glLightfv(l, p, v);
}

static void matv(GLenum p, float a, float b, float c, float d)
{
    GLfloat v[4] = {a, b, c, d};
    glMaterialfv(GL_FRONT_AND_BACK, p, v);
}

void scene_draw(int frame)
{
    (void)frame;
    if (!ready)
        build();
    glViewport(0, 0, 256, 256);
    glDisable(GL_DITHER);
    glDisable(GL_CULL_FACE);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glClearColor(0.05f, 0.05f, 0.05f, 1.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    GLfloat gamb[4] = {0.25f, 0.25f, 0.25f, 1.0f};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, gamb);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    glDisable(GL_NORMALIZE);
    glDisable(GL_RESCALE_NORMAL);
    for (int i = 0; i < 8; i++)
        glDisable(GL_LIGHT0 + i);
    lightv(GL_LIGHT0, GL_POSITION, -1.5f, 1.5f, -1.0f, 1.0f);
    lightv(GL_LIGHT0, GL_AMBIENT, 0.0f, 0.0f, 0.0f, 1.0f);
    lightv(GL_LIGHT0, GL_DIFFUSE, 1.0f, 1.0f, 1.0f, 1.0f);
    lightv(GL_LIGHT0, GL_SPECULAR, 1.0f, 1.0f, 1.0f, 1.0f);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 180.0f);
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 1.0f);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.0f);
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.0f);
    lightv(GL_LIGHT1, GL_POSITION, 1.8f, -0.5f, -1.5f, 1.0f);
    lightv(GL_LIGHT1, GL_AMBIENT, 0.0f, 0.0f, 0.0f, 1.0f);
    lightv(GL_LIGHT1, GL_DIFFUSE, 0.6f, 0.6f, 0.8f, 1.0f);
    lightv(GL_LIGHT1, GL_SPECULAR, 0.8f, 0.8f, 1.0f, 1.0f);
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 180.0f);
    glLightf(GL_LIGHT1, GL_CONSTANT_ATTENUATION, 1.0f);
    glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.1f);
    glLightf(GL_LIGHT1, GL_QUADRATIC_ATTENUATION, 0.0f);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);

    glDisable(GL_COLOR_MATERIAL);
    matv(GL_AMBIENT, 0.2f, 0.2f, 0.2f, 1.0f);
    matv(GL_DIFFUSE, 0.8f, 0.8f, 0.8f, 1.0f);
    matv(GL_SPECULAR, 1.0f, 1.0f, 1.0f, 1.0f);
    matv(GL_EMISSION, 0.0f, 0.0f, 0.0f, 1.0f);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 25.0f);
    glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    glEnable(GL_LIGHTING);

    /* Left: smooth bumpy sheet. */
    glShadeModel(GL_SMOOTH);
    glPushMatrix();
    glTranslatef(-0.55f, 0.2f, -3.0f);
    glRotatef(-30.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(20.0f, 0.0f, 1.0f, 0.0f);
    glScalef(0.6f, 0.6f, 0.6f); /* uniform: normals shrink, so rescale them */
    glEnable(GL_RESCALE_NORMAL);
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < N; i++)
        for (int j = 0; j < N; j++) {
            sv(i, j), sv(i + 1, j), sv(i + 1, j + 1);
            sv(i, j), sv(i + 1, j + 1), sv(i, j + 1);
        }
    glEnd();
    glDisable(GL_RESCALE_NORMAL);
    glPopMatrix();

    /* Right: flat faceted sphere, one color per facet. */
    glShadeModel(GL_FLAT);
    glPushMatrix();
    glTranslatef(0.75f, 0.25f, -3.2f);
    glRotatef(30.0f, 1.0f, 0.3f, 0.0f);
    glScalef(0.55f, 0.55f, 0.55f);
    glEnable(GL_NORMALIZE);
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < SL; i++)
        for (int j = 0; j < ST; j++) {
            float r = 0.5f + 0.5f * sinf(0.7f * (float)i), g = 0.5f + 0.5f * cosf(1.3f * (float)j),
                  b = 0.5f + 0.5f * sinf(0.9f * (float)(i + j));
            glColor3f(r, g, b);
            if (j != 0)
                pv(i, j), pv(i + 1, j), pv(i + 1, j + 1);
            glColor3f(b, r, g);
            if (j != ST - 1)
                pv(i, j), pv(i + 1, j + 1), pv(i, j + 1);
        }
    glEnd();
    glDisable(GL_NORMALIZE);
    glPopMatrix();

    /* Bottom: emission color material on a smooth strip. */
    glShadeModel(GL_SMOOTH);
    glDisable(GL_COLOR_MATERIAL);
    matv(GL_AMBIENT, 0.1f, 0.1f, 0.1f, 1.0f);
    matv(GL_DIFFUSE, 0.3f, 0.3f, 0.3f, 1.0f);
    glColorMaterial(GL_FRONT_AND_BACK, GL_EMISSION);
    glEnable(GL_COLOR_MATERIAL);
    glPushMatrix();
    glTranslatef(0.0f, -1.0f, -3.0f);
    glBegin(GL_TRIANGLE_STRIP);
    for (int i = 0; i <= 32; i++) {
        float x = -1.3f + 2.6f * (float)i / 32;
        glColor3f(0.5f + 0.5f * sinf(0.4f * (float)i), 0.2f, 0.5f - 0.5f * sinf(0.4f * (float)i));
        glNormal3f(0.3f * sinf(0.5f * (float)i), 0.0f, 1.0f);
        glVertex3f(x, -0.15f, 0.0f);
        glNormal3f(0.3f * sinf(0.5f * (float)i), 0.5f, 0.9f);
        glVertex3f(x, 0.15f, 0.0f);
    }
    glEnd();
    glPopMatrix();

    glDisable(GL_COLOR_MATERIAL);
    glDisable(GL_LIGHTING);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_FALSE);
}
