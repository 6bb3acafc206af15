/* H33: user clip planes through vertices, watertightness after clipping (2.12, 3.5.1).
 * Mesh: the H01(c) 16x16 jittered grid over [1.3, 62.9]^2 (seed 0xC0FFEE) as GL_TRIANGLES.
 * Hit counts: each triangle drawn alone into a cleared buffer, read back, summed (harness.h).
 * The union classification is the mesh's outer boundary (section 1.2 band) intersected with
 * the clip half-space (a pixel within tau of the plane is band).
 * (a) plane x <= x_v through a mesh vertex; plane x <= 32.25 containing a whole vertical
 *     polyline of mesh edges (column 8 of the grid moved to x = 32.25).
 * (b) diagonal plane x + y >= 64, i.e. (1, 1, 0, -64).
 * (c) glFrustum with a tilted mesh crossing the left plane of the view volume.
 * (d) points exactly on a clip plane are drawn (p . x >= 0 is inside).
 * [MUST] mismatch_definite == 0 against the union for (a)-(c); a triangle with a vertex (or
 *        an edge) on the plane and the rest inside is identical to the unclipped triangle;
 *        (d); glGetClipPlane returns the eye-space plane (p M^-1 at glClipPlane time).
 * [QUALITY, strongly expected] count_not_one == 0 for (a)-(c); holes and overdraw reported. */
#include "harness.h"

#define NV (17 * 17)
#define NT (16 * 16 * 2)

static double mv[NV][2];
static int mt[NT][3];
static float tris[NT * 6];
static unsigned char img[HC_N * 4];

static void read_cov(unsigned char *cov) {
    hc_read_rgba(img);
    hc_coverage(img, cov);
}

static void make_grid(int column8) {
    hc_rng_state = 0xC0FFEEu;
    double step = (62.9 - 1.3) / 16;
    for (int j = 0; j <= 16; j++)
        for (int i = 0; i <= 16; i++) {
            double x = 1.3 + step * i + (hc_rand01() - 0.5) * 0.9;
            double y = 1.3 + step * j + (hc_rand01() - 0.5) * 0.9;
            if (column8 && i == 8) x = 32.25;
            mv[j * 17 + i][0] = (float)x;
            mv[j * 17 + i][1] = (float)y;
        }
    int nt = 0;
    for (int j = 0; j < 16; j++)
        for (int i = 0; i < 16; i++) {
            int a = j * 17 + i, b = a + 1, c = a + 17, d = c + 1;
            int t[2][3];
            if ((i + j) % 2 == 0) {
                int t0[2][3] = {{a, b, d}, {a, d, c}};
                memcpy(t, t0, sizeof t);
            } else {
                int t0[2][3] = {{a, b, c}, {b, d, c}};
                memcpy(t, t0, sizeof t);
            }
            memcpy(mt[nt++], t[0], sizeof t[0]);
            memcpy(mt[nt++], t[1], sizeof t[1]);
        }
    for (int k = 0; k < NT; k++)
        for (int c = 0; c < 3; c++) {
            tris[6 * k + 2 * c] = (float)mv[mt[k][c]][0];
            tris[6 * k + 2 * c + 1] = (float)mv[mt[k][c]][1];
        }
}

static void boundary(double *xy, int *n) {
    int nb = 0;
    int idx[NV];
    for (int i = 0; i <= 16; i++) idx[nb++] = i;
    for (int j = 1; j <= 16; j++) idx[nb++] = j * 17 + 16;
    for (int i = 15; i >= 0; i--) idx[nb++] = 16 * 17 + i;
    for (int j = 15; j >= 1; j--) idx[nb++] = j * 17;
    for (int k = 0; k < nb; k++) {
        xy[2 * k] = mv[idx[k]][0];
        xy[2 * k + 1] = mv[idx[k]][1];
    }
    *n = nb;
}

/* Union classification: mesh outline in pixel ortho, intersected with a x + b y + d >= 0. */
static void union_map(double a, double b, double d, signed char *cls) {
    static double xy[2 * NV];
    int nb;
    boundary(xy, &nb);
    double tau = hc_tau(64);
    hc_poly_map(xy, nb, tau, cls, NULL);
    double len = sqrt(a * a + b * b);
    for (int i = 0; i < HC_N; i++) {
        double px = i % HC_W + 0.5, py = i / HC_W + 0.5;
        double s = (a * px + b * py + d) / len;
        if (s < -tau) cls[i] = -1;
        else if (s <= tau && cls[i] == 1) cls[i] = 0;
    }
}

