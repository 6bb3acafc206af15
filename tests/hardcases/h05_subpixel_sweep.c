/* H05: subpixel sweep. Right triangle (10.5+d, 10.5), (50.5+d, 10.5), (10.5+d, 50.5) with
 * R = 0/255/0, d = i*2^-12 for i in -512..512 plus coarse steps of 2^-5 out to +-1 (reduced
 * from the catalog's full +-4096 fine sweep to keep the runtime low).
 * [MUST] column x = 10, rows 11..40 is covered identically in every row and the coverage is
 * monotone in d (on, then off) with exactly one transition.
 * [MAY] the transition d* satisfies |d*| <= 2^-SUBPIXEL_BITS (reported as edge_err_px).
 * [QUALITY] R at (30, 20) changes by at most (255/40)*|step| + 1 LSB between steps; it stays
 * within 1 LSB of the oracle (max_err_lsb). */
#include "harness.h"

int main(void) {
    hc_begin();
    hc_result r;
    hc_res_init(&r, "H05-sweep");
    double ds[1200];
    int nd = 0;
    for (int i = -4096; i < -512; i += 128) ds[nd++] = ldexp(i, -12);
    for (int i = -512; i <= 512; i++) ds[nd++] = ldexp(i, -12);
    for (int i = 512 + 128; i <= 4096; i += 128) ds[nd++] = ldexp(i, -12);
    int transitions = 0, prev_on = -1, rows_mixed = 0;
    double last_on = NAN, first_off = NAN, prev_r = -1, prev_d = 0, max_jump_excess = 0;
    double max_err = 0;
    for (int k = 0; k < nd; k++) {
        double d = ds[k];
        hc_clear(0, 0, 0, 0, 1);
        glBegin(GL_TRIANGLES);
        glColor4ub(0, 0, 0, 255);
        glVertex2f((float)(10.5 + d), 10.5f);
        glColor4ub(255, 0, 0, 255);
        glVertex2f((float)(50.5 + d), 10.5f);
        glColor4ub(0, 0, 0, 255);
        glVertex2f((float)(10.5 + d), 50.5f);
        glEnd();
        unsigned char col[30 * 4], px[4];
        glReadPixels(10, 11, 1, 30, GL_RGBA, GL_UNSIGNED_BYTE, col);
        glReadPixels(30, 20, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
        int n_on = 0;
        for (int i = 0; i < 30; i++) n_on += col[4 * i + 3] != 0;
        if (n_on != 0 && n_on != 30) rows_mixed++;
        int on = n_on == 30;
        if (prev_on >= 0 && on != prev_on) transitions++;
        if (prev_on == 1 && on == 0 && isnan(first_off)) {
            last_on = prev_d;
            first_off = d;
        }
        if (prev_on == 0 && on == 1) transitions += 1; /* off -> on is non-monotone */
        prev_on = on;
        /* color at (30,20): R = 255*(x - (10.5+d))/40 at x = 30.5 */
        double ideal = 255.0 * (30.5 - (double)(float)(10.5 + d)) / 40.0;
        double e = fabs(px[0] - ideal);
        if (e > max_err) max_err = e;
        if (prev_r >= 0) {
            double allowed = 255.0 / 40.0 * fabs(d - prev_d) + 1;
            double jump = fabs(px[0] - prev_r);
            if (jump - allowed > max_jump_excess) max_jump_excess = jump - allowed;
        }
        prev_r = px[0];
        prev_d = d;
    }
    double dstar = (last_on + first_off) / 2;
    r.edge_err_px = isnan(dstar) ? 99 : fabs(dstar);
    r.max_err_lsb = max_err;
    hc_must(&r, rows_mixed == 0, "rows of column 10 disagree");
    hc_must(&r, transitions == 1 && ds[0] < 0, "coverage not monotone with one transition");
    hc_may(&r, !isnan(dstar) && fabs(dstar) <= ldexp(1, -hc_subpixel_bits));
    hc_quality(&r, max_jump_excess <= 0 && max_err <= 1.0);
    hc_extra(&r,
             "\"steps\":%d,\"transitions\":%d,\"last_on\":%.8g,\"first_off\":%.8g,"
             "\"subpixel_bits\":%d,\"max_color_jump_excess\":%.3g",
             nd, transitions, last_on, first_off, hc_subpixel_bits, max_jump_excess);
    hc_no_error(&r);
    report(&r);
    return hc_end();
}
