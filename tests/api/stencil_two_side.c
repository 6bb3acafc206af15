/* EXT_stencil_two_side and ATI_separate_stencil: glActiveStencilFaceEXT,
 * GL_STENCIL_TEST_TWO_SIDE_EXT, glStencilFuncSeparateATI, glStencilOpSeparateATI; their
 * errors and queries as Mesa 22.3 answers them (measured: the GL_STENCIL_* queries report the
 * active face; glStencilFunc/Op/Mask with the front face active set the front and the ATI
 * back face, with the back face active only the EXT back face), glPushAttrib groups, display
 * lists, and drawing: a front-facing (CCW) and a back-facing (CW) quad each write their
 * face's reference, checked pixel by pixel against the stencil values the faces' state
 * gives by hand. */
#define GL_GLEXT_PROTOTYPES
#include "check.h"
#include <GL/glext.h>

#define W 32
#define H 32
static unsigned char buf[W * H * 4];
typedef void (*SFS)(GLenum, GLenum, GLint, GLuint);
typedef void (*SOS)(GLenum, GLenum, GLenum, GLenum);
typedef void (*ASF)(GLenum);
static SFS sfs;
static SOS sos;
static ASF asf;

static GLint geti(GLenum e) {
    GLint v = -1;
    glGetIntegerv(e, &v);
    return v;
}

/* Left half: a CCW (front) quad; right half: a CW (back) quad. Each pixel's stencil after
 * clearing to 0 and drawing with GL_REPLACE. */
static void draw_halves(unsigned char *st) {
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glEnable(GL_STENCIL_TEST);
    glBegin(GL_QUADS);
    glVertex2f(-1, -1); glVertex2f(0, -1); glVertex2f(0, 1); glVertex2f(-1, 1);
    glVertex2f(0, -1); glVertex2f(0, 1); glVertex2f(1, 1); glVertex2f(1, -1);
    glEnd();
    glDisable(GL_STENCIL_TEST);
    glReadPixels(0, 0, W, H, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, st);
}

static void check_halves(const char *name, int left, int right) {
    unsigned char st[W * H];
    draw_halves(st);
    int bad = 0, first = -1;
    for (int i = 0; i < W * H; i++) {
        int want = (i % W) < W / 2 ? left : right;
        if (st[i] != want) {
            bad++;
            if (first < 0)
                first = i;
        }
    }
    check(bad == 0, name, "expected left %d right %d, got %d wrong pixels (first at %d: %d)", left, right, bad, first,
          first >= 0 ? st[first] : 0);
}

