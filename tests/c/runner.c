/*
 * runner IMPL_SO SCENE_SO OUT_FILE [--frames N]
 *
 * Loads an OSMesa implementation (our libsoftgl.so or Mesa's libOSMesa.so.8) with
 * RTLD_NOW|RTLD_GLOBAL, then a scene shared object whose undefined gl* symbols thereby
 * bind to the implementation's. Creates an OSMESA_RGBA context with the bits the scene
 * asks for, draws frame 0 (or, with --frames N, a warm-up frame plus N timed frames) and
 * writes the final image to OUT_FILE:
 *
 *   "SGLR" + u32 width + u32 height + u32 0   (16 bytes, little endian)
 *   width*height*4 RGBA bytes, rows bottom-up (the OSMesa buffer as is)
 *
 * With --frames N it prints "frames_ms: t1 ... tN", "median_ms: M" and "peak_rss_kb: K" (the
 * process's peak resident memory after the frames: implementation, scene and buffers) on stdout.
 * Every failure exits non-zero with a message on stderr.
 */
#define _POSIX_C_SOURCE 200809L
#include <dlfcn.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <time.h>

/* The few OSMesa/GL definitions we need, spelled out so the runner does not depend on
 * which gl.h/osmesa.h is on the include path. Values are from Mesa's osmesa.h/gl.h. */
#define R_OSMESA_RGBA 0x1908         /* = GL_RGBA */
#define R_GL_UNSIGNED_BYTE 0x1401

typedef void *OSMContext;
typedef OSMContext (*CreateContextExtFn)(unsigned format, int depthBits, int stencilBits,
                                         int accumBits, OSMContext sharelist);
typedef unsigned char (*MakeCurrentFn)(OSMContext ctx, void *buffer, unsigned type,
                                       int width, int height);
typedef void (*DestroyContextFn)(OSMContext ctx);
typedef void (*GlFinishFn)(void);
typedef void (*SceneConfigFn)(int *width, int *height, int *depth_bits, int *stencil_bits,
                              int *accum_bits);
typedef void (*SceneDrawFn)(int frame);

static void die(const char *what, const char *detail)
{
    fprintf(stderr, "runner: %s%s%s\n", what, detail ? ": " : "", detail ? detail : "");
    exit(1);
}

static void *sym(void *lib, const char *libname, const char *name)
{
    dlerror();
    void *p = dlsym(lib, name);
    const char *err = dlerror();
    if (err)
        die("dlsym failed", err); /* the message names the library and the symbol */
    if (!p) {
        char msg[512];
        snprintf(msg, sizeof msg, "symbol %s is NULL in %s", name, libname);
        die(msg, NULL);
    }
    return p;
}

static double now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec * 1e3 + (double)ts.tv_nsec / 1e6;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static void put_u32(unsigned char *p, uint32_t v)
{
    p[0] = (unsigned char)(v & 0xff);
    p[1] = (unsigned char)((v >> 8) & 0xff);
    p[2] = (unsigned char)((v >> 16) & 0xff);
    p[3] = (unsigned char)((v >> 24) & 0xff);
}

static void usage(void)
{
    fprintf(stderr, "usage: runner IMPL_SO SCENE_SO OUT_FILE [--frames N]\n");
    exit(2);
}

