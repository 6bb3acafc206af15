/* glMaterial between glBegin and glEnd applies to the vertices that follow it (2.6.3), in
 * every primitive type, in immediate mode and from display lists, in GL_RENDER and
 * GL_FEEDBACK. The reference is analytic: with every light off, a zero scene ambient and a
 * black ambient/diffuse/specular material, a lit vertex's color is its material's emission
 * (2.14.1: c = e + a_cm * a_cs + ...), so each image must equal the same vertices drawn
 * unlit with glColor set to the emission each vertex had. */
#include "check.h"

#define W 64
#define H 64
#define NPOINTS 2500 /* more than the batch chunk (1020), so chunks are sent mid-primitive */

static unsigned char fb[W * H * 4], ref[W * H * 4];

static void emission_of(int i, float e[4]) {
    e[0] = (float)((i * 37) % 256) / 255.0f;
    e[1] = (float)((i * 91 + 40) % 256) / 255.0f;
    e[2] = (float)((i * 13 + 200) % 256) / 255.0f;
    e[3] = 1.0f;
}

/* Vertex i of a strip/fan/polygon-ish layout spread over the window. */
static void pos_of(GLenum mode, int i, float *x, float *y) {
    if (mode == GL_POINTS) {
        *x = 0.5f + (float)(i % W);
        *y = 0.5f + (float)((i / W) % H);
        return;
    }
    if (mode == GL_TRIANGLE_FAN || mode == GL_POLYGON) {
        if (i == 0) {
            *x = W / 2, *y = H / 2;
            return;
        }
        double a = (i - 1) * 0.5;
        *x = (float)(W / 2 + 30 * cos(a)), *y = (float)(H / 2 + 30 * sin(a));
        return;
    }
    *x = (float)(4 + (i / 2) * 8);
    *y = (float)((i & 1) ? 56 : 6 + (i % 3));
}

static int count_of(GLenum mode) { return mode == GL_POINTS ? NPOINTS : mode == GL_TRIANGLE_FAN ? 8 : 14; }

/* The vertices with a glMaterial(GL_EMISSION) before each (lit), or glColor (unlit). A
 * material call also sits before glBegin and between two vertices' other attributes. */
static void draw(GLenum mode, int lit) {
    int n = count_of(mode);
    float e[4];
    if (lit) {
        emission_of(0, e);
        glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, e);
    }
    glBegin(mode);
    for (int i = 0; i < n; i++) {
        float x, y;
        pos_of(mode, i, &x, &y);
        emission_of(i, e);
        if (lit) {
            if (i > 0)
                glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, e);
        } else {
            glColor4fv(e);
        }
        glNormal3f(0, 0, 1);
        glVertex2f(x, y);
    }
    glEnd();
}

static void setup_lit(int on) {
    static const float black[4] = {0, 0, 0, 1};
    if (on) {
        glEnable(GL_LIGHTING);
        glDisable(GL_LIGHT0);
        glLightModelfv(GL_LIGHT_MODEL_AMBIENT, black);
        glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, black);
        glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, black);
        glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, black);
    } else {
        glDisable(GL_LIGHTING);
    }
}

static void compare(const char *name) {
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, fb);
    int diff = 0, maxd = 0, drawn = 0;
    for (int i = 0; i < W * H * 4; i++) {
        int d = abs(fb[i] - ref[i]);
        diff += d > 1;
        if (d > maxd) maxd = d;
    }
    for (int i = 0; i < W * H; i++) drawn += ref[4 * i] || ref[4 * i + 1] || ref[4 * i + 2];
    check(diff == 0 && drawn > 30, name, "every byte within 1 over %d drawn pixels, got %d off (max diff %d)", drawn,
          diff, maxd);
}

static void run(GLenum mode, const char *mname, GLenum shade) {
    glShadeModel(shade);
    const char *sname = shade == GL_FLAT ? "flat" : "smooth";
    glClear(GL_COLOR_BUFFER_BIT);
    setup_lit(0);
    draw(mode, 0);
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, ref);

    glClear(GL_COLOR_BUFFER_BIT);
    setup_lit(1);
    draw(mode, 1);
    compare(N("immediate_%s_%s", mname, sname));

    GLuint l = glGenLists(1);
    glNewList(l, GL_COMPILE);
    draw(mode, 1);
    glEndList();
    glClear(GL_COLOR_BUFFER_BIT);
    glCallList(l);
    compare(N("list_%s_%s", mname, sname));
    glDeleteLists(l, 1);
    setup_lit(0);
}

/* In feedback, each vertex's color is its own emission. */
static void feedback(void) {
    static GLfloat buf[4096];
    setup_lit(1);
    glShadeModel(GL_SMOOTH);
    glFeedbackBuffer(4096, GL_3D_COLOR, buf);
    glRenderMode(GL_FEEDBACK);
    draw(GL_TRIANGLES, 1);
    int n = glRenderMode(GL_RENDER);
    int bad = 0, vertices = 0;
    for (int k = 0; k < n;) {
        if (buf[k] != GL_POLYGON_TOKEN) {
            bad = 1;
            break;
        }
        int nv = (int)buf[k + 1];
        k += 2;
        for (int v = 0; v < nv; v++, k += 7, vertices++) {
            /* Which vertex: its x picks the index (pos_of is 4 + (i / 2) * 8 with y parity). */
            int col = (int)((buf[k] - 4) / 8 + 0.5f), odd = buf[k + 1] > 30;
            int i = col * 2 + odd;
            float e[4];
            emission_of(i, e);
            for (int c = 0; c < 4; c++)
                if (fabs(buf[k + 3 + c] - e[c]) > 1e-5) bad = 1;
        }
    }
    check(!bad && vertices == 12, "feedback_colors_are_each_vertex_emission", "12 vertices with their own emission");
    setup_lit(0);
}

int main(void) {
    static unsigned char buf[W * H * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    if (!check(ctx && OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H), "setup", "a current context"))
        return api_done();
    pixel_ortho(W, H);
    glDisable(GL_DITHER);
    glClearColor(0, 0, 0, 0);
    static const struct {
        GLenum mode;
        const char *name;
    } modes[] = {{GL_POINTS, "POINTS"}, {GL_TRIANGLES, "TRIANGLES"}, {GL_TRIANGLE_STRIP, "TRIANGLE_STRIP"},
                 {GL_QUAD_STRIP, "QUAD_STRIP"}, {GL_TRIANGLE_FAN, "TRIANGLE_FAN"}, {GL_LINE_STRIP, "LINE_STRIP"}};
    for (unsigned m = 0; m < sizeof modes / sizeof modes[0]; m++) {
        run(modes[m].mode, modes[m].name, GL_SMOOTH);
        run(modes[m].mode, modes[m].name, GL_FLAT);
    }
    feedback();
    check_error("no_error", GL_NO_ERROR);
    OSMesaMakeCurrent(NULL, NULL, 0, 0, 0);
    OSMesaDestroyContext(ctx);
    return api_done();
}
