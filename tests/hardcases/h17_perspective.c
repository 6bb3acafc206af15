/* H17: perspective-correct interpolation on a receding plane (3.5.1).
 * glFrustum(-1,1,-1,1,1,100), viewport 256x256 (the context is re-bound to a 256x256 buffer).
 * Floor quad at y_e = -1 from z_e = -1 to z_e = -100; attribute a = (-z_e - 1)/99 is affine
 * over the plane in eye space, R = 255 a, s = a, t = 0.5. On that plane y_ndc = 1/z_e, so the
 * exact value at a pixel centre is a = (-1/y_ndc - 1)/99 (the oracle, f64).
 * Pass 1: texturing off, read R. Pass 2: 256x1 NEAREST texture (CLAMP_TO_EDGE), REPLACE,
 * texel i = (0, i, 0); read G, expect floor(256 s).
 * Each pass is drawn as two triangles (diagonal near-left -> far-right) and as one GL_QUADS.
 * Only pixels at least 1.5 px inside the trapezoid are evaluated. The catalog's quad makes the
 * second triangle of the split a sliver, so a "wide" variant (far edge x_e = +-100, spanning
 * the viewport; still affine in eye space) repeats the NICEST cases with a real seam.
 * [QUALITY] color max_err_lsb <= 1.0 for each hint (FASTEST, DONT_CARE, NICEST).
 * [MUST] texel index exact (hint NICEST) except where 256 s is within 2^-9 texel of a texel
 *        boundary (tau_s read as 2^-9 of a texel: f32 s/q has ~2^-15 absolute error at u=256).
 * [MUST] the test discriminates: somewhere the result is >= 50 LSB away from the affine
 *        (screen-linear) prediction.
 * [MUST] seam: for horizontally adjacent pixels on opposite sides of the split diagonal, the
 *        difference of their errors is <= 1 LSB (hint NICEST). */
#include "harness.h"

#define BW 256
#define BH 256
static unsigned char big[BW * BH * 4];
static unsigned char img[BW * BH * 4];

/* window-space vertex positions (for the affine prediction and the diagonal side test) */
static double vwx[4], vwy[4];
static const double va[4] = {0, 0, 1, 1};

static double xf = 1; /* far half-width: 1 (the catalog's quad) or 100 ("wide") */

static void project(void) {
    const double ve[4][3] = {{-1, -1, -1}, {1, -1, -1}, {xf, -1, -100}, {-xf, -1, -100}};
    for (int i = 0; i < 4; i++) {
        double w = -ve[i][2];
        vwx[i] = 128 + 128 * ve[i][0] / w;
        vwy[i] = 128 + 128 * ve[i][1] / w;
    }
}

static double oracle_a(double px, double py) {
    double yn = py / 128.0 - 1.0;
    return (-1.0 / yn - 1.0) / 99.0;
}

/* Evaluated pixels: >= 1.5 px inside the trapezoid. */
static int inside(double px, double py) {
    for (int i = 0; i < 4; i++) {
        int j = (i + 1) % 4;
        double ex = vwx[j] - vwx[i], ey = vwy[j] - vwy[i];
        double d = (ex * (py - vwy[i]) - ey * (px - vwx[i])) / sqrt(ex * ex + ey * ey);
        if (!(d > 1.5)) return 0;
    }
    return 1;
}

/* Which triangle of the split (v0,v1,v2)/(v0,v2,v3): 0 = below/right of the diagonal v0-v2. */
static int side(double px, double py) {
    double o = (vwx[2] - vwx[0]) * (py - vwy[0]) - (vwy[2] - vwy[0]) * (px - vwx[0]);
    return o > 0 ? 1 : 0;
}

/* Screen-linear prediction within the triangle containing p. */
static double affine_a(double px, double py) {
    int t = side(px, py);
    int i0 = 0, i1 = t ? 2 : 1, i2 = t ? 3 : 2;
    double x0 = vwx[i0], y0 = vwy[i0], x1 = vwx[i1], y1 = vwy[i1], x2 = vwx[i2], y2 = vwy[i2];
    double det = (x1 - x0) * (y2 - y0) - (x2 - x0) * (y1 - y0);
    double b1 = ((px - x0) * (y2 - y0) - (x2 - x0) * (py - y0)) / det;
    double b2 = ((x1 - x0) * (py - y0) - (px - x0) * (y1 - y0)) / det;
    return (1 - b1 - b2) * va[i0] + b1 * va[i1] + b2 * va[i2];
}

static void setup(void) {
    hc_reset_state();
    glViewport(0, 0, BW, BH);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -1, 1, 1, 100);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
}

static void vtx(int i) {
    const float ve[4][3] = {{-1, -1, -1}, {1, -1, -1}, {(float)xf, -1, -100}, {-(float)xf, -1, -100}};
    glColor4f((float)va[i], 0, 0, 1);
    glTexCoord2f((float)va[i], 0.5f);
    glVertex3f(ve[i][0], ve[i][1], ve[i][2]);
}

static void draw(int quads) {
    if (quads) {
        glBegin(GL_QUADS);
        vtx(0), vtx(1), vtx(2), vtx(3);
        glEnd();
    } else {
        glBegin(GL_TRIANGLES);
        vtx(0), vtx(1), vtx(2);
        vtx(0), vtx(2), vtx(3);
        glEnd();
    }
}

static void readback(void) {
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, BW, BH, GL_RGBA, GL_UNSIGNED_BYTE, img);
}

static GLuint tex;

