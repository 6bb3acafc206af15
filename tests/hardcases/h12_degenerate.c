/* H12: degenerate / zero-area triangles, FILL mode only (polygon mode is not available yet).
 * (a) collinear through centers (10.5,10.5),(20.5,20.5),(30.5,30.5); (b) repeated vertex
 * (10,10),(10,10),(40,30); (c) all three equal (20.5,20.5); (d) collinear off-center
 * (3.2,7.9),(13.2,17.9),(43.2,47.9). Each with culling off, GL_CULL_FACE + FRONT, + BACK,
 * and both vertex orders. [MUST] zero fragments everywhere (3.5.1: no center is strictly
 * inside). Facing of zero-area triangles is unobservable in FILL mode (nothing is drawn). */
#include "harness.h"

int main(void) {
    hc_begin();
    static const float T[4][3][2] = {
        {{10.5f, 10.5f}, {20.5f, 20.5f}, {30.5f, 30.5f}},
        {{10, 10}, {10, 10}, {40, 30}},
        {{20.5f, 20.5f}, {20.5f, 20.5f}, {20.5f, 20.5f}},
        {{3.2f, 7.9f}, {13.2f, 17.9f}, {43.2f, 47.9f}},
    };
    static const char *cull[3] = {"nocull", "cull-front", "cull-back"};
    static unsigned char img[HC_N * 4];
    for (int k = 0; k < 4; k++) {
        hc_result r;
        hc_res_init(&r, "H12-%c", 'a' + k);
        int total = 0;
        char per[128] = "";
        for (int c = 0; c < 3; c++)
            for (int rev = 0; rev < 2; rev++) {
                if (c == 0) glDisable(GL_CULL_FACE);
                else {
                    glEnable(GL_CULL_FACE);
                    glCullFace(c == 1 ? GL_FRONT : GL_BACK);
                }
                hc_clear(0, 0, 0, 0, 1);
                glColor4ub(255, 255, 255, 255);
                glBegin(GL_TRIANGLES);
                for (int i = 0; i < 3; i++) {
                    int j = rev ? 2 - i : i;
                    glVertex2f(T[k][j][0], T[k][j][1]);
                }
                glEnd();
                hc_read_rgba(img);
                int n = hc_count_nonzero(img);
                total += n;
                if (n) {
                    size_t l = strlen(per);
                    snprintf(per + l, sizeof per - l, "%s%s%s", l ? "," : "", cull[c],
                             rev ? "-rev" : "");
                }
            }
        glDisable(GL_CULL_FACE);
        hc_extra(&r, "\"fragments\":%d,\"nonzero_in\":\"%s\"", total, per);
        hc_must(&r, total == 0, "zero-area triangle produced fragments");
        hc_no_error(&r);
        report(&r);
    }
    return hc_end();
}
