/* color_material_enable: how glMaterial and GL_COLOR_MATERIAL meet (2.14.3), as a program's
 * set-up leaves them. Six lit spheres (GL_COLOR_MATERIAL on GL_AMBIENT_AND_DIFFUSE), drawn
 * without glColor unless said: (1) glMaterial(red) then glEnable(GL_COLOR_MATERIAL) with the
 * current color white: Mesa keeps red (its glMaterial is applied after the enable's copy of
 * the color); (2) after glColor(white), the unchanged current color: still red; (3) with
 * glColor(blue) between glBegin and glEnd: the vertices' blue; (4) after that, blue, the
 * color having changed; (5) glDisable, glMaterial(green), glColor(yellow), glEnable: green
 * kept; (6) glDisable, glMaterial(cyan), a query of the current color, glEnable: the current
 * color (yellow) copied, the query having synchronized. 240x160, depth 24, dither off. */
#include <GL/gl.h>
#include <math.h>

void scene_config(int *width, int *height, int *depth_bits, int *stencil_bits, int *accum_bits)
{
    *width = 240;
    *height = 160;
    *depth_bits = 24;
    *stencil_bits = 0;
    *accum_bits = 0;
}

static void sphere(float cx, float cy, const float *color)
{
    const int slices = 16, stacks = 10;
    const float r = 0.32f, pi = 3.14159265f;
    for (int j = 0; j < stacks; j++) {
        float t0 = pi * (float)j / stacks - pi / 2, t1 = pi * (float)(j + 1) / stacks - pi / 2;
        glBegin(GL_QUAD_STRIP);
        if (color)
            glColor3fv(color);
        for (int i = 0; i <= slices; i++) {
            float p = 2 * pi * (float)i / slices;
            float n0[3] = {cosf(t1) * cosf(p), sinf(t1), cosf(t1) * sinf(p)};
            float n1[3] = {cosf(t0) * cosf(p), sinf(t0), cosf(t0) * sinf(p)};
            glNormal3fv(n0);
            glVertex3f(cx + r * n0[0], cy + r * n0[1], r * n0[2]);
            glNormal3fv(n1);
            glVertex3f(cx + r * n1[0], cy + r * n1[1], r * n1[2]);
        }
        glEnd();
    }
}

void scene_draw(int frame)
{
    (void)frame;
    glViewport(0, 0, 240, 160);
    glDisable(GL_DITHER);
    glEnable(GL_DEPTH_TEST);
    glClearColor(0.05f, 0.05f, 0.08f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.5, 1.5, -1.0, 1.0, -2, 2);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    GLfloat lp[4] = {-0.5f, 0.8f, 1.0f, 0.0f}, amb[4] = {0.2f, 0.2f, 0.2f, 1};
    glLightfv(GL_LIGHT0, GL_POSITION, lp);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHTING);
    static const GLfloat red[4] = {0.9f, 0.15f, 0.1f, 1}, green[4] = {0.1f, 0.8f, 0.2f, 1};
    static const GLfloat cyan[4] = {0.1f, 0.8f, 0.9f, 1}, white[4] = {1, 1, 1, 1};
    static const GLfloat blue[3] = {0.2f, 0.3f, 1.0f}, yellow[3] = {0.9f, 0.9f, 0.2f};
    GLfloat spec[4] = {0.4f, 0.4f, 0.4f, 1};
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 20.0f);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);

    glColor4fv(white);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, red);
    glEnable(GL_COLOR_MATERIAL);
    sphere(-1.0f, 0.5f, NULL); /* 1 */
    glColor4fv(white);
    sphere(0.0f, 0.5f, NULL); /* 2 */
    sphere(1.0f, 0.5f, blue); /* 3 */
    sphere(-1.0f, -0.5f, NULL); /* 4 */

    glDisable(GL_COLOR_MATERIAL);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, green);
    glColor3fv(yellow);
    glEnable(GL_COLOR_MATERIAL);
    sphere(0.0f, -0.5f, NULL); /* 5 */

    glDisable(GL_COLOR_MATERIAL);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, cyan);
    GLfloat cur[4];
    glGetFloatv(GL_CURRENT_COLOR, cur);
    glEnable(GL_COLOR_MATERIAL);
    sphere(1.0f, -0.5f, NULL); /* 6 */

    glDisable(GL_COLOR_MATERIAL);
    glDisable(GL_LIGHTING);
}
