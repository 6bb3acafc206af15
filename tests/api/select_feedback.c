/* Selection (5.2) and feedback (5.3). Hit records and token streams are compared value by
 * value with expectations computed by hand in this file: under pixel_ortho(64, 64) object
 * (x, y) is the window position and window z = (1 - z_obj) / 2; depths in hit records are
 * round(z * (2^32 - 1)). Also gluPickMatrix (system GLU) on top of selection, and the time
 * to pick in a 100000-triangle scene. */
#include "check.h"
#include <GL/glu.h>
#include <time.h>

#define W 64
#define H 64

static GLuint sel[4096];
static GLfloat fb[4096];

/* A window depth as a hit-record word, as Mesa writes it (measured on llvmpipe and softpipe):
 * the f32 depth times 2^32, truncated to 32 bits; 5.2's z * (2^32 - 1) rounded differs by at
 * most 1 except at z = 1, a primitive on the far plane, which wraps to 0 (docs/COVERAGE.md,
 * "Where the spec leaves latitude"). */
static unsigned dz(double z) { return (unsigned)(unsigned long long)((double)(float)z * 4294967296.0); }

static void tri(float x0, float y0, float x1, float y1, float x2, float y2, float z) {
    glBegin(GL_TRIANGLES);
    glVertex3f(x0, y0, z);
    glVertex3f(x1, y1, z);
    glVertex3f(x2, y2, z);
    glEnd();
}

/* Compare `n` values of the feedback array with `want`, printing the first difference. */
static int check_stream(const char *name, const float *want, int n, int got_n, double tol) {
    if (got_n != n) {
        printf("  %s: stream:", name);
        for (int i = 0; i < got_n && i < 40; i++) printf(" %g", fb[i]);
        printf("\n");
        return check(0, name, "expected %d values, got %d", n, got_n);
    }
    for (int i = 0; i < n; i++)
        if (fabs(fb[i] - want[i]) > tol) return check(0, name, "value %d: expected %.9g, got %.9g", i, want[i], fb[i]);
    return check(1, name, "");
}

static void test_select_errors(void) {
    drain_errors();
    glRenderMode(GL_SELECT);
    check_error("select_before_selectbuffer", GL_INVALID_OPERATION);
    glRenderMode(GL_FEEDBACK);
    check_error("feedback_before_feedbackbuffer", GL_INVALID_OPERATION);
    GLint mode = 0;
    glGetIntegerv(GL_RENDER_MODE, &mode);
    check_hex("render_mode_still_render", GL_RENDER, mode);
    glRenderMode(GL_POINT);
    check_error("rendermode_bad_enum", GL_INVALID_ENUM);
    glSelectBuffer(-1, sel);
    check_error("selectbuffer_negative", GL_INVALID_VALUE);
    glFeedbackBuffer(-1, GL_2D, fb);
    check_error("feedbackbuffer_negative", GL_INVALID_VALUE);
    glFeedbackBuffer(16, GL_RGB, fb);
    check_error("feedbackbuffer_bad_type", GL_INVALID_ENUM);
    GLint max = 0;
    glGetIntegerv(GL_MAX_NAME_STACK_DEPTH, &max);
    check_true("max_name_stack_depth", max >= 64, ">= 64");

    /* Outside selection mode the name stack commands do nothing, without errors. */
    glPushName(3);
    glLoadName(4);
    glPopName();
    glPopName();
    check_error("names_ignored_in_render_mode", GL_NO_ERROR);
    GLint depth = -1;
    glGetIntegerv(GL_NAME_STACK_DEPTH, &depth);
    check_int("name_stack_empty_in_render_mode", 0, depth);

    glSelectBuffer(64, sel);
    check_error("selectbuffer_ok", GL_NO_ERROR);
    GLint size = 0;
    glGetIntegerv(GL_SELECTION_BUFFER_SIZE, &size);
    check_int("selection_buffer_size", 64, size);
    void *ptr = NULL;
    glGetPointerv(GL_SELECTION_BUFFER_POINTER, &ptr);
    check_ptr("selection_buffer_pointer", sel, ptr);
    check_int("rendermode_from_render_returns_0", 0, glRenderMode(GL_SELECT));
    glSelectBuffer(64, sel);
    check_error("selectbuffer_in_select_mode", GL_INVALID_OPERATION);
    glPopName();
    check_error("popname_empty", GL_STACK_UNDERFLOW);
    glLoadName(1);
    check_error("loadname_empty", GL_INVALID_OPERATION);
    for (int i = 0; i < max; i++) glPushName(i);
    check_error("push_to_max_ok", GL_NO_ERROR);
    glPushName(99);
    check_error("push_overflow", GL_STACK_OVERFLOW);
    glGetIntegerv(GL_NAME_STACK_DEPTH, &depth);
    check_int("name_stack_depth_max", max, depth);
    glBegin(GL_POINTS);
    glPushName(1);
    glEnd();
    check_error("pushname_inside_begin", GL_INVALID_OPERATION);
    check_int("no_hits", 0, glRenderMode(GL_RENDER));
    glGetIntegerv(GL_NAME_STACK_DEPTH, &depth);
    check_int("rendermode_clears_name_stack", 0, depth);
}

