/* GL state queries: the initial value of every state softgl implements (GL 1.5 state tables
 * 6.x), each state changed and read back through glGetIntegerv, glGetFloatv, glGetDoublev and
 * glGetBooleanv with the conversions of section 6.1.2, matrices after the matrix commands,
 * and the current-attribute conversions of table 2.9 (glColor*, glNormal*, glTexCoord*). */
#define GL_GLEXT_PROTOTYPES
#include "check.h"

#define W 40
#define H 30

/* How a state converts for glGetIntegerv (6.1.2). */
enum {
    K_INT,   /* integer / enum: as is; float getters give the same value */
    K_BOOL,  /* boolean: 0 / 1 */
    K_FLOAT, /* floating point: rounded to the nearest integer */
    K_NORM,  /* color, normal, depth range / clear value: [-1,1] maps linearly to the int range */
};

#define MAXV 16
#define SLOTS 20
#define D(...) ((const double[]){__VA_ARGS__})

/* Query `pname` (n values) through all four getters and compare with `e`. `tol` is the
 * tolerance of float comparisons; glGetBooleanv entries with |e| <= tol may be either. */
static void state_tol(const char *name, GLenum pname, int n, int kind, const double *e, double tol) {
    double dv[SLOTS];
    float fv[SLOTS];
    GLint iv[SLOTS];
    GLboolean bv[SLOTS];
    for (int i = 0; i < SLOTS; i++)
        dv[i] = -12345.0, fv[i] = -12345.0f, iv[i] = -12345, bv[i] = 0x77;
    drain_errors();
    glGetDoublev(pname, dv);
    glGetFloatv(pname, fv);
    glGetIntegerv(pname, iv);
    glGetBooleanv(pname, bv);
    GLenum err = glGetError();
    check(err == GL_NO_ERROR, N("%s_query_no_error", name), "expected GL_NO_ERROR, got 0x%x", err);

    int bad = -1;
    for (int i = 0; i < n && bad < 0; i++)
        if (fabs(dv[i] - e[i]) > (kind == K_INT || kind == K_BOOL ? 0 : tol * fmax(1, fabs(e[i]))))
            bad = i;
    if (bad < 0 && dv[n] != -12345.0)
        bad = n;
    check(bad < 0, N("%s_getd", name), "expected [%d] = %.9g, got %.9g", bad, bad < n ? e[bad > 0 ? bad : 0] : -12345.0,
          dv[bad > 0 ? bad : 0]);

    bad = -1;
    for (int i = 0; i < n && bad < 0; i++)
        if (fabs(fv[i] - (float)e[i]) > (kind == K_INT || kind == K_BOOL ? 0 : tol * fmax(1, fabs(e[i]))))
            bad = i;
    if (bad < 0 && fv[n] != -12345.0f)
        bad = n;
    check(bad < 0, N("%s_getf", name), "expected [%d] = %.9g, got %.9g", bad, bad < n ? e[bad > 0 ? bad : 0] : -12345.0,
          fv[bad > 0 ? bad : 0]);

    bad = -1;
    double want = 0;
    for (int i = 0; i < n && bad < 0; i++) {
        double got = iv[i];
        switch (kind) {
        case K_INT:
        case K_BOOL: want = e[i]; break;
        case K_FLOAT: want = (double)lround(e[i]); break;
        case K_NORM: want = e[i] * 2147483647.0; break; /* truncated or rounded: within 1 */
        }
        /* A normalized value stored as a float (current color / normal) maps from that float:
         * 0.6f is 0.60000002384, giving 1288490239 rather than 1288490188. */
        double want_f = kind == K_NORM ? (double)(float)e[i] * 2147483647.0 : want;
        if (fabs(got - want) > (kind == K_NORM ? 1.0 : 0.0) && fabs(got - want_f) > (kind == K_NORM ? 1.0 : 0.0))
            bad = i;
    }
    if (bad < 0 && iv[n] != -12345)
        bad = n, want = -12345;
    check(bad < 0, N("%s_geti", name), "expected [%d] = %.1f, got %d", bad, want, iv[bad > 0 ? bad : 0]);

    bad = -1;
    for (int i = 0; i < n && bad < 0; i++) {
        if (fabs(e[i]) <= tol && kind == K_FLOAT && e[i] != 0.0)
            continue;
        if (kind == K_FLOAT && fabs(e[i]) <= tol && fabs(dv[i]) <= tol)
            continue; /* rounding noise of an exact zero (e.g. cos 90 degrees) */
        if (bv[i] != (e[i] != 0 ? GL_TRUE : GL_FALSE))
            bad = i;
    }
    if (bad < 0 && bv[n] != 0x77)
        bad = n;
    check(bad < 0, N("%s_getb", name), "expected [%d] = %s, got %d", bad,
          bad >= 0 && bad < n && e[bad] != 0 ? "GL_TRUE" : "GL_FALSE", bv[bad > 0 ? bad : 0]);
}

static void state(const char *name, GLenum pname, int n, int kind, const double *e) {
    state_tol(name, pname, n, kind, e, 1e-6);
}

static GLint get_i(GLenum pname) {
    GLint v[SLOTS];
    for (int i = 0; i < SLOTS; i++)
        v[i] = -12345;
    glGetIntegerv(pname, v);
    return v[0];
}

static const double IDENT[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};

static const GLenum CAPS[] = {
    GL_ALPHA_TEST, GL_AUTO_NORMAL, GL_BLEND, GL_CLIP_PLANE0, GL_CLIP_PLANE1, GL_CLIP_PLANE2, GL_CLIP_PLANE3,
    GL_CLIP_PLANE4, GL_CLIP_PLANE5, GL_COLOR_LOGIC_OP, GL_COLOR_MATERIAL, GL_COLOR_SUM, GL_CULL_FACE,
    GL_DEPTH_TEST, GL_DITHER, GL_FOG, GL_INDEX_LOGIC_OP, GL_LIGHT0, GL_LIGHT1, GL_LIGHT2, GL_LIGHT3, GL_LIGHT4,
    GL_LIGHT5, GL_LIGHT6, GL_LIGHT7, GL_LIGHTING, GL_LINE_SMOOTH, GL_LINE_STIPPLE, GL_MAP1_COLOR_4, GL_MAP1_INDEX,
    GL_MAP1_NORMAL, GL_MAP1_TEXTURE_COORD_1, GL_MAP1_TEXTURE_COORD_2, GL_MAP1_TEXTURE_COORD_3,
    GL_MAP1_TEXTURE_COORD_4, GL_MAP1_VERTEX_3, GL_MAP1_VERTEX_4, GL_MAP2_COLOR_4, GL_MAP2_INDEX, GL_MAP2_NORMAL,
    GL_MAP2_TEXTURE_COORD_1, GL_MAP2_TEXTURE_COORD_2, GL_MAP2_TEXTURE_COORD_3, GL_MAP2_TEXTURE_COORD_4,
    GL_MAP2_VERTEX_3, GL_MAP2_VERTEX_4, GL_MULTISAMPLE, GL_NORMALIZE, GL_POINT_SMOOTH, GL_POLYGON_OFFSET_FILL,
    GL_POLYGON_OFFSET_LINE, GL_POLYGON_OFFSET_POINT, GL_POLYGON_SMOOTH, GL_POLYGON_STIPPLE, GL_RESCALE_NORMAL,
    GL_SAMPLE_ALPHA_TO_COVERAGE, GL_SAMPLE_ALPHA_TO_ONE, GL_SAMPLE_COVERAGE, GL_SCISSOR_TEST, GL_STENCIL_TEST,
    GL_TEXTURE_1D, GL_TEXTURE_2D, GL_TEXTURE_3D, GL_TEXTURE_CUBE_MAP, GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T,
    GL_TEXTURE_GEN_R, GL_TEXTURE_GEN_Q,
};

