/* glGetError semantics (GL 1.5 section 2.5): INVALID_ENUM / INVALID_VALUE / INVALID_OPERATION
 * for the listed commands, the failing command has no effect, commands between glBegin and
 * glEnd are errors and ignored, the first error sticks and is returned once; glGetString. */
#include "check.h"

#define W 8
#define H 8

static GLint get_i(GLenum pname) {
    GLint v[16];
    for (int i = 0; i < 16; i++)
        v[i] = -12345;
    glGetIntegerv(pname, v);
    return v[0];
}

/* After a failing call: its error now, then GL_NO_ERROR (the flag is reset by reading). */
static void expect_error(const char *name, GLenum e) {
    check_error(N("%s_error", name), e);
    check_error(N("%s_then_no_error", name), GL_NO_ERROR);
}

static void test_invalid_enum(void) {
    drain_errors();
    glEnable(0x1234);
    expect_error("glEnable_0x1234", GL_INVALID_ENUM);
    glDisable(0x1234);
    expect_error("glDisable_0x1234", GL_INVALID_ENUM);
    GLboolean en = glIsEnabled(0x1234);
    expect_error("glIsEnabled_0x1234", GL_INVALID_ENUM);
    check_int("glIsEnabled_0x1234_false", GL_FALSE, en);

    glDepthFunc(GL_LEQUAL);
    glDepthFunc(0);
    expect_error("glDepthFunc_0", GL_INVALID_ENUM);
    check_int("glDepthFunc_0_keeps_LEQUAL", GL_LEQUAL, get_i(GL_DEPTH_FUNC));
    glDepthFunc(GL_ALWAYS + 1);
    expect_error("glDepthFunc_ALWAYS+1", GL_INVALID_ENUM);
    check_int("glDepthFunc_ALWAYS+1_keeps_LEQUAL", GL_LEQUAL, get_i(GL_DEPTH_FUNC));
    glDepthFunc(GL_LESS);

    glMatrixMode(GL_PROJECTION);
    glMatrixMode(0);
    expect_error("glMatrixMode_0", GL_INVALID_ENUM);
    check_int("glMatrixMode_0_keeps_PROJECTION", GL_PROJECTION, get_i(GL_MATRIX_MODE));
    glMatrixMode(GL_MODELVIEW);

    glShadeModel(GL_FLAT);
    glShadeModel(0);
    expect_error("glShadeModel_0", GL_INVALID_ENUM);
    check_int("glShadeModel_0_keeps_FLAT", GL_FLAT, get_i(GL_SHADE_MODEL));
    glShadeModel(GL_SMOOTH);

    glCullFace(GL_FRONT);
    glCullFace(0);
    expect_error("glCullFace_0", GL_INVALID_ENUM);
    check_int("glCullFace_0_keeps_FRONT", GL_FRONT, get_i(GL_CULL_FACE_MODE));
    glCullFace(GL_BACK);

    glFrontFace(GL_CW);
    glFrontFace(0);
    expect_error("glFrontFace_0", GL_INVALID_ENUM);
    check_int("glFrontFace_0_keeps_CW", GL_CW, get_i(GL_FRONT_FACE));
    glFrontFace(GL_CCW);

    GLint v[4] = {-7, -7, -7, -7};
    glGetIntegerv(0x1234, v);
    expect_error("glGetIntegerv_0x1234", GL_INVALID_ENUM);
    check_true("glGetIntegerv_0x1234_writes_nothing", v[0] == -7 && v[1] == -7, "the destination untouched");
    GLfloat f = -7;
    glGetFloatv(0x1234, &f);
    expect_error("glGetFloatv_0x1234", GL_INVALID_ENUM);
    GLdouble d = -7;
    glGetDoublev(0x1234, &d);
    expect_error("glGetDoublev_0x1234", GL_INVALID_ENUM);
    GLboolean bo = 7;
    glGetBooleanv(0x1234, &bo);
    expect_error("glGetBooleanv_0x1234", GL_INVALID_ENUM);
    check_true("glGet_0x1234_write_nothing", f == -7 && d == -7 && bo == 7, "the destinations untouched");

    const GLubyte *s = glGetString(0);
    expect_error("glGetString_0", GL_INVALID_ENUM);
    check_ptr("glGetString_0_null", NULL, s);

    unsigned char px[16];
    memset(px, 0xEE, sizeof px);
    glReadPixels(0, 0, 1, 1, 0x1234, GL_UNSIGNED_BYTE, px);
    expect_error("glReadPixels_bad_format", GL_INVALID_ENUM);
    glReadPixels(0, 0, 1, 1, GL_RGBA, 0x1234, px);
    expect_error("glReadPixels_bad_type", GL_INVALID_ENUM);
    check_true("glReadPixels_bad_enums_write_nothing", px[0] == 0xEE && px[3] == 0xEE && px[15] == 0xEE,
               "the destination untouched");

    glPixelStorei(0x1234, 1);
    expect_error("glPixelStorei_bad_pname", GL_INVALID_ENUM);
}

