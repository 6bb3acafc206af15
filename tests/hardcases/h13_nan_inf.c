/* H13: NaN / Inf inputs (2.1.1: unspecified result, but no interruption or termination).
 * [UNSPEC] triangles with x = NaN, +Inf, -Inf, or w = NaN; NaN in glColor4f and glDepthRange;
 * NaN matrix: no crash, bounded time ([MUST] < 1 s, [QUALITY] < 100 ms).
 * [QUALITY] the non-finite triangle produces no fragments.
 * [MUST] a valid triangle drawn afterwards renders exactly as in a clean run (no poisoned
 * state), also after a NaN glLoadMatrixf replaced by glLoadIdentity and a NaN glDepthRange
 * replaced by glDepthRange(0,1).
 * [MUST] negative zero behaves as zero (vertex coordinates, color, depth range, clear). */
#include "harness.h"

static unsigned char ref[HC_N * 4], img[HC_N * 4];
static unsigned int refd[HC_N], imgd[HC_N];

static void valid(void) {
    glBegin(GL_TRIANGLES);
    glColor4ub(255, 0, 0, 255);
    glVertex3f(3.3f, 4.7f, 0.2f);
    glColor4ub(0, 255, 0, 255);
    glVertex3f(60.9f, 12.2f, -0.4f);
    glColor4ub(0, 0, 255, 255);
    glVertex3f(17.1f, 55.6f, 0.7f);
    glEnd();
}

static void bad_tri(int k) {
    float nan = NAN, inf = INFINITY;
    glColor4ub(255, 255, 255, 255);
    glBegin(GL_TRIANGLES);
    if (k == 3) glVertex4f(10, 10, 0, nan);
    else glVertex2f(k == 0 ? nan : k == 1 ? inf : -inf, 10);
    glVertex2f(50, 12);
    glVertex2f(30, 50);
    glEnd();
}

static int same_as_ref(void) {
    hc_clear(0, 0, 0, 0, 1);
    valid();
    hc_read_rgba(img);
    hc_read_d24(imgd);
    return memcmp(img, ref, sizeof ref) == 0 && memcmp(imgd, refd, sizeof refd) == 0;
}

int main(void) {
    hc_begin();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    hc_clear(0, 0, 0, 0, 1);
    valid();
    hc_read_rgba(ref);
    hc_read_d24(refd);
    static const char *bn[4] = {"x-nan", "x-posinf", "x-neginf", "w-nan"};
    for (int k = 0; k < 4; k++) {
        hc_result r;
        hc_res_init(&r, "H13-tri-%s", bn[k]);
        hc_clear(0, 0, 0, 0, 1);
        double t0 = hc_now();
        bad_tri(k);
        hc_read_rgba(img);
        double dt = hc_now() - t0;
        int n = hc_count_nonzero(img);
        /* valid, bad, valid in one frame */
        hc_clear(0, 0, 0, 0, 1);
        valid();
        bad_tri(k);
        glDepthFunc(GL_LEQUAL);
        valid();
        glDepthFunc(GL_LESS);
        hc_read_rgba(img);
        int sandwich_diff = 0;
        hc_extra(&r, "\"fragments\":%d,\"ms\":%.2f", n, dt * 1e3);
        hc_quality(&r, n == 0 && dt < 0.1);
        if (n == 0) {
            /* only when the bad triangle drew nothing can the sandwich be compared */
            sandwich_diff = memcmp(img, ref, sizeof ref) != 0;
            hc_quality(&r, !sandwich_diff);
        }
        hc_must(&r, dt < 1.0, "draw took > 1 s");
        hc_must(&r, same_as_ref(), "later valid draw differs");
        hc_no_error(&r);
        report(&r);
    }
    {
        hc_result r;
        hc_res_init(&r, "H13-nan-matrix");
        float m[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
        m[5] = NAN;
        m[12] = NAN;
        glLoadMatrixf(m);
        hc_clear(0, 0, 0, 0, 1);
        double t0 = hc_now();
        valid();
        hc_read_rgba(img);
        double dt = hc_now() - t0;
        glLoadIdentity();
        hc_extra(&r, "\"ms\":%.2f", dt * 1e3);
        hc_must(&r, dt < 1.0, "draw took > 1 s");
        hc_must(&r, same_as_ref(), "rendering after glLoadIdentity differs");
        hc_no_error(&r);
        report(&r);
    }
    {
        hc_result r;
        hc_res_init(&r, "H13-nan-color-depthrange");
        hc_clear(0, 0, 0, 0, 1);
        glColor4f(NAN, 0.5f, NAN, 1);
        glBegin(GL_TRIANGLES);
        glVertex2f(5, 5);
        glVertex2f(50, 5);
        glVertex2f(5, 50);
        glEnd();
        glDepthRange(NAN, NAN);
        glBegin(GL_TRIANGLES);
        glColor4f(1, 1, 1, 1);
        glVertex2f(5, 5);
        glVertex2f(50, 5);
        glVertex2f(5, 50);
        glEnd();
        hc_read_rgba(img);
        hc_drain_errors(); /* whatever NaN does to the state is unspecified */
        glDepthRange(0, 1);
        hc_must(&r, same_as_ref(), "rendering after reset differs");
        hc_no_error(&r);
        report(&r);
    }
    {
        hc_result r;
        hc_res_init(&r, "H13-negative-zero");
        static unsigned char a[HC_N * 4];
        static unsigned int ad[HC_N];
        for (int pass = 0; pass < 2; pass++) {
            float z = pass ? -0.0f : 0.0f;
            glDepthRange(z, 1);
            glClearColor(z, z, z, z);
            glClearDepth(1);
            glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
            glBegin(GL_TRIANGLES);
            glColor4f(z, 1, z, 1);
            glVertex3f(z, z, z);
            glColor4f(1, z, z, 1);
            glVertex3f(40, z, 0.5f);
            glColor4f(z, z, 1, 1);
            glVertex3f(z, 40, -0.5f);
            glEnd();
            hc_read_rgba(pass ? img : a);
            hc_read_d24(pass ? imgd : ad);
        }
        glDepthRange(0, 1);
        hc_must(&r, hc_count_nonzero(a) > 500, "triangle not drawn");
        hc_must(&r, memcmp(a, img, sizeof a) == 0, "-0 color/coverage differs from +0");
        hc_must(&r, memcmp(ad, imgd, sizeof ad) == 0, "-0 depth differs from +0");
        hc_no_error(&r);
        report(&r);
    }
    return hc_end();
}
