/* ARB_pixel_buffer_object: with a buffer bound to GL_PIXEL_UNPACK_BUFFER or
 * GL_PIXEL_PACK_BUFFER, the pointer of a pixel command is an offset into it. Each command
 * through a buffer must give the bytes the same command gives through client memory (the
 * independent reference: softgl's client paths are checked against hand-computed values
 * elsewhere, and Mesa runs this program too), and the extension's errors: a mapped buffer,
 * a range past the buffer's end, a misaligned glPixelMap offset (GL_INVALID_OPERATION). */
#define GL_GLEXT_PROTOTYPES
#include "check.h"
#include <GL/glext.h>

enum { W = 32, H = 32 };
#define OFF(n) ((void *)(size_t)(n))

static unsigned char img[16 * 16 * 4];

static void fill_img(void) {
    for (int i = 0; i < 16 * 16; i++) {
        img[4 * i] = (unsigned char)(i * 7);
        img[4 * i + 1] = (unsigned char)(255 - i);
        img[4 * i + 2] = (unsigned char)(i * 13 + 5);
        img[4 * i + 3] = 255;
    }
}

static int same(const void *a, const void *b, size_t n) { return memcmp(a, b, n) == 0; }

/* A buffer of `n` bytes holding `data` at offset `off`, bound to `target`. */
static GLuint buffer_with(GLenum target, const void *data, size_t n, size_t off) {
    GLuint b;
    glGenBuffers(1, &b);
    glBindBuffer(target, b);
    glBufferData(target, (GLsizeiptr)(n + off), NULL, GL_STREAM_DRAW);
    if (data)
        glBufferSubData(target, (GLintptr)off, (GLsizeiptr)n, data);
    return b;
}

static void test_bindings(void) {
    GLuint b[2];
    GLint v = -1;
    glGenBuffers(2, b);
    glBindBuffer(GL_PIXEL_PACK_BUFFER_ARB, b[0]);
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER_ARB, b[1]);
    check_error("bind both", GL_NO_ERROR);
    glGetIntegerv(GL_PIXEL_PACK_BUFFER_BINDING_ARB, &v);
    check_int("PIXEL_PACK_BUFFER_BINDING", (GLint)b[0], v);
    glGetIntegerv(GL_PIXEL_UNPACK_BUFFER_BINDING_ARB, &v);
    check_int("PIXEL_UNPACK_BUFFER_BINDING", (GLint)b[1], v);
    glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
    glBindBuffer(GL_PIXEL_PACK_BUFFER_ARB, 0);
    glPopClientAttrib();
    glGetIntegerv(GL_PIXEL_PACK_BUFFER_BINDING_ARB, &v);
    check_int("pack binding restored by glPopClientAttrib", (GLint)b[0], v);
    glDeleteBuffers(2, b);
    glGetIntegerv(GL_PIXEL_PACK_BUFFER_BINDING_ARB, &v);
    check_int("pack binding 0 after delete", 0, v);
    glGetIntegerv(GL_PIXEL_UNPACK_BUFFER_BINDING_ARB, &v);
    check_int("unpack binding 0 after delete", 0, v);
}

static void test_textures(void) {
    static unsigned char got[16 * 16 * 4], want[16 * 16 * 4];
    GLuint t[2];
    glGenTextures(2, t);
    /* Reference: from client memory. */
    glBindTexture(GL_TEXTURE_2D, t[0]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 3, 5, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, img + 64);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, want);

    GLuint b = buffer_with(GL_PIXEL_UNPACK_BUFFER_ARB, img, sizeof img, 100);
    glBindTexture(GL_TEXTURE_2D, t[1]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, OFF(100));
    check_error("glTexImage2D from the unpack buffer", GL_NO_ERROR);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 3, 5, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, OFF(164));
    check_error("glTexSubImage2D from the unpack buffer", GL_NO_ERROR);
    /* Past the end: 16 x 16 RGBA from offset 101 needs one byte more than there is. */
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 16, 16, GL_RGBA, GL_UNSIGNED_BYTE, OFF(101));
    check_error("glTexSubImage2D past the buffer's end", GL_INVALID_OPERATION);
    glTexImage2D(GL_TEXTURE_2D, 1, GL_RGBA8, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, OFF(101));
    check_error("glTexImage2D past the buffer's end", GL_INVALID_OPERATION);
    glMapBuffer(GL_PIXEL_UNPACK_BUFFER_ARB, GL_READ_ONLY);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, OFF(0));
    check_error("glTexSubImage2D from a mapped buffer", GL_INVALID_OPERATION);
    glUnmapBuffer(GL_PIXEL_UNPACK_BUFFER_ARB);
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER_ARB, 0);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, got);
    check_true("texture from the buffer == texture from client memory", same(got, want, sizeof got),
               "identical texels");

    /* glGetTexImage into the pack buffer at offset 8. */
    GLuint p = buffer_with(GL_PIXEL_PACK_BUFFER_ARB, NULL, sizeof got, 8);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, OFF(8));
    check_error("glGetTexImage into the pack buffer", GL_NO_ERROR);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, OFF(9));
    check_error("glGetTexImage past the pack buffer's end", GL_INVALID_OPERATION);
    memset(got, 0, sizeof got);
    glGetBufferSubData(GL_PIXEL_PACK_BUFFER_ARB, 8, sizeof got, got);
    check_true("glGetTexImage into the buffer == into client memory", same(got, want, sizeof got), "identical bytes");
    glBindBuffer(GL_PIXEL_PACK_BUFFER_ARB, 0);
    glDeleteBuffers(1, &p);
    glDeleteBuffers(1, &b);
    glDeleteTextures(2, t);
}