/* GL 1.5 initial values: DITHER and MULTISAMPLE are TRUE (table 6.25 / 6.16), all else FALSE. */
static int cap_initial(GLenum c) { return c == GL_DITHER || c == GL_MULTISAMPLE; }

static void test_initial(void) {
    state("init_CURRENT_COLOR", GL_CURRENT_COLOR, 4, K_NORM, D(1, 1, 1, 1));
    state("init_CURRENT_NORMAL", GL_CURRENT_NORMAL, 3, K_NORM, D(0, 0, 1));
    state("init_CURRENT_TEXTURE_COORDS", GL_CURRENT_TEXTURE_COORDS, 4, K_FLOAT, D(0, 0, 0, 1));
    state("init_COLOR_CLEAR_VALUE", GL_COLOR_CLEAR_VALUE, 4, K_NORM, D(0, 0, 0, 0));
    state("init_DEPTH_CLEAR_VALUE", GL_DEPTH_CLEAR_VALUE, 1, K_NORM, D(1));
    state("init_STENCIL_CLEAR_VALUE", GL_STENCIL_CLEAR_VALUE, 1, K_INT, D(0));
    /* Multisample state (table 6.18): no multisample buffer in an OSMesa context. */
    state("init_SAMPLE_BUFFERS", GL_SAMPLE_BUFFERS, 1, K_INT, D(0));
    state("init_SAMPLES", GL_SAMPLES, 1, K_INT, D(0));
    state("init_SAMPLE_COVERAGE_VALUE", GL_SAMPLE_COVERAGE_VALUE, 1, K_FLOAT, D(1));
    state("init_SAMPLE_COVERAGE_INVERT", GL_SAMPLE_COVERAGE_INVERT, 1, K_BOOL, D(0));
    glSampleCoverage(1.5f, GL_TRUE); /* clamped to [0, 1] */
    state("set_SAMPLE_COVERAGE_VALUE_clamped", GL_SAMPLE_COVERAGE_VALUE, 1, K_FLOAT, D(1));
    state("set_SAMPLE_COVERAGE_INVERT", GL_SAMPLE_COVERAGE_INVERT, 1, K_BOOL, D(1));
    glSampleCoverage(0.25f, GL_FALSE);
    state_tol("set_SAMPLE_COVERAGE_VALUE", GL_SAMPLE_COVERAGE_VALUE, 1, K_FLOAT, D(0.25), 1e-6);
    glSampleCoverage(1.0f, GL_FALSE);
    state("init_VIEWPORT_window_size", GL_VIEWPORT, 4, K_INT, D(0, 0, W, H));
    state("init_DEPTH_RANGE", GL_DEPTH_RANGE, 2, K_NORM, D(0, 1));
    state("init_DEPTH_FUNC", GL_DEPTH_FUNC, 1, K_INT, D(GL_LESS));
    state("init_DEPTH_WRITEMASK", GL_DEPTH_WRITEMASK, 1, K_BOOL, D(1));
    state("init_COLOR_WRITEMASK", GL_COLOR_WRITEMASK, 4, K_BOOL, D(1, 1, 1, 1));
    GLint sw = get_i(GL_STENCIL_WRITEMASK);
    check((sw & 0xFF) == 0xFF, "init_STENCIL_WRITEMASK_stencil_bits_set", "expected the low 8 bits set, got 0x%x",
          sw);
    /* "1's": all bits, as the GLint -1, clamped to INT_MAX (6.1.2: a value too large for the
     * type returns the nearest representable one), or the stencil buffer's bits (Mesa: 0xff). */
    check(sw == -1 || sw == 0x7FFFFFFF || sw == 0xFF, "init_STENCIL_WRITEMASK_all_ones",
          "expected -1, 0x7fffffff or 0xff, got 0x%x", sw);
    state("init_CULL_FACE_MODE", GL_CULL_FACE_MODE, 1, K_INT, D(GL_BACK));
    state("init_FRONT_FACE", GL_FRONT_FACE, 1, K_INT, D(GL_CCW));
    state("init_SHADE_MODEL", GL_SHADE_MODEL, 1, K_INT, D(GL_SMOOTH));
    state("init_MATRIX_MODE", GL_MATRIX_MODE, 1, K_INT, D(GL_MODELVIEW));
    state("init_MODELVIEW_MATRIX", GL_MODELVIEW_MATRIX, 16, K_FLOAT, IDENT);
    state("init_PROJECTION_MATRIX", GL_PROJECTION_MATRIX, 16, K_FLOAT, IDENT);
    state("init_TEXTURE_MATRIX", GL_TEXTURE_MATRIX, 16, K_FLOAT, IDENT);
    state("init_TRANSPOSE_MODELVIEW_MATRIX", GL_TRANSPOSE_MODELVIEW_MATRIX, 16, K_FLOAT, IDENT);
    state("init_TRANSPOSE_PROJECTION_MATRIX", GL_TRANSPOSE_PROJECTION_MATRIX, 16, K_FLOAT, IDENT);
    state("init_TRANSPOSE_TEXTURE_MATRIX", GL_TRANSPOSE_TEXTURE_MATRIX, 16, K_FLOAT, IDENT);
    state("init_MODELVIEW_STACK_DEPTH", GL_MODELVIEW_STACK_DEPTH, 1, K_INT, D(1));
    state("init_PROJECTION_STACK_DEPTH", GL_PROJECTION_STACK_DEPTH, 1, K_INT, D(1));
    state("init_TEXTURE_STACK_DEPTH", GL_TEXTURE_STACK_DEPTH, 1, K_INT, D(1));
    GLint v = get_i(GL_MAX_MODELVIEW_STACK_DEPTH);
    check(v >= 32, "MAX_MODELVIEW_STACK_DEPTH_at_least_32", "expected >= 32, got %d", v);
    v = get_i(GL_MAX_PROJECTION_STACK_DEPTH);
    check(v >= 2, "MAX_PROJECTION_STACK_DEPTH_at_least_2", "expected >= 2, got %d", v);
    v = get_i(GL_MAX_TEXTURE_STACK_DEPTH);
    check(v >= 2, "MAX_TEXTURE_STACK_DEPTH_at_least_2", "expected >= 2, got %d", v);
    v = get_i(GL_SUBPIXEL_BITS);
    check(v >= 4, "SUBPIXEL_BITS_at_least_4", "expected >= 4, got %d", v);
    GLint vd[SLOTS];
    for (int i = 0; i < SLOTS; i++)
        vd[i] = -12345;
    glGetIntegerv(GL_MAX_VIEWPORT_DIMS, vd);
    check(vd[0] >= W && vd[1] >= H && vd[2] == -12345, "MAX_VIEWPORT_DIMS_cover_window",
          "expected two values >= %d,%d, got %d,%d,%d", W, H, vd[0], vd[1], vd[2]);
    state("RED_BITS", GL_RED_BITS, 1, K_INT, D(8));
    state("GREEN_BITS", GL_GREEN_BITS, 1, K_INT, D(8));
    state("BLUE_BITS", GL_BLUE_BITS, 1, K_INT, D(8));
    state("ALPHA_BITS", GL_ALPHA_BITS, 1, K_INT, D(8));
    state("DEPTH_BITS", GL_DEPTH_BITS, 1, K_INT, D(24));
    state("STENCIL_BITS", GL_STENCIL_BITS, 1, K_INT, D(8));
    state("ACCUM_RED_BITS", GL_ACCUM_RED_BITS, 1, K_INT, D(0));
    state("ACCUM_GREEN_BITS", GL_ACCUM_GREEN_BITS, 1, K_INT, D(0));
    state("ACCUM_BLUE_BITS", GL_ACCUM_BLUE_BITS, 1, K_INT, D(0));
    state("ACCUM_ALPHA_BITS", GL_ACCUM_ALPHA_BITS, 1, K_INT, D(0));
    state("INDEX_BITS", GL_INDEX_BITS, 1, K_INT, D(0));
    state("AUX_BUFFERS", GL_AUX_BUFFERS, 1, K_INT, D(0));
    state("RGBA_MODE", GL_RGBA_MODE, 1, K_BOOL, D(1));
    state("INDEX_MODE", GL_INDEX_MODE, 1, K_BOOL, D(0));
    state("DOUBLEBUFFER", GL_DOUBLEBUFFER, 1, K_BOOL, D(0));
    state("STEREO", GL_STEREO, 1, K_BOOL, D(0));
    state("init_DRAW_BUFFER", GL_DRAW_BUFFER, 1, K_INT, D(GL_FRONT));
    state("init_READ_BUFFER", GL_READ_BUFFER, 1, K_INT, D(GL_FRONT));
    static const struct {
        const char *name;
        GLenum pname;
        int kind;
        double v;
    } ps[] = {
        {"PACK_SWAP_BYTES", GL_PACK_SWAP_BYTES, K_BOOL, 0},
        {"PACK_LSB_FIRST", GL_PACK_LSB_FIRST, K_BOOL, 0},
        {"PACK_ROW_LENGTH", GL_PACK_ROW_LENGTH, K_INT, 0},
        {"PACK_SKIP_ROWS", GL_PACK_SKIP_ROWS, K_INT, 0},
        {"PACK_SKIP_PIXELS", GL_PACK_SKIP_PIXELS, K_INT, 0},
        {"PACK_ALIGNMENT", GL_PACK_ALIGNMENT, K_INT, 4},
        {"PACK_IMAGE_HEIGHT", GL_PACK_IMAGE_HEIGHT, K_INT, 0},
        {"PACK_SKIP_IMAGES", GL_PACK_SKIP_IMAGES, K_INT, 0},
        {"UNPACK_SWAP_BYTES", GL_UNPACK_SWAP_BYTES, K_BOOL, 0},
        {"UNPACK_LSB_FIRST", GL_UNPACK_LSB_FIRST, K_BOOL, 0},
        {"UNPACK_ROW_LENGTH", GL_UNPACK_ROW_LENGTH, K_INT, 0},
        {"UNPACK_SKIP_ROWS", GL_UNPACK_SKIP_ROWS, K_INT, 0},
        {"UNPACK_SKIP_PIXELS", GL_UNPACK_SKIP_PIXELS, K_INT, 0},
        {"UNPACK_ALIGNMENT", GL_UNPACK_ALIGNMENT, K_INT, 4},
        {"UNPACK_IMAGE_HEIGHT", GL_UNPACK_IMAGE_HEIGHT, K_INT, 0},
        {"UNPACK_SKIP_IMAGES", GL_UNPACK_SKIP_IMAGES, K_INT, 0},
    };
    for (unsigned i = 0; i < sizeof ps / sizeof ps[0]; i++)
        state(N("init_%s", ps[i].name), ps[i].pname, 1, ps[i].kind, D(ps[i].v));
    for (unsigned i = 0; i < sizeof CAPS / sizeof CAPS[0]; i++) {
        int want = cap_initial(CAPS[i]);
        GLboolean is = glIsEnabled(CAPS[i]);
        check(is == want, N("init_cap_0x%04x_glIsEnabled", CAPS[i]), "expected %d, got %d", want, is);
        state(N("init_cap_0x%04x", CAPS[i]), CAPS[i], 1, K_BOOL, D(want));
    }
    /* Size ranges and granularities: Mesa's figures (llvmpipe and softpipe report a 0.1
     * granularity and [1, 255] for every range, measured with glGetFloatv). */
    struct { const char *name; GLenum pname; int n; } sz[] = {
        {"LINE_WIDTH_GRANULARITY", GL_LINE_WIDTH_GRANULARITY, 1},
        {"POINT_SIZE_GRANULARITY", GL_POINT_SIZE_GRANULARITY, 1},
        {"SMOOTH_LINE_WIDTH_RANGE", GL_LINE_WIDTH_RANGE, 2},
        {"SMOOTH_POINT_SIZE_RANGE", GL_POINT_SIZE_RANGE, 2},
        {"ALIASED_LINE_WIDTH_RANGE", 0x846E, 2},
        {"ALIASED_POINT_SIZE_RANGE", 0x846D, 2},
    };
    for (unsigned i = 0; i < sizeof sz / sizeof sz[0]; i++) {
        GLfloat v[2] = {-1, -1};
        glGetFloatv(sz[i].pname, v);
        if (sz[i].n == 1) {
            check(v[0] == 0.1f, N("init_%s", sz[i].name), "expected 0.1, got %.9g", v[0]);
        } else {
            check(v[0] == 1.0f && v[1] == 255.0f, N("init_%s", sz[i].name), "expected 1 255, got %g %g", v[0], v[1]);
        }
    }
}

