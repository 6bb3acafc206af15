/* GL 1.4 point parameters (3.3) on every point path: GL_POINTS, polygons drawn with
 * glPolygonMode(GL_POINT), and polygon-mode points at vertices that clipping creates.
 *
 * Projection glOrtho(0, 64, 0, 64, -1, 100), modelview identity: window x, y = eye x, y and
 * the eye distance of a vertex is d = sqrt(x^2 + y^2 + z^2) of its object coordinates. The
 * derived size is size * sqrt(1 / (a + b d + c d^2)) clamped to [SIZE_MIN, SIZE_MAX]; without
 * multisampling it is the point's width, rounded to the nearest integer for aliased points
 * (3.3). Expected widths are computed here from that formula in f64; a vertex that clipping
 * creates gets its eye position by interpolating the eye positions of the clipped edge's ends
 * (the ortho projection is affine, so the clip-space parameter t equals the eye-space one; t
 * runs from the inside vertex towards the outside one).
 *
 * Each vertex's square is found in a window of +-6 pixels around its window position (the
 * vertices are >= 18 pixels apart and the widths <= 9) and must have exactly the expected
 * width and height and be full (count = w^2).
 * [MUST] (a) GL_POINTS, (b) GL_POLYGON_MODE GL_POINT triangle and polygon, the same image as
 *        GL_POINTS at those vertices (Mesa too), (c) the same with SIZE_MIN /
 *        SIZE_MAX clamping, (d) that triangle cut by a user plane x <= 32.3 (2 new vertices),
 *        (e) cut by the near plane (eye z = 1; 2 new vertices), (f) GL_POINT_SMOOTH in
 *        polygon mode POINT: the alpha sum around each vertex is the disc area of the
 *        (unrounded) derived size, pi (s/2)^2, within 0.02 pi (s/2)^2 + 0.2 (8-bit alpha
 *        rounding, at most 0.5/255 over ~100 pixels, is < 0.2; the disc integration error is
 *        far below 1%), and differs from the area of the plain size by more than that.
 * Recorded: (g) GL_POINT_FADE_THRESHOLD_SIZE above the derived size, which has no effect
 *        without multisampling (3.3); softgl draws the same image, Mesa's value is printed.
 * Mesa: llvmpipe computes the size per vertex in the vertex stage and interpolates it at
 * clip-created vertices (instead of the eye position), so (d)/(e) can differ there by
 * rounding; its smooth points are not area-weighted, so (f) differs too. */
#include "harness.h"

static unsigned char img[HC_N * 4];

/* Attenuation and clamps of the current case. */
static double att[3], smin, smax, psize;

typedef struct {
    double x, y, z;
} v3;

static v3 A = {12.3, 12.6, -10.0}, B = {50.2, 14.4, -60.0}, C = {20.7, 51.3, -30.0};

static double derived(v3 p) {
    double d = sqrt(p.x * p.x + p.y * p.y + p.z * p.z);
    double s = psize * sqrt(1.0 / (att[0] + att[1] * d + att[2] * d * d));
    return fmin(fmax(s, smin), smax);
}

static int width_of(double s) {
    int w = (int)floor(s + 0.5);
    return w < 1 ? 1 : w;
}

static v3 lerp(v3 in, v3 out, double t) {
    v3 r = {in.x + t * (out.x - in.x), in.y + t * (out.y - in.y), in.z + t * (out.z - in.z)};
    return r;
}

static void set_params(double a, double b, double c, double mn, double mx, double size) {
    att[0] = a, att[1] = b, att[2] = c, smin = mn, smax = mx, psize = size;
    GLfloat q[3] = {(float)a, (float)b, (float)c};
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, q);
    glPointParameterf(GL_POINT_SIZE_MIN, (float)mn);
    glPointParameterf(GL_POINT_SIZE_MAX, (float)mx);
    glPointSize((float)size);
}

