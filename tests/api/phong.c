/* GL_WIN_phong_shading: glShadeModel(GL_PHONG_WIN) lights per fragment from the
 * perspective-correctly interpolated, renormalised eye normal (and eye position).
 *
 * The reference is independent of the code under test: for every pixel centre an f64 ray
 * from the eye is intersected with the scene's triangles (the same object coordinates the
 * program sends), the nearest hit's barycentric weights interpolate the vertex normals (and
 * colors) exactly, and the GL 1.5 lighting equation (2.14.1, written out here in f64) is
 * evaluated there. Compared: pixels whose centre and four neighbours' centres all hit (so
 * the silhouette, where coverage rules decide, is left out). Errors are in 8-bit steps
 * (LSB) of |byte - 255 * reference|; figures are printed (% within 0.5 / 1 LSB, max), and
 * the asserted bounds are a little above what was measured. Gouraud's error against the
 * same per-pixel reference is printed too (what Phong shading fixes).
 *
 * Scenes: a low-polygon sphere lit by a directional and an attenuated point light (single
 * color, infinite viewer), then with separate specular, a local viewer and color material
 * (a per-vertex diffuse color); a large floor quad (two triangles) under a spot light
 * whose highlight lies inside one triangle, away from every vertex; a two-sided quad seen
 * from the back; the floor again textured and fogged with separate specular; the per-fragment (color material) and eight-lane paths agree. Also: the enum and hint state, glPushAttrib(GL_LIGHTING_BIT), display
 * lists, GL_PHONG_WIN with lighting off drawing as GL_SMOOTH byte for byte, a material
 * changed between draws, glMaterial between glBegin and glEnd (lit per vertex). */
#define GL_GLEXT_PROTOTYPES
#include "check.h"
#include <GL/glext.h>

#define W 160
#define H 160
static unsigned char buf[W * H * 4];

/* Frustum and eye-space scene: the modelview is the identity, so object = eye space. */
#define FN 2.0
#define FF 20.0
#define FX 0.8 /* right = top = FX */

typedef struct {
    double p[3], n[3], c[4];
} Vtx;

#define MAXT 2048
static Vtx tri[MAXT][3];
static int ntri;

static void add_tri(const Vtx *a, const Vtx *b, const Vtx *c) {
    tri[ntri][0] = *a;
    tri[ntri][1] = *b;
    tri[ntri][2] = *c;
    ntri++;
}

/* Sphere of radius R at (0, 0, -6), SL slices x ST stacks, normals the unit sphere's, colors
 * from the normal. */
#define SL 10
#define ST 7
static void sphere_vtx(int i, int j, Vtx *v) {
    double lon = 2 * M_PI * i / SL, lat = M_PI * j / ST - M_PI / 2;
    double n[3] = {cos(lat) * cos(lon), sin(lat), cos(lat) * sin(lon)};
    for (int k = 0; k < 3; k++) {
        v->n[k] = n[k];
        v->c[k] = 0.5 + 0.45 * n[(k + 1) % 3];
    }
    v->c[3] = 1;
    v->p[0] = 1.4 * n[0];
    v->p[1] = 1.4 * n[1];
    v->p[2] = 1.4 * n[2] - 6;
}

static void build_sphere(void) {
    ntri = 0;
    for (int i = 0; i < SL; i++)
        for (int j = 0; j < ST; j++) {
            Vtx a, b, c, d;
            sphere_vtx(i, j, &a);
            sphere_vtx(i + 1, j, &b);
            sphere_vtx(i + 1, j + 1, &c);
            sphere_vtx(i, j + 1, &d);
            /* CCW seen from outside. */
            add_tri(&a, &d, &c);
            add_tri(&a, &c, &b);
        }
}

static void build_floor(void) {
    ntri = 0;
    Vtx v[4] = {{{-4, -1, -3}, {0, 1, 0}, {1, 1, 1, 1}},
                {{4, -1, -3}, {0, 1, 0}, {1, 1, 1, 1}},
                {{4, -1, -11}, {0, 1, 0}, {1, 1, 1, 1}},
                {{-4, -1, -11}, {0, 1, 0}, {1, 1, 1, 1}}};
    /* Diagonal v0-v2: x = -4 + (z + 3) at height ... (see main for the spot's place). */
    add_tri(&v[0], &v[1], &v[2]);
    add_tri(&v[0], &v[2], &v[3]);
}

