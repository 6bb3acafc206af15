/* H25: fog at z extremes (3.10). glOrtho(-1,1,-1,1,-1e6,1e6), identity modelview (eye z =
 * object z), viewport 64x64, full-window quad at eye z; pixel (32,32) read, where |z_e| and
 * the Euclidean distance agree to < 0.001. Fog color (0,0,1), fragment color (1,0,0).
 * f = (e - c)/(e - s) (LINEAR), exp(-d c) (EXP), exp(-(d c)^2) (EXP2), clamped to [0,1];
 * C = f Cr + (1 - f) Cf.
 * [MUST] (a) LINEAR 0..8 at z_e = -2 -> (191,64), -8/-20/-1e5 -> (0,255); (b) z_e = +2 gives
 *        the same as -2 (distance, not signed -z_e); (c) EXP d=1 at -1e5 -> (0,255);
 *        (d) EXP2 d=1e20 at -1 -> (0,255); (f) glFogf(GL_FOG_DENSITY,-1) INVALID_VALUE;
 *        (g) FOG_COORD_SRC=FOG_COORD, glFogCoordf(-3) -> f = 1.375 clamped -> (255,0); all +-1.
 * [UNSPEC] (e) start == end: no crash, later commands work.
 * [MAY] (h) receding plane, EXP d=0.5: each pixel of row 32 between the per-vertex and
 *       per-fragment oracles +-1 LSB. */
#include "harness.h"

static void fog_setup(void) {
    hc_reset_state();
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1, 1, -1, 1, -1e6, 1e6);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    GLfloat fc[4] = {0, 0, 1, 1};
    glFogfv(GL_FOG_COLOR, fc);
    glFogi(GL_FOG_COORD_SRC, GL_FRAGMENT_DEPTH);
    glHint(GL_FOG_HINT, GL_DONT_CARE);
    glEnable(GL_FOG);
    hc_clear(0, 0, 0, 0, 1);
}

static void fog_done(void) {
    glDisable(GL_FOG);
    glFogi(GL_FOG_COORD_SRC, GL_FRAGMENT_DEPTH);
    glFogi(GL_FOG_MODE, GL_EXP);
    glFogf(GL_FOG_DENSITY, 1);
    glFogf(GL_FOG_START, 0);
    glFogf(GL_FOG_END, 1);
}

static void quad_at(float z) {
    glColor4ub(255, 0, 0, 255);
    glBegin(GL_QUADS);
    glVertex3f(-1, -1, z);
    glVertex3f(1, -1, z);
    glVertex3f(1, 1, z);
    glVertex3f(-1, 1, z);
    glEnd();
}

static void center(unsigned char *p) { glReadPixels(32, 32, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p); }

static int near1(const unsigned char *p, int r, int b) {
    return abs(p[0] - r) <= 1 && abs(p[2] - b) <= 1 && p[1] == 0;
}

static void linear(float s, float e) {
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, s);
    glFogf(GL_FOG_END, e);
}

static void zcase(const char *name, float z, int er, int eb) {
    hc_result r;
    hc_res_init(&r, "H25-%s", name);
    fog_setup();
    linear(0, 8);
    quad_at(z);
    unsigned char p[4];
    center(p);
    hc_extra(&r, "\"z_e\":%g,\"got\":[%d,%d,%d],\"expected\":[%d,0,%d]", z, p[0], p[1], p[2], er, eb);
    hc_must(&r, near1(p, er, eb), "fogged color");
    fog_done();
    hc_no_error(&r);
    report(&r);
}

