/* Evaluators (5.1). Expected positions and colors come from an f64 evaluation of the
 * Bernstein sum in this file (binomial coefficients, not de Casteljau), read back by drawing
 * width-1 points at the evaluated positions under a pixel ortho and reading the pixels;
 * positions within 0.02 px of a pixel edge are skipped. Errors and queries per 5.1 / 6.1. */
#include "check.h"

#define W 64
#define H 64

static unsigned char px[W * H * 4];

static double binom(int n, int k) {
    double r = 1;
    for (int i = 1; i <= k; i++) r = r * (n - k + i) / i;
    return r;
}

/* Bernstein polynomial B_i^n(t). */
static double bern(int n, int i, double t) { return binom(n, i) * pow(t, i) * pow(1 - t, n - i); }

/* 1D map of `order` points of k components (compact) at normalized t. */
static void bez1(const float *p, int order, int k, double t, double *out) {
    for (int c = 0; c < k; c++) out[c] = 0;
    for (int i = 0; i < order; i++)
        for (int c = 0; c < k; c++) out[c] += bern(order - 1, i, t) * p[i * k + c];
}

static void clear(void) {
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

static void readback(void) { glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, px); }

static const unsigned char *pix(int x, int y) { return &px[4 * (y * W + x)]; }

static int lit_count(void) {
    int n = 0;
    for (int i = 0; i < W * H; i++) n += px[4 * i] || px[4 * i + 1] || px[4 * i + 2];
    return n;
}

static int near_edge(double v) {
    double f = v - floor(v);
    return f < 0.02 || f > 0.98;
}

static void reset(void) {
    pixel_ortho(W, H);
    glDisable(GL_DITHER);
    glDisable(GL_LIGHTING);
    glDisable(GL_AUTO_NORMAL);
    for (GLenum e = GL_MAP1_COLOR_4; e <= GL_MAP1_VERTEX_4; e++) glDisable(e);
    for (GLenum e = GL_MAP2_COLOR_4; e <= GL_MAP2_VERTEX_4; e++) glDisable(e);
    glColor4f(1, 1, 1, 1);
    glPointSize(1);
    clear();
}

static void test_errors(void) {
    static const float pts[64 * 4] = {0};
    drain_errors();
    GLint max = 0;
    glGetIntegerv(GL_MAX_EVAL_ORDER, &max);
    check_true("max_eval_order_at_least_8", max >= 8, "GL_MAX_EVAL_ORDER >= 8");
    printf("GL_MAX_EVAL_ORDER = %d\n", max);
    check_error("max_eval_order_no_error", GL_NO_ERROR);
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 0, pts);
    check_error("map1_order_0", GL_INVALID_VALUE);
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, max + 1, pts);
    check_error("map1_order_above_max", GL_INVALID_VALUE);
    glMap1f(GL_MAP1_VERTEX_3, 0.5f, 0.5f, 3, 2, pts);
    check_error("map1_u1_eq_u2", GL_INVALID_VALUE);
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 2, 2, pts);
    check_error("map1_stride_below_k", GL_INVALID_VALUE);
    glMap1f(GL_MAP1_COLOR_4, 0, 1, 3, 2, pts);
    check_error("map1_color_stride_3", GL_INVALID_VALUE);
    glMap1f(GL_MAP1_INDEX, 0, 1, 1, 2, pts);
    check_error("map1_index_stride_1_ok", GL_NO_ERROR);
    glMap1f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, pts);
    check_error("map1_with_map2_target", GL_INVALID_ENUM);
    glMap1f(GL_TEXTURE_2D, 0, 1, 3, 2, pts);
    check_error("map1_bad_target", GL_INVALID_ENUM);
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, 0, 0, 6, 2, pts);
    check_error("map2_v1_eq_v2", GL_INVALID_VALUE);
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, 0, 1, 2, 2, pts);
    check_error("map2_vstride_below_k", GL_INVALID_VALUE);
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 2, 0, 1, 6, 0, pts);
    check_error("map2_vorder_0", GL_INVALID_VALUE);
    glMap2f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, 0, 1, 6, 2, pts);
    check_error("map2_with_map1_target", GL_INVALID_ENUM);
    glBegin(GL_POINTS);
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, pts);
    glEnd();
    check_error("map1_inside_begin", GL_INVALID_OPERATION);
    glActiveTexture(GL_TEXTURE1);
    glMap1f(GL_MAP1_TEXTURE_COORD_2, 0, 1, 2, 2, pts);
    check_error("map1_active_texture_1", GL_INVALID_OPERATION);
    glActiveTexture(GL_TEXTURE0);
    glMapGrid1f(0, 0, 1);
    check_error("mapgrid1_n_0", GL_INVALID_VALUE);
    glMapGrid2f(4, 0, 1, -1, 0, 1);
    check_error("mapgrid2_vn_negative", GL_INVALID_VALUE);
    glEvalMesh1(GL_FILL, 0, 1);
    check_error("evalmesh1_fill", GL_INVALID_ENUM);
    glEvalMesh2(GL_LINE_STRIP, 0, 1, 0, 1);
    check_error("evalmesh2_bad_mode", GL_INVALID_ENUM);
    glBegin(GL_POINTS);
    glEvalMesh1(GL_POINT, 0, 1);
    glEnd();
    check_error("evalmesh1_inside_begin", GL_INVALID_OPERATION);
    float f[4];
    glGetMapfv(GL_MAP1_VERTEX_3, GL_POLYGON_MODE, f);
    check_error("getmap_bad_query", GL_INVALID_ENUM);
    glGetMapfv(GL_TEXTURE_1D, GL_ORDER, f);
    check_error("getmap_bad_target", GL_INVALID_ENUM);
}

