/* EXT_compiled_vertex_array: glLockArraysEXT/glUnlockArraysEXT errors (Mesa's: INVALID_VALUE
 * for first < 0 or count <= 0, INVALID_OPERATION when locking twice or unlocking unlocked,
 * and between glBegin/glEnd), the GL_ARRAY_ELEMENT_LOCK_FIRST/COUNT_EXT queries, the lock as
 * client vertex-array state (glPushClientAttrib), not compiled into display lists, and draws
 * under a lock drawing what they draw unlocked. */
#define GL_GLEXT_PROTOTYPES
#include "check.h"
#include <GL/glext.h>

#define W 32
#define H 32
static unsigned char buf[W * H * 4];

static GLint geti(GLenum e) {
    GLint v = -1;
    glGetIntegerv(e, &v);
    return v;
}

static GLfloat verts[] = {2, 2, 30, 2, 16, 30, 2, 30, 30, 30, 16, 2};
static GLubyte colors[] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255,
                           255, 255, 0, 255, 0, 255, 255, 255, 255, 0, 255, 255};

static void draw(int locked, unsigned char *out) {
    glClear(GL_COLOR_BUFFER_BIT);
    if (locked)
        glLockArraysEXT(0, 6);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    static const GLushort idx[] = {3, 4, 5};
    glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_SHORT, idx);
    if (locked)
        glUnlockArraysEXT();
    glFinish();
    memcpy(out, buf, sizeof buf);
}

int main(void) {
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    if (!check(ctx && OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H), "setup", "a current context"))
        return api_done();
    const char *ext = (const char *)glGetString(GL_EXTENSIONS);
    check(ext && strstr(ext, "GL_EXT_compiled_vertex_array "), "listed", "GL_EXT_compiled_vertex_array not in GL_EXTENSIONS");
    check(OSMesaGetProcAddress("glLockArraysEXT") == (OSMESAproc)glLockArraysEXT &&
              OSMesaGetProcAddress("glUnlockArraysEXT") == (OSMESAproc)glUnlockArraysEXT,
          "proc_address", "OSMesaGetProcAddress does not resolve the lock functions");

    check_int("initial_first", 0, geti(GL_ARRAY_ELEMENT_LOCK_FIRST_EXT));
    check_int("initial_count", 0, geti(GL_ARRAY_ELEMENT_LOCK_COUNT_EXT));
    check_error("initial_no_error", GL_NO_ERROR);

    glUnlockArraysEXT();
    check_error("unlock_unlocked", GL_INVALID_OPERATION);
    glLockArraysEXT(-1, 4);
    check_error("lock_negative_first", GL_INVALID_VALUE);
    glLockArraysEXT(0, 0);
    check_error("lock_zero_count", GL_INVALID_VALUE);
    glLockArraysEXT(0, -3);
    check_error("lock_negative_count", GL_INVALID_VALUE);
    check_int("failed_lock_count", 0, geti(GL_ARRAY_ELEMENT_LOCK_COUNT_EXT));

    glLockArraysEXT(2, 5);
    check_error("lock", GL_NO_ERROR);
    check_int("locked_first", 2, geti(GL_ARRAY_ELEMENT_LOCK_FIRST_EXT));
    check_int("locked_count", 5, geti(GL_ARRAY_ELEMENT_LOCK_COUNT_EXT));
    glLockArraysEXT(0, 1);
    check_error("lock_twice", GL_INVALID_OPERATION);
    check_int("lock_twice_keeps_first", 2, geti(GL_ARRAY_ELEMENT_LOCK_FIRST_EXT));

    /* Client vertex-array state: restored by glPopClientAttrib. */
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    glUnlockArraysEXT();
    check_int("unlocked_in_push", 0, geti(GL_ARRAY_ELEMENT_LOCK_COUNT_EXT));
    glPopClientAttrib();
    check_int("pop_restores_count", 5, geti(GL_ARRAY_ELEMENT_LOCK_COUNT_EXT));
    check_int("pop_restores_first", 2, geti(GL_ARRAY_ELEMENT_LOCK_FIRST_EXT));
    check_error("push_pop_no_error", GL_NO_ERROR);

    /* Between glBegin and glEnd: INVALID_OPERATION, nothing changed. */
    glBegin(GL_POINTS);
    glUnlockArraysEXT();
    glEnd();
    check_error("unlock_in_begin_end", GL_INVALID_OPERATION);
    check_int("in_begin_end_kept", 5, geti(GL_ARRAY_ELEMENT_LOCK_COUNT_EXT));

    /* Not compiled: executed at once, the list holds nothing. */
    GLuint list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glUnlockArraysEXT();
    glEndList();
    check_int("not_compiled_unlocked_now", 0, geti(GL_ARRAY_ELEMENT_LOCK_COUNT_EXT));
    glLockArraysEXT(1, 2);
    glCallList(list);
    check_int("list_holds_no_unlock", 2, geti(GL_ARRAY_ELEMENT_LOCK_COUNT_EXT));
    glUnlockArraysEXT();
    check_error("list_no_error", GL_NO_ERROR);

    /* Draws under a lock draw what they draw without one. */
    glMatrixMode(GL_PROJECTION);
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, verts);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, colors);
    static unsigned char plain[sizeof buf], locked[sizeof buf];
    draw(0, plain);
    draw(1, locked);
    int nonblack = 0;
    for (size_t i = 0; i < sizeof buf; i += 4)
        nonblack += plain[i] || plain[i + 1] || plain[i + 2];
    check(nonblack > 200, "drawn", "only %d pixels drawn", nonblack);
    check(memcmp(plain, locked, sizeof buf) == 0, "locked_draw_equal", "the locked draw differs");
    check_error("draw_no_error", GL_NO_ERROR);

    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(ctx);
    return api_done();
}