int main(void) {
    hc_begin();
    unsigned char p[4];
    hc_result r;
    /* (a) */
    zcase("a-linear-z-2", -2, 191, 64);
    zcase("a-linear-z-8", -8, 0, 255);
    zcase("a-linear-z-20", -20, 0, 255);
    zcase("a-linear-z-1e5", -1e5f, 0, 255);
    zcase("a-linear-z-0", 0, 255, 0);
    /* (b) */
    zcase("b-linear-z+2-behind-eye", 2, 191, 64);
    /* (c) */
    hc_res_init(&r, "H25-c-exp-underflow");
    fog_setup();
    glFogi(GL_FOG_MODE, GL_EXP);
    glFogf(GL_FOG_DENSITY, 1);
    quad_at(-1e5f);
    center(p);
    hc_extra(&r, "\"got\":[%d,%d,%d]", p[0], p[1], p[2]);
    hc_must(&r, near1(p, 0, 255), "EXP underflow must give the fog color");
    fog_done();
    hc_no_error(&r);
    report(&r);
    /* EXP at z_e = -1, d = 1: f = e^-1 -> R = 93.8, B = 161.2 */
    hc_res_init(&r, "H25-exp-z-1");
    fog_setup();
    glFogi(GL_FOG_MODE, GL_EXP);
    glFogf(GL_FOG_DENSITY, 1);
    quad_at(-1);
    center(p);
    {
        double f = exp(-1.0);
        int er = (int)floor(255 * f + 0.5), eb = (int)floor(255 * (1 - f) + 0.5);
        hc_extra(&r, "\"got\":[%d,%d,%d],\"expected\":[%d,0,%d]", p[0], p[1], p[2], er, eb);
        hc_must(&r, near1(p, er, eb), "EXP at distance 1");
    }
    fog_done();
    hc_no_error(&r);
    report(&r);
    /* EXP2 at z_e = -1, d = 1.5: f = e^-2.25 */
    hc_res_init(&r, "H25-exp2-z-1");
    fog_setup();
    glFogi(GL_FOG_MODE, GL_EXP2);
    glFogf(GL_FOG_DENSITY, 1.5f);
    quad_at(-1);
    center(p);
    {
        double f = exp(-2.25);
        int er = (int)floor(255 * f + 0.5), eb = (int)floor(255 * (1 - f) + 0.5);
        hc_extra(&r, "\"got\":[%d,%d,%d],\"expected\":[%d,0,%d]", p[0], p[1], p[2], er, eb);
        hc_must(&r, near1(p, er, eb), "EXP2 at distance 1");
    }
    fog_done();
    hc_no_error(&r);
    report(&r);
    /* (d) */
    hc_res_init(&r, "H25-d-exp2-huge-density");
    fog_setup();
    glFogi(GL_FOG_MODE, GL_EXP2);
    glFogf(GL_FOG_DENSITY, 1e20f);
    quad_at(-1);
    center(p);
    hc_extra(&r, "\"got\":[%d,%d,%d]", p[0], p[1], p[2]);
    hc_must(&r, near1(p, 0, 255), "EXP2 with density 1e20 must give the fog color");
    fog_done();
    hc_no_error(&r);
    report(&r);
    /* (e) */
    hc_res_init(&r, "H25-e-start-equals-end");
    fog_setup();
    linear(5, 5);
    quad_at(-5);
    quad_at(-2);
    center(p);
    fog_done();
    hc_extra(&r, "\"got\":[%d,%d,%d,%d]", p[0], p[1], p[2], p[3]);
    /* later commands still work */
    hc_reset_state();
    hc_clear(0, 1, 0, 1, 1);
    center(p);
    hc_must(&r, p[1] == 255 && p[0] == 0, "commands after start==end fog no longer work");
    hc_no_error(&r);
    report(&r);
    /* (f) */
    hc_res_init(&r, "H25-f-negative-density");
    {
        glFogf(GL_FOG_DENSITY, 0.25f);
        hc_drain_errors();
        glFogf(GL_FOG_DENSITY, -1);
        GLenum e = glGetError();
        GLfloat d = 0;
        glGetFloatv(GL_FOG_DENSITY, &d);
        hc_extra(&r, "\"error\":\"0x%04x\",\"density_after\":%g", (unsigned)e, d);
        hc_must(&r, e == GL_INVALID_VALUE, "glFogf(GL_FOG_DENSITY,-1) must be INVALID_VALUE");
        hc_must(&r, d == 0.25f, "a rejected command must not change state");
        glFogf(GL_FOG_DENSITY, 1);
        hc_drain_errors();
    }
    report(&r);
    /* (g) */
    hc_res_init(&r, "H25-g-fog-coord");
    fog_setup();
    linear(0, 8);
    glFogi(GL_FOG_COORD_SRC, GL_FOG_COORD);
    glColor4ub(255, 0, 0, 255);
    glFogCoordf(-3);
    glBegin(GL_QUADS);
    glVertex3f(-1, -1, -2);
    glVertex3f(1, -1, -2);
    glVertex3f(1, 1, -2);
    glVertex3f(-1, 1, -2);
    glEnd();
    center(p);
    hc_extra(&r, "\"neg3\":[%d,%d,%d]", p[0], p[1], p[2]);
    hc_must(&r, near1(p, 255, 0), "fog coord -3: f = 1.375 clamped to 1 -> fragment color");
    /* a positive fog coordinate 6: f = 0.25 -> (64, 191) regardless of z */
    glFogCoordf(6);
    quad_at(-7);
    center(p);
    hc_extra(&r, "\"pos6\":[%d,%d,%d]", p[0], p[1], p[2]);
    hc_must(&r, near1(p, 64, 191), "fog coord 6 with linear 0..8");
    fog_done();
    hc_no_error(&r);
    report(&r);
    /* (h) receding plane */
    hc_res_init(&r, "H25-h-receding-exp");
    fog_setup();
    glFogi(GL_FOG_MODE, GL_EXP);
    glFogf(GL_FOG_DENSITY, 0.5f);
    glColor4ub(255, 0, 0, 255);
    glBegin(GL_QUADS);
    glVertex3f(-1, -1, -0.5f);
    glVertex3f(1, -1, -7.5f);
    glVertex3f(1, 1, -7.5f);
    glVertex3f(-1, 1, -0.5f);
    glEnd();
    {
        unsigned char row[HC_W * 4];
        glReadPixels(0, 32, HC_W, 1, GL_RGBA, GL_UNSIGNED_BYTE, row);
        double fl = exp(-0.25), fr = exp(-3.75), maxout = 0;
        int outside = 0;
        for (int x = 0; x < HC_W; x++) {
            double t = (x + 0.5) / HC_W, z = 0.5 + 7 * t;
            double ffrag = exp(-0.5 * z), fvert = fl + (fr - fl) * t;
            double lo = 255 * fmin(ffrag, fvert) - 1, hi = 255 * fmax(ffrag, fvert) + 1;
            if (row[4 * x] < lo || row[4 * x] > hi) {
                outside++;
                double d = row[4 * x] < lo ? lo - row[4 * x] : row[4 * x] - hi;
                if (d > maxout) maxout = d;
            }
        }
        hc_extra(&r, "\"pixels_outside\":%d,\"max_outside_lsb\":%.3f,\"R_at_16_32_48\":[%d,%d,%d]",
                 outside, maxout, row[4 * 16], row[4 * 32], row[4 * 48]);
        hc_may(&r, outside == 0);
    }
    fog_done();
    hc_no_error(&r);
    report(&r);
    return hc_end();
}