static void test_initial_and_queries(void) {
    /* Initial maps (table 6.x): order 1, domain [0, 1], the attribute's initial value. */
    GLint order[2] = {-1, -1};
    GLfloat dom[4] = {-1, -1, -1, -1}, coeff[4] = {-1, -1, -1, -1};
    glGetMapiv(GL_MAP2_COLOR_4, GL_ORDER, order);
    check_true("initial_map2_order", order[0] == 1 && order[1] == 1, "order 1 x 1");
    glGetMapfv(GL_MAP2_COLOR_4, GL_DOMAIN, dom);
    check_true("initial_map2_domain", dom[0] == 0 && dom[1] == 1 && dom[2] == 0 && dom[3] == 1, "[0,1]x[0,1]");
    glGetMapfv(GL_MAP1_COLOR_4, GL_COEFF, coeff);
    check_true("initial_map1_color_coeff", coeff[0] == 1 && coeff[1] == 1 && coeff[2] == 1 && coeff[3] == 1,
               "(1,1,1,1)");
    glGetMapfv(GL_MAP1_VERTEX_4, GL_COEFF, coeff);
    check_true("initial_map1_vertex4_coeff", coeff[0] == 0 && coeff[1] == 0 && coeff[2] == 0 && coeff[3] == 1,
               "(0,0,0,1)");
    glGetMapfv(GL_MAP2_NORMAL, GL_COEFF, coeff);
    check_true("initial_map2_normal_coeff", coeff[0] == 0 && coeff[1] == 0 && coeff[2] == 1, "(0,0,1)");

    /* A map given with padding (stride 5 for 3 components) reads back compact. */
    float pts[3 * 5];
    for (int i = 0; i < 15; i++) pts[i] = (float)(i * 1.25);
    glMap1f(GL_MAP1_VERTEX_3, -2.0f, 3.5f, 5, 3, pts);
    check_error("map1_stride5_ok", GL_NO_ERROR);
    GLdouble back[9];
    glGetMapdv(GL_MAP1_VERTEX_3, GL_COEFF, back);
    int ok = 1;
    for (int i = 0; i < 3; i++)
        for (int c = 0; c < 3; c++) ok &= back[i * 3 + c] == pts[i * 5 + c];
    check_true("map1_coeff_compact", ok, "points i*5+c at i*3+c");
    glGetMapiv(GL_MAP1_VERTEX_3, GL_ORDER, order);
    check_int("map1_order", 3, order[0]);
    GLdouble ddom[2];
    glGetMapdv(GL_MAP1_VERTEX_3, GL_DOMAIN, ddom);
    check_true("map1_domain", ddom[0] == -2.0 && ddom[1] == 3.5, "[-2, 3.5]");
    GLint idom[2];
    glGetMapiv(GL_MAP1_VERTEX_3, GL_DOMAIN, idom);
    check_true("map1_domain_iv_rounds", idom[0] == -2 && (idom[1] == 4 || idom[1] == 3), "-2 and round(3.5)");

    /* Map2: ustride 2*vstride layout, u-major read back. */
    double p2[2 * 3 * 4];
    for (int i = 0; i < 24; i++) p2[i] = i + 0.5;
    /* uorder 2, vorder 3, vstride 4 (padding 1), ustride 12. */
    glMap2d(GL_MAP2_VERTEX_3, 0, 1, 12, 2, 0, 2, 4, 3, p2);
    check_error("map2d_ok", GL_NO_ERROR);
    GLdouble b2[18];
    glGetMapdv(GL_MAP2_VERTEX_3, GL_COEFF, b2);
    ok = 1;
    for (int i = 0; i < 2; i++)
        for (int j = 0; j < 3; j++)
            for (int c = 0; c < 3; c++) ok &= b2[(i * 3 + j) * 3 + c] == p2[i * 12 + j * 4 + c];
    check_true("map2_coeff_u_major", ok, "point (i,j) at (i*vorder+j)*k");
    glGetMapiv(GL_MAP2_VERTEX_3, GL_ORDER, order);
    check_true("map2_order", order[0] == 2 && order[1] == 3, "2 x 3");

    /* Grids. */
    GLint seg[2];
    GLfloat gd[4];
    glGetIntegerv(GL_MAP1_GRID_SEGMENTS, seg);
    check_int("initial_grid1_segments", 1, seg[0]);
    glMapGrid1d(7, 0.25, 0.75);
    glMapGrid2f(3, -1, 1, 5, 2, 4);
    glGetIntegerv(GL_MAP1_GRID_SEGMENTS, seg);
    check_int("grid1_segments", 7, seg[0]);
    glGetFloatv(GL_MAP1_GRID_DOMAIN, gd);
    check_true("grid1_domain", gd[0] == 0.25f && gd[1] == 0.75f, "[0.25, 0.75]");
    glGetIntegerv(GL_MAP2_GRID_SEGMENTS, seg);
    check_true("grid2_segments", seg[0] == 3 && seg[1] == 5, "3, 5");
    glGetFloatv(GL_MAP2_GRID_DOMAIN, gd);
    check_true("grid2_domain", gd[0] == -1 && gd[1] == 1 && gd[2] == 2 && gd[3] == 4, "-1 1 2 4");

    /* GL_EVAL_BIT: enables and grids are restored, maps are not attribute state. */
    glEnable(GL_MAP1_VERTEX_3);
    glDisable(GL_AUTO_NORMAL);
    glPushAttrib(GL_EVAL_BIT);
    glMapGrid1f(2, 5, 6);
    glDisable(GL_MAP1_VERTEX_3);
    glEnable(GL_AUTO_NORMAL);
    float q[6] = {1, 2, 3, 4, 5, 6};
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, q);
    glPopAttrib();
    glGetIntegerv(GL_MAP1_GRID_SEGMENTS, seg);
    check_int("eval_bit_restores_grid", 7, seg[0]);
    check_true("eval_bit_restores_map_enable", glIsEnabled(GL_MAP1_VERTEX_3), "MAP1_VERTEX_3 on");
    check_true("eval_bit_restores_auto_normal", !glIsEnabled(GL_AUTO_NORMAL), "AUTO_NORMAL off");
    glGetMapiv(GL_MAP1_VERTEX_3, GL_ORDER, order);
    check_int("eval_bit_keeps_map", 2, order[0]);
    glDisable(GL_MAP1_VERTEX_3);
    check_error("queries_no_error", GL_NO_ERROR);
}

