/* H27: spot-cutoff boundary, attenuation, specular 0^0 (2.14.1, 2.1.1, 2.14.2 errors).
 * Lighting is set under the identity modelview, so eye = object coordinates. Each GL_POINT
 * is placed at an eye position E and the PROJECTION is translated so that E lands on a chosen
 * pixel centre (the projection does not take part in lighting).
 * Spot cases: LIGHT0 positional at the eye origin, spot direction (0,0,-1), cutoff 45,
 * exponent 0, light ambient 1, diffuse/specular 0, attenuation (1,0,0); material ambient 1,
 * rest 0; global ambient 0. Then R = 255 * spot.
 * [MUST] 44.9 deg lit (255), 45.1 deg dark (0), exponent 2 at 30 deg -> cos^2 = 0.75 (191),
 *        cutoff 90 at 89 deg lit, cutoff 180 lit everywhere incl. behind the light;
 *        glLight SPOT_CUTOFF 90.5 / -1 / 180.5 and SPOT_EXPONENT 129 / -1 -> GL_INVALID_VALUE
 *        with the value unchanged; 0, 90, 180, 128 accepted;
 *        attenuation 1/(k0 + k1 d + k2 d^2) for a positional light (d = 10, k = (1,0.1,0.01)
 *        -> 1/3 -> 85), 1 for a directional light whatever k (k = (2,3,4) -> 0.4 -> 102);
 *        specular with shininess 0: (n.h)^0 = 1 with n.VP > 0, even where n.h = 0 (255);
 *        none when n.VP < 0 or n.VP = 0 (0). All +-1 LSB.
 * [MAY]  exactly 45 deg (x = 10, z = -10): recorded.
 * [UNSPEC] k0 = k1 = k2 = 0 with a positional light: no crash, later draws still correct. */
#include "lighting.h"

/* Draw one point at eye (object) position e into pixel (px, py). */
static void point_at(int px, int py, float ex, float ey, float ez, float nx, float ny, float nz) {
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, HC_W, 0, HC_H, -1000, 1000);
    glTranslatef(px + 0.5f - ex, py + 0.5f - ey, 0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glBegin(GL_POINTS);
    glNormal3f(nx, ny, nz);
    glVertex3f(ex, ey, ez);
    glEnd();
}

static void spot_setup(float cutoff, float exponent) {
    hc_reset_state();
    lit_defaults();
    lit_model_ambient(0, 0, 0, 1);
    lit_mat(GL_FRONT_AND_BACK, GL_AMBIENT, 1, 1, 1, 1);
    lit_mat(GL_FRONT_AND_BACK, GL_DIFFUSE, 0, 0, 0, 1);
    lit_light(GL_LIGHT0, GL_AMBIENT, 1, 1, 1, 1);
    lit_light(GL_LIGHT0, GL_DIFFUSE, 0, 0, 0, 1);
    lit_light(GL_LIGHT0, GL_SPECULAR, 0, 0, 0, 1);
    lit_light(GL_LIGHT0, GL_POSITION, 0, 0, 0, 1);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, cutoff);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, exponent);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    hc_clear(0, 0, 0, 0, 1);
}

static int check_px(hc_result *r, int px, int py, int want, const char *what) {
    unsigned char p[4];
    lit_read(px, py, p);
    double e = 0;
    for (int c = 0; c < 3; c++) e = fmax(e, fabs((double)p[c] - want));
    if (e > r->max_err_lsb) r->max_err_lsb = e;
    hc_extra(r, "\"%s\":[%d,%d,%d]", what, p[0], p[1], p[2]);
    hc_must(r, e <= 1.0, what);
    return p[0];
}

static void spot_angle(const char *name, float cutoff, float exponent, double deg, int want) {
    hc_result r;
    hc_res_init(&r, "H27-spot-%s", name);
    r.max_err_lsb = 0;
    spot_setup(cutoff, exponent);
    double a = deg * M_PI / 180;
    point_at(10, 10, (float)(10 * sin(a)), 0, (float)(-10 * cos(a)), 0, 0, 1);
    check_px(&r, 10, 10, want, "got");
    lit_defaults();
    hc_no_error(&r);
    report(&r);
}

static int expect_error(GLenum pname, float v, GLenum want_err, float *after) {
    glLightf(GL_LIGHT1, pname, v);
    GLenum e = glGetError();
    hc_drain_errors();
    glGetLightfv(GL_LIGHT1, pname, after);
    return e == want_err;
}

