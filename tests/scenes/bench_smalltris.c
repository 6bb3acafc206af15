/* bench_smalltris (benchmark): a sphere of 204160 small triangles (320 slices x 320
 * stacks, pole triangles not duplicated) in immediate mode, glBegin(GL_TRIANGLES) +
 * glColor3f + glVertex3f per vertex. Colors are a CPU-computed diffuse term from a fixed
 * light direction (in object space, precomputed once) times a longitude stripe pattern,
 * so the rotation by frame number is visible. glFrustum perspective, depth test GL_LESS.
 * 1024x768, depth 24. */
#include <GL/gl.h>
#include <math.h>

#define SLICES 320
#define STACKS 320

void scene_config(int *width, int *height, int *depth_bits, int *stencil_bits, int *accum_bits)
{
    *width = 1024;
    *height = 768;
    *depth_bits = 24;
    *stencil_bits = 0;
    *accum_bits = 0;
}

static float grid[SLICES + 1][STACKS + 1][6]; /* position, color */
static int ready;

static void build(void)
{
    const float lx = 0.40f, ly = 0.70f, lz = 0.59f; /* roughly unit light direction */
    const float pi = 3.14159265f;
    for (int i = 0; i <= SLICES; i++) {
        for (int j = 0; j <= STACKS; j++) {
            float lon = 2.0f * pi * (float)i / SLICES;
            float lat = pi * (float)j / STACKS - 0.5f * pi;
            float x = cosf(lat) * cosf(lon), y = sinf(lat), z = cosf(lat) * sinf(lon);
            float d = x * lx + y * ly + z * lz;
            float k = 0.15f + 0.85f * (d > 0.0f ? d : 0.0f);
            float stripe = 0.65f + 0.35f * cosf(8.0f * lon);
            float *g = grid[i][j];
            g[0] = x, g[1] = y, g[2] = z;
            g[3] = k * stripe;
            g[4] = k * (0.5f + 0.5f * (float)j / STACKS);
            g[5] = k * (1.0f - 0.5f * stripe);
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

static void sphere(void)
{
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
    glTranslatef(0.0f, 0.0f, -2.8f);
    glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(7.0f * (float)frame, 0.0f, 1.0f, 0.0f);

#ifdef SPHERE_LIST
    /* Compiled once; each frame replays the list. */
    static GLuint list;
    if (!list) {
        list = glGenLists(1);
        glNewList(list, GL_COMPILE);
        sphere();
        glEndList();
    }
    glCallList(list);
#else
    sphere();
#endif
}
