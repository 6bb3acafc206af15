/* lighting_oracle: per-vertex lit colors against an f64 evaluation of the GL 1.5 lighting
 * equation (2.14.1) run on the same f32 inputs.
 *
 * Every case sets the lighting state under the identity modelview (so eye = object
 * coordinates), then draws one primitive per pixel of the 64x64 buffer in pixel ortho:
 *  - one-sided cases: a GL_POINT (size 1) at the pixel centre, so the pixel is the vertex color;
 *  - two-sided / color-material cases: a small triangle (-0.25,-0.25)..(+1.5) around the
 *    pixel, covering only that pixel centre, whose three vertices share position-independent
 *    data (same normal, same color), half of them CCW (front-facing), half CW (back-facing).
 *    With two-side lighting a back face uses the back material and the negated normal.
 * Vertex positions (eye) = (x + 0.5, y + 0.5, z) with z random in [-0.9, 0.9] (for triangles
 * the lighting position of every vertex differs slightly; the oracle uses each vertex's own
 * position and accepts anything between the three vertex colors +-1 LSB).
 *
 * Oracle: c = e + a*a_s + sum_i att_i spot_i (a*a_li + (n.VP) d*d_li + f_i (n.h)^s s*s_li)
 * with x.y = max(dot, 0), 0^0 = 1, h = VP + VP_e (local viewer) or VP + (0,0,1), spot with
 * the normalized spot direction, att = 1/(k0 + k1 d + k2 d^2) for w != 0 and 1 for w = 0,
 * f_i = 1 iff n.VP > 0. Separate specular: the specular part goes to a secondary color;
 * primary and secondary are clamped separately and summed and clamped by the color sum.
 * Where a vertex is within 1e-5 of the spot cutoff or of n.VP = 0, both sides are accepted.
 *
 * [MUST] every pixel within 1 LSB of round(255 * clamp(oracle)) (R, G, B, A); max error per
 * case in max_err_lsb (|got - 255 * clamp(oracle)|). glGetLightfv / glGetMaterialfv: values
 * as specified, positions transformed by the modelview at specification time, spot direction
 * by its upper 3x3, within 1e-5 relative. */
#include "lighting.h"

/* ------------------------------------------------------------------ state + oracle */

typedef struct {
    float amb[4], dif[4], spec[4], pos[4], dir[3], exp, cutoff, att[3];
    int on;
} Lt;
typedef struct {
    float amb[4], dif[4], spec[4], emi[4], shin;
} Mt;
typedef struct {
    Lt l[8];
    Mt m[2];
    float gamb[4];
    int local, two_side, separate, cm_on;
    GLenum cm_face, cm_mode;
} St;

static float frand(float lo, float hi) { return (float)(lo + (hi - lo) * hc_rand01()); }

static void rcolor(float *c, float lo, float hi) {
    for (int i = 0; i < 3; i++) c[i] = frand(lo, hi);
    c[3] = frand(0.3f, 1.0f);
}

static void st_init(St *s) {
    memset(s, 0, sizeof *s);
    for (int i = 0; i < 8; i++) {
        Lt *l = &s->l[i];
        float c = i == 0 ? 1.0f : 0.0f;
        for (int k = 0; k < 3; k++) l->dif[k] = l->spec[k] = c;
        l->amb[3] = l->dif[3] = l->spec[3] = 1;
        l->pos[2] = 1;
        l->dir[2] = -1;
        l->cutoff = 180;
        l->att[0] = 1;
    }
    for (int f = 0; f < 2; f++) {
        Mt *m = &s->m[f];
        for (int k = 0; k < 3; k++) m->amb[k] = 0.2f, m->dif[k] = 0.8f;
        m->amb[3] = m->dif[3] = m->spec[3] = m->emi[3] = 1;
    }
    for (int k = 0; k < 3; k++) s->gamb[k] = 0.2f;
    s->gamb[3] = 1;
    s->cm_face = GL_FRONT_AND_BACK;
    s->cm_mode = GL_AMBIENT_AND_DIFFUSE;
}

