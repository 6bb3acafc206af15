/* H14: depth precision with n = 1e-4, f = 1e6 (glFrustum(-n,n,-n,n,n,f)). Screen-filling
 * quads at eye depths z_e, one per frame, depth func ALWAYS, depth writes on; D24 at (32,32).
 * The oracle uses the f32 projection entries (-(f+n)/(f-n) rounds to exactly -1.0f).
 * [MUST] monotone non-decreasing in distance; endpoints exact (0 at z_e = -n, 2^24-1 at
 * z_e = -f) when drawn; every z_e strictly inside (n, f) is drawn (not clipped).
 * [MAY] |D24 - oracle| <= 2 LSB (max_err_lsb). */
#include "harness.h"

int main(void) {
    hc_begin();
    hc_result r;
    hc_res_init(&r, "H14-depth-table");
    const double n = 1e-4, f = 1e6;
    static const double ze[] = {-1e-4, -2e-4, -1e-3, -1e-2, -0.1, -1, -10, -100, -101,
                                -1000, -1e4, -1e6};
    const int nz = (int)(sizeof ze / sizeof ze[0]);
    float P[16];
    hc_frustum_f32(-n, n, -n, n, n, f, P);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-n, n, -n, n, n, f);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    /* GL writes depth only when the depth test is enabled (4.1.6), so "test off, writes on"
     * is realised as GL_DEPTH_TEST + GL_ALWAYS. */
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    unsigned int d[16];
    int drawn[16];
    double maxerr = 0;
    char tab[1024] = "";
    for (int k = 0; k < nz; k++) {
        glClearDepth(0.3); /* a value no case produces, to detect "not drawn" */
        glClear(GL_DEPTH_BUFFER_BIT | GL_COLOR_BUFFER_BIT);
        float z = (float)ze[k], s = (float)(2 * fabs(ze[k]));
        glColor4ub(255, 255, 255, 255);
        glBegin(GL_QUADS);
        glVertex3f(-s, -s, z);
        glVertex3f(s, -s, z);
        glVertex3f(s, s, z);
        glVertex3f(-s, s, z);
        glEnd();
        unsigned char px[4];
        glReadPixels(32, 32, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
        drawn[k] = px[3] != 0;
        d[k] = hc_read_d24_at(32, 32);
        double clip[4];
        hc_xform(P, 0, 0, z, 1, clip);
        double zw = (clip[2] / clip[3] + 1) / 2;
        if (zw < 0) zw = 0;
        if (zw > 1) zw = 1;
        double orc = zw * 16777215.0;
        if (drawn[k] && fabs(d[k] - orc) > maxerr) maxerr = fabs(d[k] - orc);
        size_t l = strlen(tab);
        snprintf(tab + l, sizeof tab - l, "%s[%g,%u,%.1f,%d]", k ? "," : "", ze[k], d[k], orc,
                 drawn[k]);
        int inside = k > 0 && k < nz - 1;
        if (inside) hc_must(&r, drawn[k], "quad strictly inside (n,f) not drawn");
    }
    int mono = 1;
    for (int k = 1; k < nz; k++)
        if (drawn[k] && drawn[k - 1] && d[k] < d[k - 1]) mono = 0;
    hc_must(&r, mono, "D24 not monotone");
    if (drawn[0]) hc_must(&r, d[0] == 0, "near endpoint not 0");
    if (drawn[nz - 1]) hc_must(&r, d[nz - 1] == 0xFFFFFF, "far endpoint not 2^24-1");
    hc_extra(&r, "\"near_drawn\":%d,\"far_drawn\":%d", drawn[0], drawn[nz - 1]);
    r.max_err_lsb = maxerr;
    hc_may(&r, maxerr <= 2);
    hc_extra(&r, "\"table_ze_d24_oracle_drawn\":[%s]", tab);
    hc_no_error(&r);
    report(&r);
    return hc_end();
}
