/* LD_PRELOAD shim for tests/egl/xscreensaver.sh and tests/realprog/framerate.sh (measurement
 * only, not a fix): counts eglSwapBuffers and glXSwapBuffers calls into the file $HACK_FRAMES
 * (a shared mapping of the file, rewritten at each swap without a system call, so the count
 * survives the program being killed and costs nothing measurable at 2000 frames/s), and with
 * HACK_GL_BIT=1 turns an eglChooseConfig request for EGL_RENDERABLE_TYPE EGL_OPENGL_ES_BIT
 * into EGL_OPENGL_BIT. The xscreensaver hacks ask for EGL_OPENGL_ES_BIT and then bind desktop
 * OpenGL, which works on Mesa (its configs carry every API bit) but finds no config on an EGL
 * without OpenGL ES; the rewrite measures how the rest of EGL serves them. Calls go on to the
 * next library (softgl's or Mesa's libEGL / libGL). */
#define _GNU_SOURCE
#include <EGL/egl.h>
#include <dlfcn.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <unistd.h>

static long frames;

/* The count as text ("%20ld\n") in a MAP_SHARED page of $HACK_FRAMES: the page cache holds
 * the latest count whenever the process dies. An earlier version rewrote the file at every
 * swap (open, write, rename), which capped glxgears at a few hundred frames/s. */
static char *counter;
static void count_frame(void) {
    if (!counter) {
        const char *path = getenv("HACK_FRAMES");
        if (!path) return;
        int fd = open(path, O_RDWR | O_CREAT | O_TRUNC, 0644);
        if (fd < 0 || ftruncate(fd, 21) != 0) return;
        void *m = mmap(NULL, 21, PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0);
        close(fd);
        if (m == MAP_FAILED) return;
        counter = m;
    }
    char buf[32];
    snprintf(buf, sizeof buf, "%20ld\n", ++frames);
    memcpy(counter, buf, 21);
}

EGLBoolean eglSwapBuffers(EGLDisplay d, EGLSurface s) {
    static EGLBoolean (*next)(EGLDisplay, EGLSurface);
    if (!next) next = (EGLBoolean(*)(EGLDisplay, EGLSurface))dlsym(RTLD_NEXT, "eglSwapBuffers");
    EGLBoolean r = next(d, s);
    count_frame();
    return r;
}

/* Display * and GLXDrawable (an XID) spelled without the GLX headers. */
void glXSwapBuffers(void *dpy, unsigned long drawable) {
    static void (*next)(void *, unsigned long);
    if (!next) next = (void (*)(void *, unsigned long))dlsym(RTLD_NEXT, "glXSwapBuffers");
    if (next) next(dpy, drawable);
    count_frame();
}

EGLBoolean eglChooseConfig(EGLDisplay d, const EGLint *attrs, EGLConfig *c, EGLint size, EGLint *n) {
    static EGLBoolean (*next)(EGLDisplay, const EGLint *, EGLConfig *, EGLint, EGLint *);
    if (!next) next = (EGLBoolean(*)(EGLDisplay, const EGLint *, EGLConfig *, EGLint, EGLint *))dlsym(RTLD_NEXT, "eglChooseConfig");
    const char *gl = getenv("HACK_GL_BIT");
    if (!gl || strcmp(gl, "1") || !attrs) return next(d, attrs, c, size, n);
    EGLint copy[256];
    int i = 0;
    for (; attrs[i] != EGL_NONE && i < 254; i += 2) {
        copy[i] = attrs[i];
        copy[i + 1] = attrs[i + 1];
        if (attrs[i] == EGL_RENDERABLE_TYPE && attrs[i + 1] == EGL_OPENGL_ES_BIT) copy[i + 1] = EGL_OPENGL_BIT;
    }
    copy[i] = EGL_NONE;
    return next(d, copy, c, size, n);
}