static void test_changes(void) {
    glColor4f(0.25f, 0.5f, 0.75f, 0.125f);
    state("set_CURRENT_COLOR", GL_CURRENT_COLOR, 4, K_NORM, D(0.25, 0.5, 0.75, 0.125));
    glNormal3f(0.6f, -0.8f, 0.0f);
    state("set_CURRENT_NORMAL", GL_CURRENT_NORMAL, 3, K_NORM, D(0.6, -0.8, 0));
    glTexCoord4f(1.25f, -2.75f, 3.4f, 2.0f);
    state("set_CURRENT_TEXTURE_COORDS", GL_CURRENT_TEXTURE_COORDS, 4, K_FLOAT, D(1.25, -2.75, 3.4, 2));
    glClearColor(1, 0.5f, 0, 0.25f);
    state("set_COLOR_CLEAR_VALUE", GL_COLOR_CLEAR_VALUE, 4, K_NORM, D(1, 0.5, 0, 0.25));
    glClearColor(2, -1, 0.5f, 1.5f); /* clampf: clamped to [0,1] when specified */
    state("set_COLOR_CLEAR_VALUE_clamped", GL_COLOR_CLEAR_VALUE, 4, K_NORM, D(1, 0, 0.5, 1));
    glClearDepth(0.25);
    state("set_DEPTH_CLEAR_VALUE", GL_DEPTH_CLEAR_VALUE, 1, K_NORM, D(0.25));
    glClearDepth(7);
    state("set_DEPTH_CLEAR_VALUE_clamped", GL_DEPTH_CLEAR_VALUE, 1, K_NORM, D(1));
    glClearStencil(5);
    state("set_STENCIL_CLEAR_VALUE", GL_STENCIL_CLEAR_VALUE, 1, K_INT, D(5));
    glViewport(1, 2, 30, 20);
    state("set_VIEWPORT", GL_VIEWPORT, 4, K_INT, D(1, 2, 30, 20));
    glViewport(-3, -4, 5, 6);
    state("set_VIEWPORT_negative_origin", GL_VIEWPORT, 4, K_INT, D(-3, -4, 5, 6));
    glDepthRange(0.25, 0.75);
    state("set_DEPTH_RANGE", GL_DEPTH_RANGE, 2, K_NORM, D(0.25, 0.75));
    glDepthRange(-1, 2);
    state("set_DEPTH_RANGE_clamped", GL_DEPTH_RANGE, 2, K_NORM, D(0, 1));
    glDepthFunc(GL_GEQUAL);
    state("set_DEPTH_FUNC", GL_DEPTH_FUNC, 1, K_INT, D(GL_GEQUAL));
    glDepthFunc(GL_NEVER); /* 0x200: still non-zero, so TRUE as a boolean */
    state("set_DEPTH_FUNC_NEVER", GL_DEPTH_FUNC, 1, K_INT, D(GL_NEVER));
    glDepthMask(GL_FALSE);
    state("set_DEPTH_WRITEMASK", GL_DEPTH_WRITEMASK, 1, K_BOOL, D(0));
    glDepthMask(7); /* any non-zero is TRUE */
    state("set_DEPTH_WRITEMASK_7", GL_DEPTH_WRITEMASK, 1, K_BOOL, D(1));
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
    state("set_COLOR_WRITEMASK", GL_COLOR_WRITEMASK, 4, K_BOOL, D(1, 0, 1, 0));
    glStencilMask(0x5A);
    state("set_STENCIL_WRITEMASK", GL_STENCIL_WRITEMASK, 1, K_INT, D(0x5A));
    /* Masks above INT_MAX: the bit pattern, INT_MAX (clamped, as Mesa does), or masked to the
     * stencil bits. */
    glStencilMask(0xFFFFFF00u);
    GLint sm = get_i(GL_STENCIL_WRITEMASK);
    check(sm == -256 || sm == 0x7FFFFFFF || sm == 0, "set_STENCIL_WRITEMASK_0xffffff00",
          "expected -256, 0x7fffffff or 0, got 0x%x", sm);
    double dm = 0;
    glGetDoublev(GL_STENCIL_WRITEMASK, &dm);
    check(dm == 4294967040.0 || dm == 0, "set_STENCIL_WRITEMASK_0xffffff00_getd", "expected 4294967040 or 0, got %.1f",
          dm);
    glStencilMask(0xFFFFFFFFu);
    sm = get_i(GL_STENCIL_WRITEMASK);
    check(sm == -1 || sm == 0x7FFFFFFF || sm == 0xFF, "set_STENCIL_WRITEMASK_0xffffffff",
          "expected -1, 0x7fffffff or 0xff, got 0x%x", sm);
    glCullFace(GL_FRONT_AND_BACK);
    state("set_CULL_FACE_MODE", GL_CULL_FACE_MODE, 1, K_INT, D(GL_FRONT_AND_BACK));
    glFrontFace(GL_CW);
    state("set_FRONT_FACE", GL_FRONT_FACE, 1, K_INT, D(GL_CW));
    glShadeModel(GL_FLAT);
    state("set_SHADE_MODEL", GL_SHADE_MODEL, 1, K_INT, D(GL_FLAT));
    glMatrixMode(GL_TEXTURE);
    state("set_MATRIX_MODE_TEXTURE", GL_MATRIX_MODE, 1, K_INT, D(GL_TEXTURE));
    glMatrixMode(GL_PROJECTION);
    state("set_MATRIX_MODE_PROJECTION", GL_MATRIX_MODE, 1, K_INT, D(GL_PROJECTION));
    glMatrixMode(GL_MODELVIEW);

    /* Stack depths. */
    glPushMatrix();
    glPushMatrix();
    state("push_MODELVIEW_STACK_DEPTH", GL_MODELVIEW_STACK_DEPTH, 1, K_INT, D(3));
    glPopMatrix();
    glPopMatrix();
    state("pop_MODELVIEW_STACK_DEPTH", GL_MODELVIEW_STACK_DEPTH, 1, K_INT, D(1));
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    state("push_PROJECTION_STACK_DEPTH", GL_PROJECTION_STACK_DEPTH, 1, K_INT, D(2));
    glPopMatrix();
    glMatrixMode(GL_TEXTURE);
    glPushMatrix();
    state("push_TEXTURE_STACK_DEPTH", GL_TEXTURE_STACK_DEPTH, 1, K_INT, D(2));
    glPopMatrix();
    state("pop_TEXTURE_STACK_DEPTH", GL_TEXTURE_STACK_DEPTH, 1, K_INT, D(1));
    glMatrixMode(GL_MODELVIEW);

    /* Pixel store. */
    static const GLenum packs[2][8] = {
        {GL_PACK_SWAP_BYTES, GL_PACK_LSB_FIRST, GL_PACK_ROW_LENGTH, GL_PACK_SKIP_ROWS, GL_PACK_SKIP_PIXELS,
         GL_PACK_ALIGNMENT, GL_PACK_IMAGE_HEIGHT, GL_PACK_SKIP_IMAGES},
        {GL_UNPACK_SWAP_BYTES, GL_UNPACK_LSB_FIRST, GL_UNPACK_ROW_LENGTH, GL_UNPACK_SKIP_ROWS, GL_UNPACK_SKIP_PIXELS,
         GL_UNPACK_ALIGNMENT, GL_UNPACK_IMAGE_HEIGHT, GL_UNPACK_SKIP_IMAGES},
    };
    static const char *pnames[8] = {"SWAP_BYTES", "LSB_FIRST",  "ROW_LENGTH",   "SKIP_ROWS",
                                    "SKIP_PIXELS", "ALIGNMENT", "IMAGE_HEIGHT", "SKIP_IMAGES"};
    static const int vals[8] = {1, 1, 7, 2, 3, 8, 5, 1};
    static const int defaults[8] = {0, 0, 0, 0, 0, 4, 0, 0};
    for (int dir = 0; dir < 2; dir++)
        for (int i = 0; i < 8; i++) {
            glPixelStorei(packs[dir][i], vals[i]);
            state(N("set_%sPACK_%s", dir ? "UN" : "", pnames[i]), packs[dir][i], 1, i < 2 ? K_BOOL : K_INT,
                  D(vals[i]));
            glPixelStorei(packs[dir][i], defaults[i]);
        }
    static const int aligns[3] = {1, 2, 8};
    for (int i = 0; i < 3; i++) {
        glPixelStorei(GL_PACK_ALIGNMENT, aligns[i]);
        check_int(N("set_PACK_ALIGNMENT_%d", aligns[i]), aligns[i], get_i(GL_PACK_ALIGNMENT));
    }
    glPixelStoref(GL_PACK_ROW_LENGTH, 6.6f); /* integer parameters take the rounded value */
    check_int("glPixelStoref_ROW_LENGTH_6.6_is_7", 7, get_i(GL_PACK_ROW_LENGTH));
    glPixelStoref(GL_PACK_SWAP_BYTES, 0.25f); /* booleans: non-zero is TRUE */
    check_int("glPixelStoref_SWAP_BYTES_0.25_is_true", 1, get_i(GL_PACK_SWAP_BYTES));
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    glPixelStorei(GL_PACK_SWAP_BYTES, 0);

    /* Capabilities: each one toggled. */
    for (unsigned i = 0; i < sizeof CAPS / sizeof CAPS[0]; i++) {
        int flipped = !cap_initial(CAPS[i]);
        if (flipped)
            glEnable(CAPS[i]);
        else
            glDisable(CAPS[i]);
        GLboolean is = glIsEnabled(CAPS[i]);
        check(is == flipped, N("set_cap_0x%04x_glIsEnabled", CAPS[i]), "expected %d, got %d", flipped, is);
        state(N("set_cap_0x%04x", CAPS[i]), CAPS[i], 1, K_BOOL, D(flipped));
        if (flipped)
            glDisable(CAPS[i]);
        else
            glEnable(CAPS[i]);
        check(glIsEnabled(CAPS[i]) == !flipped, N("restore_cap_0x%04x", CAPS[i]), "expected %d, got the opposite",
              !flipped);
    }
    check_error("changes_no_error", GL_NO_ERROR);
}

