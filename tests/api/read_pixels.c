/* glReadPixels: color formats x types against a known clear + quad, the pack state
 * (alignment with odd widths, row length, skip pixels / rows), rectangles partly or wholly
 * outside the window, and GL_DEPTH_COMPONENT as GL_UNSIGNED_INT / GL_FLOAT / GL_UNSIGNED_SHORT.
 * Every byte of the destination is checked: pixel data where GL writes, the sentinel
 * everywhere else (row padding, skipped pixels, pixels outside the window, the tail). */
#include "check.h"

#define W 13
#define H 7
#define QW 5 /* the quad covers window pixels x < QW, y < QH */
#define QH 3
#define SENTINEL 0xCD

static const unsigned char CLEAR_UB[4] = {51, 102, 153, 204}; /* (0.2, 0.4, 0.6, 0.8) */
static const unsigned char QUAD_UB[4] = {10, 60, 40, 77};

/* Window pixel (x, y) as floats in [0,1]. */
static void window_rgba(int x, int y, double c[4]) {
    const unsigned char *p = (x < QW && y < QH) ? QUAD_UB : CLEAR_UB;
    for (int i = 0; i < 4; i++)
        c[i] = p[i] / 255.0;
}

/* Components delivered by a format, as indices into RGBA; 4 = luminance R+G+B clamped to 1. */
static int components(GLenum format, int *idx) {
    switch (format) {
    case GL_RGBA: idx[0] = 0, idx[1] = 1, idx[2] = 2, idx[3] = 3; return 4;
    case GL_RGB: idx[0] = 0, idx[1] = 1, idx[2] = 2; return 3;
    case GL_BGRA: idx[0] = 2, idx[1] = 1, idx[2] = 0, idx[3] = 3; return 4;
    case GL_BGR: idx[0] = 2, idx[1] = 1, idx[2] = 0; return 3;
    case GL_RED: idx[0] = 0; return 1;
    case GL_GREEN: idx[0] = 1; return 1;
    case GL_BLUE: idx[0] = 2; return 1;
    case GL_ALPHA: idx[0] = 3; return 1;
    case GL_LUMINANCE: idx[0] = 4; return 1;
    case GL_LUMINANCE_ALPHA: idx[0] = 4, idx[1] = 3; return 2;
    }
    return 0;
}

static int type_size(GLenum type) { return type == GL_UNSIGNED_BYTE ? 1 : type == GL_UNSIGNED_SHORT ? 2 : 4; }

static const char *fmt_name(GLenum f) {
    switch (f) {
    case GL_RGBA: return "RGBA";
    case GL_RGB: return "RGB";
    case GL_BGRA: return "BGRA";
    case GL_BGR: return "BGR";
    case GL_RED: return "RED";
    case GL_GREEN: return "GREEN";
    case GL_BLUE: return "BLUE";
    case GL_ALPHA: return "ALPHA";
    case GL_LUMINANCE: return "LUMINANCE";
    case GL_LUMINANCE_ALPHA: return "LUMINANCE_ALPHA";
    case GL_DEPTH_COMPONENT: return "DEPTH";
    }
    return "?";
}

static const char *type_name(GLenum t) {
    return t == GL_UNSIGNED_BYTE ? "UB" : t == GL_UNSIGNED_SHORT ? "US" : t == GL_UNSIGNED_INT ? "UI" : "F";
}

typedef struct {
    int align, row_length, skip_pixels, skip_rows;
} Pack;

/* Bytes between rows (GL 1.5 section 4.3.2 / 3.6.4): k = n*l if s >= a, else
 * (a/s) * ceil(s*n*l / a), in components of s bytes. */
static size_t row_stride(int n, int s, int l, int a) {
    size_t bytes = (size_t)n * s * l;
    if (s >= a)
        return bytes;
    return (bytes + a - 1) / a * a;
}

