/* H22: alpha test boundary equality (4.1.4): ref is clamped to [0,1] and converted to a
 * fixed-point value like an A component (2.14.9, round to nearest); the fragment alpha is
 * rounded to the nearest integer too. 1-px points glColor4ub(255,255,255,a); a pixel is
 * "passed" when it was written (clear to 0).
 * [MUST] the point cases exact (EQUAL/LESS 128/255, GEQUAL 0.502, ALWAYS, NEVER, ref clamping).
 * [MAY]  ref = 0.5 (a tie, 127.5): recorded only. Interpolated ramp over 256 columns
 *        (viewport 256x1, GREATER 0.75 -> ref 191): boundary within +-1 column. */
#include "harness.h"

static const int alphas[] = {0, 1, 126, 127, 128, 129, 254, 255};
#define NA 8

/* Returns a bit mask over alphas[] of the points that passed. */
static int run_points(GLenum func, float ref) {
    hc_reset_state();
    hc_clear(0, 0, 0, 0, 1);
    glEnable(GL_ALPHA_TEST);
    glAlphaFunc(func, ref);
    glBegin(GL_POINTS);
    for (int i = 0; i < NA; i++) {
        glColor4ub(255, 255, 255, (GLubyte)alphas[i]);
        glVertex2f(i + 0.5f, 0.5f);
    }
    glEnd();
    glDisable(GL_ALPHA_TEST);
    glAlphaFunc(GL_ALWAYS, 0);
    unsigned char row[NA * 4];
    glReadPixels(0, 0, NA, 1, GL_RGBA, GL_UNSIGNED_BYTE, row);
    int m = 0;
    for (int i = 0; i < NA; i++)
        if (row[4 * i] == 255) m |= 1 << i;
    return m;
}

/* Expected mask: compare alpha byte against an integer ref. */
static int expect_mask(GLenum func, int ref) {
    int m = 0;
    for (int i = 0; i < NA; i++) {
        int a = alphas[i], p = 0;
        switch (func) {
        case GL_NEVER: p = 0; break;
        case GL_LESS: p = a < ref; break;
        case GL_EQUAL: p = a == ref; break;
        case GL_LEQUAL: p = a <= ref; break;
        case GL_GREATER: p = a > ref; break;
        case GL_NOTEQUAL: p = a != ref; break;
        case GL_GEQUAL: p = a >= ref; break;
        default: p = 1; break;
        }
        if (p) m |= 1 << i;
    }
    return m;
}

static void point_case(const char *name, GLenum func, float ref, int iref) {
    hc_result r;
    hc_res_init(&r, "H22-%s", name);
    int got = run_points(func, ref), exp = expect_mask(func, iref);
    char g[128] = "", e[128] = "";
    for (int i = 0; i < NA; i++) {
        if (got >> i & 1) snprintf(g + strlen(g), sizeof g - strlen(g), "%s%d", g[0] ? "," : "", alphas[i]);
        if (exp >> i & 1) snprintf(e + strlen(e), sizeof e - strlen(e), "%s%d", e[0] ? "," : "", alphas[i]);
    }
    hc_extra(&r, "\"passed_alphas\":[%s],\"expected\":[%s]", g, e);
    hc_must(&r, got == exp, "alpha test result");
    hc_no_error(&r);
    report(&r);
}

static void ramp(void) {
    hc_result r;
    hc_res_init(&r, "H22-ramp-greater-0.75");
    static unsigned char buf[256 * 4], row[256 * 4];
    if (!OSMesaMakeCurrent(hc_ctx, buf, GL_UNSIGNED_BYTE, 256, 1)) hc_die("MakeCurrent 256x1");
    hc_reset_state();
    glViewport(0, 0, 256, 1);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 256, 0, 1, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_ALPHA_TEST);
    glAlphaFunc(GL_GREATER, 0.75f);
    glBegin(GL_QUADS);
    glColor4f(1, 1, 1, 0);
    glVertex2f(0, 0);
    glColor4f(1, 1, 1, 1);
    glVertex2f(256, 0);
    glVertex2f(256, 1);
    glColor4f(1, 1, 1, 0);
    glVertex2f(0, 1);
    glEnd();
    glDisable(GL_ALPHA_TEST);
    glAlphaFunc(GL_ALWAYS, 0);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, 256, 1, GL_RGBA, GL_UNSIGNED_BYTE, row);
    int exp_col = -1, got_col = -1, nonmono = 0;
    for (int x = 0; x < 256; x++) {
        if (exp_col < 0 && floor(255.0 * (x + 0.5) / 256 + 0.5) > 191) exp_col = x;
        int pass = row[4 * x] == 255;
        if (pass && got_col < 0) got_col = x;
        if (!pass && got_col >= 0) nonmono++;
    }
    hc_extra(&r, "\"boundary_col\":%d,\"expected_col\":%d,\"non_monotone\":%d", got_col, exp_col, nonmono);
    hc_must(&r, got_col >= 0 && nonmono == 0, "ramp must pass on a right-hand interval");
    hc_may(&r, abs(got_col - exp_col) <= 1);
    hc_quality(&r, got_col == exp_col);
    hc_no_error(&r);
    report(&r);
    if (!OSMesaMakeCurrent(hc_ctx, hc_fb, GL_UNSIGNED_BYTE, HC_W, HC_H)) hc_die("MakeCurrent back");
    hc_reset_state();
}

int main(void) {
    hc_begin();
    point_case("equal-128", GL_EQUAL, 128 / 255.f, 128);
    point_case("less-128", GL_LESS, 128 / 255.f, 128);
    point_case("gequal-0.502", GL_GEQUAL, 0.502f, 128);
    point_case("always", GL_ALWAYS, 0.3f, 0);
    point_case("never", GL_NEVER, 0.3f, 0);
    point_case("lequal-1.5-clamped", GL_LEQUAL, 1.5f, 255);
    point_case("greater-neg-clamped", GL_GREATER, -0.5f, 0);
    point_case("notequal-1.0", GL_NOTEQUAL, 1.0f, 255);
    point_case("less-0.0", GL_LESS, 0.0f, 0);
    {
        hc_result r;
        hc_res_init(&r, "H22-tie-0.5");
        int got = run_points(GL_GEQUAL, 0.5f);
        /* alphas[3] = 127, alphas[4] = 128 */
        int ref = (got >> 3 & 1) ? 127 : 128;
        hc_extra(&r, "\"effective_ref\":%d", ref);
        hc_may(&r, got == expect_mask(GL_GEQUAL, 127) || got == expect_mask(GL_GEQUAL, 128));
        hc_no_error(&r);
        report(&r);
    }
    ramp();
    return hc_end();
}
