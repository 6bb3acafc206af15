/* EXT_texture_sRGB: the internal formats and what GL_TEXTURE_INTERNAL_FORMAT and the size
 * queries report for them (Mesa 22.3's values, measured with OSMesa), proxies, the S3TC ones'
 * target errors, glGetTexImage returning the stored (encoded) values, and sampling: each
 * texel's R, G, B (L) decoded by the spec's transfer function before filtering, alpha linear.
 * Expected values are computed here from the spec's formula in double precision:
 * c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055)^2.4. Through GL_REPLACE into an RGBA8
 * buffer a decoded value must land within 1 of round(255 * decode(c)) (one rounding of the
 * framebuffer plus the implementation's decode precision). */
#define GL_GLEXT_PROTOTYPES
#include "check.h"
#include <GL/glext.h>
#include <math.h>

static double dec(int v) {
    double c = v / 255.0;
    return c <= 0.04045 ? c / 12.92 : pow((c + 0.055) / 1.055, 2.4);
}
static double enc(double l) { return l <= 0.0031308 ? l * 12.92 : 1.055 * pow(l, 1 / 2.4) - 0.055; }
static int to8(double x) { return (int)floor(x * 255.0 + 0.5); }

static GLint level_param(GLenum target, int level, GLenum pname) {
    GLint v = -1;
    glGetTexLevelParameteriv(target, level, pname, &v);
    return v;
}

static unsigned char fb[32 * 32 * 4];

/* Draw the bound 2D texture over a w x 1 viewport with texcoords 0..1 (pixel i samples at
 * s = (i + 0.5) / w, t = 0.5) through GL_REPLACE and read the row. */
static void draw_row(int w, unsigned char *out) {
    glViewport(0, 0, w, 1);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0), glVertex2f(-1, -1);
    glTexCoord2f(1, 0), glVertex2f(1, -1);
    glTexCoord2f(1, 1), glVertex2f(1, 1);
    glTexCoord2f(0, 1), glVertex2f(-1, 1);
    glEnd();
    glDisable(GL_TEXTURE_2D);
    glReadPixels(0, 0, w, 1, GL_RGBA, GL_UNSIGNED_BYTE, out);
}

static void near_px(const char *name, const unsigned char *p, const int want[4], int tol) {
    int ok = 1;
    for (int c = 0; c < 4; c++) ok &= abs(p[c] - want[c]) <= tol;
    check(ok, name, "expected (%d,%d,%d,%d) +-%d, got (%d,%d,%d,%d)", want[0], want[1], want[2], want[3], tol, p[0],
          p[1], p[2], p[3]);
}