static void transpose(const double *m, double *t) {
    for (int c = 0; c < 4; c++)
        for (int r = 0; r < 4; r++)
            t[r * 4 + c] = m[c * 4 + r];
}

static void test_matrices(void) {
    double t[16];
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(1, 2, 3);
    glScalef(2, 3, 4);
    glRotatef(90, 0, 0, 1);
    /* T * S * R, column-major: rows (0,-2,0,1), (3,0,0,2), (0,0,4,3), (0,0,0,1). */
    static const double tsr[16] = {0, 3, 0, 0, -2, 0, 0, 0, 0, 0, 4, 0, 1, 2, 3, 1};
    state_tol("MODELVIEW_translate_scale_rotate", GL_MODELVIEW_MATRIX, 16, K_FLOAT, tsr, 1e-5);
    transpose(tsr, t);
    state_tol("TRANSPOSE_MODELVIEW_translate_scale_rotate", GL_TRANSPOSE_MODELVIEW_MATRIX, 16, K_FLOAT, t, 1e-5);

    glLoadIdentity();
    glTranslatef(1, 2, 3);
    glScalef(2, 3, 4);
    glRotatef(90, 0, 0, 2); /* the axis is normalized */
    state_tol("MODELVIEW_rotate_unnormalized_axis", GL_MODELVIEW_MATRIX, 16, K_FLOAT, tsr, 1e-5);

    glLoadIdentity();
    glRotatef(90, 1, 0, 0); /* y -> z, z -> -y */
    state_tol("MODELVIEW_rotate_x_90", GL_MODELVIEW_MATRIX, 16, K_FLOAT,
              D(1, 0, 0, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1), 1e-5);

    /* Row-major A = (1..16); loading it transposed gives column-major storage A[r][c] at c*4+r. */
    static const float a_rows[16] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16};
    static const double a_cols[16] = {1, 5, 9, 13, 2, 6, 10, 14, 3, 7, 11, 15, 4, 8, 12, 16};
    glLoadTransposeMatrixf(a_rows);
    state("LoadTransposeMatrixf", GL_MODELVIEW_MATRIX, 16, K_FLOAT, a_cols);
    state("LoadTransposeMatrixf_TRANSPOSE_query", GL_TRANSPOSE_MODELVIEW_MATRIX, 16, K_FLOAT,
          D(1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16));
    /* A * B with B = translation (1,2,3) given row-major: column 3 becomes A*(1,2,3,1) =
     * (18, 46, 74, 102). */
    static const double b_rows[16] = {1, 0, 0, 1, 0, 1, 0, 2, 0, 0, 1, 3, 0, 0, 0, 1};
    glMultTransposeMatrixd(b_rows);
    state("MultTransposeMatrixd", GL_MODELVIEW_MATRIX, 16, K_FLOAT,
          D(1, 5, 9, 13, 2, 6, 10, 14, 3, 7, 11, 15, 18, 46, 74, 102));

    static const float a_colf[16] = {1, 5, 9, 13, 2, 6, 10, 14, 3, 7, 11, 15, 4, 8, 12, 16};
    glLoadIdentity();
    glMultMatrixf(a_colf);
    state("MultMatrixf_on_identity", GL_MODELVIEW_MATRIX, 16, K_FLOAT, a_cols);
    static const double a_cold[16] = {1, 5, 9, 13, 2, 6, 10, 14, 3, 7, 11, 15, 4, 8, 12, 16};
    glLoadMatrixd(a_cold);
    state("LoadMatrixd", GL_MODELVIEW_MATRIX, 16, K_FLOAT, a_cols);
    glLoadIdentity();

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -1, 1, 1, 3);
    /* 2n/(r-l) = 1, 2n/(t-b) = 1, -(f+n)/(f-n) = -2, -2fn/(f-n) = -3, w' = -z. */
    state("PROJECTION_frustum", GL_PROJECTION_MATRIX, 16, K_FLOAT, D(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, -2, -1, 0, 0, -3, 0));
    state("TRANSPOSE_PROJECTION_frustum", GL_TRANSPOSE_PROJECTION_MATRIX, 16, K_FLOAT,
          D(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, -2, -3, 0, 0, -1, 0));
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    state("PROJECTION_ortho", GL_PROJECTION_MATRIX, 16, K_FLOAT,
          D(2.0 / W, 0, 0, 0, 0, 2.0 / H, 0, 0, 0, 0, -1, 0, -1, -1, 0, 1));
    glLoadIdentity();

    glMatrixMode(GL_TEXTURE);
    glTranslatef(1, 2, 3);
    state("TEXTURE_translate", GL_TEXTURE_MATRIX, 16, K_FLOAT, D(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1, 2, 3, 1));
    state("TRANSPOSE_TEXTURE_translate", GL_TRANSPOSE_TEXTURE_MATRIX, 16, K_FLOAT,
          D(1, 0, 0, 1, 0, 1, 0, 2, 0, 0, 1, 3, 0, 0, 0, 1));
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    check_error("matrices_no_error", GL_NO_ERROR);
}

