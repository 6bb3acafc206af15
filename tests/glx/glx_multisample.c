/* A window of a multisample GLX config (GLX_ARB_multisample; GL 1.3's 3.2.1 and 4.3.2).
 * Checked, with expected values worked out independently of the library:
 *  - glXChooseFBConfig with GLX_SAMPLE_BUFFERS 1 gives configs with sample buffers, fewest
 *    samples first; without it the first config has none (GLX 1.4 table 3.5's order);
 *    glXChooseVisual with GLX_SAMPLES_ARB gives a visual whose glXGetConfig says so;
 *  - GL_SAMPLE_BUFFERS / GL_SAMPLES in a context current on the window;
 *  - a triangle read back with glReadPixels: every pixel is the resolve of the samples the
 *    triangle covers at the 4x positions (0.375,0.125) (0.875,0.375) (0.125,0.625)
 *    (0.625,0.875) (y up; llvmpipe's), computed here in double from the vertices snapped to
 *    1/256 pixel: k of 4 covered samples of white read (2*255*k + 4) / 8 (0, 64, 128, 191,
 *    255). Pixels with a sample within 1e-6 of an edge are left out (the tie rule decides);
 *  - glXSwapBuffers shows the resolved image (XGetImage equals glReadPixels), and the front
 *    buffer reads it afterwards;
 *  - with GL_MULTISAMPLE disabled every pixel is all or nothing;
 *  - glCopyPixels copies resolved colors (a copy of an edge region reads back the same);
 *  - glAccum(GL_LOAD, 1), glAccum(GL_RETURN, 0.5) halves the resolved colors (+-1).
 * Writes the window image (after the first swap) to ARGV[1] as a binary PPM.
 * Prints "check NAME ok|FAIL ..." lines and "failures N". Runs on Mesa's GLX too. */
#include <GL/glx.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifndef GLX_SAMPLE_BUFFERS_ARB
#define GLX_SAMPLE_BUFFERS_ARB 100000
#define GLX_SAMPLES_ARB 100001
#endif
#ifndef GL_MULTISAMPLE
#define GL_MULTISAMPLE 0x809D
#define GL_SAMPLE_BUFFERS 0x80A8
#define GL_SAMPLES 0x80A9
#endif

#define W 64
#define H 48

static int failures;

static void check(const char *name, int ok, const char *detail) {
    printf("check %s %s %s\n", name, ok ? "ok" : "FAIL", detail ? detail : "");
    if (!ok) failures++;
}

static int shift_of(unsigned long mask) {
    int s = 0;
    while (mask && !(mask & 1)) { mask >>= 1; s++; }
    return s;
}

static const double SX[4] = {0.375, 0.875, 0.125, 0.625};
static const double SY[4] = {0.125, 0.375, 0.625, 0.875};
/* Window coordinates of the triangle (ortho projection, one unit per pixel). */
static const double TRI[3][2] = {{3.3, 2.7}, {60.45, 17.2}, {21.9, 45.35}};

static double snap(double v) { return floor(v * 256.0 + 0.5) / 256.0; }

/* Covered samples of pixel (x, y), or -1 if a sample lies on an edge. */
static int covered(int x, int y) {
    double v[3][2];
    for (int i = 0; i < 3; i++) { v[i][0] = snap(TRI[i][0]); v[i][1] = snap(TRI[i][1]); }
    int k = 0;
    for (int s = 0; s < 4; s++) {
        double px = x + SX[s], py = y + SY[s];
        int inside = 1;
        for (int e = 0; e < 3; e++) {
            const double *a = v[e], *b = v[(e + 1) % 3];
            double f = (b[0] - a[0]) * (py - a[1]) - (b[1] - a[1]) * (px - a[0]);
            double len = hypot(b[0] - a[0], b[1] - a[1]);
            if (fabs(f) / len < 1e-6) return -1;
            if (f < 0) inside = 0; /* counter-clockwise triangle: inside is left of each edge */
        }
        k += inside;
    }
    return k;
}

static void draw_triangle(void) {
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1, 1, 1);
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 3; i++) glVertex2d(TRI[i][0], TRI[i][1]);
    glEnd();
}

static void read_red(unsigned char *out) {
    static unsigned char rgba[W * H * 4];
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    for (int i = 0; i < W * H; i++) out[i] = rgba[i * 4];
}