/* A cubic curve in window coordinates, points at u' = 0.1 .. 0.9 (domain [0, 2]). */
static const float curve[4 * 3] = {4.3f, 5.1f, 0, 14.7f, 61.2f, 0, 47.9f, 58.6f, 0, 60.2f, 3.7f, 0};

static void test_curve_points(void) {
    reset();
    glMap1f(GL_MAP1_VERTEX_3, 0, 2, 3, 4, curve);
    glEnable(GL_MAP1_VERTEX_3);
    glBegin(GL_POINTS);
    int n = 0, hit = 0, skipped = 0;
    double pos[41][3];
    for (int i = 0; i <= 40; i++) {
        glEvalCoord1f((float)(i * 0.05));
        bez1(curve, 4, 3, i * 0.025, pos[i]);
    }
    glEnd();
    readback();
    for (int i = 0; i <= 40; i++) {
        if (near_edge(pos[i][0]) || near_edge(pos[i][1])) {
            skipped++;
            continue;
        }
        n++;
        const unsigned char *p = pix((int)floor(pos[i][0]), (int)floor(pos[i][1]));
        hit += p[0] == 255;
    }
    printf("curve: %d of %d evaluated points at the f64 position (%d near pixel edges skipped)\n", hit, n, skipped);
    check_int("curve_points_at_f64_positions", n, hit);
    check_true("curve_points_enough", n >= 30, "at least 30 points checked");

    /* glEvalPoint1 over a grid equals glEvalCoord1 at i/n mapped into the grid domain. */
    clear();
    glMapGrid1f(16, 0.0f, 2.0f);
    glBegin(GL_POINTS);
    for (int i = 0; i <= 16; i++) glEvalPoint1(i);
    glEnd();
    readback();
    n = hit = 0;
    for (int i = 0; i <= 16; i++) {
        double p[3];
        bez1(curve, 4, 3, i / 16.0, p);
        if (near_edge(p[0]) || near_edge(p[1])) continue;
        n++;
        hit += pix((int)floor(p[0]), (int)floor(p[1]))[0] == 255;
    }
    check_int("evalpoint1_positions", n, hit);

    /* glEvalMesh1(GL_POINT) draws the same 17 points; GL_LINE a connected strip. */
    clear();
    glEvalMesh1(GL_POINT, 0, 16);
    readback();
    int pts = lit_count();
    check_true("evalmesh1_point_count", pts >= 15 && pts <= 17, "15..17 distinct pixels for 17 points");
    printf("evalmesh1 POINT: %d pixels\n", pts);

    /* A straight map: EvalMesh1(GL_LINE) over 9 segments is a line strip of 45 pixels. */
    float line[6] = {5.5f, 10.5f, 0, 50.5f, 10.5f, 0};
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, line);
    glMapGrid1f(9, 0, 1);
    clear();
    glEvalMesh1(GL_LINE, 0, 9);
    readback();
    int row = 0;
    for (int x = 0; x < W; x++) row += pix(x, 10)[0] == 255;
    printf("evalmesh1 LINE: %d pixels in row 10, %d in all\n", row, lit_count());
    check_int("evalmesh1_line_row_pixels", 45, row);
    check_int("evalmesh1_line_total", 45, lit_count());
    /* Part of the grid: i1 = 3 .. i2 = 6 spans x 20.5 .. 35.5. */
    clear();
    glEvalMesh1(GL_LINE, 3, 6);
    readback();
    check_int("evalmesh1_partial_line", 15, lit_count());
    check_true("evalmesh1_partial_start", pix(20, 10)[0] == 255 && pix(19, 10)[0] == 0, "starts at x = 20");
    glDisable(GL_MAP1_VERTEX_3);
    check_error("curve_no_error", GL_NO_ERROR);
}

