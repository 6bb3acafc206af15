/* H34: matrix stack overflow/underflow (2.11.2, 2.5, 6.2) for MODELVIEW, PROJECTION and
 * TEXTURE (attribute stacks are a later feature). [MUST] max depths >= 32/2/2; pushing to max
 * raises no error and the depth query equals max; one more push gives GL_STACK_OVERFLOW with
 * depth and top unchanged; pops restore each level's matrix; one pop too many gives
 * GL_STACK_UNDERFLOW with the top unchanged; an error is reported once, then GL_NO_ERROR. */
#include "harness.h"

static void mat(float *m, int k) {
    for (int i = 0; i < 16; i++) m[i] = (float)(k * 17 + i) * 0.25f + (i % 5 == 0 ? 1 : 0);
}

int main(void) {
    hc_begin();
    static const GLenum mode[3] = {GL_MODELVIEW, GL_PROJECTION, GL_TEXTURE};
    static const GLenum qmax[3] = {GL_MAX_MODELVIEW_STACK_DEPTH, GL_MAX_PROJECTION_STACK_DEPTH,
                                   GL_MAX_TEXTURE_STACK_DEPTH};
    static const GLenum qdepth[3] = {GL_MODELVIEW_STACK_DEPTH, GL_PROJECTION_STACK_DEPTH,
                                     GL_TEXTURE_STACK_DEPTH};
    static const GLenum qmat[3] = {GL_MODELVIEW_MATRIX, GL_PROJECTION_MATRIX, GL_TEXTURE_MATRIX};
    static const char *name[3] = {"modelview", "projection", "texture"};
    static const int minmax[3] = {32, 2, 2};
    for (int s = 0; s < 3; s++) {
        hc_result r;
        hc_res_init(&r, "H34-%s", name[s]);
        hc_drain_errors();
        glMatrixMode(mode[s]);
        GLint mx = 0, depth = 0;
        glGetIntegerv(qmax[s], &mx);
        glGetIntegerv(qdepth[s], &depth);
        hc_must(&r, mx >= minmax[s] && mx <= 4096, "max depth below minimum");
        hc_must(&r, depth == 1, "initial depth not 1");
        if (mx > 4096) mx = 4096;
        float m[16], got[16];
        for (int k = 1; k < mx; k++) {
            mat(m, k);
            glLoadMatrixf(m);
            glPushMatrix();
        }
        hc_must(&r, glGetError() == GL_NO_ERROR, "error while pushing to max");
        glGetIntegerv(qdepth[s], &depth);
        hc_must(&r, depth == mx, "depth != max after pushes");
        mat(m, 9999);
        glLoadMatrixf(m);
        glPushMatrix();
        hc_must(&r, glGetError() == GL_STACK_OVERFLOW, "no GL_STACK_OVERFLOW");
        hc_must(&r, glGetError() == GL_NO_ERROR, "error flag not cleared after one read");
        glGetIntegerv(qdepth[s], &depth);
        glGetFloatv(qmat[s], got);
        hc_must(&r, depth == mx, "depth changed by overflowing push");
        hc_must(&r, memcmp(m, got, sizeof m) == 0, "top changed by overflowing push");
        int restore_ok = 1;
        for (int k = mx - 1; k >= 1; k--) {
            glPopMatrix();
            mat(m, k);
            glGetFloatv(qmat[s], got);
            if (memcmp(m, got, sizeof m)) restore_ok = 0;
        }
        hc_must(&r, restore_ok, "pop did not restore the pushed matrix");
        hc_must(&r, glGetError() == GL_NO_ERROR, "error while popping");
        glPopMatrix();
        hc_must(&r, glGetError() == GL_STACK_UNDERFLOW, "no GL_STACK_UNDERFLOW");
        hc_must(&r, glGetError() == GL_NO_ERROR, "error flag not cleared after one read");
        glGetIntegerv(qdepth[s], &depth);
        glGetFloatv(qmat[s], got);
        mat(m, 1);
        hc_must(&r, depth == 1, "depth changed by underflowing pop");
        hc_must(&r, memcmp(m, got, sizeof m) == 0, "top changed by underflowing pop");
        glLoadIdentity();
        hc_extra(&r, "\"max_depth\":%d", (int)mx);
        hc_no_error(&r);
        report(&r);
    }
    glMatrixMode(GL_MODELVIEW);
    return hc_end();
}
