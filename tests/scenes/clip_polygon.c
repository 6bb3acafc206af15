/* clip_polygon: polygons cut by the view volume (2.12). A hexagon (GL_POLYGON), two quads
 * and a quad strip with per-vertex colors, tilted through the near plane in a perspective
 * view and reaching past the viewport's sides, drawn in four 112 x 112 viewports of the
 * window: filled with smooth shading, filled with flat shading, in polygon mode GL_LINE and
 * in polygon mode GL_POINT (the window's pixels around each viewport stay clear, so what is
 * drawn along the viewport's sides shows). Mesa clips each triangle of a polygon on its own
 * and draws the clipped polygon as a fan, the provoking vertex's color copied for flat
 * shading; in GL_LINE and GL_POINT modes its clipped polygons show no edge along the view
 * volume's sides, and a point at each vertex where an original edge enters it. 256x256,
 * depth 24, dither off. */
#include <GL/gl.h>

void scene_config(int *width, int *height, int *depth_bits, int *stencil_bits, int *accum_bits)
{
    *width = 256;
    *height = 256;
    *depth_bits = 24;
    *stencil_bits = 0;
    *accum_bits = 0;
}

static const float pal[8][3] = {{1, 0.2f, 0.2f}, {0.2f, 1, 0.2f}, {0.3f, 0.3f, 1}, {1, 1, 0.2f},
                                {0.2f, 1, 1}, {1, 0.3f, 1}, {1, 0.6f, 0.2f}, {0.6f, 0.4f, 1}};

static void v(int c, float x, float y, float z)
{
    glColor3fv(pal[c & 7]);
    glVertex3f(x, y, z);
}

static void shapes(void)
{
    /* A hexagon leaning through the near plane (z = -1) at its top. */
    glBegin(GL_POLYGON);
    v(0, -0.9f, -0.2f, -3.0f);
    v(1, -0.3f, -0.9f, -3.2f);
    v(2, 0.5f, -0.6f, -2.5f);
    v(3, 0.7f, 0.4f, -0.6f);
    v(4, 0.0f, 0.9f, -0.4f);
    v(5, -0.8f, 0.6f, -1.2f);
    glEnd();
    /* Two quads reaching past the left and bottom sides. */
    glBegin(GL_QUADS);
    v(6, -2.6f, 0.2f, -2.0f);
    v(7, -1.2f, 0.1f, -2.2f);
    v(0, -1.1f, 1.0f, -1.8f);
    v(2, -2.4f, 1.3f, -2.1f);
    v(3, 0.9f, -2.9f, -2.6f);
    v(4, 1.8f, -2.2f, -2.8f);
    v(5, 1.7f, -1.2f, -2.4f);
    v(1, 0.8f, -1.4f, -2.2f);
    glEnd();
    /* A quad strip reaching past the right side and through the near plane. */
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i < 5; i++) {
        float x = 0.6f + 0.5f * (float)i, z = -2.8f + 0.55f * (float)i;
        v(i, x, 0.5f + 0.1f * (float)i, z);
        v(i + 3, x + 0.1f, 1.3f, z - 0.3f);
    }
    glEnd();
}

void scene_draw(int frame)
{
    (void)frame;
    glDisable(GL_DITHER);
    glEnable(GL_DEPTH_TEST);
    glViewport(0, 0, 256, 256);
    glClearColor(0.05f, 0.05f, 0.08f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -1, 1, 1, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    for (int panel = 0; panel < 4; panel++) {
        glViewport(8 + (panel & 1) * 128, 8 + (panel >> 1) * 128, 112, 112);
        glShadeModel(panel == 1 ? GL_FLAT : GL_SMOOTH);
        glPolygonMode(GL_FRONT_AND_BACK, panel == 2 ? GL_LINE : panel == 3 ? GL_POINT : GL_FILL);
        shapes();
    }
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glShadeModel(GL_SMOOTH);
}
