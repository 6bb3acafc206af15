/* A GLX program as distributions build them: linked with -lGL -lX11 (on Debian,
 * libglvnd's libGL.so.1), nothing of softgl's but its Khronos headers. tests/glx.rs runs it through
 * libglvnd with softgl selected as the GLX vendor (__GLX_VENDOR_LIBRARY_NAME=softgl,
 * libGLX_softgl.so.0 on LD_LIBRARY_PATH), with softgl's libGL.so.1 drop-in, and on Mesa.
 * It draws one scene into a double-buffered window (glXChooseVisual / glXCreateContext /
 * glXMakeCurrent / glXSwapBuffers, read back with XGetImage), into a glXCreateWindow window
 * made current with glXMakeContextCurrent by a glXCreateContextAttribsARB context, and into
 * a pbuffer (glReadPixels); calls GLX_MESA_query_renderer through glXGetProcAddress (the
 * functions libglvnd dispatches through the vendor's stubs); and, built with -DGL2_IMPORT
 * and -Wl,-z,now, imports a GL 2.0 name it never calls (as Debian's xscreensaver hacks do).
 * Prints "check NAME ok|FAIL" lines, "renderer NAME" and "failures N"; writes
 * OUTDIR/{window,glxwindow,pbuffer}.rgb (u32 width, u32 height, RGB rows top-down). */
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/glx.h>
#include <GL/glxext.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { W = 96, H = 72 };

static const char *outdir;
static int failures;

static void check(const char *name, int ok) {
    printf("check %s %s\n", name, ok ? "ok" : "FAIL");
    if (!ok) failures++;
}

static void draw(void) {
    glViewport(0, 0, W, H);
    glClearColor(0.1f, 0.2f, 0.3f, 1.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -0.75, 0.75, 1, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0, 0, -3);
    glRotatef(25, 1, 1, 0);
    glShadeModel(GL_SMOOTH);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex3f(-1, -1, 0);
    glColor3f(0, 1, 0); glVertex3f(1, -1, 0.5f);
    glColor3f(0, 0, 1); glVertex3f(0, 1, -0.5f);
    glColor3f(1, 1, 0); glVertex3f(-1, 0.8f, 0.3f);
    glColor3f(0, 1, 1); glVertex3f(1, 0.6f, -0.3f);
    glColor3f(1, 0, 1); glVertex3f(0, -0.9f, 0.2f);
    glEnd();
    glDisable(GL_DEPTH_TEST);
}

static void save(const char *name, const unsigned char *rgb) {
    char path[4096];
    snprintf(path, sizeof path, "%s/%s.rgb", outdir, name);
    FILE *f = fopen(path, "wb");
    if (!f) { perror(path); exit(2); }
    uint32_t wh[2] = {W, H};
    fwrite(wh, 4, 2, f);
    fwrite(rgb, 1, W * H * 3, f);
    fclose(f);
}

/* The window's pixels through XGetImage, top-down RGB. */
static void save_window(Display *dpy, Window win, const char *name) {
    static unsigned char rgb[W * H * 3];
    XImage *img = XGetImage(dpy, win, 0, 0, W, H, AllPlanes, ZPixmap);
    if (!img) { check("XGetImage", 0); return; }
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            unsigned long p = XGetPixel(img, x, y);
            unsigned char *o = rgb + (y * W + x) * 3;
            o[0] = (p >> 16) & 255; o[1] = (p >> 8) & 255; o[2] = p & 255;
        }
    XDestroyImage(img);
    save(name, rgb);
}

/* glReadPixels of the current draw buffer, flipped to top-down. */
static void save_read(const char *name) {
    static unsigned char up[W * H * 3], rgb[W * H * 3];
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, W, H, GL_RGB, GL_UNSIGNED_BYTE, up);
    for (int y = 0; y < H; y++) memcpy(rgb + y * W * 3, up + (H - 1 - y) * W * 3, W * 3);
    save(name, rgb);
}

static Window make_window(Display *dpy, XVisualInfo *vi) {
    XSetWindowAttributes a;
    memset(&a, 0, sizeof a);
    a.colormap = XCreateColormap(dpy, RootWindow(dpy, vi->screen), vi->visual, AllocNone);
    a.event_mask = ExposureMask | StructureNotifyMask;
    Window w = XCreateWindow(dpy, RootWindow(dpy, vi->screen), 0, 0, W, H, 0, vi->depth, InputOutput, vi->visual,
                             CWColormap | CWEventMask, &a);
    XMapWindow(dpy, w);
    XEvent ev;
    do XNextEvent(dpy, &ev); while (ev.type != MapNotify || ev.xmap.window != w);
    return w;
}