static void tri(GLenum mode) {
    glBegin(mode);
    glVertex3d(A.x, A.y, A.z);
    glVertex3d(B.x, B.y, B.z);
    glVertex3d(C.x, C.y, C.z);
    glEnd();
}

/* The covered pixels (any channel non-zero) in the +-6 window around p: count and bbox. */
static void measure(v3 p, int *count, int *wx, int *wy, double *alpha) {
    int x0 = 1 << 20, x1 = -1, y0 = 1 << 20, y1 = -1, n = 0;
    double a = 0;
    int cx = (int)floor(p.x), cy = (int)floor(p.y);
    for (int y = cy - 6; y <= cy + 6; y++)
        for (int x = cx - 6; x <= cx + 6; x++) {
            if (x < 0 || y < 0 || x >= HC_W || y >= HC_H) continue;
            const unsigned char *px = img + 4 * (y * HC_W + x);
            if (!(px[0] | px[1] | px[2] | px[3])) continue;
            n++;
            a += px[3] / 255.0;
            if (x < x0) x0 = x;
            if (x > x1) x1 = x;
            if (y < y0) y0 = y;
            if (y > y1) y1 = y;
        }
    *count = n;
    *wx = n ? x1 - x0 + 1 : 0;
    *wy = n ? y1 - y0 + 1 : 0;
    if (alpha) *alpha = a;
}

/* Check the aliased squares at the n expected vertices; the image must hold nothing else. */
static void check_squares(hc_result *r, const v3 *pts, int n) {
    hc_read_rgba(img);
    long total = 0, expect_total = 0;
    for (int i = 0; i < HC_N; i++) total += (img[4 * i] | img[4 * i + 1] | img[4 * i + 2] | img[4 * i + 3]) != 0;
    for (int k = 0; k < n; k++) {
        double s = derived(pts[k]);
        int w = width_of(s), cnt, wx, wy;
        measure(pts[k], &cnt, &wx, &wy, NULL);
        /* A derived size within 0.01 of a rounding tie would make the expectation fragile;
         * the chosen vertices stay clear of ties (printed as "tie"). */
        double frac = s - floor(s);
        int tie = fabs(frac - 0.5) < 0.01;
        /* Mesa approximates d by |z_eye|; the width that gives is printed for comparison. */
        v3 zonly = {0, 0, pts[k].z};
        hc_extra(r, "\"v%d\":{\"at\":[%.3f,%.3f,%.3f],\"derived\":%.4f,\"want_w\":%d,\"w_if_d_is_abs_z\":%d,\"got\":[%d,%d,%d]%s}",
                 k, pts[k].x, pts[k].y, pts[k].z, s, w, width_of(derived(zonly)), wx, wy, cnt,
                 tie ? ",\"tie\":true" : "");
        if (!tie) hc_must(r, wx == w && wy == w && cnt == w * w, "point square has the wrong size");
        expect_total += (long)w * w;
    }
    hc_extra(r, "\"pixels\":%ld,\"expected_pixels\":%ld", total, expect_total);
    hc_must(r, total == expect_total, "pixels outside the expected squares");
}

