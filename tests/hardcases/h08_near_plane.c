/* H08: triangle crossing the near plane. glFrustum(-1,1,-1,1,1,100), identity modelview.
 * Eye A = (-0.5,-0.5,-0.5) (between eye and near plane), B = (0.5,-0.5,-4), C = (0,0.6,-4);
 * R = 255 at A, 0 elsewhere. GL_LESS, clear depth 1.
 * [MUST] coverage matches the homogeneous oracle with the near-plane edge
 * (mismatch_definite == 0); every fragment has D24 in [0, 2^24-1] and |D24 - oracle| <= 2
 * LSB plus 4 f32 ulps of the plane's change across the window (the plane is very steep near
 * the cut, so fragments along the cut are ~0); [MAY] <= 2 LSB flat; color within 1 LSB of the original triangle's
 * field (2.14.8, section 1.3) is reported as max_err_lsb and is [QUALITY]. */
#include "harness.h"

int main(void) {
    hc_begin();
    hc_result r;
    hc_res_init(&r, "H08-near-cut");
    float P[16];
    hc_frustum_f32(-1, 1, -1, 1, 1, 100, P);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -1, 1, 1, 100);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    hc_clear(0, 0, 0, 0, 1);
    static const float E[3][3] = {{-0.5f, -0.5f, -0.5f}, {0.5f, -0.5f, -4}, {0, 0.6f, -4}};
    glBegin(GL_TRIANGLES);
    glColor4ub(255, 0, 0, 255);
    glVertex3fv(E[0]);
    glColor4ub(0, 0, 0, 255);
    glVertex3fv(E[1]);
    glVertex3fv(E[2]);
    glEnd();
    static unsigned char img[HC_N * 4], cov[HC_N];
    static unsigned int d24[HC_N];
    static signed char cls[HC_N];
    static double dist[HC_N];
    hc_read_rgba(img);
    hc_read_d24(d24);
    hc_coverage(img, cov);
    double clip[3][4];
    for (int i = 0; i < 3; i++) hc_xform(P, E[i][0], E[i][1], E[i][2], 1, clip[i]);
    int vp[4] = {0, 0, HC_W, HC_H};
    hc_tri t;
    hc_tri_clip(&t, clip, vp, 0, 1);
    hc_tri_map(&t, hc_tau(64), cls, dist);
    hc_cmp_coverage(&r, cov, cls, dist);
    double maxc = 0, maxd = 0, sumc = 0, maxexcess = -1e9;
    int nin = 0, range_bad = 0, min_d = 1 << 24;
    const double red[3] = {255, 0, 0};
    for (int i = 0; i < HC_N; i++) {
        if (!cov[i]) continue;
        if (d24[i] > 0xFFFFFF) range_bad++;
        if ((int)d24[i] < min_d) min_d = (int)d24[i];
        if (cls[i] != 1) continue;
        double px = i % HC_W + 0.5, py = i / HC_W + 0.5;
        double ec = fabs(img[4 * i] - hc_tri_attr(&t, px, py, red));
        double dz = 16777215.0 * hc_tri_depth(&t, px, py);
        double ed = fabs(d24[i] - dz);
        /* f32 evaluation of a steep depth plane: allow 4 ulp of the plane's change across
         * the window on top of 2 LSB */
        double gx = 16777215.0 * hc_tri_depth(&t, px + 1, py) - dz;
        double gy = 16777215.0 * hc_tri_depth(&t, px, py + 1) - dz;
        double tol = 2 + 4 * ldexp(1, -24) * (fabs(gx) + fabs(gy)) * 64;
        if (ed - tol > maxexcess) maxexcess = ed - tol;
        if (ec > maxc) maxc = ec;
        if (ed > maxd) maxd = ed;
        sumc += ec;
        nin++;
    }
    r.max_err_lsb = maxc;
    r.mean_err_lsb = nin ? sumc / nin : 0;
    hc_extra(&r, "\"fragments_in\":%d,\"max_depth_err_lsb\":%.3g,\"min_d24\":%d", nin, maxd, min_d);
    hc_must(&r, nin > 100, "too few fragments");
    hc_must(&r, r.mismatch_definite == 0, "coverage");
    hc_must(&r, range_bad == 0, "depth out of range");
    hc_must(&r, maxexcess <= 0, "depth error > 2 LSB + f32 plane tolerance");
    hc_may(&r, maxd <= 2);
    hc_quality(&r, maxc <= 1);
    hc_no_error(&r);
    report(&r);
    return hc_end();
}
