/* GLX_MESA_query_renderer: each integer attribute writes exactly its number of values (1,
 * 3 for the version, 2 for the profile versions) and the current-renderer form the same
 * ones; the compatibility profile version is GL_VERSION's; the strings equal GL_VENDOR and
 * GL_RENDERER; bad screens, renderers and attributes, and the current forms without a
 * current context, return False / NULL and write nothing.
 * Prints "check NAME ok|FAIL ..." lines and "failures N". */
#include <GL/glx.h>
#include <X11/Xlib.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define VENDOR_ID 0x8183
#define DEVICE_ID 0x8184
#define VERSION 0x8185
#define PREFERRED 0x8189
#define COMPAT_VERSION 0x818B

typedef Bool (*QI)(Display *, int, int, int, unsigned *);
typedef Bool (*QCI)(int, unsigned *);
typedef const char *(*QS)(Display *, int, int, int);
typedef const char *(*QCS)(int);

static int failures;
static void check(const char *name, int ok, const char *detail) {
    printf("check %s %s %s\n", name, ok ? "ok" : "FAIL", detail ? detail : "");
    if (!ok) failures++;
}

static int written(const unsigned *b) {
    int n = 0;
    for (int i = 0; i < 16; i++) n += b[i] != 0xDEADBEEFu;
    return n;
}

int main(void) {
    Display *dpy = XOpenDisplay(NULL);
    if (!dpy) { printf("no display\n"); return 1; }
    int scr = DefaultScreen(dpy);
    const char *ext = glXQueryExtensionsString(dpy, scr);
    check("listed", ext && strstr(ext, "GLX_MESA_query_renderer") != NULL, NULL);
    QI qi = (QI)glXGetProcAddressARB((const GLubyte *)"glXQueryRendererIntegerMESA");
    QCI qci = (QCI)glXGetProcAddressARB((const GLubyte *)"glXQueryCurrentRendererIntegerMESA");
    QS qs = (QS)glXGetProcAddressARB((const GLubyte *)"glXQueryRendererStringMESA");
    QCS qcs = (QCS)glXGetProcAddressARB((const GLubyte *)"glXQueryCurrentRendererStringMESA");
    check("entry points", qi && qci && qs && qcs, NULL);
    if (!(qi && qci && qs && qcs)) { printf("failures %d\n", failures); return 1; }

    unsigned b[16], c[16];
    char msg[256];
    memset(b, 0xEF, sizeof b);
    for (int i = 0; i < 16; i++) b[i] = 0xDEADBEEFu;
    check("no current context: False", !qci(VENDOR_ID, b) && written(b) == 0 && qcs(DEVICE_ID) == NULL, NULL);
    check("bad renderer", !qi(dpy, scr, 1, VENDOR_ID, b) && written(b) == 0 && !qs(dpy, scr, 1, VENDOR_ID), NULL);
    check("bad screen", !qi(dpy, ScreenCount(dpy), 0, VENDOR_ID, b) && !qi(dpy, -1, 0, VENDOR_ID, b), NULL);
    check("unknown attribute", !qi(dpy, scr, 0, 0x1234, b) && written(b) == 0 && !qs(dpy, scr, 0, VERSION), NULL);

    int attrs[] = {GLX_RGBA, GLX_DOUBLEBUFFER, None};
    XVisualInfo *vi = glXChooseVisual(dpy, scr, attrs);
    GLXContext ctx = glXCreateContext(dpy, vi, NULL, True);
    Window root = RootWindow(dpy, scr);
    XSetWindowAttributes swa;
    swa.colormap = XCreateColormap(dpy, root, vi->visual, AllocNone);
    swa.border_pixel = 0;
    Window win = XCreateWindow(dpy, root, 0, 0, 16, 16, 0, vi->depth, InputOutput, vi->visual,
                               CWColormap | CWBorderPixel, &swa);
    glXMakeCurrent(dpy, win, ctx);

    const int attr[] = {VENDOR_ID, DEVICE_ID, VERSION, 0x8186, 0x8187, 0x8188, PREFERRED, 0x818A, COMPAT_VERSION, 0x818C, 0x818D};
    const int count[] = {1, 1, 3, 1, 1, 1, 1, 2, 2, 2, 2};
    int counts_ok = 1, same = 1;
    for (int k = 0; k < 11; k++) {
        for (int i = 0; i < 16; i++) b[i] = c[i] = 0xDEADBEEFu;
        Bool ok1 = qi(dpy, scr, 0, attr[k], b), ok2 = qci(attr[k], c);
        if (!ok1 || !ok2 || written(b) != count[k] || written(c) != count[k]) {
            counts_ok = 0;
            printf("  attribute %#x: %d %d, wrote %d %d (want %d)\n", attr[k], ok1, ok2, written(b), written(c), count[k]);
        }
        if (memcmp(b, c, sizeof b) != 0) same = 0;
    }
    check("value counts", counts_ok, NULL);
    check("current renderer agrees", same, NULL);

    for (int i = 0; i < 16; i++) b[i] = 0xDEADBEEFu;
    qi(dpy, scr, 0, COMPAT_VERSION, b);
    int maj = 0, min = 0;
    sscanf((const char *)glGetString(GL_VERSION), "%d.%d", &maj, &min);
    snprintf(msg, sizeof msg, "(%u.%u, GL_VERSION %s)", b[0], b[1], glGetString(GL_VERSION));
    check("compatibility version is GL_VERSION's", (int)b[0] == maj && (int)b[1] == min, msg);
    qi(dpy, scr, 0, PREFERRED, b);
    check("one preferred profile", b[0] != 0 && (b[0] & (b[0] - 1)) == 0, NULL);

    const char *v = qs(dpy, scr, 0, VENDOR_ID), *d = qs(dpy, scr, 0, DEVICE_ID);
    snprintf(msg, sizeof msg, "(%s / %s)", v ? v : "NULL", d ? d : "NULL");
    check("strings", v && d && qcs(VENDOR_ID) && strcmp(v, qcs(VENDOR_ID)) == 0 && strcmp(d, qcs(DEVICE_ID)) == 0, msg);
    check("strings are GL_VENDOR / GL_RENDERER",
          v && d && strcmp(v, (const char *)glGetString(GL_VENDOR)) == 0 &&
              strcmp(d, (const char *)glGetString(GL_RENDERER)) == 0, msg);

    glXMakeCurrent(dpy, None, NULL);
    glXDestroyContext(dpy, ctx);
    XDestroyWindow(dpy, win);
    XCloseDisplay(dpy);
    printf("failures %d\n", failures);
    return failures != 0;
}
