/* Shared harness for the hard-case programs (see /work/shared/hardcases.md).
 *
 * - OSMesa context: 64x64 RGBA/UNSIGNED_BYTE, depth 24, stencil 8 (section 0.2), dither off.
 * - Pixel ortho, readback helpers, error helpers.
 * - An independent f64 oracle (section 1.1(b), homogeneous rasterization) with the
 *   section 1.2 in/out/band classification, and an exact orient2d for f32-valued inputs.
 * - Metrics and report(): one JSON line per case (section 1.5); the program's exit code is 0
 *   iff every [MUST] criterion held.
 *
 * Hit counting: blending and stencil are not part of the foundation feature set, so where the
 * catalog counts hits with the additive or stencil method, these tests count coverage by
 * drawing each primitive ALONE into a cleared buffer, reading it back and summing per pixel
 * (hc_count_hits). Primitives whose bounding boxes are disjoint share one pass, which cannot
 * hide overlaps because they cannot touch the same pixel.
 */
#ifndef HC_HARNESS_H
#define HC_HARNESS_H

#define _POSIX_C_SOURCE 200809L
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#pragma GCC diagnostic ignored "-Wunused-function"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

#define HC_W 64
#define HC_H 64
#define HC_N (HC_W * HC_H)

static OSMesaContext hc_ctx;
static unsigned char hc_fb[HC_N * 4];
static int hc_subpixel_bits = 4;
static int hc_failed = 0;
static int hc_cases = 0;

/* ------------------------------------------------------------------ context / state */

static void hc_die(const char *msg) {
    fprintf(stderr, "FATAL: %s\n", msg);
    printf("{\"case\":\"setup\",\"error\":\"%s\",\"pass\":false}\n", msg);
    exit(1);
}

static double hc_now(void) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + ts.tv_nsec * 1e-9;
}

static void hc_drain_errors(void) {
    int guard = 0;
    while (glGetError() != GL_NO_ERROR && guard++ < 100) {
    }
}

static void hc_pixel_ortho(void) {
    glViewport(0, 0, HC_W, HC_H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, HC_W, 0, HC_H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

/* Default state for every case: pixel ortho, no dither, no depth test, no culling, smooth. */
static void hc_reset_state(void) {
    glDisable(GL_DITHER);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glDepthMask(GL_TRUE);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthFunc(GL_LESS);
    glDepthRange(0, 1);
    glShadeModel(GL_SMOOTH);
    glFrontFace(GL_CCW);
    glCullFace(GL_BACK);
    glClearColor(0, 0, 0, 0);
    glClearDepth(1.0);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    hc_pixel_ortho();
    glColor4f(1, 1, 1, 1);
}

static void hc_begin(void) {
    setenv("GALLIUM_DRIVER", "llvmpipe", 0);
    hc_ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!hc_ctx) hc_die("OSMesaCreateContextExt failed");
    if (!OSMesaMakeCurrent(hc_ctx, hc_fb, GL_UNSIGNED_BYTE, HC_W, HC_H))
        hc_die("OSMesaMakeCurrent failed");
    GLint sb = 0;
    glGetIntegerv(GL_SUBPIXEL_BITS, &sb);
    if (sb < 4) {
        /* The spec minimum is 4 (table 6.x); report it and use 4 for the tolerance. */
        printf("{\"case\":\"setup\",\"subpixel_bits\":%d,\"note\":\"below spec minimum 4\","
               "\"pass\":false}\n",
               (int)sb);
        hc_failed = 1;
        sb = 4;
    }
    hc_subpixel_bits = sb;
    hc_reset_state();
    hc_drain_errors();
}

static int hc_end(void) {
    OSMesaDestroyContext(hc_ctx);
    fprintf(stderr, "%d cases, %s\n", hc_cases, hc_failed ? "FAILED" : "ok");
    return hc_failed ? 1 : 0;
}

static void hc_clear(float r, float g, float b, float a, double depth) {
    glClearColor(r, g, b, a);
    glClearDepth(depth);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

/* RGBA8 readback, rows bottom-up. */
static void hc_read_rgba(unsigned char *out) {
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, HC_W, HC_H, GL_RGBA, GL_UNSIGNED_BYTE, out);
}

/* D24 = d32 >> 8 (section 0.2). */
static void hc_read_d24(unsigned int *out) {
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, HC_W, HC_H, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, out);
    for (int i = 0; i < HC_N; i++) out[i] >>= 8;
}

