/* LD_PRELOAD shim for tests/egl/xscreensaver.sh (measurement only, not a fix): counts
 * eglSwapBuffers calls into the file $HACK_FRAMES (rewritten at each swap, so the count
 * survives the program being killed), and with HACK_GL_BIT=1 turns an eglChooseConfig
 * request for EGL_RENDERABLE_TYPE EGL_OPENGL_ES_BIT into EGL_OPENGL_BIT. The xscreensaver
 * hacks ask for EGL_OPENGL_ES_BIT and then bind desktop OpenGL, which works on Mesa (its
 * configs carry every API bit) but finds no config on an EGL without OpenGL ES; the
 * rewrite measures how the rest of EGL serves them. Calls go on to the next library
 * (softgl's or Mesa's libEGL). */
#define _GNU_SOURCE
#include <EGL/egl.h>
#include <dlfcn.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static long frames;

EGLBoolean eglSwapBuffers(EGLDisplay d, EGLSurface s) {
    static EGLBoolean (*next)(EGLDisplay, EGLSurface);
    if (!next) next = (EGLBoolean(*)(EGLDisplay, EGLSurface))dlsym(RTLD_NEXT, "eglSwapBuffers");
    EGLBoolean r = next(d, s);
    const char *path = getenv("HACK_FRAMES");
    if (path) {
        char buf[32];
        int n = snprintf(buf, sizeof buf, "%ld\n", ++frames);
        /* Written aside and renamed, so a reader never sees an empty file. */
        char tmp[4096];
        snprintf(tmp, sizeof tmp, "%s.tmp", path);
        int fd = open(tmp, O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (fd >= 0) {
            if (write(fd, buf, n) != n) { /* the count is best effort */ }
            close(fd);
            rename(tmp, path);
        }
    }
    return r;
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
