/* Section 10: flat shading provoking vertex (2.14.7 table), every primitive type. Each vertex
 * gets a distinct color; with GL_FLAT the i-th primitive (vertices numbered from 1) takes
 * the color of: point i; line strip i+1; line loop i+1 (closing segment: 1); lines 2i;
 * triangle strip and fan i+2; triangles 3i; quad strip 2i+2; quads 4i; polygon 1.
 * A sample pixel well inside each primitive is checked exactly, and every produced pixel
 * must carry the color of some provoking vertex. [MUST] all. */
#include "harness.h"

static void vcol(int k) { glColor3ub((GLubyte)(20 + 15 * k), (GLubyte)(250 - 11 * k), (GLubyte)(7 * k)); }

typedef struct {
    const char *name;
    GLenum mode;
    int nv;
    float v[16][2];
    int nprim;
    int prov[8];      /* 1-based provoking vertex per primitive */
    float sample[8][2]; /* a pixel inside each primitive */
} pcase;

int main(void) {
    hc_begin();
    glShadeModel(GL_FLAT);
    static pcase C[10] = {
        {"points", GL_POINTS, 3, {{5.5f, 5.5f}, {20.5f, 5.5f}, {40.5f, 9.5f}}, 3, {1, 2, 3},
         {{5, 5}, {20, 5}, {40, 9}}},
        {"lines", GL_LINES, 4, {{2, 10.5f}, {30, 10.5f}, {2, 20.5f}, {30, 20.5f}}, 2, {2, 4},
         {{15, 10}, {15, 20}}},
        {"line_strip", GL_LINE_STRIP, 4, {{2, 10.5f}, {20, 10.5f}, {40, 10.5f}, {60, 10.5f}}, 3,
         {2, 3, 4}, {{10, 10}, {30, 10}, {50, 10}}},
        {"line_loop", GL_LINE_LOOP, 4, {{5.5f, 5.5f}, {55.5f, 5.5f}, {55.5f, 55.5f}, {5.5f, 55.5f}},
         4, {2, 3, 4, 1}, {{30, 5}, {55, 30}, {30, 55}, {5, 30}}},
        {"triangles", GL_TRIANGLES, 6, {{2, 2}, {30, 2}, {2, 30}, {34, 34}, {62, 34}, {34, 62}}, 2,
         {3, 6}, {{8, 8}, {40, 40}}},
        {"triangle_strip", GL_TRIANGLE_STRIP, 6,
         {{2, 2}, {2, 40}, {20, 2}, {20, 40}, {38, 2}, {38, 40}}, 4, {3, 4, 5, 6},
         {{7, 14}, {15, 28}, {25, 14}, {33, 28}}},
        {"triangle_fan", GL_TRIANGLE_FAN, 5, {{32, 32}, {62, 32}, {62, 62}, {2, 62}, {2, 32}}, 3,
         {3, 4, 5}, {{52, 40}, {32, 52}, {12, 40}}},
        {"quads", GL_QUADS, 8,
         {{2, 2}, {20, 2}, {20, 20}, {2, 20}, {30, 30}, {50, 30}, {50, 50}, {30, 50}}, 2, {4, 8},
         {{10, 10}, {40, 40}}},
        {"quad_strip", GL_QUAD_STRIP, 6,
         {{2, 2}, {2, 30}, {20, 2}, {20, 30}, {40, 2}, {40, 30}}, 2, {4, 6}, {{10, 15}, {30, 15}}},
        {"polygon", GL_POLYGON, 5, {{10, 5}, {50, 5}, {60, 30}, {30, 60}, {4, 30}}, 1, {1},
         {{30, 30}}},
    };
    static unsigned char img[HC_N * 4];
    for (int c = 0; c < 10; c++) {
        hc_result r;
        hc_res_init(&r, "flat-%s", C[c].name);
        hc_clear(0, 0, 0, 0, 1);
        glBegin(C[c].mode);
        for (int k = 0; k < C[c].nv; k++) {
            vcol(k + 1);
            glVertex2f(C[c].v[k][0], C[c].v[k][1]);
        }
        glEnd();
        hc_read_rgba(img);
        int bad_sample = 0, bad_any = 0, n = 0;
        for (int p = 0; p < C[c].nprim; p++) {
            int k = C[c].prov[p];
            int i = (int)C[c].sample[p][1] * HC_W + (int)C[c].sample[p][0];
            unsigned char want[3] = {(unsigned char)(20 + 15 * k), (unsigned char)(250 - 11 * k),
                                     (unsigned char)(7 * k)};
            if (memcmp(img + 4 * i, want, 3)) bad_sample++;
        }
        for (int i = 0; i < HC_N; i++) {
            if (!img[4 * i + 3]) continue;
            n++;
            int ok = 0;
            for (int p = 0; p < C[c].nprim; p++) {
                int k = C[c].prov[p];
                ok |= img[4 * i] == 20 + 15 * k && img[4 * i + 1] == 250 - 11 * k &&
                      img[4 * i + 2] == 7 * k;
            }
            bad_any += !ok;
        }
        hc_extra(&r, "\"fragments\":%d,\"bad_samples\":%d,\"non_provoking_pixels\":%d", n,
                 bad_sample, bad_any);
        hc_must(&r, bad_sample == 0, "sample pixel has the wrong vertex color");
        hc_must(&r, bad_any == 0, "pixel with a non-provoking color");
        hc_no_error(&r);
        report(&r);
    }
    return hc_end();
}
