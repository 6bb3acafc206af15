/* OSMesa buffer formats: for each (format, type) OSMesaMakeCurrent accepts, clear to a known
 * color, draw a flat quad over the left half, glFinish, and check every pixel of the caller's
 * buffer in that format's byte layout; GL_*_BITS per format; bytes past the image untouched;
 * invalid formats / types / sizes / bit counts rejected. */
#include "check.h"

#define W 16
#define H 8
#define SENTINEL 0xA5
#define TAIL 64

typedef struct {
    const char *name;
    GLenum format, type;
    int bpp;
    int bits[4];
} Fmt;

static const Fmt fmts[] = {
    {"RGBA", OSMESA_RGBA, GL_UNSIGNED_BYTE, 4, {8, 8, 8, 8}},
    {"BGRA", OSMESA_BGRA, GL_UNSIGNED_BYTE, 4, {8, 8, 8, 8}},
    {"ARGB", OSMESA_ARGB, GL_UNSIGNED_BYTE, 4, {8, 8, 8, 8}},
    {"RGB", OSMESA_RGB, GL_UNSIGNED_BYTE, 3, {8, 8, 8, 0}},
    {"BGR", OSMESA_BGR, GL_UNSIGNED_BYTE, 3, {8, 8, 8, 0}},
    {"RGB_565", OSMESA_RGB_565, GL_UNSIGNED_SHORT_5_6_5, 2, {5, 6, 5, 0}},
    {"RGBA_FLOAT", OSMESA_RGBA, GL_FLOAT, 16, {32, 32, 32, 32}},
};

/* The clear color, and the quad color: bytes for the 8-bit and 565 formats (drawn with
 * glColor4ub), floats for the float format (drawn with glColor4f). */
static const float CLEAR[4] = {0.2f, 0.4f, 0.6f, 0.8f};
static const unsigned char QUAD_UB[4] = {10, 250, 128, 77};
static const float QUAD_F[4] = {0.1f, 0.9f, 0.7f, 0.3f};

/* Hand-computed bytes of one pixel of color c (components in [0,1]) in format f. */
static void expected_pixel(const Fmt *f, const double c[4], const float *cf, unsigned char *out) {
    long v[4];
    for (int i = 0; i < 4; i++)
        v[i] = lround(c[i] * 255.0);
    switch (f->format) {
    case OSMESA_RGBA:
        if (f->type == GL_FLOAT) {
            memcpy(out, cf, 16); /* exactly the specified floats, no quantization */
        } else {
            out[0] = v[0], out[1] = v[1], out[2] = v[2], out[3] = v[3];
        }
        break;
    case OSMESA_BGRA: out[0] = v[2], out[1] = v[1], out[2] = v[0], out[3] = v[3]; break;
    case OSMESA_ARGB: out[0] = v[3], out[1] = v[0], out[2] = v[1], out[3] = v[2]; break;
    case OSMESA_RGB: out[0] = v[0], out[1] = v[1], out[2] = v[2]; break;
    case OSMESA_BGR: out[0] = v[2], out[1] = v[1], out[2] = v[0]; break;
    case OSMESA_RGB_565: {
        /* r<<11 | g<<5 | b, each channel rounded: round(c*31), round(c*63), round(c*31). */
        uint16_t p = (uint16_t)((lround(c[0] * 31.0) << 11) | (lround(c[1] * 63.0) << 5) | lround(c[2] * 31.0));
        memcpy(out, &p, 2);
        break;
    }
    }
}

static void describe(char *s, size_t n, const unsigned char *p, int bpp) {
    size_t k = 0;
    for (int i = 0; i < bpp && k + 4 < n; i++)
        k += snprintf(s + k, n - k, "%02x", p[i]);
}

