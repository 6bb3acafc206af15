/* H29: line rasterization (3.4.1, 3.4.2), pixel ortho.
 * The oracle is the ideal diamond-exit rule with endpoints perturbed by (-eps, -eps^2),
 * eps = 1e-6, evaluated in f64 (validated against the catalog's table first; a mismatch
 * there is a harness failure). The spec allows other algorithms within rules 1-3:
 *   1. every fragment lies within one unit in x and y of a diamond-exit fragment;
 *   2. the fragment count differs by at most one;
 *   3. an x-major line has at most one fragment per column (y-major: per row).
 * [MUST] rules 1-3 per segment (table segments, random segments with endpoints anywhere, at
 *        pixel centres, on pixel corners, on pixel edges, in every octant).
 * [QUALITY] exact match with the ideal set (100% expected for pixel-centre endpoints).
 * [MUST] rule 4: connected segments with the same major axis and direction have neither
 *        duplicate nor omitted fragments at the join (each segment drawn alone, hits summed).
 * [MUST] (0,0)->(10,0): at most 11 fragments, all in rows -1 or 0.
 * [MUST] width 1.4 == width 1; width 1.6 == width 2: columns of exactly 2 with no gaps;
 *        glLineWidth(0) and (-1) give GL_INVALID_VALUE and leave GL_LINE_WIDTH alone.
 * [MUST] GL_LINE_LOOP closes (the closing edge is drawn). */
#include "harness.h"

static unsigned char img[HC_N * 4];

static void read_cov(unsigned char *cov) {
    hc_read_rgba(img);
    hc_coverage(img, cov);
}

/* ------------------------------------------------------------- diamond-exit oracle */

static int de_frag(double ax, double ay, double bx, double by, int px, int py) {
    const double e = 1e-6;
    ax -= e;
    ay -= e * e;
    bx -= e;
    by -= e * e;
    double cx = px + 0.5, cy = py + 0.5;
    double ts[4] = {0, 1, 0, 0};
    int n = 2;
    if (bx != ax) {
        double t = (cx - ax) / (bx - ax);
        if (t > 0 && t < 1) ts[n++] = t;
    }
    if (by != ay) {
        double t = (cy - ay) / (by - ay);
        if (t > 0 && t < 1) ts[n++] = t;
    }
    double mn = INFINITY;
    for (int i = 0; i < n; i++) {
        double x = ax + (bx - ax) * ts[i], y = ay + (by - ay) * ts[i];
        double f = fabs(x - cx) + fabs(y - cy);
        if (f < mn) mn = f;
    }
    int pb_in = fabs(bx - cx) + fabs(by - cy) < 0.5;
    return mn < 0.5 && !pb_in;
}

/* Ideal fragment map of the window (segments are kept >= 2 px inside it). */
static int de_map(double ax, double ay, double bx, double by, unsigned char *map) {
    memset(map, 0, HC_N);
    int n = 0;
    int x0 = (int)floor(fmin(ax, bx)) - 2, x1 = (int)floor(fmax(ax, bx)) + 2;
    int y0 = (int)floor(fmin(ay, by)) - 2, y1 = (int)floor(fmax(ay, by)) + 2;
    for (int y = y0; y <= y1; y++)
        for (int x = x0; x <= x1; x++) {
            if (x < 0 || y < 0 || x >= HC_W || y >= HC_H) continue;
            if (de_frag(ax, ay, bx, by, x, y)) {
                map[y * HC_W + x] = 1;
                n++;
            }
        }
    return n;
}

typedef struct {
    int r1, r2, r3, exact, np, ni;
} rules;

static void check_rules(const unsigned char *cov, const unsigned char *ideal, int xmajor,
                        rules *o) {
    o->r1 = o->r2 = o->r3 = o->exact = 1;
    o->np = o->ni = 0;
    int per[HC_W];
    memset(per, 0, sizeof per);
    for (int y = 0; y < HC_H; y++)
        for (int x = 0; x < HC_W; x++) {
            int i = y * HC_W + x;
            o->ni += ideal[i];
            if (cov[i] != ideal[i]) o->exact = 0;
            if (!cov[i]) continue;
            o->np++;
            per[xmajor ? x : y]++;
            int near = 0;
            for (int dy = -1; dy <= 1 && !near; dy++)
                for (int dx = -1; dx <= 1 && !near; dx++) {
                    int xx = x + dx, yy = y + dy;
                    if (xx >= 0 && yy >= 0 && xx < HC_W && yy < HC_H && ideal[yy * HC_W + xx])
                        near = 1;
                }
            if (!near) o->r1 = 0;
        }
    if (abs(o->np - o->ni) > 1) o->r2 = 0;
    for (int k = 0; k < HC_W; k++)
        if (per[k] > 1) o->r3 = 0;
}

