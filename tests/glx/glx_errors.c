/* GLX errors reach the application's X error handler with the codes the GLX 1.4 and
 * GLX_ARB_create_context(_profile) specifications give (the same codes Mesa's GLX reports
 * under Xvfb where it reports one, measured: e.g. glXCreateNewContext(NULL config) gives
 * GLXBadFBConfig with minor opcode 24, glXDestroyWindow of a destroyed X window
 * GLXBadWindow with minor 32, glXQueryDrawable(0) GLXBadDrawable with minor 29). Each case
 * names the expected error: a GLX error number (added to the extension's error base from
 * glXQueryExtension) or a core X error code, and the GLX request's minor opcode
 * (glxproto.h); the handler records what arrives, and each check also asserts the call's
 * return value. Prints "check NAME ok|FAIL ..." lines and "failures N". */
#include <GL/glx.h>
#include <GL/glxext.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <stdio.h>
#include <string.h>

/* GLX error numbers and request minor opcodes, as GL/glxproto.h numbers them. */
enum { GLXBadContext = 0, GLXBadDrawable = 2, GLXBadPixmap = 3, GLXBadFBConfig = 9, GLXBadPbuffer = 10,
       GLXBadWindow = 12, GLXBadProfileARB = 13 };
enum { X_GLXCreateContext = 3, X_GLXDestroyContext = 4, X_GLXMakeCurrent = 5, X_GLXIsDirect = 6,
       X_GLXCopyContext = 10, X_GLXSwapBuffers = 11, X_GLXDestroyGLXPixmap = 15, X_GLXCreatePixmap = 22,
       X_GLXDestroyPixmap = 23, X_GLXCreateNewContext = 24, X_GLXMakeContextCurrent = 26,
       X_GLXCreatePbuffer = 27, X_GLXDestroyPbuffer = 28, X_GLXGetDrawableAttributes = 29,
       X_GLXChangeDrawableAttributes = 30, X_GLXCreateWindow = 31, X_GLXDestroyWindow = 32,
       X_GLXCreateContextAttribsARB = 34 };

static int failures, errbase, glx_major;
static int n_errors, last_code, last_major, last_minor;
static unsigned long last_resource;

static int threads;

static int handler(Display *d, XErrorEvent *e) {
    /* A request from inside the handler: with XInitThreads this deadlocks unless the
     * display was unlocked for the handler. */
    if (threads) XNoOp(d);
    n_errors++;
    last_code = e->error_code;
    last_major = e->request_code;
    last_minor = e->minor_code;
    last_resource = e->resourceid;
    return 0;
}

static void check(const char *name, int ok, const char *detail) {
    printf("check %s %s %s\n", name, ok ? "ok" : "FAIL", detail ? detail : "");
    if (!ok) failures++;
}

enum { NONE = -1 };
#define GLXERR(n) (1000 + (n))

/* After a call: exactly one error `expect` (GLXERR(n) or a core code, NONE for no error)
 * against minor opcode `minor`, and the call's result `ok`. */
static void expect(Display *dpy, const char *name, int ok, int expect, int minor) {
    XSync(dpy, False);
    char d[200];
    int code = expect >= 1000 ? errbase + expect - 1000 : expect;
    int got_ok = expect == NONE ? n_errors == 0
                                : n_errors == 1 && last_code == code && last_major == glx_major && last_minor == minor;
    snprintf(d, sizeof d, "errors %d code %d (want %d) major %d minor %d (want %d) resource 0x%lx result %s", n_errors,
             last_code, expect == NONE ? 0 : code, last_major, last_minor, minor, last_resource, ok ? "ok" : "wrong");
    check(name, got_ok && ok, d);
    n_errors = 0;
    last_code = last_major = last_minor = 0;
}

