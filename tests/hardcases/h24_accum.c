/* H24: accumulation-buffer precision (4.2.4). The context is created with 16 accumulation
 * bits per channel (OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 16, NULL)); a second context
 * without an accumulation buffer checks (g). Draws are full-window quads of solid
 * glColor4ub colors; pixel (32,32) is read (and the whole image checked for uniformity).
 * [MUST] (c) MULT, (d) RETURN clamping, (f) RETURN ignores blend/alpha/stencil but obeys the
 *        color mask, (g) INVALID_OPERATION without accum buffer; all exact. Also: the
 *        accumulation buffer is limited to the scissor box (ACCUM outside it does nothing).
 * [MAY]  (a) 33x255 + 32x0 each x 1/65 -> 129, (b) negative intermediate -> 39: +-1 LSB.
 * [QUALITY] (e) 256 x ACCUM(1/256) of 1/255 -> RETURN gives 1 (needs > 16-bit storage);
 *        always reported. */
#include "harness.h"

static void begin_accum(void) {
    setenv("GALLIUM_DRIVER", "llvmpipe", 0);
    hc_ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 16, NULL);
    if (!hc_ctx) hc_die("OSMesaCreateContextExt with accum 16 failed");
    if (!OSMesaMakeCurrent(hc_ctx, hc_fb, GL_UNSIGNED_BYTE, HC_W, HC_H))
        hc_die("OSMesaMakeCurrent failed");
    hc_reset_state();
    hc_drain_errors();
}

static void fullquad(int r, int g, int b, int a) {
    glColor4ub((GLubyte)r, (GLubyte)g, (GLubyte)b, (GLubyte)a);
    glBegin(GL_QUADS);
    glVertex2f(0, 0);
    glVertex2f(HC_W, 0);
    glVertex2f(HC_W, HC_H);
    glVertex2f(0, HC_H);
    glEnd();
}

/* Pixel (32,32) into p; returns 1 if every pixel equals it. */
static int read_uniform(unsigned char *p) {
    static unsigned char img[HC_N * 4];
    hc_read_rgba(img);
    memcpy(p, img + 4 * (32 * HC_W + 32), 4);
    for (int i = 0; i < HC_N; i++)
        if (memcmp(img + 4 * i, p, 4) != 0) return 0;
    return 1;
}

static void acc_reset(void) {
    hc_reset_state();
    glDisable(GL_SCISSOR_TEST);
    glClearAccum(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_ACCUM_BUFFER_BIT);
}

static void start(hc_result *r, const char *name) {
    hc_res_init(r, "%s", name);
    acc_reset();
}

static void finish(hc_result *r) {
    hc_no_error(r);
    report(r);
}