static void test_high_order_and_rational(void) {
    reset();
    /* Order 30 (Mesa's maximum) with collinear, evenly spaced points: the Bernstein form
     * reproduces the linear function x = 2.5 + 60 u exactly (linear precision). */
    GLint max = 0;
    glGetIntegerv(GL_MAX_EVAL_ORDER, &max);
    int order = max < 30 ? max : 30;
    float p[30 * 3];
    for (int i = 0; i < order; i++) {
        p[3 * i] = 2.25f + 60.0f * i / (order - 1);
        p[3 * i + 1] = 32.5f;
        p[3 * i + 2] = 0;
    }
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, order, p);
    check_error("map1_order_max_ok", GL_NO_ERROR);
    glEnable(GL_MAP1_VERTEX_3);
    glBegin(GL_POINTS);
    for (int i = 0; i <= 10; i++) glEvalCoord1d(i / 10.0);
    glEnd();
    readback();
    int hit = 0;
    for (int i = 0; i <= 10; i++) hit += pix((int)floor(2.25 + 6.0 * i), 32)[0] == 255;
    printf("order %d: %d of 11 points on the line\n", order, hit);
    check_int("high_order_linear_precision", 11, hit);
    check_int("high_order_no_stray_pixels", 11, lit_count());
    glDisable(GL_MAP1_VERTEX_3);

    /* MAP1_VERTEX_4 (rational): the vertex (x, y, 0, w) divides by w; with both vertex maps
     * enabled only the four-component one is evaluated. */
    float r4[8] = {10.5f, 10.5f, 0, 1, 150, 90, 0, 3};
    glMap1f(GL_MAP1_VERTEX_4, 0, 1, 4, 2, r4);
    glEnable(GL_MAP1_VERTEX_3); /* still the straight order-30 map: must be ignored */
    glEnable(GL_MAP1_VERTEX_4);
    clear();
    glBegin(GL_POINTS);
    glEvalCoord1f(0.5f);
    glEnd();
    readback();
    /* q(0.5) = (80.25, 50.25, 0, 2) -> (40.125, 25.125). */
    check_true("vertex4_rational", pix(40, 25)[0] == 255 && lit_count() == 1, "one point at (40, 25)");
    glDisable(GL_MAP1_VERTEX_3);
    glDisable(GL_MAP1_VERTEX_4);
}