int main(int argc, char **argv) {
    /* --threads: the same with Xlib's locking on (the display is locked around the call to
     * the handler, which then runs with it unlocked and may itself make X requests). */
    threads = argc > 1 && !strcmp(argv[1], "--threads");
    if (threads) XInitThreads();
    Display *dpy = XOpenDisplay(NULL);
    if (!dpy) { fprintf(stderr, "cannot open display\n"); return 2; }
    int scr = DefaultScreen(dpy), evbase = 0, dummy;
    check("glXQueryExtension", glXQueryExtension(dpy, &errbase, &evbase), NULL);
    check("server GLX", XQueryExtension(dpy, "GLX", &glx_major, &dummy, &dummy), NULL);
    XSetErrorHandler(handler);
    Window root = RootWindow(dpy, scr);

    int dattrs[] = {GLX_RGBA, GLX_DOUBLEBUFFER, GLX_DEPTH_SIZE, 1, None};
    XVisualInfo *vi = glXChooseVisual(dpy, scr, dattrs);
    if (!vi) { printf("no visual\n"); return 1; }
    int n = 0;
    GLXFBConfig *cfgs = glXGetFBConfigs(dpy, scr, &n), cfg = NULL;
    for (int i = 0; i < n; i++) {
        int vid = 0;
        glXGetFBConfigAttrib(dpy, cfgs[i], GLX_VISUAL_ID, &vid);
        if ((VisualID)vid == vi->visualid) { cfg = cfgs[i]; break; }
    }
    check("config of the visual", cfg != NULL, NULL);
    int bsize = 0;
    glXGetFBConfigAttrib(dpy, cfg, GLX_BUFFER_SIZE, &bsize);
    char d[100];
    snprintf(d, sizeof d, "buffer size %d, visual depth %d", bsize, vi->depth);
    check("GLX_BUFFER_SIZE is the visual depth", bsize == vi->depth, d);
    /* EXT/ARB_framebuffer_sRGB: window buffers are linear, so every config answers False,
     * none matches a request for True, all match False, and the GLX extension is not listed
     * (GL_FRAMEBUFFER_SRGB applies to framebuffer objects' sRGB images only). */
    int srgb_true = 0, srgb_err = 0;
    for (int i = 0; i < n; i++) {
        int v = -1;
        srgb_err |= glXGetFBConfigAttrib(dpy, cfgs[i], 0x20B2 /* GLX_FRAMEBUFFER_SRGB_CAPABLE_EXT */, &v) != Success;
        srgb_true |= v != False;
    }
    check("GLX_FRAMEBUFFER_SRGB_CAPABLE_EXT False on every config", !srgb_true && !srgb_err, NULL);
    int want_srgb[] = {GLX_RENDER_TYPE, GLX_RGBA_BIT, 0x20B2, True, None};
    int nsrgb = -1;
    GLXFBConfig *srgb = glXChooseFBConfig(dpy, scr, want_srgb, &nsrgb);
    check("glXChooseFBConfig(sRGB capable True): none", nsrgb == 0, NULL);
    if (srgb) XFree(srgb);
    int want_linear[] = {GLX_RENDER_TYPE, GLX_RGBA_BIT, 0x20B2, False, None};
    int nlin = -1, nall = -1;
    GLXFBConfig *lin = glXChooseFBConfig(dpy, scr, want_linear, &nlin);
    GLXFBConfig *all = glXChooseFBConfig(dpy, scr, want_linear + 4, &nall);
    check("glXChooseFBConfig(sRGB capable False): every config", nlin > 0 && nlin == nall, NULL);
    if (lin) XFree(lin);
    if (all) XFree(all);
    const char *gx = glXQueryExtensionsString(dpy, scr);
    check("GLX framebuffer_sRGB not listed", gx && !strstr(gx, "framebuffer_sRGB"), gx);

    XSetWindowAttributes wa;
    wa.colormap = XCreateColormap(dpy, root, vi->visual, AllocNone);
    wa.border_pixel = 0;
    Window win = XCreateWindow(dpy, root, 0, 0, 32, 32, 0, vi->depth, InputOutput, vi->visual,
                               CWColormap | CWBorderPixel, &wa);
    GLXContext ctx = glXCreateContext(dpy, vi, NULL, True);
    expect(dpy, "glXCreateContext", ctx != NULL, NONE, 0);

    /* Contexts. */
    char junk[64] = {0};
    expect(dpy, "glXCreateNewContext NULL config", glXCreateNewContext(dpy, NULL, GLX_RGBA_TYPE, NULL, True) == NULL,
           GLXERR(GLXBadFBConfig), X_GLXCreateNewContext);
    expect(dpy, "glXCreateNewContext unknown config",
           glXCreateNewContext(dpy, (GLXFBConfig)junk, GLX_RGBA_TYPE, NULL, True) == NULL, GLXERR(GLXBadFBConfig),
           X_GLXCreateNewContext);
    expect(dpy, "glXCreateNewContext render type 0", glXCreateNewContext(dpy, cfg, 0, NULL, True) == NULL, BadValue,
           X_GLXCreateNewContext);
    expect(dpy, "glXCreateContext bad share", glXCreateContext(dpy, vi, (GLXContext)junk, True) == NULL,
           GLXERR(GLXBadContext), X_GLXCreateContext);
    expect(dpy, "glXIsDirect bad context", !glXIsDirect(dpy, (GLXContext)junk), GLXERR(GLXBadContext), X_GLXIsDirect);
    expect(dpy, "glXDestroyContext NULL", 1, NONE, 0);
    glXDestroyContext(dpy, (GLXContext)junk);
    expect(dpy, "glXDestroyContext bad context", 1, GLXERR(GLXBadContext), X_GLXDestroyContext);
    glXCopyContext(dpy, ctx, ctx, GL_ALL_ATTRIB_BITS);
    expect(dpy, "glXCopyContext same context", 1, BadMatch, X_GLXCopyContext);

    /* GLX_ARB_create_context(_profile). */
    PFNGLXCREATECONTEXTATTRIBSARBPROC create =
        (PFNGLXCREATECONTEXTATTRIBSARBPROC)glXGetProcAddress((const GLubyte *)"glXCreateContextAttribsARB");
    check("glXCreateContextAttribsARB", create != NULL, NULL);
    struct {
        const char *name;
        int attribs[8];
        int expect;
    } cases[] = {
        {"attribs 1.5", {GLX_CONTEXT_MAJOR_VERSION_ARB, 1, GLX_CONTEXT_MINOR_VERSION_ARB, 5, None}, NONE},
        {"attribs 1.2 core profile (ignored below 3.2)",
         {GLX_CONTEXT_MAJOR_VERSION_ARB, 1, GLX_CONTEXT_MINOR_VERSION_ARB, 2, GLX_CONTEXT_PROFILE_MASK_ARB,
          GLX_CONTEXT_CORE_PROFILE_BIT_ARB, None},
         NONE},
        {"attribs unknown attribute", {0x7777, 1, None}, BadValue},
        {"attribs unknown flag", {GLX_CONTEXT_FLAGS_ARB, 0x100, None}, BadValue},
        {"attribs render type RGBA_BIT", {GLX_RENDER_TYPE, GLX_RGBA_BIT, None}, BadValue},
        {"attribs profile mask 0", {GLX_CONTEXT_PROFILE_MASK_ARB, 0, None}, GLXERR(GLXBadProfileARB)},
        {"attribs both profiles", {GLX_CONTEXT_PROFILE_MASK_ARB, 3, None}, GLXERR(GLXBadProfileARB)},
        {"attribs version 1.6", {GLX_CONTEXT_MAJOR_VERSION_ARB, 1, GLX_CONTEXT_MINOR_VERSION_ARB, 6, None}, BadMatch},
        {"attribs version 3.4", {GLX_CONTEXT_MAJOR_VERSION_ARB, 3, GLX_CONTEXT_MINOR_VERSION_ARB, 4, None}, BadMatch},
        {"attribs forward-compatible 1.4",
         {GLX_CONTEXT_MAJOR_VERSION_ARB, 1, GLX_CONTEXT_MINOR_VERSION_ARB, 4, GLX_CONTEXT_FLAGS_ARB,
          GLX_CONTEXT_FORWARD_COMPATIBLE_BIT_ARB, None},
         BadMatch},
        {"attribs version 3.0 (not provided)", {GLX_CONTEXT_MAJOR_VERSION_ARB, 3, None}, GLXERR(GLXBadFBConfig)},
        {"attribs 3.2 core (not provided)",
         {GLX_CONTEXT_MAJOR_VERSION_ARB, 3, GLX_CONTEXT_MINOR_VERSION_ARB, 2, GLX_CONTEXT_PROFILE_MASK_ARB,
          GLX_CONTEXT_CORE_PROFILE_BIT_ARB, None},
         GLXERR(GLXBadFBConfig)},
    };
    for (unsigned i = 0; create && i < sizeof cases / sizeof cases[0]; i++) {
        GLXContext c = create(dpy, cfg, NULL, True, cases[i].attribs);
        expect(dpy, cases[i].name, (c != NULL) == (cases[i].expect == NONE), cases[i].expect,
               cases[i].expect == NONE ? 0 : X_GLXCreateContextAttribsARB);
        if (c) glXDestroyContext(dpy, c);
    }
    if (create) {
        int a[] = {None};
        expect(dpy, "attribs NULL config", create(dpy, NULL, NULL, True, a) == NULL, GLXERR(GLXBadFBConfig),
               X_GLXCreateContextAttribsARB);
    }

    /* Making current. */
    expect(dpy, "glXMakeCurrent NULL context with a drawable", !glXMakeCurrent(dpy, win, NULL), BadMatch,
           X_GLXMakeCurrent);
    expect(dpy, "glXMakeCurrent context with None", !glXMakeCurrent(dpy, None, ctx), BadMatch, X_GLXMakeCurrent);
    expect(dpy, "glXMakeCurrent unknown XID", !glXMakeCurrent(dpy, 0x1fffff0, ctx), GLXERR(GLXBadDrawable),
           X_GLXMakeCurrent);
    expect(dpy, "glXMakeCurrent bad context", !glXMakeCurrent(dpy, win, (GLXContext)junk), GLXERR(GLXBadContext),
           X_GLXMakeCurrent);
    Pixmap plain = XCreatePixmap(dpy, root, 8, 8, vi->depth);
    expect(dpy, "glXMakeCurrent plain pixmap", !glXMakeCurrent(dpy, plain, ctx), GLXERR(GLXBadDrawable),
           X_GLXMakeCurrent);
    expect(dpy, "glXMakeCurrent window", glXMakeCurrent(dpy, win, ctx), NONE, 0);
    expect(dpy, "glXMakeCurrent release", glXMakeCurrent(dpy, None, NULL), NONE, 0);

    /* Drawables. */
    expect(dpy, "glXCreateWindow NULL config", glXCreateWindow(dpy, NULL, win, NULL) == 0, GLXERR(GLXBadFBConfig),
           X_GLXCreateWindow);
    expect(dpy, "glXCreateWindow on a pixmap", glXCreateWindow(dpy, cfg, plain, NULL) == 0, BadWindow,
           X_GLXCreateWindow);
    Window w2 = XCreateWindow(dpy, root, 0, 0, 16, 16, 0, vi->depth, InputOutput, vi->visual,
                              CWColormap | CWBorderPixel, &wa);
    GLXWindow gw = glXCreateWindow(dpy, cfg, w2, NULL);
    expect(dpy, "glXCreateWindow", gw != 0, NONE, 0);
    expect(dpy, "glXCreateWindow twice", glXCreateWindow(dpy, cfg, w2, NULL) == 0, BadAlloc, X_GLXCreateWindow);
    glXDestroyWindow(dpy, 0x1fffff0);
    expect(dpy, "glXDestroyWindow unknown", 1, GLXERR(GLXBadWindow), X_GLXDestroyWindow);
    glXDestroyWindow(dpy, gw);
    expect(dpy, "glXDestroyWindow", 1, NONE, 0);
    glXDestroyWindow(dpy, gw);
    expect(dpy, "glXDestroyWindow twice", 1, GLXERR(GLXBadWindow), X_GLXDestroyWindow);
    gw = glXCreateWindow(dpy, cfg, w2, NULL);
    XDestroyWindow(dpy, w2);
    XSync(dpy, False);
    expect(dpy, "glXMakeContextCurrent on a GLX window whose X window is gone",
           !glXMakeContextCurrent(dpy, gw, gw, ctx), GLXERR(GLXBadWindow), X_GLXMakeContextCurrent);
    glXDestroyWindow(dpy, gw);
    expect(dpy, "glXDestroyWindow after XDestroyWindow", 1, GLXERR(GLXBadWindow), X_GLXDestroyWindow);

    expect(dpy, "glXCreatePixmap on a window", glXCreatePixmap(dpy, cfg, win, NULL) == 0, BadPixmap,
           X_GLXCreatePixmap);
    Pixmap p8 = XCreatePixmap(dpy, root, 8, 8, 8);
    expect(dpy, "glXCreatePixmap depth 8", glXCreatePixmap(dpy, cfg, p8, NULL) == 0, BadMatch, X_GLXCreatePixmap);
    GLXPixmap gp = glXCreatePixmap(dpy, cfg, plain, NULL);
    expect(dpy, "glXCreatePixmap", gp != 0, NONE, 0);
    /* An X pixmap may have several GLX pixmaps (piglit glx-pixmap-multi), each its own. */
    GLXPixmap gp2 = glXCreatePixmap(dpy, cfg, plain, NULL);
    expect(dpy, "glXCreatePixmap twice", gp2 != 0 && gp2 != gp, NONE, 0);
    glXDestroyPixmap(dpy, gp2);
    expect(dpy, "glXDestroyPixmap the second", 1, NONE, 0);
    glXSwapBuffers(dpy, gp);
    expect(dpy, "glXSwapBuffers on a pixmap (no effect)", 1, NONE, 0);
    glXDestroyPixmap(dpy, 0x1fffff0);
    expect(dpy, "glXDestroyPixmap unknown", 1, GLXERR(GLXBadPixmap), X_GLXDestroyPixmap);
    glXDestroyGLXPixmap(dpy, 0x1fffff0);
    expect(dpy, "glXDestroyGLXPixmap unknown", 1, GLXERR(GLXBadPixmap), X_GLXDestroyGLXPixmap);
    glXDestroyPixmap(dpy, gp);
    expect(dpy, "glXDestroyPixmap", 1, NONE, 0);

    int pattrs[] = {GLX_PBUFFER_WIDTH, 8, GLX_PBUFFER_HEIGHT, 8, None};
    int huge[] = {GLX_PBUFFER_WIDTH, 100000, GLX_PBUFFER_HEIGHT, 8, None};
    expect(dpy, "glXCreatePbuffer NULL config", glXCreatePbuffer(dpy, NULL, pattrs) == 0, GLXERR(GLXBadFBConfig),
           X_GLXCreatePbuffer);
    expect(dpy, "glXCreatePbuffer too large", glXCreatePbuffer(dpy, cfg, huge) == 0, BadAlloc, X_GLXCreatePbuffer);
    GLXPbuffer pb = glXCreatePbuffer(dpy, cfg, pattrs);
    expect(dpy, "glXCreatePbuffer", pb != 0, NONE, 0);
    glXDestroyPbuffer(dpy, pb);
    expect(dpy, "glXDestroyPbuffer", 1, NONE, 0);
    glXDestroyPbuffer(dpy, pb);
    expect(dpy, "glXDestroyPbuffer twice", 1, GLXERR(GLXBadPbuffer), X_GLXDestroyPbuffer);

    unsigned int v = 77;
    glXQueryDrawable(dpy, 0, GLX_WIDTH, &v);
    expect(dpy, "glXQueryDrawable None", v == 77, GLXERR(GLXBadDrawable), X_GLXGetDrawableAttributes);
    glXQueryDrawable(dpy, 0x1fffff0, GLX_WIDTH, &v);
    expect(dpy, "glXQueryDrawable unknown", v == 77, GLXERR(GLXBadDrawable), X_GLXGetDrawableAttributes);
    glXQueryDrawable(dpy, win, GLX_WIDTH, &v);
    expect(dpy, "glXQueryDrawable window", v == 32, NONE, 0);
    glXSwapBuffers(dpy, 0);
    expect(dpy, "glXSwapBuffers None", 1, GLXERR(GLXBadDrawable), X_GLXSwapBuffers);
    Window w3 = XCreateWindow(dpy, root, 0, 0, 16, 16, 0, vi->depth, InputOutput, vi->visual,
                              CWColormap | CWBorderPixel, &wa);
    glXSwapBuffers(dpy, w3);
    expect(dpy, "glXSwapBuffers window never made current", 1, GLXERR(GLXBadDrawable), X_GLXSwapBuffers);
    unsigned long mask = 0;
    glXGetSelectedEvent(dpy, 0x1fffff0, &mask);
    expect(dpy, "glXGetSelectedEvent unknown", 1, GLXERR(GLXBadDrawable), X_GLXGetDrawableAttributes);
    glXSelectEvent(dpy, 0x1fffff0, 0);
    expect(dpy, "glXSelectEvent unknown", 1, GLXERR(GLXBadDrawable), X_GLXChangeDrawableAttributes);

    glXDestroyContext(dpy, ctx);
    XFree(cfgs);
    XFree(vi);
    XCloseDisplay(dpy);
    printf("failures %d\n", failures);
    return failures ? 1 : 0;
}
