/* texture_ops: texture environment, upload and object semantics (3.8), one texture unit.
 * All rendering is a 1:1 NEAREST textured quad in pixel ortho, read back with glReadPixels.
 * (env)     every fixed env mode (REPLACE, MODULATE, DECAL, BLEND, ADD) per base format (ALPHA,
 *           LUMINANCE, LUMINANCE_ALPHA, INTENSITY, RGB, RGBA) against tables 3.22/3.23, hand
 *           coded below; texel (200,100,50,150), Cf (60,120,240,180), Cc (30,210,90,70).
 *           DECAL on A/L/LA/I is undefined: reported only. [MUST] +-1 LSB, RGBA.
 * (combine) COMBINE (3.8.13, table 3.24/3.25) REPLACE, MODULATE, ADD, ADD_SIGNED, INTERPOLATE,
 *           SUBTRACT, DOT3_RGB, with TEXTURE/PRIMARY_COLOR/PREVIOUS/CONSTANT sources, all four
 *           operands, RGB_SCALE/ALPHA_SCALE. [MUST] +-1 LSB (+-2 with a scale).
 * (upload)  round trips: RGBA/UBYTE, RGB/UBYTE width 3 with UNPACK_ALIGNMENT 4 padding,
 *           5_6_5, 4_4_4_4, BGRA 1_5_5_5_REV, BGRA 8_8_8_8_REV, 3_3_2, LUMINANCE_ALPHA, FLOAT,
 *           UNSIGNED_SHORT, UNPACK_ROW_LENGTH/SKIP_PIXELS/SKIP_ROWS, glTexSubImage2D.
 *           [MUST] exact for 8-bit sources, +-1 otherwise (x-bit -> 8-bit is round(v*255/max)).
 * (incomplete) min filter with mipmaps and a missing level / default NEAREST_MIPMAP_LINEAR with
 *           only level 0: texturing as if disabled (3.8.10, 3.8.15). [MUST]
 * (errors)  glBindTexture to another target INVALID_OPERATION; glTexImage2D negative size,
 *           border 2, bad internalformat, negative level INVALID_VALUE; bad format/type
 *           INVALID_ENUM; 5_6_5 with RGBA INVALID_OPERATION; glTexSubImage2D out of range
 *           INVALID_VALUE. [MUST]
 * (queries) glGetTexLevelParameter width/height/internal format (and 0 for an undefined level),
 *           glGetTexParameter and glGetTexEnv initial values (table 6.x). [MUST]
 * (delete)  deleting a bound texture reverts the binding to 0, the default texture is used,
 *           glIsTexture is FALSE afterwards. [MUST] */
#include "harness.h"

static unsigned char px[4];

static void read_at(int x, int y) { glReadPixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px); }

static void quad(int x, int y, int w, int h) {
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0), glVertex2i(x, y);
    glTexCoord2f(1, 0), glVertex2i(x + w, y);
    glTexCoord2f(1, 1), glVertex2i(x + w, y + h);
    glTexCoord2f(0, 1), glVertex2i(x, y + h);
    glEnd();
}

static void nearest(void) {
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
}

static int to8(double v) {
    if (v < 0) v = 0;
    if (v > 1) v = 1;
    return (int)floor(v * 255 + 0.5);
}

static int near4(const unsigned char *p, const int *e, int tol) {
    for (int c = 0; c < 4; c++)
        if (abs(p[c] - e[c]) > tol) return 0;
    return 1;
}

/* ------------------------------------------------------------------ env tables */

static const double T[4] = {200 / 255.0, 100 / 255.0, 50 / 255.0, 150 / 255.0};
static const double F[4] = {60 / 255.0, 120 / 255.0, 240 / 255.0, 180 / 255.0};
static const double CC[4] = {30 / 255.0, 210 / 255.0, 90 / 255.0, 70 / 255.0};

enum { B_A, B_L, B_LA, B_I, B_RGB, B_RGBA };
static const GLenum base_enum[6] = {GL_ALPHA, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_INTENSITY, GL_RGB, GL_RGBA};
static const char *base_name[6] = {"ALPHA", "LUMINANCE", "LUMINANCE_ALPHA", "INTENSITY", "RGB", "RGBA"};

/* Table 3.22/3.23 (GL 2.1 numbering). Returns 0 if undefined. Ct: RGB texel; Lt = It = R of
 * the uploaded RGBA data (the luminance/intensity conversion takes R, 3.6.4 / table 3.15). */