static void test_attribute_conversions(void) {
    /* Table 2.9: unsigned c/(2^b-1), signed (2c+1)/(2^b-1). */
    glColor4ub(255, 128, 0, 1);
    state("Color4ub", GL_CURRENT_COLOR, 4, K_NORM, D(1, 128 / 255.0, 0, 1 / 255.0));
    glColor3ub(51, 0, 255);
    state("Color3ub_alpha_1", GL_CURRENT_COLOR, 4, K_NORM, D(0.2, 0, 1, 1));
    glColor3b(127, -128, 0);
    state("Color3b", GL_CURRENT_COLOR, 4, K_NORM, D((2 * 127 + 1) / 255.0, (2 * -128 + 1) / 255.0, 1 / 255.0, 1));
    glColor4b(-1, 63, 127, -128);
    state("Color4b", GL_CURRENT_COLOR, 4, K_NORM, D(-1 / 255.0, 127 / 255.0, 1, -1));
    glColor4us(65535, 32768, 0, 1);
    state("Color4us", GL_CURRENT_COLOR, 4, K_NORM, D(1, 32768 / 65535.0, 0, 1 / 65535.0));
    glColor4ui(0xFFFFFFFFu, 0x80000000u, 0, 1);
    state("Color4ui", GL_CURRENT_COLOR, 4, K_NORM, D(1, 2147483648.0 / 4294967295.0, 0, 1 / 4294967295.0));
    glColor3s(32767, -32768, 0);
    state("Color3s", GL_CURRENT_COLOR, 4, K_NORM, D(1, -1, 1 / 65535.0, 1));
    glColor3i(2147483647, -2147483647 - 1, 0);
    state("Color3i", GL_CURRENT_COLOR, 4, K_NORM, D(1, -1, 1 / 4294967295.0, 1));
    glColor3d(0.3, 0.6, 0.9);
    state("Color3d", GL_CURRENT_COLOR, 4, K_NORM, D(0.3, 0.6, 0.9, 1));
    static const GLubyte ubv[4] = {0, 51, 102, 255};
    glColor4ubv(ubv);
    state("Color4ubv", GL_CURRENT_COLOR, 4, K_NORM, D(0, 0.2, 0.4, 1));

    glNormal3b(127, -128, 0);
    state("Normal3b", GL_CURRENT_NORMAL, 3, K_NORM, D(1, -1, 1 / 255.0));
    glNormal3s(32767, -32768, 0);
    state("Normal3s", GL_CURRENT_NORMAL, 3, K_NORM, D(1, -1, 1 / 65535.0));
    glNormal3i(2147483647, -2147483647 - 1, 0);
    state("Normal3i", GL_CURRENT_NORMAL, 3, K_NORM, D(1, -1, 1 / 4294967295.0));
    glNormal3d(0, 0.6, -0.8);
    state("Normal3d", GL_CURRENT_NORMAL, 3, K_NORM, D(0, 0.6, -0.8));

    glTexCoord2i(3, 4);
    state("TexCoord2i", GL_CURRENT_TEXTURE_COORDS, 4, K_FLOAT, D(3, 4, 0, 1));
    glTexCoord1s(7);
    state("TexCoord1s", GL_CURRENT_TEXTURE_COORDS, 4, K_FLOAT, D(7, 0, 0, 1));
    glTexCoord3d(1.25, -2.75, 3.4);
    state("TexCoord3d", GL_CURRENT_TEXTURE_COORDS, 4, K_FLOAT, D(1.25, -2.75, 3.4, 1));
    glTexCoord4i(-5, 6, -7, 8);
    state("TexCoord4i", GL_CURRENT_TEXTURE_COORDS, 4, K_FLOAT, D(-5, 6, -7, 8));

    /* Attributes set between glBegin and glEnd are the current values afterwards. */
    glBegin(GL_POINTS);
    glColor4ub(0, 255, 0, 255);
    glNormal3f(1, 0, 0);
    glTexCoord2f(0.25f, 0.75f);
    glVertex2f(-10, -10);
    glEnd();
    state("Color_inside_begin_end", GL_CURRENT_COLOR, 4, K_NORM, D(0, 1, 0, 1));
    state("Normal_inside_begin_end", GL_CURRENT_NORMAL, 3, K_NORM, D(1, 0, 0));
    state("TexCoord_inside_begin_end", GL_CURRENT_TEXTURE_COORDS, 4, K_FLOAT, D(0.25, 0.75, 0, 1));
    check_error("attributes_no_error", GL_NO_ERROR);
}

