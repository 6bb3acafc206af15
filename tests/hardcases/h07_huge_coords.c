/* H07: huge coordinates, guard band, fixed-point overflow (pixel ortho, z = 0).
 * For M in {1e5, 1e6, 1e7, 1e8}:
 *  (a) (-M,20.25),(M,20.25),(0,M): exactly rows 20..63 [MUST]
 *  (b) (a) sent as glVertex4f(x*w, y*w, 0, w), w = 2^-10 [MUST, same expectation]
 *  (c) (-M,43.75),(M,43.75),(0,-M): exactly rows 0..43 [MUST]
 *  (d) (-M,-M+0.3),(M,M+0.3),(-M,M): [MAY] mismatch_definite == 0 with the tau band
 *  (e) GL_QUADS (-M,-M)..(M,M): the whole viewport [MUST]. (Exactly-once inside one quad
 *      cannot be seen without blending; only coverage is checked.)
 *  [QUALITY] each draw < 100 ms. */
#include "harness.h"

int main(void) {
    hc_begin();
    static const double Ms[4] = {1e5, 1e6, 1e7, 1e8};
    static unsigned char img[HC_N * 4], cov[HC_N];
    static signed char cls[HC_N];
    static double dist[HC_N];
    for (int mi = 0; mi < 4; mi++) {
        float M = (float)Ms[mi];
        for (int c = 0; c < 5; c++) {
            hc_result r;
            hc_res_init(&r, "H07-%c-M%g", 'a' + c, Ms[mi]);
            hc_clear(0, 0, 0, 0, 1);
            glColor4ub(255, 255, 255, 255);
            double t0 = hc_now();
            float w = 1.0f / 1024;
            if (c == 0 || c == 1 || c == 2) {
                float y0 = c == 2 ? 43.75f : 20.25f, ya = c == 2 ? -M : M;
                glBegin(GL_TRIANGLES);
                if (c == 1) {
                    glVertex4f(-M * w, y0 * w, 0, w);
                    glVertex4f(M * w, y0 * w, 0, w);
                    glVertex4f(0, ya * w, 0, w);
                } else {
                    glVertex2f(-M, y0);
                    glVertex2f(M, y0);
                    glVertex2f(0, ya);
                }
                glEnd();
            } else if (c == 3) {
                glBegin(GL_TRIANGLES);
                glVertex2f(-M, -M + 0.3f);
                glVertex2f(M, M + 0.3f);
                glVertex2f(-M, M);
                glEnd();
            } else {
                glBegin(GL_QUADS);
                glVertex2f(-M, -M);
                glVertex2f(M, -M);
                glVertex2f(M, M);
                glVertex2f(-M, M);
                glEnd();
            }
            hc_read_rgba(img);
            double dt = hc_now() - t0;
            hc_coverage(img, cov);
            if (c == 3) {
                hc_tri t;
                hc_tri_win(&t, -M, -M + 0.3f, M, M + 0.3f, -M, M);
                hc_tri_map(&t, hc_tau(M), cls, dist);
            } else {
                for (int y = 0; y < HC_H; y++)
                    for (int x = 0; x < HC_W; x++) {
                        int in = c == 4 ? 1 : c == 2 ? (y <= 43) : (y >= 20);
                        cls[y * HC_W + x] = in ? 1 : -1;
                        dist[y * HC_W + x] = 0;
                    }
            }
            hc_cmp_coverage(&r, cov, cls, dist);
            if (c == 3) {
                hc_may(&r, r.mismatch_definite == 0);
                hc_extra(&r, "\"tau\":%.4g", hc_tau(M));
            } else {
                hc_must(&r, r.mismatch_definite == 0, "coverage not exact");
            }
            hc_quality(&r, dt < 0.1);
            hc_extra(&r, "\"ms\":%.2f", dt * 1e3);
            hc_no_error(&r);
            report(&r);
        }
    }
    return hc_end();
}
