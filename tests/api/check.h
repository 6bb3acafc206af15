/* Shared checking helpers for the API test programs in tests/api (driven by tests/api.rs).
 *
 * Every check prints one line: "ok <name>" or "FAIL <name>: expected ..., got ...".
 * api_done() prints a summary and returns the exit code (1 if any check failed).
 * Expected values are always computed by hand from the GL 1.5 spec / Mesa's OSMesa
 * documentation, never taken from the library under test.
 */
#ifndef API_CHECK_H
#define API_CHECK_H

#include <GL/gl.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#pragma GCC diagnostic ignored "-Wunused-function"

static int api_failed = 0;
static int api_checks = 0;

/* A printf-formatted check name; 16 rotating buffers so several can be live at once. */
static const char *N(const char *fmt, ...) {
    static char bufs[16][160];
    static int next = 0;
    char *b = bufs[next++ & 15];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(b, sizeof bufs[0], fmt, ap);
    va_end(ap);
    return b;
}

/* Record a check; on failure, `fmt` describes "expected ..., got ...". */
static int check(int ok, const char *name, const char *fmt, ...) {
    api_checks++;
    if (ok) {
        printf("ok %s\n", name);
    } else {
        va_list ap;
        api_failed = 1;
        printf("FAIL %s: ", name);
        va_start(ap, fmt);
        vprintf(fmt, ap);
        va_end(ap);
        printf("\n");
    }
    fflush(stdout);
    return ok;
}

static int check_int(const char *name, long long expected, long long got) {
    return check(expected == got, name, "expected %lld, got %lld", expected, got);
}

static int check_hex(const char *name, unsigned long long expected, unsigned long long got) {
    return check(expected == got, name, "expected 0x%llx, got 0x%llx", expected, got);
}

static int check_near(const char *name, double expected, double got, double tol) {
    return check(fabs(expected - got) <= tol, name, "expected %.9g (+-%g), got %.9g", expected, tol, got);
}

static int check_true(const char *name, int cond, const char *what) {
    return check(cond, name, "expected %s, got the opposite", what);
}

static int check_ptr(const char *name, const void *expected, const void *got) {
    return check(expected == got, name, "expected %p, got %p", expected, got);
}

static const char *err_name(GLenum e) {
    switch (e) {
    case GL_NO_ERROR: return "GL_NO_ERROR";
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_STACK_OVERFLOW: return "GL_STACK_OVERFLOW";
    case GL_STACK_UNDERFLOW: return "GL_STACK_UNDERFLOW";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    default: return "unknown";
    }
}

/* glGetError must return `expected` now. */
static int check_error(const char *name, GLenum expected) {
    GLenum e = glGetError();
    return check(e == expected, name, "expected %s (0x%x), got %s (0x%x)", err_name(expected), expected, err_name(e),
                 e);
}

/* Read and discard pending errors (at most a few; a GL may keep several flags). */
static void drain_errors(void) {
    for (int i = 0; i < 16 && glGetError() != GL_NO_ERROR; i++) {
    }
}

/* glOrtho mapping object (x, y) to window pixels over a w x h window, z in [-1, 1]. */
static void pixel_ortho(int w, int h) {
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, w, 0, h, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

/* An axis-aligned quad in object coordinates at depth z (window depth (1 - z) / 2 under
 * pixel_ortho with the default depth range). */
static void quad(float x0, float y0, float x1, float y1, float z) {
    glBegin(GL_QUADS);
    glVertex3f(x0, y0, z);
    glVertex3f(x1, y0, z);
    glVertex3f(x1, y1, z);
    glVertex3f(x0, y1, z);
    glEnd();
}

static int api_done(void) {
    printf("%s: %d checks, %s\n", api_failed ? "FAILED" : "PASSED", api_checks,
           api_failed ? "some failed" : "all ok");
    fflush(stdout);
    return api_failed ? 1 : 0;
}

#endif
