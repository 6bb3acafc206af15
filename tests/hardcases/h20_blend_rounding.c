/* H20: blending rounding exactness (8-bit). Destination drawn with blending off, source
 * drawn with glColor4ub (exact k/255 inputs, 2.14.9), 1-px points, readback RGBA8.
 * Expected = round-to-nearest of the exact real result (4.1.8 "as if floating point", 2.14.9
 * "rounding to nearest"), for SRC_ALPHA/ONE_MINUS_SRC_ALPHA computed in integers as
 * x = cs*a + cd*(255-a), t = x + 128, (t + (t >> 8)) >> 8.
 * [MUST] identities a=0 -> c_d, a=255 -> c_s; equal colors are a fixed point; ONE/ONE
 *        saturates; REVERSE_SUBTRACT clamps at 0; MIN/MAX (ignore factors); the ONE/ZERO parts
 *        of glBlendFuncSeparate; all exact.
 * [MAY]  the discriminating table, DST_COLOR/ZERO, CONSTANT_ALPHA, general inputs: +-1 LSB.
 * [QUALITY] exhaustive sweep c_s x a (256x256) for several c_d: 100% exact; the number of
 *        +-1 deviations is reported (dev1), and anything beyond +-1 (dev_gt1) fails the MAY. */
#include "harness.h"

static int blend_ref(int cs, int a, int cd) {
    int x = cs * a + cd * (255 - a), t = x + 128;
    return (t + (t >> 8)) >> 8;
}

/* Round-to-nearest of a real value v in [0, 255] scale, clamped. */
static int rnd255(double v) {
    if (v < 0) v = 0;
    if (v > 255) v = 255;
    return (int)floor(v + 0.5);
}

static void point_ub(int x, int y, int r, int g, int b, int a) {
    glColor4ub((GLubyte)r, (GLubyte)g, (GLubyte)b, (GLubyte)a);
    glBegin(GL_POINTS);
    glVertex2f(x + 0.5f, y + 0.5f);
    glEnd();
}

static void read_px(int x, int y, unsigned char *p) {
    glReadPixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
}

static void set_dst(int x, int y, int r, int g, int b, int a) {
    glDisable(GL_BLEND);
    point_ub(x, y, r, g, b, a);
}

/* Draw dst (blend off), then src with the current blend state on; return the pixel. */
static void blend_px(int x, int y, const int d[4], const int s[4], unsigned char *out) {
    set_dst(x, y, d[0], d[1], d[2], d[3]);
    glEnable(GL_BLEND);
    point_ub(x, y, s[0], s[1], s[2], s[3]);
    glDisable(GL_BLEND);
    read_px(x, y, out);
}

static void reset_blend(void) {
    hc_reset_state();
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glBlendEquation(GL_FUNC_ADD);
    glBlendColor(0, 0, 0, 0);
    glDisable(GL_BLEND);
    hc_clear(0, 0, 0, 0, 1);
}

static void table(void) {
    static const int rows[][4] = {/* cs, a, cd, expected */
                                  {200, 100, 50, 109}, {255, 128, 0, 128}, {77, 200, 77, 77},
                                  {255, 1, 0, 1},      {128, 128, 128, 128}, {254, 127, 3, 128}};
    hc_result r;
    hc_res_init(&r, "H20-table");
    reset_blend();
    int exact = 0, n = (int)(sizeof rows / sizeof rows[0]);
    double maxe = 0;
    char got[256] = "";
    for (int i = 0; i < n; i++) {
        int cs = rows[i][0], a = rows[i][1], cd = rows[i][2], e = rows[i][3];
        hc_must(&r, blend_ref(cs, a, cd) == e, "formula self-check");
        int d[4] = {cd, cd, cd, 255}, s[4] = {cs, cs, cs, a};
        unsigned char p[4];
        blend_px(i, 0, d, s, p);
        double err = fabs((double)p[0] - e);
        if (err > maxe) maxe = err;
        exact += p[0] == e && p[1] == e && p[2] == e;
        size_t l = strlen(got);
        snprintf(got + l, sizeof got - l, "%s%d", i ? "," : "", p[0]);
        if (cs == cd) hc_must(&r, p[0] == e && p[1] == e && p[2] == e, "equal colors not a fixed point");
    }
    r.max_err_lsb = maxe;
    hc_may(&r, maxe <= 1);
    hc_quality(&r, exact == n);
    hc_extra(&r, "\"exact\":%d,\"of\":%d,\"got_R\":[%s]", exact, n, got);
    hc_no_error(&r);
    report(&r);
}