static void send_tris(void) {
    glBegin(GL_TRIANGLES);
    for (int t = 0; t < ntri; t++)
        for (int k = 0; k < 3; k++) {
            const Vtx *v = &tri[t][k];
            glColor4d(v->c[0], v->c[1], v->c[2], v->c[3]);
            glTexCoord2f(0.5f, 0.5f);
            glNormal3d(v->n[0], v->n[1], v->n[2]);
            glVertex3d(v->p[0], v->p[1], v->p[2]);
        }
    glEnd();
}

/* ---- the f64 lighting equation ---- */
typedef struct {
    double amb[4], dif[4], spe[4], pos[4], spot_dir[3], spot_exp, spot_cut, att[3];
    int on;
} RLight;
typedef struct {
    double amb[4], dif[4], spe[4], emi[4], shin;
} RMat;
static RLight L[8];
static RMat M[2];
static double model_amb[4] = {0.2, 0.2, 0.2, 1};
static int local_viewer, separate, two_side, cm_diffuse;
/* A 1x1 GL_MODULATE texture's texel (textured) and linear fog from FOG_START to FOG_END
 * (fogged): applied after lighting, before and after the color sum as in 3.8-3.10. */
static int textured, fogged;
static const double texel[3] = {0.5, 1.0, 0.75}, fog_color[3] = {0.2, 0.3, 0.6};
#define FOG_START 4.0
#define FOG_END 14.0

