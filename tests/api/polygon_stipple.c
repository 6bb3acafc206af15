/* Polygon stipple (3.5.2): with GL_POLYGON_STIPPLE on, fragment (x, y) of a polygon is kept
 * exactly when bit (x mod 32) of pattern row (y mod 32) is set (the first byte of a row
 * holds bits 0..7, most significant bit first with the default GL_UNPACK_LSB_FIRST off).
 * Each scene is drawn without the stipple, then with it, and every pixel of the stippled
 * image must be the unstippled one where the pattern bit is set and the clear color where
 * it is not: the expected image comes from the pattern, computed here. Scenes: one big
 * quad (coverage per 8x8 block from the edges) and a mesh of triangles of a few pixels
 * (coverage computed at setup), both smooth-colored. */
#include "check.h"

#define W 80
#define H 72

static unsigned char buf[W * H * 4], plain[W * H * 4], stippled[W * H * 4];
static GLubyte pattern[128];

/* Pattern bit for window pixel (x, y), from the bytes as glPolygonStipple reads them. */
static int bit(int x, int y) {
    int row = y & 31, col = x & 31;
    return (pattern[row * 4 + col / 8] >> (7 - col % 8)) & 1;
}

static void big_quad(void) {
    glBegin(GL_QUADS);
    glColor3f(1, 0, 0), glVertex2f(3, 2);
    glColor3f(0, 1, 0), glVertex2f(77, 5);
    glColor3f(0, 0, 1), glVertex2f(74, 70);
    glColor3f(1, 1, 0), glVertex2f(6, 66);
    glEnd();
}

static void small_mesh(void) {
    glBegin(GL_TRIANGLES);
    for (int j = 0; j < 30; j++) {
        for (int i = 0; i < 34; i++) {
            float x = 1.3f + 2.3f * i, y = 0.7f + 2.4f * j;
            glColor3f(i / 34.0f, j / 30.0f, 0.5f);
            glVertex2f(x, y), glVertex2f(x + 2.3f, y), glVertex2f(x + 2.3f, y + 2.4f);
            glColor3f(0.5f, i / 34.0f, j / 30.0f);
            glVertex2f(x, y), glVertex2f(x + 2.3f, y + 2.4f), glVertex2f(x, y + 2.4f);
        }
    }
    glEnd();
}

static void draw(void (*scene)(void), int stipple, unsigned char *out) {
    glClearColor(0.1f, 0.2f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    if (stipple) glEnable(GL_POLYGON_STIPPLE);
    scene();
    glDisable(GL_POLYGON_STIPPLE);
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, out);
}

static void compare(const char *name, void (*scene)(void)) {
    draw(scene, 0, plain);
    draw(scene, 1, stippled);
    int wrong = 0, kept = 0, dropped = 0;
    unsigned char clear[4] = {26, 51, 76, 255};
    for (int y = 0; y < H; y++) {
        for (int x = 0; x < W; x++) {
            const unsigned char *p = plain + 4 * (y * W + x), *s = stippled + 4 * (y * W + x);
            int drawn = memcmp(p, clear, 4) != 0;
            const unsigned char *want = bit(x, y) ? p : clear;
            wrong += memcmp(s, want, 4) != 0;
            kept += drawn && bit(x, y);
            dropped += drawn && !bit(x, y);
        }
    }
    check(wrong == 0 && kept > 500 && dropped > 500, name,
          "every pixel as the pattern says (%d kept, %d dropped), got %d wrong", kept, dropped, wrong);
}

int main(void) {
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H)) {
        printf("FAIL context\n");
        return 1;
    }
    pixel_ortho(W, H);
    glDisable(GL_DITHER);
    glShadeModel(GL_SMOOTH);
    /* Rows of different densities and phases, so that x and y both matter. */
    for (int r = 0; r < 32; r++) {
        for (int b = 0; b < 4; b++) {
            unsigned v = (unsigned)(r * 37 + b * 91) * 2654435761u;
            pattern[r * 4 + b] = (GLubyte)((v >> 13) ^ (r % 3 == 0 ? 0xAA : 0x3C));
        }
    }
    glPolygonStipple(pattern);
    compare("stipple_big_quad", big_quad);
    compare("stipple_small_triangles", small_mesh);
    /* Stippling is off again: the plain image comes back. */
    draw(small_mesh, 0, stippled);
    check(memcmp(plain, stippled, sizeof plain) == 0, "stipple_disabled_draws_all", "identical images, got a difference");
    return api_done();
}