static void cmp_union(hc_result *r, const unsigned short *cnt, const signed char *cls) {
    static unsigned char cov[HC_N];
    for (int i = 0; i < HC_N; i++) cov[i] = cnt[i] > 0;
    hc_cmp_coverage(r, cov, cls, NULL);
    hc_cmp_counts(r, cnt, cls);
    hc_must(r, r->mismatch_definite == 0, "coverage differs from the clipped union");
    hc_quality(r, r->count_not_one == 0);
}

static void plane_case(const char *name, int column8, double a, double b, double d) {
    hc_result r;
    hc_res_init(&r, "%s", name);
    static unsigned short cnt[HC_N];
    static signed char cls[HC_N];
    make_grid(column8);
    GLdouble pl[4] = {a, b, 0, d};
    glClipPlane(GL_CLIP_PLANE0, pl);
    glEnable(GL_CLIP_PLANE0);
    hc_count_trilist(tris, NT, cnt);
    glDisable(GL_CLIP_PLANE0);
    union_map(a, b, d, cls);
    cmp_union(&r, cnt, cls);
    hc_extra(&r, "\"plane\":[%.9g,%.9g,0,%.9g]", a, b, d);
    hc_no_error(&r);
    report(&r);
}

/* One triangle drawn with and without the plane: must be identical (vertex/edge on the plane,
 * the rest inside) or empty (the rest outside: the clipped polygon has no area). */
static long tri_clip_vs_plain(const float *t, const double *pl, int expect_empty) {
    static unsigned char c0[HC_N], c1[HC_N];
    hc_clear(0, 0, 0, 0, 1);
    glBegin(GL_TRIANGLES);
    for (int k = 0; k < 3; k++) glVertex2f(t[2 * k], t[2 * k + 1]);
    glEnd();
    read_cov(c0);
    glClipPlane(GL_CLIP_PLANE2, pl);
    glEnable(GL_CLIP_PLANE2);
    hc_clear(0, 0, 0, 0, 1);
    glBegin(GL_TRIANGLES);
    for (int k = 0; k < 3; k++) glVertex2f(t[2 * k], t[2 * k + 1]);
    glEnd();
    glDisable(GL_CLIP_PLANE2);
    read_cov(c1);
    long d = 0;
    for (int i = 0; i < HC_N; i++) d += expect_empty ? c1[i] : c1[i] != c0[i];
    return d;
}

/* (c) perspective mesh */
static float pm_f[16];
static float ctris[NT * 9];
static void draw_ctri_one(void *ud, int i) {
    (void)ud;
    glColor4ub(255, 255, 255, 255);
    glBegin(GL_TRIANGLES);
    for (int k = 0; k < 3; k++) glVertex3fv(ctris + 9 * i + 3 * k);
    glEnd();
}

