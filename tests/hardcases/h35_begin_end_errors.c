/* H35: glBegin/glEnd errors and incomplete primitives (2.6.1, 2.6.3, 2.5), with commands of
 * the foundation set (plus glTexImage2D when the library exports it). Display-list parts
 * are left for later. [MUST] all of:
 * - glBegin(GL_POLYGON+1): GL_INVALID_ENUM and no primitive started (glEnd then errors);
 * - glBegin inside glBegin, glEnd without glBegin: GL_INVALID_OPERATION;
 * - inside Begin/End, glEnable, glMatrixMode, glPushMatrix, glFlush, glReadPixels, glClear,
 *   glViewport, glTexImage2D give GL_INVALID_OPERATION and are ignored; glGetError inside
 *   returns 0 and records GL_INVALID_OPERATION; glColor/glVertex raise nothing;
 * - incomplete primitives draw only the complete ones;
 * - the last glColor inside Begin/End is the current color afterwards. */
#define _GNU_SOURCE
#include "harness.h"
#include <dlfcn.h>

typedef void (*teximage_fn)(GLenum, GLint, GLint, GLsizei, GLsizei, GLint, GLenum, GLenum,
                            const void *);

static unsigned char img[HC_N * 4], ref[HC_N * 4];

static int err_is(GLenum want) {
    GLenum e = glGetError();
    hc_drain_errors();
    return e == want;
}

static void inside_case(hc_result *r, const char *what, int k) {
    hc_drain_errors();
    glBegin(GL_TRIANGLES);
    glColor4ub(255, 255, 255, 255);
    glVertex2f(1, 1);
    switch (k) {
    case 0: glEnable(GL_DEPTH_TEST); break;
    case 1: glMatrixMode(GL_PROJECTION); break;
    case 2: glPushMatrix(); break;
    case 3: glFlush(); break;
    case 4: {
        memset(img, 0xAB, 16);
        glReadPixels(0, 0, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, img);
        break;
    }
    case 5: glClear(GL_COLOR_BUFFER_BIT); break;
    case 6: glViewport(0, 0, 8, 8); break;
    }
    glVertex2f(30, 1);
    glVertex2f(1, 30);
    glEnd();
    GLenum e = glGetError();
    hc_drain_errors();
    char buf[96];
    snprintf(buf, sizeof buf, "%s inside Begin/End", what);
    hc_must(r, e == GL_INVALID_OPERATION, buf);
    GLint v[4] = {0};
    switch (k) {
    case 0: hc_must(r, !glIsEnabled(GL_DEPTH_TEST), "glEnable inside was not ignored"); break;
    case 1:
        glGetIntegerv(GL_MATRIX_MODE, v);
        hc_must(r, v[0] == GL_MODELVIEW, "glMatrixMode inside was not ignored");
        break;
    case 2:
        glGetIntegerv(GL_MODELVIEW_STACK_DEPTH, v);
        hc_must(r, v[0] == 1, "glPushMatrix inside was not ignored");
        break;
    case 4: {
        int untouched = 1;
        for (int i = 0; i < 16; i++) untouched &= img[i] == 0xAB;
        hc_must(r, untouched, "glReadPixels inside wrote memory");
        break;
    }
    case 6:
        glGetIntegerv(GL_VIEWPORT, v);
        hc_must(r, v[2] == HC_W && v[3] == HC_H, "glViewport inside was not ignored");
        break;
    }
    hc_drain_errors();
}

static int draw_count(GLenum mode, const float *v, int n) {
    hc_clear(0, 0, 0, 0, 1);
    glColor4ub(255, 255, 255, 255);
    glBegin(mode);
    for (int i = 0; i < n; i++) glVertex2f(v[2 * i], v[2 * i + 1]);
    glEnd();
    hc_read_rgba(img);
    return hc_count_nonzero(img);
}