static int env_expect(GLenum mode, int b, double out[4]) {
    double Ct[3] = {T[0], T[1], T[2]}, At = T[3], Lt = T[0];
    double rgb[3], a;
    int i;
    switch (mode) {
    case GL_REPLACE:
        switch (b) {
        case B_A: for (i = 0; i < 3; i++) rgb[i] = F[i]; a = At; break;
        case B_L: for (i = 0; i < 3; i++) rgb[i] = Lt; a = F[3]; break;
        case B_LA: for (i = 0; i < 3; i++) rgb[i] = Lt; a = At; break;
        case B_I: for (i = 0; i < 3; i++) rgb[i] = Lt; a = Lt; break;
        case B_RGB: for (i = 0; i < 3; i++) rgb[i] = Ct[i]; a = F[3]; break;
        default: for (i = 0; i < 3; i++) rgb[i] = Ct[i]; a = At; break;
        }
        break;
    case GL_MODULATE:
        switch (b) {
        case B_A: for (i = 0; i < 3; i++) rgb[i] = F[i]; a = F[3] * At; break;
        case B_L: for (i = 0; i < 3; i++) rgb[i] = F[i] * Lt; a = F[3]; break;
        case B_LA: for (i = 0; i < 3; i++) rgb[i] = F[i] * Lt; a = F[3] * At; break;
        case B_I: for (i = 0; i < 3; i++) rgb[i] = F[i] * Lt; a = F[3] * Lt; break;
        case B_RGB: for (i = 0; i < 3; i++) rgb[i] = F[i] * Ct[i]; a = F[3]; break;
        default: for (i = 0; i < 3; i++) rgb[i] = F[i] * Ct[i]; a = F[3] * At; break;
        }
        break;
    case GL_DECAL:
        switch (b) {
        case B_RGB: for (i = 0; i < 3; i++) rgb[i] = Ct[i]; a = F[3]; break;
        case B_RGBA: for (i = 0; i < 3; i++) rgb[i] = F[i] * (1 - At) + Ct[i] * At; a = F[3]; break;
        default: return 0;
        }
        break;
    case GL_BLEND:
        switch (b) {
        case B_A: for (i = 0; i < 3; i++) rgb[i] = F[i]; a = F[3] * At; break;
        case B_L: for (i = 0; i < 3; i++) rgb[i] = F[i] * (1 - Lt) + CC[i] * Lt; a = F[3]; break;
        case B_LA: for (i = 0; i < 3; i++) rgb[i] = F[i] * (1 - Lt) + CC[i] * Lt; a = F[3] * At; break;
        case B_I:
            for (i = 0; i < 3; i++) rgb[i] = F[i] * (1 - Lt) + CC[i] * Lt;
            a = F[3] * (1 - Lt) + CC[3] * Lt;
            break;
        case B_RGB: for (i = 0; i < 3; i++) rgb[i] = F[i] * (1 - Ct[i]) + CC[i] * Ct[i]; a = F[3]; break;
        default: for (i = 0; i < 3; i++) rgb[i] = F[i] * (1 - Ct[i]) + CC[i] * Ct[i]; a = F[3] * At; break;
        }
        break;
    default: /* GL_ADD */
        switch (b) {
        case B_A: for (i = 0; i < 3; i++) rgb[i] = F[i]; a = F[3] * At; break;
        case B_L: for (i = 0; i < 3; i++) rgb[i] = F[i] + Lt; a = F[3]; break;
        case B_LA: for (i = 0; i < 3; i++) rgb[i] = F[i] + Lt; a = F[3] * At; break;
        case B_I: for (i = 0; i < 3; i++) rgb[i] = F[i] + Lt; a = F[3] + Lt; break;
        case B_RGB: for (i = 0; i < 3; i++) rgb[i] = F[i] + Ct[i]; a = F[3]; break;
        default: for (i = 0; i < 3; i++) rgb[i] = F[i] + Ct[i]; a = F[3] * At; break;
        }
        break;
    }
    for (i = 0; i < 3; i++) out[i] = rgb[i];
    out[3] = a;
    return 1;
}

static GLuint envtex[6];

static void make_env_textures(void) {
    unsigned char d[2 * 2 * 4];
    for (int i = 0; i < 4; i++) d[4 * i] = 200, d[4 * i + 1] = 100, d[4 * i + 2] = 50, d[4 * i + 3] = 150;
    glGenTextures(6, envtex);
    for (int b = 0; b < 6; b++) {
        glBindTexture(GL_TEXTURE_2D, envtex[b]);
        glTexImage2D(GL_TEXTURE_2D, 0, base_enum[b], 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, d);
        nearest();
    }
}

static void draw_env(GLuint t) {
    hc_reset_state();
    hc_clear(0, 0, 0, 0, 1);
    glBindTexture(GL_TEXTURE_2D, t);
    GLfloat cc[4] = {(float)CC[0], (float)CC[1], (float)CC[2], (float)CC[3]};
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, cc);
    glEnable(GL_TEXTURE_2D);
    glColor4ub(60, 120, 240, 180);
    quad(8, 8, 16, 16);
    glDisable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    read_at(16, 16);
}

static void env_cases(void) {
    const GLenum modes[5] = {GL_REPLACE, GL_MODULATE, GL_DECAL, GL_BLEND, GL_ADD};
    const char *mn[5] = {"REPLACE", "MODULATE", "DECAL", "BLEND", "ADD"};
    for (int m = 0; m < 5; m++)
        for (int b = 0; b < 6; b++) {
            hc_result r;
            hc_res_init(&r, "env-%s-%s", mn[m], base_name[b]);
            glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, modes[m]);
            draw_env(envtex[b]);
            double e[4];
            int defined = env_expect(modes[m], b, e);
            hc_extra(&r, "\"got\":[%d,%d,%d,%d]", px[0], px[1], px[2], px[3]);
            if (defined) {
                int ei[4] = {to8(e[0]), to8(e[1]), to8(e[2]), to8(e[3])};
                hc_extra(&r, "\"expected\":[%d,%d,%d,%d]", ei[0], ei[1], ei[2], ei[3]);
                hc_must(&r, near4(px, ei, 1), "table 3.22/3.23");
            } else {
                hc_extra(&r, "\"note\":\"undefined by the spec, reported only\"");
            }
            hc_no_error(&r);
            report(&r);
        }
}

/* ------------------------------------------------------------------ combine */

typedef struct {
    const char *name;
    GLenum crgb, calpha;
    GLenum srgb[3], orgb[3], salpha[3], oalpha[3];
    float rgb_scale, alpha_scale;
} combine_case;

static void arg(GLenum s, GLenum o, int alpha, double out[3]) {
    const double *v = s == GL_TEXTURE ? T : s == GL_CONSTANT ? CC : F; /* PRIMARY = PREVIOUS = Cf */
    for (int i = 0; i < 3; i++) {
        double x = alpha ? v[3] : v[i];
        if (o == GL_SRC_ALPHA || o == GL_ONE_MINUS_SRC_ALPHA) x = v[3];
        if (o == GL_ONE_MINUS_SRC_COLOR || o == GL_ONE_MINUS_SRC_ALPHA) x = 1 - x;
        out[i] = x;
    }
}

