/* Raster position (2.13), glBitmap (3.7), glDrawPixels with zoom (3.6.4), glCopyPixels
 * (4.3.3), pixel transfer and maps (3.6.3), with expectations computed by hand from the
 * GL 1.5 spec. A 32x32 RGBA context with 24 depth and 8 stencil bits, glOrtho mapping object
 * coordinates to window pixels. */
#include "check.h"

#define W 32
#define H 32

static unsigned char fb[W * H * 4];
static unsigned char px[W * H * 4];

/* glReadPixels with the pixel-transfer state at its identity (glReadPixels applies it too). */
static void read_plain(int x, int y, int w, int h, GLenum format, GLenum type, void *dst) {
    glPushAttrib(GL_PIXEL_MODE_BIT);
    const GLenum one[5] = {GL_RED_SCALE, GL_GREEN_SCALE, GL_BLUE_SCALE, GL_ALPHA_SCALE, GL_DEPTH_SCALE};
    const GLenum zero[9] = {GL_RED_BIAS, GL_GREEN_BIAS, GL_BLUE_BIAS, GL_ALPHA_BIAS, GL_DEPTH_BIAS,
                            GL_INDEX_SHIFT, GL_INDEX_OFFSET, GL_MAP_COLOR, GL_MAP_STENCIL};
    for (int i = 0; i < 5; i++)
        glPixelTransferf(one[i], 1);
    for (int i = 0; i < 9; i++)
        glPixelTransferf(zero[i], 0);
    glReadPixels(x, y, w, h, format, type, dst);
    glPopAttrib();
}
static void read_all(void) { read_plain(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, px); }
static const unsigned char *at(int x, int y) { return px + 4 * (y * W + x); }
static void clear_black(void) {
    glClearColor(0, 0, 0, 0);
    glClearDepth(1.0);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
}
static int rgba_is(int x, int y, int r, int g, int b, int a) {
    const unsigned char *p = at(x, y);
    return p[0] == r && p[1] == g && p[2] == b && p[3] == a;
}
static void check_rgba(const char *name, int x, int y, int r, int g, int b, int a) {
    const unsigned char *p = at(x, y);
    check(rgba_is(x, y, r, g, b, a), name, "pixel (%d,%d): expected (%d,%d,%d,%d), got (%d,%d,%d,%d)", x, y, r, g, b,
          a, p[0], p[1], p[2], p[3]);
}
static void check_vec(const char *name, GLenum pname, int n, const float *e, double tol) {
    float v[4] = {-99, -99, -99, -99};
    glGetFloatv(pname, v);
    int ok = 1;
    for (int i = 0; i < n; i++)
        ok &= fabs(v[i] - e[i]) <= tol;
    check(ok, name, "expected (%g,%g,%g,%g), got (%g,%g,%g,%g)", e[0], n > 1 ? e[1] : 0, n > 2 ? e[2] : 0,
          n > 3 ? e[3] : 0, v[0], v[1], v[2], v[3]);
}
static int valid(void) {
    GLboolean b = 7;
    glGetBooleanv(GL_CURRENT_RASTER_POSITION_VALID, &b);
    return b;
}

static void raster_position(void) {
    glColor4f(0.2f, 0.4f, 0.6f, 0.8f);
    glTexCoord4f(1, 2, 3, 4);
    glMatrixMode(GL_TEXTURE);
    glTranslatef(1, 0, 0);
    glMatrixMode(GL_MODELVIEW);
    glRasterPos2f(10, 5);
    const float pos[4] = {10, 5, 0.5f, 1}, col[4] = {0.2f, 0.4f, 0.6f, 0.8f}, tc[4] = {5, 2, 3, 4};
    check_vec("rasterpos position", GL_CURRENT_RASTER_POSITION, 4, pos, 1e-5);
    check_int("rasterpos valid", 1, valid());
    check_vec("rasterpos color", GL_CURRENT_RASTER_COLOR, 4, col, 1e-6);
    check_vec("rasterpos texcoord (texture matrix applied)", GL_CURRENT_RASTER_TEXTURE_COORDS, 4, tc, 1e-6);
    float d = sqrtf(125.0f);
    check_vec("rasterpos distance", GL_CURRENT_RASTER_DISTANCE, 1, &d, 1e-4);
    float idx = 1;
    check_vec("rasterpos index initial", GL_CURRENT_RASTER_INDEX, 1, &idx, 0);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glTexCoord4f(0, 0, 0, 1);
    /* Colors are clamped. */
    glColor4f(2, -1, 0.5f, 1);
    glRasterPos3f(1, 2, 0.5f); /* z_ndc = -0.5 under glOrtho(-1, 1): window z 0.25 */
    const float pos2[4] = {1, 2, 0.25f, 1}, col2[4] = {1, 0, 0.5f, 1};
    check_vec("rasterpos3 position", GL_CURRENT_RASTER_POSITION, 4, pos2, 1e-6);
    check_vec("rasterpos color clamped", GL_CURRENT_RASTER_COLOR, 4, col2, 0);
    /* Integer and vector variants. */
    GLint iv[2] = {7, 9};
    glRasterPos2iv(iv);
    const float pos3[4] = {7, 9, 0.5f, 1};
    check_vec("rasterpos2iv", GL_CURRENT_RASTER_POSITION, 4, pos3, 1e-6);
    glRasterPos4d(8, 8, 0, 2); /* clip (8, 8, 0, 2): ndc (4/16-1...) -> window (4, 4) */
    const float pos4[4] = {4, 4, 0.5f, 2};
    check_vec("rasterpos4d divides by w", GL_CURRENT_RASTER_POSITION, 4, pos4, 1e-5);
    /* Outside the view volume: invalid. */
    glRasterPos2f(40, 5);
    check_int("rasterpos outside x invalid", 0, valid());
    glRasterPos3f(5, 5, 2);
    check_int("rasterpos outside z invalid", 0, valid());
    glRasterPos2f(31.5f, 31.5f);
    check_int("rasterpos inside valid again", 1, valid());
    /* A user clip plane keeping x >= 20. */
    const double plane[4] = {1, 0, 0, -20};
    glClipPlane(GL_CLIP_PLANE0, plane);
    glEnable(GL_CLIP_PLANE0);
    glRasterPos2f(10, 5);
    check_int("rasterpos clipped by user plane", 0, valid());
    glRasterPos2f(25, 5);
    check_int("rasterpos inside user plane", 1, valid());
    glDisable(GL_CLIP_PLANE0);
    /* glWindowPos: window coordinates as given, always valid, z into the depth range. */
    glRasterPos2f(-3, 5);
    glWindowPos2i(3, 4);
    const float wp[4] = {3, 4, 0, 1};
    check_vec("windowpos2i", GL_CURRENT_RASTER_POSITION, 4, wp, 0);
    check_int("windowpos valid", 1, valid());
    glDepthRange(0.2, 0.6);
    glWindowPos3f(-5.5f, 40, 0.5f);
    const float wp2[4] = {-5.5f, 40, 0.4f, 1};
    check_vec("windowpos3f outside window, z in depth range", GL_CURRENT_RASTER_POSITION, 4, wp2, 1e-6);
    check_int("windowpos outside window still valid", 1, valid());
    glDepthRange(0, 1);
    /* Lighting: light 0 (white, from +z), default material, normal +z:
     * 0.2*0.2 (scene ambient) + 0.8 (diffuse) = 0.84, alpha = diffuse alpha 1. */
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glNormal3f(0, 0, 1);
    glColor4f(0, 1, 0, 1); /* ignored without color material */
    glRasterPos2f(5, 5);
    const float lit[4] = {0.84f, 0.84f, 0.84f, 1};
    check_vec("rasterpos lit color", GL_CURRENT_RASTER_COLOR, 4, lit, 1e-5);
    glDisable(GL_LIGHTING);
    /* Secondary color (GL 2.1 query, Mesa answers it). */
    /* Between glBegin/glEnd. */
    drain_errors();
    glBegin(GL_POINTS);
    glRasterPos2f(1, 1);
    glEnd();
    check_error("rasterpos inside begin/end", GL_INVALID_OPERATION);
    glBegin(GL_POINTS);
    glWindowPos2f(1, 1);
    glEnd();
    check_error("windowpos inside begin/end", GL_INVALID_OPERATION);
    glColor4f(1, 1, 1, 1);
}

