/* Section 10, repeatability (Appendix A, Rule 1): a composite scene (all primitive types,
 * smooth and flat, depth test, perspective, culling) rendered twice in one process with a
 * different scene in between, and once in a fresh process (fork before any GL context).
 * [MUST] color and depth identical each time. */
#include "harness.h"
#include <sys/wait.h>
#include <unistd.h>

static unsigned char img[HC_N * 4];
static unsigned int dep[HC_N];

static unsigned long long scene_hash(int variant) {
    hc_reset_state();
    hc_clear(0.1f, 0.2f, 0.3f, 0.4f, 1);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(variant ? GL_GREATER : GL_LEQUAL);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -1, 1, 1, 20);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.1f, -0.2f, -3);
    glRotatef(variant ? 50.0f : 23.0f, 0.3f, 1, 0.2f);
    static const GLenum modes[10] = {GL_POINTS, GL_LINES, GL_LINE_STRIP, GL_LINE_LOOP,
                                     GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_QUADS,
                                     GL_QUAD_STRIP, GL_POLYGON};
    hc_rng_state = 777u + (unsigned)variant;
    for (int m = 0; m < 10; m++) {
        glShadeModel(m & 1 ? GL_FLAT : GL_SMOOTH);
        if (m == 6) {
            glEnable(GL_CULL_FACE);
            glCullFace(GL_BACK);
        }
        glBegin(modes[m]);
        for (int k = 0; k < 12; k++) {
            glColor4f((float)hc_rand01(), (float)hc_rand01(), (float)hc_rand01(), 1);
            glVertex3f((float)(hc_rand01() * 3 - 1.5), (float)(hc_rand01() * 3 - 1.5),
                       (float)(hc_rand01() * 2 - 1));
        }
        glEnd();
    }
    hc_read_rgba(img);
    hc_read_d24(dep);
    unsigned long long h = 1469598103934665603ull;
    for (size_t i = 0; i < sizeof img; i++) h = (h ^ img[i]) * 1099511628211ull;
    for (int i = 0; i < HC_N; i++) h = (h ^ dep[i]) * 1099511628211ull;
    hc_reset_state();
    return h;
}

int main(void) {
    int fd[2];
    unsigned long long child = 0;
    int have_child = 0;
    fflush(stdout);
    if (pipe(fd) == 0) {
        pid_t pid = fork();
        if (pid == 0) {
            close(fd[0]);
            hc_ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
            if (!hc_ctx || !OSMesaMakeCurrent(hc_ctx, hc_fb, GL_UNSIGNED_BYTE, HC_W, HC_H)) _exit(2);
            unsigned long long h = scene_hash(0);
            if (write(fd[1], &h, sizeof h) != (ssize_t)sizeof h) _exit(3);
            _exit(0);
        }
        close(fd[1]);
        if (pid > 0) {
            have_child = read(fd[0], &child, sizeof child) == (ssize_t)sizeof child;
            int st;
            waitpid(pid, &st, 0);
        }
        close(fd[0]);
    }
    hc_begin();
    hc_result r;
    hc_res_init(&r, "repeatability");
    unsigned long long a = scene_hash(0);
    unsigned long long other = scene_hash(1);
    unsigned long long b = scene_hash(0);
    int nonblank = 0;
    scene_hash(0);
    for (int i = 0; i < HC_N; i++) nonblank += img[4 * i] != 25 || img[4 * i + 1] != 51;
    hc_extra(&r, "\"hash\":\"%016llx\",\"rerun\":\"%016llx\",\"fresh_process\":\"%016llx\","
                 "\"other_scene\":\"%016llx\"",
             a, b, child, other);
    hc_must(&r, nonblank > 200, "scene mostly blank");
    hc_must(&r, a == b, "second render in the same process differs");
    hc_must(&r, have_child, "fresh process did not report");
    hc_must(&r, !have_child || child == a, "fresh-process render differs");
    hc_no_error(&r);
    report(&r);
    return hc_end();
}
