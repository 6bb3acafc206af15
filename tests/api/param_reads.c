/* Parameter vectors are read only as far as the parameter name says, and not at all for a
 * name the command does not take (it raises GL_INVALID_ENUM and has no use for the values):
 * each vector here ends where an unmapped page begins, so reading one value too many faults.
 * Found by softgl-fuzz (seed 8609: glLightModelfv(GL_COLOR_INDEXES) read 3 floats). Expected
 * values from the GL 1.5 spec (2.14.2: which names each of glLight, glMaterial, glLightModel
 * takes and how many values). */
#include "check.h"
#include <signal.h>
#include <sys/mman.h>
#include <unistd.h>

static void on_segv(int sig) {
    (void)sig;
    static const char msg[] = "FAIL a parameter read went past the values given (SIGSEGV)\n";
    write(1, msg, sizeof msg - 1);
    _exit(1);
}

static GLfloat *page_end;

/* n floats (copied from v) ending at the unmapped page. */
static GLfloat *last(int n, const GLfloat *v) {
    GLfloat *p = page_end - n;
    memcpy(p, v, n * sizeof *p);
    return p;
}

int main(void) {
    signal(SIGSEGV, on_segv);
    long pg = sysconf(_SC_PAGESIZE);
    unsigned char *m = mmap(NULL, 2 * pg, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (m == MAP_FAILED || mprotect(m + pg, pg, PROT_NONE) != 0)
        return 2;
    page_end = (GLfloat *)(m + pg);
    static unsigned char buf[8 * 8 * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    check_true("bind", OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, 8, 8), "GL_TRUE");
    const GLfloat one[1] = {0.25f}, three[3] = {1, 2, 3}, four[4] = {0.5f, 0.25f, 0.125f, 1};

    /* Names a sibling command takes with more values: nothing may be read. */
    glLightModelfv(GL_COLOR_INDEXES, last(1, one));
    check_error("glLightModelfv(GL_COLOR_INDEXES)", GL_INVALID_ENUM);
    glLightModelfv(GL_AMBIENT, last(1, one));
    check_error("glLightModelfv(GL_AMBIENT)", GL_INVALID_ENUM);
    glLightfv(GL_LIGHT0, GL_EMISSION, last(1, one));
    check_error("glLightfv(GL_EMISSION)", GL_INVALID_ENUM);
    glLightfv(GL_LIGHT0, GL_COLOR_INDEXES, last(1, one));
    check_error("glLightfv(GL_COLOR_INDEXES)", GL_INVALID_ENUM);
    glMaterialfv(GL_FRONT, GL_POSITION, last(1, one));
    check_error("glMaterialfv(GL_POSITION)", GL_INVALID_ENUM);
    glMaterialfv(GL_FRONT, GL_SPOT_DIRECTION, last(1, one));
    check_error("glMaterialfv(GL_SPOT_DIRECTION)", GL_INVALID_ENUM);
    glMaterialiv(GL_FRONT, GL_LIGHT_MODEL_AMBIENT, (GLint *)last(1, one));
    check_error("glMaterialiv(GL_LIGHT_MODEL_AMBIENT)", GL_INVALID_ENUM);

    /* Valid names read exactly their values (and take them). */
    GLfloat got[4] = {0};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, last(4, four));
    check_error("glLightModelfv(GL_LIGHT_MODEL_AMBIENT)", GL_NO_ERROR);
    glGetFloatv(GL_LIGHT_MODEL_AMBIENT, got);
    check_near("light model ambient green", 0.25, got[1], 0);
    glLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, last(3, three));
    check_error("glLightfv(GL_SPOT_DIRECTION)", GL_NO_ERROR);
    glGetLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, got);
    check_near("spot direction z", 3, got[2], 0);
    glMaterialfv(GL_FRONT, GL_SHININESS, last(1, one));
    check_error("glMaterialfv(GL_SHININESS)", GL_NO_ERROR);
    glGetMaterialfv(GL_FRONT, GL_SHININESS, got);
    check_near("shininess", 0.25, got[0], 0);
    glMaterialfv(GL_BACK, GL_COLOR_INDEXES, last(3, three));
    check_error("glMaterialfv(GL_COLOR_INDEXES)", GL_NO_ERROR);
    glLightModelfv(GL_LIGHT_MODEL_TWO_SIDE, last(1, one));
    check_error("glLightModelfv(GL_LIGHT_MODEL_TWO_SIDE)", GL_NO_ERROR);

    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(ctx);
    return api_done();
}
