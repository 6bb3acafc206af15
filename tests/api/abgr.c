/* EXT_abgr: GL_ABGR_EXT pixel groups (A, B, G, R in element order) in glDrawPixels,
 * glReadPixels, glTexImage2D / glTexSubImage2D and glGetTexImage, with unsigned bytes, floats
 * and a 4-component packed type, and the extension string. Expected bytes are the EXT_abgr
 * spec's reordering of hand-chosen RGBA values. */
#define GL_GLEXT_PROTOTYPES
#include "check.h"
#include <GL/glext.h>

#define W 4
#define H 4
static unsigned char buf[W * H * 4];

int main(void) {
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    if (!check(ctx && OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H), "setup", "a current context"))
        return api_done();
    const char *ext = (const char *)glGetString(GL_EXTENSIONS);
    check(ext && strstr(ext, "GL_EXT_abgr "), "extension string lists GL_EXT_abgr", "listed");
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);

    /* glDrawPixels of one ABGR pixel (A=0x40, B=0x30, G=0x20, R=0x10) at the origin. */
    glRasterPos2f(-1, -1);
    const GLubyte px[4] = {0x40, 0x30, 0x20, 0x10};
    glDrawPixels(1, 1, GL_ABGR_EXT, GL_UNSIGNED_BYTE, px);
    check_int("DrawPixels ABGR: no error", GL_NO_ERROR, glGetError());
    glFinish();
    check(buf[0] == 0x10 && buf[1] == 0x20 && buf[2] == 0x30 && buf[3] == 0x40, "DrawPixels ABGR: stored RGBA",
          "10 20 30 40, got %02x %02x %02x %02x", buf[0], buf[1], buf[2], buf[3]);

    /* glReadPixels back as ABGR bytes, floats and UNSIGNED_INT_8_8_8_8 (first component in
     * the most significant byte: A). */
    GLubyte out[4] = {0};
    glReadPixels(0, 0, 1, 1, GL_ABGR_EXT, GL_UNSIGNED_BYTE, out);
    check(out[0] == 0x40 && out[1] == 0x30 && out[2] == 0x20 && out[3] == 0x10, "ReadPixels ABGR bytes",
          "40 30 20 10, got %02x %02x %02x %02x", out[0], out[1], out[2], out[3]);
    GLfloat f[4] = {0};
    glReadPixels(0, 0, 1, 1, GL_ABGR_EXT, GL_FLOAT, f);
    check(fabsf(f[0] - 0x40 / 255.0f) < 1e-6f && fabsf(f[3] - 0x10 / 255.0f) < 1e-6f, "ReadPixels ABGR floats",
          "A first, R last, got %f .. %f", f[0], f[3]);
    GLuint packed = 0;
    glReadPixels(0, 0, 1, 1, GL_ABGR_EXT, GL_UNSIGNED_INT_8_8_8_8, &packed);
    check_int("ReadPixels ABGR packed: no error", GL_NO_ERROR, glGetError());
    check_hex("ReadPixels ABGR UNSIGNED_INT_8_8_8_8", 0x40302010u, packed);
    glReadPixels(0, 0, 1, 1, GL_ABGR_EXT, GL_UNSIGNED_BYTE_3_3_2, out);
    check_int("ABGR with a 3-component packed type", GL_INVALID_OPERATION, glGetError());

    /* A 2x1 ABGR texture, read back as RGBA and as ABGR, then a sub-image. */
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    const GLubyte t[8] = {0xFF, 0x03, 0x02, 0x01, 0x80, 0x07, 0x06, 0x05};
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 1, 0, GL_ABGR_EXT, GL_UNSIGNED_BYTE, t);
    check_int("TexImage2D ABGR: no error", GL_NO_ERROR, glGetError());
    GLubyte g[8] = {0};
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, g);
    check(g[0] == 1 && g[1] == 2 && g[2] == 3 && g[3] == 0xFF && g[4] == 5 && g[7] == 0x80, "texels from ABGR",
          "01 02 03 ff 05 .. 80, got %02x %02x %02x %02x %02x .. %02x", g[0], g[1], g[2], g[3], g[4], g[7]);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_ABGR_EXT, GL_UNSIGNED_BYTE, g);
    check(memcmp(g, t, 8) == 0, "GetTexImage ABGR round trip", "the uploaded bytes");
    const GLushort sub = 0xF84C; /* UNSIGNED_SHORT_4_4_4_4 ABGR: A=F, B=8, G=4, R=C */
    glTexSubImage2D(GL_TEXTURE_2D, 0, 1, 0, 1, 1, GL_ABGR_EXT, GL_UNSIGNED_SHORT_4_4_4_4, &sub);
    check_int("TexSubImage2D ABGR 4_4_4_4: no error", GL_NO_ERROR, glGetError());
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, g);
    check(g[4] == 0xCC && g[5] == 0x44 && g[6] == 0x88 && g[7] == 0xFF, "sub-image from ABGR 4_4_4_4",
          "cc 44 88 ff, got %02x %02x %02x %02x", g[4], g[5], g[6], g[7]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_ABGR_EXT, 2, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, t);
    check_int("ABGR is no internal format", GL_INVALID_VALUE, glGetError());

    OSMesaDestroyContext(ctx);
    return api_done();
}
