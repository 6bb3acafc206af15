/* multitexture: GL 1.3 multitexture (3.8.13 texture application over units in order) and
 * GL 1.4 secondary color with GL_COLOR_SUM (3.9). Every case is a 1:1 NEAREST quad in pixel
 * ortho; expected values are computed by hand from the spec's equations below.
 * (chain)    unit0 MODULATE with texel T0, unit1 ADD with texel T1, fragment Cf:
 *            C = clamp(Cf*T0 + T1), A = Af*A0*A1. [MUST] +-1 LSB.
 * (units)    per-unit coordinates: glMultiTexCoord2f on unit1 selects a different texel
 *            than unit0's glTexCoord2f. [MUST] exact texel on REPLACE.
 * (crossbar) unit0 REPLACE, unit1 COMBINE REPLACE with SOURCE0 = GL_TEXTURE0: unit1 outputs
 *            unit0's texel. [MUST] exact.
 * (disabled) unit1 has a texture bound but is disabled: only unit0 applies. [MUST] exact.
 * (arrays)   glClientActiveTexture + glTexCoordPointer per unit with glDrawArrays give the
 *            same image as immediate mode. [MUST] exact.
 * (sum)      lighting off, GL_COLOR_SUM on: C = clamp(Cp + Cs), alpha from the primary;
 *            with GL_COLOR_SUM off the secondary color is ignored. [MUST] +-1 LSB.
 * (four)     four units chained (below).
 * (state)    GL_ACTIVE_TEXTURE, GL_CLIENT_ACTIVE_TEXTURE, GL_MAX_TEXTURE_UNITS >= 2, per-unit
 *            GL_TEXTURE_BINDING_2D and glIsEnabled(GL_TEXTURE_2D), GL_CURRENT_SECONDARY_COLOR,
 *            glActiveTexture(GL_TEXTURE0 + 32) is INVALID_ENUM. [MUST] */
#include "harness.h"

static unsigned char px[4];
static GLuint tex[2];

static void read_at(int x, int y) { glReadPixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px); }

static int to8(double v) {
    if (v < 0) v = 0;
    if (v > 1) v = 1;
    return (int)floor(v * 255 + 0.5);
}

static int near4(const unsigned char *p, const int *e, int tol) {
    for (int c = 0; c < 4; c++)
        if (abs(p[c] - e[c]) > tol) return 0;
    return 1;
}

/* 2x1 textures: texel 0 on the left half, texel 1 on the right half. */
static const unsigned char T0[2][4] = {{200, 100, 50, 150}, {10, 20, 30, 40}};
static const unsigned char T1[2][4] = {{40, 80, 120, 200}, {250, 5, 60, 90}};

static void make_textures(void) {
    glGenTextures(2, tex);
    for (int u = 0; u < 2; u++) {
        glActiveTexture(GL_TEXTURE0 + u);
        glBindTexture(GL_TEXTURE_2D, tex[u]);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 2, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, u ? T1 : T0);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    }
    glActiveTexture(GL_TEXTURE0);
}

static void enable_units(int n) {
    for (int u = 0; u < 2; u++) {
        glActiveTexture(GL_TEXTURE0 + u);
        if (u < n)
            glEnable(GL_TEXTURE_2D);
        else
            glDisable(GL_TEXTURE_2D);
    }
    glActiveTexture(GL_TEXTURE0);
}

static void env(int u, GLenum mode) {
    glActiveTexture(GL_TEXTURE0 + u);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, mode);
    glActiveTexture(GL_TEXTURE0);
}

/* A 16x8 quad at (0,0): s0 in [0,1] across, unit1's s given per corner. */
static void quad(float s1a, float s1b) {
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0), glMultiTexCoord2f(GL_TEXTURE1, s1a, 0), glVertex2i(0, 0);
    glTexCoord2f(1, 0), glMultiTexCoord2f(GL_TEXTURE1, s1b, 0), glVertex2i(16, 0);
    glTexCoord2f(1, 1), glMultiTexCoord2f(GL_TEXTURE1, s1b, 1), glVertex2i(16, 8);
    glTexCoord2f(0, 1), glMultiTexCoord2f(GL_TEXTURE1, s1a, 1), glVertex2i(0, 8);
    glEnd();
}

