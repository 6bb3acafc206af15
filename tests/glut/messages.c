/* freeglut's glutInitWarningFunc/glutInitErrorFunc (and their Ucall forms): GLUT's warnings
 * and its fatal error reach the handlers as a format and a va_list, which vsnprintf must
 * expand to GLUT's message; after the error handler returns the program ends with status
 * 1. A warning comes from glutSetColor in an RGBA window, the error from the main loop
 * finding no display callback. Prints what the handlers received. */
#include <GL/freeglut.h>
#include <GL/freeglut_ucall.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

static char tag_warn[] = "warn-data", tag_err[] = "err-data";

static void warning_u(const char *fmt, va_list ap, void *data)
{
    char buf[256];
    vsnprintf(buf, sizeof buf, fmt, ap);
    printf("warning ucall data=%s: %s\n", data ? (const char *)data : "(null)", buf);
}
static void warning_plain(const char *fmt, va_list ap)
{
    char buf[256];
    vsnprintf(buf, sizeof buf, fmt, ap);
    printf("warning plain: %s\n", buf);
}
static void error_u(const char *fmt, va_list ap, void *data)
{
    char buf[256];
    vsnprintf(buf, sizeof buf, fmt, ap);
    printf("error ucall data=%s: %s\n", data ? (const char *)data : "(null)", buf);
    fflush(stdout);
    /* Returning: GLUT ends the program. */
}

int main(int argc, char **argv)
{
    glutInitWarningFuncUcall(warning_u, tag_warn);
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB);
    glutInitWindowSize(32, 32);
    glutCreateWindow("messages");
    glutSetColor(1, 0.5f, 0.5f, 0.5f);
    glutInitWarningFunc(warning_plain);
    (void)glutGetColor(1, GLUT_RED);
    glutInitErrorFuncUcall(error_u, tag_err);
    /* No display callback: a fatal error. */
    glutMainLoop();
    printf("still running\n");
    return 0;
}
