/* OSMesaGetProcAddress: known names give the linked function's address and calling through
 * the pointer works; unknown names (and NULL) give NULL without crashing. */
#include "check.h"

#define W 4
#define H 4

typedef void (*clear_color_fn)(GLclampf, GLclampf, GLclampf, GLclampf);
typedef void (*clear_fn)(GLbitfield);
typedef void (*get_floatv_fn)(GLenum, GLfloat *);
typedef OSMesaContext (*get_current_fn)(void);

int main(void) {
    static unsigned char buf[W * H * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    if (!check(ctx && OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H), "setup", "a current context"))
        return api_done();

    struct {
        const char *name;
        OSMESAproc linked;
    } known[] = {
        {"glClear", (OSMESAproc)glClear},
        {"glVertex3f", (OSMESAproc)glVertex3f},
        {"glClearColor", (OSMESAproc)glClearColor},
        {"glGetFloatv", (OSMESAproc)glGetFloatv},
        {"glLoadTransposeMatrixf", (OSMESAproc)glLoadTransposeMatrixf},
        {"OSMesaMakeCurrent", (OSMESAproc)OSMesaMakeCurrent},
        {"OSMesaGetCurrentContext", (OSMESAproc)OSMesaGetCurrentContext},
    };
    for (unsigned i = 0; i < sizeof known / sizeof known[0]; i++) {
        OSMESAproc p = OSMesaGetProcAddress(known[i].name);
        check(p != NULL, N("%s_non_null", known[i].name), "expected a pointer, got NULL");
        check(p == known[i].linked, N("%s_is_linked_address", known[i].name), "expected %p (&%s), got %p",
              (void *)known[i].linked, known[i].name, (void *)p);
    }

    /* Calling through the pointers. */
    clear_color_fn cc = (clear_color_fn)OSMesaGetProcAddress("glClearColor");
    clear_fn cl = (clear_fn)OSMesaGetProcAddress("glClear");
    get_floatv_fn gf = (get_floatv_fn)OSMesaGetProcAddress("glGetFloatv");
    get_current_fn gc = (get_current_fn)OSMesaGetProcAddress("OSMesaGetCurrentContext");
    if (cc && cl && gf && gc) {
        cc(0.0f, 1.0f, 0.0f, 1.0f);
        float v[4] = {-1, -1, -1, -1};
        gf(GL_COLOR_CLEAR_VALUE, v);
        check(v[0] == 0 && v[1] == 1 && v[2] == 0 && v[3] == 1, "call_glClearColor_and_glGetFloatv",
              "expected (0,1,0,1), got (%g,%g,%g,%g)", v[0], v[1], v[2], v[3]);
        cl(GL_COLOR_BUFFER_BIT);
        glFinish();
        check(buf[0] == 0 && buf[1] == 255 && buf[2] == 0 && buf[3] == 255, "call_glClear",
              "expected pixel (0,255,0,255), got (%d,%d,%d,%d)", buf[0], buf[1], buf[2], buf[3]);
        check_ptr("call_OSMesaGetCurrentContext", ctx, gc());
    } else {
        check(0, "call_through_pointers", "expected all four pointers, got a NULL");
    }

    const char *unknown[] = {"glNotAFunction", "foo", "", "gl", "OSMesa", "glClearX", "xglClear"};
    for (unsigned i = 0; i < sizeof unknown / sizeof unknown[0]; i++) {
        OSMESAproc p = OSMesaGetProcAddress(unknown[i]);
        check(p == NULL, N("unknown_name_\"%s\"_null", unknown[i]), "expected NULL, got %p", (void *)p);
    }
    check_error("no_error", GL_NO_ERROR);
    /* Last, since a NULL name crashes some implementations. */
    OSMESAproc p = OSMesaGetProcAddress(NULL);
    check(p == NULL, "null_name_null_no_crash", "expected NULL, got %p", (void *)p);

    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(ctx);
    return api_done();
}
