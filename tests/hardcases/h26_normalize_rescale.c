/* H26: non-uniform scale, GL_NORMALIZE vs GL_RESCALE_NORMAL (2.11.3, 2.14.1, 2.14.6).
 * LIGHT0 directional along +x in eye space (position (1,0,0,0) set under the identity
 * modelview), diffuse 1, ambient/specular 0; global ambient 0; material diffuse 1, rest 0.
 * One GL_POINT (size 1) with normal (0.6, 0.8, 0) under a scaling modelview; the point's
 * object position is chosen so it lands in pixel (8, 8). Expected R = G = B = 255 * n_eye.x,
 * with n_eye = n M^-1, rescaled by f = 1/|row 3 of M^-1| (RESCALE) and then normalized
 * (NORMALIZE), clamped to [0, 1]:
 *   scale (1,4,1): none 0.6 -> 153, NORMALIZE 0.9487 -> 242, RESCALE (f = 1) 153, both 242;
 *   scale (3,3,3): none 0.2 -> 51, RESCALE 153, NORMALIZE 153;
 *   scale (1,1,4): none 153, RESCALE f = 4 -> 2.4 clamped 255, NORMALIZE 153.
 * [MUST] all +-1 LSB, no GL error. */
#include "lighting.h"

static double dot_x(double sx, double sy, double sz, int normalize, int rescale) {
    double n[3] = {0.6f, 0.8f, 0.0f};
    double e[3] = {n[0] / sx, n[1] / sy, n[2] / sz};
    if (rescale) {
        double f = 1.0 / sqrt(1.0 / (sz * sz)); /* row 3 of M^-1 = (0, 0, 1/sz) */
        for (int i = 0; i < 3; i++) e[i] *= f;
    }
    if (normalize) {
        double l = sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
        for (int i = 0; i < 3; i++) e[i] /= l;
    }
    double d = e[0] > 0 ? e[0] : 0;
    return d > 1 ? 1 : d;
}

static void one(const char *name, float sx, float sy, float sz, int normalize, int rescale,
                int expected) {
    hc_result r;
    hc_res_init(&r, "H26-%s", name);
    hc_reset_state();
    lit_defaults();
    lit_light(GL_LIGHT0, GL_POSITION, 1, 0, 0, 0);
    lit_light(GL_LIGHT0, GL_AMBIENT, 0, 0, 0, 1);
    lit_light(GL_LIGHT0, GL_DIFFUSE, 1, 1, 1, 1);
    lit_light(GL_LIGHT0, GL_SPECULAR, 0, 0, 0, 1);
    lit_model_ambient(0, 0, 0, 1);
    lit_mat(GL_FRONT_AND_BACK, GL_AMBIENT, 0, 0, 0, 1);
    lit_mat(GL_FRONT_AND_BACK, GL_DIFFUSE, 1, 1, 1, 1);
    lit_mat(GL_FRONT_AND_BACK, GL_SPECULAR, 0, 0, 0, 1);
    lit_mat(GL_FRONT_AND_BACK, GL_EMISSION, 0, 0, 0, 1);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    if (normalize) glEnable(GL_NORMALIZE);
    if (rescale) glEnable(GL_RESCALE_NORMAL);
    hc_clear(0, 0, 0, 0, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glScalef(sx, sy, sz);
    glBegin(GL_POINTS);
    glNormal3f(0.6f, 0.8f, 0.0f);
    glVertex3f(8.5f / sx, 8.5f / sy, 0);
    glEnd();
    glLoadIdentity();
    unsigned char p[4];
    lit_read(8, 8, p);
    double want = 255 * dot_x(sx, sy, sz, normalize, rescale);
    double err = 0;
    for (int c = 0; c < 3; c++) err = fmax(err, fabs(p[c] - want));
    r.max_err_lsb = err;
    hc_extra(&r, "\"got\":[%d,%d,%d,%d],\"expected\":%d,\"oracle\":%.3f", p[0], p[1], p[2], p[3],
             expected, want);
    hc_must(&r, fabs(want - expected) <= 0.5, "oracle disagrees with the catalog value");
    hc_must(&r, err <= 1.0, "lit color");
    hc_must(&r, p[3] == 255, "alpha = material diffuse alpha");
    lit_defaults();
    hc_no_error(&r);
    report(&r);
}

int main(void) {
    hc_begin();
    one("a-scale-1-4-1-none", 1, 4, 1, 0, 0, 153);
    one("b-scale-1-4-1-normalize", 1, 4, 1, 1, 0, 242);
    one("c-scale-1-4-1-rescale", 1, 4, 1, 0, 1, 153);
    one("scale-1-4-1-both", 1, 4, 1, 1, 1, 242);
    one("d-scale-3-none", 3, 3, 3, 0, 0, 51);
    one("d-scale-3-rescale", 3, 3, 3, 0, 1, 153);
    one("d-scale-3-normalize", 3, 3, 3, 1, 0, 153);
    one("e-scale-1-1-4-none", 1, 1, 4, 0, 0, 153);
    one("e-scale-1-1-4-rescale", 1, 1, 4, 0, 1, 255);
    one("e-scale-1-1-4-normalize", 1, 1, 4, 1, 0, 153);
    one("identity-none", 1, 1, 1, 0, 0, 153);
    return hc_end();
}