static double combine_fn(GLenum f, const double a[3][3], int i) {
    switch (f) {
    case GL_REPLACE: return a[0][i];
    case GL_MODULATE: return a[0][i] * a[1][i];
    case GL_ADD: return a[0][i] + a[1][i];
    case GL_ADD_SIGNED: return a[0][i] + a[1][i] - 0.5;
    case GL_INTERPOLATE: return a[0][i] * a[2][i] + a[1][i] * (1 - a[2][i]);
    case GL_SUBTRACT: return a[0][i] - a[1][i];
    default: /* DOT3_RGB */
        return 4 * ((a[0][0] - 0.5) * (a[1][0] - 0.5) + (a[0][1] - 0.5) * (a[1][1] - 0.5) +
                    (a[0][2] - 0.5) * (a[1][2] - 0.5));
    }
}

static double clamp01(double x) { return x < 0 ? 0 : x > 1 ? 1 : x; }

static void combine_run(const combine_case *c) {
    hc_result r;
    hc_res_init(&r, "combine-%s", c->name);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, c->crgb);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, c->calpha);
    for (int k = 0; k < 3; k++) {
        glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB + k, c->srgb[k]);
        glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_RGB + k, c->orgb[k]);
        glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_ALPHA + k, c->salpha[k]);
        glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_ALPHA + k, c->oalpha[k]);
    }
    glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, c->rgb_scale);
    glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, c->alpha_scale);
    draw_env(envtex[B_RGBA]);
    double ar[3][3], aa[3][3];
    for (int k = 0; k < 3; k++) {
        arg(c->srgb[k], c->orgb[k], 0, ar[k]);
        arg(c->salpha[k], c->oalpha[k], 1, aa[k]);
    }
    int e[4];
    for (int i = 0; i < 3; i++) e[i] = to8(clamp01(combine_fn(c->crgb, (const double(*)[3])ar, i)) * c->rgb_scale);
    e[3] = to8(clamp01(combine_fn(c->calpha, (const double(*)[3])aa, 0)) * c->alpha_scale);
    hc_extra(&r, "\"got\":[%d,%d,%d,%d],\"expected\":[%d,%d,%d,%d]", px[0], px[1], px[2], px[3], e[0], e[1], e[2], e[3]);
    hc_must(&r, near4(px, e, c->rgb_scale > 1 || c->alpha_scale > 1 ? 2 : 1), "table 3.24/3.25");
    glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 1);
    glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, 1);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    hc_no_error(&r);
    report(&r);
}

#define TX GL_TEXTURE
#define PC GL_PRIMARY_COLOR
#define PV GL_PREVIOUS
#define CO GL_CONSTANT
#define SC GL_SRC_COLOR
#define OMSC GL_ONE_MINUS_SRC_COLOR
#define SA GL_SRC_ALPHA
#define OMSA GL_ONE_MINUS_SRC_ALPHA

static void combine_cases(void) {
    /* Note: the scale is applied after the function, and the clamp follows the scale (3.8.13:
     * "the results are multiplied by RGB_SCALE/ALPHA_SCALE and clamped"); to8() clamps the
     * scaled value. */
    static const combine_case cs[] = {
        {"REPLACE-tex-color/primary-1-alpha", GL_REPLACE, GL_REPLACE, {TX, PV, CO}, {SC, SC, SA}, {PC, PV, CO}, {OMSA, SA, SA}, 1, 1},
        {"REPLACE-const-alpha-as-rgb", GL_REPLACE, GL_REPLACE, {CO, PV, CO}, {SA, SC, SA}, {TX, PV, CO}, {SA, SA, SA}, 1, 1},
        {"MODULATE-tex*prev/tex*const", GL_MODULATE, GL_MODULATE, {TX, PV, CO}, {SC, SC, SA}, {TX, CO, CO}, {SA, SA, SA}, 1, 1},
        {"MODULATE-scale2-4", GL_MODULATE, GL_MODULATE, {TX, PC, CO}, {SC, SC, SA}, {TX, PC, CO}, {SA, SA, SA}, 2, 4},
        {"ADD-1-tex+const", GL_ADD, GL_ADD, {TX, CO, CO}, {OMSC, SC, SA}, {TX, CO, CO}, {SA, OMSA, SA}, 1, 1},
        {"ADD_SIGNED-tex+primary", GL_ADD_SIGNED, GL_ADD_SIGNED, {TX, PC, CO}, {SC, SC, SA}, {TX, PC, CO}, {SA, SA, SA}, 1, 1},
        {"INTERPOLATE-tex-const-by-primary-alpha", GL_INTERPOLATE, GL_INTERPOLATE, {TX, CO, PC}, {SC, SC, SA}, {TX, CO, PC}, {SA, SA, SA}, 1, 1},
        {"INTERPOLATE-by-1-tex-color", GL_INTERPOLATE, GL_REPLACE, {PC, CO, TX}, {SC, SC, OMSC}, {CO, PV, CO}, {SA, SA, SA}, 1, 1},
        {"SUBTRACT-tex-primary", GL_SUBTRACT, GL_SUBTRACT, {TX, PC, CO}, {SC, SC, SA}, {TX, PC, CO}, {SA, SA, SA}, 1, 1},
        {"SUBTRACT-primary-tex", GL_SUBTRACT, GL_SUBTRACT, {PC, TX, CO}, {SC, SC, SA}, {PC, TX, CO}, {SA, SA, SA}, 1, 1},
        {"DOT3_RGB-tex.primary", GL_DOT3_RGB, GL_REPLACE, {TX, PC, CO}, {SC, SC, SA}, {PC, PV, CO}, {SA, SA, SA}, 1, 1},
        {"DOT3_RGB-const.1-tex", GL_DOT3_RGB, GL_REPLACE, {CO, TX, CO}, {SC, OMSC, SA}, {TX, PV, CO}, {OMSA, SA, SA}, 1, 1},
    };
    for (size_t i = 0; i < sizeof cs / sizeof cs[0]; i++) combine_run(&cs[i]);
}