static void test_colors_and_current(void) {
    reset();
    float v[6] = {0, 0, 0, 63.0f, 0, 0};
    float col[8] = {1, 0, 0, 1, 0, 0, 1, 1};
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, v);
    glMap1f(GL_MAP1_COLOR_4, 0, 1, 4, 2, col);
    glEnable(GL_MAP1_VERTEX_3);
    glEnable(GL_MAP1_COLOR_4);
    glTranslatef(0.5f, 5.5f, 0);
    glBegin(GL_POINTS);
    glEvalCoord1f(0.25f); /* x = 16.25: color (0.75, 0, 0.25) */
    glEvalCoord1f(40.0f / 63.0f);
    glEnd();
    glLoadIdentity();
    readback();
    const unsigned char *a = pix(16, 5);
    printf("color at u=0.25: %d %d %d\n", a[0], a[1], a[2]);
    check_true("evaluated_color", abs(a[0] - 191) <= 1 && a[1] == 0 && abs(a[2] - 64) <= 1, "(191, 0, 64) +-1");
    const unsigned char *b = pix(40, 5);
    double t = 40.0 / 63.0;
    check_true("evaluated_color_2", abs(b[0] - (int)lround((1 - t) * 255)) <= 1 && abs(b[2] - (int)lround(t * 255)) <= 1,
               "linear red to blue");

    /* 5.1: "Use of evaluators has no effect on the current color, normal, or texture
     * coordinates" (Mesa changes the current normal when the vertex map is two-dimensional). */
    float nrm[6] = {1, 0, 0, 0, 1, 0};
    float tc[4] = {0.1f, 0.2f, 0.7f, 0.8f};
    glMap1f(GL_MAP1_NORMAL, 0, 1, 3, 2, nrm);
    glMap1f(GL_MAP1_TEXTURE_COORD_2, 0, 1, 2, 2, tc);
    glEnable(GL_MAP1_NORMAL);
    glEnable(GL_MAP1_TEXTURE_COORD_2);
    glColor4f(0.125f, 0.25f, 0.5f, 0.75f);
    glNormal3f(0.0f, 0.6f, 0.8f);
    glTexCoord4f(0.3f, 0.4f, 0.5f, 0.6f);
    glBegin(GL_POINTS);
    glEvalCoord1f(0.5f);
    glEnd();
    glEvalCoord1f(0.5f); /* outside glBegin/glEnd too */
    float c[4], n[3], tx[4];
    glGetFloatv(GL_CURRENT_COLOR, c);
    glGetFloatv(GL_CURRENT_NORMAL, n);
    glGetFloatv(GL_CURRENT_TEXTURE_COORDS, tx);
    check_true("current_color_unchanged", c[0] == 0.125f && c[1] == 0.25f && c[2] == 0.5f && c[3] == 0.75f,
               "(0.125, 0.25, 0.5, 0.75)");
    check_true("current_normal_unchanged", n[0] == 0.0f && n[1] == 0.6f && n[2] == 0.8f, "(0, 0.6, 0.8)");
    check_true("current_texcoord_unchanged", tx[0] == 0.3f && tx[1] == 0.4f && tx[2] == 0.5f && tx[3] == 0.6f,
               "(0.3, 0.4, 0.5, 0.6)");
    for (GLenum e = GL_MAP1_COLOR_4; e <= GL_MAP1_VERTEX_4; e++) glDisable(e);
    check_error("colors_no_error", GL_NO_ERROR);
}

