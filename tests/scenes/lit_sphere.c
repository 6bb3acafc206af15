/* lit_sphere: a smooth-shaded sphere of 12000 triangles (100 slices x 61 stacks, pole
 * triangles not duplicated), GL lighting with two positional point lights (one with linear
 * attenuation) and a spot light (cutoff 18, exponent 10) whose cone edge crosses the
 * sphere, white specular (shininess 40) for visible highlights, global ambient 0.1.
 * glFrustum + translate/rotate, depth test, dither off. 256x256, depth 24. */
#include <GL/gl.h>
#include <math.h>

#define SLICES 100
#define STACKS 61

void scene_config(int *width, int *height, int *depth_bits, int *stencil_bits, int *accum_bits)
{
    *width = 256;
    *height = 256;
    *depth_bits = 24;
    *stencil_bits = 0;
    *accum_bits = 0;
}

static float grid[SLICES + 1][STACKS + 1][3];
static int ready;

static void build(void)
{
    const float pi = 3.14159265f;
    for (int i = 0; i <= SLICES; i++)
        for (int j = 0; j <= STACKS; j++) {
            float lon = 2.0f * pi * (float)i / SLICES;
            float lat = pi * (float)j / STACKS - 0.5f * pi;
            grid[i][j][0] = cosf(lat) * cosf(lon);
            grid[i][j][1] = sinf(lat);
            grid[i][j][2] = cosf(lat) * sinf(lon);
        }
    ready = 1;
}

static void vert(int i, int j)
{
    const float *g = grid[i][j];
    glNormal3f(g[0], g[1], g[2]);
    glVertex3f(g[0], g[1], g[2]);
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
    glShadeModel(GL_SMOOTH);
    glClearColor(0.02f, 0.02f, 0.05f, 1.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    /* Lights in eye space (identity modelview). */
    GLfloat gamb[4] = {0.1f, 0.1f, 0.1f, 1.0f};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, gamb);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_FALSE);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
    glDisable(GL_COLOR_MATERIAL);
    glDisable(GL_NORMALIZE);
    glDisable(GL_RESCALE_NORMAL);
    for (int i = 0; i < 8; i++)
        glDisable(GL_LIGHT0 + i);

    lightv(GL_LIGHT0, GL_POSITION, -2.0f, 2.0f, -1.0f, 1.0f);
    lightv(GL_LIGHT0, GL_AMBIENT, 0.0f, 0.0f, 0.0f, 1.0f);
    lightv(GL_LIGHT0, GL_DIFFUSE, 0.9f, 0.7f, 0.5f, 1.0f);
    lightv(GL_LIGHT0, GL_SPECULAR, 1.0f, 1.0f, 1.0f, 1.0f);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 180.0f);
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 1.0f);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.0f);
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.0f);

    lightv(GL_LIGHT1, GL_POSITION, 2.5f, -0.5f, -1.5f, 1.0f);
    lightv(GL_LIGHT1, GL_AMBIENT, 0.05f, 0.0f, 0.05f, 1.0f);
    lightv(GL_LIGHT1, GL_DIFFUSE, 0.3f, 0.4f, 1.0f, 1.0f);
    lightv(GL_LIGHT1, GL_SPECULAR, 0.6f, 0.6f, 1.0f, 1.0f);
    glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 180.0f);
    glLightf(GL_LIGHT1, GL_CONSTANT_ATTENUATION, 0.6f);
    glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.2f);
    glLightf(GL_LIGHT1, GL_QUADRATIC_ATTENUATION, 0.0f);

    lightv(GL_LIGHT2, GL_POSITION, 0.0f, 0.0f, 0.5f, 1.0f);
    GLfloat sdir[3] = {0.12f, -0.1f, -1.0f};
    glLightfv(GL_LIGHT2, GL_SPOT_DIRECTION, sdir);
    lightv(GL_LIGHT2, GL_AMBIENT, 0.0f, 0.0f, 0.0f, 1.0f);
    lightv(GL_LIGHT2, GL_DIFFUSE, 0.2f, 1.0f, 0.3f, 1.0f);
    lightv(GL_LIGHT2, GL_SPECULAR, 0.5f, 1.0f, 0.5f, 1.0f);
    glLightf(GL_LIGHT2, GL_SPOT_CUTOFF, 18.0f);
    glLightf(GL_LIGHT2, GL_SPOT_EXPONENT, 10.0f);
    glLightf(GL_LIGHT2, GL_CONSTANT_ATTENUATION, 1.0f);
    glLightf(GL_LIGHT2, GL_LINEAR_ATTENUATION, 0.0f);
    glLightf(GL_LIGHT2, GL_QUADRATIC_ATTENUATION, 0.0f);

    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glEnable(GL_LIGHT2);
    glEnable(GL_LIGHTING);

    matv(GL_AMBIENT, 0.6f, 0.6f, 0.6f, 1.0f);
    matv(GL_DIFFUSE, 0.8f, 0.75f, 0.7f, 1.0f);
    matv(GL_SPECULAR, 0.9f, 0.9f, 0.9f, 1.0f);
    matv(GL_EMISSION, 0.0f, 0.0f, 0.0f, 1.0f);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 40.0f);

    glTranslatef(0.0f, 0.0f, -3.0f);
    glRotatef(25.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(40.0f, 0.0f, 1.0f, 0.0f);

    glBegin(GL_TRIANGLES);
    for (int i = 0; i < SLICES; i++)
        for (int j = 0; j < STACKS; j++) {
            if (j != 0)
                vert(i, j), vert(i + 1, j), vert(i + 1, j + 1);
            if (j != STACKS - 1)
                vert(i, j), vert(i + 1, j + 1), vert(i, j + 1);
        }
    glEnd();
    glDisable(GL_LIGHTING);
}
