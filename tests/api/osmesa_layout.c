/* OSMesa buffer layout and context management: OSMESA_Y_UP, OSMESA_ROW_LENGTH (with padding
 * left untouched), OSMesaGetIntegerv, OSMesaGetColorBuffer, OSMesaGetDepthBuffer (24- and
 * 16-bit), several contexts with their own state and buffers, releasing, destroying the
 * current context, gl calls without a context, and resizing. */
#include "check.h"

#define W 8
#define H 6
#define PAD 7
#define SENTINEL 0xAB

/* Row y (GL window row, 0 = bottom) is drawn in color (row_red(y), 100, 200, 255). */
static int row_red(int y) { return 10 + 30 * y; }

static void draw_rows(int w, int h) {
    glDisable(GL_DITHER);
    glShadeModel(GL_FLAT);
    pixel_ortho(w, h);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    for (int y = 0; y < h; y++) {
        glColor4ub(row_red(y), 100, 200, 255);
        quad(0, y, w, y + 1, 0);
    }
}

/* Check that buffer row `r` (of `stride` pixels) holds GL row `y` of draw_rows. */
static int row_ok(const unsigned char *buf, int stride, int r, int y, int w) {
    for (int x = 0; x < w; x++) {
        const unsigned char *p = buf + ((size_t)r * stride + x) * 4;
        if (p[0] != row_red(y) || p[1] != 100 || p[2] != 200 || p[3] != 255)
            return 0;
    }
    return 1;
}

static void check_rows(const char *what, const unsigned char *buf, int stride, int y_up) {
    for (int r = 0; r < H; r++) {
        int y = y_up ? r : H - 1 - r;
        const unsigned char *p = buf + (size_t)r * stride * 4;
        check(row_ok(buf, stride, r, y, W), N("%s_buffer_row_%d_is_gl_row_%d", what, r, y),
              "expected red %d in every pixel, got pixel 0 = (%d,%d,%d,%d)", row_red(y), p[0], p[1], p[2], p[3]);
    }
}

static GLint osm_int(GLint pname) {
    GLint v = -12345;
    OSMesaGetIntegerv(pname, &v);
    return v;
}