/* ------------------------------------------------------------------ upload round trips */

static unsigned char fb[HC_N * 4];

/* Draw the bound w x h texture 1:1 at (0,0) with REPLACE and compare with want (RGBA8). */
static void roundtrip(const char *name, int w, int h, const unsigned char *want, int tol) {
    hc_result r;
    hc_res_init(&r, "upload-%s", name);
    hc_reset_state();
    hc_clear(0, 0, 0, 0, 1);
    nearest();
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    glColor4ub(255, 255, 255, 255);
    quad(0, 0, w, h);
    glDisable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    hc_read_rgba(fb);
    long bad = 0;
    int first = -1, maxd = 0;
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            const unsigned char *p = fb + 4 * (y * HC_W + x), *q = want + 4 * (y * w + x);
            for (int c = 0; c < 4; c++) {
                int d = abs(p[c] - q[c]);
                if (d > maxd) maxd = d;
                if (d > tol) {
                    if (first < 0) first = y * w + x;
                    bad++;
                    break;
                }
            }
        }
    r.mismatch_definite = bad;
    hc_extra(&r, "\"max_diff\":%d", maxd);
    if (first >= 0) {
        const unsigned char *p = fb + 4 * ((first / w) * HC_W + first % w), *q = want + 4 * first;
        hc_extra(&r, "\"first_bad\":{\"texel\":%d,\"got\":[%d,%d,%d,%d],\"want\":[%d,%d,%d,%d]}", first, p[0], p[1],
                 p[2], p[3], q[0], q[1], q[2], q[3]);
    }
    hc_must(&r, bad == 0, "round trip");
    hc_no_error(&r);
    report(&r);
}

static int ex(unsigned v, unsigned bits) { return (int)floor(v * 255.0 / ((1u << bits) - 1) + 0.5); }

