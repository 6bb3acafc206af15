/*
 * threads: many OSMesa contexts rendering at once on application threads, against images of
 * the same scenes rendered by one thread (tests/threads.rs runs it).
 *
 *   threads --write-refs REFDIR TMPDIR SCENE.so...
 *       one thread, one context per scene: frames 0..FRAMES-1, each followed by glFinish;
 *       the image after each frame (and the GL errors it raised) goes to
 *       REFDIR/<scene>.<frame>.raw.
 *   threads --check REFDIR TMPDIR MS MOVER SCENE.so...
 *       for 2, 4 and 8 threads in turn, for about MS milliseconds each (and at least
 *       MIN_CYCLES context lifetimes per thread): every thread creates a context for a scene,
 *       renders FRAMES frames and compares each image with the reference byte for byte, then
 *       destroys the context (released first, destroyed while current, or destroyed while
 *       current with a frame still being rendered) and moves on to another scene, so contexts
 *       are created and destroyed while the others render. Meanwhile two more threads pass
 *       one context of the scene MOVER back and forth: made current in one thread, HANDOVER
 *       frames drawn, released (every other time with the last frame not yet finished, so
 *       the other thread's glFinish completes it), made current in the other thread, which
 *       continues the same scene (its texture objects, made in the first thread, included).
 *
 * Each scene shared object is loaded from a private copy per context (TMPDIR/inst-N.so), so
 * that its static state (texture names it made, "built once" flags) belongs to that context.
 * Every buffer handed to OSMesa has guard bytes after the image, checked after each frame,
 * and after its context is destroyed it is filled with a pattern that is checked again one
 * context lifetime later: nothing may write into a buffer once its context is gone.
 * Exit status 0 when every image matched and no guard or pattern changed.
 */
#define _GNU_SOURCE
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <dlfcn.h>
#include <pthread.h>
#include <stdarg.h>
#include <stdatomic.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define FRAMES 4
#define MIN_CYCLES 2
#define HANDOVER 3
#define GUARD 256
#define MAX_SCENES 32

typedef void (*ConfigFn)(int *, int *, int *, int *, int *);
typedef void (*DrawFn)(int);

struct scene {
    char name[128];
    const char *path;
    int w, h, depth, stencil, accum;
    unsigned char *ref[FRAMES];
    unsigned errs[FRAMES];
};

static struct scene scenes[MAX_SCENES];
static int nscenes;
static const char *tmpdir;
static atomic_uint instance_id;
static atomic_ulong frames_checked, lifecycles, handovers, failures;
static atomic_uint messages;

static void die(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    fprintf(stderr, "threads: ");
    vfprintf(stderr, fmt, ap);
    fprintf(stderr, "\n");
    va_end(ap);
    exit(1);
}

/* A failure: counted, and the first 20 printed. */
static void fail(const char *fmt, ...)
{
    atomic_fetch_add(&failures, 1);
    if (atomic_fetch_add(&messages, 1) >= 20)
        return;
    va_list ap;
    va_start(ap, fmt);
    fprintf(stderr, "FAIL ");
    vfprintf(stderr, fmt, ap);
    fprintf(stderr, "\n");
    va_end(ap);
}

static double now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec * 1e3 + (double)ts.tv_nsec / 1e6;
}

/* ---- scene instances: a private copy of the shared object per context ---- */

struct instance {
    void *dl;
    char path[512];
    ConfigFn config;
    DrawFn draw;
};

static void copy_file(const char *from, const char *to)
{
    FILE *in = fopen(from, "rb"), *out = fopen(to, "wb");
    if (!in || !out)
        die("cannot copy %s to %s", from, to);
    char buf[65536];
    size_t n;
    while ((n = fread(buf, 1, sizeof buf, in)) > 0)
        if (fwrite(buf, 1, n, out) != n)
            die("writing %s", to);
    fclose(in);
    if (fclose(out) != 0)
        die("writing %s", to);
}

