/* H30: line stipple continuation (3.4.2), pixel ortho, width 1, endpoints at pixel centres so
 * the diamond-exit fragments are unambiguous: an axis-aligned segment from centre (a + 0.5)
 * to centre (b + 0.5) produces the pixels a, a +- 1, ..., up to but excluding b, in that
 * order. The stipple counter s starts at 0 at glBegin (and before every GL_LINES segment),
 * advances by one per fragment, and fragment s is drawn iff bit floor(s / factor) mod 16 of
 * the pattern is 1. Expectations are built from these rules, not from an implementation.
 * [MUST] (a) strip continues the counter, (b) GL_LINES resets it, (c) factor 3,
 *        (d) GL_LINE_LOOP continues over the closing edge, (e) GL_LINE polygon mode continues
 *        the counter around the boundary; exact fragment sets.
 * [UNSPEC] (f) clipped strip: the phase is indeterminate; [MUST] nothing is drawn outside the
 *        clip region (a user clip plane), no error. */
#include "harness.h"

static unsigned char img[HC_N * 4];

static void read_cov(unsigned char *cov) {
    hc_read_rgba(img);
    hc_coverage(img, cov);
}

typedef struct {
    int n;
    int xy[512][2];
} seq;

/* Fragments of the axis-aligned segment from pixel (x0,y0)'s centre to pixel (x1,y1)'s. */
static void seq_seg(seq *q, int x0, int y0, int x1, int y1) {
    int dx = (x1 > x0) - (x1 < x0), dy = (y1 > y0) - (y1 < y0);
    int x = x0, y = y0;
    while (x != x1 || y != y1) {
        q->xy[q->n][0] = x;
        q->xy[q->n][1] = y;
        q->n++;
        x += dx;
        y += dy;
    }
}

/* Expected map: fragments of q with counter starting at s0 (per-sequence reset). */
static void seq_map(const seq *q, int factor, unsigned pattern, unsigned char *map) {
    for (int s = 0; s < q->n; s++) {
        int bit = (s / factor) % 16;
        if ((pattern >> bit) & 1) {
            int x = q->xy[s][0], y = q->xy[s][1];
            if (x >= 0 && y >= 0 && x < HC_W && y < HC_H) map[y * HC_W + x] = 1;
        }
    }
}

static long cmp_map(const unsigned char *a, const unsigned char *b) {
    long d = 0;
    for (int i = 0; i < HC_N; i++) d += a[i] != b[i];
    return d;
}

static void v2(float x, float y) { glVertex2f(x, y); }

static void finish(hc_result *r, const unsigned char *want) {
    static unsigned char cov[HC_N];
    read_cov(cov);
    long d = cmp_map(cov, want);
    int nw = 0, nc = 0;
    for (int i = 0; i < HC_N; i++) {
        nw += want[i];
        nc += cov[i];
    }
    hc_extra(r, "\"mismatch\":%ld,\"expected\":%d,\"produced\":%d", d, nw, nc);
    hc_must(r, d == 0, "stippled fragment set differs");
    hc_no_error(r);
    report(r);
}