int main(void) {
    hc_begin();
    hc_result r;
    hc_res_init(&r, "H35-begin-end-errors");
    hc_drain_errors();
    /* GL_POLYGON+1 = 0x000A is GL_LINES_ADJACENCY in GL >= 3.2, which a newer GL may accept;
     * for GL 1.x it is an invalid mode. 0x1234 is invalid everywhere. */
    static const GLenum badmode[2] = {GL_POLYGON + 1, 0x1234};
    for (int b = 0; b < 2; b++) {
        glBegin(badmode[b]);
        GLenum e1 = glGetError();
        hc_drain_errors();
        glEnd();
        GLenum e2 = glGetError();
        hc_drain_errors();
        hc_extra(&r, "\"begin_0x%04x_err\":\"0x%04x\",\"end_after_err\":\"0x%04x\"",
                 (unsigned)badmode[b], (unsigned)e1, (unsigned)e2);
        hc_must(&r, e1 == GL_INVALID_ENUM, "glBegin(invalid mode) not INVALID_ENUM");
        hc_must(&r, e2 == GL_INVALID_OPERATION, "glEnd after a failed glBegin");
    }
    glEnd();
    hc_must(&r, err_is(GL_INVALID_OPERATION), "glEnd without glBegin");
    glBegin(GL_TRIANGLES);
    glBegin(GL_TRIANGLES);
    GLenum nested = glGetError(); /* itself inside Begin/End: must return 0 */
    glEnd();
    GLenum after = glGetError();
    hc_drain_errors();
    hc_must(&r, nested == 0, "glGetError inside Begin/End did not return 0");
    hc_must(&r, after == GL_INVALID_OPERATION, "nested glBegin / glGetError inside");
    glEnd();
    hc_must(&r, err_is(GL_INVALID_OPERATION), "glEnd after the outer glEnd");
    /* glClear inside must not clear: draw a reference first */
    static const char *what[7] = {"glEnable", "glMatrixMode", "glPushMatrix", "glFlush",
                                  "glReadPixels", "glClear", "glViewport"};
    hc_clear(0, 0, 0, 0, 1);
    for (int k = 0; k < 7; k++) inside_case(&r, what[k], k);
    hc_read_rgba(img);
    hc_must(&r, hc_count_nonzero(img) > 300, "glClear inside Begin/End cleared / nothing drawn");
    teximage_fn tex = (teximage_fn)dlsym(RTLD_DEFAULT, "glTexImage2D");
    if (tex) {
        unsigned char texel[16] = {0};
        glBegin(GL_TRIANGLES);
        tex(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, texel);
        glEnd();
        hc_must(&r, err_is(GL_INVALID_OPERATION), "glTexImage2D inside Begin/End");
    }
    hc_extra(&r, "\"teximage_exported\":%s", tex ? "true" : "false");
    glBegin(GL_TRIANGLES);
    glColor4f(0.25f, 0.5f, 0.75f, 1);
    glVertex2f(1, 1);
    glColor3ub(10, 20, 30);
    glEnd();
    hc_must(&r, err_is(GL_NO_ERROR), "glColor/glVertex inside raised an error");
    float cc[4];
    glGetFloatv(GL_CURRENT_COLOR, cc);
    hc_must(&r, fabsf(cc[0] - 10 / 255.f) < 1e-6f && fabsf(cc[1] - 20 / 255.f) < 1e-6f &&
                    fabsf(cc[2] - 30 / 255.f) < 1e-6f && cc[3] == 1,
            "current color after glEnd");
    report(&r);

    hc_result q;
    hc_res_init(&q, "H35-incomplete-primitives");
    /* triangles: 1 complete + 1 or 2 extra vertices that would cover a far corner */
    const float tv[10] = {2, 2, 30, 2, 2, 30, 60, 60, 40, 60};
    int t3 = draw_count(GL_TRIANGLES, tv, 3);
    memcpy(ref, img, sizeof ref);
    int t4 = draw_count(GL_TRIANGLES, tv, 4), t4same = !memcmp(img, ref, sizeof ref);
    int t5 = draw_count(GL_TRIANGLES, tv, 5), t5same = !memcmp(img, ref, sizeof ref);
    hc_must(&q, t3 > 300 && t4same && t5same, "GL_TRIANGLES with 4/5 vertices");
    const float qv[14] = {2, 2, 20, 2, 20, 20, 2, 20, 40, 40, 60, 40, 60, 60};
    int q4 = draw_count(GL_QUADS, qv, 4);
    memcpy(ref, img, sizeof ref);
    int q7 = draw_count(GL_QUADS, qv, 7);
    hc_must(&q, q4 == 18 * 18 && !memcmp(img, ref, sizeof ref), "GL_QUADS with 7 vertices");
    const float lv[6] = {2, 10.5f, 40, 10.5f, 40, 50};
    int l2 = draw_count(GL_LINES, lv, 2);
    memcpy(ref, img, sizeof ref);
    int l3 = draw_count(GL_LINES, lv, 3);
    hc_must(&q, l2 >= 37 && !memcmp(img, ref, sizeof ref), "GL_LINES with 3 vertices");
    int p2 = draw_count(GL_POLYGON, lv, 2);
    int s2 = draw_count(GL_TRIANGLE_STRIP, lv, 2);
    int f2 = draw_count(GL_TRIANGLE_FAN, lv, 2);
    int ls1 = draw_count(GL_LINE_STRIP, lv, 1);
    int ll1 = draw_count(GL_LINE_LOOP, lv, 1);
    int qs3 = draw_count(GL_QUAD_STRIP, qv, 3);
    hc_must(&q, p2 == 0 && s2 == 0 && f2 == 0 && ls1 == 0 && ll1 == 0 && qs3 == 0,
            "too-short primitives drew something");
    /* quad strip with 5 vertices = 1 quad (v0 v1 v3 v2) */
    const float qsv[10] = {2, 2, 2, 20, 20, 2, 20, 20, 60, 60};
    int qs4 = draw_count(GL_QUAD_STRIP, qsv, 4);
    memcpy(ref, img, sizeof ref);
    int qs5 = draw_count(GL_QUAD_STRIP, qsv, 5);
    hc_must(&q, qs4 == 18 * 18 && !memcmp(img, ref, sizeof ref), "GL_QUAD_STRIP with 5 vertices");
    hc_extra(&q,
             "\"tri3\":%d,\"tri4\":%d,\"tri5\":%d,\"quads4\":%d,\"quads7\":%d,\"lines2\":%d,"
             "\"lines3\":%d,\"polygon2\":%d,\"strip2\":%d,\"fan2\":%d,\"linestrip1\":%d,"
             "\"lineloop1\":%d,\"quadstrip3\":%d,\"quadstrip4\":%d,\"quadstrip5\":%d",
             t3, t4, t5, q4, q7, l2, l3, p2, s2, f2, ls1, ll1, qs3, qs4, qs5);
    hc_no_error(&q);
    report(&q);
    return hc_end();
}
