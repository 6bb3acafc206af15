/* Multisampling in framebuffer objects (EXT_framebuffer_multisample, with ARB_multisample's
 * fragment operations, GL 1.3 3.2.1 and 4.1.3): 4-sample renderbuffers, coverage per sample,
 * per-sample depth, GL_SAMPLE_ALPHA_TO_COVERAGE, GL_SAMPLE_COVERAGE, GL_MULTISAMPLE off, the
 * resolve by glBlitFramebuffer, queries and errors. Expected values by hand from the sample
 * positions measured on Mesa's llvmpipe (in a pixel, from its lower-left corner, y up):
 * s0 (0.375, 0.125), s1 (0.875, 0.375), s2 (0.125, 0.625), s3 (0.625, 0.875); a resolved
 * 8-bit channel is the samples' mean rounded to nearest (k of 4 samples at 255: 0, 64, 128,
 * 191, 255). A triangle's resolved image is also compared with one computed here in double
 * from those positions (exact point-in-triangle tests, vertices off the sample grid). */
#define GL_GLEXT_PROTOTYPES
#include "check.h"
#include <GL/glext.h>

enum { W = 32, H = 32 };

static const double POS[4][2] = {{0.375, 0.125}, {0.875, 0.375}, {0.125, 0.625}, {0.625, 0.875}};
static PFNGLBLITFRAMEBUFFEREXTPROC blit;
/* ARB_framebuffer_object's name (the EXT one is listed with its extension only). */
static PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC storage_ms;
static GLuint msfb, rfb, rb[4];
static unsigned char px[W * H * 4];

/* Resolve the multisample framebuffer into the single-sample one and read it into px. */
static void resolve(void) {
    glBindFramebufferEXT(GL_READ_FRAMEBUFFER_EXT, msfb);
    glBindFramebufferEXT(GL_DRAW_FRAMEBUFFER_EXT, rfb);
    blit(0, 0, W, H, 0, 0, W, H, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, rfb);
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, px);
    glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, msfb);
}

static int red(int x, int y) { return px[(y * W + x) * 4]; }