int main(void) {
    hc_begin();
    static unsigned char want[HC_N];
    glColor4ub(255, 255, 255, 255);

    /* (a) strip: 0..7 on, 8..11 off; then s = 12.. : 12..15 off, 16..23 on. */
    {
        hc_result r;
        hc_res_init(&r, "H30-a-strip-continues");
        glEnable(GL_LINE_STIPPLE);
        glLineStipple(1, 0x00FF);
        hc_clear(0, 0, 0, 0, 1);
        glBegin(GL_LINE_STRIP);
        v2(0.5f, 10.5f), v2(12.5f, 10.5f), v2(24.5f, 10.5f);
        glEnd();
        memset(want, 0, HC_N);
        for (int x = 0; x <= 7; x++) want[10 * HC_W + x] = 1;
        for (int x = 16; x <= 23; x++) want[10 * HC_W + x] = 1;
        GLint f = 0, p = 0;
        glGetIntegerv(GL_LINE_STIPPLE_REPEAT, &f);
        glGetIntegerv(GL_LINE_STIPPLE_PATTERN, &p);
        hc_extra(&r, "\"repeat\":%d,\"pattern\":%d,\"enabled\":%d", f, p,
                 glIsEnabled(GL_LINE_STIPPLE));
        hc_must(&r, f == 1 && p == 0x00FF && glIsEnabled(GL_LINE_STIPPLE), "stipple state");
        finish(&r, want);
    }
    /* (b) GL_LINES: the counter resets per segment: 0..7 and 12..19. */
    {
        hc_result r;
        hc_res_init(&r, "H30-b-lines-reset");
        hc_clear(0, 0, 0, 0, 1);
        glBegin(GL_LINES);
        v2(0.5f, 10.5f), v2(12.5f, 10.5f);
        v2(12.5f, 10.5f), v2(24.5f, 10.5f);
        glEnd();
        memset(want, 0, HC_N);
        for (int x = 0; x <= 7; x++) want[10 * HC_W + x] = 1;
        for (int x = 12; x <= 19; x++) want[10 * HC_W + x] = 1;
        finish(&r, want);
    }
    /* (c) factor 3, pattern 0x0001: 3 on, 45 off: x = 0,1,2 and 48,49,50 of 0..59. Also a
     * second glBegin restarts the counter: the second line (row 20, x 5..59) has its own
     * phase. And a reversed line: fragments counted from its start (x = 59 down to 0). */
    {
        hc_result r;
        hc_res_init(&r, "H30-c-factor3");
        glLineStipple(3, 0x0001);
        hc_clear(0, 0, 0, 0, 1);
        glBegin(GL_LINE_STRIP);
        v2(0.5f, 12.5f), v2(60.5f, 12.5f);
        glEnd();
        glBegin(GL_LINE_STRIP);
        v2(5.5f, 20.5f), v2(60.5f, 20.5f);
        glEnd();
        glBegin(GL_LINES);
        v2(60.5f, 30.5f), v2(0.5f, 30.5f);
        glEnd();
        memset(want, 0, HC_N);
        seq q;
        q.n = 0;
        seq_seg(&q, 0, 12, 60, 12);
        seq_map(&q, 3, 0x0001, want);
        q.n = 0;
        seq_seg(&q, 5, 20, 60, 20);
        seq_map(&q, 3, 0x0001, want);
        q.n = 0;
        seq_seg(&q, 60, 30, 0, 30);
        seq_map(&q, 3, 0x0001, want);
        finish(&r, want);
    }
    /* (d) line loop: the counter continues over all four edges including the closing one. */
    static const struct {
        int factor;
        unsigned pattern;
    } pats[3] = {{1, 0x00FF}, {2, 0x3F07}, {5, 0xA5C3}};
    for (int k = 0; k < 3; k++) {
        hc_result r;
        hc_res_init(&r, "H30-d-loop-%d-0x%04X", pats[k].factor, pats[k].pattern);
        glLineStipple(pats[k].factor, (GLushort)pats[k].pattern);
        hc_clear(0, 0, 0, 0, 1);
        glBegin(GL_LINE_LOOP);
        v2(10.5f, 10.5f), v2(30.5f, 10.5f), v2(30.5f, 30.5f), v2(10.5f, 30.5f);
        glEnd();
        seq q;
        q.n = 0;
        seq_seg(&q, 10, 10, 30, 10);
        seq_seg(&q, 30, 10, 30, 30);
        seq_seg(&q, 30, 30, 10, 30);
        seq_seg(&q, 10, 30, 10, 10);
        memset(want, 0, HC_N);
        seq_map(&q, pats[k].factor, pats[k].pattern, want);
        finish(&r, want);
    }
    /* (e) GL_LINE polygon mode: edges v0->v1->...->v0 of one polygon share one counter
     * (3.5.4 / glPolygonMode: "the line stipple counter and pattern are not reset between
     * segments"). Drawn as GL_QUADS, as GL_POLYGON and (three vertices) as GL_TRIANGLES. */
    static const char *pm_names[3] = {"quads", "polygon", "triangle"};
    for (int prim = 0; prim < 3; prim++)
        for (int k = 0; k < 3; k++) {
            hc_result r;
            hc_res_init(&r, "H30-e-polymode-%s-%d-0x%04X", pm_names[prim], pats[k].factor,
                        pats[k].pattern);
            glLineStipple(pats[k].factor, (GLushort)pats[k].pattern);
            glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
            hc_clear(0, 0, 0, 0, 1);
            glBegin(prim == 0 ? GL_QUADS : prim == 1 ? GL_POLYGON : GL_TRIANGLES);
            v2(10.5f, 10.5f), v2(40.5f, 10.5f), v2(40.5f, 40.5f);
            if (prim < 2) v2(10.5f, 40.5f);
            glEnd();
            glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
            seq q;
            q.n = 0;
            seq_seg(&q, 10, 10, 40, 10);
            seq_seg(&q, 40, 10, 40, 40);
            if (prim < 2) {
                seq_seg(&q, 40, 40, 10, 40);
                seq_seg(&q, 10, 40, 10, 10);
            } else {
                seq_seg(&q, 40, 40, 10, 10); /* diagonal through centres: (k,k), k = 40..11 */
            }
            memset(want, 0, HC_N);
            seq_map(&q, pats[k].factor, pats[k].pattern, want);
            finish(&r, want);
        }
    /* (f) clipped strip: plane x <= 30.3 (eye space = window space here). The phase is
     * indeterminate; only nothing beyond the plane may appear. A fragment within one pixel
     * of the clipped end (x = 30 at most: the ideal last fragment is x = 29) is allowed by
     * rule 1, so the check is: no fragment with x >= 31, and no fragment on the vertical
     * part (x = 50). A second strip is clipped at both ends by the view volume (drawn past
     * the window's left and right edges) with a diagonal plane x + y <= 70. */
    {
        hc_result r;
        hc_res_init(&r, "H30-f-clipped");
        glLineStipple(2, 0x0F0F);
        GLdouble pl[4] = {-1, 0, 0, 30.3};
        glClipPlane(GL_CLIP_PLANE0, pl);
        glEnable(GL_CLIP_PLANE0);
        hc_clear(0, 0, 0, 0, 1);
        glBegin(GL_LINE_STRIP);
        v2(0.5f, 10.5f), v2(50.5f, 10.5f), v2(50.5f, 40.5f), v2(3.7f, 25.2f);
        glEnd();
        glDisable(GL_CLIP_PLANE0);
        static unsigned char cov[HC_N];
        read_cov(cov);
        long beyond = 0, total = 0;
        for (int i = 0; i < HC_N; i++)
            if (cov[i]) {
                total++;
                if (i % HC_W >= 31) beyond++;
            }
        GLdouble pl2[4] = {-1, -1, 0, 70};
        glClipPlane(GL_CLIP_PLANE1, pl2);
        glEnable(GL_CLIP_PLANE1);
        hc_clear(0, 0, 0, 0, 1);
        glBegin(GL_LINE_STRIP);
        v2(-20.5f, 50.5f), v2(90.5f, 45.5f), v2(10.5f, 60.5f);
        glEnd();
        glDisable(GL_CLIP_PLANE1);
        read_cov(cov);
        long beyond2 = 0, total2 = 0;
        for (int i = 0; i < HC_N; i++)
            if (cov[i]) {
                total2++;
                /* pixel centre beyond the plane by more than one pixel (sqrt 2 diagonal) */
                double cx = i % HC_W + 0.5, cy = i / HC_W + 0.5;
                if ((cx + cy - 70) / sqrt(2.0) > 1.5) beyond2++;
            }
        hc_extra(&r, "\"drawn\":%ld,\"beyond_plane\":%ld,\"drawn2\":%ld,\"beyond_plane2\":%ld",
                 total, beyond, total2, beyond2);
        hc_must(&r, beyond == 0 && beyond2 == 0, "fragments outside the clip region");
        hc_must(&r, total > 0 && total2 > 0, "clipped strip drew nothing");
        hc_no_error(&r);
        report(&r);
    }
    glDisable(GL_LINE_STIPPLE);
    return hc_end();
}