/* Vertex array state (tables 6.6 - 6.8): every size, type and stride, initially and after the
 * pointer commands. */
static void test_arrays(void) {
    state("init_VERTEX_ARRAY_SIZE", GL_VERTEX_ARRAY_SIZE, 1, K_INT, D(4));
    state("init_VERTEX_ARRAY_TYPE", GL_VERTEX_ARRAY_TYPE, 1, K_INT, D(GL_FLOAT));
    state("init_NORMAL_ARRAY_TYPE", GL_NORMAL_ARRAY_TYPE, 1, K_INT, D(GL_FLOAT));
    state("init_COLOR_ARRAY_SIZE", GL_COLOR_ARRAY_SIZE, 1, K_INT, D(4));
    state("init_SECONDARY_COLOR_ARRAY_SIZE", GL_SECONDARY_COLOR_ARRAY_SIZE, 1, K_INT, D(3));
    state("init_SECONDARY_COLOR_ARRAY_TYPE", GL_SECONDARY_COLOR_ARRAY_TYPE, 1, K_INT, D(GL_FLOAT));
    state("init_SECONDARY_COLOR_ARRAY_STRIDE", GL_SECONDARY_COLOR_ARRAY_STRIDE, 1, K_INT, D(0));
    state("init_INDEX_ARRAY_TYPE", GL_INDEX_ARRAY_TYPE, 1, K_INT, D(GL_FLOAT));
    state("init_INDEX_ARRAY_STRIDE", GL_INDEX_ARRAY_STRIDE, 1, K_INT, D(0));
    state("init_TEXTURE_COORD_ARRAY_SIZE", GL_TEXTURE_COORD_ARRAY_SIZE, 1, K_INT, D(4));
    state("init_FOG_COORD_ARRAY_TYPE", GL_FOG_COORDINATE_ARRAY_TYPE, 1, K_INT, D(GL_FLOAT));

    static GLubyte mem[64];
    glVertexPointer(2, GL_FLOAT, 12, mem);
    glNormalPointer(GL_BYTE, 6, mem);
    glColorPointer(3, GL_UNSIGNED_BYTE, 16, mem);
    glSecondaryColorPointer(3, GL_SHORT, 32, mem);
    glIndexPointer(GL_SHORT, 10, mem);
    glTexCoordPointer(3, GL_SHORT, 18, mem);
    glEdgeFlagPointer(4, mem);
    glFogCoordPointer(GL_DOUBLE, 8, mem);
    state("set_VERTEX_ARRAY_SIZE", GL_VERTEX_ARRAY_SIZE, 1, K_INT, D(2));
    state("set_VERTEX_ARRAY_STRIDE", GL_VERTEX_ARRAY_STRIDE, 1, K_INT, D(12));
    state("set_NORMAL_ARRAY_TYPE", GL_NORMAL_ARRAY_TYPE, 1, K_INT, D(GL_BYTE));
    state("set_NORMAL_ARRAY_STRIDE", GL_NORMAL_ARRAY_STRIDE, 1, K_INT, D(6));
    state("set_COLOR_ARRAY_SIZE", GL_COLOR_ARRAY_SIZE, 1, K_INT, D(3));
    state("set_COLOR_ARRAY_TYPE", GL_COLOR_ARRAY_TYPE, 1, K_INT, D(GL_UNSIGNED_BYTE));
    state("set_COLOR_ARRAY_STRIDE", GL_COLOR_ARRAY_STRIDE, 1, K_INT, D(16));
    state("set_SECONDARY_COLOR_ARRAY_SIZE", GL_SECONDARY_COLOR_ARRAY_SIZE, 1, K_INT, D(3));
    state("set_SECONDARY_COLOR_ARRAY_TYPE", GL_SECONDARY_COLOR_ARRAY_TYPE, 1, K_INT, D(GL_SHORT));
    state("set_SECONDARY_COLOR_ARRAY_STRIDE", GL_SECONDARY_COLOR_ARRAY_STRIDE, 1, K_INT, D(32));
    state("set_INDEX_ARRAY_TYPE", GL_INDEX_ARRAY_TYPE, 1, K_INT, D(GL_SHORT));
    state("set_INDEX_ARRAY_STRIDE", GL_INDEX_ARRAY_STRIDE, 1, K_INT, D(10));
    state("set_TEXTURE_COORD_ARRAY_SIZE", GL_TEXTURE_COORD_ARRAY_SIZE, 1, K_INT, D(3));
    state("set_TEXTURE_COORD_ARRAY_TYPE", GL_TEXTURE_COORD_ARRAY_TYPE, 1, K_INT, D(GL_SHORT));
    state("set_TEXTURE_COORD_ARRAY_STRIDE", GL_TEXTURE_COORD_ARRAY_STRIDE, 1, K_INT, D(18));
    state("set_EDGE_FLAG_ARRAY_STRIDE", GL_EDGE_FLAG_ARRAY_STRIDE, 1, K_INT, D(4));
    state("set_FOG_COORD_ARRAY_TYPE", GL_FOG_COORDINATE_ARRAY_TYPE, 1, K_INT, D(GL_DOUBLE));
    state("set_FOG_COORD_ARRAY_STRIDE", GL_FOG_COORDINATE_ARRAY_STRIDE, 1, K_INT, D(8));

    /* Mesa's leniency, kept (docs/COVERAGE.md): glEnable/glDisable switch the client arrays as
     * glEnableClientState/glDisableClientState do. */
    static const GLenum arrays[] = {GL_VERTEX_ARRAY,         GL_NORMAL_ARRAY,    GL_COLOR_ARRAY,
                                    GL_SECONDARY_COLOR_ARRAY, GL_INDEX_ARRAY,     GL_TEXTURE_COORD_ARRAY,
                                    GL_EDGE_FLAG_ARRAY,      GL_FOG_COORDINATE_ARRAY};
    for (unsigned i = 0; i < sizeof arrays / sizeof arrays[0]; i++) {
        drain_errors();
        glEnable(arrays[i]);
        check_error(N("glEnable_array_0x%x_no_error", arrays[i]), GL_NO_ERROR);
        check_int(N("glEnable_array_0x%x_enabled", arrays[i]), GL_TRUE, glIsEnabled(arrays[i]));
        glDisable(arrays[i]);
        check_int(N("glDisable_array_0x%x_disabled", arrays[i]), GL_FALSE, glIsEnabled(arrays[i]));
        glEnableClientState(arrays[i]);
        glDisable(arrays[i]);
        check_int(N("glDisable_after_EnableClientState_0x%x", arrays[i]), GL_FALSE, glIsEnabled(arrays[i]));
    }
    glBegin(GL_POINTS);
    glEnable(GL_VERTEX_ARRAY);
    glEnd();
    check_error("glEnable_array_inside_begin_end", GL_INVALID_OPERATION);
    check_int("glEnable_array_inside_begin_end_not_enabled", GL_FALSE, glIsEnabled(GL_VERTEX_ARRAY));
}

