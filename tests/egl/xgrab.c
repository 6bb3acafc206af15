/* Prints how many pixels of the root window are not black (for tests/egl/xscreensaver.sh);
 * with the argument "clear", clears the root window to its (black, Xvfb -br) background. */
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <stdio.h>
#include <string.h>
int main(int argc, char **argv) {
    Display *x = XOpenDisplay(NULL);
    if (!x) return 1;
    Window root = DefaultRootWindow(x);
    if (argc > 1 && !strcmp(argv[1], "clear")) {
        XClearWindow(x, root);
        XSync(x, False);
        return 0;
    }
    XWindowAttributes a;
    XGetWindowAttributes(x, root, &a);
    XImage *img = XGetImage(x, root, 0, 0, a.width, a.height, AllPlanes, ZPixmap);
    if (!img) return 1;
    long lit = 0;
    for (int y = 0; y < a.height; y++)
        for (int i = 0; i < a.width; i++)
            if (XGetPixel(img, i, y) & 0xffffff) lit++;
    printf("%ld %ld\n", lit, (long)a.width * a.height);
    return 0;
}