/* An 8x5 glyph, bottom row first, MSB = leftmost pixel. */
static const unsigned char GLYPH[5] = {0x81, 0x42, 0x24, 0x18, 0xFF};

static int glyph_bit(int i, int j, int lsb) { return (GLYPH[j] >> (lsb ? i : 7 - i)) & 1; }

static void check_glyph(const char *name, int x0, int y0, int lsb, int r, int g, int b) {
    read_all();
    int bad = 0, bx = -1, by = -1, lit = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            int in = x >= x0 && x < x0 + 8 && y >= y0 && y < y0 + 5 && glyph_bit(x - x0, y - y0, lsb);
            int ok = in ? rgba_is(x, y, r, g, b, 255) : rgba_is(x, y, 0, 0, 0, 0);
            lit += in;
            if (!ok && !bad++)
                bx = x, by = y;
        }
    check(bad == 0, name, "%d of %d pixels wrong (first at %d,%d), %d lit expected", bad, W * H, bx, by, lit);
}

static void bitmaps(void) {
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    clear_black();
    glColor3f(1, 0, 0);
    glRasterPos2i(4, 6);
    glBitmap(8, 5, 0, 0, 10, 1, GLYPH);
    check_glyph("bitmap MSB first at (4,6)", 4, 6, 0, 255, 0, 0);
    const float moved[4] = {14, 7, 0.5f, 1};
    check_vec("bitmap advances raster position", GL_CURRENT_RASTER_POSITION, 4, moved, 1e-6);
    /* The color is the raster color, fixed at glRasterPos time. */
    clear_black();
    glColor3f(0, 1, 0);
    glRasterPos2f(10.7f, 3.2f);
    glColor3f(0, 0, 1);
    glBitmap(8, 5, 2.5f, -1.0f, 0, 0, GLYPH); /* floor(10.7-2.5)=8, floor(3.2+1)=4 */
    check_glyph("bitmap origin floor(xr - xo) with raster color", 8, 4, 0, 0, 255, 0);
    /* A raster position a rounding error short of an integer: Mesa takes the floor after
     * adding 1e-4 (measured: 19.9999008 -> 20, 19.999 -> 19; an origin of 0.0002 -> 19), so
     * does softgl (docs/COVERAGE.md "Where the spec leaves latitude"). */
    clear_black();
    glWindowPos2f(19.9999981f, 5.99991f);
    glBitmap(8, 5, 0, 0, 0, 0, GLYPH);
    check_glyph("bitmap at 19.9999981 lands on 20", 20, 6, 0, 0, 0, 255);
    clear_black();
    glWindowPos2f(20.0f, 6.999f);
    glBitmap(8, 5, 0.0002f, 0, 0, 0, GLYPH);
    check_glyph("bitmap at 20 - 0.0002 and 6.999 lands on 19, 6", 19, 6, 0, 0, 0, 255);
    clear_black();
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
    glColor3f(0, 1, 0);
    glRasterPos2i(1, 1);
    glBitmap(8, 5, 0, 0, 0, 0, GLYPH);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
    check_glyph("bitmap LSB first", 1, 1, 1, 0, 255, 0);
    /* Alignment 4: rows of 4 bytes; only the first byte of each row carries the glyph. */
    unsigned char padded[20];
    memset(padded, 0xFF, sizeof padded);
    for (int j = 0; j < 5; j++)
        padded[4 * j] = GLYPH[j];
    clear_black();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glRasterPos2i(20, 20);
    glBitmap(8, 5, 0, 0, 0, 0, padded);
    check_glyph("bitmap alignment 4", 20, 20, 0, 0, 255, 0);
    /* Skip pixels 3 with row length 16 (2 bytes per row at alignment 1): the glyph shifted
     * right by 3 bits across the byte boundary. */
    unsigned char skip[10];
    for (int j = 0; j < 5; j++) {
        skip[2 * j] = GLYPH[j] >> 3;
        skip[2 * j + 1] = (unsigned char)(GLYPH[j] << 5);
    }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 16);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 3);
    clear_black();
    glRasterPos2i(2, 20);
    glBitmap(8, 5, 0, 0, 0, 0, skip);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    check_glyph("bitmap skip pixels and row length", 2, 20, 0, 0, 255, 0);
    /* Partly outside the window: clipped, no crash. */
    clear_black();
    glWindowPos2i(28, 29);
    glBitmap(8, 5, 0, 0, 0, 0, GLYPH);
    read_all();
    int lit = 0, exp = 0;
    for (int y = 29; y < 32; y++)
        for (int x = 28; x < 32; x++) {
            exp += glyph_bit(x - 28, y - 29, 0);
            lit += at(x, y)[1] == 255;
        }
    check_int("bitmap clipped at the window corner", exp, lit);
    /* Invalid raster position: nothing drawn, no advance. */
    clear_black();
    glRasterPos2f(-5, 5);
    glBitmap(8, 5, 0, 0, 100, 0, GLYPH);
    check_int("bitmap with invalid raster pos keeps it invalid", 0, valid());
    glWindowPos2i(3, 3);
    read_all();
    int any = 0;
    for (int i = 0; i < W * H * 4; i++)
        any |= px[i];
    check_int("bitmap with invalid raster pos draws nothing", 0, any);
    /* A 0x0 NULL bitmap moves the raster position (even outside the window). */
    glBitmap(0, 0, 0, 0, 40.5f, -7, NULL);
    const float mv[4] = {43.5f, -4, 0, 1};
    check_vec("empty bitmap moves raster pos", GL_CURRENT_RASTER_POSITION, 4, mv, 1e-6);
    check_int("moved raster pos stays valid", 1, valid());
    /* Depth test with the raster z. */
    clear_black();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glColor3f(1, 1, 1);
    glRasterPos3f(4, 6, 0.0f); /* window z 0.5 */
    glClearDepth(0.3);
    glClear(GL_DEPTH_BUFFER_BIT);
    glBitmap(8, 5, 0, 0, 0, 0, GLYPH);
    read_all();
    check_rgba("bitmap behind the depth buffer is not drawn", 4, 6, 0, 0, 0, 0);
    glClearDepth(0.7);
    glClear(GL_DEPTH_BUFFER_BIT);
    glBitmap(8, 5, 0, 0, 0, 0, GLYPH);
    read_all();
    check_rgba("bitmap in front passes the depth test", 4, 6, 255, 255, 255, 255);
    float z = 0;
    glReadPixels(4, 6, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &z);
    check_near("bitmap writes the raster depth", 0.5, z, 1e-6);
    glReadPixels(5, 6, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &z);
    check_near("bitmap 0 bits leave depth", 0.7, z, 1e-6);
    glDisable(GL_DEPTH_TEST);
    /* Blending with the raster alpha. */
    clear_black();
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glColor4f(1, 1, 1, 0.5f);
    glRasterPos2i(4, 6);
    glBitmap(8, 5, 0, 0, 0, 0, GLYPH);
    glDisable(GL_BLEND);
    read_all();
    /* 0.5 * 0.5 + 0 * 0.5 = 0.25 alpha. */
    check_rgba("bitmap blended with the raster alpha", 4, 6, 128, 128, 128, 64);
    /* State changes between bitmaps, nothing read in between: each bitmap is drawn with the
     * state current when it was issued (consecutive bitmaps share a snapshot only while the
     * state is unchanged). Mesa 22.3 fails the second check: its bitmap cache draws the
     * cached bitmaps with the state of the first. */
    clear_black();
    glColor4f(1, 1, 1, 0.5f);
    glRasterPos2i(2, 6);
    glBitmap(8, 5, 0, 0, 0, 0, GLYPH);
    glEnable(GL_BLEND);
    glRasterPos2i(12, 6);
    glBitmap(8, 5, 0, 0, 0, 0, GLYPH);
    glDisable(GL_BLEND);
    glRasterPos2i(22, 6);
    glBitmap(8, 5, 0, 0, 0, 0, GLYPH);
    read_all();
    check_rgba("bitmap before enabling blending is not blended", 2, 6, 255, 255, 255, 128);
    check_rgba("bitmap after enabling blending is blended", 12, 6, 128, 128, 128, 64);
    check_rgba("bitmap after disabling blending is not blended", 22, 6, 255, 255, 255, 128);
    drain_errors();
    glBitmap(-1, 5, 0, 0, 0, 0, GLYPH);
    check_error("bitmap negative width", GL_INVALID_VALUE);
    glBegin(GL_POINTS);
    glBitmap(8, 5, 0, 0, 0, 0, GLYPH);
    glEnd();
    check_error("bitmap inside begin/end", GL_INVALID_OPERATION);
    glColor4f(1, 1, 1, 1);
}