int main(void) {
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, fb, GL_UNSIGNED_BYTE, 32, 32)) return 2;
    const char *ext = (const char *)glGetString(GL_EXTENSIONS);
    check_true("GL_EXT_texture_sRGB listed", strstr(ext, "GL_EXT_texture_sRGB ") != NULL, "listed");

    /* Queries: (internal format, reported internal format, R G B A L sizes, compressed). */
    static const struct {
        GLenum f, rep;
        int r, g, b, a, l, comp;
    } Q[] = {
        {GL_SRGB_EXT, GL_SRGB_EXT, 8, 8, 8, 0, 0, 0},
        {GL_SRGB8_EXT, GL_SRGB8_EXT, 8, 8, 8, 0, 0, 0},
        {GL_SRGB_ALPHA_EXT, GL_SRGB_ALPHA_EXT, 8, 8, 8, 8, 0, 0},
        {GL_SRGB8_ALPHA8_EXT, GL_SRGB8_ALPHA8_EXT, 8, 8, 8, 8, 0, 0},
        {GL_SLUMINANCE_ALPHA_EXT, GL_SLUMINANCE_ALPHA_EXT, 0, 0, 0, 8, 8, 0},
        {GL_SLUMINANCE8_ALPHA8_EXT, GL_SLUMINANCE8_ALPHA8_EXT, 0, 0, 0, 8, 8, 0},
        {GL_SLUMINANCE_EXT, GL_SLUMINANCE_EXT, 0, 0, 0, 0, 8, 0},
        {GL_SLUMINANCE8_EXT, GL_SLUMINANCE8_EXT, 0, 0, 0, 0, 8, 0},
        /* Generic: the sRGB S3TC formats Mesa picks in 2D; the sluminance ones stay
         * uncompressed and report their base format. Mesa picks DXT3 for
         * COMPRESSED_SRGB_ALPHA (DXT5 for the linear COMPRESSED_RGBA). */
        {GL_COMPRESSED_SRGB_EXT, GL_COMPRESSED_SRGB_S3TC_DXT1_EXT, 4, 4, 4, 0, 0, 1},
        {GL_COMPRESSED_SRGB_ALPHA_EXT, GL_COMPRESSED_SRGB_ALPHA_S3TC_DXT3_EXT, 4, 4, 4, 4, 0, 1},
        {GL_COMPRESSED_SLUMINANCE_EXT, GL_LUMINANCE, 0, 0, 0, 0, 8, 0},
        {GL_COMPRESSED_SLUMINANCE_ALPHA_EXT, GL_LUMINANCE_ALPHA, 0, 0, 0, 8, 8, 0},
        {GL_COMPRESSED_SRGB_S3TC_DXT1_EXT, GL_COMPRESSED_SRGB_S3TC_DXT1_EXT, 4, 4, 4, 0, 0, 1},
        {GL_COMPRESSED_SRGB_ALPHA_S3TC_DXT1_EXT, GL_COMPRESSED_SRGB_ALPHA_S3TC_DXT1_EXT, 4, 4, 4, 4, 0, 1},
        {GL_COMPRESSED_SRGB_ALPHA_S3TC_DXT3_EXT, GL_COMPRESSED_SRGB_ALPHA_S3TC_DXT3_EXT, 4, 4, 4, 4, 0, 1},
        {GL_COMPRESSED_SRGB_ALPHA_S3TC_DXT5_EXT, GL_COMPRESSED_SRGB_ALPHA_S3TC_DXT5_EXT, 4, 4, 4, 4, 0, 1},
    };
    static unsigned char px[8 * 8 * 4];
    memset(px, 100, sizeof px);
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    for (unsigned i = 0; i < sizeof Q / sizeof *Q; i++) {
        for (int proxy = 0; proxy < 2; proxy++) {
            GLenum t = proxy ? GL_PROXY_TEXTURE_2D : GL_TEXTURE_2D;
            glTexImage2D(t, 0, Q[i].f, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
            const char *w = proxy ? "proxy" : "2D";
            check_error(N("%s %#x accepted", w, Q[i].f), GL_NO_ERROR);
            check_hex(N("%s %#x INTERNAL_FORMAT", w, Q[i].f), Q[i].rep, level_param(t, 0, GL_TEXTURE_INTERNAL_FORMAT));
            int got[6] = {level_param(t, 0, GL_TEXTURE_RED_SIZE),       level_param(t, 0, GL_TEXTURE_GREEN_SIZE),
                          level_param(t, 0, GL_TEXTURE_BLUE_SIZE),      level_param(t, 0, GL_TEXTURE_ALPHA_SIZE),
                          level_param(t, 0, GL_TEXTURE_LUMINANCE_SIZE), level_param(t, 0, GL_TEXTURE_COMPRESSED)};
            int want[6] = {Q[i].r, Q[i].g, Q[i].b, Q[i].a, Q[i].l, Q[i].comp};
            check(memcmp(got, want, sizeof got) == 0, N("%s %#x sizes", w, Q[i].f),
                  "expected R%d G%d B%d A%d L%d compressed %d, got R%d G%d B%d A%d L%d compressed %d", want[0],
                  want[1], want[2], want[3], want[4], want[5], got[0], got[1], got[2], got[3], got[4], got[5]);
        }
    }
    /* 1D: the generic sRGB formats are not compressed (Mesa reports the base format). */
    glTexImage1D(GL_TEXTURE_1D, 0, GL_COMPRESSED_SRGB_ALPHA_EXT, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    check_hex("1D COMPRESSED_SRGB_ALPHA reports RGBA", GL_RGBA,
              level_param(GL_TEXTURE_1D, 0, GL_TEXTURE_INTERNAL_FORMAT));
    /* The specific S3TC formats take no 1D or 3D target: GL_INVALID_ENUM, as Mesa. */
    glTexImage1D(GL_TEXTURE_1D, 0, GL_COMPRESSED_SRGB_S3TC_DXT1_EXT, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    check_error("1D sRGB DXT1: INVALID_ENUM", GL_INVALID_ENUM);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_COMPRESSED_SRGB_ALPHA_S3TC_DXT5_EXT, 4, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    check_error("3D sRGB DXT5: INVALID_ENUM", GL_INVALID_ENUM);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_SRGB8_EXT, 8, 8, 0, GL_DEPTH_COMPONENT, GL_FLOAT, px);
    check_error("depth data into SRGB8: INVALID_OPERATION", GL_INVALID_OPERATION);

    /* NEAREST through GL_REPLACE: R, G, B decoded, alpha linear; 10 is below the linear
     * segment's end (0.04045 * 255 = 10.3), 11 above. */
    static const int V[8] = {0, 10, 11, 64, 128, 188, 230, 255};
    unsigned char img[8 * 4], row[8 * 4], back[8 * 4];
    for (int i = 0; i < 8; i++) img[4 * i] = V[i], img[4 * i + 1] = V[7 - i], img[4 * i + 2] = V[(i + 3) % 8],
                                img[4 * i + 3] = V[(i + 5) % 8];
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    static const GLenum F[] = {GL_SRGB8_EXT, GL_SRGB8_ALPHA8_EXT, GL_SLUMINANCE8_EXT, GL_SLUMINANCE8_ALPHA8_EXT,
                               GL_RGBA8};
    for (int k = 0; k < 5; k++) {
        glTexImage2D(GL_TEXTURE_2D, 0, F[k], 8, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
        draw_row(8, row);
        int lum = F[k] == GL_SLUMINANCE8_EXT || F[k] == GL_SLUMINANCE8_ALPHA8_EXT;
        int has_a = F[k] != GL_SRGB8_EXT && F[k] != GL_SLUMINANCE8_EXT;
        for (int i = 0; i < 8; i++) {
            int want[4];
            for (int c = 0; c < 3; c++) {
                int v = img[4 * i + (lum ? 0 : c)];
                want[c] = F[k] == GL_RGBA8 ? v : to8(dec(v));
            }
            want[3] = has_a ? img[4 * i + 3] : 255;
            near_px(N("%#x NEAREST texel %d decoded", F[k], i), row + 4 * i, want, F[k] == GL_RGBA8 ? 0 : 1);
        }
        /* glGetTexImage returns the stored, encoded values. */
        memset(back, 0, sizeof back);
        glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back);
        int same = 1;
        for (int i = 0; i < 8; i++) {
            /* Table 6.1: a luminance image reads back as (L, 0, 0). */
            for (int c = 0; c < 3; c++) same &= back[4 * i + c] == (lum ? (c ? 0 : img[4 * i]) : img[4 * i + c]);
            same &= back[4 * i + 3] == (has_a ? img[4 * i + 3] : 255);
        }
        check_true(N("%#x glGetTexImage returns the encoded values", F[k]), same, "stored unchanged");
    }

    /* LINEAR halfway between two texels: decode, then filter. The filter-then-decode value
     * differs by far more than the tolerance (for R: 128 would decode to 55). */
    static const unsigned char two[8] = {0, 50, 100, 0, 255, 200, 150, 255};
    glTexImage2D(GL_TEXTURE_2D, 0, GL_SRGB8_ALPHA8_EXT, 2, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, two);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    draw_row(1, row); /* s = 0.5: half of each texel */
    int lin[4];
    for (int c = 0; c < 3; c++) lin[c] = to8((dec(two[c]) + dec(two[4 + c])) / 2);
    lin[3] = 128; /* alpha filtered linearly: 127.5 */
    near_px("SRGB8_ALPHA8 LINEAR: decode then filter", row, lin, 2);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);

    /* Mipmap generation of an sRGB_ALPHA image, as Mesa: decode, average, re-encode; alpha
     * averaged linearly. Texels alternate the two colors of `two` along x. */
    unsigned char m[4 * 4 * 4];
    for (int i = 0; i < 16; i++) memcpy(m + 4 * i, two + 4 * (i & 1), 4);
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_SRGB8_ALPHA8_EXT, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, m);
    glGetTexImage(GL_TEXTURE_2D, 1, GL_RGBA, GL_UNSIGNED_BYTE, back);
    int mip[4];
    for (int c = 0; c < 3; c++) mip[c] = to8(enc((dec(two[c]) + dec(two[4 + c])) / 2));
    mip[3] = 128;
    near_px("SRGB8_ALPHA8 generated level 1: decode, average, encode", back, mip, 1);
    glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_FALSE);

    /* A compressed sRGB texture samples decoded: a DXT1 block of one color (both endpoints
     * 0xFFFF is white: decodes to 255 anyway), so use 5:6:5 red = 16 (132 after bit
     * replication), green 0, blue 0. */
    unsigned char blk[8] = {0x00, 0x80, 0x00, 0x80, 0, 0, 0, 0};
    glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_SRGB_S3TC_DXT1_EXT, 4, 4, 0, 8, blk);
    check_error("glCompressedTexImage2D sRGB DXT1", GL_NO_ERROR);
    check_hex("compressed sRGB DXT1 INTERNAL_FORMAT", GL_COMPRESSED_SRGB_S3TC_DXT1_EXT,
              level_param(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    draw_row(4, row);
    int red[4] = {to8(dec(132)), 0, 0, 255};
    near_px("sRGB DXT1 texel decoded", row, red, 1);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back);
    check_int("sRGB DXT1 glGetTexImage: encoded red", 132, back[0]);

    glDeleteTextures(1, &tex);
    check_error("no error at the end", GL_NO_ERROR);
    return api_done();
}