int main(int argc, char **argv)
{
    if (argc != 4 && argc != 6)
        usage();
    const char *impl_path = argv[1], *scene_path = argv[2], *out_path = argv[3];
    int frames = 0;
    if (argc == 6) {
        if (strcmp(argv[4], "--frames") != 0)
            usage();
        char *end;
        long n = strtol(argv[5], &end, 10);
        if (*end != '\0' || n < 1 || n > 100000)
            die("--frames needs a positive integer", argv[5]);
        frames = (int)n;
    }

    void *impl = dlopen(impl_path, RTLD_NOW | RTLD_GLOBAL);
    if (!impl)
        die("cannot load implementation", dlerror());
    CreateContextExtFn create =
        (CreateContextExtFn)sym(impl, impl_path, "OSMesaCreateContextExt");
    MakeCurrentFn make_current = (MakeCurrentFn)sym(impl, impl_path, "OSMesaMakeCurrent");
    DestroyContextFn destroy = (DestroyContextFn)sym(impl, impl_path, "OSMesaDestroyContext");
    GlFinishFn gl_finish = (GlFinishFn)sym(impl, impl_path, "glFinish");

    void *scene = dlopen(scene_path, RTLD_NOW);
    if (!scene)
        die("cannot load scene", dlerror());
    SceneConfigFn config = (SceneConfigFn)sym(scene, scene_path, "scene_config");
    SceneDrawFn draw = (SceneDrawFn)sym(scene, scene_path, "scene_draw");

    int w = 0, h = 0, depth = 0, stencil = 0, accum = 0;
    config(&w, &h, &depth, &stencil, &accum);
    if (w <= 0 || h <= 0 || w > 16384 || h > 16384)
        die("scene_config returned a bad size", NULL);

    OSMContext ctx = create(R_OSMESA_RGBA, depth, stencil, accum, NULL);
    if (!ctx) {
        char msg[160];
        snprintf(msg, sizeof msg, "depth=%d stencil=%d accum=%d", depth, stencil, accum);
        die("OSMesaCreateContextExt(OSMESA_RGBA) failed", msg);
    }
    size_t bytes = (size_t)w * (size_t)h * 4;
    unsigned char *buf = malloc(bytes);
    if (!buf)
        die("out of memory", NULL);
    /* A recognisable fill, so pixels the implementation never writes stand out. */
    memset(buf, 0xCD, bytes);
    if (!make_current(ctx, buf, R_GL_UNSIGNED_BYTE, w, h))
        die("OSMesaMakeCurrent failed", NULL);

    if (frames == 0) {
        draw(0);
        gl_finish();
    } else {
        double *t = malloc(sizeof(double) * (size_t)frames);
        double *sorted = malloc(sizeof(double) * (size_t)frames);
        if (!t || !sorted)
            die("out of memory", NULL);
        draw(0); /* warm-up */
        gl_finish();
        for (int i = 0; i < frames; i++) {
            double t0 = now_ms();
            draw(i + 1);
            gl_finish();
            t[i] = now_ms() - t0;
        }
        memcpy(sorted, t, sizeof(double) * (size_t)frames);
        qsort(sorted, (size_t)frames, sizeof(double), cmp_double);
        double median = (frames % 2) ? sorted[frames / 2]
                                     : 0.5 * (sorted[frames / 2 - 1] + sorted[frames / 2]);
        printf("frames_ms:");
        for (int i = 0; i < frames; i++)
            printf(" %.3f", t[i]);
        printf("\nmedian_ms: %.3f\n", median);
        struct rusage ru;
        getrusage(RUSAGE_SELF, &ru);
        printf("peak_rss_kb: %ld\n", ru.ru_maxrss);
        fflush(stdout);
        free(t);
        free(sorted);
    }

    FILE *f = fopen(out_path, "wb");
    if (!f)
        die("cannot open output file", out_path);
    unsigned char hdr[16];
    memcpy(hdr, "SGLR", 4);
    put_u32(hdr + 4, (uint32_t)w);
    put_u32(hdr + 8, (uint32_t)h);
    put_u32(hdr + 12, 0);
    if (fwrite(hdr, 1, sizeof hdr, f) != sizeof hdr || fwrite(buf, 1, bytes, f) != bytes ||
        fclose(f) != 0)
        die("cannot write output file", out_path);

    destroy(ctx);
    free(buf);
    /* The libraries are deliberately not dlclose()d: some implementations keep
     * thread-local state or atexit handlers that must outlive main. */
    return 0;
}
