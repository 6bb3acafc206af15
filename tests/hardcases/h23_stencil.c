/* H23: stencil wrap, saturation, reference clamping, masks (4.1.5), 8-bit stencil, 1-px
 * points. Stored values are set by a point with ALWAYS/REPLACE, then the op under test is
 * applied with another point, and the stencil is read back with GL_STENCIL_INDEX/UNSIGNED_BYTE.
 * [MUST] all exact: (a) INCR/DECR clamp, (b) INCR_WRAP/DECR_WRAP wrap, (c) INVERT, (d) write
 * mask on the stored result, (e)/(f) ref clamped to [0,255] (not masked), (g) masked compare,
 * (h) sfail/dpfail/dppass with depth test on and off, (i) glClearStencil masked to 0xFF. */
#include "harness.h"

static void pt(int x, int y) {
    glBegin(GL_POINTS);
    glVertex2f(x + 0.5f, y + 0.5f);
    glEnd();
}

static void st_reset(void) {
    hc_reset_state();
    glStencilMask(0xFF);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 0, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
}

static void st_done(void) {
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_DEPTH_TEST);
    glStencilMask(0xFF);
    glStencilFunc(GL_ALWAYS, 0, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
}

static void set_stencil(int x, int y, int v) {
    glStencilMask(0xFF);
    glStencilFunc(GL_ALWAYS, v, 0xFF);
    glStencilOp(GL_REPLACE, GL_REPLACE, GL_REPLACE);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE); /* stencil only */
    pt(x, y);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
}

static int get_stencil(int x, int y) {
    GLubyte s = 0;
    glReadPixels(x, y, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &s);
    return s;
}

/* Stored s, apply op (as dppass, depth off) with mask wm and ref; return new stencil. */
static int apply_op(int s, GLenum op, int ref, int wm) {
    st_reset();
    set_stencil(0, 0, s);
    glStencilMask((GLuint)wm);
    glStencilFunc(GL_ALWAYS, ref, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, op);
    pt(0, 0);
    int v = get_stencil(0, 0);
    st_done();
    return v;
}

static void op_case(const char *name, int s, GLenum op, int ref, int wm, int expect) {
    hc_result r;
    hc_res_init(&r, "H23-%s", name);
    int v = apply_op(s, op, ref, wm);
    hc_extra(&r, "\"stored\":%d,\"got\":%d,\"expected\":%d", s, v, expect);
    hc_must(&r, v == expect, "stencil op result");
    hc_no_error(&r);
    report(&r);
}

/* Does a point pass the stencil test against stored s? (color written) */
static int passes(int s, GLenum func, int ref, unsigned mask) {
    st_reset();
    set_stencil(0, 0, s);
    glStencilFunc(func, ref, mask);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glColor4ub(255, 255, 255, 255);
    pt(0, 0);
    unsigned char p[4];
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
    st_done();
    return p[0] == 255;
}

static void func_case(const char *name, int s, GLenum func, int ref, unsigned mask, int expect) {
    hc_result r;
    hc_res_init(&r, "H23-%s", name);
    int v = passes(s, func, ref, mask);
    hc_extra(&r, "\"stored\":%d,\"passed\":%d,\"expected\":%d", s, v, expect);
    hc_must(&r, v == expect, "stencil test result");
    hc_no_error(&r);
    report(&r);
}

