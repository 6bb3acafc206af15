/* H18: texture-coordinate wrap precision (3.8.7, 3.8.8, 2.1.1).
 * 256x1 NEAREST REPEAT 2D texture, texel i = (i, 255 - i, 0, 255), t = 0.5, REPLACE.
 * (a) 1-px points, one s per point: s = 2^m + (i + 0.5)/256, i = 0..255, m = 0..16. The f32
 *     expectation is floor(256 frac(f32(s))).
 *     [MUST] exact texel (= i) for m <= 12.  [MAY] m = 13..16 match the f32 expectation.
 * (b) a 256-px quad (viewport 256x1, context re-bound to a 256x1 buffer) with s from 2^m to
 *     2^m + 1: pixel x shows texel x. Report the max (cyclic) index error per m;
 *     [QUALITY] exact for m <= 10.
 * (c) MIRRORED_REPEAT: s = -0.2519 -> 64, -0.2480 -> 63, 1.25 - 1/1024 -> 192. [MUST]
 * (d) 1D 4-texel green texture, LINEAR, red border color, s = 1.0 (and 1 + 1/2N):
 *     CLAMP -> 50% border (127.5, 127.5, 0), CLAMP_TO_EDGE -> (0, 255, 0) at s = 1 and beyond,
 *     CLAMP_TO_BORDER -> (255, 0, 0) at s = 1 + 1/8. [MUST] +-1 LSB.
 * (e) [UNSPEC] s = 2^24, 2^31, 2^32, 2^40, 1e30, -1e30, for REPEAT and MIRRORED_REPEAT: no crash,
 *     and a following ordinary draw still works ([MUST]). */
#include "harness.h"

static GLuint tex2, tex1;

static void ramp_texture(void) {
    unsigned char t[256 * 4];
    for (int i = 0; i < 256; i++) {
        t[4 * i] = (unsigned char)i;
        t[4 * i + 1] = (unsigned char)(255 - i);
        t[4 * i + 2] = 0;
        t[4 * i + 3] = 255;
    }
    glGenTextures(1, &tex2);
    glBindTexture(GL_TEXTURE_2D, tex2);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 256, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, t);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
}

static void tex_on(void) {
    glBindTexture(GL_TEXTURE_2D, tex2);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
}