static void load(struct instance *in, const struct scene *s)
{
    snprintf(in->path, sizeof in->path, "%s/inst-%u.so", tmpdir, atomic_fetch_add(&instance_id, 1));
    copy_file(s->path, in->path);
    in->dl = dlopen(in->path, RTLD_NOW | RTLD_LOCAL);
    if (!in->dl)
        die("dlopen %s: %s", in->path, dlerror());
    in->config = (ConfigFn)dlsym(in->dl, "scene_config");
    in->draw = (DrawFn)dlsym(in->dl, "scene_draw");
    if (!in->config || !in->draw)
        die("%s lacks scene_config/scene_draw", s->path);
}

static void unload(struct instance *in)
{
    dlclose(in->dl);
    remove(in->path);
}

/* ---- buffers, images ---- */

static size_t image_bytes(const struct scene *s)
{
    return (size_t)s->w * (size_t)s->h * 4;
}

static unsigned char *new_buffer(const struct scene *s)
{
    size_t n = image_bytes(s);
    unsigned char *b = malloc(n + GUARD);
    if (!b)
        die("out of memory");
    memset(b, 0xCD, n);
    memset(b + n, 0xA5, GUARD);
    return b;
}

static int all_bytes(const unsigned char *p, size_t n, unsigned char v)
{
    for (size_t i = 0; i < n; i++)
        if (p[i] != v)
            return 0;
    return 1;
}

/* Every GL error flag raised since the last call, one bit per error code. */
static unsigned gl_errors(void)
{
    unsigned m = 0;
    for (int i = 0; i < 16; i++) {
        GLenum e = glGetError();
        if (e == GL_NO_ERROR)
            break;
        m |= 1u << ((e - GL_INVALID_ENUM) & 31);
    }
    return m;
}

static void check_frame(const char *who, const struct scene *s, int frame, int ref, const unsigned char *buf)
{
    size_t n = image_bytes(s);
    unsigned errs = gl_errors();
    if (errs != s->errs[ref])
        fail("%s: %s frame %d: GL errors %#x, single-threaded %#x", who, s->name, frame, errs, s->errs[ref]);
    if (!all_bytes(buf + n, GUARD, 0xA5))
        fail("%s: %s frame %d: bytes after the image were written", who, s->name, frame);
    if (memcmp(buf, s->ref[ref], n) != 0) {
        size_t diff = 0, first = 0;
        for (size_t i = 0; i < n; i += 4)
            if (memcmp(buf + i, s->ref[ref] + i, 4) != 0) {
                if (diff++ == 0)
                    first = i / 4;
            }
        fail("%s: %s frame %d: %zu of %zu pixels differ from the single-threaded image, first at (%zu, %zu)", who,
             s->name, frame, diff, n / 4, first % (size_t)s->w, first / (size_t)s->w);
    }
    atomic_fetch_add(&frames_checked, 1);
}

static void ref_path(char *out, size_t cap, const char *dir, const struct scene *s, int frame)
{
    snprintf(out, cap, "%.2000s/%.120s.%d.raw", dir, s->name, frame);
}

static void put_u32(FILE *f, uint32_t v)
{
    unsigned char b[4] = {v & 0xff, (v >> 8) & 0xff, (v >> 16) & 0xff, v >> 24};
    fwrite(b, 1, 4, f);
}

static uint32_t get_u32(const unsigned char *b)
{
    return (uint32_t)b[0] | (uint32_t)b[1] << 8 | (uint32_t)b[2] << 16 | (uint32_t)b[3] << 24;
}

/* Distinct RGBA values in an image (up to `cap`): a reference that is one flat color would
 * make the comparison weak. */
static int distinct_colors(const unsigned char *p, size_t n, int cap)
{
    uint32_t seen[64];
    int k = 0;
    for (size_t i = 0; i < n && k < cap && k < 64; i += 4) {
        uint32_t v = get_u32(p + i);
        int j = 0;
        while (j < k && seen[j] != v)
            j++;
        if (j == k)
            seen[k++] = v;
    }
    return k;
}

/* ---- single-threaded references ---- */