static void upload_cases(void) {
    GLuint t;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    unsigned char want[16 * 16 * 4];
    int w = 8, h = 8;
    /* RGBA / UNSIGNED_BYTE */
    {
        unsigned char d[8 * 8 * 4];
        for (int i = 0; i < w * h * 4; i++) d[i] = (unsigned char)(i * 37 + 11);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, d);
        roundtrip("RGBA-UNSIGNED_BYTE", w, h, d, 0);
        /* sub image: 3x2 at (2,5) */
        unsigned char s[3 * 2 * 4];
        for (int i = 0; i < 24; i++) s[i] = (unsigned char)(250 - 7 * i);
        glTexSubImage2D(GL_TEXTURE_2D, 0, 2, 5, 3, 2, GL_RGBA, GL_UNSIGNED_BYTE, s);
        memcpy(want, d, sizeof d);
        for (int y = 0; y < 2; y++)
            for (int x = 0; x < 3; x++) memcpy(want + 4 * ((5 + y) * w + 2 + x), s + 4 * (y * 3 + x), 4);
        roundtrip("TexSubImage2D-RGBA", w, h, want, 0);
    }
    /* RGB / UNSIGNED_BYTE, width 3 -> 9-byte rows padded to 12 with alignment 4 */
    {
        unsigned char d[12 * 4];
        for (int y = 0; y < 4; y++)
            for (int b = 0; b < 12; b++) d[y * 12 + b] = b < 9 ? (unsigned char)(y * 50 + b * 20 + 3) : 0xEE;
        glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, 3, 4, 0, GL_RGB, GL_UNSIGNED_BYTE, d);
        for (int y = 0; y < 4; y++)
            for (int x = 0; x < 3; x++) {
                for (int c = 0; c < 3; c++) want[4 * (y * 3 + x) + c] = d[y * 12 + 3 * x + c];
                want[4 * (y * 3 + x) + 3] = 255;
            }
        roundtrip("RGB-UNSIGNED_BYTE-align4-width3", 3, 4, want, 0);
        /* the same with alignment 1 and tight rows */
        unsigned char d1[9 * 4];
        for (int y = 0; y < 4; y++) memcpy(d1 + 9 * y, d + 12 * y, 9);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, 3, 4, 0, GL_RGB, GL_UNSIGNED_BYTE, d1);
        roundtrip("RGB-UNSIGNED_BYTE-align1-width3", 3, 4, want, 0);
    }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    /* UNSIGNED_SHORT_5_6_5 */
    {
        unsigned short d[8 * 8];
        for (int i = 0; i < 64; i++) {
            unsigned rr = (i * 7) & 31, gg = (i * 13 + 5) & 63, bb = (i * 3 + 1) & 31;
            d[i] = (unsigned short)(rr << 11 | gg << 5 | bb);
            want[4 * i] = (unsigned char)ex(rr, 5), want[4 * i + 1] = (unsigned char)ex(gg, 6);
            want[4 * i + 2] = (unsigned char)ex(bb, 5), want[4 * i + 3] = 255;
        }
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, 8, 8, 0, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, d);
        roundtrip("RGB-UNSIGNED_SHORT_5_6_5", 8, 8, want, 1);
    }
    /* UNSIGNED_SHORT_4_4_4_4 */
    {
        unsigned short d[8 * 8];
        for (int i = 0; i < 64; i++) {
            unsigned c[4] = {(unsigned)i & 15, (unsigned)(i * 3 + 2) & 15, (unsigned)(i * 5 + 7) & 15, (unsigned)(15 - (i & 15))};
            d[i] = (unsigned short)(c[0] << 12 | c[1] << 8 | c[2] << 4 | c[3]);
            for (int k = 0; k < 4; k++) want[4 * i + k] = (unsigned char)(c[k] * 17);
        }
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 8, 8, 0, GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4, d);
        roundtrip("RGBA-UNSIGNED_SHORT_4_4_4_4", 8, 8, want, 1);
    }
    /* BGRA / UNSIGNED_SHORT_1_5_5_5_REV: B bits 0-4, G 5-9, R 10-14, A 15 */
    {
        unsigned short d[8 * 8];
        for (int i = 0; i < 64; i++) {
            unsigned rr = (i * 5) & 31, gg = (i * 11 + 3) & 31, bb = (i * 17 + 9) & 31, aa = i & 1;
            d[i] = (unsigned short)(bb | gg << 5 | rr << 10 | aa << 15);
            want[4 * i] = (unsigned char)ex(rr, 5), want[4 * i + 1] = (unsigned char)ex(gg, 5);
            want[4 * i + 2] = (unsigned char)ex(bb, 5), want[4 * i + 3] = aa ? 255 : 0;
        }
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 8, 8, 0, GL_BGRA, GL_UNSIGNED_SHORT_1_5_5_5_REV, d);
        roundtrip("BGRA-UNSIGNED_SHORT_1_5_5_5_REV", 8, 8, want, 1);
    }
    /* BGRA / UNSIGNED_INT_8_8_8_8_REV: B bits 0-7 ... A bits 24-31 */
    {
        unsigned int d[8 * 8];
        for (int i = 0; i < 64; i++) {
            unsigned c[4] = {(unsigned)(i * 3) & 255, (unsigned)(i * 29 + 1) & 255, (unsigned)(i * 101 + 7) & 255, (unsigned)(255 - i)};
            d[i] = c[2] | c[1] << 8 | c[0] << 16 | c[3] << 24;
            for (int k = 0; k < 4; k++) want[4 * i + k] = (unsigned char)c[k];
        }
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 8, 8, 0, GL_BGRA, GL_UNSIGNED_INT_8_8_8_8_REV, d);
        roundtrip("BGRA-UNSIGNED_INT_8_8_8_8_REV", 8, 8, want, 0);
    }
    /* RGB / UNSIGNED_BYTE_3_3_2: R bits 5-7, G 2-4, B 0-1 */
    {
        unsigned char d[8 * 8];
        for (int i = 0; i < 64; i++) {
            unsigned v = (unsigned)(i * 4 + 3) & 255;
            d[i] = (unsigned char)v;
            want[4 * i] = (unsigned char)ex(v >> 5, 3), want[4 * i + 1] = (unsigned char)ex((v >> 2) & 7, 3);
            want[4 * i + 2] = (unsigned char)ex(v & 3, 2), want[4 * i + 3] = 255;
        }
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, 8, 8, 0, GL_RGB, GL_UNSIGNED_BYTE_3_3_2, d);
        roundtrip("RGB-UNSIGNED_BYTE_3_3_2", 8, 8, want, 1);
    }
    /* LUMINANCE_ALPHA / UNSIGNED_BYTE -> (L, L, L, A) under REPLACE */
    {
        unsigned char d[8 * 8 * 2];
        for (int i = 0; i < 64; i++) {
            d[2 * i] = (unsigned char)(i * 4), d[2 * i + 1] = (unsigned char)(255 - i * 3);
            want[4 * i] = want[4 * i + 1] = want[4 * i + 2] = d[2 * i];
            want[4 * i + 3] = d[2 * i + 1];
        }
        glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE8_ALPHA8, 8, 8, 0, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, d);
        roundtrip("LUMINANCE_ALPHA-UNSIGNED_BYTE", 8, 8, want, 0);
    }
    /* RGBA / FLOAT (values outside [0,1] are clamped for a fixed-point internal format) */
    {
        float d[8 * 8 * 4];
        for (int i = 0; i < 256; i++) {
            float v = (float)((i * 53) % 300) / 280.0f - 0.05f;
            d[i] = v;
            want[i] = (unsigned char)to8(v);
        }
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 8, 8, 0, GL_RGBA, GL_FLOAT, d);
        roundtrip("RGBA-FLOAT", 8, 8, want, 1);
    }
    /* RGBA / UNSIGNED_SHORT */
    {
        unsigned short d[8 * 8 * 4];
        for (int i = 0; i < 256; i++) {
            d[i] = (unsigned short)(i * 257 + (i & 1 ? 100 : 0));
            want[i] = (unsigned char)ex(d[i], 16);
        }
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 8, 8, 0, GL_RGBA, GL_UNSIGNED_SHORT, d);
        roundtrip("RGBA-UNSIGNED_SHORT", 8, 8, want, 1);
    }
    /* ROW_LENGTH / SKIP_PIXELS / SKIP_ROWS: a 5x3 window of a 11-pixel-wide RGBA image */
    {
        unsigned char d[11 * 6 * 4];
        for (int i = 0; i < (int)sizeof d; i++) d[i] = (unsigned char)(i * 7 + 1);
        glPixelStorei(GL_UNPACK_ROW_LENGTH, 11);
        glPixelStorei(GL_UNPACK_SKIP_PIXELS, 2);
        glPixelStorei(GL_UNPACK_SKIP_ROWS, 1);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 5, 3, 0, GL_RGBA, GL_UNSIGNED_BYTE, d);
        glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
        glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
        glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
        for (int y = 0; y < 3; y++)
            for (int x = 0; x < 5; x++) memcpy(want + 4 * (y * 5 + x), d + 4 * ((y + 1) * 11 + x + 2), 4);
        roundtrip("RGBA-ROW_LENGTH11-SKIP_PIXELS2-SKIP_ROWS1", 5, 3, want, 0);
        /* the same with LUMINANCE bytes, alignment 4 and row length 7 (rows padded to 8) */
        unsigned char l[8 * 5];
        for (int i = 0; i < 40; i++) l[i] = (unsigned char)(i * 6 + 2);
        glPixelStorei(GL_UNPACK_ROW_LENGTH, 7);
        glPixelStorei(GL_UNPACK_SKIP_PIXELS, 1);
        glPixelStorei(GL_UNPACK_SKIP_ROWS, 2);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE8, 4, 3, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, l);
        glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
        glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
        glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
        for (int y = 0; y < 3; y++)
            for (int x = 0; x < 4; x++) {
                unsigned char v = l[(y + 2) * 8 + x + 1];
                want[4 * (y * 4 + x)] = want[4 * (y * 4 + x) + 1] = want[4 * (y * 4 + x) + 2] = v;
                want[4 * (y * 4 + x) + 3] = 255;
            }
        roundtrip("LUMINANCE-align4-ROW_LENGTH7-SKIPS", 4, 3, want, 0);
    }
    glDeleteTextures(1, &t);
}