static void test_hits(void) {
    pixel_ortho(W, H);
    glDisable(GL_CULL_FACE);
    memset(sel, 0xEE, sizeof sel);
    glSelectBuffer(4096, sel);
    glRenderMode(GL_SELECT);
    glInitNames();
    glPushName(0);
    glLoadName(1);
    tri(10, 10, 30, 10, 10, 30, 0.5f); /* window z 0.25 */
    glLoadName(2);
    tri(70, 10, 90, 10, 70, 30, 0.0f); /* outside: no hit */
    glLoadName(3);
    glBegin(GL_LINES);
    glVertex3f(5, 5, -0.5f); /* 0.75 */
    glVertex3f(20, 40, 0.5f); /* 0.25 */
    glEnd();
    glLoadName(4);
    glBegin(GL_POINTS);
    glVertex3f(32, 32, 0.0f); /* 0.5 */
    glVertex3f(-1, 32, 0.0f); /* outside */
    glEnd();
    glLoadName(5);
    tri(10, 10, 30, 10, 10, 30, 2.0f); /* z_ndc -2: wholly in front of the near plane */
    glLoadName(6);
    /* Vertices at z_obj 2, 2, 0: clipped at the near plane, so the minimum is 0.0. */
    glBegin(GL_TRIANGLES);
    glVertex3f(10, 10, 2.0f);
    glVertex3f(30, 10, 2.0f);
    glVertex3f(10, 30, 0.0f);
    glEnd();
    glPushName(7);
    glPushName(8);
    glRectf(40, 40, 50, 50); /* z 0 -> 0.5 */
    glPopName();
    glPopName();
    glLoadName(9);
    tri(40, 10, 60, 10, 40, 30, -1.0f); /* on the far plane: window z 1, word 0 */
    glLoadName(10);
    glBegin(GL_TRIANGLES); /* 0.75 to the far plane: min 0.75, max 1 -> 0 */
    glVertex3f(40, 10, -0.5f);
    glVertex3f(60, 10, -1.0f);
    glVertex3f(40, 30, -1.0f);
    glEnd();
    int hits = glRenderMode(GL_RENDER);
    unsigned want[] = {1, dz(0.25), dz(0.25), 1, 1, dz(0.25), dz(0.75), 3, 1, dz(0.5), dz(0.5), 4,
                       1, 0,        dz(0.5),  6, 3, dz(0.5),  dz(0.5),  6, 7, 8,
                       1, 0,        0,        9, 1, dz(0.75), 0,        10};
    int nw = (int)(sizeof want / sizeof want[0]);
    check_int("hit_count", 7, hits);
    int ok = 1, first = -1;
    for (int i = 0; i < nw; i++)
        if (sel[i] != want[i] && first < 0) first = i, ok = 0;
    check(ok, "hit_records", "word %d: expected %u, got %u", first, first >= 0 ? want[first] : 0,
          first >= 0 ? sel[first] : 0);
    check_hex("nothing_after_records", 0xEEEEEEEEu, sel[nw]);
    printf("hit records:");
    for (int i = 0; i < nw; i++) printf(" %u", sel[i]);
    printf("\n");

    /* Culling applies in selection; the polygon mode does not. */
    glSelectBuffer(4096, sel);
    glRenderMode(GL_SELECT);
    glInitNames();
    glPushName(10);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    tri(10, 10, 10, 30, 30, 10, 0.0f); /* clockwise: culled */
    glLoadName(11);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    tri(10, 10, 30, 10, 10, 30, 0.0f); /* counter-clockwise, drawn as lines */
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glDisable(GL_CULL_FACE);
    hits = glRenderMode(GL_RENDER);
    check_true("cull_and_polygon_mode", hits == 1 && sel[0] == 1 && sel[3] == 11, "one hit, name 11");

    /* Overflow: 5 words for two 4-word records: -1, the first 5 words written. */
    memset(sel, 0xEE, sizeof sel);
    glSelectBuffer(5, sel);
    glRenderMode(GL_SELECT);
    glInitNames();
    glPushName(21);
    tri(10, 10, 30, 10, 10, 30, 0.0f);
    glLoadName(22);
    tri(10, 10, 30, 10, 10, 30, 0.0f);
    hits = glRenderMode(GL_RENDER);
    check_int("select_overflow_returns_minus_1", -1, hits);
    check_true("select_overflow_partial", sel[0] == 1 && sel[3] == 21 && sel[4] == 1 && sel[5] == 0xEEEEEEEEu,
               "record 1, then one word of record 2, nothing beyond");

    /* Name commands compile into display lists; glRenderMode does not. */
    GLuint l = glGenLists(1);
    glNewList(l, GL_COMPILE);
    glInitNames();
    glPushName(31);
    glPushName(32);
    glRectf(1, 1, 5, 5);
    glPopName();
    glLoadName(33);
    glRectf(1, 1, 5, 5);
    glEndList();
    glSelectBuffer(4096, sel);
    glRenderMode(GL_SELECT);
    glCallList(l);
    hits = glRenderMode(GL_RENDER);
    check_true("names_in_display_list", hits == 2 && sel[0] == 2 && sel[3] == 31 && sel[4] == 32 && sel[5] == 1 &&
                                            sel[8] == 33,
               "records [31 32] and [33]");
    glDeleteLists(l, 1);
    check_error("hits_no_error", GL_NO_ERROR);
}

