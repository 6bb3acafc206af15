/* clip_planes: a smooth-colored wavy grid mesh (40x40 quads as triangles) in perspective,
 * cut by two user clip planes: GL_CLIP_PLANE0 given under a rotated modelview (so its eye
 * space form differs from the object one) and GL_CLIP_PLANE3 given under the identity.
 * A second, smaller mesh is drawn with only plane 3 enabled. Depth test on. 256x256,
 * depth 24, dither off. */
#include <GL/gl.h>
#include <math.h>

#define N 40

void scene_config(int *width, int *height, int *depth_bits, int *stencil_bits, int *accum_bits)
{
    *width = 256;
    *height = 256;
    *depth_bits = 24;
    *stencil_bits = 0;
    *accum_bits = 0;
}

static void vert(int i, int j, float s)
{
    float u = -1.0f + 2.0f * (float)i / N, v = -1.0f + 2.0f * (float)j / N;
    float h = 0.15f * sinf(4.0f * u) * cosf(3.0f * v);
    glColor3f(0.5f + 0.5f * u, 0.5f + 0.5f * v, 0.5f + 2.5f * h);
    glVertex3f(s * u, h, s * v);
}

static void mesh(float s)
{
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < N; i++)
        for (int j = 0; j < N; j++) {
            if ((i + j) & 1) {
                vert(i, j, s), vert(i + 1, j + 1, s), vert(i + 1, j, s);
                vert(i, j, s), vert(i, j + 1, s), vert(i + 1, j + 1, s);
            } else {
                vert(i, j, s), vert(i, j + 1, s), vert(i + 1, j, s);
                vert(i + 1, j, s), vert(i, j + 1, s), vert(i + 1, j + 1, s);
            }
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
    glDisable(GL_CULL_FACE);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glShadeModel(GL_SMOOTH);
    glClearColor(0.08f, 0.08f, 0.1f, 1.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (int k = 0; k < 6; k++) glDisable(GL_CLIP_PLANE0 + k);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    /* plane 3 in eye space: keep y_e <= 0.25 - 0.3 x_e */
    GLdouble p3[4] = {-0.3, -1.0, 0.0, 0.25};
    glClipPlane(GL_CLIP_PLANE3, p3);

    glTranslatef(0.0f, -0.2f, -3.2f);
    glRotatef(35.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(25.0f, 0.0f, 1.0f, 0.0f);
    /* plane 0 in object space of the mesh: keep x + 0.5 z >= -0.35 */
    GLdouble p0[4] = {1.0, 0.0, 0.5, 0.35};
    glClipPlane(GL_CLIP_PLANE0, p0);

    glEnable(GL_CLIP_PLANE0);
    glEnable(GL_CLIP_PLANE3);
    mesh(1.0f);
    glDisable(GL_CLIP_PLANE0);

    glTranslatef(0.9f, 0.35f, -0.6f);
    mesh(0.35f);
    glDisable(GL_CLIP_PLANE3);
}
