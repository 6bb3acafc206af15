/* bench_accum (benchmark): accumulation-buffer antialiasing. A vertex-colored torus of
 * 160 x 160 quads = 51,200 triangles (depth tested) is drawn in 8 passes with sub-pixel
 * jittered glFrustum, each followed by glAccum(GL_ACCUM, 1/8), then glAccum(GL_RETURN, 1).
 * Per frame: 8 x (color+depth clear, 51k triangles, a full-screen ACCUM), 1 RETURN.
 * 1024x768, depth 24, accum 16. */
#include <GL/gl.h>
#include <math.h>
#include <stdlib.h>

#define NU 160
#define NV 160

void scene_config(int *width, int *height, int *depth_bits, int *stencil_bits, int *accum_bits)
{
    *width = 1024;
    *height = 768;
    *depth_bits = 24;
    *stencil_bits = 0;
    *accum_bits = 16;
}

static const float jit[8][2] = {
    {-0.334818f, 0.435331f}, {0.286438f, -0.393495f}, {0.459462f, 0.141540f},
    {-0.414498f, -0.192829f}, {-0.183790f, 0.082102f}, {-0.079263f, -0.317383f},
    {0.102254f, 0.299133f}, {0.164216f, -0.054399f}};

static float *pos, *col;

static void build(void)
{
    size_t n = (size_t)(NU + 1) * (NV + 1);
    pos = malloc(n * 3 * sizeof(float));
    col = malloc(n * 3 * sizeof(float));
    for (int i = 0; i <= NU; i++)
        for (int j = 0; j <= NV; j++) {
            float u = 6.2831853f * i / NU, v = 6.2831853f * j / NV;
            size_t k = (size_t)i * (NV + 1) + j;
            float R = 1.0f, r = 0.4f;
            pos[3 * k] = (R + r * cosf(v)) * cosf(u);
            pos[3 * k + 1] = (R + r * cosf(v)) * sinf(u);
            pos[3 * k + 2] = r * sinf(v);
            float shade = 0.55f + 0.45f * (0.6f * cosf(v) + 0.8f * sinf(v) * 0.5f);
            col[3 * k] = shade * (0.5f + 0.5f * cosf(3 * u));
            col[3 * k + 1] = shade * (0.5f + 0.5f * sinf(2 * u + 1));
            col[3 * k + 2] = shade * (0.6f + 0.4f * cosf(v));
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
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_FOG);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_COLOR_LOGIC_OP);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glShadeModel(GL_SMOOTH);
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClearDepth(1.0);
    glClearAccum(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_ACCUM_BUFFER_BIT);
    const double l = -0.1333, r = 0.1333, b = -0.1, t = 0.1;
    for (int p = 0; p < 8; p++) {
        double dx = jit[p][0] * (r - l) / 1024.0, dy = jit[p][1] * (t - b) / 768.0;
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glFrustum(l - dx, r - dx, b - dy, t - dy, 0.2, 10.0);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glTranslatef(0.0f, 0.0f, -3.2f);
        glRotatef(55.0f, 1.0f, 0.0f, 0.0f);
        glRotatef(10.0f + 3.0f * (float)frame, 0.0f, 0.0f, 1.0f);
        for (int i = 0; i < NU; i++) {
            glBegin(GL_TRIANGLE_STRIP);
            for (int j = 0; j <= NV; j++) {
                size_t k0 = (size_t)i * (NV + 1) + j, k1 = k0 + NV + 1;
                glColor3fv(col + 3 * k0);
                glVertex3fv(pos + 3 * k0);
                glColor3fv(col + 3 * k1);
                glVertex3fv(pos + 3 * k1);
            }
            glEnd();
        }
        glAccum(GL_ACCUM, 1.0f / 8.0f);
    }
    glAccum(GL_RETURN, 1.0f);
    glDisable(GL_DEPTH_TEST);
}