/* Mesa's leniency, kept (docs/COVERAGE.md): the scalar forms of the parameter commands take a
 * vector parameter as (param, 0, 0, 0); the integer forms convert colors as their iv forms
 * (i -> (2i + 1) / (2^32 - 1)). Each is read back through its vector query. */
static void test_scalar_vector_params(void) {
    const double i1 = 3.0 / 4294967295.0; /* (2 * 1 + 1) / (2^32 - 1) */
    float v[4];
#define SCALAR(name, call, query, e0)                                                                              \
    do {                                                                                                           \
        drain_errors();                                                                                            \
        call;                                                                                                      \
        check_error(name "_no_error", GL_NO_ERROR);                                                                \
        v[0] = v[1] = v[2] = v[3] = -7;                                                                            \
        query;                                                                                                     \
        check(fabs(v[0] - (e0)) <= 1e-6 * fabs(e0) && v[1] == 0 && v[2] == 0 && (v[3] == 0), name,                 \
              "expected (%g, 0, 0, 0), got (%g, %g, %g, %g)", (double)(e0), v[0], v[1], v[2], v[3]);               \
    } while (0)
    SCALAR("glMaterialf_AMBIENT", glMaterialf(GL_FRONT, GL_AMBIENT, 0.5f), glGetMaterialfv(GL_FRONT, GL_AMBIENT, v),
           0.5);
    SCALAR("glMateriali_EMISSION", glMateriali(GL_BACK, GL_EMISSION, 1), glGetMaterialfv(GL_BACK, GL_EMISSION, v), i1);
    SCALAR("glLightf_DIFFUSE", glLightf(GL_LIGHT1, GL_DIFFUSE, 0.25f), glGetLightfv(GL_LIGHT1, GL_DIFFUSE, v), 0.25);
    SCALAR("glLighti_SPECULAR", glLighti(GL_LIGHT1, GL_SPECULAR, 1), glGetLightfv(GL_LIGHT1, GL_SPECULAR, v), i1);
    SCALAR("glLightModelf_AMBIENT", glLightModelf(GL_LIGHT_MODEL_AMBIENT, 0.75f),
           glGetFloatv(GL_LIGHT_MODEL_AMBIENT, v), 0.75);
    SCALAR("glLightModeli_AMBIENT", glLightModeli(GL_LIGHT_MODEL_AMBIENT, 1), glGetFloatv(GL_LIGHT_MODEL_AMBIENT, v),
           i1);
    SCALAR("glTexGenf_OBJECT_PLANE", glTexGenf(GL_S, GL_OBJECT_PLANE, 2.5f), glGetTexGenfv(GL_S, GL_OBJECT_PLANE, v),
           2.5);
    SCALAR("glTexGend_OBJECT_PLANE", glTexGend(GL_T, GL_OBJECT_PLANE, -1.5), glGetTexGenfv(GL_T, GL_OBJECT_PLANE, v),
           -1.5);
    SCALAR("glTexGeni_EYE_PLANE", glTexGeni(GL_R, GL_EYE_PLANE, 3), glGetTexGenfv(GL_R, GL_EYE_PLANE, v), 3);
    SCALAR("glFogf_COLOR", glFogf(GL_FOG_COLOR, 0.5f), glGetFloatv(GL_FOG_COLOR, v), 0.5);
    SCALAR("glFogi_COLOR", glFogi(GL_FOG_COLOR, 1), glGetFloatv(GL_FOG_COLOR, v), i1);
    SCALAR("glTexParameterf_BORDER_COLOR", glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, 0.5f),
           glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, v), 0.5);
    SCALAR("glTexParameteri_BORDER_COLOR", glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, 1),
           glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, v), i1);
    v[3] = 0;
    SCALAR("glPointParameterf_DISTANCE_ATTENUATION", glPointParameterf(GL_POINT_DISTANCE_ATTENUATION, 0.5f),
           (glGetFloatv(GL_POINT_DISTANCE_ATTENUATION, v), v[3] = 0), 0.5);