/* ------------------------------------------------------------------ incomplete */

static void incomplete_case(const char *name, int nlevels, GLenum minf) {
    hc_result r;
    hc_res_init(&r, "incomplete-%s", name);
    GLuint t;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    unsigned char d[8 * 8 * 4];
    memset(d, 255, sizeof d);
    for (int k = 0; k < nlevels; k++) glTexImage2D(GL_TEXTURE_2D, k, GL_RGBA8, 8 >> k, 8 >> k, 0, GL_RGBA, GL_UNSIGNED_BYTE, d);
    if (minf) glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, minf);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    hc_reset_state();
    hc_clear(0, 0, 0, 0, 1);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    glColor4ub(51, 102, 153, 204);
    quad(0, 0, 8, 8);
    glDisable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    read_at(4, 4);
    int e[4] = {51, 102, 153, 204};
    hc_extra(&r, "\"got\":[%d,%d,%d,%d],\"expected\":[51,102,153,204]", px[0], px[1], px[2], px[3]);
    hc_must(&r, near4(px, e, 0), "incomplete texture = texturing disabled");
    glDeleteTextures(1, &t);
    hc_no_error(&r);
    report(&r);
}

/* ------------------------------------------------------------------ errors / queries */

static void expect_error(hc_result *r, GLenum want, const char *what) {
    GLenum e = glGetError();
    if (e != want) {
        hc_extra(r, "\"%s\":\"got 0x%04x want 0x%04x\"", what, (unsigned)e, (unsigned)want);
        hc_must(r, 0, what);
    }
    hc_drain_errors();
}