static void test_y_up_and_row_length(void) {
    static unsigned char buf[W * H * 4];
    static unsigned char padded[(W + PAD) * H * 4 + 64];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!check(ctx && OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H), "layout_setup", "a current context"))
        return;
    check_ptr("current_context", ctx, OSMesaGetCurrentContext());
    check_int("osmesa_width", W, osm_int(OSMESA_WIDTH));
    check_int("osmesa_height", H, osm_int(OSMESA_HEIGHT));
    check_int("osmesa_format", OSMESA_RGBA, osm_int(OSMESA_FORMAT));
    check_int("osmesa_type", GL_UNSIGNED_BYTE, osm_int(OSMESA_TYPE));
    check_int("osmesa_row_length_initial_0", 0, osm_int(OSMESA_ROW_LENGTH));
    check_int("osmesa_y_up_initial_1", 1, osm_int(OSMESA_Y_UP));
    GLint mw = osm_int(OSMESA_MAX_WIDTH), mh = osm_int(OSMESA_MAX_HEIGHT);
    check(mw >= 1024, "osmesa_max_width", "expected >= 1024, got %d", mw);
    check(mh >= 1024, "osmesa_max_height", "expected >= 1024, got %d", mh);
    GLint vd[2] = {0, 0};
    glGetIntegerv(GL_MAX_VIEWPORT_DIMS, vd);
    check(vd[0] >= W && vd[1] >= H, "max_viewport_dims_cover_window", "expected >= %dx%d, got %dx%d", W, H, vd[0],
          vd[1]);

    /* Default (Y_UP = 1): buffer row 0 is the bottom row. */
    draw_rows(W, H);
    glFinish();
    check_rows("y_up_1", buf, W, 1);

    /* Y_UP = 0: buffer row 0 is the top row. */
    OSMesaPixelStore(OSMESA_Y_UP, 0);
    check_int("osmesa_y_up_set_0", 0, osm_int(OSMESA_Y_UP));
    memset(buf, 0, sizeof buf);
    draw_rows(W, H);
    glFinish();
    check_rows("y_up_0", buf, W, 0);
    OSMesaPixelStore(OSMESA_Y_UP, 1);
    check_int("osmesa_y_up_set_1", 1, osm_int(OSMESA_Y_UP));

    /* ROW_LENGTH = W + PAD: rows are W + PAD pixels apart, the padding is never written. */
    memset(padded, SENTINEL, sizeof padded);
    check_int("make_current_padded_buffer", GL_TRUE, OSMesaMakeCurrent(ctx, padded, GL_UNSIGNED_BYTE, W, H));
    OSMesaPixelStore(OSMESA_ROW_LENGTH, W + PAD);
    check_int("osmesa_row_length_set", W + PAD, osm_int(OSMESA_ROW_LENGTH));
    for (int y_up = 1; y_up >= 0; y_up--) {
        OSMesaPixelStore(OSMESA_Y_UP, y_up);
        draw_rows(W, H);
        glFinish();
        check_rows(N("row_length_y_up_%d", y_up), padded, W + PAD, y_up);
        int pad_ok = 1;
        for (int r = 0; r < H; r++)
            for (int i = W * 4; i < (W + PAD) * 4; i++)
                pad_ok &= padded[(size_t)r * (W + PAD) * 4 + i] == SENTINEL;
        for (size_t i = (size_t)(W + PAD) * H * 4; i < sizeof padded; i++)
            pad_ok &= padded[i] == SENTINEL;
        check_true(N("row_length_y_up_%d_padding_untouched", y_up), pad_ok, "sentinel bytes kept in row padding");
    }
    OSMesaPixelStore(OSMESA_Y_UP, 1);
    OSMesaPixelStore(OSMESA_ROW_LENGTH, 0);

    /* OSMesaGetColorBuffer: the caller's buffer, size, format, holding the finished frame. */
    memset(buf, 0, sizeof buf);
    check_int("make_current_back_to_plain_buffer", GL_TRUE, OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H));
    draw_rows(W, H);
    glFinish();
    GLint cw = -1, ch = -1, cf = -1;
    void *cb = NULL;
    check_int("get_color_buffer_ok", GL_TRUE, OSMesaGetColorBuffer(ctx, &cw, &ch, &cf, &cb));
    check_int("get_color_buffer_width", W, cw);
    check_int("get_color_buffer_height", H, ch);
    check_int("get_color_buffer_format", OSMESA_RGBA, cf);
    check_ptr("get_color_buffer_pointer", buf, cb);
    if (cb)
        check_rows("get_color_buffer_contents", cb, W, 1);
    /* Documented by softgl: OSMesaGetColorBuffer completes pending rendering first. */
    glClearColor(1, 1, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    cb = NULL;
    OSMesaGetColorBuffer(ctx, &cw, &ch, &cf, &cb);
    if (cb) {
        const unsigned char *p = cb;
        check(p[0] == 255 && p[1] == 255 && p[2] == 255 && p[3] == 255, "get_color_buffer_completes_rendering",
              "expected a white pixel 0 without glFinish, got (%d,%d,%d,%d)", p[0], p[1], p[2], p[3]);
    }
    check_error("layout_no_error", GL_NO_ERROR);
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(ctx);
}