static void write_refs(const char *dir)
{
    for (int i = 0; i < nscenes; i++) {
        struct scene *s = &scenes[i];
        struct instance in;
        load(&in, s);
        OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, s->depth, s->stencil, s->accum, NULL);
        if (!ctx)
            die("%s: OSMesaCreateContextExt failed", s->name);
        unsigned char *buf = new_buffer(s);
        if (!OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, s->w, s->h))
            die("%s: OSMesaMakeCurrent failed", s->name);
        for (int f = 0; f < FRAMES; f++) {
            in.draw(f);
            glFinish();
            unsigned errs = gl_errors();
            int colors = distinct_colors(buf, image_bytes(s), 16);
            if (colors < 16)
                die("%s frame %d: only %d distinct colors; pick a scene that draws more", s->name, f, colors);
            char path[4096];
            ref_path(path, sizeof path, dir, s, f);
            FILE *out = fopen(path, "wb");
            if (!out)
                die("cannot write %s", path);
            fwrite("STHR", 1, 4, out);
            put_u32(out, (uint32_t)s->w);
            put_u32(out, (uint32_t)s->h);
            put_u32(out, errs);
            fwrite(buf, 1, image_bytes(s), out);
            if (fclose(out) != 0)
                die("writing %s", path);
            printf("reference %s frame %d: %dx%d, GL errors %#x\n", s->name, f, s->w, s->h, errs);
        }
        OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
        OSMesaDestroyContext(ctx);
        free(buf);
        unload(&in);
    }
}

static void read_refs(const char *dir)
{
    for (int i = 0; i < nscenes; i++) {
        struct scene *s = &scenes[i];
        for (int f = 0; f < FRAMES; f++) {
            char path[4096];
            ref_path(path, sizeof path, dir, s, f);
            FILE *in = fopen(path, "rb");
            if (!in)
                die("cannot read %s (run --write-refs first)", path);
            unsigned char head[16];
            size_t n = image_bytes(s);
            s->ref[f] = malloc(n);
            if (!s->ref[f])
                die("out of memory");
            if (fread(head, 1, 16, in) != 16 || memcmp(head, "STHR", 4) != 0 || get_u32(head + 4) != (uint32_t)s->w ||
                get_u32(head + 8) != (uint32_t)s->h || fread(s->ref[f], 1, n, in) != n)
                die("%s: not a %dx%d reference", path, s->w, s->h);
            s->errs[f] = get_u32(head + 12);
            fclose(in);
        }
    }
}

/* ---- threads with contexts of their own ---- */

struct worker {
    pthread_t thread;
    int index, nthreads;
    double deadline;
    /* The buffer of the previous context, filled with 0x5A after its destruction. */
    unsigned char *old;
    size_t old_bytes;
    const char *old_scene;
};

static void check_old_buffer(struct worker *wk)
{
    if (!wk->old)
        return;
    if (!all_bytes(wk->old, wk->old_bytes, 0x5A))
        fail("thread %d: the buffer of a destroyed %s context was written after OSMesaDestroyContext", wk->index,
             wk->old_scene);
    free(wk->old);
    wk->old = NULL;
}

/* One context's life: create, FRAMES frames compared, destroy in one of three ways. */
static void lifecycle(struct worker *wk, int scene_index, int variant)
{
    struct scene *s = &scenes[scene_index];
    char who[32];
    snprintf(who, sizeof who, "thread %d", wk->index);
    struct instance in;
    load(&in, s);
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, s->depth, s->stencil, s->accum, NULL);
    if (!ctx) {
        fail("%s: %s: OSMesaCreateContextExt failed", who, s->name);
        unload(&in);
        return;
    }
    unsigned char *buf = new_buffer(s);
    if (!OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, s->w, s->h)) {
        fail("%s: %s: OSMesaMakeCurrent failed", who, s->name);
    } else {
        for (int f = 0; f < FRAMES; f++) {
            in.draw(f);
            glFinish();
            check_frame(who, s, f, f, buf);
        }
        switch (variant) {
        case 0: /* released, then destroyed */
            OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
            OSMesaDestroyContext(ctx);
            break;
        case 1: /* destroyed while current */
            OSMesaDestroyContext(ctx);
            break;
        default: /* destroyed while current, a frame just issued and not finished */
            in.draw(FRAMES);
            OSMesaDestroyContext(ctx);
            break;
        }
        if (OSMesaGetCurrentContext() != NULL)
            fail("%s: %s: a context is still current after OSMesaDestroyContext", who, s->name);
    }
    memset(buf, 0x5A, image_bytes(s) + GUARD);
    check_old_buffer(wk);
    wk->old = buf;
    wk->old_bytes = image_bytes(s) + GUARD;
    wk->old_scene = s->name;
    unload(&in);
    atomic_fetch_add(&lifecycles, 1);
}

