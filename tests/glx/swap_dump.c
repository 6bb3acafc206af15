/* LD_PRELOAD shim for the GLX tests: reads the window back from the X server with XGetImage
 * at the program's first glXSwapBuffers (or, for single-buffered programs, its first glFlush
 * with a window current) once the window is viewable, writes it to $DUMP_PPM as a P6 image (rows top-down) and exits,
 * so an unmodified freeglut program that never returns from glutMainLoop can be captured. */
#define _GNU_SOURCE
#include <GL/glx.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>

/* Whether the window is viewable now: a frame presented before that is not kept by the
 * server, so only frames presented to a viewable window are read (freeglut redraws on the
 * window's first Expose). */
static int viewable(Display *dpy, GLXDrawable d) {
    XWindowAttributes wa;
    XSync(dpy, False);
    return XGetWindowAttributes(dpy, d, &wa) && wa.map_state == IsViewable;
}

static void dump(Display *dpy, GLXDrawable d) {
    Window root;
    int x, y;
    unsigned w, h, bw, depth;
    XSync(dpy, False);
    if (!XGetGeometry(dpy, d, &root, &x, &y, &w, &h, &bw, &depth)) exit(3);
    XImage *img = XGetImage(dpy, d, 0, 0, w, h, AllPlanes, ZPixmap);
    if (!img) exit(4);
    const char *path = getenv("DUMP_PPM");
    FILE *f = fopen(path ? path : "dump.ppm", "wb");
    if (!f) exit(5);
    fprintf(f, "P6\n%u %u\n255\n", w, h);
    for (unsigned j = 0; j < h; j++)
        for (unsigned i = 0; i < w; i++) {
            unsigned long p = XGetPixel(img, (int)i, (int)j);
            unsigned char rgb[3] = {(unsigned char)((p & img->red_mask) >> 16), (unsigned char)((p & img->green_mask) >> 8),
                                    (unsigned char)(p & img->blue_mask)};
            fwrite(rgb, 1, 3, f);
        }
    fclose(f);
    XDestroyImage(img);
    exit(0);
}

void glXSwapBuffers(Display *dpy, GLXDrawable d) {
    void (*real)(Display *, GLXDrawable) = (void (*)(Display *, GLXDrawable))dlsym(RTLD_NEXT, "glXSwapBuffers");
    int was = viewable(dpy, d);
    real(dpy, d);
    if (was) dump(dpy, d);
}

/* Whether the current context renders double-buffered (freeglut calls glFlush before
 * glXSwapBuffers, when a double-buffered frame is not presented yet). */
static int double_buffered(Display *dpy) {
    int id = 0, n = 0, db = 0;
    if (glXQueryContext(dpy, glXGetCurrentContext(), GLX_FBCONFIG_ID, &id) != Success) return 1;
    int attrs[] = {GLX_FBCONFIG_ID, id, None};
    GLXFBConfig *c = glXChooseFBConfig(dpy, DefaultScreen(dpy), attrs, &n);
    if (!c || n < 1) return 1;
    glXGetFBConfigAttrib(dpy, c[0], GLX_DOUBLEBUFFER, &db);
    XFree(c);
    return db;
}

void glFlush(void) {
    void (*real)(void) = (void (*)(void))dlsym(RTLD_NEXT, "glFlush");
    Display *dpy = glXGetCurrentDisplay();
    GLXDrawable d = glXGetCurrentDrawable();
    int was = dpy && d && !double_buffered(dpy) && viewable(dpy, d);
    real();
    if (was) dump(dpy, d);
}