/* Read (x, y, w, h) with the given pack state and check every byte of the destination. */
static void read_check(const char *name, int x, int y, int w, int h, GLenum format, GLenum type, Pack pk) {
    int idx[4];
    int n = components(format, idx), s = type_size(type);
    int l = pk.row_length > 0 ? pk.row_length : w;
    size_t stride = row_stride(n, s, l, pk.align);
    size_t start = (size_t)pk.skip_pixels * n * s + (size_t)pk.skip_rows * stride;
    size_t size = start + (size_t)h * stride + 64;
    unsigned char *buf = malloc(size);
    memset(buf, SENTINEL, size);
    /* expected: 0 = untouched (sentinel), 1 = component data */
    unsigned char *written = calloc(size, 1);
    glPixelStorei(GL_PACK_ALIGNMENT, pk.align);
    glPixelStorei(GL_PACK_ROW_LENGTH, pk.row_length);
    glPixelStorei(GL_PACK_SKIP_PIXELS, pk.skip_pixels);
    glPixelStorei(GL_PACK_SKIP_ROWS, pk.skip_rows);
    drain_errors();
    glReadPixels(x, y, w, h, format, type, buf);
    GLenum err = glGetError();
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_PACK_SKIP_ROWS, 0);
    if (!check(err == GL_NO_ERROR, N("%s_no_error", name), "expected GL_NO_ERROR, got 0x%x", err))
        goto out;

    char why[200] = "";
    int bad = 0;
    for (int j = 0; j < h && !bad; j++)
        for (int i = 0; i < w && !bad; i++) {
            int wx = x + i, wy = y + j;
            if (wx < 0 || wy < 0 || wx >= W || wy >= H)
                continue; /* outside the window: must stay untouched */
            double c[4];
            window_rgba(wx, wy, c);
            for (int k = 0; k < n && !bad; k++) {
                double v = idx[k] == 4 ? fmin(c[0] + c[1] + c[2], 1.0) : c[idx[k]];
                size_t off = start + (size_t)j * stride + ((size_t)i * n + k) * s;
                memset(written + off, 1, s);
                if (type == GL_UNSIGNED_BYTE) {
                    long e = lround(v * 255.0);
                    if (buf[off] != e)
                        bad = 1, snprintf(why, sizeof why, "expected %ld, got %d", e, buf[off]);
                } else if (type == GL_UNSIGNED_SHORT) {
                    uint16_t g;
                    memcpy(&g, buf + off, 2);
                    long e = lround(v * 65535.0); /* k/255 * 65535 = 257 k */
                    if (g != e)
                        bad = 1, snprintf(why, sizeof why, "expected %ld, got %d", e, g);
                } else {
                    float g;
                    memcpy(&g, buf + off, 4);
                    if (!(fabs(g - v) <= 1e-6))
                        bad = 1, snprintf(why, sizeof why, "expected %.9g, got %.9g", v, g);
                }
                if (bad)
                    snprintf(why + strlen(why), sizeof why - strlen(why), " (component %d of dest pixel %d,%d = window %d,%d)",
                             k, i, j, wx, wy);
            }
        }
    check(!bad, N("%s_values", name), "%s", why);
    size_t first = 0;
    int untouched = 1;
    for (size_t o = 0; o < size && untouched; o++)
        if (!written[o] && buf[o] != SENTINEL)
            untouched = 0, first = o;
    check(untouched, N("%s_other_bytes_untouched", name),
          "expected sentinel 0x%02x at every byte outside the pixel data, got 0x%02x at offset %zu (stride %zu)",
          SENTINEL, buf[first], first, stride);
out:
    free(buf);
    free(written);
}

static void draw_scene(void) {
    glDisable(GL_DITHER);
    glShadeModel(GL_FLAT);
    pixel_ortho(W, H);
    glClearColor(0.2f, 0.4f, 0.6f, 0.8f);
    glClearDepth(0.25);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glColor4ub(QUAD_UB[0], QUAD_UB[1], QUAD_UB[2], QUAD_UB[3]);
    quad(0, 0, QW, QH, 0);
}