static unsigned int hc_read_d24_at(int x, int y) {
    GLuint d = 0;
    glReadPixels(x, y, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, &d);
    return d >> 8;
}

/* 1 where any of R,G,B,A is non-zero (buffer cleared to 0 beforehand). */
static void hc_coverage(const unsigned char *rgba, unsigned char *cov) {
    for (int i = 0; i < HC_N; i++)
        cov[i] = (rgba[4 * i] | rgba[4 * i + 1] | rgba[4 * i + 2] | rgba[4 * i + 3]) != 0;
}

static int hc_count_nonzero(const unsigned char *rgba) {
    int n = 0;
    for (int i = 0; i < HC_N; i++)
        n += (rgba[4 * i] | rgba[4 * i + 1] | rgba[4 * i + 2] | rgba[4 * i + 3]) != 0;
    return n;
}

/* ------------------------------------------------------------------ exact predicates */

/* Exact sign of a*b - c*d for doubles whose products do not overflow. Rounding to nearest is
 * monotone, so fl(a*b) > fl(c*d) implies a*b > c*d; on equality of the rounded products the
 * exact remainders (fma) decide, and their difference has the right sign for the same reason. */
static int hc_sign_ab_minus_cd(double a, double b, double c, double d) {
    double p = a * b, q = c * d;
    if (p > q) return 1;
    if (p < q) return -1;
    double ep = fma(a, b, -p), eq = fma(c, d, -q);
    if (ep > eq) return 1;
    if (ep < eq) return -1;
    return 0;
}

/* Exact sign of orient2d(a, b, c) = (b - a) x (c - a) for f32-valued inputs (the differences of
 * two f32 values of moderate exponent spread are exact in f64). Positive = CCW. */
static int hc_orient2d(double ax, double ay, double bx, double by, double cx, double cy) {
    double bax = bx - ax, bay = by - ay, cax = cx - ax, cay = cy - ay;
    return hc_sign_ab_minus_cd(bax, cay, bay, cax);
}

/* ------------------------------------------------------------------ oracle (section 1.1(b)) */

typedef struct {
    double h[3][3];  /* window-homogeneous vertices (X, Y, W) */
    double n[3][3];  /* n_i = h_j x h_k: k_i(p) = n_i . p / det */
    double zc[3], wc[3];
    double mnear[3], mfar[3]; /* sign functions of Z + W and W - Z (times det) */
    double det;
    int degenerate;
    int clip_z;
    double dn, df; /* depth range */
} hc_tri;

static void hc_cross(const double *a, const double *b, double *o) {
    o[0] = a[1] * b[2] - a[2] * b[1];
    o[1] = a[2] * b[0] - a[0] * b[2];
    o[2] = a[0] * b[1] - a[1] * b[0];
}

/* clip[i] = (x_c, y_c, z_c, w_c); vp = viewport (x, y, w, h); depth range dn..df. */
static void hc_tri_clip(hc_tri *t, const double clip[3][4], const int vp[4], double dn,
                        double df) {
    double sx = vp[2] / 2.0, ox = vp[0] + vp[2] / 2.0;
    double sy = vp[3] / 2.0, oy = vp[1] + vp[3] / 2.0;
    for (int i = 0; i < 3; i++) {
        t->h[i][0] = sx * clip[i][0] + ox * clip[i][3];
        t->h[i][1] = sy * clip[i][1] + oy * clip[i][3];
        t->h[i][2] = clip[i][3];
        t->zc[i] = clip[i][2];
        t->wc[i] = clip[i][3];
    }
    for (int i = 0; i < 3; i++) hc_cross(t->h[(i + 1) % 3], t->h[(i + 2) % 3], t->n[i]);
    t->det = t->h[0][0] * t->n[0][0] + t->h[0][1] * t->n[0][1] + t->h[0][2] * t->n[0][2];
    t->degenerate = !(t->det != 0.0) || !isfinite(t->det);
    for (int c = 0; c < 3; c++) {
        t->mnear[c] = 0;
        t->mfar[c] = 0;
        for (int i = 0; i < 3; i++) {
            t->mnear[c] += (t->zc[i] + t->wc[i]) * t->n[i][c];
            t->mfar[c] += (t->wc[i] - t->zc[i]) * t->n[i][c];
        }
    }
    t->clip_z = 1;
    t->dn = dn < 0 ? 0 : dn > 1 ? 1 : dn;
    t->df = df < 0 ? 0 : df > 1 ? 1 : df;
}