static void *worker_main(void *arg)
{
    struct worker *wk = arg;
    for (int k = 0; k < MIN_CYCLES || now_ms() < wk->deadline; k++)
        lifecycle(wk, (wk->index + k * wk->nthreads) % nscenes, (wk->index + k) % 3);
    check_old_buffer(wk);
    return NULL;
}

/* ---- one context passed between two threads ---- */

struct mover {
    pthread_mutex_t lock;
    pthread_cond_t turn_changed;
    int turn;     /* which side may take the context */
    int done;
    int frame;    /* the next frame of the scene */
    int unfinished; /* the last frame was released without glFinish */
    int passes;
    double deadline;
    OSMesaContext ctx;
    unsigned char *buf;
    struct scene *s;
    struct instance in;
};

struct side {
    pthread_t thread;
    struct mover *m;
    int me;
};

/* The image after frame f of a scene whose images stop changing after the first frames (the
 * mover's must). */
static int stable_ref(int f)
{
    return f < FRAMES ? f : FRAMES - 1;
}

static void *side_main(void *arg)
{
    struct side *sd = arg;
    struct mover *m = sd->m;
    char who[32];
    snprintf(who, sizeof who, "mover side %d", sd->me);
    for (;;) {
        pthread_mutex_lock(&m->lock);
        while (m->turn != sd->me && !m->done)
            pthread_cond_wait(&m->turn_changed, &m->lock);
        if (m->done) {
            pthread_mutex_unlock(&m->lock);
            return NULL;
        }
        pthread_mutex_unlock(&m->lock);

        /* The context is ours until we hand it over. */
        if (!OSMesaMakeCurrent(m->ctx, m->buf, GL_UNSIGNED_BYTE, m->s->w, m->s->h))
            fail("%s: OSMesaMakeCurrent of the moved context failed", who);
        if (m->unfinished) {
            /* The other thread released the context right after issuing this frame. */
            glFinish();
            check_frame(who, m->s, m->frame - 1, stable_ref(m->frame - 1), m->buf);
        }
        int unfinished = m->passes % 2 == 1;
        for (int i = 0; i < HANDOVER; i++) {
            m->in.draw(m->frame);
            m->frame++;
            if (unfinished && i == HANDOVER - 1)
                break;
            glFinish();
            check_frame(who, m->s, m->frame - 1, stable_ref(m->frame - 1), m->buf);
        }
        OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);

        pthread_mutex_lock(&m->lock);
        m->unfinished = unfinished;
        m->passes++;
        atomic_fetch_add(&handovers, 1);
        if (m->passes >= 2 * MIN_CYCLES && now_ms() >= m->deadline)
            m->done = 1;
        m->turn = 1 - sd->me;
        pthread_cond_broadcast(&m->turn_changed);
        pthread_mutex_unlock(&m->lock);
    }
}

static int find_scene(const char *name)
{
    for (int i = 0; i < nscenes; i++)
        if (strcmp(scenes[i].name, name) == 0)
            return i;
    die("no scene named %s", name);
    return -1;
}