static void test_surface(void) {
    reset();
    /* A bilinear patch over pixels [8, 56] x [8, 56] (u along x, v along y): EvalMesh2 FILL
     * covers exactly 48 x 48 pixels whatever the grid. */
    float patch[12] = {8, 8, 0, 8, 56, 0, 56, 8, 0, 56, 56, 0}; /* (i=u, j=v): ustride 6, vstride 3 */
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 6, 2, 0, 1, 3, 2, patch);
    glEnable(GL_MAP2_VERTEX_3);
    glMapGrid2f(5, 0, 1, 7, 0, 1);
    glEvalMesh2(GL_FILL, 0, 5, 0, 7);
    readback();
    printf("evalmesh2 FILL: %d pixels\n", lit_count());
    check_int("evalmesh2_fill_pixels", 48 * 48, lit_count());

    /* Half the grid in v: rows j = 0..3 of 7 cover y in [8, 8 + 48*3/7]. */
    clear();
    glEvalMesh2(GL_FILL, 0, 5, 0, 3);
    readback();
    double ytop = 8 + 48.0 * 3 / 7;
    int expect = 48 * (int)(floor(ytop - 0.5) - 8 + 1);
    check_int("evalmesh2_fill_partial", expect, lit_count());

    /* POINT and LINE half a pixel up and right, off the pixel edges: (5+1) x (7+1) points. */
    glTranslatef(0.5f, 0.5f, 0);
    clear();
    glEvalMesh2(GL_POINT, 0, 5, 0, 7);
    readback();
    check_true("evalmesh2_point_count", lit_count() == 48 && pix(8, 8)[0] == 255, "48 points, one at (8, 8)");
    /* glEvalPoint2 equals the mesh point. */
    clear();
    glBegin(GL_POINTS);
    glEvalPoint2(5, 7);
    glEnd();
    readback();
    check_true("evalpoint2_corner", lit_count() == 1 && pix(56, 56)[0] == 255, "one point at (56.5, 56.5)");

    /* LINE: 8 row strips and 6 column strips; the row v = 0 lights x = 8..55 of row 8, the
     * cell interiors stay dark. */
    clear();
    glEvalMesh2(GL_LINE, 0, 5, 0, 7);
    readback();
    int row8 = 0;
    for (int x = 8; x < 56; x++) row8 += pix(x, 8)[0] == 255;
    check_int("evalmesh2_line_bottom_row", 48, row8);
    check_true("evalmesh2_line_cells_empty", pix(32, 32)[0] == 0 && lit_count() < 48 * 48 / 2, "a wire grid");
    /* Column u = 2/5 at x = 8.5 + 19.2 = 27.7 runs over rows 8..55; the row strip v = 1 at
     * y = 56.5 adds row 56. */
    int col = 0;
    for (int y = 0; y < H; y++) col += pix(27, y)[0] == 255;
    check_int("evalmesh2_line_column", 49, col);
    printf("evalmesh2 LINE: %d pixels\n", lit_count());
    glLoadIdentity();

    /* Lit with GL_AUTO_NORMAL: du x dv = +z faces the light (0, 0, 1): full diffuse. Without
     * it the current normal (0, 0, -1) gives only the ambient term. */
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    GLfloat lpos[4] = {0, 0, 1, 0}, white[4] = {1, 1, 1, 1}, black[4] = {0, 0, 0, 1};
    GLfloat dif[4] = {0.5f, 0.75f, 1.0f, 1}, amb[4] = {0.2f, 0.2f, 0.2f, 1};
    glLightfv(GL_LIGHT0, GL_POSITION, lpos);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT0, GL_SPECULAR, black);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, dif);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, white);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, black);
    glNormal3f(0, 0, -1);
    glEnable(GL_AUTO_NORMAL);
    clear();
    glEvalMesh2(GL_FILL, 0, 5, 0, 7);
    readback();
    const unsigned char *c = pix(30, 30);
    printf("auto normal lit: %d %d %d\n", c[0], c[1], c[2]);
    /* 0.2 + 0.5 = 0.7, 0.2 + 0.75 = 0.95, 0.2 + 1 -> 1. */
    check_true("auto_normal_lit", abs(c[0] - 179) <= 1 && abs(c[1] - 242) <= 1 && c[2] == 255, "(179, 242, 255)");
    glDisable(GL_AUTO_NORMAL);
    clear();
    glEvalMesh2(GL_FILL, 0, 5, 0, 7);
    readback();
    c = pix(30, 30);
    check_true("no_auto_normal_uses_current", abs(c[0] - 51) <= 1 && abs(c[1] - 51) <= 1 && abs(c[2] - 51) <= 1,
               "ambient only (51, 51, 51)");
    /* The MAP2_NORMAL map gives the normal when AUTO_NORMAL is off. */
    float nm[12] = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
    glMap2f(GL_MAP2_NORMAL, 0, 1, 6, 2, 0, 1, 3, 2, nm);
    glEnable(GL_MAP2_NORMAL);
    clear();
    glEvalMesh2(GL_FILL, 0, 5, 0, 7);
    readback();
    c = pix(30, 30);
    check_true("map2_normal_lit", abs(c[0] - 179) <= 1 && abs(c[1] - 242) <= 1, "(179, 242, 255)");
    float cn[3];
    glGetFloatv(GL_CURRENT_NORMAL, cn);
    check_true("map2_normal_current_unchanged", cn[2] == -1.0f, "current normal still (0, 0, -1)");
    glDisable(GL_MAP2_NORMAL);
    glDisable(GL_LIGHTING);
    glDisable(GL_MAP2_VERTEX_3);
    check_error("surface_no_error", GL_NO_ERROR);
}

