/* H01: watertightness of shared edges (fan, strip, grid mesh; snapped and quantized grids),
 * in both windings and mirrored in x, in y and rotated 90 degrees. 3.5.1: a fragment whose
 * center lies on a shared edge is produced by exactly one of the two polygons.
 * Hit counts come from drawing each triangle alone (no blending/stencil yet; see harness.h).
 * [MUST] count_not_one == 0 and mismatch_definite == 0 against the union (outer boundary);
 * the whole mesh drawn as one primitive (fan/strip/triangles) must also match the union. */
#include "harness.h"

#define MAXV 400
#define MAXT 600

typedef struct {
    int nv, nt, nb;
    double v[MAXV][2];
    int t[MAXT][3];
    int b[MAXV];
    int kind; /* 0 fan, 1 strip, 2 triangles */
} mesh;

static void make_fan(mesh *m) {
    memset(m, 0, sizeof *m);
    m->kind = 0;
    m->v[0][0] = 32.3;
    m->v[0][1] = 31.7;
    for (int k = 0; k < 17; k++) {
        double a = 2 * M_PI * k / 17 + 0.1;
        m->v[1 + k][0] = 32.3 + 29.9 * cos(a);
        m->v[1 + k][1] = 31.7 + 29.9 * sin(a);
        m->b[k] = 1 + k;
    }
    m->nv = 18;
    m->nb = 17;
    for (int k = 0; k < 17; k++) {
        m->t[k][0] = 0;
        m->t[k][1] = 1 + k;
        m->t[k][2] = 1 + (k + 1) % 17;
    }
    m->nt = 17;
}

static void make_strip(mesh *m) {
    memset(m, 0, sizeof *m);
    m->kind = 1;
    for (int k = 0; k < 16; k++) {
        m->v[k][0] = 2.1 + 3.7 * k;
        m->v[k][1] = (k % 2) ? 58.9 : 5.3;
    }
    m->nv = 16;
    for (int k = 0; k < 14; k++) {
        m->t[k][0] = k;
        m->t[k][1] = k + 1;
        m->t[k][2] = k + 2;
    }
    m->nt = 14;
    int nb = 0;
    for (int k = 0; k < 16; k += 2) m->b[nb++] = k;
    for (int k = 15; k >= 1; k -= 2) m->b[nb++] = k;
    m->nb = nb;
}

static void make_grid(mesh *m, int variant) {
    memset(m, 0, sizeof *m);
    m->kind = 2;
    hc_rng_state = 0xC0FFEEu;
    double step = (62.9 - 1.3) / 16;
    for (int j = 0; j <= 16; j++)
        for (int i = 0; i <= 16; i++) {
            double x = 1.3 + step * i + (hc_rand01() - 0.5) * 0.9;
            double y = 1.3 + step * j + (hc_rand01() - 0.5) * 0.9;
            if (variant == 1) {
                x = floor(x) + 0.5;
                y = floor(y) + 0.5;
            } else if (variant == 2) {
                x = floor(x * 256 + 0.5) / 256;
                y = floor(y * 256 + 0.5) / 256;
            }
            m->v[j * 17 + i][0] = x;
            m->v[j * 17 + i][1] = y;
        }
    m->nv = 17 * 17;
    int nt = 0;
    for (int j = 0; j < 16; j++)
        for (int i = 0; i < 16; i++) {
            int a = j * 17 + i, b = a + 1, c = a + 17, d = c + 1;
            if ((i + j) % 2 == 0) {
                int t1[3] = {a, b, d}, t2[3] = {a, d, c};
                memcpy(m->t[nt++], t1, sizeof t1);
                memcpy(m->t[nt++], t2, sizeof t2);
            } else {
                int t1[3] = {a, b, c}, t2[3] = {b, d, c};
                memcpy(m->t[nt++], t1, sizeof t1);
                memcpy(m->t[nt++], t2, sizeof t2);
            }
        }
    m->nt = nt;
    int nb = 0;
    for (int i = 0; i <= 16; i++) m->b[nb++] = i;
    for (int j = 1; j <= 16; j++) m->b[nb++] = j * 17 + 16;
    for (int i = 15; i >= 0; i--) m->b[nb++] = 16 * 17 + i;
    for (int j = 15; j >= 1; j--) m->b[nb++] = j * 17;
    m->nb = nb;
}

/* xf: 0 identity, 1 mirror x, 2 mirror y, 3 rotate 90 about the window center. */
static void xform(double x, double y, int xf, float *ox, float *oy) {
    double rx = x, ry = y;
    if (xf == 1) rx = 64 - x;
    if (xf == 2) ry = 64 - y;
    if (xf == 3) {
        rx = 64 - y;
        ry = x;
    }
    *ox = (float)rx;
    *oy = (float)ry;
}