/* A 5x3 RGBA image with distinct pixels. */
#define IW 5
#define IH 3
static unsigned char IMG[IH][IW][4];
static void make_img(void) {
    for (int j = 0; j < IH; j++)
        for (int i = 0; i < IW; i++) {
            IMG[j][i][0] = (unsigned char)(40 * i + 10);
            IMG[j][i][1] = (unsigned char)(70 * j + 20);
            IMG[j][i][2] = (unsigned char)(13 * i + 50 * j + 1);
            IMG[j][i][3] = 255;
        }
}

/* The group whose zoomed region holds pixel centre c: the region of group k is bounded by
 * r + z k and r + z (k + 1) and includes its lower end (3.6.4); -1 if none. */
static int covering(double r, double z, int n, int p) {
    double c = p + 0.5;
    for (int k = 0; k < n; k++) {
        double a = r + z * k, b = r + z * (k + 1);
        double lo = a < b ? a : b, hi = a < b ? b : a;
        if (c >= lo && c < hi)
            return k;
    }
    return -1;
}

/* The raster position coordinate the image is drawn from: 3.6.4 takes the regions from the
 * raster position itself; Mesa (and softgl, docs/COVERAGE.md "Where the spec leaves latitude")
 * first rounds it to an integer, halves away from zero (measured: 19.5 -> 20, 18.5 -> 19). */
static double pixel_origin(float r) {
    return r >= 0 ? floor(r + 0.5) : ceil(r - 0.5);
}