/* A 10x10 grid of named 6x6 squares; pick with gluPickMatrix around a pixel. */
static void grid_scene(void) {
    for (int j = 0; j < 10; j++)
        for (int i = 0; i < 10; i++) {
            glLoadName(j * 10 + i + 100);
            glRectf(i * 6.4f + 0.2f, j * 6.4f + 0.2f, i * 6.4f + 6.2f, j * 6.4f + 6.2f);
        }
}

static void test_pick_matrix(void) {
    GLint vp[4] = {0, 0, W, H};
    /* Squares span [6.4 i + 0.2, 6.4 i + 6.2]; the last pick is a 0.2-pixel region in the gap
     * between columns 0 and 1. */
    struct { double x, y, size; int want; } picks[] = {
        {35.5, 45.5, 1, 100 + 7 * 10 + 5}, {3.0, 3.0, 1, 100}, {63.0, 0.5, 1, 109}, {6.4, 30.0, 0.2, -1}};
    for (int k = 0; k < 4; k++) {
        glSelectBuffer(4096, sel);
        glRenderMode(GL_SELECT);
        glInitNames();
        glPushName(0);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        gluPickMatrix(picks[k].x, picks[k].y, picks[k].size, picks[k].size, vp);
        glOrtho(0, W, 0, H, -1, 1);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        grid_scene();
        int hits = glRenderMode(GL_RENDER);
        if (picks[k].want < 0)
            check_int(N("pick_%d_gap_no_hit", k), 0, hits);
        else
            check_true(N("pick_%d_hits_square_%d", k, picks[k].want), hits == 1 && sel[3] == (GLuint)picks[k].want,
                       "exactly one hit with that name");
        printf("pick (%.1f, %.1f): %d hit(s), first name %u\n", picks[k].x, picks[k].y, hits, hits > 0 ? sel[3] : 0);
    }
    pixel_ortho(W, H);

    /* 100000 triangles (one name per 1000), picked around one pixel: no rasterization. */
    struct timespec t0, t1;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    glSelectBuffer(4096, sel);
    glRenderMode(GL_SELECT);
    glInitNames();
    glPushName(0);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPickMatrix(32.5, 32.5, 2.0, 2.0, vp);
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    for (int n = 0; n < 100; n++) {
        glLoadName(n);
        glBegin(GL_TRIANGLES);
        for (int t = 0; t < 1000; t++) {
            float x = (float)((n * 1000 + t) % 316) * 0.2f, y = (float)((n * 1000 + t) / 316) * 0.2f;
            glVertex2f(x, y);
            glVertex2f(x + 0.6f, y);
            glVertex2f(x, y + 0.6f);
        }
        glEnd();
    }
    int hits = glRenderMode(GL_RENDER);
    clock_gettime(CLOCK_MONOTONIC, &t1);
    double ms = (t1.tv_sec - t0.tv_sec) * 1e3 + (t1.tv_nsec - t0.tv_nsec) / 1e6;
    printf("picking 100000 triangles: %.1f ms, %d hit(s)\n", ms, hits);
    /* The region [31.5, 33.5]^2 meets the triangles of rows 155..167 (y = 0.2 row, legs
     * 0.6): indices 48980 .. 53087, names 48 .. 53. */
    int names_ok = hits >= 1 && hits <= 6;
    for (int k = 0, w = 0; names_ok && k < hits; k++) {
        names_ok &= sel[w] == 1 && sel[w + 3] >= 48 && sel[w + 3] <= 53;
        w += 4;
    }
    check_true("pick_100k_hits", names_ok, "1..6 records, names 48..53 only");
    check_true("pick_100k_fast", ms < 2000, "under 2 s");
    pixel_ortho(W, H);
}