static void test_display_lists(void) {
    reset();
    float line[6] = {5.5f, 20.5f, 0, 50.5f, 20.5f, 0};
    GLuint l = glGenLists(1);
    glNewList(l, GL_COMPILE);
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, line);
    glMapGrid1f(9, 0, 1);
    glEnable(GL_MAP1_VERTEX_3);
    glEvalMesh1(GL_LINE, 0, 9);
    glBegin(GL_POINTS);
    glEvalCoord1f(0.0f); /* the first point again */
    glEvalPoint1(9);
    glEnd();
    glEndList();
    check_error("list_compile_no_error", GL_NO_ERROR);
    GLint order = 0;
    glGetMapiv(GL_MAP1_VERTEX_3, GL_ORDER, &order);
    check_true("list_compile_does_not_execute", order != 2 || !glIsEnabled(GL_MAP1_VERTEX_3), "map not set yet");
    /* The points were copied at compile time. */
    line[1] = line[4] = 40.5f;
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 2, line);
    glCallList(l);
    readback();
    int row20 = 0;
    for (int x = 0; x < W; x++) row20 += pix(x, 20)[0] == 255;
    printf("list: %d pixels in row 20, %d in all\n", row20, lit_count());
    check_int("list_replays_map_and_mesh", 46, row20);
    check_int("list_nothing_elsewhere", 46, lit_count());
    glDeleteLists(l, 1);
    glDisable(GL_MAP1_VERTEX_3);
    check_error("list_no_error", GL_NO_ERROR);
}

int main(void) {
    static unsigned char buf[W * H * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H)) {
        printf("FAIL context\n");
        return 1;
    }
    test_errors();
    test_initial_and_queries();
    test_curve_points();
    test_high_order_and_rational();
    test_colors_and_current();
    test_surface();
    test_display_lists();
    OSMesaDestroyContext(ctx);
    return api_done();
}
