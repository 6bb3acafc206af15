/* H02: tie-rule consistency. Two triangles share an edge through pixel centers (horizontal,
 * vertical, 45 degrees, slope 1/2). Each triangle is drawn alone (no blending yet) and the
 * per-pixel counts summed. On-edge centers are found with the exact orient2d.
 * [MUST] every on-edge center counted exactly once, for every vertex rotation and with the
 * shared edge reversed in one triangle; both triangles match the oracle off the band.
 * [QUALITY] the owner side is the same at every position and for every variant. */
#include "harness.h"

static void draw1(const float *t) {
    glColor4ub(255, 255, 255, 255);
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 3; i++) glVertex2f(t[2 * i], t[2 * i + 1]);
    glEnd();
}

int main(void) {
    hc_begin();
    static const char *cname[4] = {"horizontal", "vertical", "diag45", "slope-half"};
    static const float cfg[4][8] = {
        /* P, Q, A (CCW side), B */
        {4.5f, 20.5f, 60.5f, 20.5f, 30.5f, 40.5f, 30.5f, 2.5f},
        {20.5f, 60.5f, 20.5f, 4.5f, 40.5f, 30.5f, 2.5f, 30.5f},
        {4.5f, 4.5f, 60.5f, 60.5f, 10.5f, 50.5f, 50.5f, 10.5f},
        {4.5f, 10.5f, 60.5f, 38.5f, 20.5f, 50.5f, 50.5f, 5.5f},
    };
    static const char *aside[4] = {"above", "right", "above-left", "above-left"};
    static const char *bside[4] = {"below", "left", "below-right", "below-right"};
    static unsigned char img[HC_N * 4], c1[HC_N], c2[HC_N];
    static signed char cls[HC_N];
    static double dist[HC_N];
    for (int c = 0; c < 4; c++) {
        hc_result r;
        hc_res_init(&r, "H02-%s", cname[c]);
        const float *P = cfg[c], *Q = cfg[c] + 2, *A = cfg[c] + 4, *B = cfg[c] + 6;
        hc_must(&r, hc_orient2d(P[0], P[1], Q[0], Q[1], A[0], A[1]) > 0, "setup A side");
        hc_must(&r, hc_orient2d(P[0], P[1], Q[0], Q[1], B[0], B[1]) < 0, "setup B side");
        int owner_global = -1, consistent = 1, on_edge = 0, bad = 0;
        for (int v = 0; v < 12; v++) {
            int rot = v % 3, rev1 = (v / 3) & 1, rev2 = (v / 6) & 1;
            /* t1 = (P,Q,A) CCW; t2 = (Q,P,B) CCW. rev flips the shared edge direction. */
            float t1[6], t2[6], base1[6], base2[6];
            const float *o1[3] = {P, Q, A}, *o2[3] = {Q, P, B};
            if (rev1) { o1[0] = Q; o1[1] = P; }
            if (rev2) { o2[0] = P; o2[1] = Q; }
            for (int i = 0; i < 3; i++) {
                base1[2 * i] = o1[i][0]; base1[2 * i + 1] = o1[i][1];
                base2[2 * i] = o2[i][0]; base2[2 * i + 1] = o2[i][1];
            }
            for (int i = 0; i < 3; i++) {
                int s = (i + rot) % 3;
                t1[2 * i] = base1[2 * s]; t1[2 * i + 1] = base1[2 * s + 1];
                t2[2 * i] = base2[2 * s]; t2[2 * i + 1] = base2[2 * s + 1];
            }
            for (int k = 0; k < 2; k++) {
                const float *t = k ? t2 : t1;
                hc_clear(0, 0, 0, 0, 1);
                draw1(t);
                hc_read_rgba(img);
                hc_coverage(img, k ? c2 : c1);
                hc_tri tr;
                hc_tri_win(&tr, t[0], t[1], t[2], t[3], t[4], t[5]);
                hc_tri_map(&tr, hc_tau(64), cls, dist);
                hc_cmp_coverage(&r, k ? c2 : c1, cls, dist);
            }
            for (int y = 0; y < HC_H; y++)
                for (int x = 0; x < HC_W; x++) {
                    double px = x + 0.5, py = y + 0.5;
                    if (hc_orient2d(P[0], P[1], Q[0], Q[1], px, py) != 0) continue;
                    double tt = (fabs(Q[0] - P[0]) > 0) ? (px - P[0]) / (Q[0] - P[0])
                                                         : (py - P[1]) / (Q[1] - P[1]);
                    if (!(tt > 0 && tt < 1)) continue;
                    if (v == 0) on_edge++;
                    int i = y * HC_W + x;
                    int own = c1[i] + 2 * c2[i];
                    if (own != 1 && own != 2) bad++;
                    else if (owner_global < 0) owner_global = own;
                    else if (own != owner_global) consistent = 0;
                }
        }
        r.count_not_one = bad;
        hc_must(&r, bad == 0, "on-edge center not counted exactly once");
        hc_must(&r, r.mismatch_definite == 0, "mismatch_definite");
        hc_must(&r, on_edge > 0, "no on-edge centers (oracle)");
        hc_quality(&r, consistent);
        hc_extra(&r, "\"on_edge_centers\":%d,\"owner\":\"%s\",\"owner_consistent\":%s", on_edge,
                 owner_global == 1 ? aside[c] : owner_global == 2 ? bside[c] : "none",
                 consistent ? "true" : "false");
        hc_no_error(&r);
        report(&r);
    }
    return hc_end();
}