static double dot3(const double *a, const double *b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
static void norm3(double *a) {
    double l = sqrt(dot3(a, a));
    if (l > 0)
        for (int k = 0; k < 3; k++)
            a[k] /= l;
}
static double clamp01(double x) { return x < 0 ? 0 : x > 1 ? 1 : x; }

static void light_ref(const double *v, const double *n_in, const double *color, int back, double out[4]) {
    RMat m = M[back];
    double n[3] = {n_in[0], n_in[1], n_in[2]};
    if (back)
        for (int k = 0; k < 3; k++)
            n[k] = -n[k];
    if (cm_diffuse)
        for (int k = 0; k < 4; k++)
            m.dif[k] = color[k];
    double prim[3], sec[3] = {0, 0, 0};
    for (int k = 0; k < 3; k++)
        prim[k] = m.emi[k] + m.amb[k] * model_amb[k];
    for (int i = 0; i < 8; i++) {
        const RLight *l = &L[i];
        if (!l->on)
            continue;
        double vp[3], att = 1;
        if (l->pos[3] != 0) {
            for (int k = 0; k < 3; k++)
                vp[k] = l->pos[k] / l->pos[3] - v[k];
            double d = sqrt(dot3(vp, vp));
            norm3(vp);
            att = 1 / (l->att[0] + l->att[1] * d + l->att[2] * d * d);
        } else {
            for (int k = 0; k < 3; k++)
                vp[k] = l->pos[k];
            norm3(vp);
        }
        double spot = 1;
        if (l->spot_cut != 180) {
            double sd[3] = {l->spot_dir[0], l->spot_dir[1], l->spot_dir[2]};
            norm3(sd);
            double c = -dot3(vp, sd);
            spot = c >= cos(l->spot_cut * M_PI / 180) ? (l->spot_exp == 0 ? 1 : pow(c > 0 ? c : 0, l->spot_exp)) : 0;
        }
        double ndl = dot3(n, vp);
        double h[3];
        for (int k = 0; k < 3; k++)
            h[k] = vp[k];
        if (local_viewer) {
            double e[3] = {-v[0], -v[1], -v[2]};
            norm3(e);
            for (int k = 0; k < 3; k++)
                h[k] += e[k];
        } else {
            h[2] += 1;
        }
        norm3(h);
        double ndh = dot3(n, h);
        double f = ndl > 0 ? 1 : 0;
        double sp = f * (m.shin == 0 ? 1 : pow(ndh > 0 ? ndh : 0, m.shin));
        for (int k = 0; k < 3; k++) {
            double a = m.amb[k] * l->amb[k] + (ndl > 0 ? ndl : 0) * m.dif[k] * l->dif[k];
            double s = sp * m.spe[k] * l->spe[k];
            if (separate)
                sec[k] += att * spot * s;
            else
                a += s;
            prim[k] += att * spot * a;
        }
    }
    for (int k = 0; k < 3; k++) {
        double c = clamp01(prim[k]) * (textured ? floor(texel[k] * 255) / 255 : 1.0); /* the stored texel */
        out[k] = clamp01(c + clamp01(sec[k]));
        if (fogged) {
            /* |z_eye| as the fog distance (3.10 allows it; Mesa and softgl use it). */
            double f = clamp01((FOG_END - fabs(v[2])) / (FOG_END - FOG_START));
            out[k] = f * out[k] + (1 - f) * fog_color[k];
        }
    }
    out[3] = clamp01(m.dif[3]);
}

/* The reference color at pixel (x, y): 0 when the centre's ray hits nothing. */
static int ref_pixel(int x, int y, double out[4]) {
    double d[3] = {((x + 0.5) / W * 2 - 1) * FX, ((y + 0.5) / H * 2 - 1) * FX, -FN};
    double best = 1e30, bw[3] = {0, 0, 0};
    int bt = -1;
    for (int t = 0; t < ntri; t++) {
        /* Moller-Trumbore, origin at the eye. */
        const double *p0 = tri[t][0].p, *p1 = tri[t][1].p, *p2 = tri[t][2].p;
        double e1[3], e2[3], pv[3], tv[3], qv[3];
        for (int k = 0; k < 3; k++) {
            e1[k] = p1[k] - p0[k];
            e2[k] = p2[k] - p0[k];
        }
        pv[0] = d[1] * e2[2] - d[2] * e2[1];
        pv[1] = d[2] * e2[0] - d[0] * e2[2];
        pv[2] = d[0] * e2[1] - d[1] * e2[0];
        double det = dot3(e1, pv);
        if (fabs(det) < 1e-15)
            continue;
        for (int k = 0; k < 3; k++)
            tv[k] = -p0[k];
        double u = dot3(tv, pv) / det;
        if (u < 0 || u > 1)
            continue;
        qv[0] = tv[1] * e1[2] - tv[2] * e1[1];
        qv[1] = tv[2] * e1[0] - tv[0] * e1[2];
        qv[2] = tv[0] * e1[1] - tv[1] * e1[0];
        double w = dot3(d, qv) / det;
        if (w < 0 || u + w > 1)
            continue;
        double s = dot3(e2, qv) / det;
        if (s > 0 && s < best) {
            best = s;
            bt = t;
            bw[0] = 1 - u - w;
            bw[1] = u;
            bw[2] = w;
        }
    }
    if (bt < 0)
        return 0;
    double v[3], n[3], c[4];
    for (int k = 0; k < 4; k++) {
        if (k < 3) {
            v[k] = best * d[k];
            n[k] = bw[0] * tri[bt][0].n[k] + bw[1] * tri[bt][1].n[k] + bw[2] * tri[bt][2].n[k];
        }
        c[k] = bw[0] * tri[bt][0].c[k] + bw[1] * tri[bt][1].c[k] + bw[2] * tri[bt][2].c[k];
    }
    norm3(n);
    /* Facing from the window-space orientation = the sign of the eye-space normal of the
     * triangle's plane against the view ray. */
    double e1[3], e2[3], fn[3];
    for (int k = 0; k < 3; k++) {
        e1[k] = tri[bt][1].p[k] - tri[bt][0].p[k];
        e2[k] = tri[bt][2].p[k] - tri[bt][0].p[k];
    }
    fn[0] = e1[1] * e2[2] - e1[2] * e2[1];
    fn[1] = e1[2] * e2[0] - e1[0] * e2[2];
    fn[2] = e1[0] * e2[1] - e1[1] * e2[0];
    int back = two_side && dot3(fn, d) > 0;
    light_ref(v, n, c, back, out);
    return 1;
}

static double ref_img[W * H][4];
static unsigned char ref_hit[W * H];

static void make_ref(void) {
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++)
            ref_hit[y * W + x] = (unsigned char)ref_pixel(x, y, ref_img[y * W + x]);
}