static void check_zoom(const char *name, float xr, float yr, float zx, float zy) {
    clear_black();
    glPixelZoom(zx, zy);
    glWindowPos2f(xr, yr);
    glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, IMG);
    glPixelZoom(1, 1);
    read_all();
    int bad = 0, covered = 0, bx = -1, by = -1;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            int n = covering(pixel_origin(xr), zx, IW, x), m = covering(pixel_origin(yr), zy, IH, y);
            int ok;
            if (n >= 0 && m >= 0) {
                covered++;
                ok = rgba_is(x, y, IMG[m][n][0], IMG[m][n][1], IMG[m][n][2], 255);
            } else {
                ok = rgba_is(x, y, 0, 0, 0, 0);
            }
            if (!ok && !bad++)
                bx = x, by = y;
        }
    check(bad == 0, name, "%d pixels wrong (first at %d,%d) of %d covered", bad, bx, by, covered);
    printf("  %s: %d pixels covered\n", name, covered);
}

static void one_pixel(const char *name, GLenum format, GLenum type, const void *data, int r, int g, int b, int a) {
    clear_black();
    glWindowPos2i(0, 0);
    glDrawPixels(1, 1, format, type, data);
    read_all();
    check_rgba(name, 0, 0, r, g, b, a);
}

static void draw_pixels(void) {
    make_img();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    check_zoom("drawpixels zoom 1", 2, 2, 1, 1);
    check_zoom("drawpixels zoom 2", 2, 3, 2, 2);
    check_zoom("drawpixels zoom -1", 20, 20, -1, -1);
    check_zoom("drawpixels zoom 1.5 x -2.5", 3, 20, 1.5f, -2.5f);
    check_zoom("drawpixels zoom 1 at halves (rounded up)", 5.5f, 7.5f, 1, 1);
    check_zoom("drawpixels zoom 0.5 x 0.7 at fractional position", 2.3f, 4.6f, 0.5f, 0.7f);
    check_zoom("drawpixels zoom -1.75 x 3.25 at fractional position", 25.5f, 1.25f, -1.75f, 3.25f);
    check_zoom("drawpixels partly outside the window", 29, 30, 1, 1);
    /* A huge zoom is clipped to the window, not allocated. */
    clear_black();
    glPixelZoom(1000.0f, 1000.0f);
    glWindowPos2i(1, 1);
    glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, IMG);
    glPixelZoom(1, 1);
    check_error("huge zoom no error", GL_NO_ERROR);
    read_all();
    check_rgba("huge zoom fills from the first group", 31, 31, IMG[0][0][0], IMG[0][0][1], IMG[0][0][2], 255);
    check_rgba("huge zoom leaves pixels left of the raster pos", 0, 5, 0, 0, 0, 0);
    /* Formats and types, one pixel each. */
    const unsigned char rgb[3] = {200, 100, 50}, bgra[4] = {50, 100, 200, 77}, lum = 128, la[2] = {128, 64};
    one_pixel("drawpixels RGB", GL_RGB, GL_UNSIGNED_BYTE, rgb, 200, 100, 50, 255);
    one_pixel("drawpixels BGR", GL_BGR, GL_UNSIGNED_BYTE, rgb, 50, 100, 200, 255);
    one_pixel("drawpixels BGRA", GL_BGRA, GL_UNSIGNED_BYTE, bgra, 200, 100, 50, 77);
    one_pixel("drawpixels LUMINANCE", GL_LUMINANCE, GL_UNSIGNED_BYTE, &lum, 128, 128, 128, 255);
    one_pixel("drawpixels LUMINANCE_ALPHA", GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, la, 128, 128, 128, 64);
    one_pixel("drawpixels ALPHA", GL_ALPHA, GL_UNSIGNED_BYTE, &lum, 0, 0, 0, 128);
    one_pixel("drawpixels RED", GL_RED, GL_UNSIGNED_BYTE, &lum, 128, 0, 0, 255);
    one_pixel("drawpixels GREEN", GL_GREEN, GL_UNSIGNED_BYTE, &lum, 0, 128, 0, 255);
    one_pixel("drawpixels BLUE", GL_BLUE, GL_UNSIGNED_BYTE, &lum, 0, 0, 128, 255);
    const unsigned short s565 = 0xF81F; /* R 31, G 0, B 31 */
    one_pixel("drawpixels 5_6_5", GL_RGB, GL_UNSIGNED_SHORT_5_6_5, &s565, 255, 0, 255, 255);
    const unsigned short s4444 = 0xF08F; /* R 15, G 0, B 8, A 15: 8/15 = 136 */
    one_pixel("drawpixels 4_4_4_4", GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4, &s4444, 255, 0, 136, 255);
    const unsigned int rev = 0x80402010u; /* 8_8_8_8_REV: R in the low byte */
    one_pixel("drawpixels 8_8_8_8_REV", GL_RGBA, GL_UNSIGNED_INT_8_8_8_8_REV, &rev, 0x10, 0x20, 0x40, 0x80);
    one_pixel("drawpixels 8_8_8_8", GL_RGBA, GL_UNSIGNED_INT_8_8_8_8, &rev, 0x80, 0x40, 0x20, 0x10);
    const unsigned int r10 = 0xFFC00003u; /* 10_10_10_2: R 1023, G 0, B 0, A 3 */
    one_pixel("drawpixels 10_10_10_2", GL_RGBA, GL_UNSIGNED_INT_10_10_10_2, &r10, 255, 0, 0, 255);
    const float f4[4] = {0.5f, 1.5f, -1.0f, 0.25f}; /* clamped; 0.5 -> 127.5 -> 128 (ties even) */
    one_pixel("drawpixels FLOAT clamped", GL_RGBA, GL_FLOAT, f4, 128, 255, 0, 64);
    const signed char b4[4] = {127, -128, 0, 63}; /* (2c+1)/255: 1, <0 -> 0, 1/255, 127/255 */
    one_pixel("drawpixels BYTE", GL_RGBA, GL_BYTE, b4, 255, 0, 1, 127);
    const unsigned short us4[4] = {65535, 0, 32896, 257};
    one_pixel("drawpixels UNSIGNED_SHORT", GL_RGBA, GL_UNSIGNED_SHORT, us4, 255, 0, 128, 1);
    /* Row length and skips. */
    glPixelStorei(GL_UNPACK_ROW_LENGTH, IW);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 2);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 1);
    one_pixel("drawpixels skip pixels/rows", GL_RGBA, GL_UNSIGNED_BYTE, IMG, IMG[1][2][0], IMG[1][2][1], IMG[1][2][2],
              255);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    /* Color images take the raster depth. */
    clear_black();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glRasterPos3f(0, 0, 0); /* window z 0.5 */
    glClearDepth(0.4);
    glClear(GL_DEPTH_BUFFER_BIT);
    glDrawPixels(1, 1, GL_RGB, GL_UNSIGNED_BYTE, rgb);
    read_all();
    check_rgba("drawpixels color fails the depth test at raster z", 0, 0, 0, 0, 0, 0);
    glDepthFunc(GL_GREATER);
    glDrawPixels(1, 1, GL_RGB, GL_UNSIGNED_BYTE, rgb);
    read_all();
    check_rgba("drawpixels color passes GL_GREATER", 0, 0, 200, 100, 50, 255);
    /* Depth images: depth from the image, color from the raster position. */
    clear_black();
    glDepthFunc(GL_ALWAYS);
    glColor4f(0, 0, 1, 1);
    glRasterPos2i(3, 3);
    const float dz[2] = {0.25f, 0.75f};
    glDrawPixels(2, 1, GL_DEPTH_COMPONENT, GL_FLOAT, dz);
    float z[2] = {0, 0};
    glReadPixels(3, 3, 2, 1, GL_DEPTH_COMPONENT, GL_FLOAT, z);
    check_near("drawpixels depth 0", 0.25, z[0], 1e-6);
    check_near("drawpixels depth 1", 0.75, z[1], 1e-6);
    read_all();
    check_rgba("drawpixels depth writes the raster color", 4, 3, 0, 0, 255, 255);
    glDepthFunc(GL_LESS);
    const unsigned short dz16[2] = {0x8000, 0x2000}; /* 0.500008, 0.125002: only the second is < 0.25 */
    glColor4f(1, 0, 0, 1);
    glRasterPos2i(3, 3);
    glDrawPixels(2, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, dz16);
    read_all();
    check_rgba("drawpixels depth test per pixel (fail)", 3, 3, 0, 0, 255, 255);
    check_rgba("drawpixels depth test per pixel (pass)", 4, 3, 255, 0, 0, 255);
    glDisable(GL_DEPTH_TEST);
    glClearDepth(1.0);
    glClear(GL_DEPTH_BUFFER_BIT);
    glDrawPixels(2, 1, GL_DEPTH_COMPONENT, GL_FLOAT, dz);
    glReadPixels(3, 3, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, z);
    check_near("drawpixels depth with the test disabled leaves depth", 1.0, z[0], 0);
    /* Stencil images: written through the write mask, whatever the stencil test. */
    clear_black();
    const unsigned char st[3] = {5, 200, 0x3C};
    glStencilMask(0x0F);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_NEVER, 0, 0xFF);
    glWindowPos2i(6, 7);
    glDrawPixels(3, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, st);
    glDisable(GL_STENCIL_TEST);
    glStencilMask(0xFF);
    unsigned char sv[3] = {0, 0, 0};
    glReadPixels(6, 7, 3, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, sv);
    check_int("drawpixels stencil 0", 5, sv[0]);
    check_int("drawpixels stencil 1 masked", 200 & 0x0F, sv[1]);
    check_int("drawpixels stencil 2 masked", 0x3C & 0x0F, sv[2]);
    read_all();
    check_rgba("drawpixels stencil leaves color", 6, 7, 0, 0, 0, 0);
    /* Stencil from a GL_BITMAP image: bits 1 0 1 1. (llvmpipe loops forever on this call,
     * printing "Unsupported format/type", so it is skipped there.) */
    const char *renderer = (const char *)glGetString(GL_RENDERER);
    if (renderer && strstr(renderer, "llvmpipe")) {
        printf("  skipped on llvmpipe: drawpixels stencil from GL_BITMAP\n");
    } else {
        const unsigned char sb = 0xB0;
        glWindowPos2i(0, 0);
        glDrawPixels(4, 1, GL_STENCIL_INDEX, GL_BITMAP, &sb);
        unsigned char s4[4];
        glReadPixels(0, 0, 4, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s4);
        check(s4[0] == 1 && s4[1] == 0 && s4[2] == 1 && s4[3] == 1, "drawpixels stencil from GL_BITMAP",
              "expected 1 0 1 1, got %d %d %d %d", s4[0], s4[1], s4[2], s4[3]);
    }
    /* Invalid raster position: nothing. */
    clear_black();
    glRasterPos2f(-1, -1);
    glDrawPixels(IW, IH, GL_RGBA, GL_UNSIGNED_BYTE, IMG);
    read_all();
    int any = 0;
    for (int i = 0; i < W * H * 4; i++)
        any |= px[i];
    check_int("drawpixels at an invalid raster pos draws nothing", 0, any);
    /* Errors. */
    drain_errors();
    glWindowPos2i(0, 0);
    glDrawPixels(-1, 1, GL_RGBA, GL_UNSIGNED_BYTE, IMG);
    check_error("drawpixels negative width", GL_INVALID_VALUE);
    glDrawPixels(1, 1, GL_RGBA, GL_BITMAP, IMG);
    check_error("drawpixels RGBA/BITMAP", GL_INVALID_ENUM);
    glDrawPixels(1, 1, GL_INTENSITY, GL_UNSIGNED_BYTE, IMG);
    check_error("drawpixels bad format", GL_INVALID_ENUM);
    glDrawPixels(1, 1, GL_RGBA, GL_DOUBLE, IMG);
    check_error("drawpixels bad type", GL_INVALID_ENUM);
    glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, IMG);
    check_error("drawpixels RGBA with 5_6_5", GL_INVALID_OPERATION);
    glBegin(GL_POINTS);
    glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, IMG);
    glEnd();
    check_error("drawpixels inside begin/end", GL_INVALID_OPERATION);
    glColor4f(1, 1, 1, 1);
}

