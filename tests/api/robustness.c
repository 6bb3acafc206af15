/* Hard but legal input (issue 19 findings 2, 3, 4, 7, 8): sizes and offsets near INT_MAX,
 * enabled arrays the state does not consume left NULL, huge client images, huge name
 * reservations, scissor boxes outside the window, and the errors the spec gives for the
 * small cases. Each call must give the spec's error (or none) without crashing, aborting or
 * reading past the memory the call describes. Expected values from the GL 1.5 spec; Mesa
 * 22.3 agrees except where noted in docs/COVERAGE.md. */
#include "check.h"
#include <limits.h>
#include <sys/mman.h>

#define W 32
#define H 32

static unsigned char buf[W * H * 4];

static void ortho(void) {
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

int main(void) {
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 8, 16, NULL);
    if (!check(ctx && OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H), "setup", "a current context"))
        return api_done();
    ortho();

    /* Finding 2: glTexSubImage sizes and offsets past the level are GL_INVALID_VALUE, read
     * nothing (px holds 16 bytes; a read of INT_MAX pixels would fault). */
    {
        static unsigned char px[16];
        GLuint t;
        glGenTextures(1, &t);
        glBindTexture(GL_TEXTURE_2D, t);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
        drain_errors();
        glTexSubImage2D(GL_TEXTURE_2D, 0, 1, 0, INT_MAX, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
        check_error("texsubimage_width_int_max", GL_INVALID_VALUE);
        glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 1, 1, INT_MAX, GL_RGBA, GL_UNSIGNED_BYTE, px);
        check_error("texsubimage_height_int_max", GL_INVALID_VALUE);
        glTexSubImage2D(GL_TEXTURE_2D, 0, INT_MAX, 0, 2, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
        check_error("texsubimage_xoffset_int_max", GL_INVALID_VALUE);
        glTexSubImage2D(GL_TEXTURE_2D, 0, 0, INT_MAX, 1, 2, GL_RGBA, GL_UNSIGNED_BYTE, px);
        check_error("texsubimage_yoffset_int_max", GL_INVALID_VALUE);
        glTexSubImage1D(GL_TEXTURE_1D, 0, 0, INT_MAX, GL_RGBA, GL_UNSIGNED_BYTE, px);
        check_error("texsubimage1d_without_image", GL_INVALID_OPERATION);
        glTexSubImage2D(GL_TEXTURE_2D, 0, 4, 4, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, px);
        check_error("texsubimage_inside_ok", GL_NO_ERROR);
        glDeleteTextures(1, &t);
    }

    /* Finding 3: enabled arrays the state does not consume are not read, NULL or not. */
    {
        static const GLfloat v[] = {4, 4, 28, 4, 16, 28};
        glClearColor(0, 0, 0, 0);
        glClear(GL_COLOR_BUFFER_BIT);
        glColor4f(0, 1, 0, 1);
        glVertexPointer(2, GL_FLOAT, 0, v);
        glNormalPointer(GL_FLOAT, 0, NULL);
        glTexCoordPointer(2, GL_FLOAT, 0, NULL);
        glEnableClientState(GL_VERTEX_ARRAY);
        glEnableClientState(GL_NORMAL_ARRAY);
        glEnableClientState(GL_TEXTURE_COORD_ARRAY);
        glDrawArrays(GL_TRIANGLES, 0, 3);
        static const GLubyte idx[] = {0, 1, 2};
        glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_BYTE, idx);
        check_error("null_unused_arrays_no_error", GL_NO_ERROR);
        glFinish();
        check_hex("null_unused_arrays_drawn", 0xff00ff00u, ((unsigned *)buf)[12 * W + 16]);
        /* Used but NULL (lighting on): never read, the current normal applies. */
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
        glDrawArrays(GL_TRIANGLES, 0, 3);
        check_error("null_used_normal_array_no_error", GL_NO_ERROR);
        glDisable(GL_LIGHTING);
        glDisableClientState(GL_NORMAL_ARRAY);
        glDisableClientState(GL_TEXTURE_COORD_ARRAY);
        glDisableClientState(GL_VERTEX_ARRAY);
    }

    /* Finding 4. */
    {
        check_int("makecurrent_null_ctx_with_buffer_false", GL_FALSE, OSMesaMakeCurrent(NULL, buf, GL_UNSIGNED_BYTE, W, H));
        check_ptr("makecurrent_null_ctx_with_buffer_keeps_current", ctx, OSMesaGetCurrentContext());
        drain_errors();
        glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, 1);
        check_error("texenvf_env_color_invalid_enum", GL_INVALID_ENUM);
        glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_DECAL);
        check_error("combine_rgb_decal_invalid_enum", GL_INVALID_ENUM);
        glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_DOT3_RGB);
        check_error("combine_alpha_dot3_invalid_enum", GL_INVALID_ENUM);
        glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_ALPHA, GL_SRC_COLOR);
        check_error("operand_alpha_src_color_invalid_enum", GL_INVALID_ENUM);
        glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_TEXTURE0 + 31);
        check_error("source_missing_unit_invalid_enum", GL_INVALID_ENUM);
        GLint env;
        glGetTexEnviv(GL_TEXTURE_ENV, GL_COMBINE_RGB, &env);
        check_hex("combine_rgb_unchanged", GL_MODULATE, env);
        static GLubyte ci[16];
        glReadPixels(0, 0, 2, 2, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, ci);
        check_error("readpixels_color_index_rgba_invalid_operation", GL_INVALID_OPERATION);
        glStencilFunc(GL_ALWAYS, 300, 0xff);
        GLint ref = -1;
        glGetIntegerv(GL_STENCIL_REF, &ref);
        check_int("stencil_ref_clamped_to_255", 255, ref);
        glStencilFunc(GL_ALWAYS, -5, 0xff);
        glGetIntegerv(GL_STENCIL_REF, &ref);
        check_int("stencil_ref_clamped_to_0", 0, ref);
        glStencilFunc(GL_ALWAYS, 0, 0xff);
    }

    /* Finding 7: an accumulation clear under a scissor box outside the window. */
    {
        drain_errors();
        glEnable(GL_SCISSOR_TEST);
        glScissor(100, 0, 10, 10);
        glClear(GL_ACCUM_BUFFER_BIT);
        glAccum(GL_LOAD, 1.0f);
        glAccum(GL_RETURN, 1.0f);
        glScissor(-50, -50, 10, 10);
        glClear(GL_ACCUM_BUFFER_BIT | GL_COLOR_BUFFER_BIT);
        check_error("accum_scissor_outside_no_error", GL_NO_ERROR);
        glDisable(GL_SCISSOR_TEST);
    }

    /* Finding 8: huge but legal requests fail with the spec's error or work, quickly. */
    {
        size_t big = (size_t)65536 * 65536 * 4;
        const unsigned char *zeros = mmap(NULL, big, PROT_READ, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
        if (check(zeros != MAP_FAILED, "mmap_16_gib_read_only", "a mapping")) {
            drain_errors();
            glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 65536, 65536, 0, GL_RGBA, GL_UNSIGNED_BYTE, zeros);
            check_error("teximage_65536_invalid_value", GL_INVALID_VALUE);
            glClearColor(1, 1, 1, 1);
            glClear(GL_COLOR_BUFFER_BIT);
            glWindowPos2i(0, 0);
            glDrawPixels(65536, 65536, GL_RGBA, GL_UNSIGNED_BYTE, zeros);
            check_error("drawpixels_65536_no_error", GL_NO_ERROR);
            glFinish();
            check_hex("drawpixels_65536_drew_zeros", 0u, ((unsigned *)buf)[5 * W + 5]);
            glBitmap(1 << 30, 8, 0, 0, 0, 0, zeros);
            check_error("bitmap_2e30_wide_no_error", GL_NO_ERROR);
            munmap((void *)zeros, big);
        }
        GLuint first = glGenLists(100000000);
        check(first != 0, "genlists_1e8", "nonzero, got 0");
        check_int("genlists_1e8_last_is_list", GL_TRUE, glIsList(first + 99999999));
        check_int("genlists_1e8_past_last_not_list", GL_FALSE, glIsList(first + 100000000));
        glNewList(first + 5, GL_COMPILE);
        glEndList();
        check_int("genlists_1e8_compiled_one_is_list", GL_TRUE, glIsList(first + 5));
        check_int("genlists_1e8_neighbour_is_list", GL_TRUE, glIsList(first + 6));
        glDeleteLists(first, 100000000);
        check_int("genlists_1e8_deleted", GL_FALSE, glIsList(first + 6));
        /* Vertex array disabled: nothing is read; the index arithmetic must not wrap. */
        glDrawArrays(GL_POINTS, INT_MAX, 2);
        check_error("drawarrays_first_int_max_no_error", GL_NO_ERROR);
        glPixelTransferi(GL_INDEX_SHIFT, INT_MIN);
        static const GLubyte one[4] = {7, 7, 7, 7};
        glDrawPixels(2, 2, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, one);
        glPixelTransferi(GL_INDEX_SHIFT, INT_MAX);
        glDrawPixels(2, 2, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, one);
        glPixelTransferi(GL_INDEX_SHIFT, 0);
        check_error("index_shift_extremes_no_error", GL_NO_ERROR);
    }

    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(ctx);
    return api_done();
}
