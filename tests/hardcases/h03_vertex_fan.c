/* H03: fans of n = 3, 4, 5, 8, 64 triangles around the pixel center (32.5, 32.5), rim radius
 * 20, both windings. Each triangle drawn alone (no blending yet), counts summed.
 * [MUST] shared interior edges counted exactly once (3.5.1) everywhere except the center
 * pixel; no definite mismatch. [QUALITY] the center pixel (32, 32) has count exactly 1. */
#include "harness.h"

int main(void) {
    hc_begin();
    static const int ns[5] = {3, 4, 5, 8, 64};
    static float tris[64 * 6];
    static unsigned short cnt[HC_N];
    static signed char ucls[HC_N];
    static double udist[HC_N];
    static unsigned char cov[HC_N];
    for (int ni = 0; ni < 5; ni++)
        for (int rev = 0; rev < 2; rev++) {
            int n = ns[ni];
            hc_result r;
            hc_res_init(&r, "H03-fan%d-%s", n, rev ? "cw" : "ccw");
            float rim[64][2];
            double bxy[128];
            for (int k = 0; k < n; k++) {
                double a = 2 * M_PI * k / n;
                rim[k][0] = (float)(32.5 + 20 * cos(a));
                rim[k][1] = (float)(32.5 + 20 * sin(a));
                bxy[2 * k] = rim[k][0];
                bxy[2 * k + 1] = rim[k][1];
            }
            for (int k = 0; k < n; k++) {
                int a = k, b = (k + 1) % n;
                if (rev) { a = (k + 1) % n; b = k; }
                float t[6] = {32.5f, 32.5f, rim[a][0], rim[a][1], rim[b][0], rim[b][1]};
                memcpy(tris + 6 * k, t, sizeof t);
            }
            hc_poly_map(bxy, n, hc_tau(64), ucls, udist);
            hc_count_trilist(tris, n, cnt);
            int center = cnt[32 * HC_W + 32];
            cnt[32 * HC_W + 32] = 1; /* the center pixel is judged separately ([QUALITY]) */
            hc_cmp_counts(&r, cnt, ucls);
            for (int i = 0; i < HC_N; i++) cov[i] = cnt[i] > 0;
            hc_cmp_coverage(&r, cov, ucls, udist);
            hc_must(&r, r.count_not_one == 0, "count_not_one off the center pixel");
            hc_must(&r, r.mismatch_definite == 0, "mismatch_definite");
            hc_quality(&r, center == 1);
            hc_extra(&r, "\"center_count\":%d", center);
            hc_no_error(&r);
            report(&r);
        }
    return hc_end();
}