static void draw_seg(float ax, float ay, float bx, float by) {
    glColor4ub(255, 255, 255, 255);
    glBegin(GL_LINES);
    glVertex2f(ax, ay);
    glVertex2f(bx, by);
    glEnd();
}

/* Draws one segment alone and checks it; returns exact. */
static int seg_case(hc_result *r, float ax, float ay, float bx, float by, long *fails) {
    static unsigned char cov[HC_N], ideal[HC_N];
    hc_clear(0, 0, 0, 0, 1);
    draw_seg(ax, ay, bx, by);
    read_cov(cov);
    de_map(ax, ay, bx, by, ideal);
    rules o;
    int xmajor = fabs((double)bx - ax) >= fabs((double)by - ay);
    check_rules(cov, ideal, xmajor, &o);
    if (!(o.r1 && o.r2 && o.r3)) {
        if (*fails < 3)
            hc_extra(r, "\"bad%ld\":[%.9g,%.9g,%.9g,%.9g,%d,%d,%d,%d,%d]", *fails, ax, ay, bx, by,
                     o.r1, o.r2, o.r3, o.np, o.ni);
        (*fails)++;
    }
    hc_must(r, o.r1, "rule 1 (fragment more than one unit from the ideal set)");
    hc_must(r, o.r2, "rule 2 (fragment count differs by more than one)");
    hc_must(r, o.r3, "rule 3 (two fragments in one column/row of the major axis)");
    return o.exact;
}

/* ------------------------------------------------------------- hit counting for strips */

typedef struct {
    const float *v; /* 4 floats per segment */
    float width;
} seglist;

static void draw_seglist_one(void *ud, int i) {
    const seglist *l = (const seglist *)ud;
    glLineWidth(l->width);
    draw_seg(l->v[4 * i], l->v[4 * i + 1], l->v[4 * i + 2], l->v[4 * i + 3]);
}

static void count_segs(const float *v, int n, unsigned short *cnt) {
    double bb[16][4];
    for (int i = 0; i < n; i++) {
        bb[i][0] = fmin(v[4 * i], v[4 * i + 2]);
        bb[i][1] = fmin(v[4 * i + 1], v[4 * i + 3]);
        bb[i][2] = fmax(v[4 * i], v[4 * i + 2]);
        bb[i][3] = fmax(v[4 * i + 1], v[4 * i + 3]);
    }
    seglist l = {v, 1.0f};
    hc_count_hits(n, (const double(*)[4])bb, draw_seglist_one, &l, cnt);
}

static float rnd_coord(int kind) {
    double c = 4 + 56 * hc_rand01();
    switch (kind) {
    case 1: return (float)(floor(c) + 0.5);       /* pixel centre */
    case 2: return (float)floor(c);               /* pixel corner / edge */
    case 3: return (float)(floor(c * 4) / 4);     /* quarter pixels */
    default: return (float)c;                     /* anywhere */
    }
}