#undef SCALAR
    /* Scalar parameters keep their range checks. */
    glMaterialf(GL_FRONT, GL_SHININESS, 200);
    check_error("glMaterialf_SHININESS_200", GL_INVALID_VALUE);
    glLightf(GL_LIGHT0, 0x1234, 1);
    check_error("glLightf_bad_pname", GL_INVALID_ENUM);
    glPointParameterf(GL_POINT_DISTANCE_ATTENUATION, 1);
    glLightModelf(GL_LIGHT_MODEL_AMBIENT, 0.2f); /* back to something near the initial state */
}

/* glMaterial against GL_COLOR_MATERIAL, as Mesa (llvmpipe and softpipe) leaves the material
 * (measured with glGetMaterialfv; docs/COVERAGE.md "Where the spec leaves latitude"): a
 * glMaterial given just before glEnable(GL_COLOR_MATERIAL) survives the enable's copy of the
 * current color, until a synchronizing command (a draw, a query of current values, a state
 * command while vertices of an earlier draw are buffered) finds the current color changed;
 * while color material is on, glMaterial of a tracked parameter is ignored. */
static void diffuse_is(const char *name, float r, float g, float b) {
    GLfloat d[4] = {-1, -1, -1, -1};
    glGetMaterialfv(GL_FRONT, GL_DIFFUSE, d);
    check(d[0] == r && d[1] == g && d[2] == b, name, "expected %g %g %g, got %g %g %g", r, g, b, d[0], d[1], d[2]);
}

static void test_color_material(void) {
    static const GLfloat red[4] = {1, 0, 0, 1}, green[4] = {0, 1, 0, 1}, blue[4] = {0, 0, 1, 1};
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glColor4f(1, 1, 1, 1);
    /* Sends on what earlier draws left buffered (Mesa holds their vertices until a state
     * command, which would synchronize the glMaterial below): nothing pending after it. */
    glFinish();
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, red);
    glEnable(GL_COLOR_MATERIAL);
    diffuse_is("color_material_enable_keeps_glMaterial", 1, 0, 0);
    glColor4f(1, 1, 1, 1);
    diffuse_is("color_material_unchanged_color_keeps_it", 1, 0, 0);
    glColor4fv(green);
    glColor4f(1, 1, 1, 1);
    diffuse_is("color_material_color_changed_back_keeps_it", 1, 0, 0);
    glColor4fv(green);
    diffuse_is("color_material_changed_color_tracked", 0, 1, 0);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, blue);
    diffuse_is("color_material_glMaterial_of_tracked_ignored", 0, 1, 0);
    glDisable(GL_COLOR_MATERIAL);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, red);
    glBegin(GL_POINTS); /* synchronizes: the enable's copy wins */
    glEnd();
    glEnable(GL_COLOR_MATERIAL);
    diffuse_is("color_material_enable_after_a_draw_copies_color", 0, 1, 0);
    glDisable(GL_COLOR_MATERIAL);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, red);
    GLfloat cur[4];
    glGetFloatv(GL_CURRENT_COLOR, cur);
    glEnable(GL_COLOR_MATERIAL);
    diffuse_is("color_material_enable_after_a_query_copies_color", 0, 1, 0);
    glDisable(GL_COLOR_MATERIAL);
    glColor4f(1, 1, 1, 1);
    check_error("color_material_no_error", GL_NO_ERROR);
}

int main(void) {
    static unsigned char buf[W * H * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!check(ctx && OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H), "setup", "a current context"))
        return api_done();
    check_error("initially_no_error", GL_NO_ERROR);
    test_initial();
    test_changes();
    test_matrices();
    test_attribute_conversions();
    test_arrays();
    test_scalar_vector_params();
    test_color_material();
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(ctx);
    return api_done();
}
