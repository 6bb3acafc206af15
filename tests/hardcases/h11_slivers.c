/* H11: very thin sliver and needle triangles (pixel ortho).
 * (a) row sliver (0,10.5-d),(64,10.5-d),(0,10.5+d), d = 4*2^-SUBPIXEL_BITS: [MUST] exactly
 *     pixels (0..31, 10). Colors R = 50/200/100 (a narrower range than the catalog's 0/255/0
 *     so the convex-combination check can fail).
 * (b) needle (0.5,0.5),(63.5,1),(63.5,1+2^-10), R = 40/240/128.
 * (c) 1000:1 sliver (60 x 0.06) rotated by 17 degrees about (32,32).
 * [MUST] every fragment's R lies in [min,max] of the vertex colors +-1 LSB.
 * [QUALITY] (b),(c): nothing outside the vertex bbox grown by 0.5 px; mismatch_definite 0. */
#include "harness.h"

static unsigned char img[HC_N * 4], cov[HC_N];
static signed char cls[HC_N];
static double dist[HC_N];

static void run(const char *name, const float v[3][2], const int R[3], int exact_a) {
    hc_result r;
    hc_res_init(&r, "%s", name);
    hc_clear(0, 0, 0, 0, 1);
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 3; i++) {
        glColor4ub((GLubyte)R[i], 0, 0, 255);
        glVertex2f(v[i][0], v[i][1]);
    }
    glEnd();
    hc_read_rgba(img);
    hc_coverage(img, cov);
    hc_tri t;
    hc_tri_win(&t, v[0][0], v[0][1], v[1][0], v[1][1], v[2][0], v[2][1]);
    hc_tri_map(&t, hc_tau(64), cls, dist);
    if (exact_a)
        for (int i = 0; i < HC_N; i++) cls[i] = (i / HC_W == 10 && i % HC_W <= 31) ? 1 : -1;
    hc_cmp_coverage(&r, cov, cls, dist);
    int lo = R[0] < R[1] ? R[0] : R[1], hi = R[0] > R[1] ? R[0] : R[1];
    lo = lo < R[2] ? lo : R[2];
    hi = hi > R[2] ? hi : R[2];
    double bx0 = fmin(v[0][0], fmin(v[1][0], v[2][0])) - 0.5, bx1 = fmax(v[0][0], fmax(v[1][0], v[2][0])) + 0.5;
    double by0 = fmin(v[0][1], fmin(v[1][1], v[2][1])) - 0.5, by1 = fmax(v[0][1], fmax(v[1][1], v[2][1])) + 0.5;
    int color_bad = 0, outside = 0, n = 0;
    for (int i = 0; i < HC_N; i++) {
        if (!cov[i]) continue;
        n++;
        if (img[4 * i] < lo - 1 || img[4 * i] > hi + 1) color_bad++;
        double px = i % HC_W + 0.5, py = i / HC_W + 0.5;
        if (px < bx0 || px > bx1 || py < by0 || py > by1) outside++;
    }
    hc_extra(&r, "\"fragments\":%d,\"color_out_of_range\":%d,\"outside_bbox\":%d", n, color_bad,
             outside);
    hc_must(&r, color_bad == 0, "color outside the vertex range");
    if (exact_a) hc_must(&r, r.mismatch_definite == 0, "coverage not exact");
    else hc_quality(&r, r.mismatch_definite == 0 && outside == 0);
    hc_no_error(&r);
    report(&r);
}

int main(void) {
    hc_begin();
    float d = (float)ldexp(4, -hc_subpixel_bits);
    const float a[3][2] = {{0, 10.5f - d}, {64, 10.5f - d}, {0, 10.5f + d}};
    const int Ra[3] = {50, 200, 100};
    run("H11-a-row-sliver", a, Ra, 1);
    const float b[3][2] = {{0.5f, 0.5f}, {63.5f, 1.0f}, {63.5f, 1.0f + 1.0f / 1024}};
    const int Rb[3] = {40, 240, 128};
    run("H11-b-needle", b, Rb, 0);
    float c[3][2];
    const double base[3][2] = {{-30, -0.03}, {30, 0}, {-30, 0.03}};
    double ang = 17 * M_PI / 180;
    for (int i = 0; i < 3; i++) {
        c[i][0] = (float)(32 + base[i][0] * cos(ang) - base[i][1] * sin(ang));
        c[i][1] = (float)(32 + base[i][0] * sin(ang) + base[i][1] * cos(ang));
    }
    run("H11-c-rotated-sliver", (const float(*)[2])c, Rb, 0);
    return hc_end();
}
