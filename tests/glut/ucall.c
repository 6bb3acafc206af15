/* freeglut's *Ucall callbacks: each gets the user data it was registered with back, and
 * registering the plain form replaces the Ucall form of the same callback and vice versa.
 * Every *Ucall registration function is called (those of devices a headless GLUT never
 * delivers are only registered). Prints one line per callback; the test checks them. */
#include <GL/freeglut.h>
#include <GL/freeglut_ucall.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static char tag_display[] = "D", tag_reshape[] = "R", tag_key[] = "K", tag_special[] = "S";
static char tag_mouse[] = "M", tag_timer[] = "T", tag_menu[] = "U", tag_idle[] = "I";
static char tag_close[] = "C", tag_destroy[] = "X", tag_context[] = "G", tag_status[] = "W";
static char tag_wheel[] = "H", tag_vis[] = "V", tag_up[] = "P";
static int frames = 0, idles = 0;

static const char *tag(void *data) { return data ? (const char *)data : "(null)"; }

static void display_u(void *data)
{
    frames++;
    printf("display %d data=%s t=%d\n", frames, tag(data), glutGet(GLUT_ELAPSED_TIME));
    glClear(GL_COLOR_BUFFER_BIT);
    glutSwapBuffers();
}
static void reshape_u(int w, int h, void *data)
{
    printf("reshape %d %d data=%s\n", w, h, tag(data));
    glViewport(0, 0, w, h);
}
static void key_plain(unsigned char k, int x, int y) { printf("key plain %d\n", k); (void)x; (void)y; }
static void key_u(unsigned char k, int x, int y, void *data)
{
    printf("key ucall %d data=%s\n", k, tag(data));
    (void)x; (void)y;
    if (k == 'q') {
        glutDestroyWindow(glutGetWindow());
        printf("exit frames=%d idles=%d\n", frames, idles);
        exit(0);
    }
}
static void key_up_u(unsigned char k, int x, int y, void *data) { printf("key up %d data=%s\n", k, tag(data)); (void)x; (void)y; }
static void special_u(int k, int x, int y, void *data) { printf("special ucall %d data=%s\n", k, tag(data)); (void)x; (void)y; }
static void special_plain(int k, int x, int y) { printf("special plain %d\n", k); (void)x; (void)y; }
static void special_up_u(int k, int x, int y, void *data) { printf("special up %d data=%s\n", k, tag(data)); (void)x; (void)y; }
static void mouse_u(int b, int s, int x, int y, void *data) { printf("mouse %d %d %d %d data=%s\n", b, s, x, y, tag(data)); }
static void wheel_u(int w, int d, int x, int y, void *data) { printf("wheel %d %d %d %d data=%s\n", w, d, x, y, tag(data)); }
static void timer_u(int value, void *data)
{
    printf("timer %d data=%s t=%d\n", value, tag(data), glutGet(GLUT_ELAPSED_TIME));
    glutPostRedisplay();
}
static void menu_u(int value, void *data) { printf("menu %d data=%s\n", value, tag(data)); }
static void idle_u(void *data)
{
    idles++;
    if (idles == 3) {
        printf("idle %d data=%s\n", idles, tag(data));
        glutIdleFuncUcall(NULL, NULL);
    }
}
static void close_u(void *data) { printf("close data=%s\n", tag(data)); }
static void destroy_u(void *data) { printf("menu destroyed data=%s\n", tag(data)); }
static void context_u(void *data) { printf("context data=%s window=%d\n", tag(data), glutGetWindow()); }
static void status_u(int s, void *data) { printf("window status %d data=%s\n", s, tag(data)); }
static void vis_u(int s, void *data) { printf("visibility %d data=%s\n", s, tag(data)); }

/* Never called headless. */
static void never0(void *d) { (void)d; printf("never\n"); }
static void never1(int a, void *d) { (void)a; (void)d; printf("never\n"); }
static void never2(int a, int b, void *d) { (void)a; (void)b; (void)d; printf("never\n"); }
static void never3(int a, int b, int c, void *d) { (void)a; (void)b; (void)c; (void)d; printf("never\n"); }
static void never4(int a, int b, int c, int e, void *d) { (void)a; (void)b; (void)c; (void)e; (void)d; printf("never\n"); }
static void never5(int a, int b, int c, int e, int f, void *d) { (void)a; (void)b; (void)c; (void)e; (void)f; (void)d; printf("never\n"); }
static void never_joy(unsigned int a, int b, int c, int e, void *d) { (void)a; (void)b; (void)c; (void)e; (void)d; printf("never\n"); }

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
    glutInitWindowSize(64, 48);
    glutInitContextFuncUcall(context_u, tag_context);
    glutCreateWindow("ucall");
    glutDisplayFuncUcall(display_u, tag_display);
    glutReshapeFuncUcall(reshape_u, tag_reshape);
    /* Plain, then Ucall: the Ucall one is called. */
    glutKeyboardFunc(key_plain);
    glutKeyboardFuncUcall(key_u, tag_key);
    glutKeyboardUpFuncUcall(key_up_u, tag_up);
    /* Ucall, then plain: the plain one is called. */
    glutSpecialFuncUcall(special_u, tag_special);
    glutSpecialFunc(special_plain);
    glutMouseFuncUcall(mouse_u, tag_mouse);
    glutMouseWheelFuncUcall(wheel_u, tag_wheel);
    glutWindowStatusFuncUcall(status_u, tag_status);
    glutVisibilityFuncUcall(vis_u, tag_vis);
    glutCloseFuncUcall(close_u, tag_close);
    glutTimerFuncUcall(40, timer_u, 7, tag_timer);
    glutTimerFuncUcall(20, timer_u, 8, NULL);
    glutIdleFuncUcall(idle_u, tag_idle);

    int menu = glutCreateMenuUcall(menu_u, tag_menu);
    glutAddMenuEntry("one", 1);
    glutAddMenuEntry("two", 2);
    glutAttachMenu(GLUT_RIGHT_BUTTON);
    int doomed = glutCreateMenuUcall(menu_u, NULL);
    glutMenuDestroyFuncUcall(destroy_u, tag_destroy);
    glutSetMenu(menu);
    glutDestroyMenu(doomed);

    glutMenuStatusFuncUcall(never3, NULL);
    glutEntryFuncUcall(never1, NULL);
    glutMotionFuncUcall(never2, NULL);
    glutPassiveMotionFuncUcall(never2, NULL);
    glutSpecialUpFuncUcall(special_up_u, NULL);
    glutPositionFuncUcall(never2, NULL);
    glutWMCloseFuncUcall(close_u, tag_close);
    glutOverlayDisplayFuncUcall(never0, NULL);
    glutSpaceballMotionFuncUcall(never3, NULL);
    glutSpaceballRotateFuncUcall(never3, NULL);
    glutSpaceballButtonFuncUcall(never2, NULL);
    glutButtonBoxFuncUcall(never2, NULL);
    glutDialsFuncUcall(never2, NULL);
    glutTabletMotionFuncUcall(never2, NULL);
    glutTabletButtonFuncUcall(never4, NULL);
    glutJoystickFuncUcall(never_joy, 100, NULL);
    glutMultiEntryFuncUcall(never2, NULL);
    glutMultiButtonFuncUcall(never5, NULL);
    glutMultiMotionFuncUcall(never3, NULL);
    glutMultiPassiveFuncUcall(never3, NULL);
    glutAppStatusFuncUcall(never1, NULL);
    glutMainLoop();
    return 0;
}