/* (h): ops ZERO (sfail), INVERT (dpfail), REPLACE (dppass) with ref 0x33 on stored 0x10. */
static void ops_h(void) {
    hc_result r;
    hc_res_init(&r, "H23-h-sfail-dpfail-dppass");
    struct { const char *what; GLenum func; int depth_on; double clear_depth; int expect; } c[] = {
        {"sfail_depth_off", GL_NEVER, 0, 1.0, 0x00},
        {"sfail_depth_fail", GL_NEVER, 1, 0.0, 0x00},
        {"sfail_depth_pass", GL_NEVER, 1, 1.0, 0x00},
        {"dpfail", GL_ALWAYS, 1, 0.0, 0xEF},
        {"dppass_depth_on", GL_ALWAYS, 1, 1.0, 0x33},
        {"dppass_depth_off", GL_ALWAYS, 0, 0.0, 0x33},
    };
    for (int i = 0; i < 6; i++) {
        st_reset();
        glClearDepth(c[i].clear_depth);
        glClear(GL_DEPTH_BUFFER_BIT);
        set_stencil(0, 0, 0x10);
        glStencilFunc(c[i].func, 0x33, 0xFF);
        glStencilOp(GL_ZERO, GL_INVERT, GL_REPLACE);
        if (c[i].depth_on) {
            glEnable(GL_DEPTH_TEST);
            glDepthFunc(GL_LESS);
        }
        pt(0, 0); /* z = 0 -> window depth 0.5 */
        int v = get_stencil(0, 0);
        st_done();
        hc_extra(&r, "\"%s\":%d", c[i].what, v);
        hc_must(&r, v == c[i].expect, c[i].what);
    }
    hc_no_error(&r);
    report(&r);
}

int main(void) {
    hc_begin();
    GLint bits = 0;
    glGetIntegerv(GL_STENCIL_BITS, &bits);
    if (bits != 8) hc_die("need an 8-bit stencil buffer");
    op_case("a-incr-255", 255, GL_INCR, 0, 0xFF, 255);
    op_case("a-decr-0", 0, GL_DECR, 0, 0xFF, 0);
    op_case("a-incr-7", 7, GL_INCR, 0, 0xFF, 8);
    op_case("a-decr-7", 7, GL_DECR, 0, 0xFF, 6);
    op_case("b-incr-wrap-255", 255, GL_INCR_WRAP, 0, 0xFF, 0);
    op_case("b-decr-wrap-0", 0, GL_DECR_WRAP, 0, 0xFF, 255);
    op_case("c-invert-5a", 0x5A, GL_INVERT, 0, 0xFF, 0xA5);
    op_case("d-writemask-0f-incr-1f", 0x1F, GL_INCR, 0, 0x0F, 0x10);
    op_case("d-writemask-f0-replace", 0x3C, GL_REPLACE, 0xA5, 0xF0, 0xAC);
    op_case("zero", 0x77, GL_ZERO, 0, 0xFF, 0);
    op_case("replace-300-clamped", 0, GL_REPLACE, 300, 0xFF, 255);
    func_case("e-equal-300-vs-255", 255, GL_EQUAL, 300, 0xFF, 1);
    func_case("e-equal-300-vs-44", 44, GL_EQUAL, 300, 0xFF, 0);
    func_case("f-lequal-neg5-vs-100", 100, GL_LEQUAL, -5, 0xFF, 1);
    func_case("f-gequal-neg5-vs-100", 100, GL_GEQUAL, -5, 0xFF, 0);
    func_case("f-gequal-neg5-vs-0", 0, GL_GEQUAL, -5, 0xFF, 1);
    func_case("g-masked-equal", 0xF3, GL_EQUAL, 0x13, 0x0F, 1);
    func_case("g-masked-notequal", 0xF3, GL_NOTEQUAL, 0x13, 0x0F, 0);
    ops_h();
    {
        hc_result r;
        hc_res_init(&r, "H23-i-clear-stencil-0x1ff");
        hc_reset_state();
        glStencilMask(0xFF);
        glClearStencil(0x1FF);
        glClear(GL_STENCIL_BUFFER_BIT);
        int v = get_stencil(10, 10), v2 = get_stencil(63, 63);
        glClearStencil(0);
        hc_extra(&r, "\"got\":[%d,%d]", v, v2);
        hc_must(&r, v == 0xFF && v2 == 0xFF, "clear value must be masked to 0xFF");
        hc_no_error(&r);
        report(&r);
    }
    return hc_end();
}