/* Window-space triangle (pixel ortho, object z = zobj => z_c = -z, w = 1). */
static void hc_tri_win(hc_tri *t, double x0, double y0, double x1, double y1, double x2,
                       double y2) {
    /* Pixel ortho maps x -> x_c = x/32 - 1; build the clip vectors so h = (x, y, 1) exactly. */
    double clip[3][4] = {{x0 / 32.0 - 1, y0 / 32.0 - 1, 0, 1},
                         {x1 / 32.0 - 1, y1 / 32.0 - 1, 0, 1},
                         {x2 / 32.0 - 1, y2 / 32.0 - 1, 0, 1}};
    int vp[4] = {0, 0, HC_W, HC_H};
    hc_tri_clip(t, clip, vp, 0, 1);
    t->h[0][0] = x0; t->h[0][1] = y0;
    t->h[1][0] = x1; t->h[1][1] = y1;
    t->h[2][0] = x2; t->h[2][1] = y2;
    for (int i = 0; i < 3; i++) hc_cross(t->h[(i + 1) % 3], t->h[(i + 2) % 3], t->n[i]);
    t->det = t->h[0][0] * t->n[0][0] + t->h[0][1] * t->n[0][1] + t->h[0][2] * t->n[0][2];
    t->degenerate = !(t->det != 0.0) || !isfinite(t->det);
    t->clip_z = 0;
}

/* Signed distance (inside positive) of p to the line m . p = 0, sign-corrected by det. */
static double hc_line_dist(const double *m, double det, double px, double py) {
    double g = m[0] * px + m[1] * py + m[2];
    double len = sqrt(m[0] * m[0] + m[1] * m[1]);
    if (det < 0) g = -g;
    if (len == 0) return g > 0 ? INFINITY : g < 0 ? -INFINITY : 0;
    return g / len;
}

/* Classify the pixel whose center is (px, py): 1 in, 0 band, -1 out. *mind = min |d_e|. */
static int hc_tri_classify(const hc_tri *t, double px, double py, double tau, double *mind) {
    double md = INFINITY;
    if (t->degenerate) {
        if (mind) *mind = INFINITY;
        return -1;
    }
    int in = 1, out = 0;
    int ne = t->clip_z ? 5 : 3;
    for (int e = 0; e < ne; e++) {
        const double *m = e < 3 ? t->n[e] : e == 3 ? t->mnear : t->mfar;
        double d = hc_line_dist(m, t->det, px, py);
        if (fabs(d) < md) md = fabs(d);
        if (!(d > tau)) in = 0;
        if (d < -tau) out = 1;
    }
    if (mind) *mind = md;
    return out ? -1 : in ? 1 : 0;
}

/* Clip-space (perspective-correct) barycentrics at p. */
static void hc_tri_bary(const hc_tri *t, double px, double py, double b[3]) {
    double k[3], s = 0;
    for (int i = 0; i < 3; i++) {
        k[i] = (t->n[i][0] * px + t->n[i][1] * py + t->n[i][2]) / t->det;
        s += k[i];
    }
    for (int i = 0; i < 3; i++) b[i] = k[i] / s;
}

static double hc_tri_attr(const hc_tri *t, double px, double py, const double f[3]) {
    double b[3];
    hc_tri_bary(t, px, py, b);
    return b[0] * f[0] + b[1] * f[1] + b[2] * f[2];
}

/* Window depth in [0,1]. */
static double hc_tri_depth(const hc_tri *t, double px, double py) {
    double b[3];
    hc_tri_bary(t, px, py, b);
    double Z = 0, W = 0;
    for (int i = 0; i < 3; i++) {
        Z += b[i] * t->zc[i];
        W += b[i] * t->wc[i];
    }
    return t->dn + (t->df - t->dn) * (Z / W + 1) / 2;
}

