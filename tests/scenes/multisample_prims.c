/* multisample_prims: drawing into a 4-sample framebuffer object (EXT_framebuffer_multisample,
 * 256 x 256 RGBA8 and depth 24 renderbuffers), resolved into the window by
 * glBlitFramebufferEXT: a fan of thin rotated triangles, two depth-tested triangles crossing
 * inside pixels, lines of widths 1, 1.5 and 3 (one stippled, one antialiased, which
 * multisampling ignores), points of sizes 1 to 6.5 (one antialiased, sprites without
 * textures), a GL_SAMPLE_ALPHA_TO_COVERAGE quad with an alpha ramp, and a GL_SAMPLE_COVERAGE
 * quad. Colors are constant per primitive (shading once per pixel evaluates colors at the
 * pixel centre, which may lie outside; softgl clamps such extrapolations, llvmpipe does not).
 * 256x256. */
#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <math.h>

void scene_config(int *width, int *height, int *depth_bits, int *stencil_bits, int *accum_bits)
{
    *width = 256;
    *height = 256;
    *depth_bits = 24;
    *stencil_bits = 0;
    *accum_bits = 0;
}

enum { S = 256 };
static GLuint fbo, rbs[2];
static PFNGLBLITFRAMEBUFFEREXTPROC blit;

static void setup(void)
{
    PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC storage =
        (PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC)OSMesaGetProcAddress("glRenderbufferStorageMultisample");
    blit = (PFNGLBLITFRAMEBUFFEREXTPROC)OSMesaGetProcAddress("glBlitFramebufferEXT");
    glGenRenderbuffersEXT(2, rbs);
    glBindRenderbufferEXT(GL_RENDERBUFFER_EXT, rbs[0]);
    storage(GL_RENDERBUFFER_EXT, 4, GL_RGBA8, S, S);
    glBindRenderbufferEXT(GL_RENDERBUFFER_EXT, rbs[1]);
    storage(GL_RENDERBUFFER_EXT, 4, GL_DEPTH_COMPONENT24, S, S);
    glGenFramebuffersEXT(1, &fbo);
    glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, fbo);
    glFramebufferRenderbufferEXT(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT0_EXT, GL_RENDERBUFFER_EXT, rbs[0]);
    glFramebufferRenderbufferEXT(GL_FRAMEBUFFER_EXT, GL_DEPTH_ATTACHMENT_EXT, GL_RENDERBUFFER_EXT, rbs[1]);
}

void scene_draw(int frame)
{
    if (!fbo)
        setup();
    glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, fbo);
    glViewport(0, 0, S, S);
    glDisable(GL_DITHER);
    glEnable(GL_MULTISAMPLE);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, S, 0, S, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.1f, 0.1f, 0.2f, 1.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    /* A fan of thin triangles around (64, 64). */
    float a0 = 0.05f * frame;
    for (int i = 0; i < 24; i++) {
        float a = a0 + i * 6.2831853f / 24, b = a + 0.09f;
        glColor3f(0.5f + 0.5f * cosf(a), 0.5f + 0.5f * sinf(a), 0.3f);
        glBegin(GL_TRIANGLES);
        glVertex2f(64, 64);
        glVertex2f(64 + 60 * cosf(a), 64 + 60 * sinf(a));
        glVertex2f(64 + 60 * cosf(b), 64 + 60 * sinf(b));
        glEnd();
    }
    /* Two triangles crossing in depth. */
    glEnable(GL_DEPTH_TEST);
    glColor3f(0.9f, 0.2f, 0.2f);
    glBegin(GL_TRIANGLES);
    glVertex3f(140, 10, -0.8f);
    glVertex3f(250, 40, 0.8f);
    glVertex3f(160, 120, 0.0f);
    glEnd();
    glColor3f(0.2f, 0.9f, 0.3f);
    glBegin(GL_TRIANGLES);
    glVertex3f(135, 50, 0.7f);
    glVertex3f(245, 15, -0.6f);
    glVertex3f(230, 115, 0.1f);
    glEnd();
    glDisable(GL_DEPTH_TEST);

    /* Lines. */
    const float widths[3] = {1.0f, 1.5f, 3.0f};
    for (int i = 0; i < 3; i++) {
        glLineWidth(widths[i]);
        if (i == 1) {
            glEnable(GL_LINE_STIPPLE);
            glLineStipple(3, 0x5F3A);
        }
        if (i == 2)
            glEnable(GL_LINE_SMOOTH);
        glColor3f(1.0f, 0.8f - 0.3f * i, 0.2f + 0.3f * i);
        glBegin(GL_LINE_STRIP);
        for (int k = 0; k <= 6; k++)
            glVertex2f(12.3f + 38.1f * k, 140.7f + 12.0f * i + 9.0f * sinf(k + 0.3f * frame + i));
        glEnd();
        glDisable(GL_LINE_STIPPLE);
        glDisable(GL_LINE_SMOOTH);
    }
    glLineWidth(1);

    /* Points. */
    for (int k = 0; k < 12; k++) {
        glPointSize(1.0f + 0.5f * k);
        if (k == 5)
            glEnable(GL_POINT_SMOOTH);
        if (k == 8)
            glEnable(GL_POINT_SPRITE_ARB);
        glColor3f(0.3f + 0.05f * k, 1.0f, 1.0f - 0.07f * k);
        glBegin(GL_POINTS);
        glVertex2f(14.37f + 20.3f * k, 196.61f + 0.27f * k);
        glEnd();
        glDisable(GL_POINT_SMOOTH);
        glDisable(GL_POINT_SPRITE_ARB);
    }
    glPointSize(1);

    /* Alpha to coverage: a quad per alpha step. */
    glEnable(GL_SAMPLE_ALPHA_TO_COVERAGE);
    for (int k = 0; k < 8; k++) {
        glColor4f(1.0f, 1.0f, 1.0f, k / 7.0f);
        glRecti(8 + 30 * k, 220, 34 + 30 * k, 236);
    }
    glDisable(GL_SAMPLE_ALPHA_TO_COVERAGE);
    /* Sample coverage 0.5, inverted on the right half, over a rotated quad. */
    glEnable(GL_SAMPLE_COVERAGE);
    glColor3f(0.9f, 0.9f, 0.1f);
    for (int inv = 0; inv < 2; inv++) {
        glSampleCoverage(0.5f, inv ? GL_TRUE : GL_FALSE);
        glBegin(GL_QUADS);
        glVertex2f(10 + 120 * inv, 241.3f);
        glVertex2f(120 + 120 * inv, 240.1f);
        glVertex2f(121 + 120 * inv, 253.7f);
        glVertex2f(11 + 120 * inv, 252.2f);
        glEnd();
    }
    glSampleCoverage(1.0f, GL_FALSE);
    glDisable(GL_SAMPLE_COVERAGE);

    glBindFramebufferEXT(GL_READ_FRAMEBUFFER_EXT, fbo);
    glBindFramebufferEXT(GL_DRAW_FRAMEBUFFER_EXT, 0);
    blit(0, 0, S, S, 0, 0, S, S, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, 0);
}