static void test_read_draw(void) {
    static unsigned char want[W * H * 4], got[W * H * 4];
    glClearColor(0.1f, 0.2f, 0.3f, 0.4f);
    glClear(GL_COLOR_BUFFER_BIT);
    glRasterPos2i(4, 6);
    glDrawPixels(16, 16, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, want);

    glClear(GL_COLOR_BUFFER_BIT);
    GLuint b = buffer_with(GL_PIXEL_UNPACK_BUFFER_ARB, img, sizeof img, 0);
    glRasterPos2i(4, 6);
    glDrawPixels(16, 16, GL_RGBA, GL_UNSIGNED_BYTE, NULL); /* offset 0 */
    check_error("glDrawPixels from the unpack buffer", GL_NO_ERROR);
    glDrawPixels(16, 17, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    check_error("glDrawPixels past the buffer's end", GL_INVALID_OPERATION);
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER_ARB, 0);

    GLuint p = buffer_with(GL_PIXEL_PACK_BUFFER_ARB, NULL, sizeof got, 4);
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, OFF(4));
    check_error("glReadPixels into the pack buffer", GL_NO_ERROR);
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, OFF(5));
    check_error("glReadPixels past the pack buffer's end", GL_INVALID_OPERATION);
    unsigned char *m = glMapBuffer(GL_PIXEL_PACK_BUFFER_ARB, GL_READ_ONLY);
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, OFF(4));
    check_error("glReadPixels into a mapped buffer", GL_INVALID_OPERATION);
    check_true("mapped", m != NULL, "a pointer");
    if (m)
        check_true("glReadPixels into the buffer == into client memory (after glDrawPixels from a buffer)",
                   same(m + 4, want, sizeof want), "identical bytes");
    glUnmapBuffer(GL_PIXEL_PACK_BUFFER_ARB);

    /* Depth through the pack buffer, as floats. */
    static float dwant[W * H], dgot[W * H];
    glEnable(GL_DEPTH_TEST);
    glClearDepth(0.25);
    glClear(GL_DEPTH_BUFFER_BIT);
    glDisable(GL_DEPTH_TEST);
    glBindBuffer(GL_PIXEL_PACK_BUFFER_ARB, 0);
    glReadPixels(0, 0, W, H, GL_DEPTH_COMPONENT, GL_FLOAT, dwant);
    glBindBuffer(GL_PIXEL_PACK_BUFFER_ARB, p);
    glReadPixels(0, 0, W, H, GL_DEPTH_COMPONENT, GL_FLOAT, OFF(0));
    glGetBufferSubData(GL_PIXEL_PACK_BUFFER_ARB, 0, sizeof dgot, dgot);
    check_error("depth into the pack buffer", GL_NO_ERROR);
    check_true("depth through the buffer == client", same(dgot, dwant, sizeof dgot), "identical floats");
    glBindBuffer(GL_PIXEL_PACK_BUFFER_ARB, 0);
    glDeleteBuffers(1, &p);

    /* glBitmap from the unpack buffer. */
    static const unsigned char bits[8] = {0x81, 0x42, 0x24, 0x18, 0x18, 0x24, 0x42, 0x81};
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1, 1, 0);
    glRasterPos2i(10, 10);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glBitmap(8, 8, 0, 0, 0, 0, bits);
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, want);
    glClear(GL_COLOR_BUFFER_BIT);
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER_ARB, b);
    glBufferSubData(GL_PIXEL_UNPACK_BUFFER_ARB, 20, 8, bits);
    glRasterPos2i(10, 10);
    glBitmap(8, 8, 0, 0, 0, 0, OFF(20));
    check_error("glBitmap from the unpack buffer", GL_NO_ERROR);
    glBitmap(8, 8, 0, 0, 0, 0, OFF(sizeof img - 7));
    check_error("glBitmap past the buffer's end", GL_INVALID_OPERATION);
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER_ARB, 0);
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, got);
    check_true("glBitmap from the buffer == from client memory", same(got, want, sizeof got), "identical pixels");
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);

    /* A display list takes the buffer's bytes when it is compiled (5.4). */
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER_ARB, b);
    glBufferSubData(GL_PIXEL_UNPACK_BUFFER_ARB, 0, sizeof img, img); /* the bitmap overwrote some */
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glRasterPos2i(4, 6);
    glDrawPixels(16, 16, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glEndList();
    static unsigned char zeros[sizeof img];
    glBufferSubData(GL_PIXEL_UNPACK_BUFFER_ARB, 0, sizeof zeros, zeros);
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER_ARB, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glRasterPos2i(4, 6);
    glDrawPixels(16, 16, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, want);
    glClear(GL_COLOR_BUFFER_BIT);
    glCallList(list);
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, got);
    check_true("compiled glDrawPixels keeps the bytes of compile time", same(got, want, sizeof got),
               "the image, not the later zeros");

    glDeleteLists(list, 1);
    glDeleteBuffers(1, &b);
}

