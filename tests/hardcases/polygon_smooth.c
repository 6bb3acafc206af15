/* GL_POLYGON_SMOOTH (3.5.6): an antialiased polygon produces a fragment for every pixel whose
 * square meets it, with the covered area of the square as coverage, which multiplies alpha
 * (3.11 / 4.1). Pixel ortho, every vertex on the 1/256 grid, so snapped and ideal polygons are
 * the same and the oracle is exact: the area of each unit pixel square clipped by the convex
 * polygon, computed here in f64 (Sutherland-Hodgman, error ~1e-15; the oracle's total over
 * the window is checked against the shoelace area).
 *
 * For each polygon (a triangle, a quad as GL_QUADS, a 7-gon as GL_POLYGON in both windings,
 * a triangle inside one pixel):
 * [MUST] hits: drawn with glBlendFunc(GL_ONE, GL_ONE) and color (1/255, 0, 0, 1), R counts
 *        the fragments per pixel (color is not multiplied by coverage): exactly 1 where the
 *        oracle area > 1e-9, exactly 0 where it is 0 (nothing outside is touched, no pixel
 *        twice, so interior fan diagonals give no double fragments or holes);
 * [MUST] alpha: without blending, color (1,1,1,1): every pixel's alpha within 1 of
 *        255 * area (8-bit rounding of the coverage product is 0.5, plus f32 slack), squares
 *        wholly inside the polygon exactly 255, and the alpha sum / 255 within
 *        0.5/255 * (partial pixels) + 0.01 of the polygon's area.
 * Clipped: a triangle, the quad and the 7-gon cut by a user plane x <= 30.3 (new vertices off the grid, snapped):
 *        hits <= 1 everywhere and 1 where the oracle area > 0.02, alpha sum within
 *        0.5/255 * (partial pixels) + 0.25 of the area (the new vertices snap to the grid).
 * Seams: the quad drawn as two GL_TRIANGLES (two polygons) with the front-to-back technique
 *        glBlendFunc(GL_SRC_ALPHA_SATURATE, GL_ONE) on a cleared (0,0,0,0) buffer: every pixel
 *        wholly inside the quad has R, G, B, A >= 253 (each triangle's 8-bit coverage rounds
 *        by 0.5 LSB, the saturate factor once more), and the alpha sum matches the quad area
 *        as before ([MUST]). Without blending the same two triangles leave the diagonal at
 *        partial alpha (recorded: "seam_min_alpha_plain").
 * Mesa's llvmpipe ignores GL_POLYGON_SMOOTH (aliased), so Mesa fails the coverage criteria;
 * its lines are printed for reference only. */
#include "harness.h"

static unsigned char img[HC_N * 4];

typedef struct {
    double x, y;
} pt;

/* Area of the unit square at (px, py) inside the convex polygon v (either winding). */
static double square_area(const pt *v, int n, int px, int py) {
    double s = 0;
    for (int i = 0; i < n; i++) s += v[i].x * v[(i + 1) % n].y - v[(i + 1) % n].x * v[i].y;
    double sg = s > 0 ? 1 : -1;
    pt a[64], b[64];
    int na = 4;
    a[0] = (pt){px, py}, a[1] = (pt){px + 1, py}, a[2] = (pt){px + 1, py + 1}, a[3] = (pt){px, py + 1};
    for (int e = 0; e < n && na >= 3; e++) {
        pt p0 = v[e], p1 = v[(e + 1) % n];
        int nb = 0;
        for (int i = 0; i < na; i++) {
            pt p = a[i], q = a[(i + 1) % na];
            double fp = sg * ((p1.x - p0.x) * (p.y - p0.y) - (p1.y - p0.y) * (p.x - p0.x));
            double fq = sg * ((p1.x - p0.x) * (q.y - p0.y) - (p1.y - p0.y) * (q.x - p0.x));
            if (fp >= 0) b[nb++] = p;
            if ((fp >= 0) != (fq >= 0)) {
                double t = fp / (fp - fq);
                b[nb++] = (pt){p.x + t * (q.x - p.x), p.y + t * (q.y - p.y)};
            }
        }
        memcpy(a, b, sizeof(pt) * nb);
        na = nb;
    }
    if (na < 3) return 0;
    double ar = 0;
    for (int i = 0; i < na; i++) ar += a[i].x * a[(i + 1) % na].y - a[(i + 1) % na].x * a[i].y;
    return fabs(ar) / 2;
}

static double poly_area(const pt *v, int n) {
    double s = 0;
    for (int i = 0; i < n; i++) s += v[i].x * v[(i + 1) % n].y - v[(i + 1) % n].x * v[i].y;
    return fabs(s) / 2;
}

static void draw(GLenum mode, const pt *v, int n) {
    glBegin(mode);
    for (int i = 0; i < n; i++) glVertex2d(v[i].x, v[i].y);
    glEnd();
}