static void chain_case(void) {
    hc_result r;
    hc_res_init(&r, "chain-modulate-then-add");
    hc_reset_state();
    hc_clear(0, 0, 0, 0, 1);
    enable_units(2);
    env(0, GL_MODULATE);
    env(1, GL_ADD);
    const double cf[4] = {60 / 255.0, 120 / 255.0, 240 / 255.0, 180 / 255.0};
    glColor4dv(cf);
    quad(0, 1);
    int ok = 1;
    for (int h = 0; h < 2; h++) {
        read_at(4 + 8 * h, 4);
        int e[4];
        for (int c = 0; c < 3; c++) e[c] = to8(cf[c] * T0[h][c] / 255.0 + T1[h][c] / 255.0);
        e[3] = to8(cf[3] * T0[h][3] / 255.0 * T1[h][3] / 255.0);
        hc_extra(&r, "\"half%d\":{\"got\":[%d,%d,%d,%d],\"want\":[%d,%d,%d,%d]}", h, px[0], px[1], px[2], px[3],
                 e[0], e[1], e[2], e[3]);
        ok &= near4(px, e, 1);
    }
    hc_must(&r, ok, "C = Cf*T0 + T1, A = Af*A0*A1");
    hc_no_error(&r);
    report(&r);
}

static void units_case(void) {
    hc_result r;
    hc_res_init(&r, "per-unit-coordinates");
    hc_reset_state();
    hc_clear(0, 0, 0, 0, 1);
    enable_units(2);
    env(0, GL_REPLACE);
    env(1, GL_REPLACE);
    glColor4f(1, 1, 1, 1);
    /* unit1's s is reversed: the left half shows T1[1], the right T1[0] */
    quad(1, 0);
    read_at(4, 4);
    int e0[4] = {T1[1][0], T1[1][1], T1[1][2], T1[1][3]};
    int ok = near4(px, e0, 0);
    read_at(12, 4);
    int e1[4] = {T1[0][0], T1[0][1], T1[0][2], T1[0][3]};
    ok &= near4(px, e1, 0);
    hc_extra(&r, "\"right\":[%d,%d,%d,%d]", px[0], px[1], px[2], px[3]);
    hc_must(&r, ok, "unit1 samples at its own coordinates");
    hc_no_error(&r);
    report(&r);
}

static void crossbar_case(void) {
    hc_result r;
    hc_res_init(&r, "combine-source-texture0");
    hc_reset_state();
    hc_clear(0, 0, 0, 0, 1);
    enable_units(2);
    env(0, GL_REPLACE);
    glActiveTexture(GL_TEXTURE1);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_REPLACE);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_REPLACE);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_TEXTURE0);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_ALPHA, GL_TEXTURE0);
    glActiveTexture(GL_TEXTURE0);
    glColor4f(1, 1, 1, 1);
    quad(1, 0);
    read_at(4, 4);
    int e[4] = {T0[0][0], T0[0][1], T0[0][2], T0[0][3]};
    hc_extra(&r, "\"got\":[%d,%d,%d,%d]", px[0], px[1], px[2], px[3]);
    hc_must(&r, near4(px, e, 0), "unit1 outputs unit0's texel");
    glActiveTexture(GL_TEXTURE1);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glActiveTexture(GL_TEXTURE0);
    hc_no_error(&r);
    report(&r);
}

static void disabled_case(void) {
    hc_result r;
    hc_res_init(&r, "bound-but-disabled-unit");
    hc_reset_state();
    hc_clear(0, 0, 0, 0, 1);
    enable_units(1);
    env(0, GL_REPLACE);
    env(1, GL_ADD);
    quad(0, 1);
    read_at(4, 4);
    int e[4] = {T0[0][0], T0[0][1], T0[0][2], T0[0][3]};
    hc_must(&r, near4(px, e, 0), "only unit0 applies");
    hc_no_error(&r);
    report(&r);
}

