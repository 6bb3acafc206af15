/* H21: color conversion exactness (glColor*ub/us/ui round trip). For k = 0..255 a 1-px point
 * at (k mod 64 + 0.5, floor(k/64) + 0.5) with color (k, 255-k, k^0x55, k), given as ub, as us
 * (k*257) and as ui (k*16843009). Lighting, blending, fog off; no clipping.
 * [MUST] (2.14.9) read-back bytes equal the specified bytes exactly, all 4 channels, all k,
 * for each of the three entry points, smooth and flat shading. */
#include "harness.h"

static void expect(int k, unsigned char e[4]) {
    e[0] = (unsigned char)k;
    e[1] = (unsigned char)(255 - k);
    e[2] = (unsigned char)(k ^ 0x55);
    e[3] = (unsigned char)k;
}

static void run(int kind, int flat) {
    static const char *names[] = {"ub", "us", "ui"};
    static unsigned char img[HC_N * 4];
    hc_result r;
    hc_res_init(&r, "H21-%s-%s", names[kind], flat ? "flat" : "smooth");
    hc_reset_state();
    glShadeModel(flat ? GL_FLAT : GL_SMOOTH);
    hc_clear(0, 0, 0, 0, 1);
    glBegin(GL_POINTS);
    for (int k = 0; k < 256; k++) {
        unsigned char e[4];
        expect(k, e);
        if (kind == 0)
            glColor4ub(e[0], e[1], e[2], e[3]);
        else if (kind == 1)
            glColor4us((GLushort)(e[0] * 257u), (GLushort)(e[1] * 257u), (GLushort)(e[2] * 257u),
                       (GLushort)(e[3] * 257u));
        else
            glColor4ui(e[0] * 16843009u, e[1] * 16843009u, e[2] * 16843009u, e[3] * 16843009u);
        glVertex2f((float)(k % 64) + 0.5f, (float)(k / 64) + 0.5f);
    }
    glEnd();
    hc_read_rgba(img);
    long bad = 0;
    int first = -1;
    for (int k = 0; k < 256; k++) {
        unsigned char e[4];
        expect(k, e);
        const unsigned char *p = img + 4 * k; /* row k/64, column k%64: index k */
        if (memcmp(p, e, 4) != 0) {
            bad++;
            if (first < 0) first = k;
        }
    }
    hc_extra(&r, "\"wrong_points\":%ld", bad);
    if (first >= 0) {
        const unsigned char *p = img + 4 * first;
        hc_extra(&r, "\"first_wrong_k\":%d,\"got\":[%d,%d,%d,%d]", first, p[0], p[1], p[2], p[3]);
    }
    hc_must(&r, bad == 0, "read-back bytes differ from the glColor bytes");
    hc_no_error(&r);
    report(&r);
}

int main(void) {
    hc_begin();
    for (int kind = 0; kind < 3; kind++)
        for (int flat = 0; flat < 2; flat++) run(kind, flat);
    return hc_end();
}
