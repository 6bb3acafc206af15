/* wire_offset: a vertex-colored open sheet (an S-shaped spiral curve extruded along y, so
 * every quad is planar and both faces show) in perspective with depth test. Pass 1 (GL_TRIANGLES, the quad split explicit so that color
 * interpolation is not implementation-chosen): front faces filled, back faces in GL_POINT
 * mode (size 3). Pass 2: a GL_LINE-mode wireframe of the quads (no diagonals) with back
 * faces culled, pulled towards the viewer with GL_POLYGON_OFFSET_LINE (-1, -1), depth
 * GL_LESS. Wire colors are a function of the vertex only, so an edge shared by two quads
 * has the same color whichever of the two wins the depth test. 256x256, depth 24, dither
 * off. */
#include <GL/gl.h>
#include <math.h>

#define NU 28
#define NV 5

void scene_config(int *width, int *height, int *depth_bits, int *stencil_bits, int *accum_bits)
{
    *width = 256;
    *height = 256;
    *depth_bits = 24;
    *stencil_bits = 0;
    *accum_bits = 0;
}

static void pos(int i, int j, float *p)
{
    float t = 1.7f * 3.14159265f * (float)i / NU;
    float r = 0.45f + 0.3f * t;
    p[0] = r * cosf(t);
    p[1] = -1.2f + 2.4f * (float)j / NV;
    p[2] = r * sinf(t);
}

static void vert(int i, int j, int wire)
{
    float p[3];
    pos(i, j, p);
    if (wire)
        glColor3f((i & 1) ? 0.95f : 0.15f, 0.1f, (j & 1) ? 0.9f : 0.2f);
    else
        glColor3f(0.5f + 0.22f * p[0], 0.35f + 0.3f * (float)j / NV, 0.5f + 0.22f * p[2]);
    glVertex3fv(p);
}

static void ribbon(void)
{
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < NU; i++)
        for (int j = 0; j < NV; j++) {
            vert(i, j, 0), vert(i + 1, j, 0), vert(i + 1, j + 1, 0);
            vert(i, j, 0), vert(i + 1, j + 1, 0), vert(i, j + 1, 0);
        }
    glEnd();
}

void scene_draw(int frame)
{
    (void)frame;
    glViewport(0, 0, 256, 256);
    glDisable(GL_DITHER);
    glDisable(GL_LIGHTING);
    glDisable(GL_BLEND);
    glDisable(GL_LINE_STIPPLE);
    glDisable(GL_POLYGON_STIPPLE);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glDisable(GL_POLYGON_OFFSET_POINT);
    glDisable(GL_POLYGON_OFFSET_LINE);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glFrontFace(GL_CCW);
    glDisable(GL_CULL_FACE);
    glLineWidth(1.0f);
    glClearColor(0.1f, 0.1f, 0.12f, 1.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.6, 0.6, -0.6, 0.6, 1.5, 12.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -5.0f);
    glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(-30.0f, 0.0f, 1.0f, 0.0f);

    /* pass 1 */
    glShadeModel(GL_SMOOTH);
    glPolygonMode(GL_FRONT, GL_FILL);
    glPolygonMode(GL_BACK, GL_POINT);
    glPointSize(3.0f);
    ribbon();

    /* pass 2: wireframe over the front faces */
    glPointSize(1.0f);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glEnable(GL_POLYGON_OFFSET_LINE);
    glPolygonOffset(-1.0f, -1.0f);
    glBegin(GL_QUADS);
    for (int i = 0; i < NU; i++)
        for (int j = 0; j < NV; j++) {
            vert(i, j, 1), vert(i + 1, j, 1), vert(i + 1, j + 1, 1), vert(i, j + 1, 1);
        }
    glEnd();
    glDisable(GL_POLYGON_OFFSET_LINE);
    glPolygonOffset(0.0f, 0.0f);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glDisable(GL_CULL_FACE);
}