static void arrays_case(void) {
    hc_result r;
    hc_res_init(&r, "client-active-texcoord-arrays");
    hc_reset_state();
    enable_units(2);
    env(0, GL_MODULATE);
    env(1, GL_ADD);
    glColor4f(0.5f, 0.25f, 0.75f, 1);
    hc_clear(0, 0, 0, 0, 1);
    quad(1, 0);
    static unsigned char a[HC_N * 4];
    glReadPixels(0, 0, HC_W, HC_H, GL_RGBA, GL_UNSIGNED_BYTE, a);
    static const float v[8] = {0, 0, 16, 0, 16, 8, 0, 8};
    static const float t0[8] = {0, 0, 1, 0, 1, 1, 0, 1};
    static const float t1[8] = {1, 0, 0, 0, 0, 1, 1, 1};
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, v);
    glClientActiveTexture(GL_TEXTURE0);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glTexCoordPointer(2, GL_FLOAT, 0, t0);
    glClientActiveTexture(GL_TEXTURE1);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glTexCoordPointer(2, GL_FLOAT, 0, t1);
    GLint cat = 0;
    glGetIntegerv(GL_CLIENT_ACTIVE_TEXTURE, &cat);
    hc_clear(0, 0, 0, 0, 1);
    glDrawArrays(GL_QUADS, 0, 4);
    static unsigned char b[HC_N * 4];
    glReadPixels(0, 0, HC_W, HC_H, GL_RGBA, GL_UNSIGNED_BYTE, b);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    glClientActiveTexture(GL_TEXTURE0);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
    int diff = 0, lit = 0;
    for (int i = 0; i < HC_N * 4; i++) diff += a[i] != b[i], lit += a[i] != 0;
    hc_extra(&r, "\"differing_bytes\":%d,\"nonzero_bytes\":%d", diff, lit);
    hc_must(&r, diff == 0 && lit > 0, "arrays == immediate");
    hc_must(&r, cat == (GLint)GL_TEXTURE1, "GL_CLIENT_ACTIVE_TEXTURE");
    hc_no_error(&r);
    report(&r);
}

static void sum_case(void) {
    hc_result r;
    hc_res_init(&r, "color-sum-secondary");
    hc_reset_state();
    enable_units(0);
    const double p[4] = {100 / 255.0, 200 / 255.0, 30 / 255.0, 128 / 255.0};
    const double s[3] = {20 / 255.0, 100 / 255.0, 40 / 255.0};
    for (int on = 0; on < 2; on++) {
        hc_clear(0, 0, 0, 0, 1);
        if (on)
            glEnable(GL_COLOR_SUM);
        else
            glDisable(GL_COLOR_SUM);
        glBegin(GL_QUADS);
        glColor4dv(p);
        glSecondaryColor3dv(s);
        glVertex2i(0, 0), glVertex2i(8, 0), glVertex2i(8, 8), glVertex2i(0, 8);
        glEnd();
        read_at(4, 4);
        int e[4];
        for (int c = 0; c < 3; c++) e[c] = to8(p[c] + (on ? s[c] : 0));
        e[3] = to8(p[3]);
        hc_extra(&r, "\"sum%d\":{\"got\":[%d,%d,%d,%d],\"want\":[%d,%d,%d,%d]}", on, px[0], px[1], px[2], px[3], e[0],
                 e[1], e[2], e[3]);
        hc_must(&r, near4(px, e, 1), on ? "C = Cp + Cs" : "secondary ignored without COLOR_SUM");
    }
    glDisable(GL_COLOR_SUM);
    GLfloat cs[4];
    glGetFloatv(GL_CURRENT_SECONDARY_COLOR, cs);
    hc_extra(&r, "\"current_secondary\":[%g,%g,%g,%g]", cs[0], cs[1], cs[2], cs[3]);
    hc_must(&r, fabs(cs[0] - s[0]) < 1e-6 && fabs(cs[1] - s[1]) < 1e-6 && fabs(cs[2] - s[2]) < 1e-6, "GL_CURRENT_SECONDARY_COLOR");
    hc_no_error(&r);
    report(&r);
}