static void rand_material(Mt *m) {
    rcolor(m->amb, 0, 0.6f);
    rcolor(m->dif, 0, 0.9f);
    rcolor(m->spec, 0, 1);
    rcolor(m->emi, 0, 0.15f);
    m->shin = frand(0, 128);
}

static void rand_light(Lt *l, int positional) {
    rcolor(l->amb, 0, 0.3f);
    rcolor(l->dif, 0.2f, 1);
    rcolor(l->spec, 0.2f, 1);
    if (positional) {
        l->pos[0] = frand(-20, 84), l->pos[1] = frand(-20, 84), l->pos[2] = frand(-10, 60);
        l->pos[3] = 1;
    } else {
        l->pos[0] = frand(-1, 1), l->pos[1] = frand(-1, 1), l->pos[2] = frand(0, 1.5f);
        l->pos[3] = 0;
    }
    l->on = 1;
}

/* Load St into GL (identity modelview). */
static void st_apply(const St *s) {
    lit_defaults();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    for (int i = 0; i < 8; i++) {
        const Lt *l = &s->l[i];
        GLenum n = GL_LIGHT0 + i;
        glLightfv(n, GL_AMBIENT, l->amb);
        glLightfv(n, GL_DIFFUSE, l->dif);
        glLightfv(n, GL_SPECULAR, l->spec);
        glLightfv(n, GL_POSITION, l->pos);
        glLightfv(n, GL_SPOT_DIRECTION, l->dir);
        glLightf(n, GL_SPOT_EXPONENT, l->exp);
        glLightf(n, GL_SPOT_CUTOFF, l->cutoff);
        glLightf(n, GL_CONSTANT_ATTENUATION, l->att[0]);
        glLightf(n, GL_LINEAR_ATTENUATION, l->att[1]);
        glLightf(n, GL_QUADRATIC_ATTENUATION, l->att[2]);
        if (l->on) glEnable(n);
    }
    for (int f = 0; f < 2; f++) {
        GLenum face = f ? GL_BACK : GL_FRONT;
        glMaterialfv(face, GL_AMBIENT, s->m[f].amb);
        glMaterialfv(face, GL_DIFFUSE, s->m[f].dif);
        glMaterialfv(face, GL_SPECULAR, s->m[f].spec);
        glMaterialfv(face, GL_EMISSION, s->m[f].emi);
        glMaterialf(face, GL_SHININESS, s->m[f].shin);
    }
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, s->gamb);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, s->local);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, s->two_side);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL,
                  s->separate ? GL_SEPARATE_SPECULAR_COLOR : GL_SINGLE_COLOR);
    glColorMaterial(s->cm_face, s->cm_mode);
    if (s->cm_on) glEnable(GL_COLOR_MATERIAL);
    glEnable(GL_LIGHTING);
}