static void test_invalid_value(void) {
    drain_errors();
    glViewport(1, 2, 3, 4);
    glViewport(0, 0, -1, 1);
    expect_error("glViewport_negative_width", GL_INVALID_VALUE);
    glViewport(0, 0, 1, -1);
    expect_error("glViewport_negative_height", GL_INVALID_VALUE);
    GLint vp[4] = {0};
    glGetIntegerv(GL_VIEWPORT, vp);
    check(vp[0] == 1 && vp[1] == 2 && vp[2] == 3 && vp[3] == 4, "glViewport_negative_keeps_viewport",
          "expected (1,2,3,4), got (%d,%d,%d,%d)", vp[0], vp[1], vp[2], vp[3]);
    glViewport(0, 0, W, H);

    glClear(0x1);
    expect_error("glClear_0x1", GL_INVALID_VALUE);
    glClear(GL_COLOR_BUFFER_BIT | 0x80000000u);
    expect_error("glClear_color_plus_bad_bit", GL_INVALID_VALUE);

    glPixelStorei(GL_PACK_ALIGNMENT, 3);
    expect_error("glPixelStorei_PACK_ALIGNMENT_3", GL_INVALID_VALUE);
    check_int("glPixelStorei_PACK_ALIGNMENT_3_keeps_4", 4, get_i(GL_PACK_ALIGNMENT));
    glPixelStorei(GL_UNPACK_ALIGNMENT, 0);
    expect_error("glPixelStorei_UNPACK_ALIGNMENT_0", GL_INVALID_VALUE);
    glPixelStorei(GL_PACK_ROW_LENGTH, -1);
    expect_error("glPixelStorei_PACK_ROW_LENGTH_-1", GL_INVALID_VALUE);
    check_int("glPixelStorei_PACK_ROW_LENGTH_-1_keeps_0", 0, get_i(GL_PACK_ROW_LENGTH));

    unsigned char px[64];
    memset(px, 0xEE, sizeof px);
    glReadPixels(0, 0, -1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    expect_error("glReadPixels_width_-1", GL_INVALID_VALUE);
    glReadPixels(0, 0, 1, -1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    expect_error("glReadPixels_height_-1", GL_INVALID_VALUE);
    check_true("glReadPixels_negative_writes_nothing", px[0] == 0xEE && px[3] == 0xEE, "the destination untouched");

    /* Matrices: glFrustum with near <= 0 (or far <= 0), glOrtho with l == r leave it as is. */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -1, 1, 0, 10);
    expect_error("glFrustum_near_0", GL_INVALID_VALUE);
    glFrustum(-1, 1, -1, 1, -1, 10);
    expect_error("glFrustum_near_-1", GL_INVALID_VALUE);
    glFrustum(-1, 1, -1, 1, 1, -10);
    expect_error("glFrustum_far_-10", GL_INVALID_VALUE);
    glFrustum(1, 1, -1, 1, 1, 10);
    expect_error("glFrustum_l_eq_r", GL_INVALID_VALUE);
    glOrtho(2, 2, 0, 1, -1, 1);
    expect_error("glOrtho_l_eq_r", GL_INVALID_VALUE);
    glOrtho(0, 1, 3, 3, -1, 1);
    expect_error("glOrtho_b_eq_t", GL_INVALID_VALUE);
    glOrtho(0, 1, 0, 1, 5, 5);
    expect_error("glOrtho_n_eq_f", GL_INVALID_VALUE);
    float m[16];
    glGetFloatv(GL_PROJECTION_MATRIX, m);
    int ident = 1;
    for (int i = 0; i < 16; i++)
        ident &= m[i] == ((i % 5) == 0 ? 1.0f : 0.0f);
    check_true("failed_frustum_ortho_leave_identity", ident, "the projection matrix still identity");
    glMatrixMode(GL_MODELVIEW);
}

static void test_begin_end(unsigned char *buf) {
    drain_errors();
    pixel_ortho(W, H);
    glClearColor(0, 1, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    glClearColor(1, 0, 0, 1);

#define INSIDE(name, cmd)                                                                                              \
    do {                                                                                                               \
        glBegin(GL_TRIANGLES);                                                                                         \
        cmd;                                                                                                           \
        glEnd();                                                                                                       \
        expect_error("inside_begin_end_" name, GL_INVALID_OPERATION);                                                  \
    } while (0)

    INSIDE("glEnable", glEnable(GL_DEPTH_TEST));
    check_int("inside_glEnable_ignored", GL_FALSE, glIsEnabled(GL_DEPTH_TEST));
    INSIDE("glDisable", glDisable(GL_DITHER));
    check_int("inside_glDisable_ignored", GL_TRUE, glIsEnabled(GL_DITHER));
    INSIDE("glClear", glClear(GL_COLOR_BUFFER_BIT));
    glFinish();
    check(buf[0] == 0 && buf[1] == 255 && buf[2] == 0, "inside_glClear_ignored",
          "expected the buffer still green, got (%d,%d,%d)", buf[0], buf[1], buf[2]);
    INSIDE("glViewport", glViewport(1, 2, 3, 4));
    GLint vp[4] = {0};
    glGetIntegerv(GL_VIEWPORT, vp);
    check(vp[0] == 0 && vp[1] == 0 && vp[2] == W && vp[3] == H, "inside_glViewport_ignored",
          "expected (0,0,%d,%d), got (%d,%d,%d,%d)", W, H, vp[0], vp[1], vp[2], vp[3]);
    INSIDE("glMatrixMode", glMatrixMode(GL_PROJECTION));
    check_int("inside_glMatrixMode_ignored", GL_MODELVIEW, get_i(GL_MATRIX_MODE));
    INSIDE("glPushMatrix", glPushMatrix());
    check_int("inside_glPushMatrix_ignored", 1, get_i(GL_MODELVIEW_STACK_DEPTH));
    INSIDE("glFlush", glFlush());
    INSIDE("glFinish", glFinish());
    unsigned char px[4] = {1, 2, 3, 4};
    INSIDE("glReadPixels", glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px));
    check_true("inside_glReadPixels_writes_nothing", px[0] == 1 && px[1] == 2 && px[2] == 3 && px[3] == 4,
               "the destination untouched");
    GLint iv[4] = {-7, -7, -7, -7};
    INSIDE("glGetIntegerv", glGetIntegerv(GL_VIEWPORT, iv));
    check_true("inside_glGetIntegerv_writes_nothing", iv[0] == -7 && iv[2] == -7, "the destination untouched");
    INSIDE("glDepthFunc", glDepthFunc(GL_GREATER));
    check_int("inside_glDepthFunc_ignored", GL_LESS, get_i(GL_DEPTH_FUNC));
    INSIDE("glShadeModel", glShadeModel(GL_FLAT));
    check_int("inside_glShadeModel_ignored", GL_SMOOTH, get_i(GL_SHADE_MODEL));
    INSIDE("glClearColor", glClearColor(0, 0, 1, 1));
    float cc[4] = {0};
    glGetFloatv(GL_COLOR_CLEAR_VALUE, cc);
    check(cc[0] == 1 && cc[2] == 0, "inside_glClearColor_ignored", "expected (1,0,0,1), got (%g,%g,%g,%g)", cc[0],
          cc[1], cc[2], cc[3]);
    INSIDE("glLoadIdentity", glLoadIdentity());
    INSIDE("glPixelStorei", glPixelStorei(GL_PACK_ALIGNMENT, 1));
    check_int("inside_glPixelStorei_ignored", 4, get_i(GL_PACK_ALIGNMENT));
    INSIDE("glBegin", glBegin(GL_POINTS));
    INSIDE("glListBase", glListBase(7));
    check_int("inside_glListBase_ignored", 0, get_i(GL_LIST_BASE));
    /* glRect and the array draws are single commands: an error as a whole, nothing drawn, and
     * the primitive in progress is not ended by them. */
    static const float quad[4][2] = {{0, 0}, {W, 0}, {W, H}, {0, H}};
    glVertexPointer(2, GL_FLOAT, 0, quad);
    glEnableClientState(GL_VERTEX_ARRAY);
    INSIDE("glRectf", glRectf(0, 0, W, H));
    INSIDE("glDrawArrays", glDrawArrays(GL_QUADS, 0, 4));
    static const GLubyte ix[4] = {0, 1, 2, 3};
    INSIDE("glDrawElements", glDrawElements(GL_QUADS, 4, GL_UNSIGNED_BYTE, ix));
    glDisableClientState(GL_VERTEX_ARRAY);
    glFinish();
    check(buf[0] == 0 && buf[1] == 255 && buf[2] == 0, "inside_glRect_glDrawArrays_draw_nothing",
          "expected the buffer still green, got (%d,%d,%d)", buf[0], buf[1], buf[2]);

    /* Vertex commands are allowed: a full triangle in Begin/End raises nothing. */
    glBegin(GL_TRIANGLES);
    glColor3f(1, 1, 1);
    glNormal3f(0, 0, 1);
    glTexCoord2f(0, 0);
    glVertex2f(0, 0);
    glVertex2f(1, 0);
    glVertex2f(0, 1);
    glEnd();
    check_error("vertex_commands_inside_no_error", GL_NO_ERROR);
    glEnd();
    expect_error("glEnd_without_glBegin", GL_INVALID_OPERATION);
    glBegin(GL_POLYGON + 1); /* 0xA: invalid in GL 1.5 (GL_LINES_ADJACENCY only from GL 3.2) */
    expect_error("glBegin_bad_mode", GL_INVALID_ENUM);
    glEnd(); /* the bad glBegin did not start a primitive */
    expect_error("glEnd_after_bad_glBegin", GL_INVALID_OPERATION);
    glBegin(0x1234);
    expect_error("glBegin_0x1234", GL_INVALID_ENUM);
    glEnd();
    expect_error("glEnd_after_glBegin_0x1234", GL_INVALID_OPERATION);
#undef INSIDE
}

static void test_sticky(void) {
    drain_errors();
    check_error("sticky_initially_no_error", GL_NO_ERROR);
    glEnable(0x1234);             /* INVALID_ENUM: recorded */
    glViewport(0, 0, -1, -1);     /* INVALID_VALUE: dropped, the first error sticks */
    glPixelStorei(GL_PACK_ALIGNMENT, 5);
    check_error("sticky_first_error_returned", GL_INVALID_ENUM);
    check_error("sticky_then_no_error", GL_NO_ERROR);
    check_error("sticky_still_no_error", GL_NO_ERROR);
    glClear(0x1);
    glEnable(0x1234);
    check_error("sticky_first_is_invalid_value", GL_INVALID_VALUE);
    check_error("sticky_cleared_again", GL_NO_ERROR);
}

static void test_strings(void) {
    drain_errors();
    const char *version = (const char *)glGetString(GL_VERSION);
    const char *vendor = (const char *)glGetString(GL_VENDOR);
    const char *renderer = (const char *)glGetString(GL_RENDERER);
    const char *ext = (const char *)glGetString(GL_EXTENSIONS);
    check(version && strncmp(version, "1.5", 3) == 0 && (version[3] == ' ' || version[3] == '.' || !version[3]),
          "GL_VERSION_1.5", "expected \"1.5...\", got \"%s\"", version ? version : "(null)");
    check(vendor && vendor[0], "GL_VENDOR_non_empty", "expected a non-empty string, got \"%s\"",
          vendor ? vendor : "(null)");
    check(renderer && renderer[0], "GL_RENDERER_non_empty", "expected a non-empty string, got \"%s\"",
          renderer ? renderer : "(null)");
    check(ext != NULL, "GL_EXTENSIONS_valid", "expected a (possibly empty) string, got NULL");
    if (ext) {
        size_t n = strlen(ext);
        int ok = 1;
        for (size_t i = 0; i < n; i++)
            ok &= ext[i] > ' ' || ext[i] == ' ';
        check_true("GL_EXTENSIONS_printable", ok, "space-separated printable names");
    }
    check_error("strings_no_error", GL_NO_ERROR);
    printf("info: GL_VERSION \"%s\", GL_VENDOR \"%s\", GL_RENDERER \"%s\"\n", version ? version : "(null)",
           vendor ? vendor : "(null)", renderer ? renderer : "(null)");
}

static void test_no_depth_buffer(void) {
    static unsigned char buf[W * H * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    if (!check(ctx && OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H), "nodepth_setup", "a current context"))
        return;
    check_int("nodepth_depth_bits_0", 0, get_i(GL_DEPTH_BITS));
    drain_errors();
    float d[4] = {-7, -7, -7, -7};
    glReadPixels(0, 0, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, d);
    expect_error("nodepth_glReadPixels_DEPTH_COMPONENT", GL_INVALID_OPERATION);
    check_true("nodepth_glReadPixels_writes_nothing", d[0] == -7, "the destination untouched");
    unsigned char s[4] = {7, 7, 7, 7};
    glReadPixels(0, 0, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s);
    expect_error("nostencil_glReadPixels_STENCIL_INDEX", GL_INVALID_OPERATION);
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(ctx);
}

int main(void) {
    static unsigned char buf[W * H * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!check(ctx && OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H), "setup", "a current context"))
        return api_done();
    check_error("initially_no_error", GL_NO_ERROR);
    test_invalid_enum();
    test_invalid_value();
    test_begin_end(buf);
    test_sticky();
    test_strings();
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    test_no_depth_buffer();
    OSMesaDestroyContext(ctx);
    return api_done();
}
