/* An EGL program built against the system's Khronos EGL headers: draws one scene (smooth
 * shaded, depth-tested, lit) through EGL in the mode given and writes the image read back
 * with glReadPixels to OUTDIR/MODE.rgba (u32 width, u32 height, RGBA rows bottom-up):
 *   pbuffer      X11 display (or the default one), a pbuffer surface
 *   surfaceless  EGL_MESA_platform_surfaceless, no surface at all (EGL_KHR_surfaceless_context),
 *                drawn into a framebuffer object
 *   device       EGL_EXT_platform_device's first device, a pbuffer
 *   window       EGL_KHR_platform_x11, an X window surface; after eglSwapBuffers the window
 *                is also read back with XGetImage (OUTDIR/window-x.rgba) and must equal it
 *   pixmap       EGL_KHR_platform_x11, a pixmap surface of an X pixmap (its config chosen
 *                with EGL_MATCH_NATIVE_PIXMAP); after eglWaitClient the pixmap is read back
 *                with XGetImage (OUTDIR/pixmap-x.rgba) and must equal the glReadPixels image
 *   osmesa       the same scene through libOSMesa.so.8 (dlopen), for the comparison
 * It runs unchanged on Mesa's libEGL, on softgl's libEGL.so.1 drop-in and through libglvnd's
 * libEGL.so.1 with softgl as the vendor; each step prints
 * "check NAME ok|FAIL ...", then "failures N". */
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <dlfcn.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define W 128
#define H 96

static int failures;
static void check(const char *name, int ok, const char *detail) {
    printf("check %s %s %s\n", name, ok ? "ok" : "FAIL", detail ? detail : "");
    if (!ok) failures++;
}
static void checkerr(const char *name, int ok) {
    char d[64];
    snprintf(d, sizeof d, "(eglGetError 0x%x)", ok ? 0x3000 : eglGetError());
    check(name, ok, d);
}

/* Which GL implementation draws: the harness checks it is softgl (or Mesa's llvmpipe). */
static void print_renderer(void) {
    const char *r = (const char *)glGetString(GL_RENDERER);
    printf("renderer %s\n", r ? r : "(null)");
}

static void scene(void) {
    static const GLfloat light_pos[] = {1.0f, 1.0f, 2.0f, 0.0f};
    static const GLfloat diffuse[] = {0.9f, 0.7f, 0.3f, 1.0f};
    glViewport(0, 0, W, H);
    glClearColor(0.1f, 0.2f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1, 1, -1, 1, -2, 2);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glShadeModel(GL_SMOOTH);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex3f(-0.9f, -0.8f, 0.5f);
    glColor3f(0, 1, 0); glVertex3f(0.7f, -0.6f, -0.5f);
    glColor3f(0, 0, 1); glVertex3f(-0.2f, 0.9f, 0.0f);
    glColor3f(1, 1, 0); glVertex3f(-0.7f, 0.6f, -0.3f);
    glColor3f(0, 1, 1); glVertex3f(0.9f, 0.5f, 0.3f);
    glColor3f(1, 0, 1); glVertex3f(0.1f, -0.9f, 0.2f);
    glEnd();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
    glBegin(GL_QUADS);
    glNormal3f(-0.5f, 0, 0.8f); glVertex3f(0.3f, 0.1f, -1.0f);
    glNormal3f(0.5f, 0, 0.8f);  glVertex3f(0.95f, 0.1f, -1.0f);
    glNormal3f(0.5f, 0.3f, 0.8f); glVertex3f(0.95f, 0.95f, -1.0f);
    glNormal3f(-0.5f, 0.3f, 0.8f); glVertex3f(0.3f, 0.95f, -1.0f);
    glEnd();
    glDisable(GL_LIGHTING);
    glFinish();
}

static void save(const char *dir, const char *name, const unsigned char *rgba) {
    char path[4096];
    snprintf(path, sizeof path, "%s/%s.rgba", dir, name);
    FILE *f = fopen(path, "wb");
    if (!f) { check("write image", 0, path); return; }
    uint32_t wh[2] = {W, H};
    fwrite(wh, 4, 2, f);
    fwrite(rgba, 4, W * H, f);
    fclose(f);
}

static void read_and_save(const char *dir, const char *name) {
    static unsigned char px[W * H * 4];
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, px);
    check("glReadPixels", glGetError() == GL_NO_ERROR, name);
    save(dir, name, px);
}