static void test_depth_buffer(int bits) {
    static unsigned char buf[W * H * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, bits, 0, 0, NULL);
    if (!check(ctx && OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H), N("depth%d_setup", bits),
               "a current context"))
        return;
    GLint db = -1;
    glGetIntegerv(GL_DEPTH_BITS, &db);
    check_int(N("depth%d_gl_depth_bits", bits), bits, db);
    double max = bits == 16 ? 65535.0 : 16777215.0;
    pixel_ortho(W, H);
    glClearDepth(0.5);
    glClear(GL_DEPTH_BUFFER_BIT);
    glFinish();
    GLint w = -1, h = -1, bpv = -1;
    void *p = NULL;
    check_int(N("depth%d_get_depth_buffer_ok", bits), GL_TRUE, OSMesaGetDepthBuffer(ctx, &w, &h, &bpv, &p));
    check_int(N("depth%d_width", bits), W, w);
    check_int(N("depth%d_height", bits), H, h);
    check_int(N("depth%d_bytes_per_value", bits), bits == 16 ? 2 : 4, bpv);
    if (!p || w != W || h != H || bpv != (bits == 16 ? 2 : 4))
        return;
    /* 0.5 -> round(0.5 * (2^bits - 1)) = 2^(bits-1) (0x800000 / 0x8000), within 1. */
    double mid = round(0.5 * max);
    for (int k = 0; k < 2; k++) {
        int x = k ? W - 1 : 0, y = k ? H - 1 : 0;
        unsigned v = bits == 16 ? ((uint16_t *)p)[y * W + x] : ((uint32_t *)p)[y * W + x] & 0xFFFFFF;
        check_near(N("depth%d_cleared_0.5_at_%d_%d", bits, x, y), mid, v, 1);
    }
    /* A quad over the left half at object z = 0.5: window depth (1 - 0.5) / 2 = 0.25. */
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    quad(0, 0, W / 2, H, 0.5f);
    glFinish();
    p = NULL;
    OSMesaGetDepthBuffer(ctx, &w, &h, &bpv, &p);
    if (!p)
        return;
    double quarter = 0.25 * max; /* 4194303.75 / 16383.75 */
    int bad_in = 0, bad_out = 0;
    unsigned first_in = 0, first_out = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            unsigned v = bits == 16 ? ((uint16_t *)p)[y * W + x] : ((uint32_t *)p)[y * W + x] & 0xFFFFFF;
            if (x < W / 2 && fabs(v - quarter) > 1.5 && bad_in++ == 0)
                first_in = v;
            if (x >= W / 2 && fabs(v - mid) > 1 && bad_out++ == 0)
                first_out = v;
        }
    check(bad_in == 0, N("depth%d_quad_0.25", bits), "expected %.2f +-1.5 left of x=%d, got %u (%d values differ)",
          quarter, W / 2, first_in, bad_in);
    check(bad_out == 0, N("depth%d_outside_quad_still_0.5", bits), "expected %.0f +-1, got %u (%d values differ)", mid,
          first_out, bad_out);
    /* The pointer stays the depth buffer: after a later clear and glFinish, without asking
     * again, it holds the cleared values everywhere (nothing drawn since). */
    glClearDepth(1.0);
    glClear(GL_DEPTH_BUFFER_BIT);
    glFinish();
    int stale = 0;
    for (int i = 0; i < W * H; i++) {
        unsigned v = bits == 16 ? ((uint16_t *)p)[i] : ((uint32_t *)p)[i] & 0xFFFFFF;
        stale += v != (unsigned)max;
    }
    check(stale == 0, N("depth%d_kept_pointer_sees_clear", bits), "expected %.0f everywhere, %d values differ", max,
          stale);
    check_error(N("depth%d_no_error", bits), GL_NO_ERROR);
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(ctx);
}

static int all_pixels(const unsigned char *buf, int n, int r, int g, int b, int a) {
    for (int i = 0; i < n; i++)
        if (buf[i * 4] != r || buf[i * 4 + 1] != g || buf[i * 4 + 2] != b || buf[i * 4 + 3] != a)
            return 0;
    return 1;
}

