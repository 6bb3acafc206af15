/* The system GLU's matrix helpers on top of softgl: gluPerspective and gluLookAt must leave
 * the matrices the GLU man pages define (computed here independently), gluProject must map a
 * point to where softgl then draws it, and gluUnProject must invert gluProject. */
#include "check.h"
#include <GL/glu.h>

#define W 64
#define H 48

int main(void) {
    static unsigned char buf[W * H * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H)) {
        printf("FAIL context\n");
        return 1;
    }
    glViewport(0, 0, W, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(60.0, (double)W / H, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(1.0, 2.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    double mv[16], pr[16];
    GLint vp[4];
    glGetDoublev(GL_MODELVIEW_MATRIX, mv);
    glGetDoublev(GL_PROJECTION_MATRIX, pr);
    glGetIntegerv(GL_VIEWPORT, vp);

    /* gluPerspective: f = cot(fovy / 2), column-major. */
    double f = 1.0 / tan(30.0 * 3.14159265358979323846 / 180.0), aspect = (double)W / H;
    double ep[16] = {f / aspect, 0, 0, 0, 0, f, 0, 0, 0, 0, (10.0 + 1.0) / (1.0 - 10.0), -1, 0, 0, 2 * 10.0 * 1.0 / (1.0 - 10.0), 0};
    double perr = 0;
    for (int i = 0; i < 16; i++) perr = fmax(perr, fabs(pr[i] - ep[i]));
    check_true("gluPerspective_matrix", perr < 1e-6, "the gluPerspective matrix within 1e-6");
    /* gluLookAt: rows s, u, -f of the camera frame, then the eye translation. */
    double e[3] = {1, 2, 5}, fw[3] = {-1, -2, -5}, up[3] = {0, 1, 0};
    double fl = sqrt(fw[0] * fw[0] + fw[1] * fw[1] + fw[2] * fw[2]);
    for (int i = 0; i < 3; i++) fw[i] /= fl;
    double s[3] = {fw[1] * up[2] - fw[2] * up[1], fw[2] * up[0] - fw[0] * up[2], fw[0] * up[1] - fw[1] * up[0]};
    double sl = sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
    for (int i = 0; i < 3; i++) s[i] /= sl;
    double u[3] = {s[1] * fw[2] - s[2] * fw[1], s[2] * fw[0] - s[0] * fw[2], s[0] * fw[1] - s[1] * fw[0]};
    double em[16] = {s[0], u[0], -fw[0], 0, s[1], u[1], -fw[1], 0, s[2], u[2], -fw[2], 0, 0, 0, 0, 1};
    for (int r = 0; r < 3; r++) em[12 + r] = -(em[r] * e[0] + em[4 + r] * e[1] + em[8 + r] * e[2]);
    double merr = 0;
    for (int i = 0; i < 16; i++) merr = fmax(merr, fabs(mv[i] - em[i]));
    printf("matrix errors: projection %.3g, modelview %.3g\n", perr, merr);
    check_true("gluLookAt_matrix", merr < 1e-6, "the gluLookAt matrix within 1e-6");

    double obj[3] = {0.3, -0.2, 0.4}, win[3], back[3];
    check_true("gluProject_ok", gluProject(obj[0], obj[1], obj[2], mv, pr, vp, &win[0], &win[1], &win[2]) == GL_TRUE,
               "GL_TRUE");
    check_true("gluUnProject_ok",
               gluUnProject(win[0], win[1], win[2], mv, pr, vp, &back[0], &back[1], &back[2]) == GL_TRUE, "GL_TRUE");
    double rerr = fmax(fabs(back[0] - obj[0]), fmax(fabs(back[1] - obj[1]), fabs(back[2] - obj[2])));
    printf("gluProject -> (%.4f, %.4f, %.6f); round trip error %.3g\n", win[0], win[1], win[2], rerr);
    check_true("gluUnProject_inverts_gluProject", rerr < 1e-6, "round trip within 1e-6");

    /* softgl draws the point where gluProject says: the pixel containing (win x, win y). */
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1, 1, 1);
    glBegin(GL_POINTS);
    glVertex3dv(obj);
    glEnd();
    glFinish();
    int px = (int)floor(win[0]), py = (int)floor(win[1]), lit_at = 0, lit = 0;
    for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++)
            if (buf[4 * (y * W + x)] > 128) {
                lit++;
                lit_at += x == px && y == py;
            }
    check_true("point_drawn_where_gluProject_says", lit == 1 && lit_at == 1, "one lit pixel, at gluProject's");
    OSMesaDestroyContext(ctx);
    return api_done();
}