int main(void) {
    hc_begin();
    static unsigned char cov[HC_N], ideal[HC_N], ref[HC_N];
    static unsigned short cnt[HC_N];

    /* --- oracle self-check against the catalog's table (origin-based coordinates). */
    {
        static const struct {
            double s[4];
            int n;
            int f[12][2];
        } tab[] = {
            {{0.5, 0.5, 10.5, 0.5}, 10, {{0, 0}, {1, 0}, {2, 0}, {3, 0}, {4, 0}, {5, 0}, {6, 0}, {7, 0}, {8, 0}, {9, 0}}},
            {{10.5, 0.5, 0.5, 0.5}, 10, {{1, 0}, {2, 0}, {3, 0}, {4, 0}, {5, 0}, {6, 0}, {7, 0}, {8, 0}, {9, 0}, {10, 0}}},
            {{0, 0.5, 10, 0.5}, 10, {{-1, 0}, {0, 0}, {1, 0}, {2, 0}, {3, 0}, {4, 0}, {5, 0}, {6, 0}, {7, 0}, {8, 0}}},
            {{0, 0, 10, 0}, 10, {{0, -1}, {1, -1}, {2, -1}, {3, -1}, {4, -1}, {5, -1}, {6, -1}, {7, -1}, {8, -1}, {9, -1}}},
            {{0.5, 0.5, 0.5, 5.5}, 5, {{0, 0}, {0, 1}, {0, 2}, {0, 3}, {0, 4}}},
            {{0.5, 0.5, 5.5, 5.5}, 5, {{0, 0}, {1, 1}, {2, 2}, {3, 3}, {4, 4}}},
            {{0.5, 0.5, 5.5, 3.5}, 5, {{0, 0}, {1, 1}, {2, 1}, {3, 2}, {4, 2}}},
        };
        for (size_t k = 0; k < sizeof tab / sizeof tab[0]; k++) {
            int n = 0, ok = 1;
            for (int y = -3; y <= 13; y++)
                for (int x = -3; x <= 13; x++)
                    if (de_frag(tab[k].s[0], tab[k].s[1], tab[k].s[2], tab[k].s[3], x, y)) {
                        n++;
                        int found = 0;
                        for (int i = 0; i < tab[k].n; i++)
                            if (tab[k].f[i][0] == x && tab[k].f[i][1] == y) found = 1;
                        if (!found) ok = 0;
                    }
            if (!ok || n != tab[k].n) hc_die("diamond-exit oracle disagrees with the H29 table");
        }
    }

    /* --- the table's segments, translated by (20, 20) so all candidate rows are visible. */
    {
        static const float tab[7][4] = {
            {0.5f, 0.5f, 10.5f, 0.5f}, {10.5f, 0.5f, 0.5f, 0.5f}, {0, 0.5f, 10, 0.5f},
            {0, 0, 10, 0},             {0.5f, 0.5f, 0.5f, 5.5f},  {0.5f, 0.5f, 5.5f, 5.5f},
            {0.5f, 0.5f, 5.5f, 3.5f},
        };
        for (int k = 0; k < 7; k++) {
            hc_result r;
            hc_res_init(&r, "H29-table-%d", k);
            long fails = 0;
            int ex = seg_case(&r, tab[k][0] + 20, tab[k][1] + 20, tab[k][2] + 20, tab[k][3] + 20,
                              &fails);
            hc_extra(&r, "\"exact\":%s", ex ? "true" : "false");
            /* rows 2 and 3 have endpoints on pixel edges/corners: latitude, reported only */
            if (k != 2 && k != 3) hc_quality(&r, ex);
            hc_no_error(&r);
            report(&r);
        }
    }

    /* --- (0,0)->(10,0) at the origin: at most 11 fragments, rows -1 (invisible) or 0. */
    {
        hc_result r;
        hc_res_init(&r, "H29-boundary-row");
        int tot = 0, rowtot = 0, badrow = 0;
        for (int t = 0; t < 2; t++) {
            float oy = t ? 20.0f : 0.0f;
            hc_clear(0, 0, 0, 0, 1);
            draw_seg(0 + 20.0f * t, oy, 10 + 20.0f * t, oy);
            read_cov(cov);
            int n = 0;
            for (int i = 0; i < HC_N; i++)
                if (cov[i]) {
                    n++;
                    int y = i / HC_W;
                    if (y != (int)oy && y != (int)oy - 1) badrow++;
                }
            if (t == 0) rowtot = n;
            else tot = n;
        }
        hc_extra(&r, "\"origin_visible\":%d,\"translated\":%d,\"bad_rows\":%d", rowtot, tot, badrow);
        hc_must(&r, rowtot <= 11 && tot <= 11, "more than 11 fragments");
        hc_must(&r, badrow == 0, "fragment outside rows -1/0");
        hc_no_error(&r);
        report(&r);
    }

    /* --- random segments per endpoint category. */
    static const char *kinds[4] = {"anywhere", "centres", "corners", "quarters"};
    for (int kind = 0; kind < 4; kind++) {
        hc_result r;
        hc_res_init(&r, "H29-random-%s", kinds[kind]);
        hc_rng_state = 0xABCD0000u + (unsigned)kind;
        long fails = 0;
        int nseg = 0, nex = 0;
        while (nseg < 300) {
            float ax = rnd_coord(kind), ay = rnd_coord(kind), bx = rnd_coord(kind),
                  by = rnd_coord(kind);
            if (nseg % 3 == 1) by = ay + (float)((hc_rand01() - 0.5) * 6); /* flat */
            if (nseg % 3 == 2) bx = ax + (float)((hc_rand01() - 0.5) * 6); /* steep */
            if (kind == 1 || kind == 2) {
                bx = (float)(kind == 1 ? floor(bx) + 0.5 : floor(bx));
                by = (float)(kind == 1 ? floor(by) + 0.5 : floor(by));
            }
            if (bx < 3 || bx > 61 || by < 3 || by > 61) continue;
            if (hypot(bx - ax, by - ay) < 1.5) continue;
            nex += seg_case(&r, ax, ay, bx, by, &fails);
            nseg++;
        }
        hc_extra(&r, "\"segments\":%d,\"rule_failures\":%ld,\"exact_pct\":%.2f", nseg, fails,
                 100.0 * nex / nseg);
        hc_quality(&r, kind == 1 ? nex == nseg : 1);
        hc_no_error(&r);
        report(&r);
    }

    /* --- rule 4: strips. */
    {
        hc_result r;
        hc_res_init(&r, "H29-strip-join-table");
        float v[8] = {0.5f, 0.5f, 5.5f, 0.5f, 5.5f, 0.5f, 10.5f, 0.5f};
        count_segs(v, 2, cnt);
        long bad = 0;
        for (int i = 0; i < HC_N; i++) {
            int x = i % HC_W, y = i / HC_W;
            int want = (y == 0 && x <= 9) ? 1 : 0;
            if (cnt[i] != want) bad++;
        }
        hc_extra(&r, "\"bad_pixels\":%ld", bad);
        hc_must(&r, bad == 0, "strip (0.5,0.5)-(5.5,0.5)-(10.5,0.5) not exactly x=0..9 once");
        /* The strip drawn as one primitive gives the same set. */
        hc_clear(0, 0, 0, 0, 1);
        glBegin(GL_LINE_STRIP);
        glVertex2f(0.5f, 0.5f);
        glVertex2f(5.5f, 0.5f);
        glVertex2f(10.5f, 0.5f);
        glEnd();
        read_cov(cov);
        long diff = 0;
        for (int i = 0; i < HC_N; i++) diff += cov[i] != (cnt[i] > 0);
        hc_extra(&r, "\"strip_vs_segments\":%ld", diff);
        hc_must(&r, diff == 0, "GL_LINE_STRIP differs from its segments");
        hc_no_error(&r);
        report(&r);
    }
    for (int kind = 0; kind < 4; kind++) {
        hc_result r;
        hc_res_init(&r, "H29-strip-join-%s", kinds[kind]);
        hc_rng_state = 0x5151u + (unsigned)kind;
        long dup = 0, omit = 0, span_bad = 0, whole_diff = 0;
        int nstrips = 0;
        while (nstrips < 60) {
            /* Three vertices with the same major axis and direction; dir: 0 +x, 1 -x, 2 +y, 3 -y */
            int dir = nstrips % 4;
            float p[3][2];
            double m0 = 4 + 20 * hc_rand01();
            double l1 = 4 + 14 * hc_rand01(), l2 = 4 + 14 * hc_rand01();
            double mn[3] = {6 + 52 * hc_rand01(), 0, 0};
            mn[1] = mn[0] + (hc_rand01() - 0.5) * 0.9 * 2 * l1 * 0.9;
            mn[2] = mn[1] + (hc_rand01() - 0.5) * 0.9 * 2 * l2 * 0.9;
            double mj[3] = {m0, m0 + l1, m0 + l1 + l2};
            int bad = 0;
            for (int k = 0; k < 3; k++) {
                double M = mj[k], N = mn[k];
                if (dir == 1 || dir == 3) M = 64 - M;
                if (N < 3 || N > 61) bad = 1;
                float fm, fn;
                if (kind == 1) { fm = (float)(floor(M) + 0.5); fn = (float)(floor(N) + 0.5); }
                else if (kind == 2) { fm = (float)floor(M); fn = (float)floor(N); }
                else if (kind == 3) { fm = (float)(floor(M * 4) / 4); fn = (float)(floor(N * 4) / 4); }
                else { fm = (float)M; fn = (float)N; }
                if (dir < 2) { p[k][0] = fm; p[k][1] = fn; }
                else { p[k][0] = fn; p[k][1] = fm; }
            }
            if (bad) continue;
            /* same major axis for both segments, strictly */
            int xm1 = fabs(p[1][0] - p[0][0]) > fabs(p[1][1] - p[0][1]);
            int xm2 = fabs(p[2][0] - p[1][0]) > fabs(p[2][1] - p[1][1]);
            if (xm1 != (dir < 2) || xm2 != (dir < 2)) continue;
            float v[8] = {p[0][0], p[0][1], p[1][0], p[1][1], p[1][0], p[1][1], p[2][0], p[2][1]};
            count_segs(v, 2, cnt);
            int xmaj = dir < 2;
            int per[HC_W];
            memset(per, 0, sizeof per);
            int lo = HC_W, hi = -1;
            for (int i = 0; i < HC_N; i++) {
                if (cnt[i] > 1) dup++;
                if (!cnt[i]) continue;
                int k = xmaj ? i % HC_W : i / HC_W;
                per[k] += cnt[i];
                if (k < lo) lo = k;
                if (k > hi) hi = k;
            }
            int jm = (int)floor(xmaj ? p[1][0] : p[1][1]);
            for (int k = jm - 2; k <= jm + 2; k++)
                if (k >= 0 && k < HC_W && per[k] != 1) omit++;
            for (int k = lo; k <= hi; k++)
                if (per[k] != 1) span_bad++;
            hc_clear(0, 0, 0, 0, 1);
            glBegin(GL_LINE_STRIP);
            for (int k = 0; k < 3; k++) glVertex2f(p[k][0], p[k][1]);
            glEnd();
            read_cov(cov);
            for (int i = 0; i < HC_N; i++) whole_diff += cov[i] != (cnt[i] > 0);
            nstrips++;
        }
        hc_extra(&r, "\"strips\":%d,\"duplicates\":%ld,\"join_columns_not_one\":%ld,"
                 "\"span_columns_not_one\":%ld,\"strip_vs_segments\":%ld",
                 nstrips, dup, omit, span_bad, whole_diff);
        hc_must(&r, dup == 0, "duplicate fragment at a join");
        hc_must(&r, omit == 0, "omitted or doubled column at a join");
        hc_quality(&r, span_bad == 0 && whole_diff == 0);
        hc_no_error(&r);
        report(&r);
    }

    /* --- wide lines. */
    {
        hc_result r;
        hc_res_init(&r, "H29-width-1.4-equals-1");
        hc_rng_state = 0x1414u;
        long diff = 0;
        for (int k = 0; k < 60; k++) {
            float ax = rnd_coord(k % 4), ay = rnd_coord(k % 4), bx = rnd_coord(k % 4),
                  by = rnd_coord(k % 4);
            glLineWidth(1.0f);
            hc_clear(0, 0, 0, 0, 1);
            draw_seg(ax, ay, bx, by);
            read_cov(ref);
            glLineWidth(1.4f);
            hc_clear(0, 0, 0, 0, 1);
            draw_seg(ax, ay, bx, by);
            read_cov(cov);
            for (int i = 0; i < HC_N; i++) diff += cov[i] != ref[i];
        }
        glLineWidth(1.0f);
        hc_extra(&r, "\"pixels_differing\":%ld", diff);
        hc_must(&r, diff == 0, "width 1.4 differs from width 1");
        hc_no_error(&r);
        report(&r);
    }
    {
        hc_result r;
        hc_res_init(&r, "H29-width-1.6-is-2");
        hc_rng_state = 0x1616u;
        long bad_cols = 0, gaps = 0, inexact = 0;
        int nseg = 0;
        while (nseg < 80) {
            float ax = rnd_coord(nseg % 4), ay = rnd_coord(nseg % 4);
            float bx = rnd_coord(nseg % 4), by = rnd_coord(nseg % 4);
            int xmaj = fabs(bx - ax) > fabs(by - ay);
            if (fabs(fabs(bx - ax) - fabs(by - ay)) < 0.5) continue; /* keep the axis clear */
            if (hypot(bx - ax, by - ay) < 3) continue;
            glLineWidth(1.6f);
            hc_clear(0, 0, 0, 0, 1);
            draw_seg(ax, ay, bx, by);
            glLineWidth(1.0f);
            read_cov(cov);
            /* per major index: the set of minor indices */
            int lo = HC_W, hi = -1;
            for (int k = 0; k < HC_W; k++) {
                int n = 0, mn = HC_W, mx = -1;
                for (int j = 0; j < HC_W; j++) {
                    int i = xmaj ? j * HC_W + k : k * HC_W + j;
                    if (cov[i]) {
                        n++;
                        if (j < mn) mn = j;
                        if (j > mx) mx = j;
                    }
                }
                if (!n) continue;
                if (k < lo) lo = k;
                if (k > hi) hi = k;
                if (n != 2 || mx - mn != 1) bad_cols++;
            }
            for (int k = lo; k <= hi; k++) {
                int n = 0;
                for (int j = 0; j < HC_W; j++) n += cov[xmaj ? j * HC_W + k : k * HC_W + j];
                if (!n) gaps++;
            }
            /* 3.4.2: rasterize the segment offset by -(w-1)/2 = -0.5 in the minor direction
             * and replicate each fragment w = 2 times upward (rightward). */
            double sax = ax, say = ay, sbx = bx, sby = by;
            if (xmaj) { say -= 0.5; sby -= 0.5; }
            else { sax -= 0.5; sbx -= 0.5; }
            de_map(sax, say, sbx, sby, ref);
            memset(ideal, 0, HC_N);
            for (int i = 0; i < HC_N; i++)
                if (ref[i]) {
                    ideal[i] = 1;
                    int j = xmaj ? i + HC_W : i + 1;
                    if (j < HC_N) ideal[j] = 1;
                }
            for (int i = 0; i < HC_N; i++)
                if (ideal[i] != cov[i]) {
                    inexact++;
                    break;
                }
            nseg++;
        }
        float w = 0;
        glLineWidth(1.6f);
        glGetFloatv(GL_LINE_WIDTH, &w);
        glLineWidth(1.0f);
        hc_extra(&r, "\"segments\":%d,\"columns_not_2\":%ld,\"gaps\":%ld,\"inexact_segments\":%ld,"
                 "\"GL_LINE_WIDTH\":%g", nseg, bad_cols, gaps, inexact, w);
        hc_must(&r, bad_cols == 0, "a column without exactly 2 adjacent fragments");
        hc_must(&r, gaps == 0, "gap in a width-2 line");
        hc_quality(&r, inexact == 0);
        hc_no_error(&r);
        report(&r);
    }
    {
        /* Width 2, horizontal at y = 20.3 and vertical at x = 40.3: 3.4.2 rasterizes the
         * segment moved by -(w-1)/2 = -0.5 (y = 19.8 -> row 19) and adds the next row up, so
         * rows 19..20 (columns 39..40), x 10..29 (y 10..29). */
        hc_result r;
        hc_res_init(&r, "H29-width-2-offset");
        glLineWidth(2.0f);
        hc_clear(0, 0, 0, 0, 1);
        draw_seg(10.5f, 20.3f, 30.5f, 20.3f);
        draw_seg(40.3f, 10.5f, 40.3f, 30.5f);
        glLineWidth(1.0f);
        read_cov(cov);
        long bad = 0;
        int rows[2] = {-1, -1}, cols[2] = {-1, -1};
        for (int i = 0; i < HC_N; i++) {
            int x = i % HC_W, y = i / HC_W;
            int want = (x >= 10 && x <= 29 && y >= 19 && y <= 20) ||
                       (x >= 39 && x <= 40 && y >= 10 && y <= 29);
            bad += cov[i] != want;
            if (cov[i] && x == 20) rows[rows[0] < 0 ? 0 : 1] = y;
            if (cov[i] && y == 20 && x > 35) cols[cols[0] < 0 ? 0 : 1] = x;
        }
        hc_extra(&r, "\"bad_pixels\":%ld,\"rows_at_x20\":[%d,%d],\"cols_at_y20\":[%d,%d]", bad,
                 rows[0], rows[1], cols[0], cols[1]);
        hc_quality(&r, bad == 0);
        hc_no_error(&r);
        report(&r);
    }
    {
        hc_result r;
        hc_res_init(&r, "H29-width-3-centres");
        glLineWidth(3.0f);
        hc_clear(0, 0, 0, 0, 1);
        draw_seg(10.5f, 20.5f, 30.5f, 20.5f);  /* rows 19..21, x 10..29 */
        draw_seg(40.5f, 10.5f, 40.5f, 30.5f);  /* cols 39..41, y 10..29 */
        glLineWidth(1.0f);
        read_cov(cov);
        long bad = 0;
        for (int i = 0; i < HC_N; i++) {
            int x = i % HC_W, y = i / HC_W;
            int want = (x >= 10 && x <= 29 && y >= 19 && y <= 21) ||
                       (x >= 39 && x <= 41 && y >= 10 && y <= 29);
            bad += cov[i] != want;
        }
        hc_extra(&r, "\"bad_pixels\":%ld", bad);
        hc_quality(&r, bad == 0);
        hc_no_error(&r);
        report(&r);
    }
    {
        hc_result r;
        hc_res_init(&r, "H29-width-errors");
        glLineWidth(2.0f);
        hc_drain_errors();
        glLineWidth(0.0f);
        GLenum e0 = glGetError();
        glLineWidth(-1.0f);
        GLenum e1 = glGetError();
        float w = 0;
        glGetFloatv(GL_LINE_WIDTH, &w);
        float rng[2] = {0, 0};
        glGetFloatv(GL_ALIASED_LINE_WIDTH_RANGE, rng);
        hc_extra(&r, "\"err0\":\"0x%04x\",\"errneg\":\"0x%04x\",\"width_after\":%g,"
                 "\"aliased_range\":[%g,%g]", e0, e1, w, rng[0], rng[1]);
        hc_must(&r, e0 == GL_INVALID_VALUE, "glLineWidth(0) not GL_INVALID_VALUE");
        hc_must(&r, e1 == GL_INVALID_VALUE, "glLineWidth(-1) not GL_INVALID_VALUE");
        hc_must(&r, w == 2.0f, "GL_LINE_WIDTH changed by an erroneous call");
        glLineWidth(1.0f);
        hc_no_error(&r);
        report(&r);
    }

    /* --- line loop closing: square with pixel-centre corners, outline exactly once. */
    {
        hc_result r;
        hc_res_init(&r, "H29-loop-closes");
        hc_clear(0, 0, 0, 0, 1);
        glBegin(GL_LINE_LOOP);
        glVertex2f(10.5f, 10.5f);
        glVertex2f(30.5f, 10.5f);
        glVertex2f(30.5f, 30.5f);
        glVertex2f(10.5f, 30.5f);
        glEnd();
        read_cov(cov);
        int closing = 0;
        for (int y = 12; y <= 29; y++) closing += cov[y * HC_W + 10];
        long bad = 0;
        for (int i = 0; i < HC_N; i++) {
            int x = i % HC_W, y = i / HC_W;
            int want = ((y == 10 || y == 30) && x >= 10 && x <= 30) ||
                       ((x == 10 || x == 30) && y >= 10 && y <= 30);
            bad += cov[i] != want;
        }
        /* Per-edge hit counts: each edge of the loop drawn alone. */
        float v[16] = {10.5f, 10.5f, 30.5f, 10.5f, 30.5f, 10.5f, 30.5f, 30.5f,
                       30.5f, 30.5f, 10.5f, 30.5f, 10.5f, 30.5f, 10.5f, 10.5f};
        glClearColor(0, 0, 0, 0);
        unsigned short c4[HC_N];
        memset(c4, 0, sizeof c4);
        for (int k = 0; k < 4; k++) {
            hc_clear(0, 0, 0, 0, 1);
            draw_seg(v[4 * k], v[4 * k + 1], v[4 * k + 2], v[4 * k + 3]);
            read_cov(ref);
            for (int i = 0; i < HC_N; i++) c4[i] += ref[i];
        }
        long multi = 0;
        for (int i = 0; i < HC_N; i++) multi += c4[i] > 1;
        hc_extra(&r, "\"closing_edge_pixels\":%d,\"of\":18,\"outline_mismatch\":%ld,"
                 "\"edge_overlaps\":%ld", closing, bad, multi);
        hc_must(&r, closing == 18, "closing edge of GL_LINE_LOOP missing");
        hc_quality(&r, bad == 0 && multi == 0);
        hc_no_error(&r);
        report(&r);
    }
    return hc_end();
}
