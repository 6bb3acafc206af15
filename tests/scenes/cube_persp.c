/* cube_persp: two rotated cubes in glFrustum perspective, each face its own color with
 * per-vertex shading, depth test, GL_CULL_FACE culling back faces. The left cube is seen
 * from outside (glFrontFace GL_CCW); the right cube uses glFrontFace(GL_CW), so its
 * outside faces count as back faces and are culled, showing the inside of the far faces.
 * 256x256, depth 24. */
#include <GL/gl.h>
#include <math.h>

void scene_config(int *width, int *height, int *depth_bits, int *stencil_bits, int *accum_bits)
{
    *width = 256;
    *height = 256;
    *depth_bits = 24;
    *stencil_bits = 0;
    *accum_bits = 0;
}

/* Faces of the cube [-1,1]^3, counter-clockwise seen from outside. */
static const float faces[6][4][3] = {
    {{1, -1, -1}, {1, 1, -1}, {1, 1, 1}, {1, -1, 1}},     /* +X */
    {{-1, -1, -1}, {-1, -1, 1}, {-1, 1, 1}, {-1, 1, -1}}, /* -X */
    {{-1, 1, -1}, {-1, 1, 1}, {1, 1, 1}, {1, 1, -1}},     /* +Y */
    {{-1, -1, -1}, {1, -1, -1}, {1, -1, 1}, {-1, -1, 1}}, /* -Y */
    {{-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1}},     /* +Z */
    {{-1, -1, -1}, {-1, 1, -1}, {1, 1, -1}, {1, -1, -1}}, /* -Z */
};

static const float face_color[6][3] = {
    {1.0f, 0.2f, 0.2f}, {0.2f, 1.0f, 0.2f}, {0.2f, 0.3f, 1.0f},
    {1.0f, 1.0f, 0.2f}, {0.2f, 1.0f, 1.0f}, {1.0f, 0.3f, 1.0f},
};

/* Per-corner brightness, so each face is smoothly shaded. */
static const float corner_k[4] = {0.35f, 0.6f, 1.0f, 0.8f};

static void cube(void)
{
    glBegin(GL_QUADS);
    for (int f = 0; f < 6; f++) {
        for (int v = 0; v < 4; v++) {
            float k = corner_k[v];
            glColor3f(face_color[f][0] * k, face_color[f][1] * k, face_color[f][2] * k);
            glVertex3fv(faces[f][v]);
        }
    }
    glEnd();
}

void scene_draw(int frame)
{
    (void)frame;
    glViewport(0, 0, 256, 256);
    glDisable(GL_DITHER);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glShadeModel(GL_SMOOTH);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.6, 0.6, -0.6, 0.6, 1.5, 20.0);
    glMatrixMode(GL_MODELVIEW);

    glLoadIdentity();
    glTranslatef(-1.3f, 0.1f, -7.0f);
    glScalef(0.75f, 0.75f, 0.75f);
    glRotatef(33.0f, 1.0f, 0.6f, 0.2f);
    glRotatef(21.0f, 0.0f, 1.0f, 0.0f);
    glFrontFace(GL_CCW);
    cube();

    glLoadIdentity();
    glTranslatef(1.3f, -0.1f, -7.0f);
    glScalef(0.75f, 0.75f, 0.75f);
    glRotatef(-28.0f, 0.3f, 1.0f, 0.1f);
    glRotatef(17.0f, 1.0f, 0.0f, 0.0f);
    glFrontFace(GL_CW);
    cube();
    glFrontFace(GL_CCW);
}