/* v cut by x <= c (the inside part, in order). */
static int clip_x(const pt *v, int n, double c, pt *out) {
    int m = 0;
    for (int i = 0; i < n; i++) {
        pt a = v[i], b = v[(i + 1) % n];
        int ia = a.x <= c, ib = b.x <= c;
        if (ia) out[m++] = a;
        if (ia != ib) {
            pt in = ia ? a : b, o = ia ? b : a;
            double t = (c - in.x) / (o.x - in.x);
            out[m++] = (pt){c, in.y + t * (o.y - in.y)};
        }
    }
    return m;
}

static double grid(double a) { return floor(a * 256 + 0.5) / 256; }

/* Hit counts and alpha of polygon v drawn with `mode`, against the oracle `ov` (the polygon
 * the implementation should rasterize; the same as v unless clipped). */
static void check(hc_result *r, GLenum mode, const pt *v, int n, const pt *ov, int on, int clipped) {
    static double area[HC_N];
    double oracle_sum = 0;
    for (int y = 0; y < HC_H; y++)
        for (int x = 0; x < HC_W; x++) oracle_sum += area[y * HC_W + x] = square_area(ov, on, x, y);
    double a_ref = poly_area(ov, on);
    hc_must(r, fabs(oracle_sum - a_ref) < 1e-9, "oracle self-check");

    /* Hits. */
    glEnable(GL_POLYGON_SMOOTH);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    glColor4ub(1, 0, 0, 255);
    hc_clear(0, 0, 0, 0, 1);
    draw(mode, v, n);
    glDisable(GL_BLEND);
    hc_read_rgba(img);
    long holes = 0, doubles = 0, outside = 0, partial = 0;
    for (int i = 0; i < HC_N; i++) {
        int h = img[4 * i];
        if (h > 1) doubles++;
        if (clipped) {
            if (area[i] > 0.02 && h == 0) holes++;
        } else {
            if (area[i] > 1e-9 && h != 1) holes += h == 0;
            if (area[i] == 0 && h != 0) outside++;
        }
        partial += area[i] > 0 && area[i] < 1;
    }
    /* Alpha. */
    glColor4f(1, 1, 1, 1);
    hc_clear(0, 0, 0, 0, 1);
    draw(mode, v, n);
    glDisable(GL_POLYGON_SMOOTH);
    hc_read_rgba(img);
    double sum = 0, max_err = 0;
    long inner_bad = 0, rgb_bad = 0;
    for (int i = 0; i < HC_N; i++) {
        int a = img[4 * i + 3];
        sum += a / 255.0;
        double e = fabs(a - 255 * area[i]);
        if (!clipped && e > max_err) max_err = e;
        if (!clipped && area[i] == 1.0 && a != 255) inner_bad++;
        if (a && (img[4 * i] != 255 || img[4 * i + 1] != 255 || img[4 * i + 2] != 255)) rgb_bad++;
    }
    /* 8-bit rounding: 0.5/255 per partial pixel. Clipped: the two new vertices also snap to
     * the 1/256 grid, each moving by <= 2^-9 sqrt 2 px, which changes the area by at most that
     * times half its two edges' lengths (< 90 px inside the window): 2 * 0.0028 * 45 < 0.25. */
    double tol = 0.5 / 255 * partial + (clipped ? 0.25 : 0.01);
    hc_extra(r, "\"area\":%.5f,\"alpha_sum\":%.5f,\"tol\":%.4f,\"partial_px\":%ld,\"holes\":%ld,\"double_hits\":%ld,"
                "\"outside_hits\":%ld,\"max_alpha_err_lsb\":%.3f,\"inner_not_255\":%ld",
             a_ref, sum, tol, partial, holes, doubles, outside, max_err, inner_bad);
    hc_must(r, holes == 0, "pixels meeting the polygon without a fragment");
    hc_must(r, doubles == 0, "pixels with two fragments");
    hc_must(r, outside == 0, "fragments outside the polygon");
    hc_must(r, fabs(sum - a_ref) <= tol, "coverage sum differs from the area");
    hc_must(r, max_err <= 1.0, "pixel alpha differs from its coverage");
    hc_must(r, inner_bad == 0, "interior pixel alpha not 255");
    hc_must(r, rgb_bad == 0, "coverage changed RGB");
}

