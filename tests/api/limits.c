/* Limits (issue 19): very large legal requests either work or fail the way the spec or
 * OSMesa says (GL_INVALID_VALUE past a GL_MAX_*, GL_OUT_OF_MEMORY, a FALSE return), and never
 * abort the process. Peak memory is printed beside each case.
 *   - OSMesa buffers of 16384 x 16384 (OSMESA_MAX_WIDTH/HEIGHT) and 32768 x 32768 (FALSE);
 *   - textures of 4096 x 4096 (GL_MAX_TEXTURE_SIZE) and 16384 x 16384 (INVALID_VALUE);
 *   - 50 million vertices in one glBegin/glEnd of independent triangles (streamed), a polygon of
 *     5 million vertices, and one of 50 million under a 3 GB address-space limit in a child
 *     process: GL_OUT_OF_MEMORY and nothing drawn, not an abort;
 *   - 100,000 display lists compiled, called and deleted. */
#include "check.h"
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

static long peak_mb(void) {
    struct rusage r;
    getrusage(RUSAGE_SELF, &r);
    return r.ru_maxrss / 1024;
}

/* A polygon of n vertices on a circle of radius 0.9 (covering the centre pixel). */
static void polygon(long n) {
    glBegin(GL_POLYGON);
    for (long i = 0; i < n; i++) {
        float t = (float)i / (float)n * 6.2831853f;
        glVertex2f(0.9f * cosf(t), 0.9f * sinf(t));
    }
    glEnd();
}

/* The child of polygon_50m_limited: exit 0 on GL_OUT_OF_MEMORY with nothing drawn, 2 if
 * drawn without error, 3 on another error. */
static int limited_polygon(void) {
    static unsigned char px[16 * 16 * 4];
    struct rlimit lim = {3UL << 30, 3UL << 30};
    setrlimit(RLIMIT_AS, &lim);
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, px, GL_UNSIGNED_BYTE, 16, 16))
        return 5;
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(0, 0, 1);
    polygon(50000000);
    glFinish();
    GLenum e = glGetError();
    return e == GL_OUT_OF_MEMORY && px[(8 * 16 + 8) * 4 + 2] == 0 ? 0 : e == GL_NO_ERROR ? 2 : 3;
}

