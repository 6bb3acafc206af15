/* accum_aa: full-scene antialiasing with the accumulation buffer (Red Book style).
 * A smooth-shaded perspective scene (a rotated Gouraud cube, a fan of thin triangles and a
 * large slanted triangle) is drawn 8 times with sub-pixel jittered glFrustum (and the 2D part
 * with jittered glOrtho), each pass followed by glAccum(GL_ACCUM, 1/8); then
 * glAccum(GL_RETURN, 1). 256x256, depth 16, accum 16. The accumulation buffer is cleared
 * with glClearAccum(0,0,0,0) first. Dither off. */
#include <GL/gl.h>
#include <math.h>

void scene_config(int *width, int *height, int *depth_bits, int *stencil_bits, int *accum_bits)
{
    *width = 256;
    *height = 256;
    *depth_bits = 16;
    *stencil_bits = 0;
    *accum_bits = 16;
}

/* 8-sample jitter (pixel units), from the OpenGL Programming Guide's jitter table. */
static const float jit[8][2] = {
    {-0.334818f, 0.435331f}, {0.286438f, -0.393495f}, {0.459462f, 0.141540f},
    {-0.414498f, -0.192829f}, {-0.183790f, 0.082102f}, {-0.079263f, -0.317383f},
    {0.102254f, 0.299133f}, {0.164216f, -0.054399f}};

static void cube(void)
{
    static const float v[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                  {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
    static const int f[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}};
    glBegin(GL_QUADS);
    for (int i = 0; i < 6; i++)
        for (int k = 0; k < 4; k++) {
            const float *p = v[f[i][k]];
            glColor3f(0.5f + 0.5f * p[0], 0.5f + 0.5f * p[1], 0.5f + 0.5f * p[2]);
            glVertex3fv(p);
        }
    glEnd();
}

static void pass(int j)
{
    const float px = 2.0f * 0.1f / 256.0f; /* frustum width / viewport width */
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.1 - jit[j][0] * px, 0.1 - jit[j][0] * px, -0.1 - jit[j][1] * px,
              0.1 - jit[j][1] * px, 0.2, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
    glTranslatef(0.0f, 0.0f, -5.0f);
    glRotatef(33.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(27.0f, 0.0f, 1.0f, 0.0f);
    cube();
    glLoadIdentity();
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 1.0f, 0.2f);
    glVertex3f(-3.0f, -2.5f, -6.0f);
    glColor3f(0.2f, 1.0f, 1.0f);
    glVertex3f(3.0f, -1.8f, -9.0f);
    glColor3f(1.0f, 0.2f, 1.0f);
    glVertex3f(0.5f, 3.0f, -12.0f);
    glEnd();
    glDisable(GL_DEPTH_TEST);

    /* 2D overlay: a fan of thin triangles, jittered ortho. */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0 - jit[j][0], 256.0 - jit[j][0], 0.0 - jit[j][1], 256.0 - jit[j][1], -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 12; i++) {
        float a0 = 0.13f * i, a1 = a0 + 0.035f;
        glColor3f(1.0f, 1.0f, 1.0f);
        glVertex2f(10.37f, 10.21f);
        glColor3f(1.0f - i / 12.0f, 0.3f, i / 12.0f);
        glVertex2f(10.37f + 110.3f * cosf(a0), 10.21f + 110.3f * sinf(a0));
        glVertex2f(10.37f + 110.3f * cosf(a1), 10.21f + 110.3f * sinf(a1));
    }
    glEnd();
    glAccum(GL_ACCUM, 1.0f / 8.0f);
}

void scene_draw(int frame)
{
    (void)frame;
    glViewport(0, 0, 256, 256);
    glDisable(GL_DITHER);
    glDisable(GL_CULL_FACE);
    glDisable(GL_BLEND);
    glDisable(GL_ALPHA_TEST);
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_FOG);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_COLOR_LOGIC_OP);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
    glDepthFunc(GL_LESS);
    glShadeModel(GL_SMOOTH);
    glClearColor(0.15f, 0.15f, 0.2f, 1.0f);
    glClearDepth(1.0);
    glClearAccum(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_ACCUM_BUFFER_BIT);
    for (int j = 0; j < 8; j++)
        pass(j);
    glAccum(GL_RETURN, 1.0f);
}
