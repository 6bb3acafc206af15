/* H31: non-antialiased points (3.3, 3.3.1, 2.12), pixel ortho.
 * Size rounds to the nearest integer (0 -> 1). Odd width w: centre (floor(x) + 0.5,
 * floor(y) + 0.5), fragments floor(x) - (w-1)/2 .. floor(x) + (w-1)/2. Even w: centre
 * (floor(x + 0.5), floor(y + 0.5)) = (cx, cy), fragments cx - w/2 .. cx + w/2 - 1.
 * A point is drawn only if its vertex lies in the clip volume (-w <= x, y, z <= w).
 * [MUST] (a) size 1 truncation, (b) size 2 centring, (c) size 3, (d) 2.4 -> 2, 2.6 -> 3,
 *        0.3 -> 1 (exactly 2.5 is a tie: recorded), glPointSize(0) / (-1) give
 *        GL_INVALID_VALUE and leave GL_POINT_SIZE alone, (e) wide point with its centre
 *        outside the view volume is discarded, inside (and exactly on the boundary) it is
 *        drawn and cut by the window, (g) a size above GL_ALIASED_POINT_SIZE_RANGE is clamped
 *        (same fragments as the maximum size), no error.
 * (f) smooth points are not tested here. */
#include "harness.h"

static unsigned char img[HC_N * 4];

static void read_cov(unsigned char *cov) {
    hc_read_rgba(img);
    hc_coverage(img, cov);
}

/* Ideal fragment rectangle [x0, x1] x [y0, y1] of a point of integer width w at (x, y). */
static void point_rect(double x, double y, int w, int *x0, int *x1, int *y0, int *y1) {
    if (w % 2) {
        int fx = (int)floor(x), fy = (int)floor(y);
        *x0 = fx - (w - 1) / 2;
        *x1 = fx + (w - 1) / 2;
        *y0 = fy - (w - 1) / 2;
        *y1 = fy + (w - 1) / 2;
    } else {
        int cx = (int)floor(x + 0.5), cy = (int)floor(y + 0.5);
        *x0 = cx - w / 2;
        *x1 = cx + w / 2 - 1;
        *y0 = cy - w / 2;
        *y1 = cy + w / 2 - 1;
    }
}

static void rect_map(unsigned char *map, int x0, int x1, int y0, int y1) {
    for (int y = y0; y <= y1; y++)
        for (int x = x0; x <= x1; x++)
            if (x >= 0 && y >= 0 && x < HC_W && y < HC_H) map[y * HC_W + x] = 1;
}

static void draw_point(float size, float x, float y) {
    glPointSize(size);
    glBegin(GL_POINTS);
    glVertex2f(x, y);
    glEnd();
}

/* Draw one point alone and compare with the ideal rectangle for width w. */
static long point_case(float size, float x, float y, int w, int *produced) {
    static unsigned char cov[HC_N], want[HC_N];
    hc_clear(0, 0, 0, 0, 1);
    draw_point(size, x, y);
    glPointSize(1);
    read_cov(cov);
    memset(want, 0, HC_N);
    int x0, x1, y0, y1;
    point_rect(x, y, w, &x0, &x1, &y0, &y1);
    rect_map(want, x0, x1, y0, y1);
    long d = 0;
    int n = 0;
    for (int i = 0; i < HC_N; i++) {
        d += cov[i] != want[i];
        n += cov[i];
    }
    if (produced) *produced = n;
    return d;
}

static void simple(const char *name, float size, float x, float y, int w) {
    hc_result r;
    hc_res_init(&r, "%s", name);
    int n = 0;
    long d = point_case(size, x, y, w, &n);
    hc_extra(&r, "\"size\":%g,\"at\":[%g,%g],\"expect_w\":%d,\"mismatch\":%ld,\"produced\":%d", size,
             x, y, w, d, n);
    hc_must(&r, d == 0, "point fragment set differs");
    hc_no_error(&r);
    report(&r);
}

