/* H15: z-fighting vs glPolygonOffset (3.5.5), 24-bit depth.
 * o = m * factor + r * units, m = max slope of z_w (or the gradient length), r = the
 * smallest resolvable window-z difference (at least one D24 step), result clamped to [0, 1].
 * Slanted plane in pixel ortho: z = 0.3 - 0.5 x/64 + 0.2 y/64 (object), z_w = (1 - z)/2.
 * [MUST] (a) same quad twice with GL_LESS: the second fails everywhere. (b) with GL_LEQUAL
 *        and GL_EQUAL the second passes everywhere. (c) second with offset (0, -1) and
 *        GL_LESS passes everywhere. (d) steep plane z_w 0.05 .. 0.95 across x, second with
 *        offset (-1, -1): passes everywhere and D24 drops by >= m (2^24 - 1) - 2 where
 *        m = 0.9 / 64. (e) the H14 frustum planes z_e = -100 and -101 (same D24): without
 *        offset A loses (recorded), with offset (0, -1) A wins everywhere. Clamping to [0, 1]
 *        after the offset is added. State queries.
 * [QUALITY] (f) 2-triangle vs 4-triangle tessellation of one rectangle, offset (-1, -1):
 *        >= 99.9% resolve.
 * [MUST] (g) r is resolvable (3.5.5: "the smallest value that is guaranteed to produce a
 *        resolvable difference in window coordinate depth values"): next to the near plane of
 *        a perspective projection with the far plane at infinity, the smallest separation of two
 *        quads that the depth test resolves (found by bisection) is at most the depth offset
 *        units = 1 gives, and that offset is at most twice it. */
#include "harness.h"

static unsigned char img[HC_N * 4];

static void slanted_quad(void) {
    glBegin(GL_QUADS);
    glVertex3f(0, 0, 0.3f);
    glVertex3f(64, 0, -0.2f);
    glVertex3f(64, 64, 0.0f);
    glVertex3f(0, 64, 0.5f);
    glEnd();
}

/* A quad filling the window at eye distance d (x, y = +-d at z = -d). */
static void dist_quad(double d) {
    glBegin(GL_QUADS);
    glVertex3d(-d, -d, -d);
    glVertex3d(d, -d, -d);
    glVertex3d(d, d, -d);
    glVertex3d(-d, d, -d);
    glEnd();
}

/* Pixels whose color is exactly (0, 255, 0) = second quad won. */
static int count_green(void) {
    hc_read_rgba(img);
    int n = 0;
    for (int i = 0; i < HC_N; i++) n += img[4 * i] == 0 && img[4 * i + 1] == 255 && img[4 * i + 2] == 0;
    return n;
}

static int twice(GLenum func, int use_offset, float factor, float units, void (*draw)(void),
                 void (*draw2)(void)) {
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    hc_clear(0, 0, 0, 0, 1);
    glColor3ub(255, 0, 0);
    draw();
    glDepthFunc(func);
    if (use_offset) {
        glEnable(GL_POLYGON_OFFSET_FILL);
        glPolygonOffset(factor, units);
    }
    glColor3ub(0, 255, 0);
    draw2();
    glDisable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(0, 0);
    glDepthFunc(GL_LESS);
    int n = count_green();
    glDisable(GL_DEPTH_TEST);
    return n;
}

static void steep_quad(void) {
    /* z_w = 0.05 at x = 0, 0.95 at x = 64: z = 1 - 2 z_w = 0.9 .. -0.9 */
    glBegin(GL_QUADS);
    glVertex3f(0, 0, 0.9f);
    glVertex3f(64, 0, -0.9f);
    glVertex3f(64, 64, -0.9f);
    glVertex3f(0, 64, 0.9f);
    glEnd();
}

static void tess2(void) {
    glBegin(GL_TRIANGLES);
    glVertex3f(0, 0, 0.3f), glVertex3f(64, 0, -0.2f), glVertex3f(64, 64, 0.0f);
    glVertex3f(0, 0, 0.3f), glVertex3f(64, 64, 0.0f), glVertex3f(0, 64, 0.5f);
    glEnd();
}