/* tau = 2^-SUBPIXEL_BITS + 8*2^-24*max(W, H, max |window coordinate|) (section 1.2). */
static double hc_tau(double maxcoord) {
    double m = maxcoord > HC_W ? maxcoord : HC_W;
    return ldexp(1.0, -hc_subpixel_bits) + 8 * ldexp(1.0, -24) * m;
}

static double hc_tau_tri(const hc_tri *t) {
    double m = 0;
    for (int i = 0; i < 3; i++) {
        if (!(t->h[i][2] > 0)) continue;
        double x = fabs(t->h[i][0] / t->h[i][2]), y = fabs(t->h[i][1] / t->h[i][2]);
        if (isfinite(x) && x > m) m = x;
        if (isfinite(y) && y > m) m = y;
    }
    return hc_tau(m);
}

/* Classification map for one triangle. cls: 1 in, 0 band, -1 out; dist: min |d_e|. */
static void hc_tri_map(const hc_tri *t, double tau, signed char *cls, double *dist) {
    for (int y = 0; y < HC_H; y++)
        for (int x = 0; x < HC_W; x++) {
            double d;
            cls[y * HC_W + x] = (signed char)hc_tri_classify(t, x + 0.5, y + 0.5, tau, &d);
            if (dist) dist[y * HC_W + x] = d;
        }
}

/* Classification of a simple polygon region (even-odd), for a mesh's outer boundary. */
static void hc_poly_map(const double *xy, int n, double tau, signed char *cls, double *dist) {
    for (int y = 0; y < HC_H; y++)
        for (int x = 0; x < HC_W; x++) {
            double px = x + 0.5, py = y + 0.5, md = INFINITY;
            int inside = 0;
            for (int i = 0, j = n - 1; i < n; j = i++) {
                double xi = xy[2 * i], yi = xy[2 * i + 1], xj = xy[2 * j], yj = xy[2 * j + 1];
                if ((yi > py) != (yj > py)) {
                    double xc = xj + (py - yj) * (xi - xj) / (yi - yj);
                    if (px < xc) inside = !inside;
                }
                double ex = xi - xj, ey = yi - yj, l2 = ex * ex + ey * ey;
                double tt = l2 > 0 ? ((px - xj) * ex + (py - yj) * ey) / l2 : 0;
                if (tt < 0) tt = 0;
                if (tt > 1) tt = 1;
                double dx = px - (xj + tt * ex), dy = py - (yj + tt * ey);
                double d = sqrt(dx * dx + dy * dy);
                if (d < md) md = d;
            }
            cls[y * HC_W + x] = md <= tau ? 0 : inside ? 1 : -1;
            if (dist) dist[y * HC_W + x] = md;
        }
}


/* ------------------------------------------------------------------ matrices */

/* glFrustum matrix computed in f64 and rounded to f32 (what a GL with f32 matrices stores);
 * column-major like GL. */
static void hc_frustum_f32(double l, double r, double b, double t, double n, double f,
                           float m[16]) {
    memset(m, 0, sizeof(float) * 16);
    m[0] = (float)(2 * n / (r - l));
    m[5] = (float)(2 * n / (t - b));
    m[8] = (float)((r + l) / (r - l));
    m[9] = (float)((t + b) / (t - b));
    m[10] = (float)(-(f + n) / (f - n));
    m[11] = -1;
    m[14] = (float)(-2 * f * n / (f - n));
}

/* clip = m * (x, y, z, w) in f64 on the f32 matrix entries. */
static void hc_xform(const float m[16], double x, double y, double z, double w, double out[4]) {
    for (int i = 0; i < 4; i++)
        out[i] = m[i] * x + m[4 + i] * y + m[8 + i] * z + m[12 + i] * w;
}

/* ------------------------------------------------------------------ metrics / report */

typedef struct {
    char name[96];
    long mismatch_definite, band, count_not_one, holes, overdraw;
    double edge_err_px, max_err_lsb, mean_err_lsb;
    int must_ok;
    int quality; /* -1: not applicable */
    int may;     /* -1: not applicable */
    char extra[1024];
} hc_result;

static void hc_res_init(hc_result *r, const char *fmt, ...) {
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(r->name, sizeof r->name, fmt, ap);
    va_end(ap);
    r->mismatch_definite = r->band = r->count_not_one = r->holes = r->overdraw = -1;
    r->edge_err_px = r->max_err_lsb = r->mean_err_lsb = -1;
    r->must_ok = 1;
    r->quality = -1;
    r->may = -1;
    r->extra[0] = 0;
}