static void clear(void) {
    glClearColor(0, 0, 0, 0);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

/* 255 * k / 4 rounded as the resolve rounds. */
static int level(int k) { return (2 * 255 * k + 4) / 8; }

/* Signed area test: point (x, y) left of a->b. */
static double side(const double *a, const double *b, double x, double y) {
    return (b[0] - a[0]) * (y - a[1]) - (b[1] - a[1]) * (x - a[0]);
}

int main(void) {
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    static unsigned char win[W * H * 4];
    if (!ctx || !OSMesaMakeCurrent(ctx, win, GL_UNSIGNED_BYTE, W, H)) {
        printf("FAIL context\n");
        return 1;
    }
    blit = (PFNGLBLITFRAMEBUFFEREXTPROC)OSMesaGetProcAddress("glBlitFramebufferEXT");
    storage_ms = (PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC)OSMesaGetProcAddress("glRenderbufferStorageMultisample");
    if (!blit || !storage_ms) {
        printf("FAIL glBlitFramebufferEXT or glRenderbufferStorageMultisample missing\n");
        return 1;
    }
    GLint v = -1;
    glGetIntegerv(GL_MAX_SAMPLES_EXT, &v);
    check_int("GL_MAX_SAMPLES is 4", 4, v);
    glGetIntegerv(GL_SAMPLE_BUFFERS, &v);
    check_int("window GL_SAMPLE_BUFFERS 0", 0, v);
    glGetIntegerv(GL_SAMPLES, &v);
    check_int("window GL_SAMPLES 0", 0, v);

    glGenRenderbuffersEXT(4, rb);
    glBindRenderbufferEXT(GL_RENDERBUFFER_EXT, rb[0]);
    storage_ms(GL_RENDERBUFFER_EXT, 5, GL_RGBA8, W, H);
    /* EXT_framebuffer_multisample: GL_INVALID_VALUE (Mesa gives GL_INVALID_OPERATION, the rule of
     * ARB_internalformat_query, which softgl does not have). */
    check_error("samples > GL_MAX_SAMPLES: GL_INVALID_VALUE", GL_INVALID_VALUE);
    storage_ms(GL_RENDERBUFFER_EXT, -1, GL_RGBA8, W, H);
    check_error("negative samples: GL_INVALID_VALUE", GL_INVALID_VALUE);
    for (int req = 0; req <= 4; req++) {
        storage_ms(GL_RENDERBUFFER_EXT, req, GL_RGBA8, W, H);
        glGetRenderbufferParameterivEXT(GL_RENDERBUFFER_EXT, GL_RENDERBUFFER_SAMPLES_EXT, &v);
        check_int(N("%d samples requested: GL_RENDERBUFFER_SAMPLES", req), req ? 4 : 0, v);
    }
    check_error("storage: no error", GL_NO_ERROR);
    glBindRenderbufferEXT(GL_RENDERBUFFER_EXT, rb[1]);
    storage_ms(GL_RENDERBUFFER_EXT, 4, GL_DEPTH_COMPONENT24, W, H);
    glBindRenderbufferEXT(GL_RENDERBUFFER_EXT, rb[2]);
    glRenderbufferStorageEXT(GL_RENDERBUFFER_EXT, GL_RGBA8, W, H);
    glBindRenderbufferEXT(GL_RENDERBUFFER_EXT, rb[3]);
    glRenderbufferStorageEXT(GL_RENDERBUFFER_EXT, GL_DEPTH_COMPONENT24, W, H);

    glGenFramebuffersEXT(1, &msfb);
    glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, msfb);
    glFramebufferRenderbufferEXT(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT0_EXT, GL_RENDERBUFFER_EXT, rb[0]);
    glFramebufferRenderbufferEXT(GL_FRAMEBUFFER_EXT, GL_DEPTH_ATTACHMENT_EXT, GL_RENDERBUFFER_EXT, rb[3]);
    check_hex("4-sample color with 1-sample depth: INCOMPLETE_MULTISAMPLE", GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE_EXT,
              glCheckFramebufferStatusEXT(GL_FRAMEBUFFER_EXT));
    glFramebufferRenderbufferEXT(GL_FRAMEBUFFER_EXT, GL_DEPTH_ATTACHMENT_EXT, GL_RENDERBUFFER_EXT, rb[1]);
    check_hex("4-sample color and depth: complete", GL_FRAMEBUFFER_COMPLETE_EXT,
              glCheckFramebufferStatusEXT(GL_FRAMEBUFFER_EXT));
    glGetIntegerv(GL_SAMPLE_BUFFERS, &v);
    check_int("multisample FBO GL_SAMPLE_BUFFERS 1", 1, v);
    glGetIntegerv(GL_SAMPLES, &v);
    check_int("multisample FBO GL_SAMPLES 4", 4, v);

    glGenFramebuffersEXT(1, &rfb);
    glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, rfb);
    glFramebufferRenderbufferEXT(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT0_EXT, GL_RENDERBUFFER_EXT, rb[2]);
    glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, msfb);
    pixel_ortho(W, H);
    glDisable(GL_DITHER);
    glColor4f(1, 1, 1, 1);

    /* Reads and copies of a multisample framebuffer are errors; a scaled resolve too. */
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    check_error("glReadPixels of a multisample FBO: GL_INVALID_OPERATION", GL_INVALID_OPERATION);
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 0, 0, 8, 8, 0);
    check_error("glCopyTexImage2D of a multisample FBO: GL_INVALID_OPERATION", GL_INVALID_OPERATION);
    glCopyPixels(0, 0, 4, 4, GL_COLOR);
    check_error("glCopyPixels of a multisample FBO: GL_INVALID_OPERATION", GL_INVALID_OPERATION);
    glBindFramebufferEXT(GL_READ_FRAMEBUFFER_EXT, msfb);
    glBindFramebufferEXT(GL_DRAW_FRAMEBUFFER_EXT, rfb);
    blit(0, 0, W, H, 0, 0, W / 2, H / 2, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    check_error("scaled blit from a multisample FBO: GL_INVALID_OPERATION", GL_INVALID_OPERATION);
    glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, msfb);

    /* A vertical edge at x = 4 + t over pixel 4: the samples left of it are covered. */
    const float ts[3] = {0.25f, 0.5f, 0.75f};
    const int covered[3] = {1, 2, 3}; /* s2; s2 s0; s2 s0 s3 */
    for (int i = 0; i < 3; i++) {
        clear();
        quad(0, 0, 4 + ts[i], H, 0);
        resolve();
        check_int(N("edge at x = 4 + %.2f: pixel 4 resolves to %d of 4 samples", ts[i], covered[i]),
                  level(covered[i]), red(4, 5));
        check_int(N("edge at x = 4 + %.2f: pixel 3 covered", ts[i]), 255, red(3, 5));
        check_int(N("edge at x = 4 + %.2f: pixel 5 not", ts[i]), 0, red(5, 5));
    }
    /* A horizontal edge at y = 4 + 0.5: samples s0 (0.125) and s1 (0.375) below it. */
    clear();
    quad(0, 0, W, 4.5f, 0);
    resolve();
    check_int("edge at y = 4.5: pixel row 4 resolves to 2 of 4", level(2), red(5, 4));

    /* GL_MULTISAMPLE off: one sample at the centre, written to all. */
    glDisable(GL_MULTISAMPLE);
    clear();
    quad(0, 0, 4.25f, H, 0);
    resolve();
    check_int("GL_MULTISAMPLE off, edge at 4.25: pixel 4 empty", 0, red(4, 5));
    clear();
    quad(0, 0, 4.75f, H, 0);
    resolve();
    check_int("GL_MULTISAMPLE off, edge at 4.75: pixel 4 full", 255, red(4, 5));
    glEnable(GL_MULTISAMPLE);

    /* Per-sample depth: a near red quad left of x = 4.5, then a far green one everywhere
     * with GL_LESS: pixel 4 keeps red in s0, s2 and gets green in s1, s3. */
    clear();
    glEnable(GL_DEPTH_TEST);
    glColor3f(1, 0, 0);
    quad(0, 0, 4.5f, H, 0.5f);
    glColor3f(0, 1, 0);
    quad(0, 0, W, H, -0.5f);
    glDisable(GL_DEPTH_TEST);
    resolve();
    {
        const unsigned char *p = &px[(5 * W + 4) * 4];
        check(p[0] == level(2) && p[1] == level(2) && p[2] == 0, "per-sample depth: pixel 4 half red, half green",
              "expected (%d, %d, 0), got (%d, %d, %d)", level(2), level(2), p[0], p[1], p[2]);
        check_int("per-sample depth: pixel 3 red", 255, px[(5 * W + 3) * 4]);
        check_int("per-sample depth: pixel 5 green", 255, px[(5 * W + 5) * 4 + 1]);
    }
    glColor4f(1, 1, 1, 1);
    /* The same with a 4-sample depth image larger than the framebuffer (ARB_framebuffer_object
     * allows mixed sizes; the framebuffer is their intersection), drawn twice with a rebind
     * in between: its samples keep the first pass's depths. */
    {
        GLuint big;
        glGenRenderbuffersEXT(1, &big);
        glBindRenderbufferEXT(GL_RENDERBUFFER_EXT, big);
        storage_ms(GL_RENDERBUFFER_EXT, 4, GL_DEPTH_COMPONENT24, W + 8, H + 8);
        glFramebufferRenderbufferEXT(GL_FRAMEBUFFER_EXT, GL_DEPTH_ATTACHMENT_EXT, GL_RENDERBUFFER_EXT, big);
        check_hex("larger 4-sample depth image: complete", GL_FRAMEBUFFER_COMPLETE_EXT,
                  glCheckFramebufferStatusEXT(GL_FRAMEBUFFER_EXT));
        clear();
        glEnable(GL_DEPTH_TEST);
        glColor3f(1, 0, 0);
        quad(0, 0, 4.5f, H, 0.5f);
        glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, 0);
        glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, msfb);
        glColor3f(0, 1, 0);
        quad(0, 0, W, H, -0.5f);
        glDisable(GL_DEPTH_TEST);
        resolve();
        const unsigned char *p = &px[(5 * W + 4) * 4];
        check(p[0] == level(2) && p[1] == level(2) && p[2] == 0, "larger depth image: pixel 4 half red, half green",
              "expected (%d, %d, 0), got (%d, %d, %d)", level(2), level(2), p[0], p[1], p[2]);
        glFramebufferRenderbufferEXT(GL_FRAMEBUFFER_EXT, GL_DEPTH_ATTACHMENT_EXT, GL_RENDERBUFFER_EXT, rb[1]);
        glDeleteRenderbuffersEXT(1, &big);
        glColor4f(1, 1, 1, 1);
    }

    /* Alpha to coverage: sample s kept where alpha > s / 4 (llvmpipe's rule). */
    glEnable(GL_SAMPLE_ALPHA_TO_COVERAGE);
    const float alphas[5] = {0.0f, 0.1f, 0.3f, 0.6f, 0.9f};
    for (int i = 0; i < 5; i++) {
        int k = 0;
        for (int s = 0; s < 4; s++)
            k += alphas[i] > s / 4.0f;
        clear();
        glColor4f(1, 1, 1, alphas[i]);
        quad(0, 0, W, H, 0);
        resolve();
        check_int(N("alpha to coverage, alpha %.1f: %d samples", alphas[i], k), level(k), red(9, 9));
    }
    glEnable(GL_SAMPLE_ALPHA_TO_ONE);
    clear();
    glColor4f(1, 1, 1, 0.6f);
    quad(0, 0, W, H, 0);
    resolve();
    check_int("alpha to one: 3 samples of alpha 1", level(3), px[(9 * W + 9) * 4 + 3]);
    glDisable(GL_SAMPLE_ALPHA_TO_ONE);
    glDisable(GL_SAMPLE_ALPHA_TO_COVERAGE);
    glColor4f(1, 1, 1, 1);

    /* Sample coverage: floor(value * 4) samples, complemented when inverted. */
    glEnable(GL_SAMPLE_COVERAGE);
    const float values[4] = {0.25f, 0.5f, 0.6f, 1.0f};
    for (int i = 0; i < 4; i++) {
        for (int inv = 0; inv < 2; inv++) {
            int k = (int)(values[i] * 4);
            if (inv)
                k = 4 - k;
            glSampleCoverage(values[i], inv ? GL_TRUE : GL_FALSE);
            clear();
            quad(0, 0, W, H, 0);
            resolve();
            check_int(N("sample coverage %.2f%s: %d samples", values[i], inv ? " inverted" : "", k), level(k),
                      red(9, 9));
        }
    }
    /* Sample coverage 0.25 leaves s0 (x 0.375) alone: an edge at 4.5 covers it, at 4.25 not. */
    glSampleCoverage(0.25f, GL_FALSE);
    clear();
    quad(0, 0, 4.5f, H, 0);
    resolve();
    check_int("sample coverage 0.25 keeps sample 0, left of 4.5", level(1), red(4, 5));
    clear();
    quad(0, 0, 4.25f, H, 0);
    resolve();
    check_int("sample coverage 0.25 keeps sample 0, right of 4.25", 0, red(4, 5));
    glSampleCoverage(1.0f, GL_FALSE);
    glDisable(GL_SAMPLE_COVERAGE);
    check_error("drawing: no error", GL_NO_ERROR);

    /* Lines (3.4.4): the rectangle of the line's width around the segment. y = 5.25, width 1:
     * rows y in [4.75, 5.75], so row 5 has s0, s1, s2 (y 0.125, 0.375, 0.625) and row 4 s3
     * (0.875); x from 2.5 to 12.5: pixel 2 keeps the samples right of 0.5 (s1, s3), pixel 12
     * those left of it (s0, s2). */
    clear();
    glBegin(GL_LINES);
    glVertex2f(2.5f, 5.25f);
    glVertex2f(12.5f, 5.25f);
    glEnd();
    resolve();
    check_int("line: pixel (3, 5) has s0 s1 s2", level(3), red(3, 5));
    check_int("line: pixel (3, 4) has s3", level(1), red(3, 4));
    check_int("line: pixel (2, 5) has s1", level(1), red(2, 5));
    check_int("line: pixel (12, 5) has s0 s2", level(2), red(12, 5));
    check_int("line: pixel (12, 4) nothing (s3 is right of 0.5)", 0, red(12, 4));
    /* Width 2.5: rows y in [4, 6.5]: rows 4, 5 full, row 6 s0, s1. */
    glLineWidth(2.5f);
    clear();
    glBegin(GL_LINES);
    glVertex2f(2.5f, 5.25f);
    glVertex2f(12.5f, 5.25f);
    glEnd();
    glLineWidth(1);
    resolve();
    check_int("width 2.5 line: row 6 has s0 s1", level(2), red(5, 6));
    check_int("width 2.5 line: row 4 full", 255, red(5, 4));
    /* Stipple factor 2, pattern 0x3333 (on 2 bits, off 2): from x = 0.5 on over [0.5, 4.5],
     * off [4.5, 8.5], on [8.5, 12.5]; row 5 samples s0 s1 s2. */
    glEnable(GL_LINE_STIPPLE);
    glLineStipple(2, 0x3333);
    clear();
    glBegin(GL_LINES);
    glVertex2f(0.5f, 5.25f);
    glVertex2f(14.5f, 5.25f);
    glEnd();
    glDisable(GL_LINE_STIPPLE);
    resolve();
    check_int("stippled line: pixel 4 has s0 s2 (left of 0.5)", level(2), red(4, 5));
    check_int("stippled line: pixel 6 off", 0, red(6, 5));
    check_int("stippled line: pixel 8 has s1 (right of 0.5)", level(1), red(8, 5));
    check_int("stippled line: pixel 10 on", level(3), red(10, 5));
    /* Points (3.3.3, as llvmpipe: a square of the unrounded size, antialiased or not):
     * size 1 at (5.25, 5.25) is [4.75, 5.75]^2: pixel (5, 5) s0 s2, (4, 5) s1, (5, 4) s3. */
    for (int smooth = 0; smooth < 2; smooth++) {
        if (smooth)
            glEnable(GL_POINT_SMOOTH);
        clear();
        glBegin(GL_POINTS);
        glVertex2f(5.25f, 5.25f);
        glEnd();
        resolve();
        const char *k = smooth ? "smooth point" : "point";
        check_int(N("%s: pixel (5, 5) has s0 s2", k), level(2), red(5, 5));
        check_int(N("%s: pixel (4, 5) has s1", k), level(1), red(4, 5));
        check_int(N("%s: pixel (5, 4) has s3", k), level(1), red(5, 4));
        check_int(N("%s: pixel (4, 4) nothing", k), 0, red(4, 4));
    }
    glDisable(GL_POINT_SMOOTH);
    /* Size 2.5 at (5.5, 5.5): [4.25, 6.75]^2; pixel (4, 5) keeps x > 0.25 (s0 s1 s3), pixel
     * (4, 4) x > 0.25 and y > 0.25 (s1 s3). */
    glPointSize(2.5f);
    clear();
    glBegin(GL_POINTS);
    glVertex2f(5.5f, 5.5f);
    glEnd();
    glPointSize(1);
    resolve();
    check_int("point 2.5: pixel (4, 5) has s0 s1 s3", level(3), red(4, 5));
    check_int("point 2.5: pixel (4, 4) has s1 s3", level(2), red(4, 4));
    check_int("point 2.5: pixel (5, 5) full", 255, red(5, 5));

    /* A triangle against its coverage computed here (and again with GL_POLYGON_SMOOTH, which
     * multisampling ignores, 3.5.6). */
    const double tri[3][2] = {{2.03125, 1.09375}, {29.96875, 9.53125}, {11.46875, 30.90625}};
    for (int smooth = 0; smooth < 2; smooth++) {
        if (smooth)
            glEnable(GL_POLYGON_SMOOTH);
        clear();
        glBegin(GL_TRIANGLES);
        for (int i = 0; i < 3; i++)
            glVertex2d(tri[i][0], tri[i][1]);
        glEnd();
        resolve();
        int exact = 0, within = 0, maxd = 0, partial = 0;
        for (int y = 0; y < H; y++) {
            for (int x = 0; x < W; x++) {
                int k = 0;
                for (int s = 0; s < 4; s++) {
                    double sx = x + POS[s][0], sy = y + POS[s][1];
                    k += side(tri[0], tri[1], sx, sy) > 0 && side(tri[1], tri[2], sx, sy) > 0 &&
                         side(tri[2], tri[0], sx, sy) > 0;
                }
                partial += k > 0 && k < 4;
                int d = abs(red(x, y) - level(k));
                exact += d == 0;
                within += d <= 1;
                maxd = d > maxd ? d : maxd;
            }
        }
        const char *k = smooth ? "GL_POLYGON_SMOOTH triangle" : "triangle";
        printf("%s vs double reference: %.2f%% exact, %.2f%% within 1, max diff %d (%d partly covered pixels)\n", k,
               100.0 * exact / (W * H), 100.0 * within / (W * H), maxd, partial);
        check_true(N("%s coverage: every pixel as the reference", k), exact == W * H, "all pixels equal");
        check_true(N("%s has partly covered pixels", k), partial > 20, "over 20");
        glDisable(GL_POLYGON_SMOOTH);
    }
    return api_done();
}
