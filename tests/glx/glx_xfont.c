/* glXUseXFont: text drawn through the font's display lists (glRasterPos + glCallLists) must
 * light exactly the pixels the X server lights drawing the same string with XDrawString in
 * the same font at the same baseline. Prints "lit GL X MATCH". */
#include <GL/gl.h>
#include <GL/glx.h>
#include <X11/Xlib.h>
#include <stdio.h>
#include <string.h>

#define W 240
#define H 40

static int lit(Display *dpy, Window win, unsigned char *out) {
    XImage *img = XGetImage(dpy, win, 0, 0, W, H, AllPlanes, ZPixmap);
    int n = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++) {
            unsigned long p = XGetPixel(img, x, y);
            out[y * W + x] = (p & 0xFF) > 128 || ((p >> 8) & 0xFF) > 128 || ((p >> 16) & 0xFF) > 128;
            n += out[y * W + x];
        }
    XDestroyImage(img);
    return n;
}

int main(void) {
    Display *dpy = XOpenDisplay(NULL);
    if (!dpy) return 2;
    int attrs[] = {GLX_RGBA, GLX_DOUBLEBUFFER, None};
    XVisualInfo *vi = glXChooseVisual(dpy, DefaultScreen(dpy), attrs);
    if (!vi) return 3;
    XSetWindowAttributes swa = {0};
    swa.colormap = XCreateColormap(dpy, RootWindow(dpy, vi->screen), vi->visual, AllocNone);
    Window win = XCreateWindow(dpy, RootWindow(dpy, vi->screen), 0, 0, W, H, 0, vi->depth, InputOutput, vi->visual,
                               CWColormap, &swa);
    XMapWindow(dpy, win);
    XSync(dpy, False);
    GLXContext ctx = glXCreateContext(dpy, vi, NULL, True);
    glXMakeCurrent(dpy, win, ctx);
    Font font = XLoadFont(dpy, "fixed");
    const char *text = "Hello, glXUseXFont 0123!";
    GLuint base = glGenLists(128);
    glXUseXFont(font, 0, 128, base);
    glViewport(0, 0, W, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1, 1, 1);
    glRasterPos2i(10, 14);
    glListBase(base);
    glCallLists((GLsizei)strlen(text), GL_UNSIGNED_BYTE, text);
    glXSwapBuffers(dpy, win);
    XSync(dpy, False);
    static unsigned char a[W * H], b[W * H];
    int na = lit(dpy, win, a);
    /* The X server's own rendering: GL row 14 is X row H - 14. */
    GC gc = XCreateGC(dpy, win, 0, NULL);
    XSetForeground(dpy, gc, BlackPixel(dpy, DefaultScreen(dpy)));
    XFillRectangle(dpy, win, gc, 0, 0, W, H);
    XSetForeground(dpy, gc, WhitePixel(dpy, DefaultScreen(dpy)));
    XSetFont(dpy, gc, font);
    XDrawString(dpy, win, gc, 10, H - 14, text, (int)strlen(text));
    XSync(dpy, False);
    int nb = lit(dpy, win, b);
    int same = memcmp(a, b, sizeof a) == 0;
    printf("lit %d %d %s\n", na, nb, same ? "MATCH" : "DIFFER");
    glXMakeCurrent(dpy, None, NULL);
    glXDestroyContext(dpy, ctx);
    XCloseDisplay(dpy);
    return 0;
}