static void tess4(void) {
    /* around the exact midpoint (32, 32), z = 0.3 - 0.25 + 0.1 = 0.15 */
    float c[3] = {32, 32, 0.15f};
    float v[5][3] = {{0, 0, 0.3f}, {64, 0, -0.2f}, {64, 64, 0.0f}, {0, 64, 0.5f}, {0, 0, 0.3f}};
    glBegin(GL_TRIANGLES);
    for (int k = 0; k < 4; k++) {
        glVertex3fv(c);
        glVertex3fv(v[k]);
        glVertex3fv(v[k + 1]);
    }
    glEnd();
}

/* Screen-filling plane at eye depth ze in the H14 frustum. */
static double g_ze;
static void frustum_plane(void) {
    double s = 2 * -g_ze;
    glBegin(GL_QUADS);
    glVertex3d(-s, -s, g_ze);
    glVertex3d(s, -s, g_ze);
    glVertex3d(s, s, g_ze);
    glVertex3d(-s, s, g_ze);
    glEnd();
}
static double g_ze2;
static void frustum_plane2(void) {
    double keep = g_ze;
    g_ze = g_ze2;
    frustum_plane();
    g_ze = keep;
}

int main(void) {
    hc_begin();
    {
        hc_result r;
        hc_res_init(&r, "H15-a-same-quad-less");
        int n = twice(GL_LESS, 0, 0, 0, slanted_quad, slanted_quad);
        hc_extra(&r, "\"second_wins\":%d", n);
        hc_must(&r, n == 0, "identical quad passed GL_LESS");
        hc_no_error(&r);
        report(&r);
    }
    {
        hc_result r;
        hc_res_init(&r, "H15-b-same-quad-lequal-equal");
        int n1 = twice(GL_LEQUAL, 0, 0, 0, slanted_quad, slanted_quad);
        int n2 = twice(GL_EQUAL, 0, 0, 0, slanted_quad, slanted_quad);
        hc_extra(&r, "\"lequal_wins\":%d,\"equal_wins\":%d,\"of\":%d", n1, n2, HC_N);
        hc_must(&r, n1 == HC_N && n2 == HC_N, "identical quad did not pass LEQUAL/EQUAL everywhere");
        hc_no_error(&r);
        report(&r);
    }
    {
        hc_result r;
        hc_res_init(&r, "H15-c-offset-units");
        int n = twice(GL_LESS, 1, 0, -1, slanted_quad, slanted_quad);
        hc_extra(&r, "\"second_wins\":%d,\"of\":%d", n, HC_N);
        hc_must(&r, n == HC_N, "offset (0,-1) quad did not win everywhere");
        hc_no_error(&r);
        report(&r);
    }
    {
        hc_result r;
        hc_res_init(&r, "H15-d-steep-plane");
        int n = twice(GL_LESS, 1, -1, -1, steep_quad, steep_quad);
        /* depth drop */
        static unsigned int d0[HC_N], d1[HC_N];
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_ALWAYS);
        hc_clear(0, 0, 0, 0, 1);
        steep_quad();
        hc_read_d24(d0);
        glEnable(GL_POLYGON_OFFSET_FILL);
        glPolygonOffset(-1, -1);
        hc_clear(0, 0, 0, 0, 1);
        steep_quad();
        hc_read_d24(d1);
        glDisable(GL_POLYGON_OFFSET_FILL);
        glPolygonOffset(0, 0);
        glDepthFunc(GL_LESS);
        glDisable(GL_DEPTH_TEST);
        double m = 0.9 / 64 * 16777215.0;
        long mind = 1L << 30, maxd = 0;
        for (int i = 0; i < HC_N; i++) {
            long dd = (long)d0[i] - (long)d1[i];
            if (dd < mind) mind = dd;
            if (dd > maxd) maxd = dd;
        }
        hc_extra(&r, "\"second_wins\":%d,\"of\":%d,\"min_drop\":%ld,\"max_drop\":%ld,"
                 "\"m_lsb\":%.1f", n, HC_N, mind, maxd, m);
        hc_must(&r, n == HC_N, "offset (-1,-1) steep quad did not win everywhere");
        hc_must(&r, mind >= m - 2, "offset smaller than the slope m");
        hc_no_error(&r);
        report(&r);
    }
    {
        hc_result r;
        hc_res_init(&r, "H15-e-frustum-100-101");
        float pm[16];
        double n = 1e-4, f = 1e6;
        hc_frustum_f32(-n, n, -n, n, n, f, pm);
        glMatrixMode(GL_PROJECTION);
        glLoadMatrixf(pm);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        /* B (far, -101) first, then A (near, -100) */
        g_ze = -101;
        g_ze2 = -100;
        int without = twice(GL_LESS, 0, 0, 0, frustum_plane, frustum_plane2);
        int with = twice(GL_LESS, 1, 0, -1, frustum_plane, frustum_plane2);
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_ALWAYS);
        hc_clear(0, 0, 0, 0, 1);
        frustum_plane();
        unsigned int db = hc_read_d24_at(32, 32);
        hc_clear(0, 0, 0, 0, 1);
        frustum_plane2();
        unsigned int da = hc_read_d24_at(32, 32);
        glEnable(GL_POLYGON_OFFSET_FILL);
        glPolygonOffset(0, -1);
        hc_clear(0, 0, 0, 0, 1);
        frustum_plane2();
        unsigned int dao = hc_read_d24_at(32, 32);
        glDisable(GL_POLYGON_OFFSET_FILL);
        glPolygonOffset(0, 0);
        glDepthFunc(GL_LESS);
        glDisable(GL_DEPTH_TEST);
        hc_reset_state();
        hc_extra(&r, "\"without_offset_A_wins\":%d,\"with_offset_A_wins\":%d,\"of\":%d,"
                 "\"d24_B\":%u,\"d24_A\":%u,\"d24_A_offset\":%u", without, with, HC_N, db, da, dao);
        hc_must(&r, with == HC_N, "offset (0,-1) did not make A win everywhere");
        hc_no_error(&r);
        report(&r);
    }
    {
        hc_result r;
        hc_res_init(&r, "H15-f-tessellation");
        int n = twice(GL_LESS, 1, -1, -1, tess2, tess4);
        int n2 = twice(GL_LESS, 1, -1, -1, tess4, tess2);
        hc_extra(&r, "\"4_over_2\":%d,\"2_over_4\":%d,\"of\":%d", n, n2, HC_N);
        hc_quality(&r, n >= 0.999 * HC_N && n2 >= 0.999 * HC_N);
        hc_no_error(&r);
        report(&r);
    }
    {
        hc_result r;
        hc_res_init(&r, "H15-clamp-and-state");
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_ALWAYS);
        glEnable(GL_POLYGON_OFFSET_FILL);
        /* near the near plane (z = 0.999 -> z_w = 0.0005), pulled far below 0 */
        glPolygonOffset(0, -1e8f);
        hc_clear(0, 0, 0, 0, 0.5);
        glBegin(GL_QUADS);
        glVertex3f(0, 0, 0.999f), glVertex3f(64, 0, 0.999f), glVertex3f(64, 64, 0.999f),
            glVertex3f(0, 64, 0.999f);
        glEnd();
        unsigned int dlo = hc_read_d24_at(20, 20);
        /* near the far plane, pushed far above 1; also a steep factor */
        glPolygonOffset(1e6f, 1e8f);
        hc_clear(0, 0, 0, 0, 0.5);
        steep_quad();
        unsigned int dhi = hc_read_d24_at(20, 20), dhi2 = hc_read_d24_at(60, 60);
        GLfloat fv = 0, uv = 0;
        glPolygonOffset(1.5f, -2.25f);
        glGetFloatv(GL_POLYGON_OFFSET_FACTOR, &fv);
        glGetFloatv(GL_POLYGON_OFFSET_UNITS, &uv);
        int en = glIsEnabled(GL_POLYGON_OFFSET_FILL), enl = glIsEnabled(GL_POLYGON_OFFSET_LINE),
            enp = glIsEnabled(GL_POLYGON_OFFSET_POINT);
        glDisable(GL_POLYGON_OFFSET_FILL);
        glPolygonOffset(0, 0);
        glDepthFunc(GL_LESS);
        glDisable(GL_DEPTH_TEST);
        hc_extra(&r, "\"d24_clamped_low\":%u,\"d24_clamped_high\":[%u,%u],\"factor\":%g,"
                 "\"units\":%g,\"enabled\":[%d,%d,%d]", dlo, dhi, dhi2, fv, uv, en, enl, enp);
        hc_must(&r, dlo == 0, "offset result not clamped to 0");
        hc_must(&r, dhi == 16777215 && dhi2 == 16777215, "offset result not clamped to 1");
        hc_must(&r, fv == 1.5f && uv == -2.25f, "GL_POLYGON_OFFSET_FACTOR/UNITS");
        hc_must(&r, en == 1 && enl == 0 && enp == 0, "offset enables");
        hc_no_error(&r);
        report(&r);
    }
    {
        hc_result r;
        hc_res_init(&r, "H15-g-units-resolvable");
        /* Near 1, far at infinity: z_w(d) = 1 - 1/d at eye distance d. */
        static const float inf[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, -1, -1, 0, 0, -2, 0};
        glMatrixMode(GL_PROJECTION);
        glLoadMatrixf(inf);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glViewport(0, 0, HC_W, HC_H);
        glEnable(GL_DEPTH_TEST);
        /* d0: the nearest distance at which the quad's depth exceeds 0. */
        double lo = 1, hi = 2;
        for (int i = 0; i < 60; i++) {
            double mid = 0.5 * (lo + hi);
            hc_clear(0, 0, 0, 0, 0);
            glDepthFunc(GL_GREATER);
            glColor3f(0, 1, 0);
            dist_quad(mid);
            if (count_green() == HC_N)
                hi = mid;
            else
                lo = mid;
        }
        const double d0 = hi;
        lo = d0, hi = 2 * d0;
        for (int i = 0; i < 60; i++) {
            double mid = 0.5 * (lo + hi);
            hc_clear(0, 0, 0, 0, 0);
            glDepthFunc(GL_ALWAYS);
            glColor3f(0, 0, 0);
            dist_quad(d0);
            glDepthFunc(GL_GREATER);
            glColor3f(0, 1, 0);
            dist_quad(mid);
            if (count_green() == HC_N)
                hi = mid;
            else
                lo = mid;
        }
        double ideal = (1 - 1 / hi) - (1 - 1 / d0);
        glDepthFunc(GL_ALWAYS);
        hc_clear(0, 0, 0, 0, 1);
        dist_quad(d0);
        unsigned int base = hc_read_d24_at(32, 32);
        glEnable(GL_POLYGON_OFFSET_FILL);
        glPolygonOffset(0, 1);
        hc_clear(0, 0, 0, 0, 1);
        dist_quad(d0);
        unsigned int off = hc_read_d24_at(32, 32);
        glDisable(GL_POLYGON_OFFSET_FILL);
        glPolygonOffset(0, 0);
        glDepthFunc(GL_LESS);
        glDisable(GL_DEPTH_TEST);
        hc_reset_state();
        double actual = ((double)off - (double)base) / 16777215.0;
        hc_extra(&r, "\"z_w\":%.6e,\"ideal_mrd\":%.6e,\"actual_mrd\":%.6e,\"d24\":[%u,%u]", 1 - 1 / d0, ideal, actual,
                 base, off);
        hc_must(&r, actual >= 0.99 * ideal, "offset units = 1 is below the resolvable difference");
        hc_must(&r, actual <= 2.0 * ideal, "offset units = 1 is above twice the resolvable difference");
        hc_no_error(&r);
        report(&r);
    }
    return hc_end();
}
