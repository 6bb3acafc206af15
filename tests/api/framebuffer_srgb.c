/* EXT_framebuffer_sRGB / ARB_framebuffer_sRGB: with GL_FRAMEBUFFER_SRGB enabled and an sRGB
 * color image drawn into (an FBO's GL_SRGB8_ALPHA8 / GL_SRGB8 texture or renderbuffer), the
 * written R, G, B are sRGB-encoded, blending reads the destination linearized, alpha stays
 * linear; with it disabled, or into a linear buffer, nothing is converted. Clears and
 * glDrawPixels take the conversion; glReadPixels and glCopyTexImage copy the stored values;
 * glBlitFramebuffer decodes an sRGB source and encodes an sRGB destination when it is on
 * and glCopyPixels decodes an sRGB source (what Mesa 22.3 does, measured). The logic op has no effect on such a buffer (GL 4.6
 * 17.3.11; Mesa does the same). Queries, attribute stacks, errors.
 *
 * Expected values come from the spec's formulas in double precision:
 *   encode(l) = l <= 0.0031308 ? 12.92 l : 1.055 l^(1/2.4) - 0.055
 *   decode(c) = c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055)^2.4
 * and a stored value is round(255 * encode(l)). softgl evaluates the formula exactly; Mesa's
 * llvmpipe uses an approximation that is 1 off on 17 of the 256 k/255 inputs, so the
 * encoding is checked twice: within 1 (both), and exact (softgl). Blends are checked within 1
 * of the f64 value (one rounding plus the decode table's f32 precision). */
#define GL_GLEXT_PROTOTYPES
#include "check.h"
#include <GL/glext.h>
#include <math.h>

#ifndef GL_FRAMEBUFFER_SRGB
#define GL_FRAMEBUFFER_SRGB 0x8DB9
#endif
#ifndef GL_FRAMEBUFFER_SRGB_CAPABLE_EXT
#define GL_FRAMEBUFFER_SRGB_CAPABLE_EXT 0x8DBA
#endif

static double dec(int v) {
    double c = v / 255.0;
    return c <= 0.04045 ? c / 12.92 : pow((c + 0.055) / 1.055, 2.4);
}
static double enc(double l) {
    if (l < 0) l = 0;
    if (l > 1) l = 1;
    return l <= 0.0031308 ? l * 12.92 : 1.055 * pow(l, 1 / 2.4) - 0.055;
}
static int to8(double x) { return (int)floor(x * 255.0 + 0.5); }

static unsigned char win[64 * 64 * 4];

static void full_quad(float r, float g, float b, float a) {
    glColor4f(r, g, b, a);
    glBegin(GL_QUADS);
    glVertex2f(-1, -1);
    glVertex2f(1, -1);
    glVertex2f(1, 1);
    glVertex2f(-1, 1);
    glEnd();
}

static void px(int x, int y, unsigned char *p) { glReadPixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p); }

static void near_px(const char *name, const unsigned char *p, const int want[4], int tol) {
    int ok = 1;
    for (int c = 0; c < 4; c++) ok &= abs(p[c] - want[c]) <= tol;
    check(ok, name, "expected (%d,%d,%d,%d) +-%d, got (%d,%d,%d,%d)", want[0], want[1], want[2], want[3], tol, p[0],
          p[1], p[2], p[3]);
}

/* Clear to the stored bytes d[] with the conversion off (the clear color is k/255, which
 * stores k exactly). */