int main(void) {
    hc_begin();
    pt tri[3] = {{5.25, 4.5}, {58.75, 12.125}, {22.5, 57.0}};
    pt quad[4] = {{8.5, 6.25}, {55.125, 10.75}, {50.0, 54.5}, {12.25, 47.0}};
    pt sept[7], sept_cw[7];
    for (int k = 0; k < 7; k++) {
        double t = 2 * M_PI * k / 7 + 0.3;
        sept[k] = (pt){grid(32.1 + 27 * cos(t)), grid(31.7 + 27 * sin(t))};
    }
    for (int k = 0; k < 7; k++) sept_cw[k] = sept[6 - k];
    pt tiny[3] = {{grid(10.2), grid(10.3)}, {grid(10.8), grid(10.4)}, {grid(10.5), grid(10.9)}};
    struct {
        const char *name;
        GLenum mode;
        const pt *v;
        int n;
    } cases[] = {
        {"PS-triangle", GL_TRIANGLES, tri, 3},
        {"PS-quad", GL_QUADS, quad, 4},
        {"PS-quad-as-polygon", GL_POLYGON, quad, 4},
        {"PS-7gon-ccw", GL_POLYGON, sept, 7},
        {"PS-7gon-cw", GL_POLYGON, sept_cw, 7},
        {"PS-tiny-triangle-in-one-pixel", GL_TRIANGLES, tiny, 3},
    };
    for (unsigned c = 0; c < sizeof cases / sizeof cases[0]; c++) {
        hc_result r;
        hc_res_init(&r, "%s", cases[c].name);
        check(&r, cases[c].mode, cases[c].v, cases[c].n, cases[c].v, cases[c].n, 0);
        hc_no_error(&r);
        report(&r);
    }
    for (int c = 0; c < 3; c++) {
        /* A triangle, a quad and the 7-gon cut by x <= 30.3: new vertices off the grid. */
        const pt *v = c == 0 ? tri : c == 1 ? quad : sept;
        int n = c == 0 ? 3 : c == 1 ? 4 : 7;
        GLenum mode = c == 0 ? GL_TRIANGLES : c == 1 ? GL_QUADS : GL_POLYGON;
        hc_result r;
        hc_res_init(&r, "PS-%s-clipped-by-user-plane", c == 0 ? "triangle" : c == 1 ? "quad" : "7gon");
        GLdouble eq[4] = {-1, 0, 0, 30.3};
        glClipPlane(GL_CLIP_PLANE0, eq);
        glEnable(GL_CLIP_PLANE0);
        pt ov[16];
        int on = clip_x(v, n, 30.3, ov);
        check(&r, mode, v, n, ov, on, 1);
        glDisable(GL_CLIP_PLANE0);
        hc_no_error(&r);
        report(&r);
    }
    {
        hc_result r;
        hc_res_init(&r, "PS-two-triangles-alpha-saturate");
        pt t1[3] = {quad[0], quad[1], quad[2]}, t2[3] = {quad[0], quad[2], quad[3]};
        /* Plain (no blending): the second triangle overwrites the diagonal's pixels. */
        glEnable(GL_POLYGON_SMOOTH);
        glColor4f(1, 1, 1, 1);
        hc_clear(0, 0, 0, 0, 1);
        draw(GL_TRIANGLES, t1, 3);
        draw(GL_TRIANGLES, t2, 3);
        hc_read_rgba(img);
        int plain_min = 255;
        for (int y = 0; y < HC_H; y++)
            for (int x = 0; x < HC_W; x++)
                if (square_area(quad, 4, x, y) == 1.0 && img[4 * (y * HC_W + x) + 3] < plain_min)
                    plain_min = img[4 * (y * HC_W + x) + 3];
        /* Front-to-back saturate. */
        glEnable(GL_BLEND);
        glBlendFunc(GL_SRC_ALPHA_SATURATE, GL_ONE);
        hc_clear(0, 0, 0, 0, 1);
        draw(GL_TRIANGLES, t1, 3);
        draw(GL_TRIANGLES, t2, 3);
        glDisable(GL_BLEND);
        glDisable(GL_POLYGON_SMOOTH);
        hc_read_rgba(img);
        int minc = 255;
        long inner = 0;
        double sum = 0;
        long partial = 0;
        for (int y = 0; y < HC_H; y++)
            for (int x = 0; x < HC_W; x++) {
                const unsigned char *p = img + 4 * (y * HC_W + x);
                double ar = square_area(quad, 4, x, y);
                sum += p[3] / 255.0;
                partial += ar > 0 && ar < 1;
                if (ar == 1.0) {
                    inner++;
                    for (int k = 0; k < 4; k++)
                        if (p[k] < minc) minc = p[k];
                }
            }
        double a_ref = poly_area(quad, 4), tol = 1.0 / 255 * partial + 0.01;
        hc_extra(&r, "\"inner_px\":%ld,\"inner_min_channel\":%d,\"seam_min_alpha_plain\":%d,\"area\":%.4f,"
                     "\"alpha_sum\":%.4f,\"tol\":%.4f",
                 inner, minc, plain_min, a_ref, sum, tol);
        hc_must(&r, minc >= 253, "seam visible with SRC_ALPHA_SATURATE");
        hc_must(&r, fabs(sum - a_ref) <= tol, "alpha sum differs from the quad area");
        hc_no_error(&r);
        report(&r);
    }
    return hc_end();
}