static void identities(void) {
    hc_result r;
    hc_res_init(&r, "H20-identities");
    reset_blend();
    static const int cols[][2] = {{0, 255}, {255, 0}, {1, 254}, {77, 200}, {128, 127}, {200, 50}};
    long bad = 0;
    int k = 0;
    for (int i = 0; i < 6; i++) {
        int cs = cols[i][0], cd = cols[i][1];
        int d[4] = {cd, 255 - cd, cd ^ 0x5A, 255}, s0[4] = {cs, 255 - cs, cs ^ 0x33, 0},
            s1[4] = {cs, 255 - cs, cs ^ 0x33, 255};
        unsigned char p[4];
        blend_px(k % 64, k / 64, d, s0, p);
        k++;
        bad += p[0] != d[0] || p[1] != d[1] || p[2] != d[2];
        blend_px(k % 64, k / 64, d, s1, p);
        k++;
        bad += p[0] != s1[0] || p[1] != s1[1] || p[2] != s1[2] || p[3] != 255;
    }
    hc_extra(&r, "\"wrong\":%ld", bad);
    hc_must(&r, bad == 0, "a=0 must give c_d and a=255 must give c_s exactly");
    hc_no_error(&r);
    report(&r);
}

static void factor_cases(void) {
    unsigned char p[4];
    /* ONE/ONE saturation */
    {
        hc_result r;
        hc_res_init(&r, "H20-one-one-saturate");
        reset_blend();
        glBlendFunc(GL_ONE, GL_ONE);
        int d[4] = {100, 0, 255, 100}, s[4] = {200, 0, 1, 200};
        blend_px(0, 0, d, s, p);
        hc_extra(&r, "\"got\":[%d,%d,%d,%d]", p[0], p[1], p[2], p[3]);
        hc_must(&r, p[0] == 255 && p[1] == 0 && p[2] == 255 && p[3] == 255, "200+100 must saturate to 255");
        hc_no_error(&r);
        report(&r);
    }
    /* DST_COLOR/ZERO: 128*128/255 = 64.25 -> 64 */
    {
        hc_result r;
        hc_res_init(&r, "H20-dst-color-zero");
        reset_blend();
        glBlendFunc(GL_DST_COLOR, GL_ZERO);
        int d[4] = {128, 255, 0, 128}, s[4] = {128, 77, 200, 128};
        blend_px(0, 0, d, s, p);
        hc_extra(&r, "\"got\":[%d,%d,%d,%d],\"expected\":[64,77,0,64]", p[0], p[1], p[2], p[3]);
        /* 255 * 77/255 and 0 are exact whatever the precision (0 and 1 are invariant). */
        hc_must(&r, p[1] == 77 && p[2] == 0, "DST_COLOR with dst 1 / 0 not exact");
        hc_may(&r, abs(p[0] - 64) <= 1 && abs(p[3] - 64) <= 1);
        hc_quality(&r, p[0] == 64 && p[3] == 64);
        hc_no_error(&r);
        report(&r);
    }
    /* REVERSE_SUBTRACT clamps at 0 */
    {
        hc_result r;
        hc_res_init(&r, "H20-reverse-subtract");
        reset_blend();
        glBlendFunc(GL_ONE, GL_ONE);
        glBlendEquation(GL_FUNC_REVERSE_SUBTRACT);
        int d[4] = {100, 200, 0, 255}, s[4] = {200, 50, 10, 255};
        blend_px(0, 0, d, s, p);
        hc_extra(&r, "\"got\":[%d,%d,%d,%d],\"expected\":[0,150,0,0]", p[0], p[1], p[2], p[3]);
        hc_must(&r, p[0] == 0 && p[1] == 150 && p[2] == 0 && p[3] == 0, "dst - src with clamp at 0");
        glBlendEquation(GL_FUNC_SUBTRACT);
        blend_px(1, 0, d, s, p);
        hc_extra(&r, "\"subtract_got\":[%d,%d,%d,%d],\"subtract_expected\":[100,0,10,0]", p[0], p[1], p[2], p[3]);
        hc_must(&r, p[0] == 100 && p[1] == 0 && p[2] == 10 && p[3] == 0, "src - dst with clamp at 0");
        hc_no_error(&r);
        report(&r);
    }
    /* MIN / MAX ignore the factors */
    {
        hc_result r;
        hc_res_init(&r, "H20-min-max");
        reset_blend();
        glBlendFunc(GL_ZERO, GL_ZERO);
        int d[4] = {100, 200, 7, 50}, s[4] = {200, 50, 7, 60};
        glBlendEquation(GL_MIN);
        blend_px(0, 0, d, s, p);
        hc_extra(&r, "\"min\":[%d,%d,%d,%d]", p[0], p[1], p[2], p[3]);
        hc_must(&r, p[0] == 100 && p[1] == 50 && p[2] == 7 && p[3] == 50, "MIN");
        glBlendEquation(GL_MAX);
        blend_px(1, 0, d, s, p);
        hc_extra(&r, "\"max\":[%d,%d,%d,%d]", p[0], p[1], p[2], p[3]);
        hc_must(&r, p[0] == 200 && p[1] == 200 && p[2] == 7 && p[3] == 60, "MAX");
        hc_no_error(&r);
        report(&r);
    }
    /* glBlendColor with CONSTANT_ALPHA: alpha_c = 100/255 -> like row 1 of the table. */
    {
        hc_result r;
        hc_res_init(&r, "H20-constant-alpha");
        reset_blend();
        glBlendColor(0.9f, 0.1f, 0.3f, 100 / 255.0f);
        glBlendFunc(GL_CONSTANT_ALPHA, GL_ONE_MINUS_CONSTANT_ALPHA);
        int d[4] = {50, 255, 0, 50}, s[4] = {200, 0, 255, 200};
        blend_px(0, 0, d, s, p);
        double ac = (double)(100 / 255.0f);
        int e[4];
        for (int c = 0; c < 4; c++) e[c] = rnd255(s[c] * ac + d[c] * (1 - ac));
        hc_extra(&r, "\"got\":[%d,%d,%d,%d],\"expected\":[%d,%d,%d,%d]", p[0], p[1], p[2], p[3], e[0], e[1], e[2], e[3]);
        int ok1 = 1, ex = 1;
        for (int c = 0; c < 4; c++) {
            ok1 &= abs(p[c] - e[c]) <= 1;
            ex &= p[c] == e[c];
        }
        hc_may(&r, ok1);
        hc_quality(&r, ex);
        GLfloat bc[4] = {0};
        glGetFloatv(GL_BLEND_COLOR, bc);
        hc_must(&r, fabs(bc[3] - 100 / 255.0f) < 1e-6 && fabs(bc[0] - 0.9f) < 1e-6, "GL_BLEND_COLOR query");
        hc_no_error(&r);
        report(&r);
    }
    /* glBlendFuncSeparate: RGB with SRC_ALPHA/ONE_MINUS_SRC_ALPHA, alpha with ONE/ZERO; then
     * RGB ONE/ZERO and alpha ZERO/ONE. */
    {
        hc_result r;
        hc_res_init(&r, "H20-func-separate");
        reset_blend();
        glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ZERO);
        int d[4] = {50, 50, 50, 33}, s[4] = {200, 200, 200, 100};
        blend_px(0, 0, d, s, p);
        hc_extra(&r, "\"a\":[%d,%d,%d,%d]", p[0], p[1], p[2], p[3]);
        hc_must(&r, p[3] == 100, "alpha ONE/ZERO must give the source alpha");
        hc_may(&r, abs(p[0] - 109) <= 1);
        glBlendFuncSeparate(GL_ONE, GL_ZERO, GL_ZERO, GL_ONE);
        blend_px(1, 0, d, s, p);
        hc_extra(&r, "\"b\":[%d,%d,%d,%d]", p[0], p[1], p[2], p[3]);
        hc_must(&r, p[0] == 200 && p[1] == 200 && p[2] == 200 && p[3] == 33,
                "RGB ONE/ZERO + alpha ZERO/ONE");
        GLint v[4];
        glGetIntegerv(GL_BLEND_SRC_RGB, &v[0]);
        glGetIntegerv(GL_BLEND_DST_RGB, &v[1]);
        glGetIntegerv(GL_BLEND_SRC_ALPHA, &v[2]);
        glGetIntegerv(GL_BLEND_DST_ALPHA, &v[3]);
        hc_must(&r, v[0] == GL_ONE && v[1] == GL_ZERO && v[2] == GL_ZERO && v[3] == GL_ONE,
                "GL_BLEND_{SRC,DST}_{RGB,ALPHA} queries");
        hc_no_error(&r);
        report(&r);
    }
}