static void color_case(GLenum hint, const char *hname, int quads) {
    hc_result r;
    hc_res_init(&r, "H17-color-%s%s-%s", xf > 1 ? "wide-" : "", quads ? "quads" : "tris", hname);
    setup();
    glHint(GL_PERSPECTIVE_CORRECTION_HINT, hint);
    glDisable(GL_TEXTURE_2D);
    draw(quads);
    readback();
    double maxe[2] = {0, 0}, sum = 0, max_aff = 0, seam = 0;
    long n = 0;
    static double err[BW * BH];
    static unsigned char ok[BW * BH];
    for (int y = 0; y < BH; y++)
        for (int x = 0; x < BW; x++) {
            double px = x + 0.5, py = y + 0.5;
            ok[y * BW + x] = (unsigned char)inside(px, py);
            if (!ok[y * BW + x]) continue;
            double want = 255.0 * oracle_a(px, py);
            double got = img[4 * (y * BW + x)];
            double e = got - want;
            err[y * BW + x] = e;
            int s = side(px, py);
            if (fabs(e) > maxe[s]) maxe[s] = fabs(e);
            sum += fabs(e);
            n++;
            double aff = fabs(got - 255.0 * affine_a(px, py));
            if (aff > max_aff) max_aff = aff;
        }
    for (int y = 0; y < BH; y++)
        for (int x = 0; x + 1 < BW; x++) {
            int i = y * BW + x;
            if (!ok[i] || !ok[i + 1]) continue;
            if (side(x + 0.5, y + 0.5) == side(x + 1.5, y + 0.5)) continue;
            double d = fabs(err[i] - err[i + 1]);
            if (d > seam) seam = d;
        }
    r.max_err_lsb = fmax(maxe[0], maxe[1]);
    r.mean_err_lsb = n ? sum / n : 0;
    hc_extra(&r, "\"pixels\":%ld,\"max_err_tri_a\":%.4g,\"max_err_tri_b\":%.4g", n, maxe[0], maxe[1]);
    hc_extra(&r, "\"max_dist_from_affine_lsb\":%.4g,\"seam_err_diff_lsb\":%.4g", max_aff, seam);
    /* worked example: row y_ndc = -0.5 (window y = 64), z_e = -2, R ~= 2.6 */
    hc_extra(&r, "\"row64_center_R\":%d", img[4 * (64 * BW + 128)]);
    hc_quality(&r, r.max_err_lsb <= 1.0);
    hc_must(&r, n > 1000, "enough evaluated pixels");
    hc_must(&r, max_aff >= 50, "test discriminates from the affine prediction");
    if (hint == GL_NICEST && !quads) hc_must(&r, seam <= 1.0, "no seam across the diagonal");
    glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_DONT_CARE);
    hc_no_error(&r);
    report(&r);
}

static void tex_case(int quads) {
    hc_result r;
    hc_res_init(&r, "H17-texel-%s%s", xf > 1 ? "wide-" : "", quads ? "quads" : "tris");
    setup();
    glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    draw(quads);
    glDisable(GL_TEXTURE_2D);
    readback();
    long n = 0, mism = 0, amb = 0, far_aff = 0;
    int maxd = 0;
    for (int y = 0; y < BH; y++)
        for (int x = 0; x < BW; x++) {
            double px = x + 0.5, py = y + 0.5;
            if (!inside(px, py)) continue;
            double u = 256.0 * oracle_a(px, py);
            if (fabs(u - floor(u + 0.5)) < ldexp(1, -9)) {
                amb++;
                continue;
            }
            int want = (int)floor(u);
            if (want > 255) want = 255;
            int got = img[4 * (y * BW + x) + 1];
            n++;
            if (got != want) {
                mism++;
                if (abs(got - want) > maxd) maxd = abs(got - want);
            }
            double ua = 256.0 * affine_a(px, py);
            if (fabs(got - floor(ua)) >= 50) far_aff++;
        }
    r.mismatch_definite = mism;
    hc_extra(&r, "\"pixels\":%ld,\"ambiguous\":%ld,\"max_index_err\":%d,\"pixels_50_from_affine\":%ld",
             n, amb, maxd, far_aff);
    hc_must(&r, n > 1000, "enough evaluated pixels");
    hc_must(&r, mism == 0, "texel index exact");
    hc_must(&r, far_aff > 0, "test discriminates from the affine prediction");
    glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_DONT_CARE);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    hc_no_error(&r);
    report(&r);
}

int main(void) {
    hc_begin();
    if (!OSMesaMakeCurrent(hc_ctx, big, GL_UNSIGNED_BYTE, BW, BH)) hc_die("OSMesaMakeCurrent 256x256");
    project();
    unsigned char texels[256 * 3];
    for (int i = 0; i < 256; i++) {
        texels[3 * i] = 0;
        texels[3 * i + 1] = (unsigned char)i;
        texels[3 * i + 2] = 0;
    }
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, 256, 1, 0, GL_RGB, GL_UNSIGNED_BYTE, texels);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    hc_drain_errors();
    const GLenum hints[3] = {GL_FASTEST, GL_DONT_CARE, GL_NICEST};
    const char *hn[3] = {"fastest", "dont_care", "nicest"};
    for (int q = 0; q < 2; q++)
        for (int h = 0; h < 3; h++) color_case(hints[h], hn[h], q);
    tex_case(0);
    tex_case(1);
    /* "wide": far edge spans the viewport, so both triangles of the split are large and the
     * seam check has pixels on both sides. */
    xf = 100;
    project();
    color_case(GL_NICEST, "nicest", 0);
    color_case(GL_NICEST, "nicest", 1);
    tex_case(0);
    glDeleteTextures(1, &tex);
    return hc_end();
}
