/* H19: mipmap LOD selection (3.8.8, 3.8.9). Viewport 256x256 (context re-bound to a 256x256
 * buffer), pixel ortho 0..256. 256x256 texture, levels 0..8 solid, level k -> R = 30k.
 * Screen-aligned L x L quads centred on (128,128) with s,t in [0,1]: rho = 256/L,
 * lambda = log2 rho. The pixel (128,128) is read. REPLACE, CLAMP_TO_EDGE.
 * (a) L = 256,128,64,32 -> lambda 0..3: NEAREST_MIPMAP_NEAREST levels 0..3 exact;
 *     LINEAR_MIPMAP_LINEAR +-1 of 30*lambda.                                     [MUST]
 * (b) NEAREST_MIPMAP_NEAREST, MAG NEAREST: lambda 0.45,0.55,1.45,1.55,2.45,2.55 -> levels
 *     0,1,1,2,2,3.                                                                  [MUST]
 * (c) LINEAR_MIPMAP_LINEAR lambda 1.25 -> 0.75*30 + 0.25*60 = 37.5, +-1; lambda from readback. [MUST]
 * (d) MAG LINEAR + MIN NEAREST_MIPMAP_NEAREST -> c = 0.5, lambda 0.3 magnified: level 0 with
 *     LINEAR filtering. Level 0 has G stripes (odd columns 200) so LINEAR (blend) and NEAREST
 *     (0/200) differ; checked on row 128 where the LINEAR weight is in [0.25, 0.75], +-4.
 *     MAG NEAREST + MIN LINEAR_MIPMAP_LINEAR -> c = 0, lambda 0.3 minified: R = 0.3*30 = 9, +-1. [MUST]
 * (e) quad rotated 45 deg with lambda 1.25 along its axes, LINEAR_MIPMAP_LINEAR: R between the
 *     values for rho/sqrt2 and rho*sqrt2 (lambda 0.75..1.75 -> 22.5..52.5, +-1).           [MAY]
 * (f) level 5 missing -> incomplete -> the untextured color (51,102,153).             [MUST]
 * (g) BASE_LEVEL 2, MAX_LEVEL 4, MIN_LOD 1.5, MAX_LOD 2.5; LOD bias +1 (object and unit). [MUST]
 *     rho is measured in texels of the level_base image (64x64): lambda_base = log2(64/L).
 *     Default LODs: L=256 (lambda -2, magnified) -> level 2 (60); L=2 (lambda 5) -> q=4 (120).
 *     Clamped, NEAREST_MIPMAP_NEAREST: L=256 and L=64 -> lambda 1.5 -> base+ceil(2)-1 = level
 *     3 (90); L=8 (lambda 3 -> 2.5) -> level 4 (120). LINEAR_MIPMAP_LINEAR: L=256 -> 1.5 ->
 *     half levels 3,4 (105); L=8 -> 2.5, base+lambda >= q -> level 4 (120).
 *     Bias +1 (object GL_TEXTURE_LOD_BIAS, and unit TEXTURE_FILTER_CONTROL) at L=64 (lambda
 *     0 -> 1): level 3 (90) instead of 60; at L=256 (-2 -> -1) still magnified (60).
 *     Note lambda = 1.5 exactly (MIN_LOD) sits on a NEAREST boundary by construction; the
 *     3.8.9 formula is exact there (level 3), round-half-up implementations pick level 4. */
#include "harness.h"

#define BW 256
#define BH 256
static unsigned char big[BW * BH * 4];
static GLuint tex;
static unsigned char lvl[256 * 256 * 4];

static void fill_level(int k, int w, int stripes) {
    for (int i = 0; i < w * w; i++) {
        lvl[4 * i] = (unsigned char)(30 * k);
        lvl[4 * i + 1] = (unsigned char)(stripes && ((i % w) & 1) ? 200 : 0);
        lvl[4 * i + 2] = 0;
        lvl[4 * i + 3] = 255;
    }
    glTexImage2D(GL_TEXTURE_2D, k, GL_RGBA8, w, w, 0, GL_RGBA, GL_UNSIGNED_BYTE, lvl);
}

static void make_tex(int stripes0, int skip) {
    if (tex) glDeleteTextures(1, &tex);
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (int k = 0; k <= 8; k++)
        if (k != skip) fill_level(k, 256 >> k, k == 0 && stripes0);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

static void filters(GLenum min, GLenum mag) {
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, min);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, mag);
}

static void setup(void) {
    hc_reset_state();
    glViewport(0, 0, BW, BH);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, BW, 0, BH, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0, 0, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
}

