/* Pixel operations in feedback and selection mode (5.2, 5.3): glBitmap, glDrawPixels and
 * glCopyPixels write GL_BITMAP_TOKEN / GL_DRAW_PIXEL_TOKEN / GL_COPY_PIXEL_TOKEN with the
 * raster position and draw nothing (glBitmap still moves the raster position); an invalid
 * raster position writes nothing; in selection a valid glRasterPos is a hit at its depth. */
#include "check.h"

#define W 32
#define H 32

int main(void) {
    static unsigned char buf[W * H * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H)) {
        printf("FAIL context\n");
        return 1;
    }
    pixel_ortho(W, H);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    static GLfloat fb[64];
    glFeedbackBuffer(64, GL_3D, fb);
    glRenderMode(GL_FEEDBACK);
    glRasterPos2i(10, 20); /* window (10, 20), depth (1 - 0) / 2 = 0.5 */
    static const GLubyte one[4] = {255, 255, 255, 255};
    glBitmap(0, 0, 0, 0, 5, 0, NULL);
    glPassThrough(7.0f);
    glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, one);
    glCopyPixels(0, 0, 1, 1, GL_COLOR);
    glRasterPos2i(100, 100); /* outside the view volume: invalid, nothing recorded */
    glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, one);
    GLint n = glRenderMode(GL_RENDER);
    const float expect[] = {GL_BITMAP_TOKEN, 10, 20, 0.5f, GL_PASS_THROUGH_TOKEN, 7, GL_DRAW_PIXEL_TOKEN, 15, 20, 0.5f,
                            GL_COPY_PIXEL_TOKEN, 15, 20, 0.5f};
    check_int("feedback_value_count", 14, n);
    int bad = -1;
    for (int i = 0; i < 14 && i < n; i++)
        if (fabsf(fb[i] - expect[i]) > 1e-5f && bad < 0) bad = i;
    check_true("feedback_tokens", bad < 0, "the token stream of the three pixel operations");
    if (bad >= 0) printf("  first difference at %d: %g vs %g\n", bad, fb[bad], expect[bad]);
    glFinish();
    int drawn = 0;
    for (int i = 0; i < W * H * 4; i++) drawn += buf[i] != 0;
    check_int("feedback_draws_nothing", 0, drawn);

    GLuint sel[16];
    glSelectBuffer(16, sel);
    glRenderMode(GL_SELECT);
    glInitNames();
    glPushName(3);
    glRasterPos3f(5, 5, 0.5f); /* valid, window depth (1 - 0.5) / 2 = 0.25 */
    glLoadName(4);
    glRasterPos2i(-50, 5); /* invalid: no hit */
    GLint hits = glRenderMode(GL_RENDER);
    check_int("raster_pos_hits", 1, hits);
    if (hits == 1) {
        check_int("hit_names", 1, sel[0]);
        check_int("hit_name", 3, sel[3]);
        /* 0.25 * (2^32 - 1), rounded: 1073741823.75 -> 1073741824 (within one unit). */
        check_true("hit_depth", llabs((long long)sel[1] - 1073741824LL) <= 1 && sel[1] == sel[2], "0.25 scaled to 2^32 - 1");
    }
    OSMesaDestroyContext(ctx);
    return api_done();
}
