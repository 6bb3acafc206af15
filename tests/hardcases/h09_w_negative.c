/* H09: vertices behind the eye (w < 0), all-negative w, w = 0 (same frustum as H08).
 * (a) eye A=(-1,0,-2), B=(1,0,-2), C=(0,-1,+1): [MUST] mismatch_definite == 0 against the
 *     homogeneous oracle (only the w > 0 part, 2.12), nothing from the w < 0 image.
 * (b) line (0.5,0,-2)-(0.5,0,+3): [MUST] fragments only near the visible segment, window
 *     x in [40, 48], y = 32 (rows 31..32 allowed), and at least 6 of them.
 * (c) clip coordinates of a visible triangle, all four components negated: [MUST] nothing.
 * (d) clip vertex (0.3,0.2,0,0) with two ordinary ones: [MUST] no crash, oracle coverage.
 * (e) the triangle of (a) in the plane y = 0 through the eye (edge-on): [MUST] nothing. */
#include "harness.h"

static unsigned char img[HC_N * 4], cov[HC_N];
static signed char cls[HC_N];
static double dist[HC_N];

static void tri_case(const char *name, const double v[3][4], int use_frustum, int expect_none) {
    hc_result r;
    hc_res_init(&r, "%s", name);
    float P[16];
    hc_frustum_f32(-1, 1, -1, 1, 1, 100, P);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (use_frustum) glFrustum(-1, 1, -1, 1, 1, 100);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    hc_clear(0, 0, 0, 0, 1);
    glColor4ub(255, 255, 255, 255);
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 3; i++) glVertex4f((float)v[i][0], (float)v[i][1], (float)v[i][2], (float)v[i][3]);
    glEnd();
    hc_read_rgba(img);
    hc_coverage(img, cov);
    double clip[3][4];
    for (int i = 0; i < 3; i++) {
        if (use_frustum) hc_xform(P, (float)v[i][0], (float)v[i][1], (float)v[i][2], (float)v[i][3], clip[i]);
        else for (int c = 0; c < 4; c++) clip[i][c] = (float)v[i][c];
    }
    int vp[4] = {0, 0, HC_W, HC_H};
    hc_tri t;
    hc_tri_clip(&t, clip, vp, 0, 1);
    hc_tri_map(&t, hc_tau(64), cls, dist);
    hc_cmp_coverage(&r, cov, cls, dist);
    int n = 0;
    for (int i = 0; i < HC_N; i++) n += cov[i];
    hc_extra(&r, "\"fragments\":%d", n);
    hc_must(&r, r.mismatch_definite == 0, "coverage vs w>0 oracle");
    if (expect_none) hc_must(&r, n == 0, "fragments drawn");
    hc_no_error(&r);
    report(&r);
}

int main(void) {
    hc_begin();
    const double a[3][4] = {{-1, 0, -2, 1}, {1, 0, -2, 1}, {0, -1, 1, 1}};
    tri_case("H09-a-mixed-w", a, 1, 0);
    /* (c): clip coords of a visible triangle, negated */
    const double c[3][4] = {{0.5, 0.5, 0.5, -1}, {-0.6, 0.4, 0.2, -1}, {0.1, -0.7, -0.3, -1}};
    tri_case("H09-c-all-negative-w", c, 0, 1);
    const double d[3][4] = {{0.3, 0.2, 0, 0}, {-0.5, -0.5, 0, 1}, {0.5, -0.8, 0, 1}};
    tri_case("H09-d-w-zero", d, 0, 0);
    const double e[3][4] = {{-1, 0, -2, 1}, {1, 0, -2, 1}, {0, 0, 1, 1}};
    tri_case("H09-e-edge-on-through-eye", e, 1, 1);
    /* (b) line */
    {
        hc_result r;
        hc_res_init(&r, "H09-b-line-behind-eye");
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glFrustum(-1, 1, -1, 1, 1, 100);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        hc_clear(0, 0, 0, 0, 1);
        glBegin(GL_LINES);
        glVertex3f(0.5f, 0, -2);
        glVertex3f(0.5f, 0, 3);
        glEnd();
        hc_read_rgba(img);
        hc_coverage(img, cov);
        int n = 0, outside = 0;
        for (int i = 0; i < HC_N; i++) {
            if (!cov[i]) continue;
            n++;
            int x = i % HC_W, y = i / HC_W;
            if (x < 39 || x > 48 || y < 31 || y > 32) outside++;
        }
        hc_extra(&r, "\"fragments\":%d,\"outside\":%d", n, outside);
        hc_must(&r, outside == 0, "fragments away from the visible segment");
        hc_must(&r, n >= 6, "visible segment missing");
        hc_no_error(&r);
        report(&r);
    }
    return hc_end();
}