static void tex_off(void) {
    glDisable(GL_TEXTURE_2D);
    glDisable(GL_TEXTURE_1D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
}

/* texel index from a readback pixel of the ramp: R = i, G = 255 - i; -1 if inconsistent */
static int idx(const unsigned char *p) { return p[0] + p[1] == 255 ? p[0] : -1; }

static int expect_f32(int m, int i) {
    float s = (float)(ldexp(1, m) + (i + 0.5) / 256.0);
    double f = (double)s - floor((double)s);
    int k = (int)floor(256.0 * f);
    return k & 255;
}

static unsigned char fb[HC_N * 4];

static void case_a(int m) {
    hc_result r;
    hc_res_init(&r, "H18-a-points-m%d", m);
    hc_reset_state();
    hc_clear(0, 0, 1, 1, 1);
    tex_on();
    glBegin(GL_POINTS);
    for (int i = 0; i < 256; i++) {
        glTexCoord2f((float)(ldexp(1, m) + (i + 0.5) / 256.0), 0.5f);
        glVertex2f((i % 64) + 0.5f, (i / 64) + 0.5f);
    }
    glEnd();
    tex_off();
    hc_read_rgba(fb);
    long vs_i = 0, vs_f32 = 0;
    for (int i = 0; i < 256; i++) {
        int got = idx(fb + 4 * i);
        if (got != i) vs_i++;
        if (got != expect_f32(m, i)) vs_f32++;
    }
    r.mismatch_definite = vs_i;
    hc_extra(&r, "\"mismatch_vs_f32_expectation\":%ld", vs_f32);
    if (m <= 12) hc_must(&r, vs_i == 0, "exact texel for m <= 12");
    else if (m <= 16) hc_may(&r, vs_f32 == 0);
    hc_no_error(&r);
    report(&r);
}

static unsigned char row[256 * 4];

static void case_b(int m) {
    hc_result r;
    hc_res_init(&r, "H18-b-quad-m%d", m);
    hc_reset_state();
    glViewport(0, 0, 256, 1);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 256, 0, 1, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glClearColor(0, 0, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    tex_on();
    float s0 = (float)ldexp(1, m), s1 = (float)(ldexp(1, m) + 1);
    glBegin(GL_QUADS);
    glTexCoord2f(s0, 0.5f), glVertex2f(0, 0);
    glTexCoord2f(s1, 0.5f), glVertex2f(256, 0);
    glTexCoord2f(s1, 0.5f), glVertex2f(256, 1);
    glTexCoord2f(s0, 0.5f), glVertex2f(0, 1);
    glEnd();
    tex_off();
    glReadPixels(0, 0, 256, 1, GL_RGBA, GL_UNSIGNED_BYTE, row);
    int maxe = 0;
    long mism = 0;
    for (int x = 0; x < 256; x++) {
        int got = idx(row + 4 * x);
        int e = got < 0 ? 256 : abs(got - x);
        if (e > 128) e = 256 - e < 0 ? 256 : 256 - e; /* cyclic */
        if (got < 0) e = 256;
        if (e) mism++;
        if (e > maxe) maxe = e;
    }
    r.mismatch_definite = mism;
    hc_extra(&r, "\"max_index_err\":%d", maxe);
    if (m <= 10) hc_quality(&r, maxe == 0);
    hc_no_error(&r);
    report(&r);
}

static void point_at(float s) {
    glBegin(GL_POINTS);
    glTexCoord2f(s, 0.5f);
    glVertex2f(10.5f, 10.5f);
    glEnd();
}

static void case_c(void) {
    const float s[3] = {-0.2519f, -0.2480f, 1.25f - 1.0f / 1024};
    const int want[3] = {64, 63, 192};
    for (int k = 0; k < 3; k++) {
        hc_result r;
        hc_res_init(&r, "H18-c-mirrored-s%g", s[k]);
        hc_reset_state();
        hc_clear(0, 0, 1, 1, 1);
        glBindTexture(GL_TEXTURE_2D, tex2);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_MIRRORED_REPEAT);
        tex_on();
        point_at(s[k]);
        tex_off();
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
        unsigned char p[4];
        glReadPixels(10, 10, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
        hc_extra(&r, "\"got\":%d,\"expected\":%d", idx(p), want[k]);
        hc_must(&r, idx(p) == want[k], "mirrored texel");
        hc_no_error(&r);
        report(&r);
    }
}

static void case_d(GLenum wrap, const char *name, float s, int er, int eg) {
    hc_result r;
    hc_res_init(&r, "H18-d-%s-s%g", name, s);
    hc_reset_state();
    hc_clear(0, 0, 1, 1, 1);
    glBindTexture(GL_TEXTURE_1D, tex1);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, wrap);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_1D);
    glBegin(GL_POINTS);
    glTexCoord1f(s);
    glVertex2f(10.5f, 10.5f);
    glEnd();
    tex_off();
    unsigned char p[4];
    glReadPixels(10, 10, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
    hc_extra(&r, "\"got\":[%d,%d,%d],\"expected\":[%d,%d,0]", p[0], p[1], p[2], er, eg);
    /* er/eg == 128 stands for 127.5: accept 127 or 128 (+-1 of 127.5 -> 126.5..128.5) */
    int okr = er == 128 ? (p[0] >= 127 && p[0] <= 128) : abs(p[0] - er) <= 1;
    int okg = eg == 128 ? (p[1] >= 127 && p[1] <= 128) : abs(p[1] - eg) <= 1;
    hc_must(&r, okr && okg && p[2] <= 1, "clamp mode result");
    hc_no_error(&r);
    report(&r);
}

static void case_e(void) {
    const float s[6] = {16777216.0f, 2147483648.0f, 4294967296.0f, 1099511627776.0f, 1e30f, -1e30f};
    hc_result r;
    hc_res_init(&r, "H18-e-huge-s");
    hc_reset_state();
    hc_clear(0, 0, 1, 1, 1);
    glBindTexture(GL_TEXTURE_2D, tex2);
    for (int w = 0; w < 2; w++) {
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, w ? GL_MIRRORED_REPEAT : GL_REPEAT);
        tex_on();
        for (int k = 0; k < 6; k++) point_at(s[k]);
        /* also an interpolated quad spanning huge s */
        glBegin(GL_QUADS);
        glTexCoord2f(-1e30f, 0.5f), glVertex2f(0, 20);
        glTexCoord2f(1e30f, 0.5f), glVertex2f(64, 20);
        glTexCoord2f(1e30f, 0.5f), glVertex2f(64, 30);
        glTexCoord2f(-1e30f, 0.5f), glVertex2f(0, 30);
        glEnd();
        tex_off();
    }
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    /* later commands still work: s = 0.5 + 0.5/256 -> texel 128 */
    hc_clear(0, 0, 1, 1, 1);
    tex_on();
    point_at(0.5f + 0.5f / 256);
    tex_off();
    unsigned char p[4];
    glReadPixels(10, 10, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
    hc_extra(&r, "\"after\":%d", idx(p));
    hc_must(&r, idx(p) == 128, "rendering works after huge coordinates");
    hc_no_error(&r);
    report(&r);
}

int main(void) {
    hc_begin();
    ramp_texture();
    /* 1D texture for (d) */
    unsigned char g[4 * 4];
    for (int i = 0; i < 4; i++) g[4 * i] = 0, g[4 * i + 1] = 255, g[4 * i + 2] = 0, g[4 * i + 3] = 255;
    glGenTextures(1, &tex1);
    glBindTexture(GL_TEXTURE_1D, tex1);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA8, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, g);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    GLfloat red[4] = {1, 0, 0, 1};
    glTexParameterfv(GL_TEXTURE_1D, GL_TEXTURE_BORDER_COLOR, red);
    hc_drain_errors();

    for (int m = 0; m <= 16; m++) case_a(m);
    case_a(20); /* report only: 248 of 256 expected wrong vs i */
    case_a(24);
    case_c();
    case_d(GL_CLAMP, "clamp", 1.0f, 128, 128);
    case_d(GL_CLAMP, "clamp", 1.5f, 128, 128);
    case_d(GL_CLAMP_TO_EDGE, "clamp_to_edge", 1.0f, 0, 255);
    case_d(GL_CLAMP_TO_EDGE, "clamp_to_edge", 1.5f, 0, 255);
    case_d(GL_CLAMP_TO_EDGE, "clamp_to_edge", 0.5f, 0, 255);
    case_d(GL_CLAMP_TO_BORDER, "clamp_to_border", 1.0f, 128, 128);
    case_d(GL_CLAMP_TO_BORDER, "clamp_to_border", 1.125f, 255, 0);
    case_d(GL_CLAMP_TO_BORDER, "clamp_to_border", 2.0f, 255, 0);
    case_d(GL_CLAMP_TO_BORDER, "clamp_to_border", -0.125f, 255, 0);
    case_e();

    static unsigned char rowbuf[256 * 4 * 4];
    if (!OSMesaMakeCurrent(hc_ctx, rowbuf, GL_UNSIGNED_BYTE, 256, 4)) hc_die("OSMesaMakeCurrent 256x4");
    for (int m = 0; m <= 16; m++) case_b(m);
    if (!OSMesaMakeCurrent(hc_ctx, hc_fb, GL_UNSIGNED_BYTE, HC_W, HC_H)) hc_die("OSMesaMakeCurrent back");
    glDeleteTextures(1, &tex2);
    glDeleteTextures(1, &tex1);
    return hc_end();
}
