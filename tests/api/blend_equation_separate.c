/* EXT/ATI_blend_equation_separate: glBlendEquationSeparateEXT and its ATI name (resolved
 * through OSMesaGetProcAddress, as Mesa, which does not export it), the queries
 * (GL_BLEND_EQUATION_RGB_EXT = GL_BLEND_EQUATION, GL_BLEND_EQUATION_ALPHA_EXT), Mesa 22.3's
 * errors (GL_INVALID_ENUM for any non-arithmetic mode, GL_LOGIC_OP included, in either
 * argument; GL_INVALID_OPERATION between glBegin/glEnd), glPushAttrib(GL_COLOR_BUFFER_BIT),
 * display lists, and blending with different RGB and alpha equations against values worked
 * out by hand. */
#define GL_GLEXT_PROTOTYPES
#include "check.h"
#include <GL/glext.h>

#define W 16
#define H 16
static unsigned char buf[W * H * 4];
typedef void (*BES)(GLenum, GLenum);

static GLint geti(GLenum e) {
    GLint v = -1;
    glGetIntegerv(e, &v);
    return v;
}

static void check_eqs(const char *name, GLenum rgb, GLenum alpha) {
    check_hex(N("%s_rgb", name), rgb, geti(GL_BLEND_EQUATION_RGB_EXT));
    check_hex(N("%s_alpha", name), alpha, geti(GL_BLEND_EQUATION_ALPHA_EXT));
}

/* Clear to dst, draw a full-window quad of src with blending (ONE, ONE) and the equations;
 * return the centre pixel's channel c. */
static void blend_pixel(BES bes, GLenum rgb, GLenum alpha, const float *dst, const float *src, unsigned char *out) {
    glClearColor(dst[0], dst[1], dst[2], dst[3]);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    bes(rgb, alpha);
    glColor4fv(src);
    glRectf(-1, -1, 1, 1);
    glDisable(GL_BLEND);
    glFinish();
    memcpy(out, buf + (H / 2 * W + W / 2) * 4, 4);
}

static int ub(double v) { return (int)floor(v * 255.0 + 0.5); }