static void test_depth(void) {
    /* Cleared to 0.25: the 24-bit value v = round(0.25 * (2^24 - 1)) = round(4194303.75). */
    const unsigned v = 4194304;
    uint32_t ui[W * H];
    float fl[W * H];
    uint16_t us[W * H];
    glPixelStorei(GL_PACK_ALIGNMENT, 1); /* tightly packed rows, also for the 2-byte reads */
    drain_errors();
    glReadPixels(0, 0, W, H, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, ui);
    glReadPixels(0, 0, W, H, GL_DEPTH_COMPONENT, GL_FLOAT, fl);
    glReadPixels(0, 0, W, H, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, us);
    check_error("depth_read_no_error", GL_NO_ERROR);
    int bad_ui = -1, bad_fl = -1, bad_us = -1;
    double fe = v / 16777215.0;
    for (int i = 0; i < W * H; i++) {
        if ((ui[i] >> 8) != v && bad_ui < 0)
            bad_ui = i;
        if (!(fabs(fl[i] - fe) <= 1e-6) && bad_fl < 0)
            bad_fl = i;
        if (us[i] != lround(fe * 65535.0) && bad_us < 0)
            bad_us = i;
    }
    check(bad_ui < 0, "depth_clear_0.25_UI_top_24_bits", "expected d32>>8 == %u, got 0x%08x at %d", v,
          bad_ui < 0 ? 0 : ui[bad_ui], bad_ui);
    check(bad_ui >= 0 || ui[0] == ((v << 8) | (v >> 16)), "depth_clear_0.25_UI_bit_replicated",
          "expected 0x%08x, got 0x%08x", (v << 8) | (v >> 16), ui[0]);
    check(bad_fl < 0, "depth_clear_0.25_FLOAT", "expected %.9g +-1e-6, got %.9g at %d", fe, bad_fl < 0 ? 0 : fl[bad_fl],
          bad_fl);
    check(bad_us < 0, "depth_clear_0.25_US", "expected %ld, got %d at %d", lround(fe * 65535.0),
          bad_us < 0 ? 0 : us[bad_us], bad_us);

    /* A quad at object z = -0.5 (window depth 0.75) over x < QW, all rows. */
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    quad(0, 0, QW, H, -0.5f);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDisable(GL_DEPTH_TEST);
    glReadPixels(0, 0, W, H, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, ui);
    glReadPixels(0, 0, W, H, GL_DEPTH_COMPONENT, GL_FLOAT, fl);
    double q = 0.75 * 16777215.0; /* 12582911.25 */
    bad_ui = bad_fl = -1;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            int i = y * W + x;
            double e24 = x < QW ? q : v, ef = x < QW ? 0.75 : fe;
            double tol24 = x < QW ? 1.5 : 0, tolf = x < QW ? 1.5 / 16777215.0 + 1e-7 : 1e-6;
            if (fabs((ui[i] >> 8) - e24) > tol24 && bad_ui < 0)
                bad_ui = i;
            if (!(fabs(fl[i] - ef) <= tolf) && bad_fl < 0)
                bad_fl = i;
        }
    check(bad_ui < 0, "depth_quad_0.75_UI", "expected d32>>8 = %.2f +-1.5 for x < %d, %u elsewhere, got 0x%08x at %d",
          q, QW, v, bad_ui < 0 ? 0 : ui[bad_ui], bad_ui);
    check(bad_fl < 0, "depth_quad_0.75_FLOAT", "expected 0.75 for x < %d, %.9g elsewhere, got %.9g at %d", QW, fe,
          bad_fl < 0 ? 0 : fl[bad_fl], bad_fl);
    /* A depth read partly outside the window leaves the outside untouched. */
    for (int i = 0; i < 4; i++)
        ui[i] = 0xDEADBEEF;
    glReadPixels(W - 1, 0, 2, 2, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, ui);
    check(ui[1] == 0xDEADBEEF && ui[3] == 0xDEADBEEF && (ui[0] >> 8) == v && (ui[2] >> 8) == v,
          "depth_partly_outside", "expected (v, untouched, v, untouched), got (0x%x, 0x%x, 0x%x, 0x%x)", ui[0], ui[1],
          ui[2], ui[3]);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    check_error("depth_no_error", GL_NO_ERROR);
}

/* Reads from the other buffer kinds: no alpha channel reads as 1.0 (4.3.2); 5/6/5 values
 * convert as v / (2^n - 1); a float buffer reads back the exact floats. */