/* Append ,"key":value text to the JSON line. */
static void hc_extra(hc_result *r, const char *fmt, ...) {
    size_t l = strlen(r->extra);
    if (l + 2 >= sizeof r->extra) return;
    r->extra[l++] = ',';
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(r->extra + l, sizeof r->extra - l, fmt, ap);
    va_end(ap);
}

/* A [MUST] criterion: failing it fails the program. */
static void hc_must(hc_result *r, int ok, const char *what) {
    if (!ok) {
        if (r->must_ok) hc_extra(r, "\"first_failure\":\"%s\"", what);
        r->must_ok = 0;
    }
}

static void hc_quality(hc_result *r, int ok) {
    if (r->quality == -1) r->quality = 1;
    if (!ok) r->quality = 0;
}

static void hc_may(hc_result *r, int ok) {
    if (r->may == -1) r->may = 1;
    if (!ok) r->may = 0;
}

/* Any GL error raised during a case that expects none is a [MUST] failure. */
static void hc_no_error(hc_result *r) {
    GLenum e = glGetError();
    if (e != GL_NO_ERROR) {
        hc_extra(r, "\"unexpected_gl_error\":\"0x%04x\"", (unsigned)e);
        hc_must(r, 0, "unexpected GL error");
        hc_drain_errors();
    }
}

static void report(hc_result *r) {
    printf("{\"case\":\"%s\"", r->name);
    if (r->mismatch_definite >= 0) printf(",\"mismatch_definite\":%ld", r->mismatch_definite);
    if (r->band >= 0) printf(",\"band\":%ld", r->band);
    if (r->edge_err_px >= 0) printf(",\"edge_err_px\":%.6g", r->edge_err_px);
    if (r->count_not_one >= 0) printf(",\"count_not_one\":%ld", r->count_not_one);
    if (r->holes >= 0) printf(",\"holes\":%ld", r->holes);
    if (r->overdraw >= 0) printf(",\"overdraw\":%ld", r->overdraw);
    if (r->max_err_lsb >= 0) printf(",\"max_err_lsb\":%.4g", r->max_err_lsb);
    if (r->mean_err_lsb >= 0) printf(",\"mean_err_lsb\":%.4g", r->mean_err_lsb);
    printf("%s", r->extra);
    if (r->may >= 0) printf(",\"may\":%s", r->may ? "true" : "false");
    if (r->quality >= 0) printf(",\"quality\":%s", r->quality ? "true" : "false");
    printf(",\"pass\":%s}\n", r->must_ok ? "true" : "false");
    fflush(stdout);
    hc_cases++;
    if (!r->must_ok) hc_failed = 1;
}

/* Compare produced coverage (0/1) with an oracle map; accumulates into r. */
static void hc_cmp_coverage(hc_result *r, const unsigned char *cov, const signed char *cls,
                            const double *dist) {
    if (r->mismatch_definite < 0) r->mismatch_definite = 0;
    if (r->band < 0) r->band = 0;
    if (r->edge_err_px < 0) r->edge_err_px = 0;
    for (int i = 0; i < HC_N; i++) {
        if (cls[i] == 0) r->band++;
        if ((cls[i] == 1 && !cov[i]) || (cls[i] == -1 && cov[i])) r->mismatch_definite++;
        if ((cov[i] && cls[i] != 1) || (!cov[i] && cls[i] != -1)) {
            if (dist && isfinite(dist[i]) && dist[i] > r->edge_err_px) r->edge_err_px = dist[i];
        }
    }
}

/* Watertightness metrics (section 1.4) from per-pixel counts and the union map. */
static void hc_cmp_counts(hc_result *r, const unsigned short *cnt, const signed char *ucls) {
    if (r->count_not_one < 0) r->count_not_one = r->holes = r->overdraw = 0;
    for (int i = 0; i < HC_N; i++) {
        if ((ucls[i] == 1 && cnt[i] != 1) || cnt[i] > 1) r->count_not_one++;
        if (ucls[i] == 1 && cnt[i] == 0) r->holes++;
        if (cnt[i] >= 2) r->overdraw++;
    }
}

/* ------------------------------------------------------------------ hit counting */

