/* H28: singular modelview (2.11.3, 2.12, 2.1.1). Part (b) of the catalog (glClipPlane under a
 * singular matrix) is left out: user clip planes are not implemented yet.
 * (a) glScalef(1,1,0), a lit triangle in the xy plane with normals (0,0,1): x and y are not
 *     affected by the z collapse. Coverage is read from alpha (= material diffuse alpha 1,
 *     whatever the lit RGB), so an undefined lit color cannot hide fragments.
 *     [MUST] coverage matches the f64 oracle exactly (no definite mismatch).
 *     [UNSPEC] the lit color: no crash, and two runs give identical images.
 * (c) glLoadMatrixf(all zeros): every vertex is (0,0,0,0) in clip space.
 *     [MUST] the triangle produces no fragments. [UNSPEC] the point: recorded, deterministic.
 * (restore) identity modelview, reference lit triangle: [MUST] identical to the same draw in
 *     a freshly created context. */
#include "lighting.h"

static const float TRI[6] = {5.25f, 4.5f, 58.75f, 12.125f, 20.5f, 59.0f};

static void lit_setup(void) {
    hc_reset_state();
    lit_defaults();
    lit_mat(GL_FRONT_AND_BACK, GL_DIFFUSE, 0.8f, 0.6f, 0.4f, 1);
    lit_mat(GL_FRONT_AND_BACK, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 10);
    lit_light(GL_LIGHT0, GL_POSITION, 0.3f, 0.4f, 1, 0);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    hc_clear(0, 0, 0, 0, 1);
}

static void tri(void) {
    glBegin(GL_TRIANGLES);
    glNormal3f(0, 0, 1);
    glVertex3f(TRI[0], TRI[1], 0);
    glNormal3f(0, 0, 1);
    glVertex3f(TRI[2], TRI[3], 0);
    glNormal3f(0, 0, 1);
    glVertex3f(TRI[4], TRI[5], 0);
    glEnd();
}

static void draw_a(unsigned char *img) {
    lit_setup();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glScalef(1, 1, 0);
    tri();
    hc_read_rgba(img);
    glLoadIdentity();
}

static void draw_c(unsigned char *img_tri, unsigned char *img_pt) {
    static const GLfloat zero[16] = {0};
    lit_setup();
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixf(zero);
    tri();
    hc_read_rgba(img_tri);
    hc_clear(0, 0, 0, 0, 1);
    glBegin(GL_POINTS);
    glNormal3f(0, 0, 1);
    glVertex3f(10.5f, 10.5f, 0);
    glEnd();
    hc_read_rgba(img_pt);
    glLoadIdentity();
}

static void draw_ref(unsigned char *img) {
    lit_setup();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    tri();
    hc_read_rgba(img);
}

int main(void) {
    static unsigned char a1[HC_N * 4], a2[HC_N * 4], c1[HC_N * 4], c2[HC_N * 4], p1[HC_N * 4],
        p2[HC_N * 4], ref[HC_N * 4], fresh[HC_N * 4];
    static unsigned char cov[HC_N];
    static signed char cls[HC_N];
    static double dist[HC_N];
    hc_begin();
    hc_result r;

    hc_res_init(&r, "H28-a-scale-z0");
    draw_a(a1);
    hc_no_error(&r);
    draw_a(a2);
    hc_no_error(&r);
    for (int i = 0; i < HC_N; i++) cov[i] = a1[4 * i + 3] != 0;
    hc_tri t;
    hc_tri_win(&t, TRI[0], TRI[1], TRI[2], TRI[3], TRI[4], TRI[5]);
    hc_tri_map(&t, hc_tau_tri(&t), cls, dist);
    hc_cmp_coverage(&r, cov, cls, dist);
    hc_must(&r, r.mismatch_definite == 0, "coverage under glScalef(1,1,0)");
    {
        int same = memcmp(a1, a2, sizeof a1) == 0;
        int px = (int)(20 + 20 * HC_W) * 4;
        hc_extra(&r, "\"deterministic\":%s,\"color_at_20_20\":[%d,%d,%d,%d]",
                 same ? "true" : "false", a1[px], a1[px + 1], a1[px + 2], a1[px + 3]);
        hc_must(&r, same, "two runs differ");
    }
    report(&r);

    hc_res_init(&r, "H28-c-zero-matrix");
    draw_c(c1, p1);
    hc_no_error(&r);
    draw_c(c2, p2);
    hc_no_error(&r);
    {
        int ntri = hc_count_nonzero(c1), npt = hc_count_nonzero(p1);
        int same = memcmp(c1, c2, sizeof c1) == 0 && memcmp(p1, p2, sizeof p1) == 0;
        hc_extra(&r, "\"triangle_fragments\":%d,\"point_fragments\":%d,\"deterministic\":%s", ntri,
                 npt, same ? "true" : "false");
        hc_must(&r, ntri == 0, "zero-area triangle produced fragments");
        hc_must(&r, same, "two runs differ");
    }
    report(&r);

    hc_res_init(&r, "H28-restore");
    draw_ref(ref);
    hc_no_error(&r);
    {
        static unsigned char fb2[HC_N * 4];
        OSMesaContext c2x = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
        if (!c2x || !OSMesaMakeCurrent(c2x, fb2, GL_UNSIGNED_BYTE, HC_W, HC_H)) {
            hc_must(&r, 0, "second context");
        } else {
            draw_ref(fresh);
            hc_no_error(&r);
            OSMesaMakeCurrent(hc_ctx, hc_fb, GL_UNSIGNED_BYTE, HC_W, HC_H);
            OSMesaDestroyContext(c2x);
            long diff = 0;
            for (int i = 0; i < HC_N * 4; i++) diff += ref[i] != fresh[i];
            hc_extra(&r, "\"bytes_differing_from_fresh\":%ld,\"covered\":%d", diff,
                     hc_count_nonzero(ref));
            hc_must(&r, diff == 0, "output after restore differs from a fresh context");
            hc_must(&r, hc_count_nonzero(ref) > 0, "reference drew nothing");
        }
    }
    report(&r);
    return hc_end();
}