static void test_other_contexts(void) {
    static unsigned char b3[4 * 2 * 3];
    static uint16_t b565[4 * 2];
    static float bf[4 * 2 * 4];
    unsigned char px[4];
    float fp[4];
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGB, 0, 0, 0, NULL);
    if (c && OSMesaMakeCurrent(c, b3, GL_UNSIGNED_BYTE, 4, 2)) {
        glClearColor(0.2f, 0.4f, 0.6f, 0.5f);
        glClear(GL_COLOR_BUFFER_BIT);
        memset(px, 0, 4);
        glReadPixels(1, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
        check(px[0] == 51 && px[1] == 102 && px[2] == 153 && px[3] == 255, "rgb_context_RGBA_UB_alpha_1",
              "expected (51,102,153,255), got (%d,%d,%d,%d)", px[0], px[1], px[2], px[3]);
        glReadPixels(1, 1, 1, 1, GL_ALPHA, GL_FLOAT, fp);
        check(fp[0] == 1.0f, "rgb_context_ALPHA_F_is_1", "expected 1.0, got %.9g", fp[0]);
        check_error("rgb_context_no_error", GL_NO_ERROR);
    }
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(c);
    c = OSMesaCreateContextExt(OSMESA_RGB_565, 0, 0, 0, NULL);
    if (c && OSMesaMakeCurrent(c, b565, GL_UNSIGNED_SHORT_5_6_5, 4, 2)) {
        glDisable(GL_DITHER);
        glClearColor(0.2f, 0.4f, 0.6f, 0.5f); /* stored as 6, 25, 19 */
        glClear(GL_COLOR_BUFFER_BIT);
        memset(px, 0, 4);
        glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
        long r = lround(6 * 255 / 31.0), g = lround(25 * 255 / 63.0), b = lround(19 * 255 / 31.0);
        check(px[0] == r && px[1] == g && px[2] == b && px[3] == 255, "rgb565_context_RGBA_UB",
              "expected (%ld,%ld,%ld,255), got (%d,%d,%d,%d)", r, g, b, px[0], px[1], px[2], px[3]);
        glReadPixels(0, 0, 1, 1, GL_RGB, GL_FLOAT, fp);
        check(fabs(fp[0] - 6 / 31.0) < 1e-6 && fabs(fp[1] - 25 / 63.0) < 1e-6 && fabs(fp[2] - 19 / 31.0) < 1e-6,
              "rgb565_context_RGB_F", "expected (6/31, 25/63, 19/31), got (%.9g,%.9g,%.9g)", fp[0], fp[1], fp[2]);
        uint16_t us[3];
        glReadPixels(0, 0, 1, 1, GL_RGB, GL_UNSIGNED_SHORT, us);
        long ur = lround(6 * 65535 / 31.0), ug = lround(25 * 65535 / 63.0), ub = lround(19 * 65535 / 31.0);
        check(us[0] == ur && us[1] == ug && us[2] == ub, "rgb565_context_RGB_US",
              "expected (%ld,%ld,%ld), got (%d,%d,%d)", ur, ug, ub, us[0], us[1], us[2]);
        check_error("rgb565_context_no_error", GL_NO_ERROR);
    }
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(c);
    c = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    if (c && OSMesaMakeCurrent(c, bf, GL_FLOAT, 4, 2)) {
        glClearColor(0.3f, 0.4f, 0.6f, 0.1f);
        glClear(GL_COLOR_BUFFER_BIT);
        glReadPixels(3, 1, 1, 1, GL_RGBA, GL_FLOAT, fp);
        check(fp[0] == 0.3f && fp[1] == 0.4f && fp[2] == 0.6f && fp[3] == 0.1f, "float_context_RGBA_F_exact",
              "expected (0.3,0.4,0.6,0.1), got (%.9g,%.9g,%.9g,%.9g)", fp[0], fp[1], fp[2], fp[3]);
        uint16_t us[4];
        glReadPixels(3, 1, 1, 1, GL_RGBA, GL_UNSIGNED_SHORT, us);
        /* round(c * 65535) of the stored floats: 19660.5 is not a tie in float (0.3f > 0.3) */
        check(us[0] == lround(0.3f * 65535.0) && us[1] == lround(0.4f * 65535.0) && us[3] == lround(0.1f * 65535.0),
              "float_context_RGBA_US", "expected (%ld,%ld,..,%ld), got (%d,%d,..,%d)", lround(0.3f * 65535.0),
              lround(0.4f * 65535.0), lround(0.1f * 65535.0), us[0], us[1], us[3]);
        check_error("float_context_no_error", GL_NO_ERROR);
    }
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(c);
}

/* The GL 1.2 packed types (3.6.4, tables 3.8 - 3.10), each component round(v * (2^bits - 1))
 * from the 8-bit window value v/255 (4.3.2), in the bit positions of the tables: the first
 * component in the high bits, or in the low bits for the _REV types. */