static double dot3(const double *a, const double *b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
static void unit3(double *a) {
    double l = sqrt(dot3(a, a));
    if (l > 0) a[0] /= l, a[1] /= l, a[2] /= l;
}
static double clamp01(double x) { return x < 0 ? 0 : x > 1 ? 1 : x; }

/* Final fragment color (after clamp and color sum) of a vertex lit for face f (0 front,
 * 1 back: back material, negated normal). bias moves the spot-cutoff and n.VP > 0 decisions. */
static void oracle(const St *s, const float *pos, const float *nrm, const float *col, int f,
                   double bias, double out[4]) {
    Mt m = s->m[f];
    if (s->cm_on && (s->cm_face == GL_FRONT_AND_BACK || (s->cm_face == GL_FRONT) == (f == 0))) {
        float *dst[2] = {NULL, NULL};
        switch (s->cm_mode) {
        case GL_AMBIENT: dst[0] = m.amb; break;
        case GL_DIFFUSE: dst[0] = m.dif; break;
        case GL_SPECULAR: dst[0] = m.spec; break;
        case GL_EMISSION: dst[0] = m.emi; break;
        default: dst[0] = m.amb, dst[1] = m.dif; break;
        }
        for (int k = 0; k < 2; k++)
            if (dst[k]) memcpy(dst[k], col, 4 * sizeof(float));
    }
    double V[3] = {pos[0], pos[1], pos[2]};
    double n[3] = {nrm[0], nrm[1], nrm[2]};
    if (f) n[0] = -n[0], n[1] = -n[1], n[2] = -n[2];
    double pri[3], sec[3] = {0, 0, 0};
    for (int k = 0; k < 3; k++) pri[k] = (double)m.emi[k] + (double)m.amb[k] * s->gamb[k];
    for (int i = 0; i < 8; i++) {
        const Lt *l = &s->l[i];
        if (!l->on) continue;
        double VP[3], att = 1;
        if (l->pos[3] != 0) {
            for (int k = 0; k < 3; k++) VP[k] = (double)l->pos[k] / l->pos[3] - V[k];
            double d = sqrt(dot3(VP, VP));
            att = 1.0 / (l->att[0] + l->att[1] * d + l->att[2] * d * d);
        } else {
            for (int k = 0; k < 3; k++) VP[k] = l->pos[k];
        }
        unit3(VP);
        double spot = 1;
        if (l->cutoff != 180) {
            double sd[3] = {l->dir[0], l->dir[1], l->dir[2]};
            unit3(sd);
            double c = -dot3(VP, sd);
            if (c < 0) c = 0;
            if (c + bias >= cos(l->cutoff * M_PI / 180))
                spot = l->exp == 0 ? 1 : pow(c, l->exp);
            else
                spot = 0;
        }
        double ndl = dot3(n, VP);
        double h[3];
        if (s->local) {
            double e[3] = {-V[0], -V[1], -V[2]};
            unit3(e);
            for (int k = 0; k < 3; k++) h[k] = VP[k] + e[k];
        } else {
            for (int k = 0; k < 3; k++) h[k] = VP[k] + (k == 2);
        }
        unit3(h);
        double ndh = dot3(n, h);
        if (ndh < 0) ndh = 0;
        double fi = ndl + bias > 0 ? 1 : 0;
        double sp = fi * (m.shin == 0 ? 1 : pow(ndh, m.shin));
        double kd = ndl > 0 ? ndl : 0;
        for (int k = 0; k < 3; k++) {
            double a = (double)m.amb[k] * l->amb[k] + kd * m.dif[k] * l->dif[k];
            double sv = sp * m.spec[k] * l->spec[k];
            pri[k] += att * spot * a;
            if (s->separate) sec[k] += att * spot * sv;
            else pri[k] += att * spot * sv;
        }
    }
    for (int k = 0; k < 3; k++) out[k] = clamp01(clamp01(pri[k]) + clamp01(sec[k]));
    out[3] = clamp01(m.dif[3]);
}

/* ------------------------------------------------------------------ per-pixel data */

typedef struct {
    float pos[3][3]; /* lighting positions of the (1 or 3) vertices */
    float n[3], c[4];
    int back;        /* drawn back-facing (triangles only) */
} Px;

static Px px[HC_N];

static void rnormal(float *n, float zlo) {
    double v[3];
    do {
        v[0] = 2 * hc_rand01() - 1, v[1] = 2 * hc_rand01() - 1, v[2] = zlo + (1 - zlo) * hc_rand01();
    } while (dot3(v, v) < 0.01 || dot3(v, v) > 1);
    unit3(v);
    for (int k = 0; k < 3; k++) n[k] = (float)v[k];
}

static void gen_pixels(float zlo_normal, int tris) {
    for (int i = 0; i < HC_N; i++) {
        Px *p = &px[i];
        float x = (float)(i % HC_W), y = (float)(i / HC_W), z = frand(-0.9f, 0.9f);
        p->back = tris ? (int)((i * 7 + i / HC_W) % 2) : 0;
        if (tris) {
            float a[3][2] = {{x - 0.25f, y - 0.25f}, {x + 1.5f, y - 0.25f}, {x - 0.25f, y + 1.5f}};
            for (int v = 0; v < 3; v++) {
                int src = p->back ? (v == 1 ? 2 : v == 2 ? 1 : 0) : v; /* CW order for back */
                p->pos[v][0] = a[src][0], p->pos[v][1] = a[src][1], p->pos[v][2] = z;
            }
        } else {
            p->pos[0][0] = x + 0.5f, p->pos[0][1] = y + 0.5f, p->pos[0][2] = z;
        }
        rnormal(p->n, zlo_normal);
        rcolor(p->c, 0, 1);
    }
}

static void draw_pixels(int tris) {
    hc_clear(0, 0, 0, 0, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glBegin(tris ? GL_TRIANGLES : GL_POINTS);
    for (int i = 0; i < HC_N; i++) {
        const Px *p = &px[i];
        for (int v = 0; v < (tris ? 3 : 1); v++) {
            glColor4fv(p->c);
            glNormal3fv(p->n);
            glVertex3fv(p->pos[v]);
        }
    }
    glEnd();
}

/* Compare the framebuffer with the oracle; returns the number of failing pixels. */
static long check(hc_result *r, const St *s, int tris) {
    static unsigned char img[HC_N * 4];
    hc_read_rgba(img);
    long bad = 0;
    double maxe = 0, sum = 0;
    int first = -1;
    double lo_first[4] = {0}, hi_first[4] = {0};
    for (int i = 0; i < HC_N; i++) {
        const Px *p = &px[i];
        int face = (tris && p->back && s->two_side) ? 1 : 0;
        double lo[4] = {2, 2, 2, 2}, hi[4] = {-1, -1, -1, -1};
        for (int v = 0; v < (tris ? 3 : 1); v++)
            for (int b = -1; b <= 1; b++) {
                double o[4];
                oracle(s, p->pos[v], p->n, p->c, face, b * 1e-5, o);
                for (int k = 0; k < 4; k++) lo[k] = fmin(lo[k], o[k]), hi[k] = fmax(hi[k], o[k]);
            }
        int ok = 1;
        for (int k = 0; k < 4; k++) {
            double g = img[4 * i + k];
            double e = g < 255 * lo[k] ? 255 * lo[k] - g : g > 255 * hi[k] ? g - 255 * hi[k] : 0;
            if (e > maxe) maxe = e;
            sum += e;
            if (g < floor(255 * lo[k] + 0.5) - 1 || g > floor(255 * hi[k] + 0.5) + 1) ok = 0;
        }
        if (!ok) {
            bad++;
            if (first < 0) {
                first = i;
                memcpy(lo_first, lo, sizeof lo);
                memcpy(hi_first, hi, sizeof hi);
            }
        }
    }
    if (maxe > r->max_err_lsb) r->max_err_lsb = maxe;
    r->mean_err_lsb = sum / (HC_N * 4.0);
    hc_extra(r, "\"bad_pixels\":%ld", bad);
    if (first >= 0) {
        const unsigned char *g = img + 4 * first;
        hc_extra(r,
                 "\"first_bad\":{\"x\":%d,\"y\":%d,\"got\":[%d,%d,%d,%d],"
                 "\"oracle\":[%.2f,%.2f,%.2f,%.2f],\"oracle_hi\":[%.2f,%.2f,%.2f,%.2f],\"back\":%d}",
                 first % HC_W, first / HC_W, g[0], g[1], g[2], g[3], 255 * lo_first[0],
                 255 * lo_first[1], 255 * lo_first[2], 255 * lo_first[3], 255 * hi_first[0],
                 255 * hi_first[1], 255 * hi_first[2], 255 * hi_first[3], px[first].back);
    }
    hc_must(r, bad == 0, "lit color off by more than 1 LSB");
    return bad;
}

static void run_case(const char *name, St *s, int tris, float zlo_normal) {
    hc_result r;
    hc_res_init(&r, "LIT-%s", name);
    r.max_err_lsb = 0;
    hc_reset_state();
    gen_pixels(zlo_normal, tris);
    st_apply(s);
    draw_pixels(tris);
    hc_no_error(&r);
    check(&r, s, tris);
    lit_defaults();
    hc_no_error(&r);
    report(&r);
}

/* ------------------------------------------------------------------ cases */

static void base(St *s, int nlights, int positional) {
    st_init(s);
    rand_material(&s->m[0]);
    rand_material(&s->m[1]);
    rcolor(s->gamb, 0, 0.25f);
    for (int i = 0; i < nlights; i++) {
        rand_light(&s->l[i], positional);
        s->l[i].spec[3] = s->l[i].dif[3] = s->l[i].amb[3] = 1;
    }
}

static void get_checks(void) {
    hc_result r;
    hc_res_init(&r, "LIT-get-light-material");
    hc_reset_state();
    lit_defaults();
    double maxrel = 0;
#define CHK(got, want)                                                                      \
    do {                                                                                    \
        double e_ = fabs((double)(got) - (want)) / fmax(1.0, fabs((double)(want)));                   \
        if (e_ > maxrel) maxrel = e_;                                                       \
    } while (0)
    /* Defaults. */
    GLfloat v[4];
    glGetLightfv(GL_LIGHT0, GL_DIFFUSE, v);
    for (int k = 0; k < 4; k++) CHK(v[k], 1);
    glGetLightfv(GL_LIGHT3, GL_SPECULAR, v);
    for (int k = 0; k < 4; k++) CHK(v[k], k == 3);
    glGetLightfv(GL_LIGHT5, GL_POSITION, v);
    for (int k = 0; k < 4; k++) CHK(v[k], k == 2);
    glGetMaterialfv(GL_BACK, GL_DIFFUSE, v);
    for (int k = 0; k < 4; k++) CHK(v[k], k == 3 ? 1 : 0.8f);
    /* Positions / directions under a modelview. */
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(3, -2, 5);
    glRotatef(30, 1, 2, 3);
    glScalef(2, 0.5f, 1.5f);
    GLfloat M[16];
    glGetFloatv(GL_MODELVIEW_MATRIX, M);
    GLfloat p[4] = {1, 2, 3, 1}, d[4] = {0.5f, -1, 2, 0}, q[4] = {-1, 4, 0.5f, 0};
    glLightfv(GL_LIGHT2, GL_POSITION, p);
    glLightfv(GL_LIGHT3, GL_POSITION, q);
    glLightfv(GL_LIGHT2, GL_SPOT_DIRECTION, d);
    glLoadIdentity(); /* a later change of the matrix must not affect the stored values */
    double w[4];
    glGetLightfv(GL_LIGHT2, GL_POSITION, v);
    hc_xform(M, p[0], p[1], p[2], p[3], w);
    for (int k = 0; k < 4; k++) CHK(v[k], w[k]);
    hc_extra(&r, "\"pos\":[%g,%g,%g,%g],\"pos_expected\":[%g,%g,%g,%g]", v[0], v[1], v[2], v[3], w[0], w[1], w[2], w[3]);
    glGetLightfv(GL_LIGHT3, GL_POSITION, v);
    hc_xform(M, q[0], q[1], q[2], q[3], w);
    for (int k = 0; k < 4; k++) CHK(v[k], w[k]);
    glGetLightfv(GL_LIGHT2, GL_SPOT_DIRECTION, v);
    hc_xform(M, d[0], d[1], d[2], 0, w);
    for (int k = 0; k < 3; k++) CHK(v[k], w[k]);
    hc_extra(&r, "\"dir\":[%g,%g,%g],\"dir_expected\":[%g,%g,%g]", v[0], v[1], v[2], w[0], w[1], w[2]);
    /* Scalars, integer queries. */
    glLightf(GL_LIGHT4, GL_SPOT_EXPONENT, 17.5f);
    glLightf(GL_LIGHT4, GL_SPOT_CUTOFF, 33);
    glLightf(GL_LIGHT4, GL_CONSTANT_ATTENUATION, 0.25f);
    glLightf(GL_LIGHT4, GL_LINEAR_ATTENUATION, 0.125f);
    glLightf(GL_LIGHT4, GL_QUADRATIC_ATTENUATION, 0.0625f);
    glGetLightfv(GL_LIGHT4, GL_SPOT_EXPONENT, v); CHK(v[0], 17.5);
    glGetLightfv(GL_LIGHT4, GL_SPOT_CUTOFF, v); CHK(v[0], 33);
    glGetLightfv(GL_LIGHT4, GL_CONSTANT_ATTENUATION, v); CHK(v[0], 0.25);
    glGetLightfv(GL_LIGHT4, GL_LINEAR_ATTENUATION, v); CHK(v[0], 0.125);
    glGetLightfv(GL_LIGHT4, GL_QUADRATIC_ATTENUATION, v); CHK(v[0], 0.0625);
    GLint iv[4];
    glGetLightiv(GL_LIGHT4, GL_SPOT_CUTOFF, iv); CHK(iv[0], 33);
    /* Materials. */
    lit_mat(GL_FRONT, GL_AMBIENT, 0.1f, 0.2f, 0.3f, 0.4f);
    lit_mat(GL_BACK, GL_AMBIENT, 0.5f, 0.6f, 0.7f, 0.8f);
    lit_mat(GL_FRONT_AND_BACK, GL_EMISSION, 0.05f, 0.1f, 0.15f, 0.9f);
    glMaterialf(GL_FRONT, GL_SHININESS, 12.5f);
    glMateriali(GL_BACK, GL_SHININESS, 100);
    glGetMaterialfv(GL_FRONT, GL_AMBIENT, v);
    CHK(v[0], 0.1f); CHK(v[1], 0.2f); CHK(v[2], 0.3f); CHK(v[3], 0.4f);
    glGetMaterialfv(GL_BACK, GL_AMBIENT, v);
    CHK(v[0], 0.5f); CHK(v[1], 0.6f); CHK(v[2], 0.7f); CHK(v[3], 0.8f);
    glGetMaterialfv(GL_BACK, GL_EMISSION, v);
    CHK(v[0], 0.05f); CHK(v[1], 0.1f); CHK(v[2], 0.15f); CHK(v[3], 0.9f);
    glGetMaterialfv(GL_FRONT, GL_SHININESS, v); CHK(v[0], 12.5);
    glGetMaterialfv(GL_BACK, GL_SHININESS, v); CHK(v[0], 100);
    /* GL_AMBIENT_AND_DIFFUSE sets both. */
    lit_mat(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.25f, 0.5f, 0.75f, 1);
    glGetMaterialfv(GL_FRONT, GL_DIFFUSE, v);
    CHK(v[0], 0.25); CHK(v[1], 0.5); CHK(v[2], 0.75); CHK(v[3], 1);
    glGetMaterialfv(GL_FRONT, GL_AMBIENT, v);
    CHK(v[0], 0.25); CHK(v[1], 0.5); CHK(v[2], 0.75); CHK(v[3], 1);
    /* Color material tracks the current color into the material (2.14.3). */
    glColorMaterial(GL_BACK, GL_SPECULAR);
    glEnable(GL_COLOR_MATERIAL);
    glColor4f(0.125f, 0.25f, 0.375f, 0.5f);
    glGetMaterialfv(GL_BACK, GL_SPECULAR, v);
    CHK(v[0], 0.125); CHK(v[1], 0.25); CHK(v[2], 0.375); CHK(v[3], 0.5);
    glGetMaterialfv(GL_FRONT, GL_SPECULAR, v);
    CHK(v[0], 0); CHK(v[1], 0); CHK(v[2], 0); CHK(v[3], 1);
    glDisable(GL_COLOR_MATERIAL);
    glColor4f(1, 1, 1, 1);
    glGetMaterialfv(GL_BACK, GL_SPECULAR, v);
    CHK(v[0], 0.125);
    /* Light model. */
    GLfloat la[4] = {0.3f, 0.2f, 0.1f, 0.7f};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, la);
    glGetFloatv(GL_LIGHT_MODEL_AMBIENT, v);
    for (int k = 0; k < 4; k++) CHK(v[k], la[k]);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    glGetIntegerv(GL_LIGHT_MODEL_COLOR_CONTROL, iv);
    hc_must(&r, iv[0] == GL_SEPARATE_SPECULAR_COLOR, "LIGHT_MODEL_COLOR_CONTROL");
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_RED);
    hc_must(&r, glGetError() == GL_INVALID_ENUM, "bad color control must be INVALID_ENUM");
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
    GLboolean bv = 0;
    glGetBooleanv(GL_LIGHT_MODEL_TWO_SIDE, &bv);
    hc_must(&r, bv == GL_TRUE, "LIGHT_MODEL_TWO_SIDE");
    glGetIntegerv(GL_MAX_LIGHTS, iv);
    hc_must(&r, iv[0] >= 8, "MAX_LIGHTS >= 8");
    hc_extra(&r, "\"max_rel_err\":%.3g", maxrel);
    hc_must(&r, maxrel <= 1e-5, "queried value");
#undef CHK
    lit_defaults();
    hc_no_error(&r);
    report(&r);
}