static void copy_pixels(void) {
    /* An 8x8 image with distinct pixels at (0, 0). */
    static unsigned char src[8][8][4];
    for (int j = 0; j < 8; j++)
        for (int i = 0; i < 8; i++) {
            src[j][i][0] = (unsigned char)(30 * i + 5);
            src[j][i][1] = (unsigned char)(30 * j + 7);
            src[j][i][2] = (unsigned char)(i * j);
            src[j][i][3] = 255;
        }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    clear_black();
    glWindowPos2i(0, 0);
    glDrawPixels(8, 8, GL_RGBA, GL_UNSIGNED_BYTE, src);
    /* Copy onto itself shifted by (2, 3): overlapping, must read the source first. */
    glWindowPos2i(2, 3);
    glCopyPixels(0, 0, 8, 8, GL_COLOR);
    read_all();
    int bad = 0;
    for (int y = 0; y < 12; y++)
        for (int x = 0; x < 12; x++) {
            const unsigned char *e;
            if (x >= 2 && x < 10 && y >= 3 && y < 11)
                e = src[y - 3][x - 2];
            else if (x < 8 && y < 8)
                e = src[y][x];
            else {
                static const unsigned char z[4] = {0, 0, 0, 0};
                e = z;
            }
            bad += !rgba_is(x, y, e[0], e[1], e[2], e[3]);
        }
    check_int("copypixels overlapping up-right", 0, bad);
    /* The other direction: copy (2, 3)..(10, 11) down-left onto (0, 0). */
    clear_black();
    glWindowPos2i(2, 3);
    glDrawPixels(8, 8, GL_RGBA, GL_UNSIGNED_BYTE, src);
    glWindowPos2i(0, 0);
    glCopyPixels(2, 3, 8, 8, GL_COLOR);
    read_all();
    bad = 0;
    for (int y = 0; y < 8; y++)
        for (int x = 0; x < 8; x++)
            bad += !rgba_is(x, y, src[y][x][0], src[y][x][1], src[y][x][2], 255);
    check_int("copypixels overlapping down-left", 0, bad);
    /* Zoom -1 in x mirrors. */
    clear_black();
    glWindowPos2i(0, 0);
    glDrawPixels(8, 8, GL_RGBA, GL_UNSIGNED_BYTE, src);
    glPixelZoom(-1, 1);
    glWindowPos2i(24, 10);
    glCopyPixels(0, 0, 8, 8, GL_COLOR);
    glPixelZoom(1, 1);
    read_all();
    bad = 0;
    for (int y = 0; y < 8; y++)
        for (int x = 0; x < 8; x++)
            bad += !rgba_is(23 - x, 10 + y, src[y][x][0], src[y][x][1], src[y][x][2], 255);
    check_int("copypixels mirrored with zoom -1", 0, bad);
    /* Depth copy (depth test on, ALWAYS) and stencil copy. */
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    const float dz[2] = {0.125f, 0.625f};
    glWindowPos2i(0, 20);
    glDrawPixels(2, 1, GL_DEPTH_COMPONENT, GL_FLOAT, dz);
    glWindowPos2i(5, 21);
    glCopyPixels(0, 20, 2, 1, GL_DEPTH);
    float z[2];
    glReadPixels(5, 21, 2, 1, GL_DEPTH_COMPONENT, GL_FLOAT, z);
    check(fabs(z[0] - 0.125) < 1e-6 && fabs(z[1] - 0.625) < 1e-6, "copypixels depth", "expected 0.125 0.625, got %g %g",
          z[0], z[1]);
    glDisable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    const unsigned char st[2] = {9, 77};
    glWindowPos2i(0, 25);
    glDrawPixels(2, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, st);
    glWindowPos2i(1, 25); /* overlapping */
    glCopyPixels(0, 25, 2, 1, GL_STENCIL);
    unsigned char sv[3];
    glReadPixels(0, 25, 3, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, sv);
    check(sv[0] == 9 && sv[1] == 9 && sv[2] == 77, "copypixels stencil overlapping", "expected 9 9 77, got %d %d %d",
          sv[0], sv[1], sv[2]);
    drain_errors();
    glCopyPixels(0, 0, 1, 1, GL_RGBA);
    check_error("copypixels bad type", GL_INVALID_ENUM);
    glCopyPixels(0, 0, -1, 1, GL_COLOR);
    check_error("copypixels negative size", GL_INVALID_VALUE);
}