int main(void) {
    hc_begin();
    hc_result r;

    spot_angle("44.9-lit", 45, 0, 44.9, 255);
    spot_angle("45.1-dark", 45, 0, 45.1, 0);
    spot_angle("0-lit", 45, 0, 0, 255);
    spot_angle("exp2-30deg", 45, 2, 30, 191);
    spot_angle("exp128-0deg", 45, 128, 0, 255);
    spot_angle("cutoff90-89deg", 90, 0, 89, 255);
    spot_angle("cutoff90-91deg", 90, 0, 91, 0);
    spot_angle("cutoff180-behind", 180, 0, 180, 255);
    spot_angle("cutoff180-135deg", 180, 0, 135, 255);

    /* [MAY] exactly 45 degrees: x = 10, z = -10. */
    hc_res_init(&r, "H27-spot-45-exact");
    spot_setup(45, 0);
    point_at(10, 10, 10, 0, -10, 0, 0, 1);
    {
        unsigned char p[4];
        lit_read(10, 10, p);
        hc_extra(&r, "\"got\":[%d,%d,%d],\"lit\":%s", p[0], p[1], p[2],
                 p[0] == 255 ? "true" : p[0] == 0 ? "false" : "\"partial\"");
        hc_may(&r, p[0] == 255 || p[0] == 0);
    }
    lit_defaults();
    hc_no_error(&r);
    report(&r);

    /* Errors (2.14.2 / table 2.10 ranges). */
    hc_res_init(&r, "H27-errors");
    hc_reset_state();
    lit_defaults();
    {
        float v = 0;
        glLightf(GL_LIGHT1, GL_SPOT_CUTOFF, 30);
        glLightf(GL_LIGHT1, GL_SPOT_EXPONENT, 7);
        hc_drain_errors();
        hc_must(&r, expect_error(GL_SPOT_CUTOFF, 90.5f, GL_INVALID_VALUE, &v), "cutoff 90.5");
        hc_must(&r, v == 30, "cutoff unchanged after 90.5");
        hc_must(&r, expect_error(GL_SPOT_CUTOFF, -1, GL_INVALID_VALUE, &v), "cutoff -1");
        hc_must(&r, v == 30, "cutoff unchanged after -1");
        hc_must(&r, expect_error(GL_SPOT_CUTOFF, 180.5f, GL_INVALID_VALUE, &v), "cutoff 180.5");
        hc_must(&r, expect_error(GL_SPOT_CUTOFF, 179, GL_INVALID_VALUE, &v), "cutoff 179");
        hc_must(&r, v == 30, "cutoff unchanged after 179");
        hc_must(&r, expect_error(GL_SPOT_EXPONENT, 129, GL_INVALID_VALUE, &v), "exponent 129");
        hc_must(&r, v == 7, "exponent unchanged after 129");
        hc_must(&r, expect_error(GL_SPOT_EXPONENT, -1, GL_INVALID_VALUE, &v), "exponent -1");
        hc_must(&r, v == 7, "exponent unchanged after -1");
        hc_must(&r, expect_error(GL_SPOT_CUTOFF, 0, GL_NO_ERROR, &v) && v == 0, "cutoff 0 accepted");
        hc_must(&r, expect_error(GL_SPOT_CUTOFF, 90, GL_NO_ERROR, &v) && v == 90, "cutoff 90 accepted");
        hc_must(&r, expect_error(GL_SPOT_CUTOFF, 180, GL_NO_ERROR, &v) && v == 180, "cutoff 180 accepted");
        hc_must(&r, expect_error(GL_SPOT_EXPONENT, 128, GL_NO_ERROR, &v) && v == 128, "exponent 128 accepted");
        hc_must(&r, expect_error(GL_CONSTANT_ATTENUATION, -1, GL_INVALID_VALUE, &v) && v == 1,
                "negative attenuation");
        glLighti(GL_LIGHT1, GL_SPOT_CUTOFF, 91);
        hc_must(&r, glGetError() == GL_INVALID_VALUE, "glLighti cutoff 91");
        GLint iv = 129;
        glLightiv(GL_LIGHT1, GL_SPOT_EXPONENT, &iv);
        hc_must(&r, glGetError() == GL_INVALID_VALUE, "glLightiv exponent 129");
        GLfloat m = 128.5f;
        glMaterialfv(GL_FRONT, GL_SHININESS, &m);
        hc_must(&r, glGetError() == GL_INVALID_VALUE, "shininess 128.5");
        hc_drain_errors();
    }
    lit_defaults();
    hc_no_error(&r);
    report(&r);

    /* Attenuation, positional light at the origin, point at distance 10. */
    hc_res_init(&r, "H27-attenuation-positional");
    r.max_err_lsb = 0;
    spot_setup(180, 0);
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 1);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.1f);
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.01f);
    point_at(10, 10, 0, 0, -10, 0, 0, 1);
    point_at(20, 10, 6, 0, 8, 0, 0, 1); /* distance 10 behind the eye */
    check_px(&r, 10, 10, 85, "d10");
    check_px(&r, 20, 10, 85, "d10-behind");
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0);
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0);
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 4);
    point_at(30, 10, 0, 0, -3, 0, 0, 1);
    check_px(&r, 30, 10, 64, "k0-4");
    lit_defaults();
    hc_no_error(&r);
    report(&r);

    /* Directional light: attenuation is 1 whatever k. Light ambient 0.4. */
    hc_res_init(&r, "H27-attenuation-directional");
    r.max_err_lsb = 0;
    spot_setup(180, 0);
    lit_light(GL_LIGHT0, GL_POSITION, 0, 0, 1, 0);
    lit_light(GL_LIGHT0, GL_AMBIENT, 0.4f, 0.4f, 0.4f, 1);
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 2);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 3);
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 4);
    point_at(10, 10, 0, 0, -10, 0, 0, 1);
    check_px(&r, 10, 10, 102, "got");
    lit_defaults();
    hc_no_error(&r);
    report(&r);

    /* [UNSPEC] zero attenuation with a positional light, then a reference point. */
    hc_res_init(&r, "H27-attenuation-zero");
    r.max_err_lsb = 0;
    spot_setup(180, 0);
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 0);
    point_at(10, 10, 0, 0, -10, 0, 0, 1);
    point_at(11, 10, 0, 0, 0, 0, 0, 1); /* distance 0: 1/0 */
    {
        unsigned char p[4], q[4];
        lit_read(10, 10, p);
        lit_read(11, 10, q);
        hc_extra(&r, "\"got_d10\":[%d,%d,%d],\"got_d0\":[%d,%d,%d]", p[0], p[1], p[2], q[0], q[1], q[2]);
    }
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 2);
    point_at(12, 10, 0, 0, -10, 0, 0, 1);
    check_px(&r, 12, 10, 128, "after");
    lit_defaults();
    hc_no_error(&r);
    report(&r);

    /* Specular with shininess 0. Directional light along L, non-local viewer (eye (0,0,1)). */
    hc_res_init(&r, "H27-specular-0^0");
    r.max_err_lsb = 0;
    hc_reset_state();
    lit_defaults();
    lit_model_ambient(0, 0, 0, 1);
    lit_mat(GL_FRONT_AND_BACK, GL_AMBIENT, 0, 0, 0, 1);
    lit_mat(GL_FRONT_AND_BACK, GL_DIFFUSE, 0, 0, 0, 1);
    lit_mat(GL_FRONT_AND_BACK, GL_SPECULAR, 1, 1, 1, 1);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 0);
    lit_light(GL_LIGHT0, GL_AMBIENT, 0, 0, 0, 1);
    lit_light(GL_LIGHT0, GL_DIFFUSE, 0, 0, 0, 1);
    lit_light(GL_LIGHT0, GL_SPECULAR, 1, 1, 1, 1);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    hc_clear(0, 0, 0, 0, 1);
    lit_light(GL_LIGHT0, GL_POSITION, 0, 0, 1, 0);
    point_at(10, 10, 0, 0, 0, 0, 0, 1);   /* n.VP = 1, n.h = 1 */
    point_at(12, 10, 0, 0, 0, 0, 0, -1);  /* back-lit: n.VP = -1 */
    point_at(14, 10, 0, 0, 0, 1, 0, 0);   /* n.VP = 0 exactly */
    check_px(&r, 10, 10, 255, "front");
    check_px(&r, 12, 10, 0, "backlit");
    check_px(&r, 14, 10, 0, "grazing");
    /* VP = (1,0,1)/sqrt2, h = (sin 22.5, 0, cos 22.5); n = (cos 22.5, 0, -sin 22.5) is
     * perpendicular to h while n.VP = 0.38 > 0: (n.h)^0 = 0^0 = 1. */
    lit_light(GL_LIGHT0, GL_POSITION, 1, 0, 1, 0);
    {
        double a = 22.5 * M_PI / 180;
        point_at(16, 10, 0, 0, 0, (float)cos(a), 0, (float)-sin(a));
    }
    check_px(&r, 16, 10, 255, "n.h=0");
    /* shininess 1 at the same normal: (n.h)^1 = 0 */
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 1);
    {
        double a = 22.5 * M_PI / 180;
        point_at(18, 10, 0, 0, 0, (float)cos(a), 0, (float)-sin(a));
    }
    check_px(&r, 18, 10, 0, "n.h=0-shininess1");
    lit_defaults();
    hc_no_error(&r);
    report(&r);

    return hc_end();
}