typedef struct {
    int n, half, one;
    double max;
} Err;

static Err compare(void) {
    Err e = {0, 0, 0, 0};
    for (int y = 1; y < H - 1; y++)
        for (int x = 1; x < W - 1; x++) {
            int i = y * W + x;
            if (!ref_hit[i] || !ref_hit[i - 1] || !ref_hit[i + 1] || !ref_hit[i - W] || !ref_hit[i + W])
                continue;
            double m = 0;
            for (int c = 0; c < 3; c++) {
                double d = fabs(buf[4 * i + c] - 255 * ref_img[i][c]);
                if (d > m)
                    m = d;
            }
            e.n++;
            e.half += m <= 0.5 + 1e-9;
            e.one += m <= 1.0 + 1e-9;
            if (m > e.max)
                e.max = m;
        }
    return e;
}

static void print_err(const char *what, Err e) {
    printf("%s: %d pixels, %.2f%% within 0.5 LSB, %.2f%% within 1, max %.3f LSB\n", what, e.n,
           100.0 * e.half / (e.n ? e.n : 1), 100.0 * e.one / (e.n ? e.n : 1), e.max);
}

/* ---- GL side ---- */
static void gl_light(int i, const RLight *l) {
    GLenum e = GL_LIGHT0 + i;
    GLfloat v[4];
#define SETV(pname, src, n)                                                                                              \
    do {                                                                                                                 \
        for (int k = 0; k < n; k++)                                                                                      \
            v[k] = (GLfloat)(src)[k];                                                                                    \
        glLightfv(e, pname, v);                                                                                          \
    } while (0)
    SETV(GL_AMBIENT, l->amb, 4);
    SETV(GL_DIFFUSE, l->dif, 4);
    SETV(GL_SPECULAR, l->spe, 4);
    SETV(GL_POSITION, l->pos, 4);
    SETV(GL_SPOT_DIRECTION, l->spot_dir, 3);
#undef SETV
    glLightf(e, GL_SPOT_EXPONENT, (GLfloat)l->spot_exp);
    glLightf(e, GL_SPOT_CUTOFF, (GLfloat)l->spot_cut);
    glLightf(e, GL_CONSTANT_ATTENUATION, (GLfloat)l->att[0]);
    glLightf(e, GL_LINEAR_ATTENUATION, (GLfloat)l->att[1]);
    glLightf(e, GL_QUADRATIC_ATTENUATION, (GLfloat)l->att[2]);
    if (l->on)
        glEnable(e);
    else
        glDisable(e);
}

static void gl_material(GLenum face, const RMat *m) {
    GLfloat v[4];
#define SETM(pname, src)                                                                                                 \
    do {                                                                                                                 \
        for (int k = 0; k < 4; k++)                                                                                      \
            v[k] = (GLfloat)(src)[k];                                                                                    \
        glMaterialfv(face, pname, v);                                                                                    \
    } while (0)
    SETM(GL_AMBIENT, m->amb);
    SETM(GL_DIFFUSE, m->dif);
    SETM(GL_SPECULAR, m->spe);
    SETM(GL_EMISSION, m->emi);
#undef SETM
    glMaterialf(face, GL_SHININESS, (GLfloat)m->shin);
}

/* Set up the GL state from the reference's and draw the scene's triangles with `model`
 * (GL_SMOOTH or GL_PHONG_WIN) and GL_PHONG_HINT_WIN `hint`. */
