/* The caller's buffer over its lifecycle (issue 19 findings 1 and 6; softgl-fuzz seeds 262,
 * 771, 837, 911, 1947): softgl writes into the buffer bound now, at glFinish/glFlush (and at
 * a release), and only what was drawn since the last copy, as Mesa's OSMesa does (each case
 * below was measured on Mesa 22.3, which passes them). A buffer the program has rebound away
 * from, shrunk, freed or refilled after glFinish is never written again. Buffers sit between
 * guard bytes, and the freed one is made PROT_NONE so a write into it faults. */
#include "check.h"
#include <signal.h>
#include <sys/mman.h>
#include <unistd.h>

#define GUARD 64
#define PAT 0xA5

static void on_segv(int sig) {
    (void)sig;
    static const char msg[] = "FAIL write into a freed buffer: SIGSEGV\n";
    if (write(1, msg, sizeof msg - 1) < 0)
        _exit(2);
    _exit(1);
}

/* A buffer of n bytes with GUARD pattern bytes on both sides. */
static unsigned char *guarded(size_t n) {
    unsigned char *p = malloc(n + 2 * GUARD);
    memset(p, PAT, n + 2 * GUARD);
    return p + GUARD;
}

static int guards_intact(const unsigned char *p, size_t n) {
    for (size_t i = 0; i < GUARD; i++)
        if (p[-1 - (long)i] != PAT || p[n + i] != PAT)
            return 0;
    return 1;
}

static int count_not(const unsigned char *p, size_t n, unsigned char v) {
    int k = 0;
    for (size_t i = 0; i < n; i++)
        k += p[i] != v;
    return k;
}

int main(void) {
    signal(SIGSEGV, on_segv);
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    check_true("create", ctx != NULL, "a context");

    /* Finding 1: row lengths set for one binding must not send a later copy past another
     * buffer's end. */
    {
        size_t na = 64 * 64 * 4, nb = 100 * 64 * 4;
        unsigned char *a = guarded(na), *b = guarded(nb);
        check_true("f1 bind a 64x64", OSMesaMakeCurrent(ctx, a, GL_UNSIGNED_BYTE, 64, 64), "GL_TRUE");
        OSMesaPixelStore(OSMESA_ROW_LENGTH, 100);
        check_true("f1 bind b 64x64 in rows of 100", OSMesaMakeCurrent(ctx, b, GL_UNSIGNED_BYTE, 64, 64), "GL_TRUE");
        glClearColor(1, 0, 0, 1);
        glClear(GL_COLOR_BUFFER_BIT);
        glFinish();
        check_hex("f1 b's last row, last pixel red", 0xff0000ffu, ((unsigned *)b)[63 * 100 + 63]);
        OSMesaPixelStore(OSMESA_ROW_LENGTH, 0);
        check_true("f1 bind a again", OSMesaMakeCurrent(ctx, a, GL_UNSIGNED_BYTE, 64, 64), "GL_TRUE");
        glClearColor(0, 1, 0, 1);
        glClear(GL_COLOR_BUFFER_BIT);
        glFinish();
        check_hex("f1 a's first pixel green", 0xff00ff00u, ((unsigned *)a)[0]);
        check_true("f1 no byte outside a", guards_intact(a, na), "guards intact");
        check_true("f1 no byte outside b", guards_intact(b, nb), "guards intact");
        OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    }

    /* Finding 6: after glFinish, rebinding elsewhere writes nothing into the old buffer. */
    {
        size_t n = 32 * 24 * 4;
        unsigned char *a = guarded(n), *b = guarded(n);
        OSMesaMakeCurrent(ctx, a, GL_UNSIGNED_BYTE, 32, 24);
        glClearColor(0, 0, 1, 1);
        glClear(GL_COLOR_BUFFER_BIT);
        glFinish();
        check_hex("f6 a blue after glFinish", 0xffff0000u, ((unsigned *)a)[0]);
        memset(a, 0x11, n); /* the program reuses a */
        OSMesaMakeCurrent(ctx, b, GL_UNSIGNED_BYTE, 32, 24);
        check_int("f6 rebinding to b leaves a alone", 0, count_not(a, n, 0x11));
        glFinish();
        check_int("f6 glFinish with nothing drawn leaves b alone", 0, count_not(b, n, PAT));
        OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
        check_int("f6 release leaves b alone", 0, count_not(b, n, PAT));
        check_int("f6 release leaves a alone", 0, count_not(a, n, 0x11));
        /* Drawing not yet finished goes to the buffer bound at the next glFinish. */
        OSMesaMakeCurrent(ctx, a, GL_UNSIGNED_BYTE, 32, 24);
        glClearColor(1, 1, 1, 1);
        glClear(GL_COLOR_BUFFER_BIT);
        OSMesaMakeCurrent(ctx, b, GL_UNSIGNED_BYTE, 32, 24);
        check_int("f6 unfinished drawing not written into a at the rebind", 0, count_not(a, n, 0x11));
        glFinish();
        check_int("f6 ... but into b at glFinish", 0, count_not(b, n, 0xff));
        memset(b, 0x33, n);
        glFlush();
        check_int("f6 a second glFlush with nothing drawn leaves b alone", 0, count_not(b, n, 0x33));
        check_true("f6 guards of a", guards_intact(a, n), "intact");
        check_true("f6 guards of b", guards_intact(b, n), "intact");
        OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    }

    /* Seeds 262/837/911: the same buffer rebound smaller gets only the new image. */
    {
        size_t n = 6 * 40 * 4;
        unsigned char *a = guarded(n);
        OSMesaMakeCurrent(ctx, a, GL_UNSIGNED_BYTE, 6, 40);
        glClearColor(1, 0, 0, 1);
        glClear(GL_COLOR_BUFFER_BIT);
        glFinish();
        OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
        memset(a, PAT, n); /* the program keeps only the first 2x2 pixels as its buffer */
        OSMesaMakeCurrent(ctx, a, GL_UNSIGNED_BYTE, 2, 2);
        glClearColor(0, 0, 1, 1);
        glClear(GL_COLOR_BUFFER_BIT);
        glFinish();
        check_int("shrink: nothing past the 2x2 image", 0, count_not(a + 16, n - 16, PAT));
        check_hex("shrink: pixel (0,0) blue", 0xffff0000u, ((unsigned *)a)[0]);
        OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    }

    /* Seeds 771/1947: a buffer freed (here PROT_NONE) once another context or buffer took
     * over is never touched. */
    {
        size_t n = 64 * 48 * 4;
        unsigned char *a = mmap(NULL, n, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
        unsigned char *b = guarded(n), *c = guarded(32 * 32 * 4);
        OSMesaContext ctx1 = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
        OSMesaMakeCurrent(ctx, a, GL_UNSIGNED_BYTE, 64, 48);
        glClearColor(0, 1, 0, 1);
        glClear(GL_COLOR_BUFFER_BIT);
        glFinish();
        check_hex("freed: a holds the clear color", 0xff00ff00u, ((unsigned *)a)[0]);
        OSMesaMakeCurrent(ctx1, b, GL_UNSIGNED_BYTE, 64, 48);
        mprotect(a, n, PROT_NONE);
        OSMesaMakeCurrent(ctx, c, GL_UNSIGNED_BYTE, 32, 32);
        glFinish();
        OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
        OSMesaDestroyContext(ctx1);
        check_true("freed: no write into a", 1, "no fault");
    }
    OSMesaDestroyContext(ctx);
    return api_done();
}