static void test_format(const Fmt *f) {
    OSMesaContext ctx = OSMesaCreateContextExt(f->format, 16, 0, 0, NULL);
    if (!check(ctx != NULL, N("%s_create", f->name), "expected a context, got NULL"))
        return;
    size_t size = (size_t)W * H * f->bpp;
    /* double storage so the float buffer is suitably aligned */
    double *storage = malloc(size + TAIL + 16);
    unsigned char *buf = (unsigned char *)storage;
    memset(buf, SENTINEL, size + TAIL);
    GLboolean made = OSMesaMakeCurrent(ctx, buf, f->type, W, H);
    if (!check(made == GL_TRUE, N("%s_make_current", f->name), "expected GL_TRUE, got %d", made)) {
        OSMesaDestroyContext(ctx);
        free(storage);
        return;
    }
    GLint v = -1;
    OSMesaGetIntegerv(OSMESA_FORMAT, &v);
    check_int(N("%s_osmesa_format", f->name), f->format, v);
    v = -1;
    OSMesaGetIntegerv(OSMESA_TYPE, &v);
    check_int(N("%s_osmesa_type", f->name), f->type, v);

    static const GLenum bit_enums[4] = {GL_RED_BITS, GL_GREEN_BITS, GL_BLUE_BITS, GL_ALPHA_BITS};
    static const char *bit_names[4] = {"red", "green", "blue", "alpha"};
    for (int i = 0; i < 4; i++) {
        GLint b = -1;
        glGetIntegerv(bit_enums[i], &b);
        check_int(N("%s_%s_bits", f->name, bit_names[i]), f->bits[i], b);
    }
    GLint db = -1;
    glGetIntegerv(GL_DEPTH_BITS, &db);
    check_int(N("%s_depth_bits", f->name), 16, db);

    glDisable(GL_DITHER);
    glShadeModel(GL_FLAT);
    pixel_ortho(W, H);
    glClearColor(CLEAR[0], CLEAR[1], CLEAR[2], CLEAR[3]);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (f->type == GL_FLOAT)
        glColor4f(QUAD_F[0], QUAD_F[1], QUAD_F[2], QUAD_F[3]);
    else
        glColor4ub(QUAD_UB[0], QUAD_UB[1], QUAD_UB[2], QUAD_UB[3]);
    quad(0, 0, W / 2, H, 0);
    glFinish();
    check_error(N("%s_no_error", f->name), GL_NO_ERROR);

    double clear_d[4], quad_d[4];
    for (int i = 0; i < 4; i++) {
        clear_d[i] = CLEAR[i];
        quad_d[i] = f->type == GL_FLOAT ? QUAD_F[i] : QUAD_UB[i] / 255.0;
    }
    unsigned char exp_clear[16], exp_quad[16];
    expected_pixel(f, clear_d, CLEAR, exp_clear);
    expected_pixel(f, quad_d, QUAD_F, exp_quad);

    /* Every pixel: left half (x < W/2) the quad, right half the clear color. */
    for (int region = 0; region < 2; region++) {
        const unsigned char *e = region == 0 ? exp_quad : exp_clear;
        int bad = 0, bx = -1, by = -1;
        for (int y = 0; y < H; y++)
            for (int x = region == 0 ? 0 : W / 2; x < (region == 0 ? W / 2 : W); x++) {
                const unsigned char *p = buf + ((size_t)y * W + x) * f->bpp;
                if (memcmp(p, e, f->bpp) != 0 && bad++ == 0)
                    bx = x, by = y;
            }
        char es[40] = "", gs[40] = "";
        describe(es, sizeof es, e, f->bpp);
        if (bad)
            describe(gs, sizeof gs, buf + ((size_t)by * W + bx) * f->bpp, f->bpp);
        check(bad == 0, N("%s_%s_pixels", f->name, region == 0 ? "quad" : "clear"),
              "expected bytes %s at every pixel, got %s at (%d,%d) (%d pixels differ)", es, gs, bx, by, bad);
    }
    if (f->format == OSMESA_RGB_565) {
        /* Spelled out: clear (0.2,0.4,0.6) -> 6<<11 | 25<<5 | 19 = 0x3333 (0.6*31 = 18.6 rounds
         * to 19); quad (10,250,128)/255 -> 1<<11 | 62<<5 | 16 = 0x0fd0. */
        uint16_t p;
        memcpy(&p, buf + ((size_t)0 * W + W - 1) * 2, 2);
        check_hex("RGB_565_clear_value_0x3333", 0x3333, p);
        memcpy(&p, buf, 2);
        check_hex("RGB_565_quad_value_0x0fd0", 0x0fd0, p);
    }
    if (f->type == GL_FLOAT) {
        float px[4];
        memcpy(px, buf + ((size_t)W - 1) * 16, 16);
        check(px[0] == 0.2f && px[1] == 0.4f && px[2] == 0.6f && px[3] == 0.8f, "RGBA_FLOAT_clear_exact",
              "expected (0.2,0.4,0.6,0.8), got (%.9g,%.9g,%.9g,%.9g)", px[0], px[1], px[2], px[3]);
    }
    int tail_ok = 1;
    for (size_t i = size; i < size + TAIL; i++)
        tail_ok &= buf[i] == SENTINEL;
    check_true(N("%s_bytes_after_image_untouched", f->name), tail_ok, "no write past width*height*bpp");

    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(ctx);
    free(storage);
}