static void draw(GLenum model, GLenum hint) {
    glViewport(0, 0, W, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-FX, FX, -FX, FX, FN, FF);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    for (int i = 0; i < 8; i++)
        gl_light(i, &L[i]);
    gl_material(GL_FRONT, &M[0]);
    gl_material(GL_BACK, &M[1]);
    GLfloat a[4] = {(GLfloat)model_amb[0], (GLfloat)model_amb[1], (GLfloat)model_amb[2], (GLfloat)model_amb[3]};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, a);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, local_viewer);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, two_side);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, separate ? GL_SEPARATE_SPECULAR_COLOR : GL_SINGLE_COLOR);
    if (cm_diffuse) {
        glColorMaterial(GL_FRONT_AND_BACK, GL_DIFFUSE);
        glEnable(GL_COLOR_MATERIAL);
    } else {
        glDisable(GL_COLOR_MATERIAL);
    }
    if (textured) {
        GLubyte t[4] = {(GLubyte)(texel[0] * 255), (GLubyte)(texel[1] * 255), (GLubyte)(texel[2] * 255), 255};
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, t);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
        glEnable(GL_TEXTURE_2D);
    } else {
        glDisable(GL_TEXTURE_2D);
    }
    if (fogged) {
        GLfloat fc[4] = {(GLfloat)fog_color[0], (GLfloat)fog_color[1], (GLfloat)fog_color[2], 1};
        glFogi(GL_FOG_MODE, GL_LINEAR);
        glFogf(GL_FOG_START, (GLfloat)FOG_START);
        glFogf(GL_FOG_END, (GLfloat)FOG_END);
        glFogfv(GL_FOG_COLOR, fc);
        glHint(GL_FOG_HINT, GL_NICEST);
        glEnable(GL_FOG);
    } else {
        glDisable(GL_FOG);
    }
    glShadeModel(model);
    glHint(GL_PHONG_HINT_WIN, hint);
    send_tris();
    glFinish();
}

static void default_scene(void) {
    memset(L, 0, sizeof L);
    for (int i = 0; i < 8; i++) {
        L[i].spot_cut = 180;
        L[i].att[0] = 1;
        L[i].spot_dir[2] = -1;
        L[i].pos[2] = 1;
    }
    /* Directional, white. */
    RLight d = {{0.05, 0.05, 0.05, 1}, {0.7, 0.7, 0.7, 1}, {0.9, 0.9, 0.9, 1}, {-1, 1.5, 2, 0}, {0, 0, -1}, 0, 180,
                {1, 0, 0}, 1};
    /* Point light right of and in front of the sphere, attenuated, warm. */
    RLight p = {{0, 0, 0, 1}, {0.6, 0.45, 0.2, 1}, {0.8, 0.7, 0.5, 1}, {2.5, -1, -3.5, 1}, {0, 0, -1}, 0, 180,
                {0.6, 0.15, 0.05}, 1};
    L[0] = d;
    L[1] = p;
    RMat m = {{0.25, 0.2, 0.2, 1}, {0.5, 0.55, 0.7, 1}, {0.8, 0.8, 0.8, 1}, {0.03, 0.02, 0.0, 1}, 40};
    RMat b = {{0.2, 0.2, 0.2, 1}, {0.8, 0.2, 0.1, 1}, {0.3, 0.9, 0.3, 1}, {0, 0, 0.05, 1}, 12};
    M[0] = m;
    M[1] = b;
    model_amb[0] = 0.12;
    model_amb[1] = 0.1;
    model_amb[2] = 0.14;
    model_amb[3] = 1;
    local_viewer = separate = two_side = cm_diffuse = textured = fogged = 0;
}

static unsigned char smooth_img[W * H * 4];

/* Phong NICEST / FASTEST and Gouraud of the current scene against the reference; asserts
 * Phong's max errors. */
