/* bench_elements (benchmark): bench_smalltris's sphere (204160 triangles, the same
 * vertices, colors and order) drawn with one glDrawElements(GL_TRIANGLES, GL_UNSIGNED_INT)
 * from interleaved client arrays (glVertexPointer/glColorPointer, stride 24), to compare
 * the vertex-array path with immediate mode on identical geometry. Colors are a CPU-computed diffuse term from a fixed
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
static unsigned int idx[SLICES * STACKS * 6];
static int nidx;
static int ready;

static void vert(int i, int j)
{
    idx[nidx++] = (unsigned int)(i * (STACKS + 1) + j);
}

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
    ready = 1;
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

    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(3, GL_FLOAT, 6 * sizeof(float), &grid[0][0][0]);
    glColorPointer(3, GL_FLOAT, 6 * sizeof(float), &grid[0][0][3]);
    glDrawElements(GL_TRIANGLES, nidx, GL_UNSIGNED_INT, idx);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
}