static void test_stipple_and_maps(void) {
    unsigned char pat[128], back[128];
    for (int i = 0; i < 128; i++)
        pat[i] = (unsigned char)(i * 37 + 11);
    GLuint b = buffer_with(GL_PIXEL_UNPACK_BUFFER_ARB, pat, sizeof pat, 12);
    glPolygonStipple(OFF(12));
    check_error("glPolygonStipple from the unpack buffer", GL_NO_ERROR);
    glPolygonStipple(OFF(13));
    check_error("glPolygonStipple past the buffer's end", GL_INVALID_OPERATION);
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER_ARB, 0);
    GLuint p = buffer_with(GL_PIXEL_PACK_BUFFER_ARB, NULL, sizeof back, 0);
    glGetPolygonStipple(OFF(0));
    check_error("glGetPolygonStipple into the pack buffer", GL_NO_ERROR);
    glGetBufferSubData(GL_PIXEL_PACK_BUFFER_ARB, 0, sizeof back, back);
    check_true("stipple through both buffers", same(back, pat, sizeof back), "the same 128 bytes");
    glGetPolygonStipple(OFF(1));
    check_error("glGetPolygonStipple past the pack buffer's end", GL_INVALID_OPERATION);

    const GLfloat map[4] = {0.0f, 0.25f, 0.5f, 1.0f};
    GLfloat gotmap[4] = {0};
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER_ARB, b);
    glBufferSubData(GL_PIXEL_UNPACK_BUFFER_ARB, 16, sizeof map, map);
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 4, OFF(16));
    check_error("glPixelMapfv from the unpack buffer", GL_NO_ERROR);
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 4, OFF(18));
    check_error("glPixelMapfv at a misaligned offset", GL_INVALID_OPERATION);
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 64, OFF(16));
    check_error("glPixelMapfv past the buffer's end", GL_INVALID_OPERATION);
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER_ARB, 0);
    glGetPixelMapfv(GL_PIXEL_MAP_R_TO_R, OFF(4));
    check_error("glGetPixelMapfv into the pack buffer", GL_NO_ERROR);
    glGetPixelMapfv(GL_PIXEL_MAP_R_TO_R, OFF(2));
    check_error("glGetPixelMapfv at a misaligned offset", GL_INVALID_OPERATION);
    glGetBufferSubData(GL_PIXEL_PACK_BUFFER_ARB, 4, sizeof gotmap, gotmap);
    check_true("pixel map through both buffers", same(gotmap, map, sizeof map), "0, 0.25, 0.5, 1");
    glBindBuffer(GL_PIXEL_PACK_BUFFER_ARB, 0);
    glDeleteBuffers(1, &p);
    glDeleteBuffers(1, &b);
}

int main(void) {
    static unsigned char buf[W * H * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H)) return 2;
    check_true("GL_ARB_pixel_buffer_object listed",
               strstr((const char *)glGetString(GL_EXTENSIONS), "GL_ARB_pixel_buffer_object ") != NULL, "listed");
    pixel_ortho(W, H);
    glDisable(GL_DITHER);
    fill_img();
    test_bindings();
    test_textures();
    test_read_draw();
    test_stipple_and_maps();
    check_error("end", GL_NO_ERROR);
    OSMesaDestroyContext(ctx);
    return api_done();
}