static void run_scene(const char *name, double tol_nicest, double tol_fastest, double gouraud_at_least) {
    make_ref();
    draw(GL_PHONG_WIN, GL_NICEST);
    Err n = compare();
    print_err(N("%s Phong NICEST", name), n);
    draw(GL_PHONG_WIN, GL_FASTEST);
    Err f = compare();
    print_err(N("%s Phong FASTEST", name), f);
    draw(GL_SMOOTH, GL_NICEST);
    Err g = compare();
    print_err(N("%s Gouraud", name), g);
    check(n.n > 1000, N("%s compared pixels", name), "expected > 1000, got %d", n.n);
    check(n.max <= tol_nicest, N("%s Phong NICEST max error", name), "expected <= %g LSB, got %g", tol_nicest, n.max);
    check(f.max <= tol_fastest, N("%s Phong FASTEST max error", name), "expected <= %g LSB, got %g", tol_fastest,
          f.max);
    check(g.max >= gouraud_at_least, N("%s Gouraud is visibly off", name), "expected >= %g LSB, got %g",
          gouraud_at_least, g.max);
}

static GLint geti(GLenum e) {
    GLint v = -1;
    glGetIntegerv(e, &v);
    return v;
}

int main(void) {
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H)) {
        printf("FAIL context\n");
        return 1;
    }

    /* ---- state ---- */
    {
        const char *ext = (const char *)glGetString(GL_EXTENSIONS);
        check(ext && strstr(ext, "GL_WIN_phong_shading ") != NULL, "GL_EXTENSIONS lists GL_WIN_phong_shading",
              "expected the name");
    }
    check_int("GL_PHONG_WIN value", 0x80EA, GL_PHONG_WIN);
    check_int("GL_PHONG_HINT_WIN value", 0x80EB, GL_PHONG_HINT_WIN);
    check_int("initial GL_PHONG_HINT_WIN", GL_DONT_CARE, geti(GL_PHONG_HINT_WIN));
    glShadeModel(GL_PHONG_WIN);
    check_error("glShadeModel(GL_PHONG_WIN)", GL_NO_ERROR);
    check_int("GL_SHADE_MODEL is GL_PHONG_WIN", GL_PHONG_WIN, geti(GL_SHADE_MODEL));
    glShadeModel(GL_PHONG_HINT_WIN);
    check_error("glShadeModel(GL_PHONG_HINT_WIN) is an error", GL_INVALID_ENUM);
    check_int("GL_SHADE_MODEL unchanged", GL_PHONG_WIN, geti(GL_SHADE_MODEL));
    glPushAttrib(GL_LIGHTING_BIT);
    glShadeModel(GL_FLAT);
    glPopAttrib();
    check_int("GL_LIGHTING_BIT restores GL_PHONG_WIN", GL_PHONG_WIN, geti(GL_SHADE_MODEL));
    glShadeModel(GL_SMOOTH);
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glShadeModel(GL_PHONG_WIN);
    glHint(GL_PHONG_HINT_WIN, GL_FASTEST);
    glEndList();
    check_int("compiled glShadeModel not executed", GL_SMOOTH, geti(GL_SHADE_MODEL));
    glCallList(list);
    check_int("display list sets GL_PHONG_WIN", GL_PHONG_WIN, geti(GL_SHADE_MODEL));
    check_int("display list sets GL_PHONG_HINT_WIN", GL_FASTEST, geti(GL_PHONG_HINT_WIN));
    glPushAttrib(GL_HINT_BIT);
    glHint(GL_PHONG_HINT_WIN, GL_NICEST);
    check_int("glHint(GL_PHONG_HINT_WIN, GL_NICEST)", GL_NICEST, geti(GL_PHONG_HINT_WIN));
    glPopAttrib();
    check_int("GL_HINT_BIT restores GL_PHONG_HINT_WIN", GL_FASTEST, geti(GL_PHONG_HINT_WIN));
    glHint(GL_PHONG_HINT_WIN, GL_PHONG_WIN);
    check_error("glHint(GL_PHONG_HINT_WIN, bad mode)", GL_INVALID_ENUM);
    glShadeModel(GL_SMOOTH);
    glHint(GL_PHONG_HINT_WIN, GL_DONT_CARE);
    check_error("state section errors", GL_NO_ERROR);

    /* ---- sphere, single color ---- */
    default_scene();
    build_sphere();
    run_scene("sphere", 0.55, 2.0, 20.0);

    /* ---- sphere, separate specular, local viewer, color material (per-vertex diffuse) ---- */
    separate = local_viewer = cm_diffuse = 1;
    run_scene("sphere separate/local/color-material", 0.55, 2.0, 20.0);

    /* Only the material changes between two draws (glMaterial is outside the usual
     * per-draw state): the second draw is lit with the new material. */
    default_scene();
    draw(GL_PHONG_WIN, GL_NICEST);
    M[0].dif[0] = 0.9;
    M[0].dif[1] = 0.3;
    M[0].shin = 8;
    {
        GLfloat d[4] = {0.9f, 0.3f, (GLfloat)M[0].dif[2], 1.0f};
        glMaterialfv(GL_FRONT, GL_DIFFUSE, d);
        glMaterialf(GL_FRONT, GL_SHININESS, 8.0f);
    }
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    send_tris();
    glFinish();
    make_ref();
    {
        Err e = compare();
        print_err("sphere after a glMaterial-only change, Phong NICEST", e);
        check(e.max <= 1.0, "glMaterial between draws reaches Phong shading", "expected <= 1 LSB, got %g", e.max);
    }

    /* glMaterial between glBegin and glEnd: vertices with materials of their own are lit
     * per vertex, so the draw is GL_SMOOTH's, byte for byte. */
    for (int pass = 0; pass < 2; pass++) {
        default_scene();
        draw(pass ? GL_PHONG_WIN : GL_SMOOTH, GL_NICEST);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        GLfloat red[4] = {0.9f, 0.1f, 0.1f, 1}, blue[4] = {0.1f, 0.2f, 0.9f, 1};
        glBegin(GL_TRIANGLES);
        for (int t = 0; t < ntri; t++)
            for (int k = 0; k < 3; k++) {
                const Vtx *v = &tri[t][k];
                glMaterialfv(GL_FRONT, GL_DIFFUSE, (t + k) % 2 ? red : blue);
                glNormal3d(v->n[0], v->n[1], v->n[2]);
                glVertex3d(v->p[0], v->p[1], v->p[2]);
            }
        glEnd();
        glFinish();
        if (!pass)
            memcpy(smooth_img, buf, sizeof buf);
    }
    check(memcmp(smooth_img, buf, sizeof buf) == 0, "glMaterial inside glBegin/glEnd lights per vertex",
          "expected the GL_SMOOTH image");

    /* Points: a point's varyings are its vertex's, so Phong shading evaluates the vertex's
     * own equation (after renormalising an already unit normal): within 1 of GL_SMOOTH. */
    {
        static unsigned char pts[W * H * 4];
        int maxd = 0;
        for (int pass = 0; pass < 2; pass++) {
            default_scene();
            draw(pass ? GL_PHONG_WIN : GL_SMOOTH, GL_NICEST);
            glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
            glPointSize(3);
            glBegin(GL_POINTS);
            for (int t = 0; t < ntri; t++) {
                const Vtx *v = &tri[t][0];
                glNormal3d(v->n[0], v->n[1], v->n[2]);
                glVertex3d(v->p[0], v->p[1], v->p[2]);
            }
            glEnd();
            glPointSize(1);
            glFinish();
            if (!pass)
                memcpy(pts, buf, sizeof buf);
        }
        for (size_t i = 0; i < sizeof buf; i++) {
            int d = abs((int)pts[i] - (int)buf[i]);
            if (d > maxd)
                maxd = d;
        }
        int lit = 0;
        for (int i = 0; i < W * H; i++)
            lit += pts[4 * i] || pts[4 * i + 1] || pts[4 * i + 2];
        printf("points, Phong against GL_SMOOTH: %d lit pixels, max diff %d\n", lit, maxd);
        check(lit > 200, "points drawn", "expected > 200 lit pixels, got %d", lit);
        check(maxd <= 1, "points under GL_PHONG_WIN are lit as their vertices", "expected max diff <= 1, got %d",
              maxd);
    }

    /* Color material with every vertex color equal to the material's diffuse color: the
     * per-fragment path (color material) and the block-row lanes path (without) must give
     * the same image. */
    default_scene();
    for (int t = 0; t < ntri; t++)
        for (int k = 0; k < 3; k++)
            for (int c = 0; c < 4; c++)
                tri[t][k].c[c] = (float)M[0].dif[c];
    draw(GL_PHONG_WIN, GL_NICEST);
    memcpy(smooth_img, buf, sizeof buf);
    cm_diffuse = 1;
    draw(GL_PHONG_WIN, GL_NICEST);
    check(memcmp(smooth_img, buf, sizeof buf) == 0, "color material path equals the lanes path",
          "expected equal images");
    build_sphere();

    /* GL_SMOOTH unchanged: with lighting off GL_PHONG_WIN shades as GL_SMOOTH, byte for byte;
     * and GL_SMOOTH after Phong draws is the GL_SMOOTH image from before them. */
    default_scene();
    draw(GL_SMOOTH, GL_NICEST);
    memcpy(smooth_img, buf, sizeof buf);
    draw(GL_PHONG_WIN, GL_NICEST);
    draw(GL_SMOOTH, GL_NICEST);
    check(memcmp(smooth_img, buf, sizeof buf) == 0, "GL_SMOOTH after Phong draws unchanged", "expected equal images");
    {
        unsigned long long h = 1469598103934665603ULL;
        for (size_t i = 0; i < sizeof buf; i++)
            h = (h ^ buf[i]) * 1099511628211ULL;
        printf("GL_SMOOTH sphere image FNV-1a: %016llx\n", h);
    }
    glDisable(GL_LIGHTING);
    glShadeModel(GL_SMOOTH);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    send_tris();
    glFinish();
    memcpy(smooth_img, buf, sizeof buf);
    glShadeModel(GL_PHONG_WIN);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    send_tris();
    glFinish();
    check(memcmp(smooth_img, buf, sizeof buf) == 0, "GL_PHONG_WIN with lighting off is GL_SMOOTH",
          "expected equal images");

    /* ---- floor under a spot light: the highlight lies inside triangle (v0, v1, v2) ---- */
    default_scene();
    L[0].on = 0;
    {
        /* Above (1.2, -1, -6.5), pointing down; the cone (20 degrees) meets the floor in a
         * disc of radius 2 tan 20 = 0.73 around it, right of the diagonal x = -4 - (z + 3)
         * * 8 / 8 ... (the diagonal from (-4, -3) to (4, -11) is x = -z - 7: at z = -6.5,
         * x = -0.5), away from every vertex. */
        RLight s = {{0, 0, 0, 1}, {1, 0.9, 0.8, 1}, {1, 1, 1, 1}, {1.2, 1, -6.5, 1}, {0, -1, 0}, 6, 20, {1, 0, 0},
                    1};
        L[1] = s;
    }
    M[0].shin = 20;
    build_floor();
    run_scene("floor spot", 0.55, 2.0, 100.0);

    /* ---- the same with separate specular, a texture and fog after the lighting ---- */
    separate = textured = fogged = 1;
    run_scene("floor spot textured fogged separate", 0.55, 2.0, 50.0);

    /* ---- two-sided lighting: the floor seen from below is back-facing ---- */
    default_scene();
    two_side = 1;
    {
        Vtx v[4] = {{{-4, 1, -3}, {0, 1, 0}, {1, 1, 1, 1}},
                    {{4, 1, -3}, {0, 1, 0}, {1, 1, 1, 1}},
                    {{4, 1, -11}, {0, 1, 0}, {1, 1, 1, 1}},
                    {{-4, 1, -11}, {0, 1, 0}, {1, 1, 1, 1}}};
        ntri = 0;
        add_tri(&v[0], &v[1], &v[2]);
        add_tri(&v[0], &v[2], &v[3]);
        RLight p = {{0, 0, 0, 1}, {0.9, 0.9, 0.9, 1}, {1, 1, 1, 1}, {0.5, -0.5, -5, 1}, {0, 0, -1}, 0, 180,
                    {1, 0, 0.05}, 1};
        L[1] = p;
    }
    run_scene("ceiling two-sided", 0.55, 2.0, 100.0);

    check_error("no errors", GL_NO_ERROR);
    OSMesaDestroyContext(ctx);
    return api_done();
}