static EGLConfig choose(EGLDisplay d, EGLint surface_type) {
    const EGLint attrs[] = {EGL_SURFACE_TYPE, surface_type, EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8,
                            EGL_BLUE_SIZE, 8, EGL_DEPTH_SIZE, 24, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                            EGL_NONE};
    EGLConfig c = 0;
    EGLint n = 0;
    checkerr("eglChooseConfig", eglChooseConfig(d, attrs, &c, 1, &n) && n == 1);
    return c;
}

static EGLContext context(EGLDisplay d, EGLConfig c) {
    checkerr("eglBindAPI(EGL_OPENGL_API)", eglBindAPI(EGL_OPENGL_API));
    /* What the xscreensaver hacks ask for: OpenGL 1.3. */
    const EGLint attrs[] = {EGL_CONTEXT_MAJOR_VERSION, 1, EGL_CONTEXT_MINOR_VERSION, 3, EGL_NONE};
    EGLContext ctx = eglCreateContext(d, c, EGL_NO_CONTEXT, attrs);
    checkerr("eglCreateContext 1.3", ctx != EGL_NO_CONTEXT);
    return ctx;
}

static int offscreen(const char *dir, const char *mode, EGLDisplay d, int use_surface) {
    EGLint major = 0, minor = 0;
    checkerr("eglInitialize", eglInitialize(d, &major, &minor));
    check("EGL 1.4 or later", major == 1 && minor >= 4, NULL);
    EGLConfig c = choose(d, EGL_PBUFFER_BIT);
    EGLContext ctx = context(d, c);
    EGLSurface s = EGL_NO_SURFACE;
    if (use_surface) {
        const EGLint pattrs[] = {EGL_WIDTH, W, EGL_HEIGHT, H, EGL_NONE};
        s = eglCreatePbufferSurface(d, c, pattrs);
        checkerr("eglCreatePbufferSurface", s != EGL_NO_SURFACE);
        EGLint w = 0, h = 0;
        eglQuerySurface(d, s, EGL_WIDTH, &w);
        eglQuerySurface(d, s, EGL_HEIGHT, &h);
        check("pbuffer size", w == W && h == H, NULL);
    }
    checkerr("eglMakeCurrent", eglMakeCurrent(d, s, s, ctx));
    check("eglGetCurrentContext", eglGetCurrentContext() == ctx, NULL);
    check("eglGetCurrentSurface(EGL_DRAW)", eglGetCurrentSurface(EGL_DRAW) == s, NULL);
    const char *version = (const char *)glGetString(GL_VERSION);
    check("GL_VERSION", version && version[0] >= '1', version);
    GLuint fb = 0, rb[2] = {0, 0};
    if (!use_surface) {
        void (*gen_fb)(GLsizei, GLuint *) = (void (*)(GLsizei, GLuint *))eglGetProcAddress("glGenFramebuffersEXT");
        void (*bind_fb)(GLenum, GLuint) = (void (*)(GLenum, GLuint))eglGetProcAddress("glBindFramebufferEXT");
        void (*gen_rb)(GLsizei, GLuint *) = (void (*)(GLsizei, GLuint *))eglGetProcAddress("glGenRenderbuffersEXT");
        void (*bind_rb)(GLenum, GLuint) = (void (*)(GLenum, GLuint))eglGetProcAddress("glBindRenderbufferEXT");
        void (*storage)(GLenum, GLenum, GLsizei, GLsizei) =
            (void (*)(GLenum, GLenum, GLsizei, GLsizei))eglGetProcAddress("glRenderbufferStorageEXT");
        void (*attach)(GLenum, GLenum, GLenum, GLuint) =
            (void (*)(GLenum, GLenum, GLenum, GLuint))eglGetProcAddress("glFramebufferRenderbufferEXT");
        GLenum (*status)(GLenum) = (GLenum(*)(GLenum))eglGetProcAddress("glCheckFramebufferStatusEXT");
        check("eglGetProcAddress(framebuffer objects)", gen_fb && bind_fb && gen_rb && bind_rb && storage && attach && status, NULL);
        if (!(gen_fb && bind_fb && gen_rb && bind_rb && storage && attach && status)) return 1;
        gen_fb(1, &fb);
        bind_fb(0x8D40 /* GL_FRAMEBUFFER_EXT */, fb);
        gen_rb(2, rb);
        bind_rb(0x8D41, rb[0]);
        storage(0x8D41, GL_RGBA8, W, H);
        attach(0x8D40, 0x8CE0 /* COLOR_ATTACHMENT0 */, 0x8D41, rb[0]);
        bind_rb(0x8D41, rb[1]);
        storage(0x8D41, GL_DEPTH_COMPONENT24, W, H);
        attach(0x8D40, 0x8D00 /* DEPTH_ATTACHMENT */, 0x8D41, rb[1]);
        check("framebuffer complete", status(0x8D40) == 0x8CD5, NULL);
    }
    print_renderer();
    scene();
    read_and_save(dir, mode);
    if (use_surface) checkerr("eglSwapBuffers(pbuffer)", eglSwapBuffers(d, s));
    checkerr("eglMakeCurrent(release)", eglMakeCurrent(d, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT));
    if (s != EGL_NO_SURFACE) checkerr("eglDestroySurface", eglDestroySurface(d, s));
    checkerr("eglDestroyContext", eglDestroyContext(d, ctx));
    checkerr("eglTerminate", eglTerminate(d));
    return 0;
}

