/* EXT_texture_filter_anisotropic accuracy: a checkerboard on a steeply slanted plane (a floor
 * running away from the viewer), drawn with LINEAR_MIPMAP_LINEAR at max anisotropy 1
 * (trilinear), 2, 4, 8 and 16, each image against an independent f64 reference: per pixel
 * the mean of 16 x 16 subsamples of the texture as a piecewise-constant function of its
 * texels (the box-filtered texture over the pixel's area), through the plane's exact
 * projective map (the floor is 8 times deeper at its far edge; footprints run from about 3:1
 * near to 8:1 far, at lambda' up to 2, where the 8-texel checks still show). The plane is
 * given in clip coordinates affine in (s, t), so the map from window to texture coordinates
 * is a homography inverted here in closed form.
 * Only pixels whose four corners lie on the plane count. The figures (mean and max |error|
 * in [0, 1] units) are printed; anisotropic filtering must be measurably closer than
 * trilinear (margins near what softgl measures), and each doubling no worse. */
#define GL_GLEXT_PROTOTYPES
#include "check.h"
#include <GL/glext.h>

#define W 128
#define H 128
#define TS 256     /* texture size */
#ifndef CHECK /* (overridable with -D, for exploring the scene) */
#define CHECK 8    /* checker square, texels */
#define REP_S 0.25 /* texture repeats across the floor (64 texels over 128 pixels) */
#define REP_T 12.0 /* and along it: footprints 3:1 near, up to 8:1 far */
#define WF 8.0     /* w at the far edge (1 at the near one) */
#define TOP 0.5    /* NDC y of the far edge */
#endif
static unsigned char buf[W * H * 4];
static double ref[W * H];
static int inside[W * H];

/* Clip coordinates of plane point (s, t): x = 2s - 1, y = -1 + B t, w = 1 + (WF - 1) t. */
#define B (TOP * WF + 1.0)

static double texel(double s, double t) {
    double u = s * REP_S * TS, v = t * REP_T * TS;
    long iu = (long)floor(u / CHECK), iv = (long)floor(v / CHECK);
    return ((iu + iv) & 1) ? 1.0 : 0.0;
}

/* Window point -> plane (s, t); returns 0 off the plane. */
static int unmap(double wx, double wy, double *s, double *t) {
    double xn = wx / W * 2 - 1, yn = wy / H * 2 - 1;
    double tt = (yn + 1) / (B - yn * (WF - 1));
    double w = 1 + (WF - 1) * tt;
    double ss = (xn * w + 1) / 2;
    *s = ss;
    *t = tt;
    return ss >= 0 && ss <= 1 && tt >= 0 && tt <= 1;
}

static void build_reference(void) {
    for (int py = 0; py < H; py++)
        for (int px = 0; px < W; px++) {
            double s, t;
            int in = 1;
            for (int c = 0; c < 4; c++)
                in &= unmap(px + (c & 1), py + (c >> 1), &s, &t);
            inside[py * W + px] = in;
            if (!in)
                continue;
            double acc = 0;
            for (int j = 0; j < 16; j++)
                for (int i = 0; i < 16; i++) {
                    unmap(px + (i + 0.5) / 16, py + (j + 0.5) / 16, &s, &t);
                    acc += texel(s, t);
                }
            ref[py * W + px] = acc / 256;
        }
}

static void checker_texture(void) {
    static unsigned char lv[TS * TS], nx[TS * TS];
    int n = TS;
    for (int y = 0; y < n; y++)
        for (int x = 0; x < n; x++)
            lv[y * n + x] = ((x / CHECK + y / CHECK) & 1) ? 255 : 0;
    for (int level = 0;; level++) {
        glTexImage2D(GL_TEXTURE_2D, level, GL_LUMINANCE8, n, n, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, lv);
        if (n == 1)
            break;
        int m = n / 2;
        for (int y = 0; y < m; y++)
            for (int x = 0; x < m; x++) {
                int s = lv[2 * y * n + 2 * x] + lv[2 * y * n + 2 * x + 1] + lv[(2 * y + 1) * n + 2 * x] +
                        lv[(2 * y + 1) * n + 2 * x + 1];
                nx[y * m + x] = (unsigned char)((s + 2) / 4);
            }
        memcpy(lv, nx, (size_t)m * m);
        n = m;
    }
}

