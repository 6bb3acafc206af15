/* bench_stencil (benchmark): a stencil mask (a ring of 24 wedges and a central disc written
 * with ALWAYS/REPLACE, color writes off), then a large vertex-colored sphere ("lit" on the
 * CPU: ambient + diffuse + a specular-looking highlight baked into the vertex colors) of
 * 256 slices x 196 stacks = 100,352 triangles drawn with the depth test where stencil EQUAL 1,
 * and a background quad where NOTEQUAL 1. 1024x768, depth 24, stencil 8. */
#include <GL/gl.h>
#include <math.h>
#include <stdlib.h>

#define SLICES 256
#define STACKS 196

void scene_config(int *width, int *height, int *depth_bits, int *stencil_bits, int *accum_bits)
{
    *width = 1024;
    *height = 768;
    *depth_bits = 24;
    *stencil_bits = 8;
    *accum_bits = 0;
}

static float *pos, *col; /* (STACKS+1) x (SLICES+1) vertices */

static void build(void)
{
    size_t n = (size_t)(STACKS + 1) * (SLICES + 1);
    pos = malloc(n * 3 * sizeof(float));
    col = malloc(n * 3 * sizeof(float));
    const float L[3] = {0.4f, 0.6f, 0.69f}; /* roughly normalized light direction */
    for (int i = 0; i <= STACKS; i++) {
        float th = 3.14159265f * i / STACKS;
        for (int j = 0; j <= SLICES; j++) {
            float ph = 6.2831853f * j / SLICES;
            float nx = sinf(th) * cosf(ph), ny = cosf(th), nz = sinf(th) * sinf(ph);
            size_t k = (size_t)i * (SLICES + 1) + j;
            pos[3 * k] = nx;
            pos[3 * k + 1] = ny;
            pos[3 * k + 2] = nz;
            float d = nx * L[0] + ny * L[1] + nz * L[2];
            if (d < 0) d = 0;
            float s = powf(d, 24.0f);
            float base[3] = {0.8f, 0.35f + 0.3f * (float)(j & 1), 0.2f + 0.6f * i / STACKS};
            for (int c = 0; c < 3; c++) {
                float v = 0.1f + 0.8f * d * base[c] + 0.6f * s;
                col[3 * k + c] = v > 1 ? 1 : v;
            }
        }
    }
}

void scene_draw(int frame)
{
    if (!pos)
        build();
    glViewport(0, 0, 1024, 768);
    glDisable(GL_DITHER);
    glDisable(GL_CULL_FACE);
    glDisable(GL_BLEND);
    glDisable(GL_ALPHA_TEST);
    glDisable(GL_FOG);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_COLOR_LOGIC_OP);
    glShadeModel(GL_SMOOTH);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
    glStencilMask(0xFF);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClearDepth(1.0);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);

    /* Mask in window-like coordinates. */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-512.0, 512.0, -384.0, 384.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    float rot = 0.05f * frame;
    glBegin(GL_TRIANGLES);
    for (int w = 0; w < 24; w++) {
        float a0 = rot + 6.2831853f * w / 24, a1 = a0 + 6.2831853f / 48;
        glVertex2f(200.0f * cosf(a0), 200.0f * sinf(a0));
        glVertex2f(380.0f * cosf(a0), 380.0f * sinf(a0));
        glVertex2f(380.0f * cosf(a1), 380.0f * sinf(a1));
        glVertex2f(200.0f * cosf(a0), 200.0f * sinf(a0));
        glVertex2f(380.0f * cosf(a1), 380.0f * sinf(a1));
        glVertex2f(200.0f * cosf(a1), 200.0f * sinf(a1));
    }
    glEnd();
    glBegin(GL_TRIANGLE_FAN);
    glVertex2f(0.0f, 0.0f);
    for (int i = 0; i <= 48; i++) {
        float a = 6.2831853f * i / 48;
        glVertex2f(150.0f * cosf(a), 150.0f * sinf(a));
    }
    glEnd();
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);

    /* Background where the mask is not set. */
    glStencilFunc(GL_NOTEQUAL, 1, 0xFF);
    glBegin(GL_QUADS);
    glColor3f(0.1f, 0.1f, 0.2f);
    glVertex2f(-512.0f, -384.0f);
    glVertex2f(512.0f, -384.0f);
    glColor3f(0.3f, 0.2f, 0.1f);
    glVertex2f(512.0f, 384.0f);
    glVertex2f(-512.0f, 384.0f);
    glEnd();

    /* Sphere where it is. */
    glStencilFunc(GL_EQUAL, 1, 0xFF);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.1333, 0.1333, -0.1, 0.1, 0.2, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -2.6f);
    glRotatef(20.0f + (float)frame, 0.0f, 1.0f, 0.0f);
    for (int i = 0; i < STACKS; i++) {
        glBegin(GL_TRIANGLE_STRIP);
        for (int j = 0; j <= SLICES; j++) {
            size_t k0 = (size_t)i * (SLICES + 1) + j, k1 = k0 + SLICES + 1;
            glColor3fv(col + 3 * k0);
            glVertex3fv(pos + 3 * k0);
            glColor3fv(col + 3 * k1);
            glVertex3fv(pos + 3 * k1);
        }
        glEnd();
    }
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 0, 0xFF);
}