static const struct {
    GLenum type;
    const char *name;
    int bytes, n, rev, bits[4];
} PACKED[] = {
    {GL_UNSIGNED_BYTE_3_3_2, "3_3_2", 1, 3, 0, {3, 3, 2}},
    {GL_UNSIGNED_BYTE_2_3_3_REV, "2_3_3_REV", 1, 3, 1, {3, 3, 2}},
    {GL_UNSIGNED_SHORT_5_6_5, "5_6_5", 2, 3, 0, {5, 6, 5}},
    {GL_UNSIGNED_SHORT_5_6_5_REV, "5_6_5_REV", 2, 3, 1, {5, 6, 5}},
    {GL_UNSIGNED_SHORT_4_4_4_4, "4_4_4_4", 2, 4, 0, {4, 4, 4, 4}},
    {GL_UNSIGNED_SHORT_4_4_4_4_REV, "4_4_4_4_REV", 2, 4, 1, {4, 4, 4, 4}},
    {GL_UNSIGNED_SHORT_5_5_5_1, "5_5_5_1", 2, 4, 0, {5, 5, 5, 1}},
    {GL_UNSIGNED_SHORT_1_5_5_5_REV, "1_5_5_5_REV", 2, 4, 1, {5, 5, 5, 1}},
    {GL_UNSIGNED_INT_8_8_8_8, "8_8_8_8", 4, 4, 0, {8, 8, 8, 8}},
    {GL_UNSIGNED_INT_8_8_8_8_REV, "8_8_8_8_REV", 4, 4, 1, {8, 8, 8, 8}},
    {GL_UNSIGNED_INT_10_10_10_2, "10_10_10_2", 4, 4, 0, {10, 10, 10, 2}},
    {GL_UNSIGNED_INT_2_10_10_10_REV, "2_10_10_10_REV", 4, 4, 1, {10, 10, 10, 2}},
};

static void test_packed(void) {
    static const GLenum three[] = {GL_RGB}, four[] = {GL_RGBA, GL_BGRA};
    for (unsigned k = 0; k < sizeof PACKED / sizeof PACKED[0]; k++) {
        const GLenum *fmts = PACKED[k].n == 3 ? three : four;
        int nf = PACKED[k].n == 3 ? 1 : 2;
        for (int f = 0; f < nf; f++) {
            static const int px[2][2] = {{1, 1}, {W - 1, H - 1}}; /* one quad pixel, one clear pixel */
            for (int p = 0; p < 2; p++) {
                double c[4];
                window_rgba(px[p][0], px[p][1], c);
                /* Components in format order: RGB(A), or B, G, R, A for BGRA. */
                double comp[4] = {c[0], c[1], c[2], c[3]};
                if (fmts[f] == GL_BGRA)
                    comp[0] = c[2], comp[2] = c[0];
                unsigned long long want = 0;
                int total = 0, used = 0;
                for (int i = 0; i < PACKED[k].n; i++)
                    total += PACKED[k].bits[i];
                for (int i = 0; i < PACKED[k].n; i++) {
                    int b = PACKED[k].bits[i];
                    unsigned long long v = (unsigned long long)lround(comp[i] * ((1 << b) - 1));
                    int shift = PACKED[k].rev ? used : total - used - b;
                    want |= v << shift;
                    used += b;
                }
                unsigned char out[8];
                memset(out, SENTINEL, sizeof out);
                glPixelStorei(GL_PACK_ALIGNMENT, 1);
                drain_errors();
                glReadPixels(px[p][0], px[p][1], 1, 1, fmts[f], PACKED[k].type, out);
                check_error(N("packed_%s_%s_px%d_no_error", fmt_name(fmts[f]), PACKED[k].name, p), GL_NO_ERROR);
                unsigned long long got = PACKED[k].bytes == 1   ? out[0]
                                         : PACKED[k].bytes == 2 ? *(unsigned short *)out
                                                                : *(unsigned int *)out;
                check_hex(N("packed_%s_%s_px%d", fmt_name(fmts[f]), PACKED[k].name, p), want, got);
                check_int(N("packed_%s_%s_px%d_tail_untouched", fmt_name(fmts[f]), PACKED[k].name, p), SENTINEL,
                          out[PACKED[k].bytes]);
            }
        }
        /* A format without the type's component count: GL_INVALID_OPERATION (3.6.4). */
        unsigned char out[64];
        glReadPixels(0, 0, 1, 1, PACKED[k].n == 3 ? GL_RGBA : GL_RGB, PACKED[k].type, out);
        check_error(N("packed_%s_wrong_count", PACKED[k].name), GL_INVALID_OPERATION);
        glReadPixels(0, 0, 1, 1, GL_LUMINANCE, PACKED[k].type, out);
        check_error(N("packed_%s_LUMINANCE", PACKED[k].name), GL_INVALID_OPERATION);
    }
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
}

