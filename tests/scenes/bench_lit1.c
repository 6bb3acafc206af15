/* bench_lit1 (benchmark): a sphere of 204160 triangles (320 slices x 320 stacks, pole
 * triangles not duplicated) in immediate mode, glBegin(GL_TRIANGLES) + glNormal3f +
 * glVertex3f per vertex, lit by ONE positional light (LIGHT0), white specular (shininess 32), global ambient 0.1.
 * Geometry precomputed on the first call; the sphere rotates with the frame number.
 * glFrustum perspective, depth test GL_LESS, dither off. 1024x768, depth 24. */
#include <GL/gl.h>
#include <math.h>

#define SLICES 320
#define STACKS 320
#ifndef NLIGHTS /* bench_lit8.c includes this file with 8 */
#define NLIGHTS 1
#endif

void scene_config(int *width, int *height, int *depth_bits, int *stencil_bits, int *accum_bits)
{
    *width = 1024;
    *height = 768;
    *depth_bits = 24;
    *stencil_bits = 0;
    *accum_bits = 0;
}

static float grid[SLICES + 1][STACKS + 1][3]; /* unit sphere: position = normal */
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

void scene_draw(int frame)
{
    if (!ready)
        build();
    glViewport(0, 0, 1024, 768);
    glDisable(GL_DITHER);
    glDisable(GL_CULL_FACE);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glShadeModel(GL_SMOOTH);
    glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.5 * 1024.0 / 768.0, 0.5 * 1024.0 / 768.0, -0.5, 0.5, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    /* Lights in eye space. */
    GLfloat gamb[4] = {0.1f, 0.1f, 0.1f, 1.0f};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, gamb);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_FALSE);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
    glDisable(GL_COLOR_MATERIAL);
    glDisable(GL_NORMALIZE);
    glDisable(GL_RESCALE_NORMAL);
    for (int i = 0; i < 8; i++) {
        GLenum l = GL_LIGHT0 + i;
        float a = 0.785398f * (float)i;
        float s = 1.0f / (float)NLIGHTS;
        GLfloat pos[4] = {3.0f * cosf(a), 2.0f * sinf(a) + 0.5f, -0.5f, 1.0f};
        GLfloat amb[4] = {0.0f, 0.0f, 0.0f, 1.0f};
        GLfloat dif[4] = {s * (0.6f + 0.4f * cosf(a)), s * (0.6f + 0.4f * sinf(a)), s * 0.8f, 1.0f};
        GLfloat spe[4] = {0.8f * s, 0.8f * s, 0.8f * s, 1.0f};
        GLfloat dir[3] = {0.0f, 0.0f, -1.0f};
        glLightfv(l, GL_POSITION, pos);
        glLightfv(l, GL_AMBIENT, amb);
        glLightfv(l, GL_DIFFUSE, dif);
        glLightfv(l, GL_SPECULAR, spe);
        glLightfv(l, GL_SPOT_DIRECTION, dir);
        glLightf(l, GL_SPOT_EXPONENT, 0.0f);
        glLightf(l, GL_SPOT_CUTOFF, 180.0f);
        glLightf(l, GL_CONSTANT_ATTENUATION, 1.0f);
        glLightf(l, GL_LINEAR_ATTENUATION, 0.0f);
        glLightf(l, GL_QUADRATIC_ATTENUATION, 0.0f);
        if (i < NLIGHTS)
            glEnable(l);
        else
            glDisable(l);
    }
    GLfloat mamb[4] = {0.5f, 0.5f, 0.5f, 1.0f}, mdif[4] = {0.8f, 0.7f, 0.6f, 1.0f};
    GLfloat mspe[4] = {0.9f, 0.9f, 0.9f, 1.0f}, memi[4] = {0.0f, 0.0f, 0.0f, 1.0f};
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, mamb);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, mdif);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, mspe);
    glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, memi);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 32.0f);
    glEnable(GL_LIGHTING);

    glTranslatef(0.0f, 0.0f, -2.8f);
    glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(7.0f * (float)frame, 0.0f, 1.0f, 0.0f);

    glBegin(GL_TRIANGLES);
    for (int i = 0; i < SLICES; i++) {
        for (int j = 0; j < STACKS; j++) {
            if (j != 0) { /* no degenerate triangle at the south pole */
                vert(i, j);
                vert(i + 1, j);
                vert(i + 1, j + 1);
            }
            if (j != STACKS - 1) { /* nor at the north pole */
                vert(i, j);
                vert(i + 1, j + 1);
                vert(i, j + 1);
            }
        }
    }
    glEnd();
    glDisable(GL_LIGHTING);
}
