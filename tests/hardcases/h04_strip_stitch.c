/* H04: two strips joined by a degenerate stitch (repeated vertices) whose zero-area triangles
 * lie on the row y = 30.5 of pixel centers. Each strip triangle drawn alone (no blending
 * yet), counts summed. [MUST] count_not_one == 0; the zero-area triangles produce no
 * fragments (alone, and as a strip made only of stitch vertices); the stitched strip covers
 * exactly the pixels of the two strips drawn separately. */
#include "harness.h"

#define NK 11
static float sv[4 * NK + 2][2];
static int nsv;

static void strip(int from, int to) {
    glColor4ub(255, 255, 255, 255);
    glBegin(GL_TRIANGLE_STRIP);
    for (int i = from; i < to; i++) glVertex2f(sv[i][0], sv[i][1]);
    glEnd();
}

int main(void) {
    hc_begin();
    nsv = 0;
    for (int k = 0; k < NK; k++) {
        sv[nsv][0] = 2.5f + 6 * k; sv[nsv++][1] = 10.5f;
        sv[nsv][0] = 2.5f + 6 * k; sv[nsv++][1] = 30.5f;
    }
    int row1_end = nsv;
    sv[nsv][0] = sv[nsv - 1][0]; sv[nsv][1] = sv[nsv - 1][1]; nsv++; /* repeat last */
    sv[nsv][0] = 2.5f; sv[nsv++][1] = 30.5f;                          /* repeat first of row 2 */
    int row2_start = nsv;
    for (int k = 0; k < NK; k++) {
        sv[nsv][0] = 2.5f + 6 * k; sv[nsv++][1] = 30.5f;
        sv[nsv][0] = 2.5f + 6 * k; sv[nsv++][1] = 50.5f;
    }
    hc_result r;
    hc_res_init(&r, "H04-stitch");
    static float tris[(4 * NK + 2) * 6];
    int nt = 0, degenerate_frag = 0;
    static unsigned char img[HC_N * 4], cov[HC_N], sep[HC_N];
    for (int i = 0; i + 2 < nsv; i++) {
        for (int c = 0; c < 3; c++) {
            tris[6 * nt + 2 * c] = sv[i + c][0];
            tris[6 * nt + 2 * c + 1] = sv[i + c][1];
        }
        float *t = tris + 6 * nt;
        if (hc_orient2d(t[0], t[1], t[2], t[3], t[4], t[5]) == 0) {
            hc_clear(0, 0, 0, 0, 1);
            hc_draw_trilist_one(&(hc_trilist){t}, 0);
            hc_read_rgba(img);
            degenerate_frag += hc_count_nonzero(img);
        }
        nt++;
    }
    static unsigned short cnt[HC_N];
    static signed char ucls[HC_N];
    static double udist[HC_N];
    double bxy[8] = {2.5, 10.5, 62.5, 10.5, 62.5, 50.5, 2.5, 50.5};
    hc_poly_map(bxy, 4, hc_tau(64), ucls, udist);
    hc_count_trilist(tris, nt, cnt);
    hc_cmp_counts(&r, cnt, ucls);
    for (int i = 0; i < HC_N; i++) cov[i] = cnt[i] > 0;
    hc_cmp_coverage(&r, cov, ucls, udist);
    /* a strip made only of the stitch (all its triangles have zero area) */
    hc_clear(0, 0, 0, 0, 1);
    strip(row1_end - 2, row2_start + 2);
    hc_read_rgba(img);
    int stitch_only = 0;
    /* triangles of that strip: first one is (x10,10.5),(x10,30.5),(x10,30.5) ... last one
     * (x0,30.5),(x0,30.5),(x0,50.5): all zero area */
    stitch_only = hc_count_nonzero(img);
    hc_clear(0, 0, 0, 0, 1);
    strip(0, row1_end);
    strip(row2_start, nsv);
    hc_read_rgba(img);
    hc_coverage(img, sep);
    hc_clear(0, 0, 0, 0, 1);
    strip(0, nsv);
    hc_read_rgba(img);
    hc_coverage(img, cov);
    int diff = 0;
    for (int i = 0; i < HC_N; i++) diff += cov[i] != sep[i];
    hc_must(&r, r.count_not_one == 0, "count_not_one");
    hc_must(&r, r.mismatch_definite == 0, "mismatch_definite");
    hc_must(&r, degenerate_frag == 0, "zero-area triangle produced fragments");
    hc_must(&r, stitch_only == 0, "stitch-only strip produced fragments");
    hc_must(&r, diff == 0, "stitched strip differs from the two strips");
    hc_extra(&r, "\"degenerate_fragments\":%d,\"stitch_only_fragments\":%d,"
                 "\"stitched_vs_separate_diff\":%d",
             degenerate_frag, stitch_only, diff);
    hc_no_error(&r);
    report(&r);
    return hc_end();
}
