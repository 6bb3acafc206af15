/* eval_mesh_fill: glEvalMesh2(GL_FILL) on a coarse grid (5.1), where the diagonal each cell
 * splits along shows: a bicubic patch over a 6 x 5 grid, lit with a sharp specular highlight
 * (GL_AUTO_NORMAL) and a GL_MAP2_COLOR_4 map through GL_COLOR_MATERIAL. Mesa draws the mesh
 * as triangle strips, splitting each cell along (u, v + dv) - (u + du, v), the other diagonal
 * than a quad strip of the same vertices. Left: the mesh; right: its first three rows again,
 * and the last two drawn with glEvalPoint2 as GL_QUADS for contrast (every vertex inside:
 * split along 0-2 by llvmpipe). (With flat shading Mesa's triangles take their own last
 * vertex, not the cell's of 5.1's quad strips; softgl keeps the spec's, so this scene is
 * smooth.)
 * Perspective, depth test, dither off. 256x192, depth 24. */
#include <GL/gl.h>

void scene_config(int *width, int *height, int *depth_bits, int *stencil_bits, int *accum_bits)
{
    *width = 256;
    *height = 192;
    *depth_bits = 24;
    *stencil_bits = 0;
    *accum_bits = 0;
}

static const GLfloat patch[4][4][3] = {
    {{-1.5f, -1.5f, 0.6f}, {-0.5f, -1.5f, 1.1f}, {0.5f, -1.5f, -0.5f}, {1.5f, -1.5f, 0.2f}},
    {{-1.5f, -0.5f, -0.2f}, {-0.5f, -0.5f, 2.0f}, {0.5f, -0.5f, 0.9f}, {1.5f, -0.5f, -0.8f}},
    {{-1.5f, 0.5f, 1.1f}, {-0.5f, 0.5f, -0.3f}, {0.5f, 0.5f, 1.7f}, {1.5f, 0.5f, 0.5f}},
    {{-1.5f, 1.5f, -0.4f}, {-0.5f, 1.5f, 0.8f}, {0.5f, 1.5f, -0.1f}, {1.5f, 1.5f, 1.0f}},
};

static const GLfloat patch_color[2][2][4] = {
    {{0.9f, 0.2f, 0.1f, 1.0f}, {0.9f, 0.9f, 0.1f, 1.0f}},
    {{0.1f, 0.4f, 0.9f, 1.0f}, {0.2f, 0.9f, 0.3f, 1.0f}},
};

static void view(float x)
{
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(x, 0.0f, -6.0f);
    glRotatef(-50.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(25.0f, 0.0f, 0.0f, 1.0f);
}

void scene_draw(int frame)
{
    (void)frame;
    glViewport(0, 0, 256, 192);
    glDisable(GL_DITHER);
    glEnable(GL_DEPTH_TEST);
    glClearColor(0.05f, 0.05f, 0.08f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.8, 0.8, -0.6, 0.6, 1.5, 12.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    GLfloat l0[4] = {-1.0f, 1.5f, 2.0f, 0.0f}, white[4] = {1, 1, 1, 1}, amb[4] = {0.15f, 0.15f, 0.15f, 1};
    glLightfv(GL_LIGHT0, GL_POSITION, l0);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHTING);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    GLfloat spec[4] = {0.8f, 0.8f, 0.8f, 1};
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 30.0f);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);

    glMap2f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, 3, 4, 0.0f, 1.0f, 12, 4, &patch[0][0][0]);
    glMap2f(GL_MAP2_COLOR_4, 0.0f, 1.0f, 4, 2, 0.0f, 1.0f, 8, 2, &patch_color[0][0][0]);
    glEnable(GL_MAP2_VERTEX_3);
    glEnable(GL_MAP2_COLOR_4);
    glEnable(GL_AUTO_NORMAL);
    glMapGrid2f(6, 0.0f, 1.0f, 5, 0.0f, 1.0f);

    view(-1.9f);
    glShadeModel(GL_SMOOTH);
    glEvalMesh2(GL_FILL, 0, 6, 0, 5);

    view(1.9f);
    glEvalMesh2(GL_FILL, 0, 6, 0, 3);
    glBegin(GL_QUADS);
    for (int j = 3; j < 5; j++)
        for (int i = 0; i < 6; i++) {
            glEvalPoint2(i, j);
            glEvalPoint2(i + 1, j);
            glEvalPoint2(i + 1, j + 1);
            glEvalPoint2(i, j + 1);
        }
    glEnd();

    glDisable(GL_MAP2_VERTEX_3);
    glDisable(GL_MAP2_COLOR_4);
    glDisable(GL_AUTO_NORMAL);
    glDisable(GL_COLOR_MATERIAL);
    glDisable(GL_LIGHTING);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
}
