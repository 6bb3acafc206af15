/* sphere_gouraud: a sphere of 19800 small triangles (100 slices x 100 stacks), colors
 * computed per vertex on the CPU from a fake diffuse term times a latitude/longitude
 * tint, glFrustum + glTranslate/glRotate, depth test. 256x256, depth 24. */
#include <GL/gl.h>
#include <math.h>

#define SLICES 100
#define STACKS 100

void scene_config(int *width, int *height, int *depth_bits, int *stencil_bits, int *accum_bits)
{
    *width = 256;
    *height = 256;
    *depth_bits = 24;
    *stencil_bits = 0;
    *accum_bits = 0;
}

/* Grid vertex (slice i, stack j): position, then color. */
static float grid[SLICES + 1][STACKS + 1][6];
static int ready;

static void build(void)
{
    const float lx = 0.45f, ly = 0.75f, lz = 0.48f; /* roughly unit light direction */
    const float pi = 3.14159265f;
    for (int i = 0; i <= SLICES; i++) {
        for (int j = 0; j <= STACKS; j++) {
            float lon = 2.0f * pi * (float)i / SLICES;
            float lat = pi * (float)j / STACKS - 0.5f * pi;
            float x = cosf(lat) * cosf(lon), y = sinf(lat), z = cosf(lat) * sinf(lon);
            float d = x * lx + y * ly + z * lz;
            float k = 0.12f + 0.88f * (d > 0.0f ? d : 0.0f);
            float *g = grid[i][j];
            g[0] = x, g[1] = y, g[2] = z;
            g[3] = k * (0.6f + 0.4f * cosf(3.0f * lon));
            g[4] = k * (0.6f + 0.4f * sinf(2.0f * lat));
            g[5] = k * 0.9f;
        }
    }
    ready = 1;
}

static void vert(int i, int j)
{
    const float *g = grid[i][j];
    glColor3f(g[3], g[4], g[5]);
    glVertex3f(g[0], g[1], g[2]);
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
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -3.0f);
    glRotatef(25.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(40.0f, 0.0f, 1.0f, 0.0f);

    glBegin(GL_TRIANGLES);
    for (int i = 0; i < SLICES; i++) {
        for (int j = 0; j < STACKS; j++) {
            if (j != 0) { /* skip the degenerate triangle at the south pole */
                vert(i, j), vert(i + 1, j), vert(i + 1, j + 1);
            }
            if (j != STACKS - 1) { /* and at the north pole */
                vert(i, j), vert(i + 1, j + 1), vert(i, j + 1);
            }
        }
    }
    glEnd();
}