int main(void) {
    static unsigned char fb[W * H * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!check(ctx && OSMesaMakeCurrent(ctx, fb, GL_UNSIGNED_BYTE, W, H), "setup", "a current context"))
        return api_done();
    draw_scene();
    glFinish();
    check_error("scene_no_error", GL_NO_ERROR);

    static const GLenum formats[] = {GL_RGBA, GL_RGB,  GL_BGRA,  GL_BGR,       GL_RED,
                                     GL_GREEN, GL_BLUE, GL_ALPHA, GL_LUMINANCE, GL_LUMINANCE_ALPHA};
    static const GLenum types[] = {GL_UNSIGNED_BYTE, GL_FLOAT, GL_UNSIGNED_SHORT};
    const Pack tight = {1, 0, 0, 0}, dflt = {4, 0, 0, 0};
    for (unsigned f = 0; f < sizeof formats / sizeof formats[0]; f++)
        for (unsigned t = 0; t < sizeof types / sizeof types[0]; t++) {
            read_check(N("full_%s_%s", fmt_name(formats[f]), type_name(types[t])), 0, 0, W, H, formats[f], types[t],
                       tight);
            read_check(N("full_%s_%s_align4", fmt_name(formats[f]), type_name(types[t])), 0, 0, W, H, formats[f],
                       types[t], dflt);
        }

    /* Alignment with an odd width: 3 pixels straddling the quad's right and top edges. */
    static const int aligns[] = {1, 2, 4, 8};
    static const struct {
        GLenum f, t;
    } at[] = {{GL_RGB, GL_UNSIGNED_BYTE},  {GL_ALPHA, GL_UNSIGNED_BYTE}, {GL_RGBA, GL_UNSIGNED_BYTE},
              {GL_RGB, GL_UNSIGNED_SHORT}, {GL_RGB, GL_FLOAT},           {GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE}};
    for (unsigned a = 0; a < 4; a++)
        for (unsigned k = 0; k < sizeof at / sizeof at[0]; k++) {
            Pack p = {aligns[a], 0, 0, 0};
            read_check(N("align%d_%s_%s_w3", aligns[a], fmt_name(at[k].f), type_name(at[k].t)), 3, 1, 3, 4, at[k].f,
                       at[k].t, p);
        }

    /* Row length, skip pixels, skip rows. */
    read_check("row_length_10_RGBA_UB", 2, 1, 4, 3, GL_RGBA, GL_UNSIGNED_BYTE, (Pack){4, 10, 0, 0});
    read_check("row_length_10_skips_2_1_RGBA_UB", 2, 1, 4, 3, GL_RGBA, GL_UNSIGNED_BYTE, (Pack){4, 10, 2, 1});
    read_check("row_length_7_skips_3_2_RGB_UB_align8", 1, 2, 5, 3, GL_RGB, GL_UNSIGNED_BYTE, (Pack){8, 7, 3, 2});
    read_check("skips_1_2_RGB_UB", 3, 0, 4, 4, GL_RGB, GL_UNSIGNED_BYTE, (Pack){4, 0, 1, 2});
    read_check("skips_2_1_LUMINANCE_F", 3, 0, 4, 4, GL_LUMINANCE, GL_FLOAT, (Pack){4, 0, 2, 1});
    read_check("row_length_9_skips_1_1_BGRA_US", 0, 0, 6, 5, GL_BGRA, GL_UNSIGNED_SHORT, (Pack){8, 9, 1, 1});

    /* Rectangles partly or wholly outside the window. */
    read_check("outside_bottom_left_RGBA_UB", -2, -1, 5, 4, GL_RGBA, GL_UNSIGNED_BYTE, tight);
    read_check("outside_top_right_RGBA_UB", W - 2, H - 2, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, tight);
    read_check("outside_all_sides_RGB_F", -1, -2, W + 3, H + 4, GL_RGB, GL_FLOAT, dflt);
    read_check("outside_with_skips_RGBA_UB", -3, 5, 6, 4, GL_RGBA, GL_UNSIGNED_BYTE, (Pack){4, 8, 1, 1});
    read_check("wholly_outside_RGBA_UB", W + 1, 0, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, tight);
    read_check("wholly_outside_below_RGBA_UB", 0, -5, 3, 2, GL_RGBA, GL_UNSIGNED_BYTE, tight);
    read_check("zero_size_RGBA_UB", 0, 0, 0, 3, GL_RGBA, GL_UNSIGNED_BYTE, tight);

    test_packed();
    test_depth();
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(ctx);
    test_other_contexts();
    return api_done();
}