int main(void) {
    hc_begin();
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 64, 0, 64, -1, 100);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glColor4ub(255, 255, 255, 255);
    float rng[2] = {0, 0}, srng[2] = {0, 0};
    glGetFloatv(GL_ALIASED_POINT_SIZE_RANGE, rng);
    glGetFloatv(GL_SMOOTH_POINT_SIZE_RANGE, srng);

    /* f = 1 / sqrt(0.5 + 0.002 d^2) with size 8: A (d 19.4) 7.15, B (d 79.2) 2.21, C (d 63.9)
     * 2.72, distinct widths 7, 2, 3 clear of rounding ties (printed as "derived"). */
    const double a0 = 0.5, c0 = 0.002, size0 = 8.0;
    v3 tri3[3] = {A, B, C};

    {
        hc_result r;
        hc_res_init(&r, "PP-a-points");
        set_params(a0, 0, c0, 0, 100, size0);
        hc_extra(&r, "\"aliased_range\":[%g,%g],\"smooth_range\":[%g,%g]", rng[0], rng[1], srng[0], srng[1]);
        hc_clear(0, 0, 0, 0, 1);
        tri(GL_POINTS);
        check_squares(&r, tri3, 3);
        hc_no_error(&r);
        report(&r);
    }
    {
        hc_result r;
        hc_res_init(&r, "PP-b-polygon-mode-point");
        set_params(a0, 0, c0, 0, 100, size0);
        glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
        hc_clear(0, 0, 0, 0, 1);
        tri(GL_TRIANGLES);
        check_squares(&r, tri3, 3);
        /* The same with a linear term and a polygon: b = 0.1, f = 1 / sqrt(0.2 + 0.1 d). */
        set_params(0.2, 0.1, 0, 0, 100, 9.0);
        hc_clear(0, 0, 0, 0, 1);
        tri(GL_POLYGON);
        check_squares(&r, tri3, 3);
        hc_no_error(&r);
        report(&r);
    }
    {
        /* Polygon-mode points and GL_POINTS at the same vertices give the same image (Mesa
         * too): the point parameters do not depend on the primitive type. */
        hc_result r;
        hc_res_init(&r, "PP-b-polygon-mode-equals-points");
        static unsigned char ref[HC_N * 4];
        long diff = 0, n = 0;
        const double params[3][6] = {{a0, 0, c0, 0, 100, size0}, {0.2, 0.1, 0, 0, 100, 9.0}, {a0, 0, c0, 3.6, 5.2, size0}};
        for (int k = 0; k < 3; k++) {
            const double *q = params[k];
            set_params(q[0], q[1], q[2], q[3], q[4], q[5]);
            glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
            hc_clear(0, 0, 0, 0, 1);
            tri(GL_POINTS);
            hc_read_rgba(ref);
            glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
            hc_clear(0, 0, 0, 0, 1);
            tri(GL_TRIANGLES);
            hc_read_rgba(img);
            for (int i = 0; i < HC_N; i++) {
                diff += memcmp(img + 4 * i, ref + 4 * i, 4) != 0;
                n += ref[4 * i + 3] != 0;
            }
        }
        hc_extra(&r, "\"point_pixels\":%ld,\"differing_pixels\":%ld", n, diff);
        hc_must(&r, diff == 0 && n > 0, "polygon-mode points differ from GL_POINTS");
        hc_no_error(&r);
        report(&r);
    }
    {
        hc_result r;
        hc_res_init(&r, "PP-c-polygon-mode-point-min-max");
        /* Unclamped 7.15, 2.21, 2.72 (case a); min 3.6 raises B and C to width 4, max 5.2
         * lowers A to width 5. */
        set_params(a0, 0, c0, 3.6, 5.2, size0);
        hc_clear(0, 0, 0, 0, 1);
        tri(GL_TRIANGLES);
        check_squares(&r, tri3, 3);
        hc_no_error(&r);
        report(&r);
    }
    {
        hc_result r;
        hc_res_init(&r, "PP-d-user-plane-clipped");
        set_params(a0, 0, c0, 0, 100, size0);
        /* x <= 32.3 in eye space: A and C inside, B outside. The clipped polygon is
         * A, P (on A-B), Q (on B-C, from C), C; all its edges are boundary. */
        GLdouble eq[4] = {-1, 0, 0, 32.3};
        glClipPlane(GL_CLIP_PLANE0, eq);
        glEnable(GL_CLIP_PLANE0);
        hc_clear(0, 0, 0, 0, 1);
        tri(GL_TRIANGLES);
        glDisable(GL_CLIP_PLANE0);
        v3 P = lerp(A, B, (32.3 - A.x) / (B.x - A.x));
        v3 Q = lerp(C, B, (32.3 - C.x) / (B.x - C.x));
        v3 pts[4] = {A, P, Q, C};
        check_squares(&r, pts, 4);
        hc_no_error(&r);
        report(&r);
    }
    {
        hc_result r;
        hc_res_init(&r, "PP-e-near-plane-clipped");
        /* B in front of the near plane (eye z = 1): the new vertices lie at z = 1, where the
         * distance is much smaller than at B. The clipped polygon is A, P, Q, C; P starts the
         * edge along the near plane, which (as in Mesa, docs/COVERAGE.md) is not a boundary
         * edge, so P has no point; Q starts what is left of edge B-C and has one. */
        set_params(a0, 0, c0, 0, 100, size0);
        v3 Bn = {50.2, 14.4, 9.0};
        v3 save = B;
        B = Bn;
        hc_clear(0, 0, 0, 0, 1);
        tri(GL_TRIANGLES);
        B = save;
        v3 P = lerp(A, Bn, (1.0 - A.z) / (Bn.z - A.z));
        v3 Q = lerp(C, Bn, (1.0 - C.z) / (Bn.z - C.z));
        (void)P;
        v3 pts[3] = {A, Q, C};
        check_squares(&r, pts, 3);
        hc_no_error(&r);
        report(&r);
    }
    {
        hc_result r;
        hc_res_init(&r, "PP-f-smooth-polygon-mode-point");
        /* b = 0.05: f = 1 / sqrt(0.2 + 0.05 d); size 7 gives 7.41 at A, 3.42 at B, 3.78 at
         * C: none near an integer, so a rounded size would be seen. */
        set_params(0.2, 0.05, 0, 0, 100, 7.0);
        glEnable(GL_POINT_SMOOTH);
        hc_clear(0, 0, 0, 0, 1);
        tri(GL_TRIANGLES);
        glDisable(GL_POINT_SMOOTH);
        hc_read_rgba(img);
        for (int k = 0; k < 3; k++) {
            double s = derived(tri3[k]);
            double want = M_PI * s * s / 4, plain = M_PI * 49.0 / 4, rounded = M_PI * pow(floor(s + 0.5), 2) / 4;
            double tol = 0.02 * want + 0.2, got;
            int cnt, wx, wy;
            measure(tri3[k], &cnt, &wx, &wy, &got);
            hc_extra(&r, "\"v%d\":{\"derived\":%.4f,\"area\":%.3f,\"alpha_sum\":%.3f,\"tol\":%.3f,\"rounded_area\":%.3f}",
                     k, s, want, got, tol, rounded);
            hc_must(&r, fabs(got - want) <= tol, "smooth point area is not that of the derived size");
            hc_must(&r, fabs(rounded - want) > tol && fabs(plain - want) > tol, "case cannot tell sizes apart");
        }
        hc_no_error(&r);
        report(&r);
    }
    {
        hc_result r;
        hc_res_init(&r, "PP-g-fade-threshold-recorded");
        set_params(a0, 0, c0, 0, 100, size0);
        static unsigned char ref[HC_N * 4];
        hc_clear(0, 0, 0, 0, 1);
        tri(GL_TRIANGLES);
        hc_read_rgba(ref);
        glPointParameterf(GL_POINT_FADE_THRESHOLD_SIZE, 20.0f);
        hc_clear(0, 0, 0, 0, 1);
        tri(GL_TRIANGLES);
        glPointParameterf(GL_POINT_FADE_THRESHOLD_SIZE, 1.0f);
        hc_read_rgba(img);
        long diff = 0;
        int minalpha = 255;
        for (int i = 0; i < HC_N; i++) {
            diff += memcmp(img + 4 * i, ref + 4 * i, 4) != 0;
            if (ref[4 * i + 3] && img[4 * i + 3] < minalpha) minalpha = img[4 * i + 3];
        }
        hc_extra(&r, "\"pixels_changed_by_fade\":%ld,\"min_alpha\":%d", diff, minalpha);
        hc_no_error(&r);
        report(&r);
    }
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    return hc_end();
}
