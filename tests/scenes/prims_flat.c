/* prims_flat: all ten primitive types, one per cell of a 4x3 grid of 64x85 cells, with
 * GL_FLAT and a distinct color per vertex, so the provoking vertex shows (the last
 * vertex of each line/triangle/quad, the first of a polygon, the first vertex for the
 * closing edge of a line loop). Bottom row, left to right: POINTS, LINES, LINE_STRIP,
 * LINE_LOOP; middle row: TRIANGLES, TRIANGLE_STRIP, TRIANGLE_FAN, QUADS; top row:
 * QUAD_STRIP, POLYGON. 256x256, no depth buffer. (This is prims_all.c with GL_FLAT;
 * keep the two in sync.) */
#include <GL/gl.h>
#include <math.h>

#define SHADE_MODEL GL_FLAT

void scene_config(int *width, int *height, int *depth_bits, int *stencil_bits, int *accum_bits)
{
    *width = 256;
    *height = 256;
    *depth_bits = 0;
    *stencil_bits = 0;
    *accum_bits = 0;
}

static const float palette[8][3] = {
    {1.0f, 0.15f, 0.15f}, {0.15f, 1.0f, 0.15f}, {0.2f, 0.35f, 1.0f}, {1.0f, 1.0f, 0.15f},
    {0.15f, 1.0f, 1.0f},  {1.0f, 0.2f, 1.0f},   {1.0f, 0.6f, 0.1f},  {0.95f, 0.95f, 0.95f},
};

static int vcount;

/* Emits a vertex with the next palette color (cell-local coordinates). */
static void v(float x, float y)
{
    const float *c = palette[vcount++ % 8];
    glColor3f(c[0], c[1], c[2]);
    glVertex2f(x, y);
}

static void cell(int col, int row)
{
    glLoadIdentity();
    glTranslatef((float)(col * 64), (float)(row * 85), 0.0f);
    vcount = 0;
}

void scene_draw(int frame)
{
    (void)frame;
    glViewport(0, 0, 256, 256);
    glDisable(GL_DITHER);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glShadeModel(SHADE_MODEL);
    glClearColor(0.08f, 0.08f, 0.08f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 256.0, 0.0, 256.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);

    /* POINTS: a 7x7 grid, at pixel centers and at off-center positions. */
    cell(0, 0);
    glBegin(GL_POINTS);
    for (int j = 0; j < 7; j++)
        for (int i = 0; i < 7; i++)
            v(5.5f + 8.0f * i + (j & 1 ? 0.3f : 0.0f), 8.5f + 10.0f * j + (i & 1 ? 0.2f : 0.0f));
    glEnd();

    /* LINES: segments in many directions; endpoints at and off pixel centers. */
    cell(1, 0);
    glBegin(GL_LINES);
    v(3.5f, 5.5f), v(60.5f, 20.5f);
    v(4.5f, 10.5f), v(4.5f, 78.5f);
    v(8.5f, 80.5f), v(58.5f, 80.5f);
    v(10.2f, 30.7f), v(55.6f, 70.1f);
    v(58.3f, 28.4f), v(14.9f, 76.2f);
    v(20.5f, 12.5f), v(31.5f, 60.5f);
    v(40.5f, 60.5f), v(50.5f, 8.5f);
    v(12.5f, 22.5f), v(50.5f, 41.5f);
    glEnd();

    /* LINE_STRIP: a zigzag. */
    cell(2, 0);
    glBegin(GL_LINE_STRIP);
    for (int i = 0; i < 8; i++)
        v(4.5f + 7.7f * i, (i & 1) ? 74.3f : 9.6f + 3.0f * i);
    glEnd();

    /* LINE_LOOP: a heptagon outline (the closing edge matters). */
    cell(3, 0);
    glBegin(GL_LINE_LOOP);
    for (int i = 0; i < 7; i++) {
        float a = 0.3f + 6.2831853f * (float)i / 7.0f;
        v(32.0f + 27.0f * cosf(a), 42.0f + 36.0f * sinf(a));
    }
    glEnd();

    /* TRIANGLES: four triangles, two sharing an edge. */
    cell(0, 1);
    glBegin(GL_TRIANGLES);
    v(3.0f, 4.0f), v(30.0f, 6.0f), v(14.0f, 40.0f);
    v(30.0f, 6.0f), v(60.0f, 30.0f), v(14.0f, 40.0f);
    v(5.3f, 48.2f), v(58.7f, 44.9f), v(33.1f, 81.6f);
    v(40.0f, 10.0f), v(61.0f, 4.0f), v(58.0f, 24.0f);
    glEnd();

    /* TRIANGLE_STRIP: a curved ribbon. */
    cell(1, 1);
    glBegin(GL_TRIANGLE_STRIP);
    for (int i = 0; i < 10; i++) {
        float t = (float)(i / 2) / 4.0f;
        float x = 4.0f + 56.0f * t, y = 20.0f + 30.0f * t * t;
        v(x, (i & 1) ? y + 22.0f : y);
    }
    glEnd();

    /* TRIANGLE_FAN: a wheel of eight triangles around a center. */
    cell(2, 1);
    glBegin(GL_TRIANGLE_FAN);
    v(31.7f, 42.3f);
    for (int i = 0; i <= 8; i++) {
        float a = 6.2831853f * (float)i / 8.0f;
        v(31.7f + 28.0f * cosf(a), 42.3f + 38.0f * sinf(a));
    }
    glEnd();

    /* QUADS: a rectangle, a trapezoid and a rotated square. */
    cell(3, 1);
    glBegin(GL_QUADS);
    v(4.0f, 4.0f), v(28.0f, 4.0f), v(28.0f, 36.0f), v(4.0f, 36.0f);
    v(34.0f, 6.0f), v(61.0f, 3.0f), v(55.0f, 38.0f), v(38.0f, 33.0f);
    v(32.0f, 42.0f), v(56.0f, 61.0f), v(37.0f, 84.0f), v(12.0f, 64.0f);
    glEnd();

    /* QUAD_STRIP: a bent band of four quads. */
    cell(0, 2);
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i < 5; i++) {
        float x = 4.0f + 14.0f * i;
        float y = 12.0f + 9.0f * (float)(i * (4 - i));
        v(x, y);
        v(x + 2.0f, y + 26.0f);
    }
    glEnd();

    /* POLYGON: a convex octagon-like shape. */
    cell(1, 2);
    glBegin(GL_POLYGON);
    for (int i = 0; i < 8; i++) {
        float a = 0.2f + 6.2831853f * (float)i / 8.0f;
        v(32.4f + 27.0f * cosf(a) * (i & 1 ? 0.9f : 1.0f), 42.6f + 37.0f * sinf(a));
    }
    glEnd();
}
