/* H10: w very close to 0 (clip coordinates given directly; identity matrices).
 * Ordinary vertices B = (-0.5,-0.5,0,1), C = (0.6,-0.4,0,1); special vertex V:
 * [MUST] V = (1e-20,1e-20,0,1e-20) covers exactly what V = (1,1,0,1) covers.
 * [MUST] V = (1,1,0,1e-20) (NDC 1e20): coverage equals the homogeneous oracle.
 * [UNSPEC] w = 1e-38 (denormal), +0, -0 as triangles and points: no crash, bounded time, and
 * a valid triangle drawn afterwards renders exactly as before ([MUST]: no poisoned state). */
#include "harness.h"

static unsigned char img[HC_N * 4], cov[HC_N], ref[HC_N * 4];
static signed char cls[HC_N];
static double dist[HC_N];

static void draw(const float v[4], GLenum mode) {
    glColor4ub(255, 255, 255, 255);
    glBegin(mode);
    glVertex4fv(v);
    glVertex4f(-0.5f, -0.5f, 0, 1);
    glVertex4f(0.6f, -0.4f, 0, 1);
    glEnd();
}

static void valid(void) {
    hc_clear(0, 0, 0, 0, 1);
    glBegin(GL_TRIANGLES);
    glColor4ub(255, 0, 0, 255);
    glVertex4f(-0.7f, -0.6f, 0, 1);
    glColor4ub(0, 255, 0, 255);
    glVertex4f(0.8f, -0.3f, 0.2f, 1);
    glColor4ub(0, 0, 255, 255);
    glVertex4f(0.1f, 0.7f, -0.2f, 1);
    glEnd();
}

int main(void) {
    hc_begin();
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    valid();
    hc_read_rgba(ref);
    {
        hc_result r;
        hc_res_init(&r, "H10-w1e-20-corner");
        const float v1[4] = {1, 1, 0, 1}, v2[4] = {1e-20f, 1e-20f, 0, 1e-20f};
        static unsigned char c1[HC_N];
        hc_clear(0, 0, 0, 0, 1);
        draw(v1, GL_TRIANGLES);
        hc_read_rgba(img);
        hc_coverage(img, c1);
        hc_clear(0, 0, 0, 0, 1);
        draw(v2, GL_TRIANGLES);
        hc_read_rgba(img);
        hc_coverage(img, cov);
        int diff = 0, n = 0;
        for (int i = 0; i < HC_N; i++) {
            diff += c1[i] != cov[i];
            n += c1[i];
        }
        hc_extra(&r, "\"fragments_w1\":%d,\"coverage_diff\":%d", n, diff);
        hc_must(&r, n > 100 && diff == 0, "coverage differs from w = 1 version");
        hc_no_error(&r);
        report(&r);
    }
    {
        hc_result r;
        hc_res_init(&r, "H10-ndc-1e20");
        const float v[4] = {1, 1, 0, 1e-20f};
        hc_clear(0, 0, 0, 0, 1);
        draw(v, GL_TRIANGLES);
        hc_read_rgba(img);
        hc_coverage(img, cov);
        double clip[3][4] = {{1, 1, 0, 1e-20f}, {-0.5f, -0.5f, 0, 1}, {0.6f, -0.4f, 0, 1}};
        int vp[4] = {0, 0, HC_W, HC_H};
        hc_tri t;
        hc_tri_clip(&t, clip, vp, 0, 1);
        hc_tri_map(&t, hc_tau(64), cls, dist);
        hc_cmp_coverage(&r, cov, cls, dist);
        hc_must(&r, r.mismatch_definite == 0, "coverage vs homogeneous oracle");
        hc_no_error(&r);
        report(&r);
    }
    static const float sp[6][4] = {{1e-38f, 1e-38f, 0, 1e-38f}, {0.3f, 0.2f, 0, 1e-38f},
                                   {0, 0, 0, 0.0f},            {0, 0, 0, -0.0f},
                                   {0.3f, 0.2f, 0, 0.0f},      {0.3f, 0.2f, 0, -0.0f}};
    for (int k = 0; k < 6; k++)
        for (int m = 0; m < 2; m++) {
            hc_result r;
            hc_res_init(&r, "H10-unspec-%d-%s", k, m ? "points" : "triangle");
            double t0 = hc_now();
            hc_clear(0, 0, 0, 0, 1);
            draw(sp[k], m ? GL_POINTS : GL_TRIANGLES);
            hc_read_rgba(img);
            double dt = hc_now() - t0;
            valid();
            static unsigned char after[HC_N * 4];
            hc_read_rgba(after);
            hc_extra(&r, "\"w\":%g,\"ms\":%.2f,\"fragments\":%d", sp[k][3], dt * 1e3,
                     hc_count_nonzero(img));
            hc_must(&r, memcmp(after, ref, sizeof ref) == 0, "later valid draw differs");
            hc_must(&r, dt < 1.0, "draw took > 1 s");
            hc_quality(&r, dt < 0.1);
            hc_no_error(&r);
            report(&r);
        }
    return hc_end();
}
