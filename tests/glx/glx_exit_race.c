/* exit() while other threads are inside GLX: piglit's glx-multithread-* programs return
 * from main (exit) while their threads still call glXMakeCurrent. exit() runs the shared
 * libraries' destructors, and libX11's frees the global lock XSetErrorHandler takes, so a
 * GLX that keeps calling Xlib from the other threads faults (measured on softgl before the
 * fix: 6 of 40 runs of glx-multithread-clearbuffer crashed). This program starts THREADS
 * threads, each with its own context, making it current on one window and releasing it in a
 * loop, waits until every thread has made a round, then calls exit(0). It must exit with
 * status 0 every time; the Rust side runs it many times. */
#include <GL/glx.h>
#include <X11/Xlib.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

#define THREADS 12

static Display *dpy;
static Window win;
static XVisualInfo *vi;
static volatile int rounds[THREADS];

static void *spin(void *arg) {
    int i = (int)(long)arg;
    GLXContext ctx = glXCreateContext(dpy, vi, NULL, True);
    if (!ctx) {
        fprintf(stderr, "thread %d: glXCreateContext failed\n", i);
        exit(2);
    }
    for (;;) {
        glXMakeCurrent(dpy, win, ctx);
        glClear(GL_COLOR_BUFFER_BIT);
        glXMakeCurrent(dpy, None, NULL);
        rounds[i]++;
    }
    return NULL;
}

int main(void) {
    if (!XInitThreads()) return 3;
    /* Run back to back, a connection can be refused while the server is still closing the
     * previous run's one: retry for up to a second. */
    for (int i = 0; i < 100 && !(dpy = XOpenDisplay(NULL)); i++) usleep(10000);
    if (!dpy) return 4;
    int attr[] = {GLX_RGBA, GLX_RED_SIZE, 1, None};
    vi = glXChooseVisual(dpy, DefaultScreen(dpy), attr);
    if (!vi) return 5;
    XSetWindowAttributes swa = {0};
    swa.colormap = XCreateColormap(dpy, RootWindow(dpy, vi->screen), vi->visual, AllocNone);
    win = XCreateWindow(dpy, RootWindow(dpy, vi->screen), 0, 0, 32, 32, 0, vi->depth, InputOutput, vi->visual,
                        CWColormap, &swa);
    pthread_t t[THREADS];
    for (long i = 0; i < THREADS; i++) pthread_create(&t[i], NULL, spin, (void *)i);
    for (int i = 0; i < THREADS; i++)
        while (rounds[i] == 0) usleep(100);
    printf("all %d threads running; exit(0)\n", THREADS);
    fflush(stdout);
    exit(0);
}