int main(int argc, char **argv) {
    Display *dpy = XOpenDisplay(NULL);
    if (!dpy) { printf("no display\n"); return 1; }
    int scr = DefaultScreen(dpy);
    char msg[256];

    const char *ext = glXQueryExtensionsString(dpy, scr);
    check("GLX_ARB_multisample listed", ext && strstr(ext, "GLX_ARB_multisample") != NULL, NULL);

    int ms_attrs[] = {GLX_RENDER_TYPE, GLX_RGBA_BIT, GLX_DRAWABLE_TYPE, GLX_WINDOW_BIT, GLX_DOUBLEBUFFER, True,
                      GLX_RED_SIZE, 8, GLX_GREEN_SIZE, 8, GLX_BLUE_SIZE, 8, GLX_DEPTH_SIZE, 24,
                      GLX_SAMPLE_BUFFERS, 1, GLX_SAMPLES, 4, None};
    int n = 0;
    GLXFBConfig *cfgs = glXChooseFBConfig(dpy, scr, ms_attrs, &n);
    int sb = 0, samples = 0;
    if (n > 0) {
        glXGetFBConfigAttrib(dpy, cfgs[0], GLX_SAMPLE_BUFFERS, &sb);
        glXGetFBConfigAttrib(dpy, cfgs[0], GLX_SAMPLES, &samples);
    }
    snprintf(msg, sizeof msg, "(%d configs; first: sample buffers %d, samples %d)", n, sb, samples);
    check("multisample config chosen", n > 0 && sb == 1 && samples == 4, msg);
    if (n == 0) { printf("failures %d\n", failures); return 1; }

    int plain_attrs[] = {GLX_RENDER_TYPE, GLX_RGBA_BIT, GLX_DOUBLEBUFFER, True, None};
    int np = 0, psb = -1;
    GLXFBConfig *plain = glXChooseFBConfig(dpy, scr, plain_attrs, &np);
    if (np > 0) glXGetFBConfigAttrib(dpy, plain[0], GLX_SAMPLE_BUFFERS, &psb);
    check("no sample buffers unless asked", np > 0 && psb == 0, NULL);

    int vis_attrs[] = {GLX_RGBA, GLX_DOUBLEBUFFER, GLX_SAMPLE_BUFFERS_ARB, 1, GLX_SAMPLES_ARB, 4, None};
    XVisualInfo *cv = glXChooseVisual(dpy, scr, vis_attrs);
    int vsb = 0, vs = 0;
    if (cv) {
        glXGetConfig(dpy, cv, GLX_SAMPLE_BUFFERS_ARB, &vsb);
        glXGetConfig(dpy, cv, GLX_SAMPLES_ARB, &vs);
    }
    snprintf(msg, sizeof msg, "(sample buffers %d, samples %d)", vsb, vs);
    check("glXChooseVisual multisample", cv && vsb == 1 && vs >= 4, msg);

    XVisualInfo *vi = glXGetVisualFromFBConfig(dpy, cfgs[0]);
    Window root = RootWindow(dpy, scr);
    XSetWindowAttributes swa;
    swa.colormap = XCreateColormap(dpy, root, vi->visual, AllocNone);
    swa.border_pixel = 0;
    swa.event_mask = StructureNotifyMask;
    Window win = XCreateWindow(dpy, root, 10, 10, W, H, 0, vi->depth, InputOutput, vi->visual,
                               CWColormap | CWBorderPixel | CWEventMask, &swa);
    XMapWindow(dpy, win);
    XEvent ev;
    do XNextEvent(dpy, &ev); while (!(ev.type == MapNotify && ev.xmap.window == win));
    GLXContext ctx = glXCreateNewContext(dpy, cfgs[0], GLX_RGBA_TYPE, NULL, True);
    glXMakeCurrent(dpy, win, ctx);

    GLint gsb = 0, gs = 0;
    glGetIntegerv(GL_SAMPLE_BUFFERS, &gsb);
    glGetIntegerv(GL_SAMPLES, &gs);
    snprintf(msg, sizeof msg, "(GL_SAMPLE_BUFFERS %d, GL_SAMPLES %d)", gsb, gs);
    check("GL sample buffers", gsb == 1 && gs == 4, msg);

    glViewport(0, 0, W, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    static unsigned char red[W * H], shown[W * H], again[W * H];
    draw_triangle();
    read_red(red);
    int judged = 0, exact = 0, partial = 0, worst = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            int k = covered(x, y);
            if (k < 0) continue;
            int want = (2 * 255 * k + 4) / 8;
            int d = abs(red[y * W + x] - want);
            judged++;
            exact += d == 0;
            partial += k > 0 && k < 4;
            if (d > worst) worst = d;
        }
    snprintf(msg, sizeof msg, "(%d of %d pixels exact, %d partly covered, max diff %d)", exact, judged, partial, worst);
    check("resolved triangle equals the analytic coverage", judged > W * H * 9 / 10 && exact == judged && partial > 50, msg);

    glXSwapBuffers(dpy, win);
    XSync(dpy, False);
    XImage *img = XGetImage(dpy, win, 0, 0, W, H, AllPlanes, ZPixmap);
    int same = 0;
    if (img) {
        FILE *f = argc > 1 ? fopen(argv[1], "wb") : NULL;
        if (f) fprintf(f, "P6\n%d %d\n255\n", W, H);
        for (int y = 0; y < H; y++)
            for (int x = 0; x < W; x++) {
                unsigned long p = XGetPixel(img, x, y);
                unsigned char rgb[3] = {(p & img->red_mask) >> shift_of(img->red_mask),
                                        (p & img->green_mask) >> shift_of(img->green_mask),
                                        (p & img->blue_mask) >> shift_of(img->blue_mask)};
                if (f) fwrite(rgb, 1, 3, f);
                shown[(H - 1 - y) * W + x] = rgb[0];
            }
        if (f) fclose(f);
        XDestroyImage(img);
        same = memcmp(shown, red, sizeof red) == 0;
    }
    check("the window shows the resolved image", same, NULL);

    glReadBuffer(GL_FRONT);
    read_red(again);
    check("the front buffer reads what the swap showed", memcmp(again, red, sizeof red) == 0, NULL);
    glReadBuffer(GL_BACK);

    glDisable(GL_MULTISAMPLE);
    draw_triangle();
    read_red(again);
    int mixed = 0, lit = 0;
    for (int i = 0; i < W * H; i++) {
        mixed += again[i] != 0 && again[i] != 255;
        lit += again[i] == 255;
    }
    snprintf(msg, sizeof msg, "(%d partial pixels, %d lit)", mixed, lit);
    check("GL_MULTISAMPLE off: all or nothing", mixed == 0 && lit > 500, msg);
    glEnable(GL_MULTISAMPLE);

    /* Copy the left half onto the right half, then compare with the left half. */
    draw_triangle();
    read_red(red);
    glRasterPos2i(W / 2, 0);
    glCopyPixels(0, 0, W / 2, H, GL_COLOR);
    read_red(again);
    int copied = 1;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W / 2; x++)
            if (again[y * W + W / 2 + x] != red[y * W + x]) copied = 0;
    check("glCopyPixels copies resolved colors", copied, NULL);

    GLint accum = 0;
    glGetIntegerv(GL_ACCUM_RED_BITS, &accum);
    if (accum > 0) {
        draw_triangle();
        read_red(red);
        glAccum(GL_LOAD, 1.0f);
        glAccum(GL_RETURN, 0.5f);
        read_red(again);
        double worst_acc = 0;
        int halves = 0;
        for (int i = 0; i < W * H; i++) {
            double d = fabs(again[i] - red[i] / 2.0);
            if (d > worst_acc) worst_acc = d;
            halves += red[i] > 0 && red[i] < 255;
        }
        snprintf(msg, sizeof msg, "(max diff %.1f over %d partly covered pixels)", worst_acc, halves);
        check("glAccum reads resolved colors", worst_acc <= 1.0 && halves > 50, msg);
    } else {
        printf("note: the chosen config has no accumulation buffer; glAccum not checked\n");
    }

    glXMakeCurrent(dpy, None, NULL);
    glXDestroyContext(dpy, ctx);
    XDestroyWindow(dpy, win);
    XCloseDisplay(dpy);
    printf("failures %d\n", failures);
    return failures != 0;
}