static void transfer(void) {
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    const unsigned char p[4] = {200, 100, 50, 255};
    /* Scale and bias: R 200*0.5 = 100; G 100/255 + 0.25 = 0.642 -> 163.75 -> 164. */
    glPixelTransferf(GL_RED_SCALE, 0.5f);
    glPixelTransferf(GL_GREEN_BIAS, 0.25f);
    glPixelTransferi(GL_ALPHA_SCALE, 0);
    one_pixel("transfer scale/bias", GL_RGBA, GL_UNSIGNED_BYTE, p, 100, 164, 50, 0);
    float v = 0;
    glGetFloatv(GL_RED_SCALE, &v);
    check_near("query RED_SCALE", 0.5, v, 0);
    glGetFloatv(GL_GREEN_BIAS, &v);
    check_near("query GREEN_BIAS", 0.25, v, 0);
    /* Push/pop GL_PIXEL_MODE_BIT. */
    glPixelZoom(2, 3);
    glPushAttrib(GL_PIXEL_MODE_BIT);
    glPixelTransferf(GL_RED_SCALE, 4);
    glPixelZoom(1, 1);
    glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
    glPopAttrib();
    glGetFloatv(GL_RED_SCALE, &v);
    check_near("pop restores RED_SCALE", 0.5, v, 0);
    glGetFloatv(GL_ZOOM_Y, &v);
    check_near("pop restores ZOOM_Y", 3, v, 0);
    GLboolean mc = 9;
    glGetBooleanv(GL_MAP_COLOR, &mc);
    check_int("pop restores MAP_COLOR", 0, mc);
    glPixelZoom(1, 1);
    glPixelTransferf(GL_RED_SCALE, 1);
    glPixelTransferf(GL_GREEN_BIAS, 0);
    glPixelTransferf(GL_ALPHA_SCALE, 1);
    /* Color maps: R_TO_R {1, 0} (index round(c)), A_TO_A of 4 entries. */
    const float rr[2] = {1, 0}, aa[4] = {0, 0.25f, 0.5f, 1};
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 2, rr);
    glPixelMapfv(GL_PIXEL_MAP_A_TO_A, 4, aa);
    glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
    /* R 200/255 -> entry 1 = 0; G, B through the initial 1-entry maps: 0; A 1 -> entry 3. */
    one_pixel("transfer MAP_COLOR", GL_RGBA, GL_UNSIGNED_BYTE, p, 0, 0, 0, 255);
    const unsigned char q[4] = {60, 0, 0, 100}; /* R 0.235 -> entry 0 = 1; A 0.392*3 = 1.18 -> entry 1 */
    one_pixel("transfer MAP_COLOR low values", GL_RGBA, GL_UNSIGNED_BYTE, q, 255, 0, 0, 64);
    glPixelTransferi(GL_MAP_COLOR, GL_FALSE);
    GLint size = 0;
    glGetIntegerv(GL_PIXEL_MAP_A_TO_A_SIZE, &size);
    check_int("A_TO_A size", 4, size);
    glGetIntegerv(GL_PIXEL_MAP_G_TO_G_SIZE, &size);
    check_int("G_TO_G initial size", 1, size);
    glGetIntegerv(GL_MAX_PIXEL_MAP_TABLE, &size);
    check_true("MAX_PIXEL_MAP_TABLE >= 32", size >= 32, ">= 32");
    float got[4] = {0};
    glGetPixelMapfv(GL_PIXEL_MAP_A_TO_A, got);
    check(got[0] == 0 && got[1] == 0.25f && got[2] == 0.5f && got[3] == 1, "getpixelmapfv", "got %g %g %g %g", got[0],
          got[1], got[2], got[3]);
    GLushort gus[4];
    glGetPixelMapusv(GL_PIXEL_MAP_A_TO_A, gus);
    check(gus[1] == 16384 && gus[3] == 65535, "getpixelmapusv", "got %d %d", gus[1], gus[3]);
    const GLuint ui[2] = {0xFFFFFFFFu, 0};
    glPixelMapuiv(GL_PIXEL_MAP_B_TO_B, 2, ui);
    glGetPixelMapfv(GL_PIXEL_MAP_B_TO_B, got);
    check(got[0] == 1 && got[1] == 0, "pixelmapuiv color normalized", "got %g %g", got[0], got[1]);
    /* Color index images through the I_TO_* maps, with index offset. */
    const float ir[2] = {0, 1}, ig[2] = {0, 0.5f}, ib[2] = {1, 0}, ia[2] = {1, 1};
    glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 2, ir);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_G, 2, ig);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_B, 2, ib);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_A, 2, ia);
    const unsigned char ci[1] = {1};
    one_pixel("color index through I_TO_RGBA", GL_COLOR_INDEX, GL_UNSIGNED_BYTE, ci, 255, 128, 0, 255);
    const unsigned char c0[1] = {2}; /* 2 + offset 1 = 3, masked to the 2-entry map: 1 */
    glPixelTransferi(GL_INDEX_OFFSET, 1);
    one_pixel("color index offset and mask", GL_COLOR_INDEX, GL_UNSIGNED_BYTE, c0, 255, 128, 0, 255);
    glPixelTransferi(GL_INDEX_OFFSET, 0);
    /* Stencil: shift 1, S_TO_S map. */
    const GLushort ss[4] = {10, 20, 30, 40};
    glPixelMapusv(GL_PIXEL_MAP_S_TO_S, 4, ss);
    GLuint gsu[4];
    glGetPixelMapuiv(GL_PIXEL_MAP_S_TO_S, gsu);
    check(gsu[2] == 30, "getpixelmapuiv S_TO_S", "got %u", gsu[2]);
    glPixelTransferi(GL_INDEX_SHIFT, 1);
    glPixelTransferi(GL_MAP_STENCIL, GL_TRUE);
    const unsigned char sidx[2] = {1, 3}; /* <<1: 2, 6 -> & 3: 2, 2 -> 30, 30 */
    glWindowPos2i(0, 0);
    glDrawPixels(2, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, sidx);
    glPixelTransferi(GL_MAP_STENCIL, GL_FALSE);
    unsigned char sv[2];
    read_plain(0, 0, 2, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, sv);
    check(sv[0] == 30 && sv[1] == 30, "stencil shift + S_TO_S", "expected 30 30, got %d %d", sv[0], sv[1]);
    glPixelTransferi(GL_INDEX_SHIFT, -1);
    const unsigned char s7 = 7; /* >>1 = 3 */
    glDrawPixels(1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &s7);
    read_plain(0, 0, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, sv);
    check_int("stencil negative shift", 3, sv[0]);
    glPixelTransferi(GL_INDEX_SHIFT, 0);
    /* Depth scale and bias: 0.25 * 0.5 + 0.1. */
    glPixelTransferf(GL_DEPTH_SCALE, 0.5f);
    glPixelTransferf(GL_DEPTH_BIAS, 0.1f);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    const float d = 0.25f;
    glDrawPixels(1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &d);
    float z = 0;
    read_plain(0, 0, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &z);
    glPixelTransferf(GL_DEPTH_SCALE, 1);
    glPixelTransferf(GL_DEPTH_BIAS, 0);
    glDisable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    check_near("depth scale/bias", 0.225, z, 1e-6);
    /* CopyPixels applies transfer: copy with RED_SCALE 0.5. */
    clear_black();
    glWindowPos2i(0, 0);
    glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
    glPixelTransferf(GL_RED_SCALE, 0.5f);
    glWindowPos2i(1, 0);
    glCopyPixels(0, 0, 1, 1, GL_COLOR);
    glPixelTransferf(GL_RED_SCALE, 1);
    read_all();
    check_rgba("copypixels applies scale", 1, 0, 100, 100, 50, 255);
    /* glReadPixels applies transfer: (200,100,50,255) read with RED_SCALE 0.5, stencil with
     * offset 3, depth with bias 0.25. */
    glPixelTransferf(GL_RED_SCALE, 0.5f);
    unsigned char rp[4] = {0, 0, 0, 0};
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, rp);
    glPixelTransferf(GL_RED_SCALE, 1);
    check(rp[0] == 100 && rp[1] == 100 && rp[2] == 50 && rp[3] == 255, "readpixels applies scale",
          "expected 100 100 50 255, got %d %d %d %d", rp[0], rp[1], rp[2], rp[3]);
    glClearStencil(4);
    glClearDepth(0.5);
    glClear(GL_STENCIL_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPixelTransferi(GL_INDEX_OFFSET, 3);
    glPixelTransferf(GL_DEPTH_BIAS, 0.25f);
    unsigned char rs = 0;
    float rz = 0;
    glReadPixels(0, 0, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &rs);
    glReadPixels(0, 0, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &rz);
    glPixelTransferi(GL_INDEX_OFFSET, 0);
    glPixelTransferf(GL_DEPTH_BIAS, 0);
    check_int("readpixels stencil offset", 7, rs);
    check_near("readpixels depth bias", 0.75, rz, 1e-6);
    glClearStencil(0);
    glClearDepth(1);
    /* Texture uploads apply transfer: RED_BIAS 0.2 -> 51; glCopyTexImage with GREEN_SCALE 0. */
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    const unsigned char tp[4] = {0, 100, 50, 255};
    glPixelTransferf(GL_RED_BIAS, 0.2f);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, tp);
    glPixelTransferf(GL_RED_BIAS, 0);
    unsigned char tg[4] = {0, 0, 0, 0};
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, tg);
    check(tg[0] == 51 && tg[1] == 100 && tg[2] == 50 && tg[3] == 255, "teximage applies bias",
          "expected 51 100 50 255, got %d %d %d %d", tg[0], tg[1], tg[2], tg[3]);
    glPixelTransferf(GL_BLUE_SCALE, 2);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, tp);
    glPixelTransferf(GL_BLUE_SCALE, 1);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, tg);
    check(tg[0] == 0 && tg[1] == 100 && tg[2] == 100 && tg[3] == 255, "texsubimage applies scale",
          "expected 0 100 100 255, got %d %d %d %d", tg[0], tg[1], tg[2], tg[3]);
    glPixelTransferf(GL_GREEN_SCALE, 0);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 1, 1, 0); /* pixel (200,100,50,255) */
    glPixelTransferf(GL_GREEN_SCALE, 1);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, tg);
    check(tg[0] == 200 && tg[1] == 0 && tg[2] == 50 && tg[3] == 255, "copyteximage applies scale",
          "expected 200 0 50 255, got %d %d %d %d", tg[0], tg[1], tg[2], tg[3]);
    glDeleteTextures(1, &tex);
    /* Errors. */
    drain_errors();
    const float three[3] = {0, 0, 0};
    glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 3, three);
    check_error("pixelmap I_TO_R size 3 (not a power of two)", GL_INVALID_VALUE);
    glPixelMapfv(GL_PIXEL_MAP_S_TO_S, 3, three);
    check_error("pixelmap S_TO_S size 3", GL_INVALID_VALUE);
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 3, three);
    check_error("pixelmap R_TO_R size 3 is fine", GL_NO_ERROR);
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 0, three);
    check_error("pixelmap size 0", GL_INVALID_VALUE);
    glGetIntegerv(GL_MAX_PIXEL_MAP_TABLE, &size);
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, size + 1, three);
    check_error("pixelmap size max + 1", GL_INVALID_VALUE);
    glPixelMapfv(GL_TEXTURE_2D, 1, three);
    check_error("pixelmap bad map", GL_INVALID_ENUM);
    glGetPixelMapfv(GL_TEXTURE_2D, got);
    check_error("getpixelmap bad map", GL_INVALID_ENUM);
    glPixelTransferf(GL_TEXTURE_2D, 1);
    check_error("pixeltransfer bad pname", GL_INVALID_ENUM);
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 1, three);
}

