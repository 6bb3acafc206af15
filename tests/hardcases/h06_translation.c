/* H06: integer translation invariance (3.1). Triangle T with smooth RGB and per-vertex depth,
 * drawn at the origin and translated by (1,0), (0,1), (7,-3), (13,11), both copies inside the
 * viewport. Vertex coordinates are multiples of 2^-10 so the translated f32 coordinates are
 * exact. Translation applied to the vertices and, separately, with glTranslatef.
 * [MUST] images identical after the shift, bit for bit in color and D24. */
#include "harness.h"

static const float T[3][2] = {{3.30078125f, 4.7001953125f},
                              {40.900390625f, 12.2001953125f},
                              {17.099609375f, 49.599609375f}};

static void draw(float dx, float dy, int use_matrix) {
    glLoadIdentity();
    if (use_matrix) glTranslatef(dx, dy, 0);
    float ox = use_matrix ? 0 : dx, oy = use_matrix ? 0 : dy;
    glBegin(GL_TRIANGLES);
    glColor4ub(255, 30, 0, 255);
    glVertex3f(T[0][0] + ox, T[0][1] + oy, 0.3f);
    glColor4ub(0, 200, 77, 255);
    glVertex3f(T[1][0] + ox, T[1][1] + oy, -0.55f);
    glColor4ub(13, 0, 255, 255);
    glVertex3f(T[2][0] + ox, T[2][1] + oy, 0.1f);
    glEnd();
    glLoadIdentity();
}

int main(void) {
    hc_begin();
    static const int sh[4][2] = {{1, 0}, {0, 1}, {7, -3}, {13, 11}};
    static unsigned char a[HC_N * 4], b[HC_N * 4];
    static unsigned int da[HC_N], db[HC_N];
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    for (int m = 0; m < 2; m++)
        for (int s = 0; s < 4; s++) {
            hc_result r;
            hc_res_init(&r, "H06-%s-%d,%d", m ? "gltranslate" : "vertices", sh[s][0], sh[s][1]);
            hc_clear(0, 0, 0, 0, 1);
            draw(0, 0, m);
            hc_read_rgba(a);
            hc_read_d24(da);
            hc_clear(0, 0, 0, 0, 1);
            draw((float)sh[s][0], (float)sh[s][1], m);
            hc_read_rgba(b);
            hc_read_d24(db);
            long cdiff = 0, ddiff = 0, cov = 0, maxdd = 0;
            for (int y = 0; y < HC_H; y++)
                for (int x = 0; x < HC_W; x++) {
                    int x2 = x + sh[s][0], y2 = y + sh[s][1];
                    int i = y * HC_W + x;
                    int in2 = x2 >= 0 && x2 < HC_W && y2 >= 0 && y2 < HC_H;
                    if (!in2) {
                        if (a[4 * i + 3]) cdiff++; /* a fragment of T would leave the window */
                        continue;
                    }
                    int j = y2 * HC_W + x2;
                    if (memcmp(a + 4 * i, b + 4 * j, 4)) cdiff++;
                    if (a[4 * i + 3] && da[i] != db[j]) {
                        ddiff++;
                        long dd = (long)da[i] - (long)db[j];
                        if (labs(dd) > maxdd) maxdd = labs(dd);
                    }
                    cov += a[4 * i + 3] != 0;
                }
            /* pixels of the translated image with no counterpart */
            for (int y = 0; y < HC_H; y++)
                for (int x = 0; x < HC_W; x++) {
                    int x0 = x - sh[s][0], y0 = y - sh[s][1];
                    if ((x0 < 0 || x0 >= HC_W || y0 < 0 || y0 >= HC_H) && b[4 * (y * HC_W + x) + 3])
                        cdiff++;
                }
            hc_extra(&r, "\"fragments\":%ld,\"color_diff\":%ld,\"depth_diff\":%ld", cov, cdiff,
                     ddiff);
            r.max_err_lsb = (double)maxdd;
            hc_must(&r, cov > 500, "triangle not drawn");
            hc_must(&r, cdiff == 0, "color differs after shift");
            hc_must(&r, ddiff == 0, "depth differs after shift");
            hc_no_error(&r);
            report(&r);
        }
    return hc_end();
}
