/* Occlusion queries (GL 1.5, 4.1.7): GL_SAMPLES_PASSED counts the fragments that pass the
 * depth and stencil tests, compared with pixel counts computed from the drawn rectangles;
 * the query errors and queries of 6.1.12. */
#include "check.h"

#define W 64
#define H 64

static GLuint result(GLuint q) {
    GLuint v = 0xDEADBEEF;
    glGetQueryObjectuiv(q, GL_QUERY_RESULT, &v);
    return v;
}

int main(void) {
    static unsigned char buf[W * H * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H)) {
        printf("FAIL context\n");
        return 1;
    }
    pixel_ortho(W, H);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    GLuint q[6];
    glGenQueries(6, q);
    check_true("genqueries_distinct", q[0] && q[0] != q[1], "nonzero distinct names");
    check_true("isquery_before_begin", !glIsQuery(q[0]), "not a query object before glBeginQuery");
    GLint bits = 0, cur = -1;
    glGetQueryiv(GL_SAMPLES_PASSED, GL_QUERY_COUNTER_BITS, &bits);
    check_true("counter_bits", bits >= 32, ">= 32 bits");

    /* A 20x10 quad on empty depth: 200 samples pass. */
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glBeginQuery(GL_SAMPLES_PASSED, q[0]);
    glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &cur);
    check_int("current_query", q[0], cur);
    check_true("isquery_after_begin", glIsQuery(q[0]), "a query object");
    quad(10, 10, 30, 20, 0.0f);
    GLuint dummy;
    glGetQueryObjectuiv(q[0], GL_QUERY_RESULT, &dummy);
    check_error("result_of_active_query_invalid_operation", GL_INVALID_OPERATION);
    glBeginQuery(GL_SAMPLES_PASSED, q[1]);
    check_error("nested_begin_invalid_operation", GL_INVALID_OPERATION);
    glEndQuery(GL_SAMPLES_PASSED);
    check_int("visible_quad_samples", 200, result(q[0]));
    GLuint avail = 0;
    glGetQueryObjectuiv(q[0], GL_QUERY_RESULT_AVAILABLE, &avail);
    check_int("result_available", 1, avail);

    /* Behind it (z = -0.5 is farther under pixel_ortho), 30x10 overlapping 10 columns: only
     * the 20x10 that stick out pass. */
    glBeginQuery(GL_SAMPLES_PASSED, q[1]);
    quad(20, 10, 50, 20, -0.5f);
    glEndQuery(GL_SAMPLES_PASSED);
    check_int("partly_hidden_quad_samples", 200, result(q[1]));

    /* Depth test off: every fragment counts. */
    glDisable(GL_DEPTH_TEST);
    glBeginQuery(GL_SAMPLES_PASSED, q[2]);
    quad(0, 30, 16, 40, -0.9f);
    glEndQuery(GL_SAMPLES_PASSED);
    check_int("no_depth_test_samples", 160, result(q[2]));

    /* Stencil: mark an 8x8 square, then count only inside it. */
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glColorMask(0, 0, 0, 0);
    quad(40, 40, 48, 48, 0.0f);
    glColorMask(1, 1, 1, 1);
    glStencilFunc(GL_EQUAL, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glBeginQuery(GL_SAMPLES_PASSED, q[3]);
    quad(36, 36, 60, 60, 0.0f);
    glEndQuery(GL_SAMPLES_PASSED);
    check_int("stencil_masked_samples", 64, result(q[3]));
    glDisable(GL_STENCIL_TEST);

    /* In a display list; and glDrawPixels fragments count too. */
    GLuint l = glGenLists(1);
    glNewList(l, GL_COMPILE);
    glBeginQuery(GL_SAMPLES_PASSED, q[4]);
    quad(0, 50, 5, 54, 0.0f);
    glEndQuery(GL_SAMPLES_PASSED);
    glEndList();
    check_true("list_compiles_begin", !glIsQuery(q[4]), "not begun while compiling");
    glCallList(l);
    check_int("query_in_list_samples", 20, result(q[4]));
    static GLubyte px[4 * 4 * 4];
    memset(px, 200, sizeof px);
    glRasterPos2i(2, 2);
    glBeginQuery(GL_SAMPLES_PASSED, q[5]);
    glDrawPixels(4, 4, GL_RGBA, GL_UNSIGNED_BYTE, px);
    glEndQuery(GL_SAMPLES_PASSED);
    check_int("drawpixels_samples", 16, result(q[5]));

    /* Errors. */
    drain_errors();
    glBeginQuery(GL_TEXTURE_2D, q[0]);
    check_error("begin_bad_target_invalid_enum", GL_INVALID_ENUM);
    glBeginQuery(GL_SAMPLES_PASSED, 0);
    check_error("begin_zero_invalid_operation", GL_INVALID_OPERATION);
    glEndQuery(GL_SAMPLES_PASSED);
    check_error("end_without_begin_invalid_operation", GL_INVALID_OPERATION);
    glGenQueries(-1, q);
    check_error("genqueries_negative_invalid_value", GL_INVALID_VALUE);
    glGetQueryObjectuiv(12345, GL_QUERY_RESULT, &dummy);
    check_error("result_of_unknown_query_invalid_operation", GL_INVALID_OPERATION);
    glDeleteQueries(6, q);
    check_true("deleted_not_query", !glIsQuery(q[0]), "deleted");
    OSMesaDestroyContext(ctx);
    return api_done();
}
