/* bench_phong (benchmark): GL_WIN_phong_shading's lit sphere: a low-polygon sphere (40
 * slices x 30 stacks, 2320 triangles, immediate mode GL_TRIANGLES with glNormal3f) filling
 * most of a 1024x768 window (320510 pixels in frame 0), lit by a directional and an attenuated
 * point light, white specular (shininess 40), global ambient, drawn with
 * glShadeModel(SHADE_MODEL) (GL_PHONG_WIN here) and GL_PHONG_HINT_WIN PHONG_HINT (GL_NICEST
 * here). bench_phong_fast and bench_phong_gouraud include this file with GL_FASTEST and
 * GL_SMOOTH. On Mesa, which has no GL_WIN_phong_shading, glShadeModel(GL_PHONG_WIN) and the
 * hint are GL_INVALID_ENUM and the sphere is drawn with Gouraud shading: the time to
 * compare Phong shading's with. The sphere rotates with the frame number. */
#include <GL/gl.h>
#include <math.h>

#ifndef GL_PHONG_WIN
#define GL_PHONG_WIN 0x80EA
#endif
#ifndef GL_PHONG_HINT_WIN
#define GL_PHONG_HINT_WIN 0x80EB
#endif
#ifndef SHADE_MODEL
#define SHADE_MODEL GL_PHONG_WIN
#endif
#ifndef PHONG_HINT
#define PHONG_HINT GL_NICEST
#endif

#define SLICES 40
#define STACKS 30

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
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glShadeModel(SHADE_MODEL);
    glHint(GL_PHONG_HINT_WIN, PHONG_HINT);
    glGetError(); /* Mesa: GL_INVALID_ENUM for both (then Gouraud shading) */
    glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.5 * 1024.0 / 768.0, 0.5 * 1024.0 / 768.0, -0.5, 0.5, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    GLfloat gamb[4] = {0.12f, 0.1f, 0.14f, 1.0f};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, gamb);
    /* Directional, white; point light right of and in front of the sphere, attenuated. */
    GLfloat p0[4] = {-1.0f, 1.5f, 2.0f, 0.0f}, a0[4] = {0.05f, 0.05f, 0.05f, 1.0f};
    GLfloat d0[4] = {0.7f, 0.7f, 0.7f, 1.0f}, s0[4] = {0.9f, 0.9f, 0.9f, 1.0f};
    GLfloat p1[4] = {1.5f, -0.6f, -1.0f, 1.0f}, a1[4] = {0.0f, 0.0f, 0.0f, 1.0f};
    GLfloat d1[4] = {0.6f, 0.45f, 0.2f, 1.0f}, s1[4] = {0.8f, 0.7f, 0.5f, 1.0f};
    glLightfv(GL_LIGHT0, GL_POSITION, p0);
    glLightfv(GL_LIGHT0, GL_AMBIENT, a0);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, d0);
    glLightfv(GL_LIGHT0, GL_SPECULAR, s0);
    glLightfv(GL_LIGHT1, GL_POSITION, p1);
    glLightfv(GL_LIGHT1, GL_AMBIENT, a1);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, d1);
    glLightfv(GL_LIGHT1, GL_SPECULAR, s1);
    glLightf(GL_LIGHT1, GL_CONSTANT_ATTENUATION, 0.6f);
    glLightf(GL_LIGHT1, GL_LINEAR_ATTENUATION, 0.3f);
    glLightf(GL_LIGHT1, GL_QUADRATIC_ATTENUATION, 0.1f);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    GLfloat mamb[4] = {0.25f, 0.2f, 0.2f, 1.0f}, mdif[4] = {0.5f, 0.55f, 0.7f, 1.0f};
    GLfloat mspe[4] = {0.8f, 0.8f, 0.8f, 1.0f}, memi[4] = {0.03f, 0.02f, 0.0f, 1.0f};
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, mamb);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, mdif);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, mspe);
    glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, memi);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 40.0f);
    glEnable(GL_LIGHTING);

    glTranslatef(0.0f, 0.0f, -2.6f);
    glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(7.0f * (float)frame, 0.0f, 1.0f, 0.0f);

    glBegin(GL_TRIANGLES);
    for (int i = 0; i < SLICES; i++) {
        for (int j = 0; j < STACKS; j++) {
            if (j != 0) {
                vert(i, j);
                vert(i + 1, j);
                vert(i + 1, j + 1);
            }
            if (j != STACKS - 1) {
                vert(i, j);
                vert(i + 1, j + 1);
                vert(i, j + 1);
            }
        }
    }
    glEnd();
    glDisable(GL_LIGHTING);
    glShadeModel(GL_SMOOTH);
}