static void test_invalid(void) {
    static unsigned char buf[W * H * 16];
    OSMesaContext rgba = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    OSMesaContext c565 = OSMesaCreateContextExt(OSMESA_RGB_565, 16, 0, 0, NULL);
    OSMesaContext bgra = OSMesaCreateContextExt(OSMESA_BGRA, 16, 0, 0, NULL);
    OSMesaContext rgb = OSMesaCreateContextExt(OSMESA_RGB, 16, 0, 0, NULL);
    if (!check(rgba && c565 && bgra && rgb, "invalid_setup", "expected four contexts, got a NULL"))
        return;
    check_int("rgba_with_565_type_rejected", GL_FALSE, OSMesaMakeCurrent(rgba, buf, GL_UNSIGNED_SHORT_5_6_5, W, H));
    check_int("rgb565_with_ubyte_type_rejected", GL_FALSE, OSMesaMakeCurrent(c565, buf, GL_UNSIGNED_BYTE, W, H));
    check_int("bgra_with_565_type_rejected", GL_FALSE, OSMesaMakeCurrent(bgra, buf, GL_UNSIGNED_SHORT_5_6_5, W, H));
    check_int("rgb_with_565_type_rejected", GL_FALSE, OSMesaMakeCurrent(rgb, buf, GL_UNSIGNED_SHORT_5_6_5, W, H));
    check_int("rgba_with_bad_type_rejected", GL_FALSE, OSMesaMakeCurrent(rgba, buf, 0x1234, W, H));
    check_ptr("no_current_after_rejections", NULL, OSMesaGetCurrentContext());

    check_int("null_buffer_rejected", GL_FALSE, OSMesaMakeCurrent(rgba, NULL, GL_UNSIGNED_BYTE, W, H));
    check_int("width_0_rejected", GL_FALSE, OSMesaMakeCurrent(rgba, buf, GL_UNSIGNED_BYTE, 0, H));
    check_int("height_0_rejected", GL_FALSE, OSMesaMakeCurrent(rgba, buf, GL_UNSIGNED_BYTE, W, 0));
    check_int("width_negative_rejected", GL_FALSE, OSMesaMakeCurrent(rgba, buf, GL_UNSIGNED_BYTE, -1, H));
    check_int("height_negative_rejected", GL_FALSE, OSMesaMakeCurrent(rgba, buf, GL_UNSIGNED_BYTE, W, -5));
    check_ptr("no_current_after_bad_sizes", NULL, OSMesaGetCurrentContext());

    /* A failed MakeCurrent leaves the current context as it was. */
    check_int("valid_make_current", GL_TRUE, OSMesaMakeCurrent(rgba, buf, GL_UNSIGNED_BYTE, W, H));
    check_int("failed_switch_rejected", GL_FALSE, OSMesaMakeCurrent(c565, buf, GL_UNSIGNED_BYTE, W, H));
    check_ptr("failed_switch_keeps_current", rgba, OSMesaGetCurrentContext());
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);

    /* Unknown formats: no context, or one that cannot be made current. */
    static const GLenum bad_formats[] = {0x1234, OSMESA_COLOR_INDEX, GL_LUMINANCE, 0x3};
    for (unsigned i = 0; i < sizeof bad_formats / sizeof bad_formats[0]; i++) {
        OSMesaContext c = OSMesaCreateContextExt(bad_formats[i], 16, 0, 0, NULL);
        int rejected = c == NULL;
        if (c) {
            rejected = OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, W, H) == GL_FALSE &&
                       OSMesaMakeCurrent(c, buf, GL_FLOAT, W, H) == GL_FALSE;
            OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
            OSMesaDestroyContext(c);
        }
        check_true(N("bad_format_0x%x_rejected", bad_formats[i]), rejected,
                   "NULL from OSMesaCreateContextExt (or GL_FALSE from OSMesaMakeCurrent)");
    }
    check_ptr("negative_depth_bits_null", NULL, OSMesaCreateContextExt(OSMESA_RGBA, -1, 0, 0, NULL));
    check_ptr("negative_stencil_bits_null", NULL, OSMesaCreateContextExt(OSMESA_RGBA, 16, -1, 0, NULL));
    check_ptr("negative_accum_bits_null", NULL, OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, -8, NULL));

    OSMesaDestroyContext(rgba);
    OSMesaDestroyContext(c565);
    OSMesaDestroyContext(bgra);
    OSMesaDestroyContext(rgb);
}

int main(void) {
    for (unsigned i = 0; i < sizeof fmts / sizeof fmts[0]; i++)
        test_format(&fmts[i]);
    test_invalid();
    return api_done();
}