static void error_cases(void) {
    hc_result r;
    unsigned char d[64 * 4] = {0};
    hc_res_init(&r, "errors-bind-other-target");
    hc_drain_errors();
    GLuint t;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    expect_error(&r, GL_NO_ERROR, "bind 2D");
    glBindTexture(GL_TEXTURE_1D, t);
    expect_error(&r, GL_INVALID_OPERATION, "bind 2D name to 1D");
    glBindTexture(GL_TEXTURE_3D, t);
    expect_error(&r, GL_INVALID_OPERATION, "bind 2D name to 3D");
    GLint b = -1;
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &b);
    hc_extra(&r, "\"binding_2d\":%d", b);
    hc_must(&r, b == (GLint)t, "binding unchanged after the failed bind");
    report(&r);

    hc_res_init(&r, "errors-teximage2d");
    hc_drain_errors();
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, -1, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, d);
    expect_error(&r, GL_INVALID_VALUE, "negative width");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 4, -2, 0, GL_RGBA, GL_UNSIGNED_BYTE, d);
    expect_error(&r, GL_INVALID_VALUE, "negative height");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 4, 4, 2, GL_RGBA, GL_UNSIGNED_BYTE, d);
    expect_error(&r, GL_INVALID_VALUE, "border 2");
    glTexImage2D(GL_TEXTURE_2D, -1, GL_RGBA8, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, d);
    expect_error(&r, GL_INVALID_VALUE, "negative level");
    glTexImage2D(GL_TEXTURE_2D, 0, 0x1234, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, d);
    expect_error(&r, GL_INVALID_VALUE, "bad internalformat");
    glTexImage2D(GL_TEXTURE_2D, 0, 5, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, d);
    expect_error(&r, GL_INVALID_VALUE, "internalformat 5");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 4, 4, 0, 0x1234, GL_UNSIGNED_BYTE, d);
    expect_error(&r, GL_INVALID_ENUM, "bad format");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 4, 4, 0, GL_RGBA, 0x1234, d);
    expect_error(&r, GL_INVALID_ENUM, "bad type");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 4, 4, 0, GL_RGBA, GL_BITMAP, d);
    expect_error(&r, GL_INVALID_ENUM, "type BITMAP with RGBA");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 4, 4, 0, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, d);
    expect_error(&r, GL_INVALID_OPERATION, "5_6_5 with RGBA");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 4, 4, 0, GL_RGB, GL_UNSIGNED_SHORT_4_4_4_4, d);
    expect_error(&r, GL_INVALID_OPERATION, "4_4_4_4 with RGB");
    glTexImage2D(0x1234, 0, GL_RGBA8, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, d);
    expect_error(&r, GL_INVALID_ENUM, "bad target");
    /* a valid image, then sub-image errors */
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, d);
    expect_error(&r, GL_NO_ERROR, "valid TexImage2D");
    glTexSubImage2D(GL_TEXTURE_2D, 0, 3, 0, 2, 1, GL_RGBA, GL_UNSIGNED_BYTE, d);
    expect_error(&r, GL_INVALID_VALUE, "TexSubImage2D past the right edge");
    glTexSubImage2D(GL_TEXTURE_2D, 0, -1, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, d);
    expect_error(&r, GL_INVALID_VALUE, "TexSubImage2D negative offset");
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_REPEAT);
    expect_error(&r, GL_INVALID_ENUM, "MIN_FILTER REPEAT");
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_LINEAR);
    expect_error(&r, GL_INVALID_ENUM, "WRAP_S LINEAR");
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_LINEAR);
    expect_error(&r, GL_INVALID_ENUM, "ENV_MODE LINEAR");
    glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 3.0f);
    expect_error(&r, GL_INVALID_VALUE, "RGB_SCALE 3");
    report(&r);

    hc_res_init(&r, "query-level-parameters");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 8, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, d);
    GLint w = -1, h = -1, f = -1, w1 = -1;
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &w);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_HEIGHT, &h);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT, &f);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 1, GL_TEXTURE_WIDTH, &w1);
    GLint f3 = -1, w3 = -1;
    glTexImage2D(GL_TEXTURE_2D, 2, GL_RGB, 2, 1, 0, GL_RGB, GL_UNSIGNED_BYTE, d);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 2, GL_TEXTURE_INTERNAL_FORMAT, &f3);
    GLfloat wf = -1;
    glGetTexLevelParameterfv(GL_TEXTURE_2D, 2, GL_TEXTURE_WIDTH, &wf);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 2, GL_TEXTURE_HEIGHT, &w3);
    hc_extra(&r, "\"l0\":[%d,%d,\"0x%04x\"],\"l1_width\":%d,\"l2\":[%g,%d,\"0x%04x\"]", w, h, (unsigned)f, w1, wf, w3, (unsigned)f3);
    hc_must(&r, w == 8 && h == 4 && f == GL_RGBA8, "level 0 width/height/internal format");
    hc_must(&r, w1 == 0, "undefined level has width 0");
    hc_must(&r, wf == 2 && w3 == 1 && f3 == GL_RGB, "level 2");
    hc_no_error(&r);
    report(&r);
    glDeleteTextures(1, &t);

    hc_res_init(&r, "query-initial-parameters");
    GLuint n;
    glGenTextures(1, &n);
    glBindTexture(GL_TEXTURE_2D, n);
    struct { GLenum p; GLint want; const char *name; } iv[] = {
        {GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_LINEAR, "min_filter"},
        {GL_TEXTURE_MAG_FILTER, GL_LINEAR, "mag_filter"},
        {GL_TEXTURE_WRAP_S, GL_REPEAT, "wrap_s"},
        {GL_TEXTURE_WRAP_T, GL_REPEAT, "wrap_t"},
        {GL_TEXTURE_WRAP_R, GL_REPEAT, "wrap_r"},
        {GL_TEXTURE_BASE_LEVEL, 0, "base_level"},
        {GL_TEXTURE_MAX_LEVEL, 1000, "max_level"},
        {GL_GENERATE_MIPMAP, GL_FALSE, "generate_mipmap"},
        {GL_TEXTURE_COMPARE_MODE, GL_NONE, "compare_mode"},
        {GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL, "compare_func"},
        {GL_DEPTH_TEXTURE_MODE, GL_LUMINANCE, "depth_texture_mode"},
    };
    for (size_t i = 0; i < sizeof iv / sizeof iv[0]; i++) {
        GLint v = -12345;
        glGetTexParameteriv(GL_TEXTURE_2D, iv[i].p, &v);
        if (v != iv[i].want) {
            hc_extra(&r, "\"%s\":\"got 0x%x want 0x%x\"", iv[i].name, v, iv[i].want);
            hc_must(&r, 0, iv[i].name);
        }
    }
    GLfloat bc[4] = {9, 9, 9, 9}, mnl = 0, mxl = 0, pr = 0, bias = 9;
    glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, bc);
    glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, &mnl);
    glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, &mxl);
    glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, &pr);
    glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, &bias);
    hc_extra(&r, "\"border\":[%g,%g,%g,%g],\"min_lod\":%g,\"max_lod\":%g,\"priority\":%g,\"lod_bias\":%g", bc[0], bc[1], bc[2], bc[3], mnl, mxl, pr, bias);
    hc_must(&r, bc[0] == 0 && bc[1] == 0 && bc[2] == 0 && bc[3] == 0, "border color 0");
    hc_must(&r, mnl == -1000 && mxl == 1000, "LOD range");
    hc_must(&r, pr == 1, "priority 1");
    hc_must(&r, bias == 0, "lod bias 0");
    /* set/get round trip incl. integer conversion of a color (-> max int for 1.0) */
    GLfloat red[4] = {1, 0, 0.5f, 1};
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, red);
    GLint bci[4] = {0};
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, bci);
    hc_extra(&r, "\"border_i\":[%d,%d,%d,%d]", bci[0], bci[1], bci[2], bci[3]);
    hc_must(&r, bci[0] == 2147483647 && bci[1] == 0 && bci[3] == 2147483647 && abs(bci[2] / 2 - 536870912) < 2, "border color as integers");
    GLint mode = 0;
    GLfloat ec[4] = {9, 9, 9, 9};
    glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, &mode);
    glGetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, ec);
    hc_must(&r, mode == GL_MODULATE, "env mode MODULATE");
    glDeleteTextures(1, &n);
    hc_no_error(&r);
    report(&r);
}

static void delete_case(void) {
    hc_result r;
    hc_res_init(&r, "delete-bound-reverts-to-default");
    unsigned char green[4 * 4 * 4], red[4 * 4 * 4];
    for (int i = 0; i < 16; i++) {
        green[4 * i] = 0, green[4 * i + 1] = 255, green[4 * i + 2] = 0, green[4 * i + 3] = 255;
        red[4 * i] = 255, red[4 * i + 1] = 0, red[4 * i + 2] = 0, red[4 * i + 3] = 255;
    }
    glBindTexture(GL_TEXTURE_2D, 0);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, green);
    nearest();
    GLuint t;
    glGenTextures(1, &t);
    GLboolean before = glIsTexture(t);
    glBindTexture(GL_TEXTURE_2D, t);
    GLboolean bound = glIsTexture(t);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, red);
    nearest();
    glDeleteTextures(1, &t);
    GLint b = -1;
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &b);
    GLboolean after = glIsTexture(t);
    hc_reset_state();
    hc_clear(0, 0, 0, 0, 1);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    quad(0, 0, 8, 8);
    glDisable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    read_at(4, 4);
    hc_extra(&r, "\"is_before_bind\":%d,\"is_bound\":%d,\"is_after_delete\":%d,\"binding\":%d,\"got\":[%d,%d,%d,%d]",
             before, bound, after, b, px[0], px[1], px[2], px[3]);
    hc_must(&r, bound && !after, "glIsTexture");
    hc_may(&r, !before); /* a generated, never bound name is not yet a texture object */
    hc_must(&r, b == 0, "binding reverts to 0");
    int e[4] = {0, 255, 0, 255};
    hc_must(&r, near4(px, e, 0), "the default texture is used");
    /* deleting name 0 and unused names is silently ignored */
    GLuint z[2] = {0, 4242};
    glDeleteTextures(2, z);
    hc_no_error(&r);
    report(&r);
}