int main(void) {
    hc_begin();
    glColor4ub(255, 255, 255, 255);

    simple("H31-a-size1-3.7,3.2", 1, 3.7f, 3.2f, 1);
    simple("H31-b-size2-3.0", 2, 3.0f, 3.0f, 2);
    simple("H31-b-size2-3.4", 2, 3.4f, 3.4f, 2);
    simple("H31-b-size2-3.6", 2, 3.6f, 3.6f, 2);
    simple("H31-c-size3-3.6", 3, 3.6f, 3.6f, 3);
    simple("H31-d-size2.4", 2.4f, 20.3f, 20.7f, 2);
    simple("H31-d-size2.6", 2.6f, 20.3f, 20.7f, 3);
    simple("H31-d-size0.3", 0.3f, 20.3f, 20.7f, 1);
    simple("H31-size4-30.5", 4, 30.5f, 30.5f, 4);
    simple("H31-size5-30.2", 5, 30.2f, 30.9f, 5);
    simple("H31-size6-30.49", 6, 30.49f, 30.51f, 6);

    /* A sweep: every size 1..12 at sub-pixel positions (the formulas above, exactly). */
    {
        hc_result r;
        hc_res_init(&r, "H31-sweep-sizes-positions");
        long bad = 0, cases = 0;
        hc_rng_state = 0x9031u;
        for (int w = 1; w <= 12; w++)
            for (int k = 0; k < 20; k++) {
                float x = (float)(20 + 24 * hc_rand01()), y = (float)(20 + 24 * hc_rand01());
                if (k < 4) { x = (float)(floor(x) + 0.25 * k); y = (float)(floor(y) + 0.25 * k + 0.1); }
                /* Window coordinates are snapped to the subpixel grid: random positions
                 * within 2^-SUBPIXEL_BITS of the rounding boundary (integers for odd sizes,
                 * half-integers for even ones) are skipped; exact quarters are kept. */
                double tau = ldexp(1.0, -hc_subpixel_bits), off = (w % 2) ? 0 : 0.5;
                double fx = x + off - floor(x + off), fy = y + off - floor(y + off);
                if (k >= 4 && (fmin(fx, 1 - fx) < tau || fmin(fy, 1 - fy) < tau)) continue;
                if (point_case((float)w, x, y, w, NULL) != 0) {
                    if (bad < 4) hc_extra(&r, "\"bad%ld\":[%d,%.9g,%.9g]", bad, w, x, y);
                    bad++;
                }
                cases++;
            }
        hc_extra(&r, "\"cases\":%ld,\"wrong\":%ld", cases, bad);
        hc_must(&r, bad == 0, "sweep: point fragment set differs");
        hc_no_error(&r);
        report(&r);
    }

    /* (d) the 2.5 tie: record which way it rounds (2 or 3). */
    {
        hc_result r;
        hc_res_init(&r, "H31-d-size2.5-tie");
        int n = 0;
        long d2 = point_case(2.5f, 20.3f, 20.7f, 2, &n);
        long d3 = point_case(2.5f, 20.3f, 20.7f, 3, NULL);
        hc_extra(&r, "\"as_2\":%s,\"as_3\":%s,\"produced\":%d", d2 == 0 ? "true" : "false",
                 d3 == 0 ? "true" : "false", n);
        hc_must(&r, d2 == 0 || d3 == 0, "size 2.5 is neither width 2 nor width 3");
        hc_no_error(&r);
        report(&r);
    }
    /* (d) errors. */
    {
        hc_result r;
        hc_res_init(&r, "H31-d-size-errors");
        glPointSize(3.0f);
        hc_drain_errors();
        glPointSize(0.0f);
        GLenum e0 = glGetError();
        glPointSize(-1.0f);
        GLenum e1 = glGetError();
        float s = 0;
        glGetFloatv(GL_POINT_SIZE, &s);
        hc_extra(&r, "\"err0\":\"0x%04x\",\"errneg\":\"0x%04x\",\"size_after\":%g", e0, e1, s);
        hc_must(&r, e0 == GL_INVALID_VALUE, "glPointSize(0) not GL_INVALID_VALUE");
        hc_must(&r, e1 == GL_INVALID_VALUE, "glPointSize(-1) not GL_INVALID_VALUE");
        hc_must(&r, s == 3.0f, "GL_POINT_SIZE changed by an erroneous call");
        glPointSize(1.0f);
        hc_no_error(&r);
        report(&r);
    }

    /* (e) clipping of wide points by their centre. */
    {
        hc_result r;
        hc_res_init(&r, "H31-e-wide-point-clipping");
        static unsigned char cov[HC_N], want[HC_N];
        struct {
            float x, y;
            int drawn;
        } pts[6] = {
            {-0.5f, 20.5f, 0}, /* x_c < -w: discarded although columns 0..3 would overlap */
            {0.5f, 20.5f, 1},  /* inside: columns -4..4, visible 0..4 */
            {0.0f, 40.5f, 1},  /* exactly on the left plane (x_c = -w): inside */
            {64.5f, 30.5f, 0}, /* right of the window */
            {64.0f, 10.5f, 1}, /* exactly on the right plane */
            {30.5f, 64.25f, 0} /* above the top */
        };
        long bad = 0;
        for (int k = 0; k < 6; k++) {
            hc_clear(0, 0, 0, 0, 1);
            draw_point(9, pts[k].x, pts[k].y);
            read_cov(cov);
            memset(want, 0, HC_N);
            if (pts[k].drawn) {
                int x0, x1, y0, y1;
                point_rect(pts[k].x, pts[k].y, 9, &x0, &x1, &y0, &y1);
                rect_map(want, x0, x1, y0, y1);
            }
            long d = 0;
            int n = 0;
            for (int i = 0; i < HC_N; i++) {
                d += cov[i] != want[i];
                n += cov[i];
            }
            hc_extra(&r, "\"p%d\":[%g,%g,%d,%ld]", k, pts[k].x, pts[k].y, n, d);
            bad += d != 0;
        }
        glPointSize(1);
        hc_must(&r, bad == 0, "wide point clipping");
        hc_no_error(&r);
        report(&r);
    }

    /* (g) size above the aliased maximum: clamped. Viewport 2048 x 2048 at (-1024, -1024)
     * with a matching ortho so that object = window coordinates; the point's centre is far
     * left of the window (inside the view volume) and only its right edge is visible, which
     * shows the clamped size. */
    {
        hc_result r;
        hc_res_init(&r, "H31-g-size-clamped");
        static unsigned char cov[HC_N], ref[HC_N], want[HC_N];
        float rng[2] = {0, 0};
        glGetFloatv(GL_ALIASED_POINT_SIZE_RANGE, rng);
        int maxw = (int)floor(rng[1] + 0.5);
        GLint vpmax[2] = {0, 0};
        glGetIntegerv(GL_MAX_VIEWPORT_DIMS, vpmax);
        hc_extra(&r, "\"aliased_range\":[%g,%g],\"max_viewport\":[%d,%d]", rng[0], rng[1], vpmax[0],
                 vpmax[1]);
        glViewport(-1024, -1024, 2048, 2048);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glOrtho(-1024, 1024, -1024, 1024, -1, 1);
        glMatrixMode(GL_MODELVIEW);
        float px = (float)(-(maxw / 2) + 20) + 0.25f, py = 30.25f;
        hc_clear(0, 0, 0, 0, 1);
        draw_point(rng[1] * 4 + 100, px, py);
        hc_no_error(&r);
        read_cov(cov);
        hc_clear(0, 0, 0, 0, 1);
        draw_point(rng[1], px, py);
        read_cov(ref);
        glPointSize(1);
        hc_pixel_ortho();
        memset(want, 0, HC_N);
        int x0, x1, y0, y1;
        point_rect(px, py, maxw, &x0, &x1, &y0, &y1);
        rect_map(want, x0, x1, y0, y1);
        long dref = 0, dwant = 0;
        int n = 0;
        for (int i = 0; i < HC_N; i++) {
            dref += cov[i] != ref[i];
            dwant += cov[i] != want[i];
            n += cov[i];
        }
        hc_extra(&r, "\"produced\":%d,\"vs_max_size\":%ld,\"vs_formula\":%ld", n, dref, dwant);
        hc_must(&r, dref == 0, "oversized point differs from a point of the maximum size");
        if (vpmax[0] >= 2048 && maxw < 2000) hc_must(&r, dwant == 0, "clamped size wrong");
        hc_no_error(&r);
        report(&r);
    }
    return hc_end();
}