int main(void) {
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 8, 0, NULL);
    if (!check(ctx && OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H), "setup", "a current context"))
        return api_done();
    const char *ext = (const char *)glGetString(GL_EXTENSIONS);
    check(ext && strstr(ext, "GL_EXT_stencil_two_side "), "listed_ext", "not in GL_EXTENSIONS");
    check(ext && strstr(ext, "GL_ATI_separate_stencil "), "listed_ati", "not in GL_EXTENSIONS");
    sfs = (SFS)OSMesaGetProcAddress("glStencilFuncSeparateATI");
    sos = (SOS)OSMesaGetProcAddress("glStencilOpSeparateATI");
    asf = (ASF)OSMesaGetProcAddress("glActiveStencilFaceEXT");
    if (!check(sfs && sos && asf, "proc_address", "all three resolve"))
        return api_done();

    check_hex("initial_face", GL_FRONT, geti(GL_ACTIVE_STENCIL_FACE_EXT));
    check_int("initial_two_side", 0, glIsEnabled(GL_STENCIL_TEST_TWO_SIDE_EXT));
    asf(GL_FRONT_AND_BACK);
    check_error("face_front_and_back", GL_INVALID_ENUM);
    asf(GL_ZERO);
    check_error("face_zero", GL_INVALID_ENUM);
    asf(GL_BACK);
    check_error("face_back", GL_NO_ERROR);
    check_hex("face_is_back", GL_BACK, geti(GL_ACTIVE_STENCIL_FACE_EXT));
    glStencilFunc(GL_LESS, 5, 0x0f);
    glStencilOp(GL_INCR, GL_DECR, GL_INVERT);
    glStencilMask(0x3);
    check_hex("back_func", GL_LESS, geti(GL_STENCIL_FUNC));
    check_int("back_ref", 5, geti(GL_STENCIL_REF));
    check_hex("back_value_mask", 0xf, geti(GL_STENCIL_VALUE_MASK));
    check_hex("back_writemask", 0x3, geti(GL_STENCIL_WRITEMASK));
    check_hex("back_fail", GL_INCR, geti(GL_STENCIL_FAIL));
    check_hex("back_zfail", GL_DECR, geti(GL_STENCIL_PASS_DEPTH_FAIL));
    check_hex("back_zpass", GL_INVERT, geti(GL_STENCIL_PASS_DEPTH_PASS));
    check_hex("ati_back_untouched_func", GL_ALWAYS, geti(GL_STENCIL_BACK_FUNC_ATI));
    check_hex("ati_back_untouched_fail", GL_KEEP, geti(GL_STENCIL_BACK_FAIL_ATI));
    asf(GL_FRONT);
    check_hex("front_func_untouched", GL_ALWAYS, geti(GL_STENCIL_FUNC));
    check_hex("front_writemask_untouched", 0xff, geti(GL_STENCIL_WRITEMASK));
    check_hex("front_zpass_untouched", GL_KEEP, geti(GL_STENCIL_PASS_DEPTH_PASS));

    sfs(GL_GREATER, GL_EQUAL, 300, 0x1f);
    check_error("sfs_no_error", GL_NO_ERROR);
    check_hex("sfs_front_func", GL_GREATER, geti(GL_STENCIL_FUNC));
    check_int("sfs_ref_clamped", 255, geti(GL_STENCIL_REF));
    check_hex("sfs_back_func", GL_EQUAL, geti(GL_STENCIL_BACK_FUNC_ATI));
    asf(GL_BACK);
    check_hex("sfs_leaves_ext_back", GL_LESS, geti(GL_STENCIL_FUNC));
    asf(GL_FRONT);
    sfs(GL_ZERO, GL_EQUAL, 0, 0);
    check_error("sfs_bad_front", GL_INVALID_ENUM);
    sfs(GL_EQUAL, GL_ZERO, 0, 0);
    check_error("sfs_bad_back", GL_INVALID_ENUM);
    sos(GL_ZERO, GL_KEEP, GL_KEEP, GL_KEEP);
    check_error("sos_bad_face", GL_INVALID_ENUM);
    sos(GL_BACK, GL_ZERO, GL_KEEP, GL_FRONT);
    check_error("sos_bad_op", GL_INVALID_ENUM);
    sos(GL_BACK, GL_ZERO, GL_REPLACE, GL_INCR_WRAP);
    check_hex("sos_front_fail", GL_KEEP, geti(GL_STENCIL_FAIL));
    check_hex("sos_back_fail", GL_ZERO, geti(GL_STENCIL_BACK_FAIL_ATI));
    check_hex("sos_back_zfail", GL_REPLACE, geti(GL_STENCIL_BACK_PASS_DEPTH_FAIL_ATI));
    check_hex("sos_back_zpass", GL_INCR_WRAP, geti(GL_STENCIL_BACK_PASS_DEPTH_PASS_ATI));
    glBegin(GL_POINTS);
    asf(GL_BACK);
    glEnd();
    check_error("face_inside_begin_end", GL_INVALID_OPERATION);

    /* Attribute groups. */
    glEnable(GL_STENCIL_TEST_TWO_SIDE_EXT);
    asf(GL_BACK);
    glPushAttrib(GL_STENCIL_BUFFER_BIT);
    glDisable(GL_STENCIL_TEST_TWO_SIDE_EXT);
    asf(GL_FRONT);
    glStencilFunc(GL_NEVER, 1, 1);
    glPopAttrib();
    check_hex("pop_face", GL_BACK, geti(GL_ACTIVE_STENCIL_FACE_EXT));
    check_int("pop_two_side", 1, glIsEnabled(GL_STENCIL_TEST_TWO_SIDE_EXT));
    check_hex("pop_back_func", GL_LESS, geti(GL_STENCIL_FUNC));
    glPushAttrib(GL_ENABLE_BIT);
    glDisable(GL_STENCIL_TEST_TWO_SIDE_EXT);
    glPopAttrib();
    check_int("enable_bit_two_side", 1, glIsEnabled(GL_STENCIL_TEST_TWO_SIDE_EXT));
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    asf(GL_FRONT);
    glEndList();
    check_hex("list_compiles_only", GL_BACK, geti(GL_ACTIVE_STENCIL_FACE_EXT));
    glCallList(list);
    check_hex("list_replayed", GL_FRONT, geti(GL_ACTIVE_STENCIL_FACE_EXT));
    check_error("state_no_error", GL_NO_ERROR);

    /* Drawing. Reset all three faces. */
    glDisable(GL_STENCIL_TEST_TWO_SIDE_EXT);
    asf(GL_BACK);
    glStencilFunc(GL_ALWAYS, 0, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glStencilMask(0xff);
    asf(GL_FRONT);
    glStencilFunc(GL_ALWAYS, 7, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glStencilMask(0xff);
    check_halves("one_sided", 7, 7);
    /* EXT back face: used only with the enable. */
    asf(GL_BACK);
    glStencilFunc(GL_ALWAYS, 9, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    asf(GL_FRONT);
    check_halves("ext_back_while_disabled", 7, 7);
    glEnable(GL_STENCIL_TEST_TWO_SIDE_EXT);
    check_halves("two_sided", 7, 9);
    asf(GL_BACK);
    glStencilMask(0x0c); /* 9 & 0xc = 8 */
    asf(GL_FRONT);
    check_halves("two_sided_writemask", 7, 8);
    asf(GL_BACK);
    glStencilFunc(GL_NEVER, 9, 0xff);
    asf(GL_FRONT);
    check_halves("two_sided_back_never", 7, 0);
    /* ATI back face: used with the enable off. */
    glDisable(GL_STENCIL_TEST_TWO_SIDE_EXT);
    sfs(GL_ALWAYS, GL_ALWAYS, 3, 0xff);
    sos(GL_BACK, GL_KEEP, GL_KEEP, GL_INVERT);
    check_halves("ati_separate", 3, 255);
    sfs(GL_NEVER, GL_ALWAYS, 3, 0xff);
    check_halves("ati_front_never", 0, 255);
    /* Polygons drawn as lines keep their facing: the back quad's outline under NEVER. */
    glEnable(GL_STENCIL_TEST_TWO_SIDE_EXT);
    asf(GL_BACK);
    glStencilFunc(GL_NEVER, 0, 0xff);
    asf(GL_FRONT);
    sfs(GL_ALWAYS, GL_ALWAYS, 3, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    {
        unsigned char st[W * H];
        draw_halves(st);
        int right = 0, left = 0;
        for (int i = 0; i < W * H; i++)
            if (st[i])
                *((i % W) < W / 2 ? &left : &right) += 1;
        check(left > 0 && right == 0, "line_mode_back_facing", "front outline marked, back not: left %d right %d",
              left, right);
    }
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    check_error("draw_no_error", GL_NO_ERROR);
    OSMesaDestroyContext(ctx);
    return api_done();
}
