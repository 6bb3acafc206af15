/* Render to texture (EXT_framebuffer_object 4.4): a scene drawn into a texture through a
 * framebuffer object is, byte for byte, the image glCopyTexImage2D takes from the same scene
 * drawn into the window ("similar to rendering to the framebuffer, followed by
 * CopyTexSubImage", the extension's overview), and a quad drawn with either texture gives the
 * same window pixels. Independent checks: pixels of the scene whose values are known by hand
 * (the clear color, a flat-shaded quad, a depth-tested overlap), completeness and errors of
 * the objects used, and GL_FRAMEBUFFER_BINDING_EXT. Also level 1 of a mipmapped texture as a
 * color attachment, sampled after glGenerateMipmapEXT of another. */
#define GL_GLEXT_PROTOTYPES
#include "check.h"
#include <GL/glext.h>

enum { S = 64, W = 128, H = 64 };

/* Smooth-shaded, depth-tested, blended geometry: everything the window pipeline does. */
static void scene(void) {
    glViewport(0, 0, S, S);
    glClearColor(0.25f, 0.5f, 0.75f, 1.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, S, 0, S, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glDisable(GL_DITHER);
    glDisable(GL_TEXTURE_2D);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_FLAT);
    glColor3f(1, 0, 0);
    quad(4, 4, 20, 20, 0.5f); /* window depth 0.25 */
    glColor3f(0, 1, 0);
    quad(12, 12, 28, 28, 0.0f); /* depth 0.5: behind the red one where they overlap */
    glShadeModel(GL_SMOOTH);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 1, 0);
    glVertex2f(32, 2);
    glColor3f(0, 1, 1);
    glVertex2f(62, 20);
    glColor3f(1, 0, 1);
    glVertex2f(40, 60);
    glEnd();
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glColor4f(1, 1, 1, 0.5f);
    quad(2, 40, 30, 62, 0.0f);
    glDisable(GL_BLEND);
    glDisable(GL_DEPTH_TEST);
}

static void texture_2d(GLuint t, int levels) {
    glBindTexture(GL_TEXTURE_2D, t);
    for (int l = 0; l < levels; l++)
        glTexImage2D(GL_TEXTURE_2D, l, GL_RGBA8, S >> l, S >> l, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, levels > 1 ? GL_NEAREST_MIPMAP_NEAREST : GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
}

/* The window's left S x S pixels show texture t, one texel per pixel. */
static void draw_with(GLuint t, unsigned char *out) {
    glViewport(0, 0, W, H);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    pixel_ortho(W, H);
    glBindTexture(GL_TEXTURE_2D, t);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0);
    glVertex2f(0, 0);
    glTexCoord2f(1, 0);
    glVertex2f(S, 0);
    glTexCoord2f(1, 1);
    glVertex2f(S, S);
    glTexCoord2f(0, 1);
    glVertex2f(0, S);
    glEnd();
    glDisable(GL_TEXTURE_2D);
    glReadPixels(0, 0, S, S, GL_RGBA, GL_UNSIGNED_BYTE, out);
}

static int differing(const unsigned char *a, const unsigned char *b, int n) {
    int d = 0;
    for (int i = 0; i < n; i++)
        d += a[i] != b[i];
    return d;
}

static void check_px(const char *what, const unsigned char *img, int x, int y, int r, int g, int b) {
    const unsigned char *p = img + 4 * (y * S + x);
    check(p[0] == r && p[1] == g && p[2] == b, N("%s pixel (%d, %d)", what, x, y), "expected %d %d %d, got %d %d %d",
          r, g, b, p[0], p[1], p[2]);
}