int main(void) {
    hc_begin();
    St s;
    char name[64];

    base(&s, 2, 0);
    run_case("directional-2", &s, 0, -0.3f);
    base(&s, 1, 0);
    s.m[0].shin = 0;
    run_case("directional-shininess0", &s, 0, -0.5f);
    base(&s, 3, 1);
    run_case("positional-3", &s, 0, -0.3f);
    base(&s, 1, 1);
    s.l[0].pos[0] = 64, s.l[0].pos[1] = 40, s.l[0].pos[2] = 30, s.l[0].pos[3] = 2; /* w = 2 */
    run_case("positional-w2", &s, 0, -0.3f);

    /* Spot lights whose cutoff cone crosses the grid. */
    base(&s, 2, 1);
    s.l[0].pos[0] = 32, s.l[0].pos[1] = 32, s.l[0].pos[2] = 40, s.l[0].pos[3] = 1;
    s.l[0].cutoff = 25, s.l[0].exp = 0;
    s.l[1].pos[0] = 10, s.l[1].pos[1] = 50, s.l[1].pos[2] = 30, s.l[1].pos[3] = 1;
    s.l[1].dir[0] = 0.6f, s.l[1].dir[1] = -0.5f, s.l[1].dir[2] = -2.5f; /* not unit */
    s.l[1].cutoff = 35, s.l[1].exp = 12;
    run_case("spot-cutoff-boundary", &s, 0, 0.2f);
    base(&s, 1, 1);
    s.l[0].pos[0] = 20, s.l[0].pos[1] = 44, s.l[0].pos[2] = 15, s.l[0].pos[3] = 1;
    s.l[0].dir[0] = 0.3f, s.l[0].dir[1] = -0.4f, s.l[0].dir[2] = -1;
    s.l[0].cutoff = 60, s.l[0].exp = 128;
    run_case("spot-exponent128", &s, 0, 0.2f);

    /* Attenuation. */
    base(&s, 3, 1);
    s.l[0].att[0] = 0.5f, s.l[0].att[1] = 0.02f, s.l[0].att[2] = 0;
    s.l[1].att[0] = 0.2f, s.l[1].att[1] = 0, s.l[1].att[2] = 0.0008f;
    s.l[2].att[0] = 0, s.l[2].att[1] = 0.05f, s.l[2].att[2] = 0.0002f;
    run_case("attenuation", &s, 0, -0.3f);
    base(&s, 1, 0);
    s.l[0].att[0] = 3, s.l[0].att[1] = 2, s.l[0].att[2] = 1; /* directional: ignored */
    run_case("attenuation-directional", &s, 0, -0.3f);

    /* Eight lights of every kind. */
    base(&s, 8, 1);
    for (int i = 0; i < 8; i++) {
        for (int k = 0; k < 3; k++) s.l[i].dif[k] *= 0.35f, s.l[i].spec[k] *= 0.3f;
        if (i % 3 == 0) s.l[i].pos[3] = 0, s.l[i].pos[2] = 1;
        if (i % 3 == 1) s.l[i].cutoff = frand(10, 80), s.l[i].exp = frand(0, 20);
        s.l[i].att[1] = (i % 2) ? 0.01f : 0;
    }
    run_case("eight-lights", &s, 0, -0.3f);
    s.local = 1;
    run_case("eight-lights-local-viewer", &s, 0, -0.3f);

    /* Local viewer on / off with strong specular. */
    for (int lv = 0; lv < 2; lv++) {
        base(&s, 2, 1);
        s.l[1].pos[3] = 0;
        s.local = lv;
        s.m[0].shin = 20;
        snprintf(name, sizeof name, "local-viewer-%s", lv ? "on" : "off");
        run_case(name, &s, 0, -0.2f);
    }

    /* Shininess values. */
    const float shin[] = {0, 1, 5, 50, 128};
    for (int i = 0; i < 5; i++) {
        base(&s, 2, i % 2);
        s.m[0].shin = shin[i];
        for (int k = 0; k < 3; k++) s.m[0].dif[k] *= 0.3f;
        snprintf(name, sizeof name, "shininess-%g", shin[i]);
        run_case(name, &s, 0, -0.3f);
    }

    /* Separate specular color, where primary and specular both saturate at places. */
    for (int sep = 0; sep < 2; sep++) {
        base(&s, 3, 1);
        s.separate = sep;
        for (int k = 0; k < 3; k++) s.m[0].spec[k] = 1, s.m[0].dif[k] = frand(0.6f, 1);
        s.m[0].shin = 8;
        snprintf(name, sizeof name, "specular-%s", sep ? "separate" : "single");
        run_case(name, &s, 0, -0.2f);
    }
    base(&s, 2, 1);
    s.separate = 1, s.local = 1, s.cm_on = 1, s.cm_mode = GL_DIFFUSE;
    run_case("separate-local-colormaterial", &s, 0, -0.2f);

    /* Two-sided lighting (triangles, half of them back-facing). */
    for (int ts = 0; ts < 2; ts++) {
        base(&s, 3, 1);
        s.two_side = ts;
        snprintf(name, sizeof name, "two-side-%s", ts ? "on" : "off");
        run_case(name, &s, 1, -1.0f);
    }
    base(&s, 2, 0);
    s.two_side = 1, s.separate = 1;
    run_case("two-side-separate-specular", &s, 1, -1.0f);

    /* Every color-material mode for every face, two-sided so both faces are seen. */
    const GLenum modes[] = {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION, GL_AMBIENT_AND_DIFFUSE};
    const char *mnames[] = {"ambient", "diffuse", "specular", "emission", "ambient_and_diffuse"};
    const GLenum faces[] = {GL_FRONT, GL_BACK, GL_FRONT_AND_BACK};
    const char *fnames[] = {"front", "back", "front_and_back"};
    for (int mi = 0; mi < 5; mi++)
        for (int fi = 0; fi < 3; fi++) {
            base(&s, 2, 1);
            for (int k = 0; k < 3; k++) s.gamb[k] = 0.4f;
            s.two_side = 1, s.cm_on = 1, s.cm_mode = modes[mi], s.cm_face = faces[fi];
            snprintf(name, sizeof name, "colormaterial-%s-%s", mnames[mi], fnames[fi]);
            run_case(name, &s, 1, -1.0f);
        }
    /* One-sided color material on points. */
    base(&s, 2, 0);
    s.cm_on = 1;
    run_case("colormaterial-default-points", &s, 0, -0.3f);

    get_checks();
    return hc_end();
}