static void test_two_contexts(void) {
    static unsigned char ba[W * H * 4], bb[W * H * 4];
    OSMesaContext a = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    OSMesaContext b = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    if (!check(a && b && a != b, "two_contexts_created", "two distinct contexts"))
        return;
    check_int("make_current_a", GL_TRUE, OSMesaMakeCurrent(a, ba, GL_UNSIGNED_BYTE, W, H));
    glClearColor(1, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    check_int("make_current_b", GL_TRUE, OSMesaMakeCurrent(b, bb, GL_UNSIGNED_BYTE, W, H));
    check_ptr("current_is_b", b, OSMesaGetCurrentContext());
    float cc[4] = {-1, -1, -1, -1};
    glGetFloatv(GL_COLOR_CLEAR_VALUE, cc);
    check(cc[0] == 0 && cc[1] == 0 && cc[2] == 0 && cc[3] == 0, "b_has_its_own_clear_color",
          "expected (0,0,0,0), got (%g,%g,%g,%g)", cc[0], cc[1], cc[2], cc[3]);
    glClearColor(0, 1, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    check_int("make_current_a_again", GL_TRUE, OSMesaMakeCurrent(a, ba, GL_UNSIGNED_BYTE, W, H));
    check_ptr("current_is_a", a, OSMesaGetCurrentContext());
    glGetFloatv(GL_COLOR_CLEAR_VALUE, cc);
    check(cc[0] == 1 && cc[1] == 0 && cc[2] == 0 && cc[3] == 1, "a_kept_its_clear_color",
          "expected (1,0,0,1), got (%g,%g,%g,%g)", cc[0], cc[1], cc[2], cc[3]);
    GLint vp[4] = {0};
    glGetIntegerv(GL_VIEWPORT, vp);
    check(vp[0] == 0 && vp[1] == 0 && vp[2] == W && vp[3] == H, "a_kept_its_viewport",
          "expected (0,0,%d,%d), got (%d,%d,%d,%d)", W, H, vp[0], vp[1], vp[2], vp[3]);
    glClearColor(0, 0, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    check_true("buffer_a_blue", all_pixels(ba, W * H, 0, 0, 255, 255), "every pixel of A's buffer (0,0,255,255)");
    check_true("buffer_b_still_green", all_pixels(bb, W * H, 0, 255, 0, 255),
               "every pixel of B's buffer (0,255,0,255)");
    check_error("two_contexts_no_error", GL_NO_ERROR);

    /* MakeCurrent(NULL, ...) releases. */
    check_int("release_returns_true", GL_TRUE, OSMesaMakeCurrent(NULL, NULL, 0, 0, 0));
    check_ptr("released_no_current", NULL, OSMesaGetCurrentContext());
    OSMesaDestroyContext(a);
    OSMesaDestroyContext(b);
}

/* gl calls without a current context: nothing happens, nothing crashes. */
static void gl_calls_without_context(const char *what, unsigned char *watched, size_t n, int osmesa_calls) {
    unsigned char *copy = watched ? malloc(n) : NULL;
    if (copy)
        memcpy(copy, watched, n);
    glClearColor(0.5f, 0.5f, 0.5f, 0.5f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glViewport(0, 0, 4, 4);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 1, 0, 1, -1, 1);
    glPushMatrix();
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0);
    glVertex2f(0, 0);
    glVertex2f(1, 0);
    glVertex2f(0, 1);
    glEnd();
    glFlush();
    glFinish();
    GLint iv[4] = {-7, -7, -7, -7};
    glGetIntegerv(GL_VIEWPORT, iv);
    unsigned char px[4] = {1, 2, 3, 4};
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    if (osmesa_calls) {
        /* OSMesaPixelStore / OSMesaGetIntegerv without a context (Mesa crashes here). */
        GLint ov = -7;
        OSMesaPixelStore(OSMESA_Y_UP, 0);
        OSMesaGetIntegerv(OSMESA_WIDTH, &ov);
        check_int(N("%s_osmesa_get_integerv_untouched", what), -7, ov);
    }
    check_true(N("%s_get_integerv_untouched", what), iv[0] == -7 && iv[3] == -7, "glGetIntegerv writes nothing");
    check_true(N("%s_read_pixels_untouched", what), px[0] == 1 && px[3] == 4, "glReadPixels writes nothing");
    check_int(N("%s_get_error_is_0", what), 0, glGetError());
    check_ptr(N("%s_get_string_null", what), NULL, glGetString(GL_VERSION));
    if (copy) {
        check_true(N("%s_old_buffer_untouched", what), memcmp(copy, watched, n) == 0,
                   "no write to the last context's buffer");
        free(copy);
    }
    check_true(N("%s_no_crash", what), 1, "to get here");
}

static void test_destroy_current(void) {
    static unsigned char buf[W * H * 4];
    gl_calls_without_context("never_current", NULL, 0, 0);
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    check_int("destroy_setup", GL_TRUE, OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H));
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    gl_calls_without_context("after_release", buf, sizeof buf, 0);
    check_int("destroy_make_current_again", GL_TRUE, OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H));
    OSMesaDestroyContext(ctx);
    check_ptr("destroyed_current_leaves_no_current", NULL, OSMesaGetCurrentContext());
    gl_calls_without_context("after_destroy", NULL, 0, 0);
    gl_calls_without_context("osmesa_calls_without_context", NULL, 0, 1);
}