static void save_x(const char *dir, const char *name, Display *x, Drawable dr);

static int window(const char *dir) {
    Display *x = XOpenDisplay(NULL);
    if (!x) { check("XOpenDisplay", 0, NULL); return 1; }
    EGLDisplay d = eglGetPlatformDisplay(EGL_PLATFORM_X11_KHR, x, NULL);
    checkerr("eglGetPlatformDisplay(X11)", d != EGL_NO_DISPLAY);
    EGLint major, minor;
    checkerr("eglInitialize", eglInitialize(d, &major, &minor));
    {
        /* Multisample configs: asked for, they have sample buffers; not asked for, the
         * first config has none (EGL 1.5 3.4.1.2 sorts fewer samples first). */
        const EGLint ms[] = {EGL_SURFACE_TYPE, EGL_WINDOW_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                             EGL_SAMPLE_BUFFERS, 1, EGL_SAMPLES, 4, EGL_NONE};
        const EGLint plain[] = {EGL_SURFACE_TYPE, EGL_WINDOW_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
        EGLConfig mc, pc;
        EGLint nm = 0, np = 0, sb = 0, ns = 0, psb = -1;
        if (eglChooseConfig(d, ms, &mc, 1, &nm) && nm == 1) {
            eglGetConfigAttrib(d, mc, EGL_SAMPLE_BUFFERS, &sb);
            eglGetConfigAttrib(d, mc, EGL_SAMPLES, &ns);
        }
        if (eglChooseConfig(d, plain, &pc, 1, &np) && np == 1)
            eglGetConfigAttrib(d, pc, EGL_SAMPLE_BUFFERS, &psb);
        char detail[96];
        snprintf(detail, sizeof detail, "(sample buffers %d, samples %d; unasked %d)", sb, ns, psb);
        check("multisample configs", nm == 1 && sb == 1 && ns >= 4 && psb == 0, detail);
    }
    EGLConfig c = choose(d, EGL_WINDOW_BIT);
    EGLint vid = 0;
    checkerr("EGL_NATIVE_VISUAL_ID", eglGetConfigAttrib(d, c, EGL_NATIVE_VISUAL_ID, &vid) && vid != 0);
    XVisualInfo t, *vi;
    int n = 0;
    t.visualid = vid;
    vi = XGetVisualInfo(x, VisualIDMask, &t, &n);
    check("the config's visual", vi && n == 1, NULL);
    if (!vi) return 1;
    XSetWindowAttributes wa;
    memset(&wa, 0, sizeof wa);
    wa.colormap = XCreateColormap(x, RootWindow(x, vi->screen), vi->visual, AllocNone);
    wa.border_pixel = 0;
    Window win = XCreateWindow(x, RootWindow(x, vi->screen), 0, 0, W, H, 0, vi->depth, InputOutput,
                               vi->visual, CWColormap | CWBorderPixel, &wa);
    XMapWindow(x, win);
    XSync(x, False);
    EGLSurface s = eglCreatePlatformWindowSurface(d, c, &win, NULL);
    checkerr("eglCreatePlatformWindowSurface", s != EGL_NO_SURFACE);
    EGLContext ctx = context(d, c);
    checkerr("eglMakeCurrent(window)", eglMakeCurrent(d, s, s, ctx));
    EGLint rb = 0;
    eglQueryContext(d, ctx, EGL_RENDER_BUFFER, &rb);
    check("context renders into the back buffer", rb == EGL_BACK_BUFFER, NULL);
    eglSwapInterval(d, 0);
    print_renderer();
    scene();
    read_and_save(dir, "window");
    /* eglCopyBuffers (3.9.2) into a pixmap of the window's depth, before the swap (after it
     * the back buffer is undefined: EGL_BUFFER_DESTROYED). */
    Pixmap pm = XCreatePixmap(x, win, W, H, (unsigned)vi->depth);
    XSync(x, False);
    checkerr("eglCopyBuffers", eglCopyBuffers(d, s, (EGLNativePixmapType)pm));
    XSync(x, False);
    save_x(dir, "copy-x", x, pm);
    XFreePixmap(x, pm);
    checkerr("eglSwapBuffers", eglSwapBuffers(d, s));
    XSync(x, False);
    XImage *img = XGetImage(x, win, 0, 0, W, H, AllPlanes, ZPixmap);
    check("XGetImage", img != NULL, NULL);
    if (img) {
        static unsigned char px[W * H * 4];
        for (int y = 0; y < H; y++)
            for (int i = 0; i < W; i++) {
                unsigned long p = XGetPixel(img, i, y);
                unsigned char *o = px + ((H - 1 - y) * W + i) * 4; /* bottom-up, as glReadPixels */
                o[0] = (p & img->red_mask) >> __builtin_ctzl(img->red_mask);
                o[1] = (p & img->green_mask) >> __builtin_ctzl(img->green_mask);
                o[2] = (p & img->blue_mask) >> __builtin_ctzl(img->blue_mask);
                o[3] = 255;
            }
        save(dir, "window-x", px);
        XDestroyImage(img);
    }
    checkerr("eglMakeCurrent(release)", eglMakeCurrent(d, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT));
    checkerr("eglDestroySurface", eglDestroySurface(d, s));
    checkerr("eglDestroyContext", eglDestroyContext(d, ctx));
    checkerr("eglTerminate", eglTerminate(d));
    XFree(vi);
    XDestroyWindow(x, win);
    XCloseDisplay(x);
    return 0;
}

/* An X image of the scene's size as RGBA rows bottom-up (as glReadPixels gives them). */
static void save_x(const char *dir, const char *name, Display *x, Drawable dr) {
    XImage *img = XGetImage(x, dr, 0, 0, W, H, AllPlanes, ZPixmap);
    check("XGetImage", img != NULL, NULL);
    if (!img) return;
    /* A pixmap has no visual, so XGetImage leaves the masks 0: the default visual's apply
     * (the pixmap has its depth). */
    Visual *v = DefaultVisual(x, DefaultScreen(x));
    unsigned long rm = img->red_mask ? img->red_mask : v->red_mask;
    unsigned long gm = img->green_mask ? img->green_mask : v->green_mask;
    unsigned long bm = img->blue_mask ? img->blue_mask : v->blue_mask;
    static unsigned char px[W * H * 4];
    for (int y = 0; y < H; y++)
        for (int i = 0; i < W; i++) {
            unsigned long p = XGetPixel(img, i, y);
            unsigned char *o = px + ((H - 1 - y) * W + i) * 4;
            o[0] = (p & rm) >> __builtin_ctzl(rm);
            o[1] = (p & gm) >> __builtin_ctzl(gm);
            o[2] = (p & bm) >> __builtin_ctzl(bm);
            o[3] = 255;
        }
    save(dir, name, px);
    XDestroyImage(img);
}

static int pixmap(const char *dir) {
    Display *x = XOpenDisplay(NULL);
    if (!x) { check("XOpenDisplay", 0, NULL); return 1; }
    EGLDisplay d = eglGetPlatformDisplay(EGL_PLATFORM_X11_KHR, x, NULL);
    checkerr("eglGetPlatformDisplay(X11)", d != EGL_NO_DISPLAY);
    EGLint major, minor;
    checkerr("eglInitialize", eglInitialize(d, &major, &minor));
    int depth = DefaultDepth(x, DefaultScreen(x));
    Pixmap pm = XCreatePixmap(x, DefaultRootWindow(x), W, H, (unsigned)depth);
    XSync(x, False);
    const EGLint attrs[] = {EGL_SURFACE_TYPE, EGL_PIXMAP_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_DEPTH_SIZE, 24,
                            EGL_MATCH_NATIVE_PIXMAP, (EGLint)pm, EGL_NONE};
    EGLConfig c = 0;
    EGLint n = 0;
    checkerr("eglChooseConfig(EGL_MATCH_NATIVE_PIXMAP)", eglChooseConfig(d, attrs, &c, 1, &n) && n == 1);
    EGLint st = 0, bufsize = 0;
    eglGetConfigAttrib(d, c, EGL_SURFACE_TYPE, &st);
    eglGetConfigAttrib(d, c, EGL_BUFFER_SIZE, &bufsize);
    check("the config has EGL_PIXMAP_BIT", (st & EGL_PIXMAP_BIT) != 0, NULL);
    check("the config's buffer size fits the pixmap's depth", bufsize == depth || bufsize == 32, NULL);
    EGLSurface s = eglCreatePixmapSurface(d, c, (EGLNativePixmapType)pm, NULL);
    checkerr("eglCreatePixmapSurface", s != EGL_NO_SURFACE);
    EGLint rb = 0, w = 0, h = 0;
    eglQuerySurface(d, s, EGL_RENDER_BUFFER, &rb);
    eglQuerySurface(d, s, EGL_WIDTH, &w);
    eglQuerySurface(d, s, EGL_HEIGHT, &h);
    check("pixmap surface: EGL_SINGLE_BUFFER", rb == EGL_SINGLE_BUFFER, NULL);
    check("pixmap surface size", w == W && h == H, NULL);
    EGLContext ctx = context(d, c);
    checkerr("eglMakeCurrent(pixmap)", eglMakeCurrent(d, s, s, ctx));
    print_renderer();
    scene();
    read_and_save(dir, "pixmap");
    checkerr("eglWaitClient", eglWaitClient());
    checkerr("eglSwapBuffers(pixmap) has no effect", eglSwapBuffers(d, s));
    XSync(x, False);
    save_x(dir, "pixmap-x", x, pm);
    checkerr("eglMakeCurrent(release)", eglMakeCurrent(d, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT));
    checkerr("eglDestroySurface", eglDestroySurface(d, s));
    checkerr("eglDestroyContext", eglDestroyContext(d, ctx));
    checkerr("eglTerminate", eglTerminate(d));
    XFreePixmap(x, pm);
    XCloseDisplay(x);
    return 0;
}

static int osmesa(const char *dir) {
    void *lib = dlopen("libOSMesa.so.8", RTLD_NOW | RTLD_GLOBAL);
    if (!lib) { check("dlopen libOSMesa.so.8", 0, dlerror()); return 1; }
    void *(*create)(GLenum, GLint, GLint, GLint, void *) = (void *(*)(GLenum, GLint, GLint, GLint, void *))dlsym(lib, "OSMesaCreateContextExt");
    GLboolean (*make)(void *, void *, GLenum, GLsizei, GLsizei) = (GLboolean(*)(void *, void *, GLenum, GLsizei, GLsizei))dlsym(lib, "OSMesaMakeCurrent");
    static unsigned char buf[W * H * 4];
    void *c = create ? create(GL_RGBA, 24, 8, 16, NULL) : NULL;
    check("OSMesa context", c && make && make(c, buf, GL_UNSIGNED_BYTE, W, H), NULL);
    if (!c) return 1;
    scene();
    read_and_save(dir, "osmesa");
    return 0;
}

int main(int argc, char **argv) {
    if (argc < 3) { fprintf(stderr, "usage: egl_draw OUTDIR MODE\n"); return 2; }
    const char *dir = argv[1], *mode = argv[2];
    if (!strcmp(mode, "pbuffer")) {
        Display *x = XOpenDisplay(NULL);
        EGLDisplay d = x ? eglGetDisplay((EGLNativeDisplayType)x) : eglGetDisplay(EGL_DEFAULT_DISPLAY);
        checkerr("eglGetDisplay", d != EGL_NO_DISPLAY);
        offscreen(dir, mode, d, 1);
    } else if (!strcmp(mode, "surfaceless")) {
        const char *ext = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
        check("EGL_MESA_platform_surfaceless listed", ext && strstr(ext, "EGL_MESA_platform_surfaceless"), NULL);
        EGLDisplay d = eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, NULL);
        checkerr("eglGetPlatformDisplay(surfaceless)", d != EGL_NO_DISPLAY);
        offscreen(dir, mode, d, 0);
    } else if (!strcmp(mode, "device")) {
        PFNEGLQUERYDEVICESEXTPROC query = (PFNEGLQUERYDEVICESEXTPROC)eglGetProcAddress("eglQueryDevicesEXT");
        EGLDeviceEXT dev[8];
        EGLint n = 0;
        checkerr("eglQueryDevicesEXT", query && query(8, dev, &n) && n >= 1);
        /* Mesa lists its software device last. */
        EGLDisplay d = eglGetPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, n ? dev[n - 1] : NULL, NULL);
        checkerr("eglGetPlatformDisplay(device)", d != EGL_NO_DISPLAY);
        offscreen(dir, mode, d, 1);
    } else if (!strcmp(mode, "window")) {
        window(dir);
    } else if (!strcmp(mode, "pixmap")) {
        pixmap(dir);
    } else if (!strcmp(mode, "osmesa")) {
        osmesa(dir);
    } else {
        fprintf(stderr, "unknown mode %s\n", mode);
        return 2;
    }
    printf("failures %d\n", failures);
    return failures != 0;
}
