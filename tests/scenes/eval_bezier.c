/* eval_bezier: evaluators (5.1). A bicubic Bezier patch (4x4 control points, a wavy hill)
 * drawn with glMapGrid2 + glEvalMesh2(GL_FILL) over a 32x32 grid, lit by two lights with
 * GL_AUTO_NORMAL (normals from the cross product of the partial derivatives) and a soft
 * specular term; a GL_MAP2_COLOR_4 map drives the diffuse color through GL_COLOR_MATERIAL.
 * (Mesa draws the mesh as triangle strips, which split each cell along the other diagonal
 * than a quad strip's; softgl splits the mesh's cells so too, see eval_mesh_fill.) Over
 * it, a cubic GL_MAP1_VERTEX_4 (rational) curve with a GL_MAP1_COLOR_4 map drawn with
 * glEvalMesh1(GL_LINE) (width 2) and glEvalMesh1(GL_POINT) (size 5). Perspective, depth
 * test, dither off. 256x256, depth 24. */
#include <GL/gl.h>

void scene_config(int *width, int *height, int *depth_bits, int *stencil_bits, int *accum_bits)
{
    *width = 256;
    *height = 256;
    *depth_bits = 24;
    *stencil_bits = 0;
    *accum_bits = 0;
}

static const GLfloat patch[4][4][3] = {
    {{-1.5f, -1.5f, 0.4f}, {-0.5f, -1.5f, 0.9f}, {0.5f, -1.5f, -0.3f}, {1.5f, -1.5f, 0.2f}},
    {{-1.5f, -0.5f, 0.1f}, {-0.5f, -0.5f, 1.8f}, {0.5f, -0.5f, 0.6f}, {1.5f, -0.5f, -0.6f}},
    {{-1.5f, 0.5f, 0.9f}, {-0.5f, 0.5f, 0.2f}, {0.5f, 0.5f, 1.5f}, {1.5f, 0.5f, 0.5f}},
    {{-1.5f, 1.5f, -0.2f}, {-0.5f, 1.5f, 0.6f}, {0.5f, 1.5f, 0.1f}, {1.5f, 1.5f, 0.8f}},
};

static const GLfloat patch_color[2][2][4] = {
    {{0.9f, 0.3f, 0.2f, 1.0f}, {0.9f, 0.8f, 0.2f, 1.0f}},
    {{0.2f, 0.5f, 0.9f, 1.0f}, {0.3f, 0.9f, 0.4f, 1.0f}},
};

/* Rational cubic: (x w, y w, z w, w). */
static const GLfloat curve[4][4] = {
    {-1.6f, -1.2f, 1.2f, 1.0f},
    {-1.0f, 3.0f, 3.0f, 2.0f},
    {1.5f, -2.25f, 2.1f, 1.5f},
    {1.7f, 1.3f, 1.3f, 1.0f},
};

static const GLfloat curve_color[3][4] = {
    {1.0f, 1.0f, 1.0f, 1.0f},
    {1.0f, 0.0f, 1.0f, 1.0f},
    {0.0f, 1.0f, 1.0f, 1.0f},
};

void scene_draw(int frame)
{
    (void)frame;
    glViewport(0, 0, 256, 256);
    glDisable(GL_DITHER);
    glDisable(GL_CULL_FACE);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glShadeModel(GL_SMOOTH);
    glClearColor(0.05f, 0.05f, 0.08f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.6, 0.6, -0.6, 0.6, 1.5, 12.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    GLfloat l0[4] = {-1.0f, 1.5f, 2.0f, 0.0f}, l1[4] = {2.0f, -1.0f, 1.0f, 1.0f};
    GLfloat white[4] = {1, 1, 1, 1}, dim[4] = {0.35f, 0.35f, 0.5f, 1}, black[4] = {0, 0, 0, 1};
    GLfloat amb[4] = {0.15f, 0.15f, 0.15f, 1};
    glLightfv(GL_LIGHT0, GL_POSITION, l0);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glLightfv(GL_LIGHT1, GL_POSITION, l1);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, dim);
    glLightfv(GL_LIGHT1, GL_SPECULAR, black);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glEnable(GL_LIGHTING);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    GLfloat spec[4] = {0.3f, 0.3f, 0.3f, 1};
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 8.0f);

    glTranslatef(0.0f, 0.0f, -5.0f);
    glRotatef(-55.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(20.0f, 0.0f, 0.0f, 1.0f);

    glMap2f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, 3, 4, 0.0f, 1.0f, 12, 4, &patch[0][0][0]);
    glMap2f(GL_MAP2_COLOR_4, 0.0f, 1.0f, 4, 2, 0.0f, 1.0f, 8, 2, &patch_color[0][0][0]);
    glEnable(GL_MAP2_VERTEX_3);
    glEnable(GL_MAP2_COLOR_4);
    glEnable(GL_AUTO_NORMAL);
    glMapGrid2f(32, 0.0f, 1.0f, 32, 0.0f, 1.0f);
    /* The mesh's quad strips run (u, v), (u, v + dv), (u + du, v), ...: clockwise in the
     * (u, v) plane while du x dv points up, so the side the normals face is the CW one. */
    glFrontFace(GL_CW);
    glEvalMesh2(GL_FILL, 0, 32, 0, 32);
    glFrontFace(GL_CCW);
    glDisable(GL_MAP2_VERTEX_3);
    glDisable(GL_MAP2_COLOR_4);
    glDisable(GL_AUTO_NORMAL);
    glDisable(GL_COLOR_MATERIAL);
    glDisable(GL_LIGHTING);

    glMap1f(GL_MAP1_VERTEX_4, 0.0f, 1.0f, 4, 4, &curve[0][0]);
    glMap1f(GL_MAP1_COLOR_4, 0.0f, 1.0f, 4, 3, &curve_color[0][0]);
    glEnable(GL_MAP1_VERTEX_4);
    glEnable(GL_MAP1_COLOR_4);
    glMapGrid1f(40, 0.0f, 1.0f);
    glLineWidth(2.0f);
    glEvalMesh1(GL_LINE, 0, 40);
    glLineWidth(1.0f);
    glPointSize(5.0f);
    glMapGrid1f(8, 0.0f, 1.0f);
    glEvalMesh1(GL_POINT, 0, 8);
    glPointSize(1.0f);
    glDisable(GL_MAP1_VERTEX_4);
    glDisable(GL_MAP1_COLOR_4);
}