int main(int argc, char **argv) {
    if (argc == 2 && strcmp(argv[1], "--limited-polygon") == 0)
        return limited_polygon();
    /* OSMesa buffers: the largest accepted size works; past it, FALSE. The caller's buffer is
     * only written where drawn (untouched pages cost nothing). */
    {
        size_t w = 16384, h = 16384;
        unsigned char *big = malloc(w * h * 4);
        OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
        GLint maxw = 0, maxh = 0;
        if (ctx && big && OSMesaMakeCurrent(ctx, big, GL_UNSIGNED_BYTE, (GLsizei)w, (GLsizei)h)) {
            OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &maxw);
            OSMesaGetIntegerv(OSMESA_MAX_HEIGHT, &maxh);
            check_int("osmesa_max_width", 16384, maxw);
            check_int("osmesa_max_height", 16384, maxh);
            glClearColor(1, 0, 0, 1);
            glClear(GL_COLOR_BUFFER_BIT);
            glFinish();
            size_t last = (w * h - 1) * 4;
            check(big[0] == 255 && big[last] == 255 && big[last + 1] == 0, "osmesa_16384_cleared",
                  "expected red at both corners, got %d and %d,%d", big[0], big[last], big[last + 1]);
            check_error("osmesa_16384_no_error", GL_NO_ERROR);
            printf("peak memory after a 16384 x 16384 clear: %ld MB\n", peak_mb());
        } else {
            check(0, "osmesa_16384_current", "OSMesaMakeCurrent of 16384 x 16384 failed");
        }
        OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
        OSMesaDestroyContext(ctx);
        free(big);

        /* 32768 x 32768: past OSMESA_MAX_WIDTH, so FALSE (the buffer is never touched). */
        size_t w2 = 32768;
        unsigned char *huge = malloc(w2 * w2 * 4);
        ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
        check(huge && ctx && !OSMesaMakeCurrent(ctx, huge, GL_UNSIGNED_BYTE, 32768, 32768), "osmesa_32768_false",
              "OSMesaMakeCurrent of 32768 x 32768 should return FALSE");
        OSMesaDestroyContext(ctx);
        free(huge);
    }

    static unsigned char buf[64 * 64 * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 8, 0, NULL);
    if (!check(ctx && OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, 64, 64), "setup", "a current context"))
        return api_done();

    /* Textures: GL_MAX_TEXTURE_SIZE works, past it is INVALID_VALUE (3.8.1), proxies say 0. */
    {
        GLint max = 0, pw = -1;
        glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max);
        check_int("max_texture_size", 4096, max);
        size_t n = (size_t)max * max * 4;
        unsigned char *img = malloc(n);
        memset(img, 0x80, n);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, max, max, 0, GL_RGBA, GL_UNSIGNED_BYTE, img);
        check_error("texture_max_ok", GL_NO_ERROR);
        free(img);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16384, 16384, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
        check_error("texture_16384_invalid_value", GL_INVALID_VALUE);
        glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 16384, 16384, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
        glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &pw);
        check_int("texture_16384_proxy_width", 0, pw);
        check_error("texture_16384_proxy_no_error", GL_NO_ERROR);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
        printf("peak memory after a 4096 x 4096 texture: %ld MB\n", peak_mb());
    }

    /* 50 million vertices of independent triangles: sent on in chunks, constant memory.
     * Half are degenerate (zero area), half a small triangle over the centre pixel. */
    {
        glClearColor(0, 0, 0, 0);
        glClear(GL_COLOR_BUFFER_BIT);
        glColor3f(0, 1, 0);
        long before = peak_mb();
        glBegin(GL_TRIANGLES);
        for (long i = 0; i < 50000000 / 3; i++) {
            float d = (i & 1) ? 0.0f : 0.1f;
            glVertex2f(-d, -d);
            glVertex2f(d, -d);
            glVertex2f(0, d);
        }
        glEnd();
        glFinish();
        check_error("triangles_50m_no_error", GL_NO_ERROR);
        check_int("triangles_50m_drawn", 255, buf[(32 * 64 + 32) * 4 + 1]);
        printf("peak memory growth over 50 million triangle vertices: %ld MB\n", peak_mb() - before);
        check(peak_mb() - before < 64, "triangles_50m_memory", "grew by %ld MB", peak_mb() - before);
    }

    /* A polygon of 5 million vertices: held until glEnd (about 130 bytes each) and drawn. */
    {
        glClear(GL_COLOR_BUFFER_BIT);
        glColor3f(0, 0, 1);
        polygon(5000000);
        glFinish();
        check_error("polygon_5m_no_error", GL_NO_ERROR);
        check_int("polygon_5m_drawn", 255, buf[(32 * 64 + 32) * 4 + 2]);
        printf("peak memory after a polygon of 5 million vertices: %ld MB\n", peak_mb());
    }

    /* A polygon of 50 million vertices under a 3 GB address-space limit (it needs about
     * 6.6 GB): in a fresh process (this program, exec'd), GL_OUT_OF_MEMORY and nothing drawn,
     * the process alive. */
    {
        fflush(stdout);
        pid_t pid = fork();
        if (pid == 0) {
            execl("/proc/self/exe", "limits", "--limited-polygon", (char *)NULL);
            _exit(4);
        }
        int st = 0;
        waitpid(pid, &st, 0);
        check(WIFEXITED(st) && WEXITSTATUS(st) == 0, "polygon_50m_limited_out_of_memory",
              "expected exit 0 (GL_OUT_OF_MEMORY, nothing drawn), got %s %d",
              WIFEXITED(st) ? "exit" : "signal", WIFEXITED(st) ? WEXITSTATUS(st) : WTERMSIG(st));
    }

    /* 100,000 display lists: compiled, called, queried and deleted. */
    {
        const GLsizei n = 100000;
        GLuint base = glGenLists(n);
        check(base != 0, "lists_100k_gen", "glGenLists(100000) returned 0");
        for (GLsizei i = 0; i < n; i++) {
            glNewList(base + i, GL_COMPILE);
            glColor3ub(i & 255, (i >> 8) & 255, 7);
            glEndList();
        }
        check_error("lists_100k_compiled", GL_NO_ERROR);
        int all = 1;
        for (GLsizei i = 0; i < n; i++)
            all &= glIsList(base + i) == GL_TRUE;
        check(all, "lists_100k_is_list", "a compiled list is not a list");
        glCallList(base + 0x1234);
        GLfloat c[4];
        glGetFloatv(GL_CURRENT_COLOR, c);
        check(fabsf(c[0] - 0x34 / 255.0f) < 1e-6f && fabsf(c[1] - 0x12 / 255.0f) < 1e-6f, "lists_100k_call",
              "expected (%g, %g), got (%g, %g)", 0x34 / 255.0, 0x12 / 255.0, c[0], c[1]);
        GLuint *names = malloc(n * sizeof *names);
        for (GLsizei i = 0; i < n; i++)
            names[i] = i;
        glListBase(base);
        glCallLists(n, GL_UNSIGNED_INT, names);
        glListBase(0);
        free(names);
        glGetFloatv(GL_CURRENT_COLOR, c);
        check(fabsf(c[0] - ((n - 1) & 255) / 255.0f) < 1e-6f, "lists_100k_call_all", "expected the last list's color");
        glDeleteLists(base, n);
        check(!glIsList(base) && !glIsList(base + n - 1), "lists_100k_deleted", "lists left after glDeleteLists");
        check_error("lists_100k_no_error", GL_NO_ERROR);
        printf("peak memory after 100,000 display lists: %ld MB\n", peak_mb());
    }

    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(ctx);
    return api_done();
}