static void phase(int nthreads, double ms, int mover_scene)
{
    unsigned long f0 = frames_checked, l0 = lifecycles, h0 = handovers, e0 = failures;
    double start = now_ms();
    struct mover m = {.lock = PTHREAD_MUTEX_INITIALIZER, .turn_changed = PTHREAD_COND_INITIALIZER};
    m.deadline = start + ms;
    m.s = &scenes[mover_scene];
    load(&m.in, m.s);
    m.ctx = OSMesaCreateContextExt(OSMESA_RGBA, m.s->depth, m.s->stencil, m.s->accum, NULL);
    if (!m.ctx)
        die("OSMesaCreateContextExt for the moved context failed");
    m.buf = new_buffer(m.s);
    struct side sides[2];
    for (int i = 0; i < 2; i++) {
        sides[i] = (struct side){.m = &m, .me = i};
        if (pthread_create(&sides[i].thread, NULL, side_main, &sides[i]) != 0)
            die("pthread_create failed");
    }
    struct worker wk[8];
    for (int i = 0; i < nthreads; i++) {
        wk[i] = (struct worker){.index = i, .nthreads = nthreads, .deadline = start + ms};
        if (pthread_create(&wk[i].thread, NULL, worker_main, &wk[i]) != 0)
            die("pthread_create failed");
    }
    for (int i = 0; i < nthreads; i++)
        pthread_join(wk[i].thread, NULL);
    for (int i = 0; i < 2; i++)
        pthread_join(sides[i].thread, NULL);
    /* Released by the last side: check what it left unfinished, then destroy. */
    if (!OSMesaMakeCurrent(m.ctx, m.buf, GL_UNSIGNED_BYTE, m.s->w, m.s->h))
        fail("main: OSMesaMakeCurrent of the moved context failed");
    if (m.unfinished) {
        glFinish();
        check_frame("main", m.s, m.frame - 1, stable_ref(m.frame - 1), m.buf);
    }
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(m.ctx);
    free(m.buf);
    unload(&m.in);
    printf("%d threads + 2 passing one %s context: %lu contexts created and destroyed, %lu frames compared, "
           "%lu hand-overs, %lu failures, %.0f ms\n",
           nthreads, m.s->name, lifecycles - l0, frames_checked - f0, handovers - h0, failures - e0,
           now_ms() - start);
}

static void add_scenes(int argc, char **argv)
{
    for (int i = 0; i < argc; i++) {
        if (nscenes == MAX_SCENES)
            die("too many scenes");
        struct scene *s = &scenes[nscenes++];
        s->path = argv[i];
        const char *base = strrchr(argv[i], '/');
        base = base ? base + 1 : argv[i];
        snprintf(s->name, sizeof s->name, "%s", base);
        char *dot = strrchr(s->name, '.');
        if (dot)
            *dot = '\0';
        struct instance in;
        load(&in, s);
        in.config(&s->w, &s->h, &s->depth, &s->stencil, &s->accum);
        unload(&in);
        if (s->w <= 0 || s->h <= 0 || s->w > 4096 || s->h > 4096)
            die("%s: bad size %dx%d", s->name, s->w, s->h);
    }
}

int main(int argc, char **argv)
{
    setvbuf(stdout, NULL, _IOLBF, 0);
    if (argc >= 4 && strcmp(argv[1], "--write-refs") == 0) {
        tmpdir = argv[3];
        add_scenes(argc - 4, argv + 4);
        write_refs(argv[2]);
        return 0;
    }
    if (argc >= 7 && strcmp(argv[1], "--check") == 0) {
        tmpdir = argv[3];
        double ms = atof(argv[4]);
        add_scenes(argc - 6, argv + 6);
        read_refs(argv[2]);
        int mover = find_scene(argv[5]);
        for (int f = 1; f < FRAMES; f++)
            if (memcmp(scenes[mover].ref[f], scenes[mover].ref[FRAMES - 1], image_bytes(&scenes[mover])) != 0)
                die("the moved context's scene %s must give the same image every frame after the first",
                    scenes[mover].name);
        const int counts[] = {2, 4, 8};
        for (int i = 0; i < 3; i++)
            phase(counts[i], ms, mover);
        if (failures != 0) {
            printf("threads: %lu failures\n", (unsigned long)failures);
            return 1;
        }
        printf("threads: every image equal to the single-threaded one\n");
        return 0;
    }
    fprintf(stderr, "usage: threads --write-refs REFDIR TMPDIR SCENE.so...\n"
                    "       threads --check REFDIR TMPDIR MS MOVER SCENE.so...\n");
    return 2;
}