int main(void) {
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    if (!check(ctx && OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H), "setup", "a current context"))
        return api_done();
    const char *ext = (const char *)glGetString(GL_EXTENSIONS);
    check(ext && strstr(ext, "GL_EXT_blend_equation_separate "), "listed_ext", "not in GL_EXTENSIONS");
    check(ext && strstr(ext, "GL_ATI_blend_equation_separate "), "listed_ati", "not in GL_EXTENSIONS");
    BES ext_fn = (BES)OSMesaGetProcAddress("glBlendEquationSeparateEXT");
    BES ati_fn = (BES)OSMesaGetProcAddress("glBlendEquationSeparateATI");
    if (!check(ext_fn && ati_fn, "proc_address", "both names resolve"))
        return api_done();

    check_eqs("initial", GL_FUNC_ADD, GL_FUNC_ADD);
    ext_fn(GL_MIN, GL_FUNC_SUBTRACT);
    check_error("set_no_error", GL_NO_ERROR);
    check_eqs("set", GL_MIN, GL_FUNC_SUBTRACT);
    check_hex("blend_equation_is_rgb", GL_MIN, geti(GL_BLEND_EQUATION));
    ati_fn(GL_FUNC_REVERSE_SUBTRACT, GL_MAX);
    check_eqs("set_ati", GL_FUNC_REVERSE_SUBTRACT, GL_MAX);

    /* Errors leave the state alone. */
    ext_fn(GL_LOGIC_OP, GL_FUNC_ADD);
    check_error("logic_op_rgb", GL_INVALID_ENUM);
    ext_fn(GL_FUNC_ADD, GL_LOGIC_OP);
    check_error("logic_op_alpha", GL_INVALID_ENUM);
    ext_fn(GL_FUNC_ADD, GL_ZERO);
    check_error("bad_alpha", GL_INVALID_ENUM);
    ext_fn(GL_ONE, GL_FUNC_ADD);
    check_error("bad_rgb", GL_INVALID_ENUM);
    glBegin(GL_POINTS);
    ext_fn(GL_FUNC_ADD, GL_FUNC_ADD);
    glEnd();
    check_error("inside_begin_end", GL_INVALID_OPERATION);
    check_eqs("after_errors", GL_FUNC_REVERSE_SUBTRACT, GL_MAX);

    /* glBlendEquation sets both. */
    glBlendEquation(GL_FUNC_SUBTRACT);
    check_eqs("blend_equation_sets_both", GL_FUNC_SUBTRACT, GL_FUNC_SUBTRACT);

    /* GL_COLOR_BUFFER_BIT. */
    ext_fn(GL_MAX, GL_MIN);
    glPushAttrib(GL_COLOR_BUFFER_BIT);
    ext_fn(GL_FUNC_ADD, GL_FUNC_ADD);
    glPopAttrib();
    check_eqs("pop_attrib", GL_MAX, GL_MIN);
    glPushAttrib(GL_ENABLE_BIT);
    ext_fn(GL_FUNC_ADD, GL_FUNC_REVERSE_SUBTRACT);
    glPopAttrib();
    check_eqs("enable_bit_leaves_it", GL_FUNC_ADD, GL_FUNC_REVERSE_SUBTRACT);

    /* Display lists: compiled, not executed, under GL_COMPILE. */
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    ati_fn(GL_MIN, GL_MAX);
    glEndList();
    check_eqs("list_compile_only", GL_FUNC_ADD, GL_FUNC_REVERSE_SUBTRACT);
    glCallList(list);
    check_eqs("list_replayed", GL_MIN, GL_MAX);
    glNewList(list, GL_COMPILE);
    ext_fn(GL_LOGIC_OP, GL_MAX);
    glEndList();
    check_error("list_compile_no_error", GL_NO_ERROR);
    glCallList(list);
    check_error("list_replay_error", GL_INVALID_ENUM);
    check_eqs("list_replay_error_state", GL_MIN, GL_MAX);

    /* Drawing: dst and src chosen so that every equation gives a different result. The
     * expected bytes are the equations on the 8-bit values (+-1 for the framebuffer's
     * rounding). */
    static const GLenum eqs[] = {GL_FUNC_ADD, GL_FUNC_SUBTRACT, GL_FUNC_REVERSE_SUBTRACT, GL_MIN, GL_MAX};
    static const char *en[] = {"add", "sub", "revsub", "min", "max"};
    const float dst[4] = {0.6f, 0.2f, 0.4f, 0.6f}, src[4] = {0.2f, 0.6f, 0.1f, 0.2f};
    for (int i = 0; i < 5; i++)
        for (int j = 0; j < 5; j++) {
            unsigned char px[4];
            blend_pixel(ext_fn, eqs[i], eqs[j], dst, src, px);
            int ok = 1;
            char got[64];
            snprintf(got, sizeof got, "%d %d %d %d", px[0], px[1], px[2], px[3]);
            char want[64];
            int w[4];
            for (int c = 0; c < 4; c++) {
                double d = dst[c], s = src[c], r;
                switch (c < 3 ? eqs[i] : eqs[j]) {
                case GL_FUNC_ADD: r = s + d; break;
                case GL_FUNC_SUBTRACT: r = s - d; break;
                case GL_FUNC_REVERSE_SUBTRACT: r = d - s; break;
                case GL_MIN: r = s < d ? s : d; break;
                default: r = s > d ? s : d; break;
                }
                r = r < 0 ? 0 : r > 1 ? 1 : r;
                w[c] = ub(r);
                if (abs(w[c] - px[c]) > 1)
                    ok = 0;
            }
            snprintf(want, sizeof want, "%d %d %d %d", w[0], w[1], w[2], w[3]);
            check(ok, N("draw_%s_%s", en[i], en[j]), "expected %s (+-1), got %s", want, got);
        }
    check_error("draw_no_error", GL_NO_ERROR);
    OSMesaDestroyContext(ctx);
    return api_done();
}