static void quad(double L, double angle_deg) {
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    glPushMatrix();
    glTranslatef(128, 128, 0);
    glRotatef((float)angle_deg, 0, 0, 1);
    float h = (float)(L / 2);
    glColor4ub(51, 102, 153, 255);
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0), glVertex2f(-h, -h);
    glTexCoord2f(1, 0), glVertex2f(h, -h);
    glTexCoord2f(1, 1), glVertex2f(h, h);
    glTexCoord2f(0, 1), glVertex2f(-h, h);
    glEnd();
    glPopMatrix();
    glDisable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
}

static void center(unsigned char *p) { glReadPixels(128, 128, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p); }

static double L_of(double lambda) { return 256.0 / pow(2.0, lambda); }

/* One case: expected R (+-tol), G = 0, B = 0. */
static void rcase(const char *name, double L, double ang, double want, double tol, int must) {
    hc_result r;
    hc_res_init(&r, "H19-%s", name);
    setup();
    quad(L, ang);
    unsigned char p[4];
    center(p);
    hc_extra(&r, "\"L\":%.4f,\"got\":[%d,%d,%d],\"expected_R\":%.4g", L, p[0], p[1], p[2], want);
    int ok = fabs(p[0] - want) <= tol && p[1] == 0 && p[2] == 0;
    if (must) hc_must(&r, ok, "level/color");
    else hc_may(&r, ok);
    hc_no_error(&r);
    report(&r);
}

static const char *fname(GLenum f) {
    return f == GL_NEAREST_MIPMAP_NEAREST ? "nmn" : f == GL_LINEAR_MIPMAP_LINEAR ? "lml" : "other";
}

