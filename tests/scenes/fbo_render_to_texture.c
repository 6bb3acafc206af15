/* fbo_render_to_texture: EXT_framebuffer_object render to texture. Each frame a lit,
 * depth-tested sphere-like fan scene is drawn into a 128 x 128 RGBA8 texture through a
 * framebuffer object with a 24-bit depth renderbuffer, then the window shows it on three
 * quads: axis-aligned 1:1 NEAREST (the texture's own pixels) and rotated LINEAR. Then the
 * scene is drawn again with a DEPTH24_STENCIL8 renderbuffer as depth and stencil attachment,
 * darkened outside a stencilled diamond, and shown under perspective, LINEAR, CLAMP_TO_EDGE. No mipmaps (trilinear λ differs from llvmpipe's by design, see compare_mesa.rs).
 * 320x160. */
#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>
#include <math.h>

void scene_config(int *width, int *height, int *depth_bits, int *stencil_bits, int *accum_bits)
{
    *width = 320;
    *height = 160;
    *depth_bits = 24;
    *stencil_bits = 0;
    *accum_bits = 0;
}

enum { T = 128 };
static GLuint tex, fb, rb_depth, rb_ds;

static void setup(void)
{
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, T, T, 0, GL_RGBA, GL_UNSIGNED_BYTE, 0);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glGenRenderbuffersEXT(1, &rb_depth);
    glBindRenderbufferEXT(GL_RENDERBUFFER_EXT, rb_depth);
    glRenderbufferStorageEXT(GL_RENDERBUFFER_EXT, GL_DEPTH_COMPONENT24, T, T);
    glGenRenderbuffersEXT(1, &rb_ds);
    glBindRenderbufferEXT(GL_RENDERBUFFER_EXT, rb_ds);
    glRenderbufferStorageEXT(GL_RENDERBUFFER_EXT, GL_DEPTH24_STENCIL8_EXT, T, T);
    glGenFramebuffersEXT(1, &fb);
    glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, fb);
    glFramebufferTexture2DEXT(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT0_EXT, GL_TEXTURE_2D, tex, 0);
    glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, 0);
}

/* A lit hemisphere of quad strips and a flat quad through it. */
static void offscreen(int frame)
{
    glViewport(0, 0, T, T);
    glClearColor(0.1f, 0.15f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -1, 1, 2, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0, 0, -5);
    glRotatef(20.0f + 7.0f * frame, 1, 1, 0);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_COLOR_MATERIAL);
    glEnable(GL_NORMALIZE);
    const float lp[4] = {1, 2, 3, 0};
    glLightfv(GL_LIGHT0, GL_POSITION, lp);
    for (int band = 0; band < 6; band++) {
        float a0 = band * 0.25f, a1 = a0 + 0.25f;
        glBegin(GL_QUAD_STRIP);
        for (int i = 0; i <= 16; i++) {
            float b = i * 6.2831853f / 16;
            glColor3f(0.5f + 0.5f * cosf(b), 0.6f, 0.5f + 0.5f * sinf(b));
            for (int k = 0; k < 2; k++) {
                float a = k ? a1 : a0;
                float x = sinf(a) * cosf(b), y = sinf(a) * sinf(b), z = cosf(a);
                glNormal3f(x, y, z);
                glVertex3f(1.5f * x, 1.5f * y, 1.5f * z);
            }
        }
        glEnd();
    }
    glDisable(GL_LIGHTING);
    glDisable(GL_COLOR_MATERIAL);
    glColor3f(0.9f, 0.8f, 0.2f);
    glBegin(GL_QUADS);
    glVertex3f(-1.8f, -1.8f, 0.3f);
    glVertex3f(1.8f, -1.8f, 0.3f);
    glVertex3f(1.8f, 1.8f, -0.3f);
    glVertex3f(-1.8f, 1.8f, -0.3f);
    glEnd();
    glDisable(GL_DEPTH_TEST);
}

/* Second pass: stencil marks a diamond, then a full-size quad colors only inside it. */
static void stencil_pass(void)
{
    glViewport(0, 0, T, T);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, T, 0, T, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClear(GL_STENCIL_BUFFER_BIT);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 1, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glColorMask(0, 0, 0, 0);
    glBegin(GL_QUADS);
    glVertex2f(T / 2, 8);
    glVertex2f(T - 8, T / 2);
    glVertex2f(T / 2, T - 8);
    glVertex2f(8, T / 2);
    glEnd();
    glColorMask(1, 1, 1, 1);
    glStencilFunc(GL_NOTEQUAL, 1, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glColor4f(0, 0, 0, 0.6f);
    glRectf(0, 0, T, T);
    glDisable(GL_BLEND);
    glDisable(GL_STENCIL_TEST);
}

static void textured_quad(const float p[4][3])
{
    static const float tc[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    glBegin(GL_QUADS);
    for (int i = 0; i < 4; i++) {
        glTexCoord2fv(tc[i]);
        glVertex3fv(p[i]);
    }
    glEnd();
}

/* Render the offscreen image with the depth renderbuffer (`stencil` 0) or the
 * DEPTH24_STENCIL8 one as both depth and stencil attachment (then the stencil pass too).
 * Returns 0 when the framebuffer object is incomplete. */
static int render(int stencil, int frame)
{
    glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, fb);
    glFramebufferRenderbufferEXT(GL_FRAMEBUFFER_EXT, GL_DEPTH_ATTACHMENT_EXT, GL_RENDERBUFFER_EXT,
                                 stencil ? rb_ds : rb_depth);
    glFramebufferRenderbufferEXT(GL_FRAMEBUFFER_EXT, GL_STENCIL_ATTACHMENT_EXT, GL_RENDERBUFFER_EXT,
                                 stencil ? rb_ds : 0);
    int ok = glCheckFramebufferStatusEXT(GL_FRAMEBUFFER_EXT) == GL_FRAMEBUFFER_COMPLETE_EXT;
    if (ok) {
        offscreen(frame);
        if (stencil)
            stencil_pass();
    }
    glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, 0);
    return ok;
}

static void pixel_projection(void)
{
    glViewport(0, 0, 320, 160);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 320, 0, 160, -100, 100);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
}

void scene_draw(int frame)
{
    glDisable(GL_DITHER);
    if (!fb)
        setup();
    glViewport(0, 0, 320, 160);
    glClearColor(0.2f, 0.2f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    /* An incomplete framebuffer object leaves its quads white: a clear failure. */
    glColor3f(1, 1, 1);

    int ok = render(0, frame);
    pixel_projection();
    glColor3f(1, 1, 1);
    if (!ok)
        glDisable(GL_TEXTURE_2D);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    const float a[4][3] = {{8, 16, 0}, {8 + T, 16, 0}, {8 + T, 16 + T, 0}, {8, 16 + T, 0}};
    textured_quad(a);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    const float b[4][3] = {{190, 20, 0}, {250, 45, 0}, {225, 105, 0}, {165, 80, 0}};
    textured_quad(b);
    glDisable(GL_TEXTURE_2D);

    ok = render(1, frame + 3);
    pixel_projection();
    glColor3f(1, 1, 1);
    if (!ok)
        glDisable(GL_TEXTURE_2D);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -0.5, 0.5, 1, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(1.4f, 0.05f, -2.0f);
    glRotatef(-60, 1, 0, 0);
    glRotatef(15, 0, 0, 1);
    const float c[4][3] = {{-0.3f, -0.3f, 0}, {0.3f, -0.3f, 0}, {0.3f, 0.3f, 0}, {-0.3f, 0.3f, 0}};
    textured_quad(c);
    glDisable(GL_TEXTURE_2D);
}