/* Exhaustive: for each c_d, a 256x256 (cs, a) grid as 16 tiles of 64x64 points. Channels:
 * R = cs over cd, G = 255-cs over 255-cd, B = cs^0xA5 over cd^0x3C, A = a over cd. */
static void sweep(void) {
    static const int cds[] = {0, 1, 3, 50, 77, 128, 200, 254, 255};
    const int ncd = (int)(sizeof cds / sizeof cds[0]);
    static unsigned char img[HC_N * 4];
    hc_result r;
    hc_res_init(&r, "H20-exhaustive-sweep");
    reset_blend();
    long total = 0, exact = 0, dev1 = 0, devgt1 = 0, eq_bad = 0, ident_bad = 0;
    char eqs[160] = "";
    for (int ic = 0; ic < ncd; ic++) {
        int cd = cds[ic];
        for (int tile = 0; tile < 16; tile++) {
            glDisable(GL_BLEND);
            glClearColor(cd / 255.0f, (255 - cd) / 255.0f, (cd ^ 0x3C) / 255.0f, cd / 255.0f);
            glClear(GL_COLOR_BUFFER_BIT);
            glEnable(GL_BLEND);
            glBegin(GL_POINTS);
            for (int i = 0; i < HC_N; i++) {
                int idx = tile * HC_N + i, cs = idx & 255, a = idx >> 8;
                glColor4ub((GLubyte)cs, (GLubyte)(255 - cs), (GLubyte)(cs ^ 0xA5), (GLubyte)a);
                glVertex2f((float)(i % 64) + 0.5f, (float)(i / 64) + 0.5f);
            }
            glEnd();
            glDisable(GL_BLEND);
            hc_read_rgba(img);
            for (int i = 0; i < HC_N; i++) {
                int idx = tile * HC_N + i, cs = idx & 255, a = idx >> 8;
                int s[4] = {cs, 255 - cs, cs ^ 0xA5, a};
                int d[4] = {cd, 255 - cd, cd ^ 0x3C, cd};
                for (int c = 0; c < 4; c++) {
                    int e = blend_ref(s[c], a, d[c]);
                    int g = img[4 * i + c];
                    int df = abs(g - e);
                    total++;
                    if (df == 0) exact++;
                    else if (df == 1) dev1++;
                    else devgt1++;
                    if (s[c] == d[c] && g != s[c]) {
                        if (eq_bad < 4) {
                            size_t l = strlen(eqs);
                            snprintf(eqs + l, sizeof eqs - l, "%s[%d,%d,%d]", l ? "," : "", s[c], a, g);
                        }
                        eq_bad++;
                    }
                    if ((a == 0 && g != d[c]) || (a == 255 && g != s[c])) ident_bad++;
                }
            }
        }
    }
    hc_extra(&r, "\"values\":%ld,\"exact\":%ld,\"exact_pct\":%.4f,\"dev1\":%ld,\"dev_gt1\":%ld,"
                 "\"equal_color_wrong\":%ld,\"identity_wrong\":%ld",
             total, exact, 100.0 * exact / total, dev1, devgt1, eq_bad, ident_bad);
    if (eq_bad) hc_extra(&r, "\"equal_color_c_a_got\":[%s]", eqs);
    hc_must(&r, eq_bad == 0, "equal colors must be a fixed point");
    hc_must(&r, ident_bad == 0, "a=0 / a=255 identities");
    hc_may(&r, devgt1 == 0);
    hc_quality(&r, dev1 == 0 && devgt1 == 0);
    hc_no_error(&r);
    report(&r);
}

int main(void) {
    hc_begin();
    table();
    identities();
    factor_cases();
    sweep();
    return hc_end();
}
