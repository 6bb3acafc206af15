/* OSMesaColorClamp changed between two draws into a float buffer takes effect for the second
 * draw, as it does when set before the first. Expected values by hand, from softgl's rule
 * (src/fragment/blend.rs: float buffers clamp blended colors only when OSMesaColorClamp asked
 * for it): a quad of color 0.8 blended ONE, ONE over a clear of 0 gives 0.8, a second one
 * 1.6 unclamped and 1.0 clamped. (Mesa 22's llvmpipe does not clamp blended float colors at
 * all, so it fails the clamped checks whichever way the clamp is set.) */
#include "check.h"

#define S 8

static float buf[S * S * 4];

static void grey_quad(void) {
    glColor4f(0.8f, 0.8f, 0.8f, 0.8f);
    glRectf(-1, -1, 1, 1);
}

static float centre(void) {
    glFinish();
    return buf[(S / 2 * S + S / 2) * 4];
}

/* Two quads in a new context, with the clamp `before` the first and `between` them. */
static float two_quads(int before, int between) {
    OSMesaContext c = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    if (!c || !OSMesaMakeCurrent(c, buf, GL_FLOAT, S, S)) {
        printf("FAIL context\n");
        exit(1);
    }
    OSMesaColorClamp(before ? GL_TRUE : GL_FALSE);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    glClear(GL_COLOR_BUFFER_BIT);
    grey_quad();
    check_near(N("first_draw_%d_%d", before, between), 0.8, centre(), 1e-6);
    OSMesaColorClamp(between ? GL_TRUE : GL_FALSE);
    grey_quad();
    float v = centre();
    OSMesaDestroyContext(c);
    return v;
}

int main(void) {
    check_near("clamped_from_the_start", 1.0, two_quads(1, 1), 1e-6);
    check_near("unclamped_from_the_start", 1.6, two_quads(0, 0), 1e-6);
    check_near("clamp_on_between_draws", 1.0, two_quads(0, 1), 1e-6);
    check_near("clamp_off_between_draws", 1.6, two_quads(1, 0), 1e-6);
    return api_done();
}