static void test_feedback(void) {
    pixel_ortho(W, H);
    glShadeModel(GL_SMOOTH);
    glDisable(GL_LIGHTING);
    glFeedbackBuffer(4096, GL_2D, fb);
    GLint v = 0;
    glGetIntegerv(GL_FEEDBACK_BUFFER_TYPE, &v);
    check_hex("feedback_buffer_type", GL_2D, v);
    glRenderMode(GL_FEEDBACK);
    glFeedbackBuffer(4096, GL_2D, fb);
    check_error("feedbackbuffer_in_feedback_mode", GL_INVALID_OPERATION);
    glBegin(GL_POINTS);
    glVertex2f(10.5f, 20.25f);
    glVertex2f(-3, 20); /* outside */
    glEnd();
    glBegin(GL_POINTS);
    glPassThrough(1.0f);
    glEnd();
    check_error("passthrough_inside_begin", GL_INVALID_OPERATION);
    glPassThrough(3.5f);
    glClearColor(1, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT); /* no effect in feedback mode */
    int n = glRenderMode(GL_RENDER);
    float w2d[] = {GL_POINT_TOKEN, 10.5f, 20.25f, GL_PASS_THROUGH_TOKEN, 3.5f};
    check_stream("feedback_2d_point_passthrough", w2d, 5, n, 0);
    unsigned char px[4] = {0};
    glReadPixels(1, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    check_true("clear_ignored_in_feedback", px[0] == 0, "pixel not cleared to red");

    /* GL_3D lines: the strip restarts the stipple at its first segment only; a segment
     * crossing x = 0 is clipped there. */
    glFeedbackBuffer(4096, GL_3D, fb);
    glRenderMode(GL_FEEDBACK);
    glBegin(GL_LINE_STRIP);
    glVertex3f(1, 2, 0);
    glVertex3f(5, 6, 0.5f);
    glVertex3f(9, 2, -0.5f);
    glEnd();
    glBegin(GL_LINES);
    glVertex3f(-32, 10, 0);
    glVertex3f(32, 10, 0);
    glEnd();
    n = glRenderMode(GL_RENDER);
    float w3d[] = {GL_LINE_RESET_TOKEN, 1, 2, 0.5f, 5, 6, 0.25f, GL_LINE_TOKEN, 5, 6, 0.25f, 9, 2, 0.75f,
                   GL_LINE_RESET_TOKEN, 0, 10, 0.5f, 32, 10, 0.5f};
    check_stream("feedback_3d_lines_clipped", w3d, 21, n, 1e-5);

    /* GL_3D_COLOR: a smooth triangle, then the same flat (the last vertex's color). */
    glFeedbackBuffer(4096, GL_3D_COLOR, fb);
    glRenderMode(GL_FEEDBACK);
    for (int flat = 0; flat < 2; flat++) {
        glShadeModel(flat ? GL_FLAT : GL_SMOOTH);
        glBegin(GL_TRIANGLES);
        glColor4f(1, 0, 0, 1);
        glVertex2f(10, 10);
        glColor4f(0, 1, 0, 0.5f);
        glVertex2f(30, 10);
        glColor4f(0, 0, 1, 0.25f);
        glVertex2f(10, 30);
        glEnd();
    }
    glShadeModel(GL_SMOOTH);
    n = glRenderMode(GL_RENDER);
    float wcol[] = {GL_POLYGON_TOKEN, 3, 10, 10, 0.5f, 1, 0, 0, 1,    30, 10, 0.5f, 0, 1, 0, 0.5f,
                    10, 30, 0.5f, 0, 0, 1, 0.25f,  GL_POLYGON_TOKEN, 3, 10, 10, 0.5f, 0, 0, 1, 0.25f,
                    30, 10, 0.5f, 0, 0, 1, 0.25f,  10, 30, 0.5f, 0, 0, 1, 0.25f};
    check_stream("feedback_3d_color_smooth_flat", wcol, 46, n, 1e-6);

    /* A triangle clipped at x = 0 becomes a 4-vertex polygon p0..p3 whose new vertices' colors
     * are interpolated: p0 = (0, 10) at 3/4 from green to red, p3 = (0, 20) at 3/4 from blue
     * to red. It is reported as Mesa's clipper emits it (measured on llvmpipe and softpipe):
     * the triangles (p1, p2, p0) and (p2, p3, p0). */
    glRenderMode(GL_FEEDBACK);
    glBegin(GL_TRIANGLES);
    glColor4f(1, 0, 0, 1);
    glVertex2f(-10, 10);
    glColor4f(0, 1, 0, 1);
    glVertex2f(30, 10);
    glColor4f(0, 0, 1, 1);
    glVertex2f(30, 50);
    glEnd();
    n = glRenderMode(GL_RENDER);
#define P0 0, 10, 0.5f, 0.75f, 0.25f, 0, 1
#define P1 30, 10, 0.5f, 0, 1, 0, 1
#define P2 30, 50, 0.5f, 0, 0, 1, 1
#define P3 0, 20, 0.5f, 0.75f, 0, 0.25f, 1
    float clipped[] = {GL_POLYGON_TOKEN, 3, P1, P2, P0, GL_POLYGON_TOKEN, 3, P2, P3, P0};
    check_stream("feedback_clipped_polygon", clipped, 2 * (2 + 3 * 7), n, 1e-5);
#undef P0
#undef P1
#undef P2
#undef P3

    /* Quads, quad strips, polygons and glEvalMesh2's meshes come back as triangles, each in
     * Mesa's vertex order (measured): a quad's (0,1,3) (1,2,3); a strip cell's (2,0,3)
     * (0,1,3); a polygon's (1,2,0) (2,3,0); a mesh cell's (0,1,2) (2,1,3), as a triangle
     * strip of its vertices (u,v) (u,v+dv) (u+du,v) (u+du,v+dv). */
    glFeedbackBuffer(4096, GL_2D, fb);
    GLenum modes[3] = {GL_QUADS, GL_QUAD_STRIP, GL_POLYGON};
    static const int order[3][6] = {{0, 1, 3, 1, 2, 3}, {2, 0, 3, 0, 1, 3}, {1, 2, 0, 2, 3, 0}};
    static const float sq[4][2] = {{10, 10}, {40, 10}, {40, 40}, {10, 40}};
    static const int strip_at[4] = {0, 3, 1, 2}; /* a strip's vertices go around the square */
    for (int m = 0; m < 3; m++) {
        glRenderMode(GL_FEEDBACK);
        glBegin(modes[m]);
        for (int k = 0; k < 4; k++) {
            const float *v = sq[m == 1 ? strip_at[k] : k];
            glVertex2f(v[0], v[1]);
        }
        glEnd();
        n = glRenderMode(GL_RENDER);
        float want[2 * 8];
        for (int t = 0; t < 2; t++) {
            want[8 * t] = GL_POLYGON_TOKEN;
            want[8 * t + 1] = 3;
            for (int k = 0; k < 3; k++) {
                int vi = order[m][3 * t + k];
                const float *v = sq[m == 1 ? strip_at[vi] : vi];
                want[8 * t + 2 + 2 * k] = v[0];
                want[8 * t + 3 + 2 * k] = v[1];
            }
        }
        check_stream(N("feedback_triangles_of_mode_%d", (int)modes[m]), want, 16, n, 1e-5);
    }
    static const GLfloat ctl[2][2][3] = {{{10, 10, 0}, {10, 40, 0}}, {{40, 10, 0}, {40, 40, 0}}};
    glMap2f(GL_MAP2_VERTEX_3, 0, 1, 6, 2, 0, 1, 3, 2, &ctl[0][0][0]);
    glEnable(GL_MAP2_VERTEX_3);
    glMapGrid2f(1, 0, 1, 1, 0, 1);
    glRenderMode(GL_FEEDBACK);
    glEvalMesh2(GL_FILL, 0, 1, 0, 1);
    n = glRenderMode(GL_RENDER);
    glDisable(GL_MAP2_VERTEX_3);
    float mesh[] = {GL_POLYGON_TOKEN, 3, 10, 10, 10, 40, 40, 10, GL_POLYGON_TOKEN, 3, 40, 10, 10, 40, 40, 40};
    check_stream("feedback_triangles_of_evalmesh2", mesh, 16, n, 1e-5);
    glFeedbackBuffer(4096, GL_3D_COLOR, fb);

    /* Polygon modes: LINE gives the boundary edges (the edge flag of the second vertex
     * hides edge 2-3), POINT the vertices starting boundary edges. Culling applies. */
    glFeedbackBuffer(4096, GL_2D, fb);
    glRenderMode(GL_FEEDBACK);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glBegin(GL_TRIANGLES);
    glVertex2f(10, 10);
    glEdgeFlag(GL_FALSE);
    glVertex2f(30, 10);
    glEdgeFlag(GL_TRUE);
    glVertex2f(10, 30);
    glEnd();
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    tri(10, 10, 30, 10, 10, 30, 0);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glEnable(GL_CULL_FACE);
    tri(10, 10, 10, 30, 30, 10, 0); /* clockwise: culled */
    glDisable(GL_CULL_FACE);
    n = glRenderMode(GL_RENDER);
    float wmode[] = {GL_LINE_RESET_TOKEN, 10, 10, 30, 10, GL_LINE_TOKEN, 10, 30, 10, 10,
                     GL_POINT_TOKEN, 10, 10, GL_POINT_TOKEN, 30, 10, GL_POINT_TOKEN, 10, 30};
    check_stream("feedback_polygon_modes_cull", wmode, 19, n, 0);

    /* GL_4D_COLOR_TEXTURE: w is the clip w; texture coordinates of unit 0 after the texture
     * matrix, with texturing disabled. Identity matrices, viewport 64x64. */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glScalef(2, 1, 1);
    glMatrixMode(GL_MODELVIEW);
    glFeedbackBuffer(4096, GL_4D_COLOR_TEXTURE, fb);
    glRenderMode(GL_FEEDBACK);
    glBegin(GL_POINTS);
    glColor4f(0.25f, 0.5f, 0.75f, 1);
    glTexCoord4f(0.125f, 0.25f, 0.5f, 1);
    glVertex4f(0.5f, 0.5f, 0, 2); /* ndc (0.25, 0.25, 0) -> (40, 40, 0.5), w 2 */
    glEnd();
    n = glRenderMode(GL_RENDER);
    float w4d[] = {GL_POINT_TOKEN, 40, 40, 0.5f, 2, 0.25f, 0.5f, 0.75f, 1, 0.25f, 0.25f, 0.5f, 1};
    check_stream("feedback_4d_color_texture", w4d, 13, n, 1e-6);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);

    /* Lit colors: no light on, so ambient 0.2 x material ambient 0.2, alpha of the diffuse. */
    pixel_ortho(W, H);
    glFeedbackBuffer(4096, GL_3D_COLOR_TEXTURE, fb);
    glEnable(GL_LIGHTING);
    glRenderMode(GL_FEEDBACK);
    glBegin(GL_POINTS);
    glTexCoord2f(0.5f, 0.75f);
    glVertex2f(3, 4);
    glEnd();
    n = glRenderMode(GL_RENDER);
    glDisable(GL_LIGHTING);
    float wlit[] = {GL_POINT_TOKEN, 3, 4, 0.5f, 0.04f, 0.04f, 0.04f, 1, 0.5f, 0.75f, 0, 1};
    check_stream("feedback_lit_color", wlit, 12, n, 1e-6);

    /* Overflow: 4 values for two points of 3: -1, the first 4 values written. */
    for (int i = 0; i < 8; i++) fb[i] = -7;
    glFeedbackBuffer(4, GL_2D, fb);
    glRenderMode(GL_FEEDBACK);
    glBegin(GL_POINTS);
    glVertex2f(1, 2);
    glVertex2f(3, 4);
    glEnd();
    n = glRenderMode(GL_RENDER);
    check_int("feedback_overflow_returns_minus_1", -1, n);
    check_true("feedback_overflow_partial", fb[0] == GL_POINT_TOKEN && fb[1] == 1 && fb[3] == GL_POINT_TOKEN && fb[4] == -7,
               "4 values written");

    /* Evaluators in feedback: glEvalCoord1 positions equal the f64 Bernstein sum. */
    static const float cp[4][3] = {{4.3f, 5.1f, 0}, {14.7f, 61.2f, 0.5f}, {47.9f, 58.6f, -0.5f}, {60.2f, 3.7f, 0}};
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 4, &cp[0][0]);
    glEnable(GL_MAP1_VERTEX_3);
    glFeedbackBuffer(4096, GL_3D, fb);
    glRenderMode(GL_FEEDBACK);
    glBegin(GL_POINTS);
    for (int i = 0; i <= 20; i++) glEvalCoord1f(i / 20.0f);
    glEnd();
    n = glRenderMode(GL_RENDER);
    glDisable(GL_MAP1_VERTEX_3);
    double maxerr = 0;
    int okn = n == 21 * 4;
    for (int i = 0; i <= 20 && okn; i++) {
        double t = (float)(i / 20.0f), s = 1 - t;
        double b[4] = {s * s * s, 3 * t * s * s, 3 * t * t * s, t * t * t};
        double p[3] = {0, 0, 0};
        for (int k = 0; k < 4; k++)
            for (int c = 0; c < 3; c++) p[c] += b[k] * cp[k][c];
        double want[3] = {p[0], p[1], (1 - p[2]) / 2};
        for (int c = 0; c < 3; c++) {
            double e = fabs(fb[4 * i + 1 + c] - want[c]);
            if (e > maxerr) maxerr = e;
        }
    }
    printf("evaluated points via feedback: max error %.3g against the f64 Bernstein sum\n", maxerr);
    check_true("feedback_eval_positions", okn && maxerr < 2e-5, "21 points within 2e-5");
    check_error("feedback_no_error", GL_NO_ERROR);
}

int main(void) {
    static unsigned char buf[W * H * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H)) {
        printf("FAIL context\n");
        return 1;
    }
    glDisable(GL_DITHER);
    test_select_errors();
    test_hits();
    test_pick_matrix();
    test_feedback();
    OSMesaDestroyContext(ctx);
    return api_done();
}
