/* EGL error codes, as EGL 1.5 gives them for each call (section numbers in the checks).
 * Each check makes one call that must fail (or succeed) and reads eglGetError, which must
 * hold the specification's code and then EGL_SUCCESS. Prints "check NAME ok|FAIL got X
 * want Y", then "failures N". Needs an X server (DISPLAY) for the X11 cases. */
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>
#include <X11/Xlib.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int failures;

static void expect(const char *name, int ok, EGLint want) {
    EGLint got = eglGetError();
    EGLint again = eglGetError();
    int pass = got == want && again == EGL_SUCCESS && (want == EGL_SUCCESS ? ok : !ok);
    printf("check %s %s got 0x%x want 0x%x%s\n", name, pass ? "ok" : "FAIL", got, want,
           (want == EGL_SUCCESS ? ok : !ok) ? "" : " (wrong return value)");
    if (!pass) failures++;
}

#define OK(name, call) expect(name, (call) != 0, EGL_SUCCESS)
#define ERR(name, call, code) expect(name, (call) != 0, code)

int main(void) {
    EGLDisplay bad = (EGLDisplay)(void *)0x1234;
    setvbuf(stdout, NULL, _IOLBF, 0);
    EGLint a = 0, b = 0, n = 0;
    EGLConfig cfg = 0;

    /* 3.1 errors, client extensions (3.3). */
    OK("eglGetError starts at EGL_SUCCESS", 1);
    ERR("eglQueryString(NO_DISPLAY, VENDOR) BAD_DISPLAY", eglQueryString(EGL_NO_DISPLAY, EGL_VENDOR) != NULL, EGL_BAD_DISPLAY);
    OK("eglQueryString(NO_DISPLAY, EXTENSIONS)", eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS) != NULL);
    ERR("eglInitialize(bad) BAD_DISPLAY", eglInitialize(bad, &a, &b), EGL_BAD_DISPLAY);
    ERR("eglTerminate(bad) BAD_DISPLAY", eglTerminate(bad), EGL_BAD_DISPLAY);
    ERR("eglGetConfigs(bad) BAD_DISPLAY", eglGetConfigs(bad, NULL, 0, &n), EGL_BAD_DISPLAY);
    ERR("eglGetPlatformDisplay(unknown platform) BAD_PARAMETER",
        eglGetPlatformDisplay(0x1234, EGL_DEFAULT_DISPLAY, NULL) != EGL_NO_DISPLAY, EGL_BAD_PARAMETER);

    Display *x = XOpenDisplay(NULL);
    if (!x) { printf("no X display\nfailures 1\n"); return 1; }
    const EGLAttrib bad_attr[] = {0x7777, 1, EGL_NONE};
    ERR("eglGetPlatformDisplay(X11, bad attribute) BAD_ATTRIBUTE",
        eglGetPlatformDisplay(EGL_PLATFORM_X11_KHR, x, bad_attr) != EGL_NO_DISPLAY, EGL_BAD_ATTRIBUTE);
    EGLDisplay d = eglGetPlatformDisplay(EGL_PLATFORM_X11_KHR, x, NULL);
    OK("eglGetPlatformDisplay(X11)", d != EGL_NO_DISPLAY);
    OK("the same display again", eglGetPlatformDisplay(EGL_PLATFORM_X11_KHR, x, NULL) == d);

    /* Not initialized (3.2). */
    ERR("eglGetConfigs before eglInitialize NOT_INITIALIZED", eglGetConfigs(d, NULL, 0, &n), EGL_NOT_INITIALIZED);
    ERR("eglQueryString before eglInitialize NOT_INITIALIZED", eglQueryString(d, EGL_VENDOR) != NULL, EGL_NOT_INITIALIZED);
    ERR("eglCreateContext before eglInitialize NOT_INITIALIZED", eglCreateContext(d, cfg, EGL_NO_CONTEXT, NULL) != EGL_NO_CONTEXT, EGL_NOT_INITIALIZED);
    OK("eglTerminate of an uninitialized display", eglTerminate(d));
    OK("eglMakeCurrent(release) on an uninitialized display", eglMakeCurrent(d, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT));
    OK("eglInitialize", eglInitialize(d, &a, &b));
    OK("eglInitialize again", eglInitialize(d, &a, &b));
    OK("version 1.5", a == 1 && b == 5);
    ERR("eglQueryString(bad name) BAD_PARAMETER", eglQueryString(d, 0x1234) != NULL, EGL_BAD_PARAMETER);
    OK("eglQueryString(CLIENT_APIS) has OpenGL", strstr(eglQueryString(d, EGL_CLIENT_APIS), "OpenGL") != NULL);
    /* OpenGL ES 1.1 contexts exist (waffle, piglit's platform layer, asks this first). */
    OK("eglQueryString(CLIENT_APIS) has OpenGL_ES", strstr(eglQueryString(d, EGL_CLIENT_APIS), "OpenGL_ES") != NULL);

    /* Configs (3.4). */
    ERR("eglGetConfigs(num NULL) BAD_PARAMETER", eglGetConfigs(d, NULL, 0, NULL), EGL_BAD_PARAMETER);
    OK("eglGetConfigs count", eglGetConfigs(d, NULL, 0, &n) && n > 0);
    const EGLint unknown[] = {0x7777, 1, EGL_NONE};
    ERR("eglChooseConfig(unknown attribute) BAD_ATTRIBUTE", eglChooseConfig(d, unknown, &cfg, 1, &n), EGL_BAD_ATTRIBUTE);
    ERR("eglChooseConfig(num NULL) BAD_PARAMETER", eglChooseConfig(d, NULL, &cfg, 1, NULL), EGL_BAD_PARAMETER);
    const EGLint want_gl[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, EGL_WINDOW_BIT | EGL_PBUFFER_BIT, EGL_NONE};
    OK("eglChooseConfig(OpenGL, window+pbuffer)", eglChooseConfig(d, want_gl, &cfg, 1, &n) && n == 1);
    const EGLint too_deep[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_DEPTH_SIZE, 64, EGL_NONE};
    EGLConfig none = 0;
    OK("eglChooseConfig(depth 64) finds none", eglChooseConfig(d, too_deep, &none, 1, &n) && n == 0);
    ERR("eglGetConfigAttrib(bad config) BAD_CONFIG", eglGetConfigAttrib(d, (EGLConfig)(void *)0x99, EGL_RED_SIZE, &a), EGL_BAD_CONFIG);
    ERR("eglGetConfigAttrib(bad attribute) BAD_ATTRIBUTE", eglGetConfigAttrib(d, cfg, 0x7777, &a), EGL_BAD_ATTRIBUTE);
    OK("eglGetConfigAttrib(EGL_CONFIG_ID)", eglGetConfigAttrib(d, cfg, EGL_CONFIG_ID, &a));
    /* 3.4.1.2: EGL_MATCH_NATIVE_PIXMAP names a valid native pixmap (a window is none). */
    const EGLint match_window[] = {EGL_MATCH_NATIVE_PIXMAP, (EGLint)DefaultRootWindow(x), EGL_NONE};
    ERR("eglChooseConfig(EGL_MATCH_NATIVE_PIXMAP of a window) BAD_NATIVE_PIXMAP",
        eglChooseConfig(d, match_window, &none, 1, &n), EGL_BAD_NATIVE_PIXMAP);

    /* Surfaces (3.5). */
    const EGLint want_pixmap[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, EGL_PIXMAP_BIT, EGL_NONE};
    EGLConfig pcfg = 0;
    OK("eglChooseConfig(OpenGL, pixmap)", eglChooseConfig(d, want_pixmap, &pcfg, 1, &n) && n == 1);
    ERR("eglCreatePixmapSurface(None) BAD_NATIVE_PIXMAP",
        eglCreatePixmapSurface(d, pcfg, 0, NULL) != EGL_NO_SURFACE, EGL_BAD_NATIVE_PIXMAP);
    const EGLint pixmap_bad_attr[] = {EGL_RENDER_BUFFER, EGL_BACK_BUFFER, EGL_NONE};
    Pixmap pm = XCreatePixmap(x, DefaultRootWindow(x), 8, 8, (unsigned)DefaultDepth(x, DefaultScreen(x)));
    XSync(x, False);
    ERR("eglCreatePixmapSurface(EGL_RENDER_BUFFER) BAD_ATTRIBUTE",
        eglCreatePixmapSurface(d, pcfg, pm, pixmap_bad_attr) != EGL_NO_SURFACE, EGL_BAD_ATTRIBUTE);
    ERR("eglCreatePbufferSurface(bad config) BAD_CONFIG", eglCreatePbufferSurface(d, (EGLConfig)(void *)0x99, NULL) != EGL_NO_SURFACE, EGL_BAD_CONFIG);
    const EGLint pb_bad[] = {0x7777, 1, EGL_NONE};
    ERR("eglCreatePbufferSurface(bad attribute) BAD_ATTRIBUTE", eglCreatePbufferSurface(d, cfg, pb_bad) != EGL_NO_SURFACE, EGL_BAD_ATTRIBUTE);
    const EGLint pb_neg[] = {EGL_WIDTH, -1, EGL_HEIGHT, 8, EGL_NONE};
    ERR("eglCreatePbufferSurface(width -1) BAD_PARAMETER", eglCreatePbufferSurface(d, cfg, pb_neg) != EGL_NO_SURFACE, EGL_BAD_PARAMETER);
    const EGLint pb_tex[] = {EGL_WIDTH, 8, EGL_HEIGHT, 8, EGL_TEXTURE_FORMAT, EGL_TEXTURE_RGBA, EGL_TEXTURE_TARGET, EGL_TEXTURE_2D, EGL_NONE};
    ERR("eglCreatePbufferSurface(texture, config cannot bind) BAD_MATCH", eglCreatePbufferSurface(d, cfg, pb_tex) != EGL_NO_SURFACE, EGL_BAD_MATCH);
    const EGLint pb[] = {EGL_WIDTH, 16, EGL_HEIGHT, 8, EGL_NONE};
    EGLSurface s = eglCreatePbufferSurface(d, cfg, pb);
    OK("eglCreatePbufferSurface 16x8", s != EGL_NO_SURFACE);
    OK("eglQuerySurface(EGL_WIDTH)", eglQuerySurface(d, s, EGL_WIDTH, &a) && a == 16);
    ERR("eglQuerySurface(bad attribute) BAD_ATTRIBUTE", eglQuerySurface(d, s, 0x7777, &a), EGL_BAD_ATTRIBUTE);
    ERR("eglQuerySurface(bad surface) BAD_SURFACE", eglQuerySurface(d, (EGLSurface)(void *)0x99, EGL_WIDTH, &a), EGL_BAD_SURFACE);
    ERR("eglSurfaceAttrib(bad attribute) BAD_ATTRIBUTE", eglSurfaceAttrib(d, s, 0x7777, 0), EGL_BAD_ATTRIBUTE);
    ERR("eglBindTexImage(no texture format) BAD_MATCH", eglBindTexImage(d, s, EGL_BACK_BUFFER), EGL_BAD_MATCH);
    /* 3.9.2: eglCopyBuffers needs a native pixmap. */
    ERR("eglCopyBuffers(None) BAD_NATIVE_PIXMAP", eglCopyBuffers(d, s, 0), EGL_BAD_NATIVE_PIXMAP);
    OK("eglCopyBuffers(pixmap)", eglCopyBuffers(d, s, pm));
    ERR("eglCreateWindowSurface(window 0) BAD_NATIVE_WINDOW", eglCreateWindowSurface(d, cfg, 0, NULL) != EGL_NO_SURFACE, EGL_BAD_NATIVE_WINDOW);
    /* Mesa 22.3 crashes here (SIGSEGV in its X11 surface code): its run skips the case. */
    if (!getenv("EGL_ERRORS_SKIP_BAD_WINDOW"))
        ERR("eglCreateWindowSurface(not a window) BAD_NATIVE_WINDOW", eglCreateWindowSurface(d, cfg, 0x7fffff, NULL) != EGL_NO_SURFACE, EGL_BAD_NATIVE_WINDOW);
    ERR("eglDestroySurface(bad) BAD_SURFACE", eglDestroySurface(d, (EGLSurface)(void *)0x99), EGL_BAD_SURFACE);

    /* Contexts (3.7). */
    OK("eglQueryAPI starts as EGL_OPENGL_ES_API", eglQueryAPI() == EGL_OPENGL_ES_API);
    ERR("eglBindAPI(0x1234) BAD_PARAMETER", eglBindAPI(0x1234), EGL_BAD_PARAMETER);
    {
        const EGLint es2[] = {EGL_CONTEXT_CLIENT_VERSION, 2, EGL_NONE};
        const EGLint es1[] = {EGL_CONTEXT_CLIENT_VERSION, 1, EGL_NONE};
        const EGLint es_profile[] = {EGL_CONTEXT_CLIENT_VERSION, 1, EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                     EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT, EGL_NONE};
        OK("eglBindAPI(OPENGL_ES)", eglBindAPI(EGL_OPENGL_ES_API));
        EGLContext e1 = eglCreateContext(d, cfg, EGL_NO_CONTEXT, es1);
        OK("eglCreateContext(ES 1)", e1 != EGL_NO_CONTEXT);
        EGLint t = 0, v = 0;
        OK("ES context: EGL_CONTEXT_CLIENT_TYPE", eglQueryContext(d, e1, EGL_CONTEXT_CLIENT_TYPE, &t) && t == EGL_OPENGL_ES_API);
        OK("ES context: EGL_CONTEXT_CLIENT_VERSION 1", eglQueryContext(d, e1, EGL_CONTEXT_CLIENT_VERSION, &v) && v == 1);
        EGLContext e0 = eglCreateContext(d, cfg, EGL_NO_CONTEXT, NULL);
        OK("eglCreateContext(ES, no version) = ES 1", e0 != EGL_NO_CONTEXT);
        OK("eglDestroyContext(ES)", eglDestroyContext(d, e0));
        ERR("eglCreateContext(ES 2) BAD_MATCH", eglCreateContext(d, cfg, EGL_NO_CONTEXT, es2) != EGL_NO_CONTEXT, EGL_BAD_MATCH);
        /* KHR_create_context: client version 0 names no ES; flags are OpenGL's only. */
        const EGLint es0[] = {EGL_CONTEXT_CLIENT_VERSION, 0, EGL_NONE};
        ERR("eglCreateContext(ES 0) BAD_MATCH", eglCreateContext(d, cfg, EGL_NO_CONTEXT, es0) != EGL_NO_CONTEXT, EGL_BAD_MATCH);
        const EGLint es_flags[] = {EGL_CONTEXT_CLIENT_VERSION, 1, EGL_CONTEXT_FLAGS_KHR, EGL_CONTEXT_OPENGL_ROBUST_ACCESS_BIT_KHR, EGL_NONE};
        ERR("eglCreateContext(ES, robust-access flag) BAD_ATTRIBUTE", eglCreateContext(d, cfg, EGL_NO_CONTEXT, es_flags) != EGL_NO_CONTEXT, EGL_BAD_ATTRIBUTE);
        ERR("eglCreateContext(ES, profile mask) BAD_ATTRIBUTE", eglCreateContext(d, cfg, EGL_NO_CONTEXT, es_profile) != EGL_NO_CONTEXT, EGL_BAD_ATTRIBUTE);
        OK("eglBindAPI(OPENGL) for the sharing check", eglBindAPI(EGL_OPENGL_API));
        ERR("eglCreateContext(GL sharing with ES) BAD_CONTEXT", eglCreateContext(d, cfg, e1, NULL) != EGL_NO_CONTEXT, EGL_BAD_CONTEXT);
        OK("eglDestroyContext(ES 1)", eglDestroyContext(d, e1));
    }
    OK("eglBindAPI(OPENGL)", eglBindAPI(EGL_OPENGL_API));
    OK("eglQueryAPI", eglQueryAPI() == EGL_OPENGL_API);
    ERR("eglCreateContext(bad config) BAD_CONFIG", eglCreateContext(d, (EGLConfig)(void *)0x99, EGL_NO_CONTEXT, NULL) != EGL_NO_CONTEXT, EGL_BAD_CONFIG);
    ERR("eglCreateContext(bad share) BAD_CONTEXT", eglCreateContext(d, cfg, (EGLContext)(void *)0x99, NULL) != EGL_NO_CONTEXT, EGL_BAD_CONTEXT);
    const EGLint c_bad[] = {0x7777, 1, EGL_NONE};
    ERR("eglCreateContext(bad attribute) BAD_ATTRIBUTE", eglCreateContext(d, cfg, EGL_NO_CONTEXT, c_bad) != EGL_NO_CONTEXT, EGL_BAD_ATTRIBUTE);
    const EGLint c_flags[] = {EGL_CONTEXT_FLAGS_KHR, 0x100, EGL_NONE};
    ERR("eglCreateContext(unknown flag) BAD_ATTRIBUTE", eglCreateContext(d, cfg, EGL_NO_CONTEXT, c_flags) != EGL_NO_CONTEXT, EGL_BAD_ATTRIBUTE);
    const EGLint c_17[] = {EGL_CONTEXT_MAJOR_VERSION, 1, EGL_CONTEXT_MINOR_VERSION, 7, EGL_NONE};
    ERR("eglCreateContext(1.7, no such version) BAD_MATCH", eglCreateContext(d, cfg, EGL_NO_CONTEXT, c_17) != EGL_NO_CONTEXT, EGL_BAD_MATCH);
    const EGLint c_33[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3, EGL_NONE};
    ERR("eglCreateContext(3.3) BAD_MATCH", eglCreateContext(d, cfg, EGL_NO_CONTEXT, c_33) != EGL_NO_CONTEXT, EGL_BAD_MATCH);
    const EGLint c_fwd[] = {EGL_CONTEXT_MAJOR_VERSION, 2, EGL_CONTEXT_OPENGL_FORWARD_COMPATIBLE, EGL_TRUE, EGL_NONE};
    ERR("eglCreateContext(2.0 forward-compatible) BAD_MATCH", eglCreateContext(d, cfg, EGL_NO_CONTEXT, c_fwd) != EGL_NO_CONTEXT, EGL_BAD_MATCH);
    /* 3.7.1: a context backward compatible with the version asked for, or EGL_BAD_MATCH:
     * softgl has no 2.x (Mesa does). */
    const EGLint c_21[] = {EGL_CONTEXT_MAJOR_VERSION, 2, EGL_CONTEXT_MINOR_VERSION, 1, EGL_NONE};
    ERR("eglCreateContext(2.1) BAD_MATCH (no OpenGL 2.1 here)", eglCreateContext(d, cfg, EGL_NO_CONTEXT, c_21) != EGL_NO_CONTEXT, EGL_BAD_MATCH);
    /* An attribute name without a value, unknown: rejected before the value is read. */
    const EGLint c_noval[] = {(EGLint)0xffff0000, EGL_NONE};
    ERR("eglCreateContext({unknown, EGL_NONE}) BAD_ATTRIBUTE", eglCreateContext(d, cfg, EGL_NO_CONTEXT, c_noval) != EGL_NO_CONTEXT, EGL_BAD_ATTRIBUTE);
    const EGLint c_15dbg[] = {EGL_CONTEXT_MAJOR_VERSION, 1, EGL_CONTEXT_MINOR_VERSION, 5, EGL_CONTEXT_OPENGL_DEBUG, EGL_TRUE, EGL_NONE};
    EGLContext c21 = eglCreateContext(d, cfg, EGL_NO_CONTEXT, c_15dbg);
    OK("eglCreateContext(1.5 debug, compatibility)", c21 != EGL_NO_CONTEXT);
    const EGLint c_13[] = {EGL_CONTEXT_MAJOR_VERSION, 1, EGL_CONTEXT_MINOR_VERSION, 3, EGL_NONE};
    EGLContext ctx = eglCreateContext(d, cfg, c21, c_13);
    OK("eglCreateContext(1.3, shared)", ctx != EGL_NO_CONTEXT);
    ERR("eglQueryContext(bad attribute) BAD_ATTRIBUTE", eglQueryContext(d, ctx, 0x7777, &a), EGL_BAD_ATTRIBUTE);
    ERR("eglQueryContext(bad context) BAD_CONTEXT", eglQueryContext(d, (EGLContext)(void *)0x99, EGL_CONFIG_ID, &a), EGL_BAD_CONTEXT);
    OK("eglQueryContext(CLIENT_TYPE)", eglQueryContext(d, ctx, EGL_CONTEXT_CLIENT_TYPE, &a) && a == EGL_OPENGL_API);
    OK("eglQueryContext(RENDER_BUFFER) EGL_NONE unbound", eglQueryContext(d, ctx, EGL_RENDER_BUFFER, &a) && a == EGL_NONE);

    /* No current context (3.10, 3.8). */
    ERR("eglSwapInterval without a context BAD_CONTEXT", eglSwapInterval(d, 1), EGL_BAD_CONTEXT);
    ERR("eglSwapBuffers of a surface not current BAD_SURFACE", eglSwapBuffers(d, s), EGL_BAD_SURFACE);
    OK("eglWaitClient without a context", eglWaitClient());
    ERR("eglWaitNative(bad engine) BAD_PARAMETER", eglWaitNative(0x1234), EGL_BAD_PARAMETER);
    OK("eglGetCurrentContext none", eglGetCurrentContext() == EGL_NO_CONTEXT);
    ERR("eglGetCurrentSurface(bad) BAD_PARAMETER", eglGetCurrentSurface(0x1234) != EGL_NO_SURFACE, EGL_BAD_PARAMETER);
    ERR("eglCreateSync without a context BAD_MATCH", eglCreateSync(d, EGL_SYNC_FENCE, NULL) != EGL_NO_SYNC, EGL_BAD_MATCH);

    /* eglMakeCurrent (3.7.3). */
    ERR("eglMakeCurrent(bad display) BAD_DISPLAY", eglMakeCurrent(bad, s, s, ctx), EGL_BAD_DISPLAY);
    ERR("eglMakeCurrent(surface, no context) BAD_MATCH", eglMakeCurrent(d, s, s, EGL_NO_CONTEXT), EGL_BAD_MATCH);
    ERR("eglMakeCurrent(bad context) BAD_CONTEXT", eglMakeCurrent(d, s, s, (EGLContext)(void *)0x99), EGL_BAD_CONTEXT);
    ERR("eglMakeCurrent(bad surface) BAD_SURFACE", eglMakeCurrent(d, (EGLSurface)(void *)0x99, s, ctx), EGL_BAD_SURFACE);
    ERR("eglMakeCurrent(draw, no read) BAD_MATCH", eglMakeCurrent(d, s, EGL_NO_SURFACE, ctx), EGL_BAD_MATCH);
    OK("eglMakeCurrent(no surface: surfaceless)", eglMakeCurrent(d, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx));
    OK("GL works surfaceless", glGetString(GL_VERSION) != NULL);
    OK("eglMakeCurrent(pbuffer)", eglMakeCurrent(d, s, s, ctx));
    OK("eglGetCurrentDisplay", eglGetCurrentDisplay() == d);
    OK("eglQueryContext(RENDER_BUFFER) BACK", eglQueryContext(d, ctx, EGL_RENDER_BUFFER, &a) && a == EGL_BACK_BUFFER);
    OK("GL_VERSION is 1.5", strncmp((const char *)glGetString(GL_VERSION), "1.5", 3) == 0);
    OK("eglSwapInterval", eglSwapInterval(d, 1));
    OK("eglSwapBuffers(pbuffer) has no effect", eglSwapBuffers(d, s));
    EGLSync sync = eglCreateSync(d, EGL_SYNC_FENCE, NULL);
    OK("eglCreateSync(fence)", sync != EGL_NO_SYNC);
    OK("eglClientWaitSync satisfied", eglClientWaitSync(d, sync, EGL_SYNC_FLUSH_COMMANDS_BIT, EGL_FOREVER) == EGL_CONDITION_SATISFIED);
    EGLAttrib v = 0;
    OK("eglGetSyncAttrib(STATUS) signaled", eglGetSyncAttrib(d, sync, EGL_SYNC_STATUS, &v) && v == EGL_SIGNALED);
    OK("eglDestroySync", eglDestroySync(d, sync));
    ERR("eglDestroySync again BAD_PARAMETER", eglDestroySync(d, sync), EGL_BAD_PARAMETER);
    OK("eglDestroyContext while current", eglDestroyContext(d, ctx));
    OK("still current after destroy", eglGetCurrentContext() == ctx);
    ERR("the destroyed context is no handle BAD_CONTEXT", eglQueryContext(d, ctx, EGL_CONFIG_ID, &a), EGL_BAD_CONTEXT);
    OK("eglDestroySurface while current", eglDestroySurface(d, s));
    OK("eglReleaseThread", eglReleaseThread());
    OK("released", eglGetCurrentContext() == EGL_NO_CONTEXT);
    OK("eglQueryAPI back to EGL_OPENGL_ES_API", eglQueryAPI() == EGL_OPENGL_ES_API);
    ERR("eglQuerySurface(destroyed) BAD_SURFACE", eglQuerySurface(d, s, EGL_WIDTH, &a), EGL_BAD_SURFACE);
    OK("eglGetProcAddress(eglGetError)", eglGetProcAddress("eglGetError") != NULL);
    OK("eglGetProcAddress(glBegin)", eglGetProcAddress("glBegin") != NULL);
    OK("eglTerminate", eglTerminate(d));
    ERR("eglDestroyContext after eglTerminate NOT_INITIALIZED", eglDestroyContext(d, c21), EGL_NOT_INITIALIZED);
    printf("failures %d\n", failures);
    XCloseDisplay(x);
    return failures != 0;
}