int main(void) {
    begin_accum();
    hc_result r;
    unsigned char p[4];
    GLint ab[4] = {0};
    glGetIntegerv(GL_ACCUM_RED_BITS, &ab[0]);
    glGetIntegerv(GL_ACCUM_GREEN_BITS, &ab[1]);
    glGetIntegerv(GL_ACCUM_BLUE_BITS, &ab[2]);
    glGetIntegerv(GL_ACCUM_ALPHA_BITS, &ab[3]);

    start(&r, "H24-accum-bits");
    hc_extra(&r, "\"accum_bits\":[%d,%d,%d,%d]", ab[0], ab[1], ab[2], ab[3]);
    hc_must(&r, ab[0] > 0 && ab[1] > 0 && ab[2] > 0, "no accumulation buffer");
    finish(&r);

    /* (a) */
    start(&r, "H24-a-65-draws");
    for (int i = 0; i < 65; i++) {
        fullquad(i % 2 == 0 ? 255 : 0, 0, 0, 255);
        glAccum(GL_ACCUM, 1 / 65.f);
    }
    glAccum(GL_RETURN, 1.0f);
    int uni = read_uniform(p);
    double exp_a = 255.0 * 33 / 65;
    hc_extra(&r, "\"R\":%d,\"exact\":%.3f,\"uniform\":%d", p[0], exp_a, uni);
    hc_may(&r, fabs(p[0] - exp_a) <= 1 && uni);
    hc_quality(&r, p[0] == 129);
    finish(&r);

    /* (b) */
    start(&r, "H24-b-negative-intermediate");
    fullquad(128, 0, 0, 255);
    glAccum(GL_LOAD, 1.0f);
    fullquad(191, 0, 0, 255);
    glAccum(GL_ACCUM, -1.0f);
    glAccum(GL_ADD, 0.4f);
    glAccum(GL_RETURN, 1.0f);
    uni = read_uniform(p);
    hc_extra(&r, "\"R\":%d,\"expected\":39,\"uniform\":%d", p[0], uni);
    hc_may(&r, abs(p[0] - 39) <= 1 && uni);
    hc_quality(&r, p[0] == 39);
    finish(&r);

    /* (c) */
    start(&r, "H24-c-mult");
    fullquad(128, 0, 0, 255);
    glAccum(GL_LOAD, 1.0f);
    glAccum(GL_MULT, 0.5f);
    glAccum(GL_RETURN, 1.0f);
    uni = read_uniform(p);
    hc_extra(&r, "\"R\":%d,\"expected\":64", p[0]);
    hc_must(&r, p[0] == 64 && uni, "LOAD 128, MULT 0.5, RETURN must give 64");
    finish(&r);

    /* (d) */
    start(&r, "H24-d-return-clamp");
    fullquad(191, 0, 0, 255);
    glAccum(GL_LOAD, 1.0f);
    glAccum(GL_RETURN, 2.0f);
    uni = read_uniform(p);
    int hi = p[0];
    fullquad(0, 0, 0, 255);
    glAccum(GL_LOAD, 1.0f);
    glAccum(GL_ADD, -0.25f);
    glAccum(GL_RETURN, 1.0f);
    uni &= read_uniform(p);
    hc_extra(&r, "\"R_high\":%d,\"R_low\":%d", hi, p[0]);
    hc_must(&r, hi == 255 && p[0] == 0 && uni, "RETURN must clamp to [0,1]");
    finish(&r);

    /* (e) */
    start(&r, "H24-e-256-small-steps");
    fullquad(1, 0, 0, 255);
    for (int i = 0; i < 256; i++) glAccum(GL_ACCUM, 1 / 256.f);
    glAccum(GL_RETURN, 1.0f);
    read_uniform(p);
    hc_extra(&r, "\"R\":%d,\"expected\":1,\"accum_red_bits\":%d", p[0], ab[0]);
    hc_quality(&r, p[0] == 1);
    finish(&r);

    /* (f) */
    start(&r, "H24-f-return-ignores-fragment-ops");
    fullquad(100, 150, 200, 255);
    glAccum(GL_LOAD, 1.0f);
    glClearColor(0, 50 / 255.0f, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    glEnable(GL_ALPHA_TEST);
    glAlphaFunc(GL_NEVER, 0);
    glClearStencil(0);
    glClear(GL_STENCIL_BUFFER_BIT);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_NEVER, 1, 0xFF);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_NEVER);
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE);
    glAccum(GL_RETURN, 1.0f);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDisable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ZERO);
    glDisable(GL_ALPHA_TEST);
    glAlphaFunc(GL_ALWAYS, 0);
    glDisable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 0, 0xFF);
    glDisable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    uni = read_uniform(p);
    hc_extra(&r, "\"got\":[%d,%d,%d,%d],\"expected\":[100,50,200,255]", p[0], p[1], p[2], p[3]);
    hc_must(&r, p[0] == 100 && p[1] == 50 && p[2] == 200 && p[3] == 255 && uni,
            "RETURN affected by blend/alpha/stencil/depth or color mask ignored");
    finish(&r);

    /* scissor limits the accumulation operations (4.2.4) */
    start(&r, "H24-scissor-limits-accum");
    fullquad(200, 0, 0, 255);
    glAccum(GL_LOAD, 1.0f);
    glEnable(GL_SCISSOR_TEST);
    glScissor(16, 16, 16, 16);
    glClearAccum(0.2f, 0, 0, 0); /* clear only inside the box */
    glClear(GL_ACCUM_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glAccum(GL_RETURN, 1.0f);
    {
        unsigned char in[4], out[4];
        glReadPixels(20, 20, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, in);
        glReadPixels(40, 40, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, out);
        hc_extra(&r, "\"inside_R\":%d,\"outside_R\":%d,\"expected\":[51,200]", in[0], out[0]);
        hc_must(&r, abs(in[0] - 51) <= 1 && out[0] == 200, "accum clear must be scissored");
        /* RETURN with scissor: only inside the box is written */
        glClear(GL_COLOR_BUFFER_BIT);
        glEnable(GL_SCISSOR_TEST);
        glScissor(0, 0, 8, 8);
        glAccum(GL_RETURN, 1.0f);
        glDisable(GL_SCISSOR_TEST);
        glReadPixels(4, 4, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, in);
        glReadPixels(40, 40, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, out);
        hc_extra(&r, "\"return_inside_R\":%d,\"return_outside_R\":%d", in[0], out[0]);
        hc_must(&r, in[0] == 200 && out[0] == 0, "RETURN must be scissored");
    }
    glScissor(0, 0, HC_W, HC_H);
    glClearAccum(0, 0, 0, 0);
    finish(&r);

    /* (g) */
    {
        hc_res_init(&r, "H24-g-no-accum-buffer");
        static unsigned char fb2[HC_N * 4];
        OSMesaContext c2 = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
        if (!c2 || !OSMesaMakeCurrent(c2, fb2, GL_UNSIGNED_BYTE, HC_W, HC_H))
            hc_die("second context");
        hc_drain_errors();
        GLint bits = -1;
        glGetIntegerv(GL_ACCUM_RED_BITS, &bits);
        glAccum(GL_ACCUM, 0.5f);
        GLenum e = glGetError();
        hc_extra(&r, "\"accum_red_bits\":%d,\"error\":\"0x%04x\"", bits, (unsigned)e);
        hc_must(&r, bits == 0, "GL_ACCUM_RED_BITS must be 0 without an accumulation buffer");
        hc_must(&r, e == GL_INVALID_OPERATION, "glAccum without accum buffer: INVALID_OPERATION");
        hc_drain_errors();
        glAccum(GL_RETURN, 1.0f);
        e = glGetError();
        hc_must(&r, e == GL_INVALID_OPERATION, "glAccum(RETURN) without accum buffer");
        hc_drain_errors();
        report(&r);
        OSMesaDestroyContext(c2);
        if (!OSMesaMakeCurrent(hc_ctx, hc_fb, GL_UNSIGNED_BYTE, HC_W, HC_H)) hc_die("back");
    }

    /* bad op enum */
    start(&r, "H24-bad-op");
    glAccum(GL_ONE, 1.0f);
    {
        GLenum e = glGetError();
        hc_extra(&r, "\"error\":\"0x%04x\"", (unsigned)e);
        hc_must(&r, e == GL_INVALID_ENUM, "glAccum(bad op) INVALID_ENUM");
    }
    hc_drain_errors();
    finish(&r);
    return hc_end();
}