static void vertex(double s, double t) {
    double w = 1 + (WF - 1) * t;
    glTexCoord2d(s * REP_S, t * REP_T);
    glVertex4d(2 * s - 1, -1 + B * t, 0, w);
}

/* Mean and max |image - reference| over the plane's pixels. */
static void measure(float aniso, double *mean, double *max) {
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY_EXT, aniso);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_QUADS);
    vertex(0, 0);
    vertex(1, 0);
    vertex(1, 1);
    vertex(0, 1);
    glEnd();
    glFinish();
    double sum = 0, mx = 0;
    int n = 0;
    for (int k = 0; k < W * H; k++) {
        if (!inside[k])
            continue;
        double e = fabs(buf[4 * k] / 255.0 - ref[k]);
        sum += e;
        mx = e > mx ? e : mx;
        n++;
    }
    *mean = sum / n;
    *max = mx;
}

int main(void) {
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    if (!check(ctx && OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H), "setup", "a current context"))
        return api_done();
    build_reference();
    int n = 0;
    for (int k = 0; k < W * H; k++)
        n += inside[k];
    printf("  %d pixels on the plane\n", n);
    glViewport(0, 0, W, H);
    checker_texture();
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    check_error("setup_no_error", GL_NO_ERROR);

    /* Twice: as is, and with a swizzle that changes nothing on a luminance texture
     * ((L, L, L, 1) either way) but that softgl's fast sampler does not take, so that both
     * of its samplers are measured (the fixed-point fast one and the float general one). */
    for (int pass = 0; pass < 2; pass++) {
        const char *tag = pass ? "swizzled_" : "";
        if (pass) {
            GLint sw[4] = {GL_RED, GL_RED, GL_RED, GL_ONE};
            glTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_RGBA, sw);
            check_error("swizzle_no_error", GL_NO_ERROR);
        }
        static const float levels[] = {1, 2, 4, 8, 16};
        double mean[5], max[5];
        for (int k = 0; k < 5; k++) {
            measure(levels[k], &mean[k], &max[k]);
            printf("  %s%-10s aniso %2g: mean |error| %.4f, max %.4f\n", tag, k ? "anisotropic" : "trilinear",
                   levels[k], mean[k], max[k]);
        }
        check_error(N("%sdraw_no_error", tag), GL_NO_ERROR);
        /* Margins: softgl measures mean 0.0865 (trilinear), 0.0494, 0.0301, 0.0221, 0.0219
         * (ratios 0.57, 0.35, 0.26, 0.25), both samplers alike to 4 digits. */
        check(mean[4] < 0.30 * mean[0], N("%saniso16_closer", tag), "aniso 16 mean %.4f below 0.30 x trilinear %.4f",
              mean[4], mean[0]);
        check(mean[3] < 0.30 * mean[0], N("%saniso8_closer", tag), "aniso 8 mean %.4f below 0.30 x trilinear %.4f",
              mean[3], mean[0]);
        check(mean[2] < 0.40 * mean[0], N("%saniso4_closer", tag), "aniso 4 mean %.4f below 0.40 x trilinear %.4f",
              mean[2], mean[0]);
        check(mean[1] < 0.65 * mean[0], N("%saniso2_closer", tag), "aniso 2 mean %.4f below 0.65 x trilinear %.4f",
              mean[1], mean[0]);
        for (int k = 1; k < 5; k++)
            check(mean[k] <= mean[k - 1] * 1.02, N("%saniso%g_no_worse_than_%g", tag, levels[k], levels[k - 1]),
                  "mean %.4f no more than %.4f", mean[k], mean[k - 1]);
    }
    OSMesaDestroyContext(ctx);
    return api_done();
}