int main(void) {
    hc_begin();
    if (!OSMesaMakeCurrent(hc_ctx, big, GL_UNSIGNED_BYTE, BW, BH)) hc_die("OSMesaMakeCurrent 256x256");
    char name[96];
    make_tex(0, -1);

    /* (a) */
    const GLenum fa[2] = {GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_LINEAR};
    for (int f = 0; f < 2; f++) {
        filters(fa[f], GL_NEAREST);
        for (int k = 0; k <= 3; k++) {
            snprintf(name, sizeof name, "a-%s-L%d", fname(fa[f]), 256 >> k);
            rcase(name, 256 >> k, 0, 30 * k, f ? 1 : 0, 1);
        }
    }
    /* (b) */
    filters(GL_NEAREST_MIPMAP_NEAREST, GL_NEAREST);
    const double lb[6] = {0.45, 0.55, 1.45, 1.55, 2.45, 2.55};
    const int lv[6] = {0, 1, 1, 2, 2, 3};
    for (int i = 0; i < 6; i++) {
        snprintf(name, sizeof name, "b-lambda%.2f", lb[i]);
        rcase(name, L_of(lb[i]), 0, 30 * lv[i], 0, 1);
    }
    /* (c) */
    {
        hc_result r;
        hc_res_init(&r, "H19-c-lml-lambda1.25");
        filters(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR);
        setup();
        quad(L_of(1.25), 0);
        unsigned char p[4];
        center(p);
        double lam = 1 + (p[0] - 30) / 30.0;
        hc_extra(&r, "\"got\":[%d,%d,%d],\"expected_R\":37.5,\"lambda_from_readback\":%.4f", p[0], p[1], p[2], lam);
        hc_must(&r, fabs(p[0] - 37.5) <= 1 && p[1] == 0 && p[2] == 0, "0.75*c1 + 0.25*c2");
        hc_no_error(&r);
        report(&r);
    }
    /* (d) first half: c = 0.5, lambda 0.3 magnified -> level 0 LINEAR (stripes blended) */
    {
        hc_result r;
        hc_res_init(&r, "H19-d-magLINEAR-minNMN-lambda0.3");
        make_tex(1, -1);
        filters(GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR);
        setup();
        double L = L_of(0.3);
        quad(L, 0);
        static unsigned char rowp[BW * 4];
        glReadPixels(0, 128, BW, 1, GL_RGBA, GL_UNSIGNED_BYTE, rowp);
        int checked = 0, bad = 0, nearest_like = 0;
        double maxe = 0;
        for (int x = 0; x < BW; x++) {
            double px = x + 0.5, x0 = 128 - L / 2;
            if (px < x0 + 2 || px > x0 + L - 2) continue;
            double u = 256.0 * (px - x0) / L;
            double a = u - 0.5 - floor(u - 0.5);
            int i0 = (int)floor(u - 0.5);
            if (a < 0.25 || a > 0.75) continue;
            double g0 = (i0 & 1) ? 200 : 0, g1 = ((i0 + 1) & 1) ? 200 : 0;
            double want = (1 - a) * g0 + a * g1;
            int got = rowp[4 * x + 1];
            checked++;
            if (fabs(got - want) > maxe) maxe = fabs(got - want);
            if (fabs(got - want) > 4 || rowp[4 * x] != 0) bad++;
            if (got == 0 || got == 200) nearest_like++;
        }
        hc_extra(&r, "\"checked\":%d,\"bad\":%d,\"nearest_like\":%d,\"max_err\":%.3g", checked, bad, nearest_like, maxe);
        hc_must(&r, checked > 50 && bad == 0, "level 0 with LINEAR (magnified)");
        hc_no_error(&r);
        report(&r);
        make_tex(0, -1);
    }
    /* (d) second half: c = 0, lambda 0.3 minified -> 0.7*level0 + 0.3*level1 */
    filters(GL_LINEAR_MIPMAP_LINEAR, GL_NEAREST);
    rcase("d-magNEAREST-minLML-lambda0.3", L_of(0.3), 0, 9, 1, 1);
    /* (e) */
    filters(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR);
    {
        hc_result r;
        hc_res_init(&r, "H19-e-rotated45-lambda1.25");
        setup();
        quad(L_of(1.25), 45);
        unsigned char p[4];
        center(p);
        double lam = 1 + (p[0] - 30) / 30.0;
        hc_extra(&r, "\"got\":[%d,%d,%d],\"range_R\":[22.5,52.5],\"lambda_from_readback\":%.4f", p[0], p[1], p[2], lam);
        hc_may(&r, p[0] >= 21.5 && p[0] <= 53.5 && p[1] == 0 && p[2] == 0);
        hc_no_error(&r);
        report(&r);
    }
    /* (f) */
    {
        hc_result r;
        hc_res_init(&r, "H19-f-incomplete-missing-level5");
        make_tex(0, 5);
        filters(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR);
        setup();
        quad(256, 0);
        unsigned char p[4];
        center(p);
        hc_extra(&r, "\"got\":[%d,%d,%d],\"expected\":[51,102,153]", p[0], p[1], p[2]);
        hc_must(&r, p[0] == 51 && p[1] == 102 && p[2] == 153, "texturing disabled for an incomplete texture");
        hc_no_error(&r);
        report(&r);
        make_tex(0, -1);
    }
    /* (g) */
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 2);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 4);
    filters(GL_NEAREST_MIPMAP_NEAREST, GL_NEAREST);
    /* u = s * (width of the level_base image) (3.8.8): with base 2 (64x64) lambda_base =
     * log2(64 / L). */
    rcase("g-base2-max4-defaultlod-L256-lambda-2", 256, 0, 60, 0, 1);
    rcase("g-base2-max4-defaultlod-L2-lambda5", 2, 0, 120, 0, 1);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, 1.5f);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, 2.5f);
    /* lambda = 1.5 exactly (MIN_LOD): ceil(1.5 + 1/2) - 1 = 1 -> level 3 */
    rcase("g-nmn-clamped-L256-lambda-2", 256, 0, 90, 0, 1);
    rcase("g-nmn-clamped-L64-lambda0", 64, 0, 90, 0, 1);
    /* lambda = 2.5 (MAX_LOD): ceil(3) - 1 = 2 -> level 4 */
    rcase("g-nmn-clamped-L8-lambda3", 8, 0, 120, 0, 1);
    filters(GL_LINEAR_MIPMAP_LINEAR, GL_NEAREST);
    rcase("g-lml-clamped-L256-lambda-2", 256, 0, 105, 1, 1);
    rcase("g-lml-clamped-L8-lambda3", 8, 0, 120, 1, 1);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, -1000);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, 1000);
    filters(GL_NEAREST_MIPMAP_NEAREST, GL_NEAREST);
    rcase("g-nobias-L64-lambda0", 64, 0, 60, 0, 1);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, 1.0f);
    rcase("g-bias-object+1-L64-lambda0", 64, 0, 90, 0, 1);
    rcase("g-bias-object+1-L256-lambda-2", 256, 0, 60, 0, 1);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, 0.0f);
    glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, 1.0f);
    rcase("g-bias-unit+1-L64-lambda0", 64, 0, 90, 0, 1);
    glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, 0.0f);

    glDeleteTextures(1, &tex);
    if (!OSMesaMakeCurrent(hc_ctx, hc_fb, GL_UNSIGNED_BYTE, HC_W, HC_H)) hc_die("OSMesaMakeCurrent back");
    return hc_end();
}
