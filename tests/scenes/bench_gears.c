/* bench_gears (benchmark): the classic three-gears scene. Three lit gears (one positional
 * light, GL_FLAT faces and smooth inner cylinders, per-gear material) are built once into
 * display lists; each frame clears, rotates the view and the gears by the frame number and
 * calls the three lists. 1024x768, depth 24. With GEARS_IMMEDIATE defined
 * (bench_gears_immediate.c) the same commands are issued directly every frame instead. */
#include <GL/gl.h>
#include <math.h>

void scene_config(int *width, int *height, int *depth_bits, int *stencil_bits, int *accum_bits)
{
    *width = 1024;
    *height = 768;
    *depth_bits = 24;
    *stencil_bits = 0;
    *accum_bits = 0;
}

/* A gear in the z = +-width/2 slab: a ring from r_in to r_out - depth/2 with `teeth` teeth
 * reaching r_out + depth/2, each tooth a trapezoid over a quarter of its angular period. */
static void gear(float r_in, float r_out, float width, int teeth, float depth)
{
    const float pi = 3.14159265f;
    float r0 = r_in, r1 = r_out - depth / 2.0f, r2 = r_out + depth / 2.0f;
    float da = 2.0f * pi / (float)teeth / 4.0f, hw = 0.5f * width;

    glShadeModel(GL_FLAT);
    glNormal3f(0.0f, 0.0f, 1.0f);
    for (int side = 0; side < 2; side++) {
        float z = side == 0 ? hw : -hw;
        glNormal3f(0.0f, 0.0f, side == 0 ? 1.0f : -1.0f);
        /* Ring face. */
        glBegin(GL_QUAD_STRIP);
        for (int i = 0; i <= teeth; i++) {
            float a = (float)i * 2.0f * pi / (float)teeth;
            float a2 = side == 0 ? a : a + 3.0f * da;
            if (side == 0) {
                glVertex3f(r0 * cosf(a), r0 * sinf(a), z);
                glVertex3f(r1 * cosf(a), r1 * sinf(a), z);
                if (i < teeth) {
                    glVertex3f(r0 * cosf(a), r0 * sinf(a), z);
                    glVertex3f(r1 * cosf(a + 3.0f * da), r1 * sinf(a + 3.0f * da), z);
                }
            } else {
                glVertex3f(r1 * cosf(a), r1 * sinf(a), z);
                glVertex3f(r0 * cosf(a), r0 * sinf(a), z);
                if (i < teeth) {
                    glVertex3f(r1 * cosf(a2), r1 * sinf(a2), z);
                    glVertex3f(r0 * cosf(a), r0 * sinf(a), z);
                }
            }
        }
        glEnd();
        /* Tooth faces. */
        glBegin(GL_QUADS);
        for (int i = 0; i < teeth; i++) {
            float a = (float)i * 2.0f * pi / (float)teeth;
            float p[4][2] = {
                {r1 * cosf(a), r1 * sinf(a)},
                {r2 * cosf(a + da), r2 * sinf(a + da)},
                {r2 * cosf(a + 2.0f * da), r2 * sinf(a + 2.0f * da)},
                {r1 * cosf(a + 3.0f * da), r1 * sinf(a + 3.0f * da)},
            };
            for (int k = 0; k < 4; k++) {
                int q = side == 0 ? k : 3 - k;
                glVertex3f(p[q][0], p[q][1], z);
            }
        }
        glEnd();
    }

    /* Outward faces of the teeth, one normal per face. */
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i < teeth; i++) {
        float a = (float)i * 2.0f * pi / (float)teeth;
        float ang[4] = {a, a + da, a + 2.0f * da, a + 3.0f * da};
        float rad[4] = {r1, r2, r2, r1};
        for (int k = 0; k < 4; k++) {
            float x = rad[k] * cosf(ang[k]), y = rad[k] * sinf(ang[k]);
            float nx, ny;
            if (k == 0) {
                float u = r2 * cosf(ang[1]) - x, v = r2 * sinf(ang[1]) - y, len = sqrtf(u * u + v * v);
                nx = v / len, ny = -u / len;
            } else if (k == 1 || k == 3) {
                nx = cosf(ang[k]), ny = sinf(ang[k]);
            } else {
                float u = r1 * cosf(ang[3]) - x, v = r1 * sinf(ang[3]) - y, len = sqrtf(u * u + v * v);
                nx = v / len, ny = -u / len;
            }
            glNormal3f(nx, ny, 0.0f);
            glVertex3f(x, y, hw);
            glVertex3f(x, y, -hw);
        }
    }
    glVertex3f(r1, 0.0f, hw);
    glVertex3f(r1, 0.0f, -hw);
    glEnd();

    /* Inner cylinder, smooth. */
    glShadeModel(GL_SMOOTH);
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i <= teeth; i++) {
        float a = (float)i * 2.0f * pi / (float)teeth;
        glNormal3f(-cosf(a), -sinf(a), 0.0f);
        glVertex3f(r0 * cosf(a), r0 * sinf(a), -hw);
        glVertex3f(r0 * cosf(a), r0 * sinf(a), hw);
    }
    glEnd();
}