int main(void) {
    hc_begin();
    glColor4ub(255, 255, 255, 255);
    make_grid(0);
    double xv = mv[8 * 17 + 8][0]; /* an interior vertex */
    plane_case("H33-a-plane-through-vertex", 0, -1, 0, xv);
    plane_case("H33-a-plane-through-vertex-keep-right", 0, 1, 0, -xv);
    plane_case("H33-a-plane-contains-edges", 1, -1, 0, 32.25);
    plane_case("H33-a-plane-contains-edges-keep-right", 1, 1, 0, -32.25);
    plane_case("H33-b-diagonal", 0, 1, 1, -64);
    plane_case("H33-b-diagonal-other-side", 0, -1, -1, 64);

    /* vertex / edge on the plane */
    {
        hc_result r;
        hc_res_init(&r, "H33-vertex-on-plane-kept");
        float t1[6] = {20.25f, 10.5f, 40.7f, 30.2f, 12.3f, 50.1f};
        double pl_v[4] = {-1, 0, 0, 40.7f}; /* x <= 40.7f: vertex 1 on it */
        long d1 = tri_clip_vs_plain(t1, pl_v, 0);
        double pl_v2[4] = {1, 0, 0, -12.3f}; /* x >= 12.3: vertex 2 on it */
        long d2 = tri_clip_vs_plain(t1, pl_v2, 0);
        float t2[6] = {10.5f, 10.5f, 50.5f, 50.5f, 10.3f, 55.0f}; /* edge 0-1 on x = y */
        double pl_e[4] = {-1, 1, 0, 0};                            /* y >= x: edge on it */
        long d3 = tri_clip_vs_plain(t2, pl_e, 0);
        double pl_e2[4] = {1, -1, 0, 0}; /* y <= x: only the edge: empty */
        long d4 = tri_clip_vs_plain(t2, pl_e2, 1);
        float t3[6] = {5.5f, 20.0f, 58.5f, 20.0f, 30.1f, 61.7f}; /* edge on y = 20 */
        double pl_h[4] = {0, 1, 0, -20};
        long d5 = tri_clip_vs_plain(t3, pl_h, 0);
        hc_extra(&r, "\"vertex1\":%ld,\"vertex2\":%ld,\"edge_in\":%ld,\"edge_out_drawn\":%ld,"
                 "\"edge_horizontal\":%ld", d1, d2, d3, d4, d5);
        hc_must(&r, d1 == 0 && d2 == 0, "triangle with a vertex on the plane changed");
        hc_must(&r, d3 == 0 && d5 == 0, "triangle with an edge on the plane changed");
        hc_must(&r, d4 == 0, "zero-area remainder drew fragments");
        hc_no_error(&r);
        report(&r);
    }

    /* (c) perspective, tilted mesh crossing the left plane. */
    {
        hc_result r;
        hc_res_init(&r, "H33-c-frustum-left-plane");
        static unsigned short cnt[HC_N];
        static signed char cls[HC_N];
        make_grid(0);
        hc_frustum_f32(-1, 1, -1, 1, 1, 10, pm_f);
        /* mesh (u, v) in [1.3, 62.9]^2 -> eye x = (u - 20)/16, y = (v - 32)/16,
         * z = -2.5 - 0.3 x: spans x in [-1.17, 2.7] eye units, crossing x = -z/1 * ... */
        static double win[NV][2];
        for (int k = 0; k < NV; k++) {
            float ex = (float)((mv[k][0] - 44) / 12.0), ey = (float)((mv[k][1] - 32) / 16.0);
            float ez = (float)(-2.5 - 0.3 * ex);
            double c[4];
            hc_xform(pm_f, ex, ey, ez, 1, c);
            win[k][0] = 32 * c[0] / c[3] + 32;
            win[k][1] = 32 * c[1] / c[3] + 32;
            mv[k][0] = ex; /* keep eye coordinates for drawing */
            mv[k][1] = ey;
            (void)ez;
        }
        double bb[NT][4];
        double maxc = 0;
        for (int t = 0; t < NT; t++) {
            bb[t][0] = bb[t][1] = INFINITY;
            bb[t][2] = bb[t][3] = -INFINITY;
            for (int c = 0; c < 3; c++) {
                int v = mt[t][c];
                float ex = (float)mv[v][0], ey = (float)mv[v][1], ez = (float)(-2.5 - 0.3 * ex);
                ctris[9 * t + 3 * c] = ex;
                ctris[9 * t + 3 * c + 1] = ey;
                ctris[9 * t + 3 * c + 2] = ez;
                bb[t][0] = fmin(bb[t][0], win[v][0]);
                bb[t][1] = fmin(bb[t][1], win[v][1]);
                bb[t][2] = fmax(bb[t][2], win[v][0]);
                bb[t][3] = fmax(bb[t][3], win[v][1]);
                maxc = fmax(maxc, fmax(fabs(win[v][0]), fabs(win[v][1])));
            }
        }
        glMatrixMode(GL_PROJECTION);
        glLoadMatrixf(pm_f);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        hc_count_hits(NT, (const double(*)[4])bb, draw_ctri_one, NULL, cnt);
        hc_pixel_ortho();
        /* union: projected outline (all w > 0) */
        static double xy[2 * NV];
        int nb = 0;
        {
            int idx[NV], n = 0;
            for (int i = 0; i <= 16; i++) idx[n++] = i;
            for (int j = 1; j <= 16; j++) idx[n++] = j * 17 + 16;
            for (int i = 15; i >= 0; i--) idx[n++] = 16 * 17 + i;
            for (int j = 15; j >= 1; j--) idx[n++] = j * 17;
            for (int k = 0; k < n; k++) {
                xy[2 * k] = win[idx[k]][0];
                xy[2 * k + 1] = win[idx[k]][1];
            }
            nb = n;
        }
        hc_poly_map(xy, nb, hc_tau(maxc), cls, NULL);
        cmp_union(&r, cnt, cls);
        int left = 0;
        for (int t = 0; t < NT; t++) left += bb[t][0] < 0 && bb[t][2] > 0;
        hc_extra(&r, "\"triangles_crossing_left\":%d", left);
        hc_must(&r, left > 0, "setup: no triangle crosses the left plane");
        hc_no_error(&r);
        report(&r);
    }

    /* (d) points on planes; glGetClipPlane. */
    {
        hc_result r;
        hc_res_init(&r, "H33-d-point-on-plane");
        static unsigned char cov[HC_N];
        GLdouble p0[4] = {-1, 0, 0, 20.5};
        GLdouble p1[4] = {1, 1, 0, -40};
        glClipPlane(GL_CLIP_PLANE0, p0);
        glClipPlane(GL_CLIP_PLANE5, p1);
        glEnable(GL_CLIP_PLANE0);
        glEnable(GL_CLIP_PLANE5);
        hc_clear(0, 0, 0, 0, 1);
        glBegin(GL_POINTS);
        glVertex2f(20.5f, 30.5f);  /* on plane 0, inside plane 5 */
        glVertex2f(20.5f, 19.5f);  /* on both */
        glVertex2f(20.75f, 40.5f); /* outside plane 0 */
        glVertex2f(10.5f, 20.5f);  /* outside plane 5 */
        glVertex2f(15.5f, 50.5f);  /* inside both */
        glEnd();
        glDisable(GL_CLIP_PLANE0);
        glDisable(GL_CLIP_PLANE5);
        read_cov(cov);
        int a = cov[30 * HC_W + 20], b = cov[19 * HC_W + 20], c = cov[40 * HC_W + 20],
            d = cov[20 * HC_W + 10], e = cov[50 * HC_W + 15];
        int n = 0;
        for (int i = 0; i < HC_N; i++) n += cov[i];
        /* glGetClipPlane: eye-space plane p M^-1; M = translate(10, 0, 0) gives (-1,0,0,30) */
        glLoadIdentity();
        glTranslatef(10, 0, 0);
        GLdouble q[4] = {-1, 0, 0, 20};
        glClipPlane(GL_CLIP_PLANE3, q);
        glLoadIdentity();
        GLdouble g[4] = {0, 0, 0, 0};
        glGetClipPlane(GL_CLIP_PLANE3, g);
        /* the translated plane clips a point drawn with identity modelview at x = 30 (kept)
         * and x = 30.5 (dropped) */
        glEnable(GL_CLIP_PLANE3);
        hc_clear(0, 0, 0, 0, 1);
        glBegin(GL_POINTS);
        glVertex2f(30.0f, 5.5f);
        glVertex2f(31.5f, 7.5f);
        glEnd();
        glDisable(GL_CLIP_PLANE3);
        read_cov(cov);
        int k1 = cov[5 * HC_W + 30], k2 = cov[7 * HC_W + 31];
        hc_extra(&r, "\"on0\":%d,\"on_both\":%d,\"out0\":%d,\"out5\":%d,\"in\":%d,\"total\":%d,"
                 "\"get_clip_plane\":[%g,%g,%g,%g],\"eye_plane_keeps\":%d,\"eye_plane_drops\":%d",
                 a, b, c, d, e, n, g[0], g[1], g[2], g[3], k1, !k2);
        hc_must(&r, a && b, "point on a clip plane not drawn");
        hc_must(&r, !c && !d, "point outside a clip plane drawn");
        hc_must(&r, e && n == 3, "wrong point count");
        hc_must(&r, g[0] == -1 && g[1] == 0 && g[2] == 0 && g[3] == 30, "glGetClipPlane");
        hc_must(&r, k1 && !k2, "clip plane not in eye space");
        hc_no_error(&r);
        report(&r);
    }
    return hc_end();
}