static float fv[MAXV][2];
static float tris[MAXT * 6];

static void draw_whole(const mesh *m, int rev) {
    glColor4ub(255, 255, 255, 255);
    if (m->kind == 0) {
        glBegin(GL_TRIANGLE_FAN);
        glVertex2f(fv[0][0], fv[0][1]);
        for (int k = 0; k <= 17; k++) {
            int idx = rev ? 1 + (17 - k) % 17 : 1 + k % 17;
            glVertex2f(fv[idx][0], fv[idx][1]);
        }
        glEnd();
    } else if (m->kind == 1) {
        glBegin(GL_TRIANGLE_STRIP);
        for (int k = 0; k < 16; k++) {
            int idx = rev ? 15 - k : k;
            glVertex2f(fv[idx][0], fv[idx][1]);
        }
        glEnd();
    } else {
        glBegin(GL_TRIANGLES);
        for (int t = 0; t < m->nt; t++)
            for (int c = 0; c < 3; c++) {
                int idx = m->t[t][rev ? 2 - c : c];
                glVertex2f(fv[idx][0], fv[idx][1]);
            }
        glEnd();
    }
}

int main(void) {
    hc_begin();
    static const char *mname[5] = {"fan17", "strip", "grid", "grid-centers", "grid-q256"};
    static const char *xname[4] = {"id", "mirx", "miry", "rot90"};
    static mesh m;
    static unsigned short cnt[HC_N];
    static signed char ucls[HC_N];
    static double udist[HC_N];
    static unsigned char img[HC_N * 4], cov[HC_N], cnt_cov[HC_N];
    for (int mi = 0; mi < 5; mi++) {
        for (int xf = 0; xf < 4; xf++) {
            for (int rev = 0; rev < 2; rev++) {
                if (mi == 0) make_fan(&m);
                else if (mi == 1) make_strip(&m);
                else make_grid(&m, mi - 2);
                hc_result r;
                hc_res_init(&r, "H01-%s-%s-%s", mname[mi], xname[xf], rev ? "cw" : "ccw");
                double maxc = 0;
                for (int i = 0; i < m.nv; i++) {
                    xform(m.v[i][0], m.v[i][1], xf, &fv[i][0], &fv[i][1]);
                    maxc = fmax(maxc, fmax(fabs(fv[i][0]), fabs(fv[i][1])));
                }
                for (int t = 0; t < m.nt; t++)
                    for (int c = 0; c < 3; c++) {
                        int idx = m.t[t][rev ? 2 - c : c];
                        tris[6 * t + 2 * c] = fv[idx][0];
                        tris[6 * t + 2 * c + 1] = fv[idx][1];
                    }
                double bxy[2 * MAXV];
                for (int i = 0; i < m.nb; i++) {
                    bxy[2 * i] = fv[m.b[i]][0];
                    bxy[2 * i + 1] = fv[m.b[i]][1];
                }
                double tau = hc_tau(maxc);
                hc_poly_map(bxy, m.nb, tau, ucls, udist);
                hc_count_trilist(tris, m.nt, cnt);
                hc_cmp_counts(&r, cnt, ucls);
                for (int i = 0; i < HC_N; i++) cnt_cov[i] = cnt[i] > 0;
                hc_cmp_coverage(&r, cnt_cov, ucls, udist);
                hc_must(&r, r.count_not_one == 0, "count_not_one");
                hc_must(&r, r.mismatch_definite == 0, "mismatch_definite (per-triangle union)");
                /* Whole mesh as one primitive. */
                hc_clear(0, 0, 0, 0, 1);
                draw_whole(&m, rev);
                hc_read_rgba(img);
                hc_coverage(img, cov);
                hc_result w;
                hc_res_init(&w, "tmp");
                hc_cmp_coverage(&w, cov, ucls, udist);
                long diff_union = 0;
                for (int i = 0; i < HC_N; i++) diff_union += cov[i] != cnt_cov[i];
                hc_extra(&r, "\"whole_mismatch_definite\":%ld,\"whole_vs_pertri_diff\":%ld",
                         w.mismatch_definite, diff_union);
                hc_must(&r, w.mismatch_definite == 0, "whole-mesh mismatch_definite");
                hc_quality(&r, diff_union == 0);
                hc_no_error(&r);
                report(&r);
            }
        }
    }
    return hc_end();
}