static const float red[4] = {0.8f, 0.1f, 0.0f, 1.0f};
static const float green[4] = {0.0f, 0.8f, 0.2f, 1.0f};
static const float blue[4] = {0.2f, 0.2f, 1.0f, 1.0f};

static void gear1(void) { glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, red); gear(1.0f, 4.0f, 1.0f, 20, 0.7f); }
static void gear2(void) { glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, green); gear(0.5f, 2.0f, 2.0f, 10, 0.7f); }
static void gear3(void) { glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, blue); gear(1.3f, 2.0f, 0.5f, 10, 0.7f); }

void scene_draw(int frame)
{
#ifndef GEARS_IMMEDIATE
    static GLuint lists;
    if (!lists) {
        lists = glGenLists(3);
        glNewList(lists, GL_COMPILE);
        gear1();
        glEndList();
        glNewList(lists + 1, GL_COMPILE);
        gear2();
        glEndList();
        glNewList(lists + 2, GL_COMPILE);
        gear3();
        glEndList();
    }
#endif
    static const float light_pos[4] = {5.0f, 5.0f, 10.0f, 0.0f};
    float angle = 2.0f * (float)frame;
    glViewport(0, 0, 1024, 768);
    glDisable(GL_DITHER);
    glEnable(GL_CULL_FACE);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_NORMALIZE);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0 * 1024.0 / 768.0, 1.0 * 1024.0 / 768.0, -1.0, 1.0, 5.0, 60.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -40.0f);
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);

    glPushMatrix();
    glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(30.0f + 0.5f * (float)frame, 0.0f, 1.0f, 0.0f);

    glPushMatrix();
    glTranslatef(-3.0f, -2.0f, 0.0f);
    glRotatef(angle, 0.0f, 0.0f, 1.0f);
#ifdef GEARS_IMMEDIATE
    gear1();
#else
    glCallList(lists);
#endif
    glPopMatrix();

    glPushMatrix();
    glTranslatef(3.1f, -2.0f, 0.0f);
    glRotatef(-2.0f * angle - 9.0f, 0.0f, 0.0f, 1.0f);
#ifdef GEARS_IMMEDIATE
    gear2();
#else
    glCallList(lists + 1);
#endif
    glPopMatrix();

    glPushMatrix();
    glTranslatef(-3.1f, 4.2f, 0.0f);
    glRotatef(-2.0f * angle - 25.0f, 0.0f, 0.0f, 1.0f);
#ifdef GEARS_IMMEDIATE
    gear3();
#else
    glCallList(lists + 2);
#endif
    glPopMatrix();

    glPopMatrix();
}