static void lists(void) {
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    unsigned char glyph[5], img[4] = {10, 20, 30, 255};
    memcpy(glyph, GLYPH, 5);
    GLuint l = glGenLists(2);
    glNewList(l, GL_COMPILE);
    glColor3f(0, 1, 0);
    glRasterPos2i(4, 6);
    glBitmap(8, 5, 0, 0, 3, 0, glyph);
    glEndList();
    glNewList(l + 1, GL_COMPILE);
    glWindowPos2i(30, 30);
    glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glEndList();
    /* The data was copied at compile time, unpacked with the state of then. */
    memset(glyph, 0, 5);
    img[0] = 99;
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
    clear_black();
    glCallList(l);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
    check_glyph("display list bitmap", 4, 6, 0, 0, 255, 0);
    const float moved[4] = {7, 6, 0.5f, 1};
    check_vec("display list bitmap moves", GL_CURRENT_RASTER_POSITION, 4, moved, 1e-6);
    glCallList(l + 1);
    read_all();
    check_rgba("display list drawpixels", 30, 30, 10, 20, 30, 255);
    const float after[4] = {31, 30, 0, 1};
    glWindowPos2i(30, 30);
    glBitmap(0, 0, 0, 0, 1, 0, NULL);
    check_vec("bitmap move after list", GL_CURRENT_RASTER_POSITION, 4, after, 0);
    glDeleteLists(l, 2);
}

