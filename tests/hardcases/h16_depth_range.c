/* H16: depth range (2.11.1), pixel ortho; quads at z = +1 (z_ndc = -1) and z = -1 (+1).
 * (a) glDepthRange(0.25,0.75): D24 = 4194304 and 12582911 (+-1).
 * (b) glDepthRange(-1,2): clamped; GL_DEPTH_RANGE reads (0,1); D24 = 0 and 16777215 (+-1).
 * (c) glDepthRange(1,0) + GL_GREATER + glClearDepth(0) gives the same occlusion as the normal
 *     range with GL_LESS, and D24 mirrored (+-1).
 * (d) glClearDepth(2.0): clamped, D24 = 16777215, GL_DEPTH_CLEAR_VALUE reads 1.
 * (The polygon-offset clamp (e) needs glPolygonOffset: not in this feature set.)
 * [MUST] all. */
#include "harness.h"

static void quad(float x0, float x1, float z) {
    glBegin(GL_QUADS);
    glVertex3f(x0, 0, z);
    glVertex3f(x1, 0, z);
    glVertex3f(x1, 64, z);
    glVertex3f(x0, 64, z);
    glEnd();
}

static long near_far(double a, double b, unsigned int *dn, unsigned int *df) {
    glDepthRange(a, b);
    glEnable(GL_DEPTH_TEST); /* depth is written only with the test enabled */
    glDepthFunc(GL_ALWAYS);
    hc_clear(0, 0, 0, 0, 0.5);
    quad(0, 32, 1);
    quad(32, 64, -1);
    *dn = hc_read_d24_at(10, 10);
    *df = hc_read_d24_at(50, 10);
    glDepthRange(0, 1);
    glDepthFunc(GL_LESS);
    glDisable(GL_DEPTH_TEST);
    return 0;
}

int main(void) {
    hc_begin();
    unsigned int dn, df;
    {
        hc_result r;
        hc_res_init(&r, "H16-a-0.25-0.75");
        near_far(0.25, 0.75, &dn, &df);
        hc_extra(&r, "\"d_near\":%u,\"d_far\":%u", dn, df);
        hc_must(&r, labs((long)dn - 4194304) <= 1 && labs((long)df - 12582911) <= 1, "values");
        hc_no_error(&r);
        report(&r);
    }
    {
        hc_result r;
        hc_res_init(&r, "H16-b-clamp");
        glDepthRange(-1, 2);
        double q[2] = {-5, -5};
        glGetDoublev(GL_DEPTH_RANGE, q);
        near_far(-1, 2, &dn, &df);
        hc_extra(&r, "\"range\":[%g,%g],\"d_near\":%u,\"d_far\":%u", q[0], q[1], dn, df);
        hc_must(&r, q[0] == 0 && q[1] == 1, "GL_DEPTH_RANGE not clamped");
        hc_must(&r, dn <= 1 && df >= 16777214, "values");
        hc_no_error(&r);
        report(&r);
    }
    {
        hc_result r;
        hc_res_init(&r, "H16-c-reversed");
        static unsigned char a[HC_N * 4], b[HC_N * 4];
        static unsigned int da[HC_N], db[HC_N];
        for (int pass = 0; pass < 2; pass++) {
            glEnable(GL_DEPTH_TEST);
            if (pass == 0) {
                glDepthRange(0, 1);
                glDepthFunc(GL_LESS);
                hc_clear(0, 0, 0, 0, 1);
            } else {
                glDepthRange(1, 0);
                glDepthFunc(GL_GREATER);
                hc_clear(0, 0, 0, 0, 0);
            }
            /* far green quad drawn after near red quad; overlap x in [20,44) must stay red */
            glColor4ub(255, 0, 0, 255);
            quad(0, 44, 0.5f);
            glColor4ub(0, 255, 0, 255);
            quad(20, 64, -0.5f);
            glColor4ub(0, 0, 255, 255);
            quad(0, 10, 0.9f); /* nearest: must show */
            hc_read_rgba(pass ? b : a);
            hc_read_d24(pass ? db : da);
        }
        glDepthRange(0, 1);
        glDepthFunc(GL_LESS);
        glDisable(GL_DEPTH_TEST);
        long cd = 0, dd = 0;
        for (int i = 0; i < HC_N; i++) {
            cd += memcmp(a + 4 * i, b + 4 * i, 4) != 0;
            dd += labs((long)db[i] - (16777215 - (long)da[i])) > 1;
        }
        int red = a[4 * (10 * HC_W + 30)] == 255 && a[4 * (10 * HC_W + 30) + 1] == 0;
        int blue = a[4 * (10 * HC_W + 5) + 2] == 255;
        hc_extra(&r, "\"color_diff\":%ld,\"depth_not_mirrored\":%ld", cd, dd);
        hc_must(&r, red && blue, "normal-range occlusion wrong");
        hc_must(&r, cd == 0, "reversed-range occlusion differs");
        hc_must(&r, dd == 0, "reversed depth not mirrored");
        hc_no_error(&r);
        report(&r);
    }
    {
        hc_result r;
        hc_res_init(&r, "H16-d-cleardepth-2");
        glClearDepth(2.0);
        glClear(GL_DEPTH_BUFFER_BIT);
        double q = -1;
        glGetDoublev(GL_DEPTH_CLEAR_VALUE, &q);
        unsigned int d = hc_read_d24_at(7, 9);
        glClearDepth(1.0);
        hc_extra(&r, "\"d24\":%u,\"clear_value\":%g", d, q);
        hc_must(&r, d == 16777215, "clear depth not clamped to 1");
        hc_must(&r, q == 1, "GL_DEPTH_CLEAR_VALUE not clamped");
        hc_no_error(&r);
        report(&r);
    }
    return hc_end();
}
