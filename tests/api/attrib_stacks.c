/* glPushAttrib/glPopAttrib and glPushClientAttrib/glPopClientAttrib (6.1.14): each group
 * restores exactly what it saved and leaves other state alone; overflow and underflow give
 * GL_STACK_OVERFLOW / GL_STACK_UNDERFLOW. Expected values are the ones set by hand below. */
#include "check.h"

static GLint geti(GLenum p) { GLint v = -12345; glGetIntegerv(p, &v); return v; }
static GLfloat getf(GLenum p) { GLfloat v = -1; glGetFloatv(p, &v); return v; }

int main(void) {
    static unsigned char buf[16 * 16 * 4];
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 16, NULL);
    if (!c || !OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, 16, 16)) { printf("FAIL context\n"); return 1; }

    /* ENABLE_BIT restores enables only. */
    glPushAttrib(GL_ENABLE_BIT);
    glEnable(GL_BLEND); glEnable(GL_DEPTH_TEST); glDisable(GL_DITHER);
    glBlendFunc(GL_ONE, GL_ONE);
    glPopAttrib();
    check_int("enable_blend_restored", 0, glIsEnabled(GL_BLEND));
    check_int("enable_depth_restored", 0, glIsEnabled(GL_DEPTH_TEST));
    check_int("enable_dither_restored", 1, glIsEnabled(GL_DITHER));
    check_int("blend_func_not_in_enable_bit", GL_ONE, geti(GL_BLEND_DST));

    /* COLOR_BUFFER_BIT: blend func, clear color, color mask, alpha func, logic op, and the
     * color-buffer enables. */
    glBlendFunc(GL_ONE, GL_ZERO);
    glClearColor(0.25f, 0.5f, 0.75f, 1.0f);
    glPushAttrib(GL_COLOR_BUFFER_BIT);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA); glEnable(GL_BLEND);
    glClearColor(1, 0, 0, 0); glColorMask(0, 1, 0, 1); glAlphaFunc(GL_GREATER, 0.5f); glLogicOp(GL_XOR);
    glEnable(GL_DEPTH_TEST); glDepthFunc(GL_GREATER);
    glPopAttrib();
    check_int("color_blend_src", GL_ONE, geti(GL_BLEND_SRC));
    check_int("color_blend_enable", 0, glIsEnabled(GL_BLEND));
    { GLfloat cc[4]; glGetFloatv(GL_COLOR_CLEAR_VALUE, cc); check_near("color_clear_r", 0.25, cc[0], 1e-6); }
    { GLboolean m[4]; glGetBooleanv(GL_COLOR_WRITEMASK, m); check_int("color_mask_r", 1, m[0]); }
    check_int("color_alpha_func", GL_ALWAYS, geti(GL_ALPHA_TEST_FUNC));
    check_int("color_logic_op", GL_COPY, geti(GL_LOGIC_OP_MODE));
    check_int("depth_test_untouched", 1, glIsEnabled(GL_DEPTH_TEST));
    check_int("depth_func_untouched", GL_GREATER, geti(GL_DEPTH_FUNC));

    /* DEPTH_BUFFER_BIT, VIEWPORT_BIT, CURRENT_BIT, LINE/POINT/POLYGON, FOG, LIGHTING,
     * SCISSOR, STENCIL, TRANSFORM, HINT in one ALL_ATTRIB_BITS push. */
    glDepthFunc(GL_LESS); glDisable(GL_DEPTH_TEST);
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    check_int("stack_depth_1", 1, geti(GL_ATTRIB_STACK_DEPTH));
    glDepthFunc(GL_EQUAL); glViewport(1, 2, 3, 4); glColor3f(0.1f, 0.2f, 0.3f);
    glLineWidth(3); glPointSize(5); glPolygonMode(GL_FRONT, GL_LINE); glFogf(GL_FOG_DENSITY, 2);
    glShadeModel(GL_FLAT); glScissor(1, 1, 2, 2); glStencilFunc(GL_NEVER, 3, 0x0F);
    glMatrixMode(GL_PROJECTION); glHint(GL_FOG_HINT, GL_NICEST); glEnable(GL_LIGHTING);
    glPopAttrib();
    check_int("depth_func", GL_LESS, geti(GL_DEPTH_FUNC));
    { GLint vp[4]; glGetIntegerv(GL_VIEWPORT, vp); check_int("viewport_w", 16, vp[2]); }
    { GLfloat col[4]; glGetFloatv(GL_CURRENT_COLOR, col); check_near("current_color_r", 1.0, col[0], 1e-6); }
    check_near("line_width", 1.0, getf(GL_LINE_WIDTH), 0);
    check_near("point_size", 1.0, getf(GL_POINT_SIZE), 0);
    { GLint pm[2]; glGetIntegerv(GL_POLYGON_MODE, pm); check_int("polygon_mode", GL_FILL, pm[0]); }
    check_near("fog_density", 1.0, getf(GL_FOG_DENSITY), 0);
    check_int("shade_model", GL_SMOOTH, geti(GL_SHADE_MODEL));
    { GLint sb[4]; glGetIntegerv(GL_SCISSOR_BOX, sb); check_int("scissor_w", 16, sb[2]); }
    check_int("stencil_func", GL_ALWAYS, geti(GL_STENCIL_FUNC));
    check_int("matrix_mode", GL_MODELVIEW, geti(GL_MATRIX_MODE));
    check_int("fog_hint", GL_DONT_CARE, geti(GL_FOG_HINT));
    check_int("lighting", 0, glIsEnabled(GL_LIGHTING));
    check_int("stack_depth_0", 0, geti(GL_ATTRIB_STACK_DEPTH));

    /* Overflow and underflow. */
    while (glGetError() != GL_NO_ERROR) {}
    check_int("underflow", GL_STACK_UNDERFLOW, (glPopAttrib(), glGetError()));
    int max = geti(GL_MAX_ATTRIB_STACK_DEPTH);
    check_true("max_depth_at_least_16", max >= 16, ">= 16");
    for (int i = 0; i < max; i++) glPushAttrib(GL_CURRENT_BIT);
    check_int("no_error_to_max", GL_NO_ERROR, glGetError());
    glPushAttrib(GL_CURRENT_BIT);
    check_int("overflow", GL_STACK_OVERFLOW, glGetError());
    for (int i = 0; i < max; i++) glPopAttrib();
    check_int("no_error_back", GL_NO_ERROR, glGetError());

    /* Client attributes: pixel store and vertex arrays. */
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT | GL_CLIENT_VERTEX_ARRAY_BIT);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1); glEnableClientState(GL_VERTEX_ARRAY);
    glPopClientAttrib();
    check_int("client_unpack_alignment", 4, geti(GL_UNPACK_ALIGNMENT));
    check_int("client_vertex_array", 0, glIsEnabled(GL_VERTEX_ARRAY));
    check_int("client_underflow", GL_STACK_UNDERFLOW, (glPopClientAttrib(), glGetError()));

    OSMesaDestroyContext(c);
    return api_done();
}