static void state_case(void) {
    hc_result r;
    hc_res_init(&r, "unit-state-queries");
    GLint maxu = 0, act = 0, b0 = 0, b1 = 0;
    glGetIntegerv(GL_MAX_TEXTURE_UNITS, &maxu);
    enable_units(1);
    glActiveTexture(GL_TEXTURE1);
    glGetIntegerv(GL_ACTIVE_TEXTURE, &act);
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &b1);
    GLboolean e1 = glIsEnabled(GL_TEXTURE_2D);
    glActiveTexture(GL_TEXTURE0);
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &b0);
    GLboolean e0 = glIsEnabled(GL_TEXTURE_2D);
    hc_extra(&r, "\"max_units\":%d,\"active\":%d,\"binding\":[%d,%d],\"enabled\":[%d,%d]", maxu, act, b0, b1, e0,
             e1);
    hc_must(&r, maxu >= 2, "GL_MAX_TEXTURE_UNITS >= 2");
    hc_must(&r, act == (GLint)GL_TEXTURE1, "GL_ACTIVE_TEXTURE");
    hc_must(&r, b0 == (GLint)tex[0] && b1 == (GLint)tex[1], "per-unit bindings");
    hc_must(&r, e0 && !e1, "per-unit enables");
    hc_no_error(&r);
    glActiveTexture(GL_TEXTURE0 + 32);
    hc_must(&r, glGetError() == GL_INVALID_ENUM, "glActiveTexture(GL_TEXTURE0+32) INVALID_ENUM");
    glGetIntegerv(GL_ACTIVE_TEXTURE, &act);
    hc_must(&r, act == (GLint)GL_TEXTURE0, "the active unit is unchanged by the error");
    report(&r);
}

/* (four)  all four units: unit 0 REPLACE, units 1-3 ADD, 1x1 textures; C = clamp(sum of the
 *          four texels), A = A0*A1*A2*A3 (ADD multiplies alpha). [MUST] +-1 LSB. */
static void four_units_case(void) {
    hc_result r;
    hc_res_init(&r, "four-units-replace-add-add-add");
    GLint maxu = 0;
    glGetIntegerv(GL_MAX_TEXTURE_UNITS, &maxu);
    if (maxu < 4) {
        hc_must(&r, 0, "GL_MAX_TEXTURE_UNITS >= 4");
        report(&r);
        return;
    }
    static const unsigned char T[4][4] = {{40, 10, 100, 200}, {30, 20, 100, 255}, {20, 30, 100, 128}, {10, 40, 100, 255}};
    GLuint t4[4];
    glGenTextures(4, t4);
    hc_reset_state();
    hc_clear(0, 0, 0, 0, 1);
    for (int u = 0; u < 4; u++) {
        glActiveTexture(GL_TEXTURE0 + u);
        glBindTexture(GL_TEXTURE_2D, t4[u]);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, T[u]);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, u ? GL_ADD : GL_REPLACE);
        glEnable(GL_TEXTURE_2D);
    }
    glActiveTexture(GL_TEXTURE0);
    glColor4f(1, 1, 1, 1);
    glBegin(GL_QUADS);
    glVertex2i(0, 0), glVertex2i(8, 0), glVertex2i(8, 8), glVertex2i(0, 8);
    glEnd();
    read_at(4, 4);
    int e[4];
    for (int c = 0; c < 3; c++) e[c] = to8((T[0][c] + T[1][c] + T[2][c] + T[3][c]) / 255.0);
    e[3] = to8(T[0][3] / 255.0 * T[1][3] / 255.0 * T[2][3] / 255.0 * T[3][3] / 255.0);
    hc_extra(&r, "\"got\":[%d,%d,%d,%d],\"want\":[%d,%d,%d,%d]", px[0], px[1], px[2], px[3], e[0], e[1], e[2], e[3]);
    hc_must(&r, near4(px, e, 1), "C = sum of four texels, A = product");
    for (int u = 3; u >= 0; u--) {
        glActiveTexture(GL_TEXTURE0 + u);
        glDisable(GL_TEXTURE_2D);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    }
    glDeleteTextures(4, t4);
    hc_no_error(&r);
    report(&r);
}

int main(void) {
    hc_begin();
    make_textures();
    chain_case();
    units_case();
    crossbar_case();
    disabled_case();
    arrays_case();
    sum_case();
    state_case();
    four_units_case();
    enable_units(0);
    glDeleteTextures(2, tex);
    return hc_end();
}