static void test_resize(void) {
    enum { W2 = 20, H2 = 12 };
    static unsigned char small[W * H * 4], big[W2 * H2 * 4 + 64];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    check_int("resize_first_make_current", GL_TRUE, OSMesaMakeCurrent(ctx, small, GL_UNSIGNED_BYTE, W, H));
    glClearColor(1, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    memset(big, SENTINEL, sizeof big);
    check_int("resize_make_current_bigger", GL_TRUE, OSMesaMakeCurrent(ctx, big, GL_UNSIGNED_BYTE, W2, H2));
    check_int("resize_osmesa_width", W2, osm_int(OSMESA_WIDTH));
    check_int("resize_osmesa_height", H2, osm_int(OSMESA_HEIGHT));
    /* The viewport is set from the window size only when a context is first made current. */
    GLint vp[4] = {0};
    glGetIntegerv(GL_VIEWPORT, vp);
    check(vp[2] == W && vp[3] == H, "resize_viewport_unchanged", "expected (0,0,%d,%d), got (%d,%d,%d,%d)", W, H,
          vp[0], vp[1], vp[2], vp[3]);
    glClearColor(0, 0, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    /* A pixel-sized quad at the new top-right corner. */
    glDisable(GL_DITHER);
    pixel_ortho(W2, H2);
    glColor4ub(0, 255, 0, 255);
    quad(W2 - 1, H2 - 1, W2, H2, 0);
    glFinish();
    const unsigned char *tr = big + ((size_t)(H2 - 1) * W2 + W2 - 1) * 4;
    check(tr[0] == 0 && tr[1] == 255 && tr[2] == 0 && tr[3] == 255, "resize_top_right_pixel_drawn",
          "expected (0,255,0,255), got (%d,%d,%d,%d)", tr[0], tr[1], tr[2], tr[3]);
    check_true("resize_cleared_whole_new_size", all_pixels(big, W2 * H2 - 1, 0, 0, 255, 255),
               "every other pixel of the bigger buffer (0,0,255,255)");
    int tail = 1;
    for (size_t i = W2 * H2 * 4; i < sizeof big; i++)
        tail &= big[i] == SENTINEL;
    check_true("resize_no_write_past_buffer", tail, "bytes after the image untouched");
    check_true("resize_old_buffer_kept", all_pixels(small, W * H, 255, 0, 0, 255), "the old buffer still red");
    check_error("resize_no_error", GL_NO_ERROR);
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(ctx);
}

int main(void) {
    test_y_up_and_row_length();
    test_depth_buffer(24);
    test_depth_buffer(16);
    test_two_contexts();
    test_resize();
    test_destroy_current(); /* last: exercises calls without a context */
    return api_done();
}