static void clear_raw(const int d[4]) {
    GLboolean on = glIsEnabled(GL_FRAMEBUFFER_SRGB);
    glDisable(GL_FRAMEBUFFER_SRGB);
    glClearColor(d[0] / 255.0f, d[1] / 255.0f, d[2] / 255.0f, d[3] / 255.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    if (on) glEnable(GL_FRAMEBUFFER_SRGB);
}

static GLuint make_fbo_tex(GLenum internal, int w, int h, GLuint *tex) {
    GLuint fbo;
    glGenTextures(1, tex);
    glBindTexture(GL_TEXTURE_2D, *tex);
    glTexImage2D(GL_TEXTURE_2D, 0, internal, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glGenFramebuffersEXT(1, &fbo);
    glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, fbo);
    glFramebufferTexture2DEXT(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT0_EXT, GL_TEXTURE_2D, *tex, 0);
    return fbo;
}

static GLint geti(GLenum e) {
    GLint v = -7;
    glGetIntegerv(e, &v);
    return v;
}

int main(void) {
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, win, GL_UNSIGNED_BYTE, 64, 64)) return 2;
    const char *ext = (const char *)glGetString(GL_EXTENSIONS);
    check_true("GL_EXT_framebuffer_sRGB listed", strstr(ext, "GL_EXT_framebuffer_sRGB ") != NULL, "listed");
    check_true("GL_ARB_framebuffer_sRGB listed", strstr(ext, "GL_ARB_framebuffer_sRGB ") != NULL, "listed");
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    /* Queries and errors. */
    check_int("FRAMEBUFFER_SRGB initially disabled", 0, glIsEnabled(GL_FRAMEBUFFER_SRGB));
    check_int("window not sRGB-capable", 0, geti(GL_FRAMEBUFFER_SRGB_CAPABLE_EXT));
    GLboolean bv = 9;
    glGetBooleanv(GL_FRAMEBUFFER_SRGB_CAPABLE_EXT, &bv);
    check_int("window not sRGB-capable (boolean)", 0, bv);
    glEnable(GL_FRAMEBUFFER_SRGB);
    check_int("glEnable(FRAMEBUFFER_SRGB) no error", GL_NO_ERROR, glGetError());
    check_int("IsEnabled after enable", 1, glIsEnabled(GL_FRAMEBUFFER_SRGB));
    check_int("GetIntegerv(FRAMEBUFFER_SRGB)", 1, geti(GL_FRAMEBUFFER_SRGB));
    glEnable(GL_FRAMEBUFFER_SRGB_CAPABLE_EXT);
    check_int("glEnable(FRAMEBUFFER_SRGB_CAPABLE) INVALID_ENUM", GL_INVALID_ENUM, glGetError());
    glIsEnabled(GL_FRAMEBUFFER_SRGB_CAPABLE_EXT);
    check_int("glIsEnabled(FRAMEBUFFER_SRGB_CAPABLE) INVALID_ENUM", GL_INVALID_ENUM, glGetError());
    glBegin(GL_POINTS);
    glDisable(GL_FRAMEBUFFER_SRGB);
    glEnd();
    check_int("glDisable inside Begin/End INVALID_OPERATION", GL_INVALID_OPERATION, glGetError());
    check_int("still enabled", 1, glIsEnabled(GL_FRAMEBUFFER_SRGB));
    /* Saved by both GL_COLOR_BUFFER_BIT and GL_ENABLE_BIT (as Mesa). */
    glPushAttrib(GL_COLOR_BUFFER_BIT);
    glDisable(GL_FRAMEBUFFER_SRGB);
    glPopAttrib();
    check_int("restored by COLOR_BUFFER_BIT", 1, glIsEnabled(GL_FRAMEBUFFER_SRGB));
    glPushAttrib(GL_ENABLE_BIT);
    glDisable(GL_FRAMEBUFFER_SRGB);
    glPopAttrib();
    check_int("restored by ENABLE_BIT", 1, glIsEnabled(GL_FRAMEBUFFER_SRGB));
    glPushAttrib(GL_CURRENT_BIT);
    glDisable(GL_FRAMEBUFFER_SRGB);
    glPopAttrib();
    check_int("not restored by CURRENT_BIT", 0, glIsEnabled(GL_FRAMEBUFFER_SRGB));
    /* Compiled into display lists as any enable. */
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glEnable(GL_FRAMEBUFFER_SRGB);
    glEndList();
    check_int("not executed while compiling", 0, glIsEnabled(GL_FRAMEBUFFER_SRGB));
    glCallList(list);
    check_int("enabled by the list", 1, glIsEnabled(GL_FRAMEBUFFER_SRGB));

    /* The window is linear: no conversion with the enable on. */
    glViewport(0, 0, 64, 64);
    full_quad(0.5f, 0.25f, 0.75f, 0.5f);
    unsigned char p[4 * 256];
    px(0, 0, p);
    near_px("window: enable on, no conversion", p, (int[]){128, 64, 191, 128}, 0);

    /* An sRGB texture image. */
    GLuint tex;
    GLuint fbo = make_fbo_tex(GL_SRGB8_ALPHA8_EXT, 256, 4, &tex);
    check_hex("sRGB FBO complete", GL_FRAMEBUFFER_COMPLETE_EXT, glCheckFramebufferStatusEXT(GL_FRAMEBUFFER_EXT));
    check_int("sRGB texture FBO sRGB-capable", 1, geti(GL_FRAMEBUFFER_SRGB_CAPABLE_EXT));
    GLint encoding = 0;
    glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_FRAMEBUFFER_ATTACHMENT_COLOR_ENCODING,
                                          &encoding);
    check_hex("COLOR_ENCODING of the sRGB texture", GL_SRGB, encoding);
    glViewport(0, 0, 256, 4);

    /* Every linear k/255 (column k, glColor4ub) encodes to round(255 encode(k/255)); alpha
     * is written as given. */
    glBegin(GL_LINES);
    for (int i = 0; i < 256; i++) {
        glColor4ub(i, i, i, i);
        glVertex2f((i + 0.5f) / 128.0f - 1, -1);
        glVertex2f((i + 0.5f) / 128.0f - 1, 1);
    }
    glEnd();
    glReadPixels(0, 0, 256, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
    int exact = 0, within1 = 0, maxd = 0, alpha_ok = 1;
    for (int i = 0; i < 256; i++) {
        int d = 0;
        for (int c = 0; c < 3; c++) {
            int e = abs(p[4 * i + c] - to8(enc(i / 255.0)));
            d = e > d ? e : d;
        }
        exact += d == 0;
        within1 += d <= 1;
        maxd = d > maxd ? d : maxd;
        alpha_ok &= p[4 * i + 3] == i;
    }
    printf("encode of k/255: %.1f%% exact, %.1f%% within 1, max diff %d\n", 100.0 * exact / 256, 100.0 * within1 / 256,
           maxd);
    check(maxd <= 1, "encode of k/255 within 1 of the formula", "max diff %d", maxd);
    check(exact == 256, "encode of k/255 exact (the formula rounded)", "%d of 256 exact", exact);
    check_true("alpha not converted", alpha_ok, "alpha = k");
    /* The image holds the encoded values (glGetTexImage after the framebuffer is unbound). */
    glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, 0);
    unsigned char *img = malloc(256 * 4 * 4);
    glBindTexture(GL_TEXTURE_2D, tex);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    check_true("texture holds what was read", memcmp(img, p, 256 * 4) == 0, "same bytes");
    free(img);
    glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, fbo);

    /* Reads copy the stored values, with the enable on or off, as bytes or floats. */
    unsigned char q[4];
    px(128, 0, q);
    int stored128 = q[0];
    check_int("ReadPixels with enable on: stored value", to8(enc(128 / 255.0)), stored128);
    glDisable(GL_FRAMEBUFFER_SRGB);
    px(128, 0, q);
    check_int("ReadPixels with enable off: same", stored128, q[0]);
    glEnable(GL_FRAMEBUFFER_SRGB);
    float fv[4];
    glReadPixels(128, 0, 1, 1, GL_RGBA, GL_FLOAT, fv);
    check(fabs(fv[0] - stored128 / 255.0) < 1e-6, "ReadPixels GL_FLOAT: stored / 255", "expected %f, got %f",
          stored128 / 255.0, fv[0]);

    /* Enable off: written as given. */
    glDisable(GL_FRAMEBUFFER_SRGB);
    full_quad(0.5f, 0.25f, 0.75f, 0.5f);
    px(0, 0, q);
    near_px("enable off: no conversion", q, (int[]){128, 64, 191, 128}, 0);
    glEnable(GL_FRAMEBUFFER_SRGB);

    /* Clears: encoded with the enable on, as given with it off. */
    glClearColor(0.5f, 0.2f, 0.0f, 0.5f);
    glClear(GL_COLOR_BUFFER_BIT);
    px(3, 2, q);
    near_px("clear, enable on: encoded", q, (int[]){to8(enc(0.5)), to8(enc(0.2)), 0, 128}, 0);
    glDisable(GL_FRAMEBUFFER_SRGB);
    glClear(GL_COLOR_BUFFER_BIT);
    px(3, 2, q);
    near_px("clear, enable off: as given", q, (int[]){128, 51, 0, 128}, 0);
    glEnable(GL_FRAMEBUFFER_SRGB);

    /* Blending in linear space: the destination decoded, the result encoded. */
    const int d[4] = {128, 64, 200, 128};
    const double s[4] = {0.25, 0.5, 0.75, 0.5};
    clear_raw(d);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    full_quad(s[0], s[1], s[2], s[3]);
    px(0, 0, q);
    int want[4];
    for (int c = 0; c < 3; c++) want[c] = to8(enc(s[3] * s[c] + (1 - s[3]) * dec(d[c])));
    want[3] = to8(s[3] * s[3] + (1 - s[3]) * d[3] / 255.0);
    near_px("blend SRC_ALPHA, ONE_MINUS_SRC_ALPHA in linear space", q, want, 1);
    clear_raw(d);
    glBlendFunc(GL_ONE, GL_ONE);
    full_quad(s[0], s[1], s[2], s[3]);
    px(0, 0, q);
    for (int c = 0; c < 3; c++) want[c] = to8(enc(s[c] + dec(d[c])));
    want[3] = to8(fmin(1, s[3] + d[3] / 255.0));
    near_px("blend ONE, ONE in linear space (saturating)", q, want, 1);
    clear_raw(d);
    glBlendFunc(GL_DST_COLOR, GL_ZERO);
    full_quad(s[0], s[1], s[2], s[3]);
    px(0, 0, q);
    for (int c = 0; c < 3; c++) want[c] = to8(enc(s[c] * dec(d[c])));
    want[3] = to8(s[3] * d[3] / 255.0);
    near_px("blend DST_COLOR, ZERO: linear destination factor", q, want, 1);
    /* Blending with the enable off: the stored values blend as linear ones. */
    glDisable(GL_FRAMEBUFFER_SRGB);
    clear_raw(d);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    full_quad(s[0], s[1], s[2], s[3]);
    px(0, 0, q);
    for (int c = 0; c < 4; c++) want[c] = to8(s[3] * s[c] + (1 - s[3]) * d[c] / 255.0);
    near_px("blend, enable off: stored values blended as given", q, want, 1);
    glEnable(GL_FRAMEBUFFER_SRGB);
    glDisable(GL_BLEND);

    /* The color mask. */
    clear_raw(d);
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
    full_quad(s[0], s[1], s[2], s[3]);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    px(0, 0, q);
    near_px("color mask: R, B encoded, G, A kept", q, (int[]){to8(enc(s[0])), d[1], to8(enc(s[2])), d[3]}, 0);
    /* The logic op has no effect on an sRGB buffer with the enable on: the source is written
     * encoded (GL 4.6 17.3.11, Mesa llvmpipe alike), even with blending enabled. */
    clear_raw(d);
    glEnable(GL_COLOR_LOGIC_OP);
    glLogicOp(GL_XOR);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    full_quad(s[0], s[1], s[2], s[3]);
    glDisable(GL_BLEND);
    px(0, 0, q);
    near_px("logic op: no effect, source encoded", q, (int[]){to8(enc(s[0])), to8(enc(s[1])), to8(enc(s[2])), 128}, 1);
    glDisable(GL_FRAMEBUFFER_SRGB);
    clear_raw(d);
    full_quad(s[0], s[1], s[2], s[3]);
    px(0, 0, q);
    near_px("logic op, enable off: applied to stored values", q, (int[]){64 ^ 128, 128 ^ 64, 191 ^ 200, 128 ^ 128}, 0);
    glDisable(GL_COLOR_LOGIC_OP);
    glEnable(GL_FRAMEBUFFER_SRGB);

    /* glDrawPixels' fragments are converted too. */
    unsigned char im[4] = {64, 128, 191, 255};
    glRasterPos2f(-1, -1);
    glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, im);
    px(0, 0, q);
    near_px("DrawPixels encoded", q,
            (int[]){to8(enc(64 / 255.0)), to8(enc(128 / 255.0)), to8(enc(191 / 255.0)), 255}, 0);

    /* glCopyPixels within the sRGB image: with the enable on the source is decoded and the
     * fragments encoded again, so the values are kept (as Mesa does); with it off, copied. */
    clear_raw(d);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 256, 0, 4, -1, 1);
    for (int on = 0; on < 2; on++) {
        if (on)
            glEnable(GL_FRAMEBUFFER_SRGB);
        else
            glDisable(GL_FRAMEBUFFER_SRGB);
        glRasterPos2i(100 + 4 * on, 0);
        glCopyPixels(0, 0, 2, 2, GL_COLOR);
        px(101 + 4 * on, 1, q);
        near_px(N("CopyPixels sRGB -> sRGB, enable %s: values kept", on ? "on" : "off"), q, d, 0);
    }
    glLoadIdentity();
    glEnable(GL_FRAMEBUFFER_SRGB);

    /* glCopyTexImage copies the stored values (into linear and sRGB textures, either way). */
    clear_raw(d);
    GLuint t2;
    glGenTextures(1, &t2);
    glBindTexture(GL_TEXTURE_2D, t2);
    for (int on = 0; on < 2; on++) {
        if (on)
            glEnable(GL_FRAMEBUFFER_SRGB);
        else
            glDisable(GL_FRAMEBUFFER_SRGB);
        GLenum fmts[2] = {GL_RGBA8, GL_SRGB8_ALPHA8_EXT};
        for (int k = 0; k < 2; k++) {
            glCopyTexImage2D(GL_TEXTURE_2D, 0, fmts[k], 0, 0, 4, 4, 0);
            unsigned char tx[4 * 16];
            glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, tx);
            near_px(N("CopyTexImage into %s, enable %s: stored values", k ? "SRGB8_ALPHA8" : "RGBA8", on ? "on" : "off"),
                    tx, d, 0);
        }
    }

    /* glBlitFramebuffer: sRGB -> linear decodes with the enable on, copies with it off. */
    GLuint t3;
    GLuint lin = make_fbo_tex(GL_RGBA8, 8, 8, &t3);
    check_int("RGBA8 FBO not sRGB-capable", 0, geti(GL_FRAMEBUFFER_SRGB_CAPABLE_EXT));
    glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_FRAMEBUFFER_ATTACHMENT_COLOR_ENCODING,
                                          &encoding);
    check_hex("COLOR_ENCODING of RGBA8", GL_LINEAR, encoding);
    glViewport(0, 0, 8, 8);
    full_quad(0.5f, 0.25f, 0.75f, 0.5f);
    px(0, 0, q);
    near_px("linear FBO, enable on: no conversion", q, (int[]){128, 64, 191, 128}, 0);
    for (int on = 0; on < 2; on++) {
        if (on)
            glEnable(GL_FRAMEBUFFER_SRGB);
        else
            glDisable(GL_FRAMEBUFFER_SRGB);
        glBindFramebufferEXT(GL_READ_FRAMEBUFFER_EXT, fbo);
        glBindFramebufferEXT(GL_DRAW_FRAMEBUFFER_EXT, lin);
        glBlitFramebuffer(0, 0, 4, 4, 0, 0, 4, 4, GL_COLOR_BUFFER_BIT, GL_NEAREST);
        glBindFramebufferEXT(GL_READ_FRAMEBUFFER_EXT, lin);
        px(1, 1, q);
        if (on)
            near_px("blit sRGB -> linear, enable on: decoded", q,
                    (int[]){to8(dec(d[0])), to8(dec(d[1])), to8(dec(d[2])), d[3]}, 1);
        else
            near_px("blit sRGB -> linear, enable off: copied", q, d, 0);
    }
    /* linear -> sRGB encodes with the enable on. */
    glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, lin);
    clear_raw(d);
    for (int on = 0; on < 2; on++) {
        if (on)
            glEnable(GL_FRAMEBUFFER_SRGB);
        else
            glDisable(GL_FRAMEBUFFER_SRGB);
        glBindFramebufferEXT(GL_READ_FRAMEBUFFER_EXT, lin);
        glBindFramebufferEXT(GL_DRAW_FRAMEBUFFER_EXT, fbo);
        glBlitFramebuffer(0, 0, 4, 4, 0, 0, 4, 4, GL_COLOR_BUFFER_BIT, GL_NEAREST);
        glBindFramebufferEXT(GL_READ_FRAMEBUFFER_EXT, fbo);
        px(1, 1, q);
        if (on)
            near_px("blit linear -> sRGB, enable on: encoded", q,
                    (int[]){to8(enc(d[0] / 255.0)), to8(enc(d[1] / 255.0)), to8(enc(d[2] / 255.0)), d[3]}, 0);
        else
            near_px("blit linear -> sRGB, enable off: copied", q, d, 0);
    }
    /* sRGB -> sRGB with the enable on: decoded and encoded again, the same values. */
    glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, fbo);
    clear_raw(d);
    glEnable(GL_FRAMEBUFFER_SRGB);
    glBlitFramebuffer(0, 0, 4, 4, 8, 0, 12, 4, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    px(9, 1, q);
    near_px("blit sRGB -> sRGB, enable on: same values", q, d, 0);

    /* An sRGB renderbuffer. */
    GLuint rb, f4;
    glGenRenderbuffersEXT(1, &rb);
    glBindRenderbufferEXT(GL_RENDERBUFFER_EXT, rb);
    glRenderbufferStorageEXT(GL_RENDERBUFFER_EXT, GL_SRGB8_ALPHA8_EXT, 4, 4);
    glGenFramebuffersEXT(1, &f4);
    glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, f4);
    glFramebufferRenderbufferEXT(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT0_EXT, GL_RENDERBUFFER_EXT, rb);
    check_hex("sRGB renderbuffer FBO complete", GL_FRAMEBUFFER_COMPLETE_EXT,
              glCheckFramebufferStatusEXT(GL_FRAMEBUFFER_EXT));
    check_int("sRGB renderbuffer sRGB-capable", 1, geti(GL_FRAMEBUFFER_SRGB_CAPABLE_EXT));
    glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_FRAMEBUFFER_ATTACHMENT_COLOR_ENCODING,
                                          &encoding);
    check_hex("COLOR_ENCODING of the sRGB renderbuffer", GL_SRGB, encoding);
    glViewport(0, 0, 4, 4);
    full_quad(0.2f, 0.4f, 0.6f, 0.8f);
    px(2, 2, q);
    near_px("renderbuffer: encoded", q, (int[]){to8(enc(0.2)), to8(enc(0.4)), to8(enc(0.6)), to8(0.8)}, 0);

    /* GL_SRGB8 (no alpha): R, G, B encoded, alpha reads 1, DST_ALPHA blending sees 1. */
    GLuint t5;
    make_fbo_tex(GL_SRGB8_EXT, 4, 4, &t5);
    check_int("SRGB8 texture sRGB-capable", 1, geti(GL_FRAMEBUFFER_SRGB_CAPABLE_EXT));
    full_quad(0.2f, 0.4f, 0.6f, 0.3f);
    px(2, 2, q);
    near_px("SRGB8: encoded, alpha 255", q, (int[]){to8(enc(0.2)), to8(enc(0.4)), to8(enc(0.6)), 255}, 0);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE_MINUS_DST_ALPHA, GL_DST_ALPHA);
    full_quad(0.9f, 0.9f, 0.9f, 0.3f);
    glDisable(GL_BLEND);
    px(2, 2, q);
    near_px("SRGB8: DST_ALPHA is 1", q, (int[]){to8(enc(0.2)), to8(enc(0.4)), to8(enc(0.6)), 255}, 1);

    /* Round trip: render linear values into the sRGB texture, sample it (decoded) into the
     * window: the linear values come back. */
    glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, fbo);
    glViewport(0, 0, 256, 4);
    glBegin(GL_LINES);
    for (int i = 0; i < 256; i++) {
        glColor4ub(i, 255 - i, i / 2, 255);
        glVertex2f((i + 0.5f) / 128.0f - 1, -1);
        glVertex2f((i + 0.5f) / 128.0f - 1, 1);
    }
    glEnd();
    glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, 0);
    glDisable(GL_FRAMEBUFFER_SRGB);
    static unsigned char big[256 * 4];
    OSMesaMakeCurrent(ctx, big, GL_UNSIGNED_BYTE, 256, 1);
    glViewport(0, 0, 256, 1);
    glBindTexture(GL_TEXTURE_2D, tex);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0.5f), glVertex2f(-1, -1);
    glTexCoord2f(1, 0.5f), glVertex2f(1, -1);
    glTexCoord2f(1, 0.5f), glVertex2f(1, 1);
    glTexCoord2f(0, 0.5f), glVertex2f(-1, 1);
    glEnd();
    glDisable(GL_TEXTURE_2D);
    glReadPixels(0, 0, 256, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
    int rt_max = 0, rt_exact = 0;
    for (int i = 0; i < 256; i++) {
        int w3[3] = {i, 255 - i, i / 2}, m = 0;
        for (int c = 0; c < 3; c++) m = abs(p[4 * i + c] - w3[c]) > m ? abs(p[4 * i + c] - w3[c]) : m;
        rt_exact += m == 0;
        rt_max = m > rt_max ? m : rt_max;
    }
    printf("round trip encode -> decode of k/255: %.1f%% exact, max diff %d\n", 100.0 * rt_exact / 256, rt_max);
    /* Near 1 an 8-bit sRGB code spans over two linear steps of 1/255 (measured here: 44% of
     * the k/255 come back exact), so decode(encode(k/255)) can be 1 off, not more. */
    check(rt_max <= 1, "round trip within 1", "max diff %d", rt_max);
    check_int("no GL error", GL_NO_ERROR, glGetError());
    OSMesaDestroyContext(ctx);
    return api_done();
}
