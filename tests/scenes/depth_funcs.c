/* depth_funcs: the eight glDepthFunc values, one per 32-pixel column (NEVER, LESS, EQUAL,
 * LEQUAL, GREATER, NOTEQUAL, GEQUAL, ALWAYS from left to right), glClearDepth 0.5. The top
 * half draws the test quad with glDepthMask on, the bottom half with it off. In each cell
 * of 32x128 pixels, from the bottom:
 *   strip A (y 0..40): gray reference quad R (GL_ALWAYS, depth 0.2 -> 0.8 left to right),
 *     then test quad T (the column's function, depth 0.8 -> 0.2, orange/yellow), then R
 *     again in blue with the column's function and the same vertices (so GL_EQUAL passes
 *     exactly where the depth is still R's);
 *   strip B (y 40..80): R, then T;
 *   strip C (y 80..128): only T against the cleared depth 0.5.
 * The depth ramps cross at pixel edges, never at pixel centers. 256x256, depth 24. */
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

static const GLenum funcs[8] = {GL_NEVER,   GL_LESS,     GL_EQUAL,  GL_LEQUAL,
                                GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS};

/* Window depth d in [0,1] to object z under glOrtho(..., -1, 1): d = (1 - z) / 2. */
static float zof(float d)
{
    return 1.0f - 2.0f * d;
}

/* A quad over [x0,x0+32] x [y0,y1] whose depth runs from dl (left) to dr (right). */
static void ramp_quad(float x0, float y0, float y1, float dl, float dr, const float *cl,
                      const float *cr)
{
    glBegin(GL_QUADS);
    glColor3fv(cl);
    glVertex3f(x0, y0, zof(dl));
    glColor3fv(cr);
    glVertex3f(x0 + 32.0f, y0, zof(dr));
    glColor3fv(cr);
    glVertex3f(x0 + 32.0f, y1, zof(dr));
    glColor3fv(cl);
    glVertex3f(x0, y1, zof(dl));
    glEnd();
}

void scene_draw(int frame)
{
    static const float gray[3] = {0.5f, 0.5f, 0.5f};
    static const float blue[3] = {0.2f, 0.3f, 1.0f};
    static const float orange[3] = {1.0f, 0.45f, 0.1f};
    static const float yellow[3] = {1.0f, 0.95f, 0.3f};
    (void)frame;
    glViewport(0, 0, 256, 256);
    glDisable(GL_DITHER);
    glDisable(GL_CULL_FACE);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glShadeModel(GL_SMOOTH);
    glEnable(GL_DEPTH_TEST);
    glDepthMask(GL_TRUE);
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClearDepth(0.5);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, 256.0, 0.0, 256.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    for (int half = 0; half < 2; half++) {
        float base = half ? 0.0f : 128.0f; /* top half: mask on; bottom half: mask off */
        for (int c = 0; c < 8; c++) {
            float x0 = 32.0f * c;
            /* references in strips A and B */
            glDepthMask(GL_TRUE);
            glDepthFunc(GL_ALWAYS);
            ramp_quad(x0, base, base + 40.0f, 0.2f, 0.8f, gray, gray);
            ramp_quad(x0, base + 40.0f, base + 80.0f, 0.2f, 0.8f, gray, gray);
            /* the test quad over the whole cell */
            glDepthFunc(funcs[c]);
            glDepthMask(half ? GL_FALSE : GL_TRUE);
            ramp_quad(x0, base, base + 128.0f, 0.8f, 0.2f, orange, yellow);
            /* the reference again, same vertices, in strip A */
            glDepthMask(GL_TRUE);
            ramp_quad(x0, base, base + 40.0f, 0.2f, 0.8f, blue, blue);
        }
    }
    glDepthFunc(GL_LESS);
}