int main(int argc, char **argv) {
    if (argc < 2) { fprintf(stderr, "usage: %s OUTDIR\n", argv[0]); return 2; }
    outdir = argv[1];
#ifdef GL2_IMPORT
    /* Never true: the reference makes the dynamic loader bind glCreateShader at load time. */
    if (argc > 99) glCreateShader(GL_VERTEX_SHADER);
#endif
    Display *dpy = XOpenDisplay(NULL);
    if (!dpy) { fprintf(stderr, "no X display\n"); return 2; }
    int scr = DefaultScreen(dpy);

    /* 1. glXChooseVisual, glXCreateContext, glXSwapBuffers. */
    int attrs[] = {GLX_RGBA, GLX_DOUBLEBUFFER, GLX_RED_SIZE, 8, GLX_GREEN_SIZE, 8, GLX_BLUE_SIZE, 8,
                   GLX_DEPTH_SIZE, 24, None};
    XVisualInfo *vi = glXChooseVisual(dpy, scr, attrs);
    check("glXChooseVisual", vi != NULL);
    if (!vi) return 1;
    Window win = make_window(dpy, vi);
    GLXContext ctx = glXCreateContext(dpy, vi, NULL, True);
    check("glXCreateContext", ctx != NULL);
    check("glXMakeCurrent", ctx && glXMakeCurrent(dpy, win, ctx));
    check("glXGetCurrentContext", glXGetCurrentContext() == ctx);
    check("glXGetCurrentDrawable", glXGetCurrentDrawable() == win);
    const char *renderer = (const char *)glGetString(GL_RENDERER);
    printf("renderer %s\n", renderer ? renderer : "(null)");
    check("glGetString(GL_VERSION)", glGetString(GL_VERSION) != NULL);
    draw();
    glXSwapBuffers(dpy, win);
    glFinish();
    check("no GL error", glGetError() == GL_NO_ERROR);
    save_window(dpy, win, "window");

    /* 2. GLX_MESA_query_renderer through glXGetProcAddress. */
    PFNGLXQUERYCURRENTRENDERERSTRINGMESAPROC cur_string =
        (PFNGLXQUERYCURRENTRENDERERSTRINGMESAPROC)glXGetProcAddress((const GLubyte *)"glXQueryCurrentRendererStringMESA");
    PFNGLXQUERYCURRENTRENDERERINTEGERMESAPROC cur_int =
        (PFNGLXQUERYCURRENTRENDERERINTEGERMESAPROC)glXGetProcAddress((const GLubyte *)"glXQueryCurrentRendererIntegerMESA");
    PFNGLXQUERYRENDERERINTEGERMESAPROC scr_int =
        (PFNGLXQUERYRENDERERINTEGERMESAPROC)glXGetProcAddress((const GLubyte *)"glXQueryRendererIntegerMESA");
    PFNGLXQUERYRENDERERSTRINGMESAPROC scr_string =
        (PFNGLXQUERYRENDERERSTRINGMESAPROC)glXGetProcAddress((const GLubyte *)"glXQueryRendererStringMESA");
    check("query_renderer functions found", cur_string && cur_int && scr_int && scr_string);
    if (cur_string && cur_int && scr_int && scr_string) {
        const char *dev = cur_string(GLX_RENDERER_DEVICE_ID_MESA);
        check("current renderer device = GL_RENDERER", dev && renderer && strcmp(dev, renderer) == 0);
        unsigned v[3] = {0, 0, 0}, w[3] = {9, 9, 9};
        check("current renderer version", cur_int(GLX_RENDERER_VERSION_MESA, v));
        check("screen renderer version = current", scr_int(dpy, scr, 0, GLX_RENDERER_VERSION_MESA, w) &&
                                                       memcmp(v, w, sizeof v) == 0);
        const char *vendor = scr_string(dpy, scr, 0, GLX_RENDERER_VENDOR_ID_MESA);
        check("screen renderer vendor = GL_VENDOR", vendor && strcmp(vendor, (const char *)glGetString(GL_VENDOR)) == 0);
        check("bad renderer: False", !scr_int(dpy, scr, 7, GLX_RENDERER_VERSION_MESA, w));
    }

    /* 3. glXCreateContextAttribsARB + glXCreateWindow + glXMakeContextCurrent. */
    int fbattrs[] = {GLX_RENDER_TYPE, GLX_RGBA_BIT, GLX_DRAWABLE_TYPE, GLX_WINDOW_BIT | GLX_PBUFFER_BIT,
                     GLX_DOUBLEBUFFER, True, GLX_RED_SIZE, 8, GLX_DEPTH_SIZE, 24, None};
    int n = 0;
    GLXFBConfig *cfgs = glXChooseFBConfig(dpy, scr, fbattrs, &n);
    check("glXChooseFBConfig", cfgs && n > 0);
    PFNGLXCREATECONTEXTATTRIBSARBPROC create_attribs =
        (PFNGLXCREATECONTEXTATTRIBSARBPROC)glXGetProcAddress((const GLubyte *)"glXCreateContextAttribsARB");
    check("glXCreateContextAttribsARB found", create_attribs != NULL);
    if (cfgs && n > 0 && create_attribs) {
        int cattrs[] = {GLX_CONTEXT_MAJOR_VERSION_ARB, 1, GLX_CONTEXT_MINOR_VERSION_ARB, 3, None};
        GLXContext ctx2 = create_attribs(dpy, cfgs[0], ctx, True, cattrs);
        check("glXCreateContextAttribsARB", ctx2 != NULL);
        XVisualInfo *vi2 = glXGetVisualFromFBConfig(dpy, cfgs[0]);
        check("glXGetVisualFromFBConfig", vi2 != NULL);
        if (ctx2 && vi2) {
            Window xw = make_window(dpy, vi2);
            GLXWindow gw = glXCreateWindow(dpy, cfgs[0], xw, NULL);
            check("glXCreateWindow", gw != None);
            check("glXMakeContextCurrent", glXMakeContextCurrent(dpy, gw, gw, ctx2));
            check("current context is the new one", glXGetCurrentContext() == ctx2);
            GLint rb = -1;
            glGetIntegerv(GL_CONTEXT_RELEASE_BEHAVIOR, &rb);
            check("GL_CONTEXT_RELEASE_BEHAVIOR defaults to FLUSH", rb == GL_CONTEXT_RELEASE_BEHAVIOR_FLUSH);
            const char *glx_ext = glXQueryExtensionsString(dpy, scr);
            const char *gl_ext = (const char *)glGetString(GL_EXTENSIONS);
            check("GLX_ARB_context_flush_control and GL_KHR_context_flush_control listed",
                  glx_ext && strstr(glx_ext, "GLX_ARB_context_flush_control") && gl_ext &&
                      strstr(gl_ext, "GL_KHR_context_flush_control"));
            unsigned int width = 0;
            glXQueryDrawable(dpy, gw, GLX_WIDTH, &width);
            check("glXQueryDrawable width", width == W);
            draw();
            glXSwapBuffers(dpy, gw);
            glFinish();
            save_window(dpy, xw, "glxwindow");

            /* 4. A pbuffer, read back with glReadPixels. */
            int pattrs[] = {GLX_PBUFFER_WIDTH, W, GLX_PBUFFER_HEIGHT, H, None};
            GLXPbuffer pb = glXCreatePbuffer(dpy, cfgs[0], pattrs);
            check("glXCreatePbuffer", pb != None);
            check("glXMakeContextCurrent(pbuffer)", pb && glXMakeContextCurrent(dpy, pb, pb, ctx2));
            draw();
            glFinish();
            save_read("pbuffer");
            check("no GL error (pbuffer)", glGetError() == GL_NO_ERROR);
            glXMakeContextCurrent(dpy, None, None, NULL);
            check("released", glXGetCurrentContext() == NULL);
            if (pb) glXDestroyPbuffer(dpy, pb);
            glXDestroyWindow(dpy, gw);
            XDestroyWindow(dpy, xw);
            glXDestroyContext(dpy, ctx2);
            /* A context that is not flushed when released reports GL_NONE. */
            int nattrs[] = {GLX_CONTEXT_RELEASE_BEHAVIOR_ARB, GLX_CONTEXT_RELEASE_BEHAVIOR_NONE_ARB, None};
            GLXContext ctx3 = create_attribs(dpy, cfgs[0], NULL, True, nattrs);
            check("GLX_CONTEXT_RELEASE_BEHAVIOR_NONE_ARB context", ctx3 != NULL);
            if (ctx3 && glXMakeCurrent(dpy, win, ctx3)) {
                rb = -1;
                glGetIntegerv(GL_CONTEXT_RELEASE_BEHAVIOR, &rb);
                check("GL_CONTEXT_RELEASE_BEHAVIOR NONE", rb == GL_NONE);
                glXMakeCurrent(dpy, None, NULL);
            }
            if (ctx3) glXDestroyContext(dpy, ctx3);
        }
        if (vi2) XFree(vi2);
    }
    if (cfgs) XFree(cfgs);
    glXMakeCurrent(dpy, None, NULL);
    glXDestroyContext(dpy, ctx);
    XDestroyWindow(dpy, win);
    XFree(vi);
    XCloseDisplay(dpy);
    printf("failures %d\n", failures);
    return failures != 0;
}