typedef void (*hc_draw_fn)(void *ud, int i);

/* Draw primitive i alone (packed with others whose bbox, grown by 1 px, is disjoint) into a
 * buffer cleared to 0, read back and add 1 to cnt for every non-zero pixel. bbox[i] =
 * {xmin, ymin, xmax, ymax} in window coordinates (NAN/huge boxes get a pass of their own).
 * The draw function must use a non-zero color. */
static void hc_count_hits(int n, const double (*bbox)[4], hc_draw_fn fn, void *ud,
                          unsigned short *cnt) {
    unsigned char *done = calloc((size_t)(n > 0 ? n : 1), 1);
    int *pass = malloc(sizeof(int) * (size_t)(n > 0 ? n : 1));
    static unsigned char img[HC_N * 4];
    memset(cnt, 0, sizeof(unsigned short) * HC_N);
    int remaining = n;
    while (remaining > 0) {
        int np = 0;
        for (int i = 0; i < n; i++) {
            if (done[i]) continue;
            const double *a = bbox[i];
            int ok = 1;
            int finite = isfinite(a[0]) && isfinite(a[1]) && isfinite(a[2]) && isfinite(a[3]) &&
                         a[2] - a[0] < HC_W && a[3] - a[1] < HC_H;
            if (np > 0 && !finite) ok = 0;
            for (int k = 0; ok && k < np; k++) {
                const double *b = bbox[pass[k]];
                int bfinite = isfinite(b[0]) && isfinite(b[1]) && isfinite(b[2]) &&
                              isfinite(b[3]) && b[2] - b[0] < HC_W && b[3] - b[1] < HC_H;
                if (!bfinite) ok = 0;
                else if (!(a[2] + 1 < b[0] || b[2] + 1 < a[0] || a[3] + 1 < b[1] ||
                           b[3] + 1 < a[1]))
                    ok = 0;
            }
            if (ok) {
                pass[np++] = i;
                done[i] = 1;
                remaining--;
            }
        }
        glClearColor(0, 0, 0, 0);
        glClear(GL_COLOR_BUFFER_BIT);
        for (int k = 0; k < np; k++) fn(ud, pass[k]);
        hc_read_rgba(img);
        for (int p = 0; p < HC_N; p++)
            if (img[4 * p] | img[4 * p + 1] | img[4 * p + 2] | img[4 * p + 3]) cnt[p]++;
    }
    free(done);
    free(pass);
}

/* Triangle-list helper for hit counting: xy holds 6 floats per triangle. */
typedef struct {
    const float *xy;
} hc_trilist;

static void hc_draw_trilist_one(void *ud, int i) {
    const hc_trilist *l = (const hc_trilist *)ud;
    const float *v = l->xy + 6 * i;
    glColor4ub(255, 255, 255, 255);
    glBegin(GL_TRIANGLES);
    glVertex2f(v[0], v[1]);
    glVertex2f(v[2], v[3]);
    glVertex2f(v[4], v[5]);
    glEnd();
}

static void hc_tri_bbox(const float *v, double *bb) {
    bb[0] = fmin(v[0], fmin(v[2], v[4]));
    bb[1] = fmin(v[1], fmin(v[3], v[5]));
    bb[2] = fmax(v[0], fmax(v[2], v[4]));
    bb[3] = fmax(v[1], fmax(v[3], v[5]));
}

/* Count hits for a list of window-space triangles, each drawn alone. */
static void hc_count_trilist(const float *xy, int ntri, unsigned short *cnt) {
    double(*bb)[4] = malloc(sizeof(double[4]) * (size_t)(ntri > 0 ? ntri : 1));
    for (int i = 0; i < ntri; i++) hc_tri_bbox(xy + 6 * i, bb[i]);
    hc_trilist l = {xy};
    hc_count_hits(ntri, (const double(*)[4])bb, hc_draw_trilist_one, &l, cnt);
    free(bb);
}

/* Simple deterministic PRNG (xorshift32). */
static unsigned int hc_rng_state = 0x12345678u;
static double hc_rand01(void) {
    unsigned int x = hc_rng_state;
    x ^= x << 13;
    x ^= x >> 17;
    x ^= x << 5;
    hc_rng_state = x;
    return (x >> 8) * (1.0 / 16777216.0);
}

#endif
