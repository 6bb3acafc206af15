/* ARB_map_buffer_range and ARB_copy_buffer: glMapBufferRange's errors in Mesa's order (signs,
 * zero length, unknown bits, READ with INVALIDATE/UNSYNCHRONIZED, FLUSH_EXPLICIT without
 * WRITE, mapping twice, the range against the store), the mapping's pointer, offset, length
 * and flags as queried, writes through a range mapping reaching the store and a draw,
 * glFlushMappedBufferRange's errors, glMapBuffer reporting the whole store, and
 * glCopyBufferSubData between and within buffers with its errors and bindings. Every expected
 * value is the extension specs' (or a hand-computed byte). */
#define GL_GLEXT_PROTOTYPES
#include "check.h"
#include <GL/glext.h>

#define W 16
#define H 16
static unsigned char buf[W * H * 4];

static GLint bufparam(GLenum target, GLenum pname) {
    GLint v = -12345;
    glGetBufferParameteriv(target, pname, &v);
    return v;
}

static GLint geti(GLenum e) {
    GLint v = -1;
    glGetIntegerv(e, &v);
    return v;
}

int main(void) {
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    if (!check(ctx && OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H), "setup", "a current context"))
        return api_done();
    const char *ext = (const char *)glGetString(GL_EXTENSIONS);
    check(ext && strstr(ext, "GL_ARB_map_buffer_range "), "extension string lists map_buffer_range", "listed");
    check(ext && strstr(ext, "GL_ARB_copy_buffer "), "extension string lists copy_buffer", "listed");

    GLuint b[2];
    glGenBuffers(2, b);
    glBindBuffer(GL_ARRAY_BUFFER, b[0]);
    unsigned char init[64];
    for (int i = 0; i < 64; i++)
        init[i] = (unsigned char)i;
    glBufferData(GL_ARRAY_BUFFER, 64, init, GL_STATIC_DRAW);
    check_int("initial error", GL_NO_ERROR, glGetError());

    /* Errors, one at a time; every failed map returns NULL and leaves the buffer unmapped. */
    struct { GLintptr off; GLsizeiptr len; GLbitfield acc; GLenum err; const char *what; } bad[] = {
        {-1, 4, GL_MAP_READ_BIT, GL_INVALID_VALUE, "negative offset"},
        {0, -1, GL_MAP_READ_BIT, GL_INVALID_VALUE, "negative length"},
        {0, 0, GL_MAP_READ_BIT, GL_INVALID_OPERATION, "zero length"},
        {0, 4, GL_MAP_READ_BIT | 0x1000, GL_INVALID_VALUE, "unknown access bit"},
        {0, 4, GL_MAP_INVALIDATE_RANGE_BIT, GL_INVALID_OPERATION, "neither read nor write"},
        {0, 4, GL_MAP_READ_BIT | GL_MAP_INVALIDATE_RANGE_BIT, GL_INVALID_OPERATION, "read + invalidate range"},
        {0, 4, GL_MAP_READ_BIT | GL_MAP_INVALIDATE_BUFFER_BIT, GL_INVALID_OPERATION, "read + invalidate buffer"},
        {0, 4, GL_MAP_READ_BIT | GL_MAP_UNSYNCHRONIZED_BIT, GL_INVALID_OPERATION, "read + unsynchronized"},
        {0, 4, GL_MAP_READ_BIT | GL_MAP_FLUSH_EXPLICIT_BIT, GL_INVALID_OPERATION, "flush explicit without write"},
        {60, 8, GL_MAP_READ_BIT, GL_INVALID_VALUE, "range past the store"},
    };
    for (unsigned i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        void *p = glMapBufferRange(GL_ARRAY_BUFFER, bad[i].off, bad[i].len, bad[i].acc);
        check_int(N("%s: error", bad[i].what), bad[i].err, glGetError());
        check(p == NULL, N("%s: NULL", bad[i].what), "NULL, got %p", p);
        check_int(N("%s: still unmapped", bad[i].what), GL_FALSE, bufparam(GL_ARRAY_BUFFER, GL_BUFFER_MAPPED));
    }
    glMapBufferRange(0x1234, 0, 4, GL_MAP_READ_BIT);
    check_int("bad target", GL_INVALID_ENUM, glGetError());
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glMapBufferRange(GL_ARRAY_BUFFER, 0, 4, GL_MAP_READ_BIT);
    check_int("no buffer bound", GL_INVALID_OPERATION, glGetError());
    glBindBuffer(GL_ARRAY_BUFFER, b[0]);

    /* A read mapping of [8, 24): its pointer holds those bytes, the queries describe it. */
    unsigned char *r = glMapBufferRange(GL_ARRAY_BUFFER, 8, 16, GL_MAP_READ_BIT);
    check_int("read map: no error", GL_NO_ERROR, glGetError());
    check(r && r[0] == 8 && r[15] == 23, "read map: bytes 8..23", "8 and 23, got %d and %d", r ? r[0] : -1, r ? r[15] : -1);
    check_int("read map: MAPPED", GL_TRUE, bufparam(GL_ARRAY_BUFFER, GL_BUFFER_MAPPED));
    check_int("read map: OFFSET", 8, bufparam(GL_ARRAY_BUFFER, GL_BUFFER_MAP_OFFSET));
    check_int("read map: LENGTH", 16, bufparam(GL_ARRAY_BUFFER, GL_BUFFER_MAP_LENGTH));
    check_int("read map: ACCESS_FLAGS", GL_MAP_READ_BIT, bufparam(GL_ARRAY_BUFFER, GL_BUFFER_ACCESS_FLAGS));
    check_int("read map: ACCESS", GL_READ_ONLY, bufparam(GL_ARRAY_BUFFER, GL_BUFFER_ACCESS));
    void *ptr = NULL;
    glGetBufferPointerv(GL_ARRAY_BUFFER, GL_BUFFER_MAP_POINTER, &ptr);
    check(ptr == r, "read map: MAP_POINTER is the mapping", "%p, got %p", (void *)r, ptr);
    glMapBufferRange(GL_ARRAY_BUFFER, 0, 4, GL_MAP_READ_BIT);
    check_int("mapping twice", GL_INVALID_OPERATION, glGetError());
    glFlushMappedBufferRange(GL_ARRAY_BUFFER, 0, 4);
    check_int("flush without FLUSH_EXPLICIT", GL_INVALID_OPERATION, glGetError());
    check_int("unmap", GL_TRUE, glUnmapBuffer(GL_ARRAY_BUFFER));
    check_int("unmapped: OFFSET 0", 0, bufparam(GL_ARRAY_BUFFER, GL_BUFFER_MAP_OFFSET));
    check_int("unmapped: LENGTH 0", 0, bufparam(GL_ARRAY_BUFFER, GL_BUFFER_MAP_LENGTH));
    check_int("unmapped: ACCESS_FLAGS 0", 0, bufparam(GL_ARRAY_BUFFER, GL_BUFFER_ACCESS_FLAGS));
    glFlushMappedBufferRange(GL_ARRAY_BUFFER, 0, 4);
    check_int("flush unmapped", GL_INVALID_OPERATION, glGetError());

    /* An explicitly flushed write mapping of [32, 48): flush errors are relative to it. */
    unsigned char *w = glMapBufferRange(GL_ARRAY_BUFFER, 32, 16, GL_MAP_WRITE_BIT | GL_MAP_FLUSH_EXPLICIT_BIT);
    check(w != NULL, "write map", "a pointer");
    check_int("write map: ACCESS", GL_WRITE_ONLY, bufparam(GL_ARRAY_BUFFER, GL_BUFFER_ACCESS));
    if (w)
        memset(w, 0xAB, 16);
    glFlushMappedBufferRange(GL_ARRAY_BUFFER, 8, 9);
    check_int("flush past the mapping", GL_INVALID_VALUE, glGetError());
    glFlushMappedBufferRange(GL_ARRAY_BUFFER, -1, 2);
    check_int("flush negative offset", GL_INVALID_VALUE, glGetError());
    glFlushMappedBufferRange(GL_ARRAY_BUFFER, 0, 16);
    check_int("flush the mapping", GL_NO_ERROR, glGetError());
    glUnmapBuffer(GL_ARRAY_BUFFER);
    unsigned char got[64];
    glGetBufferSubData(GL_ARRAY_BUFFER, 0, 64, got);
    check(got[31] == 31 && got[32] == 0xAB && got[47] == 0xAB && got[48] == 48,
          "write map: store changed in [32, 48) only", "31 AB AB 48, got %d %x %x %d", got[31], got[32], got[47], got[48]);

    /* glMapBuffer is a mapping of the whole store. */
    glMapBuffer(GL_ARRAY_BUFFER, GL_READ_WRITE);
    check_int("MapBuffer: LENGTH", 64, bufparam(GL_ARRAY_BUFFER, GL_BUFFER_MAP_LENGTH));
    check_int("MapBuffer: ACCESS_FLAGS", GL_MAP_READ_BIT | GL_MAP_WRITE_BIT, bufparam(GL_ARRAY_BUFFER, GL_BUFFER_ACCESS_FLAGS));
    glUnmapBuffer(GL_ARRAY_BUFFER);

    /* Vertices written through an invalidating, unsynchronized range mapping are drawn. */
    GLfloat quad[] = {0, 0, W, 0, W, H, 0, H};
    glBufferData(GL_ARRAY_BUFFER, sizeof quad + 16, NULL, GL_DYNAMIC_DRAW);
    unsigned char *v = glMapBufferRange(GL_ARRAY_BUFFER, 16, sizeof quad,
                                        GL_MAP_WRITE_BIT | GL_MAP_INVALIDATE_RANGE_BIT | GL_MAP_UNSYNCHRONIZED_BIT);
    if (v)
        memcpy(v, quad, sizeof quad);
    glUnmapBuffer(GL_ARRAY_BUFFER);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(0, 1, 0);
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, (void *)16);
    glDrawArrays(GL_QUADS, 0, 4);
    glFinish();
    check(buf[(5 * W + 5) * 4 + 1] == 255 && buf[(5 * W + 5) * 4] == 0, "draw from the mapped-then-unmapped range",
          "green, got %d,%d", buf[(5 * W + 5) * 4], buf[(5 * W + 5) * 4 + 1]);
    glDisableClientState(GL_VERTEX_ARRAY);

    /* ARB_copy_buffer. */
    glBindBuffer(GL_COPY_READ_BUFFER, b[0]);
    glBindBuffer(GL_COPY_WRITE_BUFFER, b[1]);
    check_int("COPY_READ_BUFFER_BINDING", (GLint)b[0], geti(GL_COPY_READ_BUFFER_BINDING));
    check_int("COPY_WRITE_BUFFER_BINDING", (GLint)b[1], geti(GL_COPY_WRITE_BUFFER_BINDING));
    glBufferData(GL_COPY_READ_BUFFER, 64, init, GL_STATIC_DRAW);
    glBufferData(GL_COPY_WRITE_BUFFER, 32, NULL, GL_STATIC_DRAW);
    glCopyBufferSubData(GL_COPY_READ_BUFFER, GL_COPY_WRITE_BUFFER, 10, 4, 8);
    check_int("copy: no error", GL_NO_ERROR, glGetError());
    glGetBufferSubData(GL_COPY_WRITE_BUFFER, 0, 32, got);
    check(got[3] == 0 && got[4] == 10 && got[11] == 17 && got[12] == 0, "copy: bytes 10..17 at 4..11",
          "0 10 17 0, got %d %d %d %d", got[3], got[4], got[11], got[12]);
    glCopyBufferSubData(GL_COPY_READ_BUFFER, GL_COPY_READ_BUFFER, 0, 40, 8);
    glGetBufferSubData(GL_COPY_READ_BUFFER, 40, 8, got);
    check(got[0] == 0 && got[7] == 7, "copy within one buffer", "0..7, got %d..%d", got[0], got[7]);
    glCopyBufferSubData(GL_COPY_READ_BUFFER, GL_COPY_READ_BUFFER, 0, 4, 8);
    check_int("copy: overlapping ranges", GL_INVALID_VALUE, glGetError());
    glCopyBufferSubData(GL_COPY_READ_BUFFER, GL_COPY_WRITE_BUFFER, 0, 28, 8);
    check_int("copy: past the destination", GL_INVALID_VALUE, glGetError());
    glCopyBufferSubData(GL_COPY_READ_BUFFER, GL_COPY_WRITE_BUFFER, -1, 0, 1);
    check_int("copy: negative offset", GL_INVALID_VALUE, glGetError());
    glCopyBufferSubData(GL_COPY_READ_BUFFER, 0x1234, 0, 0, 1);
    check_int("copy: bad target", GL_INVALID_ENUM, glGetError());
    glMapBuffer(GL_COPY_WRITE_BUFFER, GL_READ_ONLY);
    glCopyBufferSubData(GL_COPY_READ_BUFFER, GL_COPY_WRITE_BUFFER, 0, 0, 1);
    check_int("copy: destination mapped", GL_INVALID_OPERATION, glGetError());
    glUnmapBuffer(GL_COPY_WRITE_BUFFER);
    glDeleteBuffers(1, &b[1]);
    check_int("deleting unbinds COPY_WRITE", 0, geti(GL_COPY_WRITE_BUFFER_BINDING));
    glCopyBufferSubData(GL_COPY_READ_BUFFER, GL_COPY_WRITE_BUFFER, 0, 0, 1);
    check_int("copy: nothing bound", GL_INVALID_OPERATION, glGetError());

    glDeleteBuffers(1, &b[0]);
    OSMesaDestroyContext(ctx);
    return api_done();
}