int main(void) {
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, fb, GL_UNSIGNED_BYTE, W, H)) {
        printf("FAIL context\n");
        return 1;
    }
    pixel_ortho(W, H);
    glDisable(GL_DITHER);
    raster_position();
    bitmaps();
    draw_pixels();
    copy_pixels();
    transfer();
    lists();
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(ctx);
    /* Without depth and stencil buffers. */
    static unsigned char small[4 * 4 * 4];
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    if (ctx && OSMesaMakeCurrent(ctx, small, GL_UNSIGNED_BYTE, 4, 4)) {
        const float d = 0.5f;
        glWindowPos2i(0, 0);
        drain_errors();
        glDrawPixels(1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &d);
        check_error("drawpixels depth without depth buffer", GL_INVALID_OPERATION);
        glDrawPixels(1, 1, GL_STENCIL_INDEX, GL_FLOAT, &d);
        check_error("drawpixels stencil without stencil buffer", GL_INVALID_OPERATION);
        glCopyPixels(0, 0, 1, 1, GL_DEPTH);
        check_error("copypixels depth without depth buffer", GL_INVALID_OPERATION);
        glCopyPixels(0, 0, 1, 1, GL_STENCIL);
        check_error("copypixels stencil without stencil buffer", GL_INVALID_OPERATION);
        OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
        OSMesaDestroyContext(ctx);
    }
    return api_done();
}