/* ------------------------------------------------------------------ proxies, compression */

/* (proxy) 3.8.1: a proxy image that fits records its width and internal format; one that is
 * too large clears the proxy level (width reads 0; softgl's internal format too, Mesa's reads
 * GL_RGBA) without an error;
 * a bad internalformat on a proxy is still GL_INVALID_VALUE. [MUST]
 * (compressed) 3.8.3: GL_NUM_COMPRESSED_TEXTURE_FORMATS is 0 without a specific compressed
 * format, at least the three S3TC ones Mesa lists with EXT_texture_compression_s3tc;
 * glCompressedTexImage2D gives GL_INVALID_ENUM for a generic internalformat, and for S3TC
 * DXT1 unless the extension is listed; glGetCompressedTexImage of an uncompressed image gives
 * GL_INVALID_OPERATION, and GL_COMPRESSED_RGB is accepted by glTexImage2D and samples like
 * GL_RGB (within 8 when compressed). [MUST] */
static void proxy_compressed_cases(void) {
    hc_result r;
    hc_res_init(&r, "proxy-textures");
    GLint w = -1, f = -1, maxs = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxs);
    glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA8, 64, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    hc_no_error(&r);
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &w);
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT, &f);
    hc_extra(&r, "\"fit\":[%d,%d]", w, f);
    hc_must(&r, w == 64 && f == GL_RGBA8, "a fitting proxy records its size and format");
    glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA8, 2 * maxs, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    hc_no_error(&r);
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &w);
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT, &f);
    hc_extra(&r, "\"too_large\":[%d,%d]", w, f);
    hc_must(&r, w == 0, "a too-large proxy clears the level");
    hc_may(&r, f == 0); /* softgl zeroes the internal format too; Mesa reports GL_RGBA */
    glTexImage3D(GL_PROXY_TEXTURE_3D, 0, GL_RGB, 16, 16, 16, 0, GL_RGB, GL_UNSIGNED_BYTE, NULL);
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_3D, 0, GL_TEXTURE_DEPTH, &w);
    hc_must(&r, w == 16, "3D proxy depth");
    glTexImage2D(GL_PROXY_TEXTURE_2D, 0, 12345, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    hc_must(&r, glGetError() == GL_INVALID_VALUE, "bad internalformat on a proxy is INVALID_VALUE");
    report(&r);

    hc_res_init(&r, "compressed-formats");
    GLint n = -1;
    int s3tc = strstr((const char *)glGetString(GL_EXTENSIONS), "GL_EXT_texture_compression_s3tc ") != NULL;
    glGetIntegerv(GL_NUM_COMPRESSED_TEXTURE_FORMATS, &n);
    hc_extra(&r, "\"s3tc\":%d,\"formats\":%d", s3tc, n);
    hc_must(&r, s3tc ? n >= 3 : n == 0, "GL_NUM_COMPRESSED_TEXTURE_FORMATS");
    unsigned char blk[64] = {0};
    glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGB, 4, 4, 0, 8, blk);
    hc_must(&r, glGetError() == GL_INVALID_ENUM, "glCompressedTexImage2D with a generic format");
    glCompressedTexImage2D(GL_TEXTURE_2D, 0, 0x83F0 /* S3TC DXT1 */, 4, 4, 0, 8, blk);
    hc_must(&r, glGetError() == (s3tc ? GL_NO_ERROR : GL_INVALID_ENUM), "glCompressedTexImage2D with DXT1");
    glBindTexture(GL_TEXTURE_2D, 0);
    unsigned char rgb[4 * 4 * 3];
    for (int i = 0; i < 16; i++) rgb[3 * i] = 200, rgb[3 * i + 1] = 100, rgb[3 * i + 2] = 50;
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGB, 4, 4, 0, GL_RGB, GL_UNSIGNED_BYTE, rgb);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    hc_no_error(&r);
    GLint comp = -1;
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_COMPRESSED, &comp);
    hc_may(&r, comp == 0); /* an implementation may compress a generic format */
    glGetCompressedTexImage(GL_TEXTURE_2D, 0, blk);
    hc_must(&r, comp != 0 || glGetError() == GL_INVALID_OPERATION, "glGetCompressedTexImage of an uncompressed image");
    nearest();
    hc_reset_state();
    hc_clear(0, 0, 0, 0, 1);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    quad(0, 0, 8, 8);
    glDisable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    read_at(4, 4);
    int e[4] = {200, 100, 50, 255};
    hc_extra(&r, "\"got\":[%d,%d,%d,%d]", px[0], px[1], px[2], px[3]);
    hc_must(&r, near4(px, e, comp ? 8 : 0), "GL_COMPRESSED_RGB samples as RGB");
    hc_drain_errors();
    report(&r);
}

int main(void) {
    hc_begin();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    make_env_textures();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    env_cases();
    combine_cases();
    upload_cases();
    incomplete_case("level2-missing-LML", 2, GL_LINEAR_MIPMAP_LINEAR);
    incomplete_case("only-level0-default-min-filter", 1, 0);
    incomplete_case("level1-missing-NMN", 1, GL_NEAREST_MIPMAP_NEAREST);
    error_cases();
    delete_case();
    proxy_compressed_cases();
    glDeleteTextures(6, envtex);
    return hc_end();
}