int main(void) {
    static unsigned char buf[W * H * 4];
    static unsigned char fbo_tex[S * S * 4], copy_tex[S * S * 4], fbo_win[S * S * 4], copy_win[S * S * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H)) return 2;
    glPixelStorei(GL_PACK_ALIGNMENT, 1);

    GLuint tex[3], fb, depth;
    glGenTextures(3, tex);
    texture_2d(tex[0], 1);
    glGenFramebuffersEXT(1, &fb);
    glGenRenderbuffersEXT(1, &depth);
    glBindRenderbufferEXT(GL_RENDERBUFFER_EXT, depth);
    glRenderbufferStorageEXT(GL_RENDERBUFFER_EXT, GL_DEPTH_COMPONENT24, S, S);
    glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, fb);
    check_int("incomplete without attachments", GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT_EXT,
              glCheckFramebufferStatusEXT(GL_FRAMEBUFFER_EXT));
    glFramebufferTexture2DEXT(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT0_EXT, GL_TEXTURE_2D, tex[0], 0);
    glFramebufferRenderbufferEXT(GL_FRAMEBUFFER_EXT, GL_DEPTH_ATTACHMENT_EXT, GL_RENDERBUFFER_EXT, depth);
    check_int("complete", GL_FRAMEBUFFER_COMPLETE_EXT, glCheckFramebufferStatusEXT(GL_FRAMEBUFFER_EXT));
    GLint v = -1;
    glGetIntegerv(GL_FRAMEBUFFER_BINDING_EXT, &v);
    check_int("FRAMEBUFFER_BINDING", (GLint)fb, v);
    glGetIntegerv(GL_DEPTH_BITS, &v);
    check_int("DEPTH_BITS of the framebuffer object", 24, v);
    glGetIntegerv(GL_STENCIL_BITS, &v);
    check_int("STENCIL_BITS of the framebuffer object", 0, v);
    check_error("setup", GL_NO_ERROR);

    scene();
    glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, 0);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, fbo_tex);

    /* The same scene in the window, copied into a texture. */
    scene();
    texture_2d(tex[1], 1);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 0, 0, S, S, 0);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, copy_tex);
    check_error("scene twice", GL_NO_ERROR);

    check_int("FBO texture == glCopyTexImage2D texture (differing bytes)", 0, differing(fbo_tex, copy_tex, S * S * 4));
    check_px("clear", fbo_tex, 60, 60, 64, 128, 191);
    check_px("red quad", fbo_tex, 8, 8, 255, 0, 0);
    check_px("red in front of green", fbo_tex, 16, 16, 255, 0, 0);
    check_px("green quad", fbo_tex, 24, 24, 0, 255, 0);
    /* 0.5 * 255 + 0.5 * the clear color, each rounded once more by Mesa and softgl alike:
     * within one step of the exact blend. */
    const unsigned char *p = fbo_tex + 4 * (50 * S + 10);
    check(abs(p[0] - 159) <= 1 && abs(p[1] - 191) <= 1 && abs(p[2] - 223) <= 1, "blended quad pixel (10, 50)",
          "expected ~159 191 223, got %d %d %d", p[0], p[1], p[2]);

    draw_with(tex[0], fbo_win);
    draw_with(tex[1], copy_win);
    check_int("window drawn with either texture (differing bytes)", 0, differing(fbo_win, copy_win, S * S * 4));
    check_int("window drawn with the FBO texture == the texture", 0, differing(fbo_win, fbo_tex, S * S * 4));

    /* Level 1 of a mipmapped texture as the color image: the other levels keep their texels. */
    texture_2d(tex[2], 7);
    static unsigned char lvl0[S * S * 4];
    memset(lvl0, 200, sizeof lvl0);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, S, S, GL_RGBA, GL_UNSIGNED_BYTE, lvl0);
    glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, fb);
    glFramebufferRenderbufferEXT(GL_FRAMEBUFFER_EXT, GL_DEPTH_ATTACHMENT_EXT, GL_RENDERBUFFER_EXT, 0);
    glFramebufferTexture2DEXT(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT0_EXT, GL_TEXTURE_2D, tex[2], 1);
    check_int("level 1 complete", GL_FRAMEBUFFER_COMPLETE_EXT, glCheckFramebufferStatusEXT(GL_FRAMEBUFFER_EXT));
    glViewport(0, 0, S / 2, S / 2);
    glClearColor(0, 1, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, 0);
    static unsigned char l0[S * S * 4], l1[S * S];
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, l0);
    glGetTexImage(GL_TEXTURE_2D, 1, GL_RGBA, GL_UNSIGNED_BYTE, l1);
    check_int("level 0 untouched", 0, differing(l0, lvl0, S * S * 4));
    check(l1[0] == 0 && l1[1] == 255 && l1[2] == 0 && l1[4 * (32 * 32) - 3] == 255, "level 1 cleared green",
          "got %d %d %d", l1[0], l1[1], l1[2]);
    /* glGenerateMipmapEXT from level 0 replaces level 1 by level 0's average. */
    glGenerateMipmapEXT(GL_TEXTURE_2D);
    glGetTexImage(GL_TEXTURE_2D, 1, GL_RGBA, GL_UNSIGNED_BYTE, l1);
    check(l1[0] == 200 && l1[1] == 200 && l1[2] == 200, "level 1 regenerated", "got %d %d %d", l1[0], l1[1], l1[2]);

    /* One DEPTH24_STENCIL8 texture as both depth and stencil attachment (the same image at
     * two points): drawing writes both, and both reach the texture. */
    GLuint ds, fb2, color2;
    glGenTextures(1, &ds);
    glBindTexture(GL_TEXTURE_2D, ds);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH24_STENCIL8_EXT, 16, 16, 0, GL_DEPTH_STENCIL_EXT,
                 GL_UNSIGNED_INT_24_8_EXT, NULL);
    glGenTextures(1, &color2);
    glBindTexture(GL_TEXTURE_2D, color2);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glGenFramebuffersEXT(1, &fb2);
    glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, fb2);
    glFramebufferTexture2DEXT(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT0_EXT, GL_TEXTURE_2D, color2, 0);
    glFramebufferTexture2DEXT(GL_FRAMEBUFFER_EXT, GL_DEPTH_ATTACHMENT_EXT, GL_TEXTURE_2D, ds, 0);
    glFramebufferTexture2DEXT(GL_FRAMEBUFFER_EXT, GL_STENCIL_ATTACHMENT_EXT, GL_TEXTURE_2D, ds, 0);
    check_int("depth/stencil texture at both points: complete", GL_FRAMEBUFFER_COMPLETE_EXT,
              glCheckFramebufferStatusEXT(GL_FRAMEBUFFER_EXT));
    glViewport(0, 0, 16, 16);
    glClearDepth(1.0);
    glClearStencil(0);
    glClear(GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    pixel_ortho(16, 16);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 7, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    quad(0, 0, 16, 16, 0.0f); /* window depth 0.5 */
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_DEPTH_TEST);
    GLfloat d = -1;
    GLubyte st = 0;
    glReadPixels(3, 3, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &d);
    glReadPixels(3, 3, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &st);
    check_near("depth read from the framebuffer object", 0.5, d, 1e-6);
    check_int("stencil read from the framebuffer object", 7, st);
    glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, 0);
    static GLuint packed[16 * 16];
    glBindTexture(GL_TEXTURE_2D, ds);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_STENCIL_EXT, GL_UNSIGNED_INT_24_8_EXT, packed);
    /* 0.5 in 24 bits: 0x7fffff or 0x800000 (rounding), stencil in the low byte. */
    check(((packed[50] >> 8) == 0x7fffff || (packed[50] >> 8) == 0x800000) && (packed[50] & 0xff) == 7,
          "depth and stencil reached the texture", "expected 0x7fffff07 or 0x80000007, got 0x%08x", packed[50]);
    glDeleteFramebuffersEXT(1, &fb2);

    /* Errors: an unknown target, a name never generated for the ARB entry point. */
    glBindFramebufferEXT(GL_TEXTURE_2D, fb);
    check_error("glBindFramebufferEXT(bad target)", GL_INVALID_ENUM);
    glFramebufferTexture2DEXT(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT0_EXT, GL_TEXTURE_2D, tex[0], 0);
    check_error("attach to the window framebuffer", GL_INVALID_OPERATION);
    glDeleteFramebuffersEXT(1, &fb);
    glDeleteRenderbuffersEXT(1, &depth);
    check_true("deleted framebuffer is gone", !glIsFramebufferEXT(fb), "glIsFramebufferEXT false");
    check_error("end", GL_NO_ERROR);
    OSMesaDestroyContext(ctx);
    return api_done();
}
