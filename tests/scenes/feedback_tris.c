/* feedback_tris: what feedback reports for polygons (5.3), drawn. Quads (one crossing the
 * window's left edge), a quad strip, a hexagon crossing the top edge and an evaluator
 * mesh are sent in GL_FEEDBACK mode (GL_3D_COLOR); every GL_POLYGON_TOKEN record is then
 * drawn as a filled triangle fan in a color given by its index in the buffer and its vertex
 * count, with a 3 x 3 point at its first vertex. Mesa reports every polygon as triangles, the
 * vertices of each in its order (the provoking vertex last) and a clipped triangle as the fan
 * of its clipped polygon; softgl reports what Mesa reports. 160x120, no depth, dither off. */
#include <GL/gl.h>

void scene_config(int *width, int *height, int *depth_bits, int *stencil_bits, int *accum_bits)
{
    *width = 160;
    *height = 120;
    *depth_bits = 0;
    *stencil_bits = 0;
    *accum_bits = 0;
}

static GLfloat buf[4096];

static void send(void)
{
    glBegin(GL_QUADS);
    glVertex2f(-10, 5); glVertex2f(30, 8); glVertex2f(28, 40); glVertex2f(-6, 36);
    glVertex2f(40, 5); glVertex2f(70, 10); glVertex2f(66, 38); glVertex2f(38, 30);
    glEnd();
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i < 4; i++) {
        glVertex2f(80 + 22 * i, 6 + 3 * i);
        glVertex2f(82 + 22 * i, 38 - 2 * i);
    }
    glEnd();
    glBegin(GL_POLYGON);
    glVertex2f(55, 100); glVertex2f(42, 124); glVertex2f(18, 124);
    glVertex2f(5, 100); glVertex2f(18, 76); glVertex2f(42, 76);
    glEnd();
    static const GLfloat ctl[2][2][3] = {{{80, 55, 0}, {85, 110, 0}}, {{150, 60, 0}, {140, 112, 0}}};
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 6, 2, 0, 1, 3, 2, &ctl[0][0][0]);
    glEnable(GL_MAP2_VERTEX_3);
    glMapGrid2f(3, 0, 1, 2, 0, 1);
    glEvalMesh2(GL_FILL, 0, 3, 0, 2);
    glDisable(GL_MAP2_VERTEX_3);
}

void scene_draw(int frame)
{
    (void)frame;
    glViewport(0, 0, 160, 120);
    glDisable(GL_DITHER);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 160, 0, 120, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glColor3f(1, 1, 1);

    glFeedbackBuffer(4096, GL_3D_COLOR, buf);
    glRenderMode(GL_FEEDBACK);
    send();
    int n = glRenderMode(GL_RENDER);

    int rec = 0;
    for (int i = 0; i < n;) {
        int tok = (int)buf[i++];
        if (tok != GL_POLYGON_TOKEN)
            break;
        int count = (int)buf[i++];
        float r = (float)((rec * 5) % 7) / 6.0f, g = (float)((rec * 3) % 5) / 4.0f, b = 0.3f + 0.1f * (float)(count % 7);
        glColor3f(0.2f + 0.8f * r, 0.2f + 0.8f * g, b);
        glBegin(GL_POLYGON);
        for (int k = 0; k < count; k++)
            glVertex2f(buf[i + 7 * k], buf[i + 7 * k + 1]);
        glEnd();
        glColor3f(1, 1, 1);
        glPointSize(3);
        glBegin(GL_POINTS);
        glVertex2f(buf[i], buf[i + 1]);
        glEnd();
        glPointSize(1);
        i += 7 * count;
        rec++;
    }
}
