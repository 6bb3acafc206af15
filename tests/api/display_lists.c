/* Display lists (5.4), and sharing lists and texture objects through the OSMesa sharelist.
 * Every image test draws the same commands twice, once issued directly
 * and once through a list, and requires the two images to be equal bit for bit: the
 * reference is always the direct image, never one the list path produced. State tests read
 * back values set by hand-chosen commands, and errors are the spec's (5.4, 2.5). */
#include "check.h"

#define W 64
#define H 64

static unsigned char fb[W * H * 4], ref[W * H * 4];

static void snapshot_ref(void) { glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, ref); }

/* The current image must equal the reference bit for bit, and the reference must show
 * something (so two blank images cannot pass). */
static int compare(const char *name) {
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, fb);
    int diff = 0, drawn = 0, maxd = 0;
    for (int i = 0; i < W * H * 4; i++) {
        int d = abs(fb[i] - ref[i]);
        diff += d != 0;
        if (d > maxd) maxd = d;
    }
    for (int i = 0; i < W * H; i++) drawn += ref[4 * i] != 13 || ref[4 * i + 1] != 13 || ref[4 * i + 2] != 13;
    return check(diff == 0 && drawn > 50, name,
                 "0 differing bytes over %d drawn pixels, got %d differing (max diff %d)", drawn, diff, maxd);
}

static void clear(void) {
    glClearColor(13 / 255.0f, 13 / 255.0f, 13 / 255.0f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

static void reset(void) {
    pixel_ortho(W, H);
    glDisable(GL_DITHER);
    glDisable(GL_LIGHTING);
    glDisable(GL_TEXTURE_2D);
    glDisable(GL_BLEND);
    glDisable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);
    glColor4f(1, 1, 1, 1);
    glNormal3f(0, 0, 1);
    glPointSize(1);
    glLineWidth(1);
    glListBase(0);
    clear();
}

/* A scene with every primitive type, per-vertex colors, state changes and matrices. */
static void scene(void) {
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex2f(2, 2);
    glColor3f(0, 1, 0); glVertex2f(30, 4);
    glColor3f(0, 0, 1); glVertex2f(10, 28);
    glEnd();
    glShadeModel(GL_FLAT);
    glBegin(GL_TRIANGLE_STRIP);
    for (int i = 0; i < 8; i++) {
        glColor3ub((GLubyte)(30 * i), (GLubyte)(200 - 20 * i), 90);
        glVertex2f(34 + 4 * i, (i & 1) ? 4 : 18);
    }
    glEnd();
    glShadeModel(GL_SMOOTH);
    glPushMatrix();
    glTranslatef(40, 40, 0);
    glRotatef(20, 0, 0, 1);
    glBegin(GL_QUADS);
    glColor4f(0.9f, 0.5f, 0.1f, 1); glVertex2f(-8, -8);
    glVertex2f(8, -8);
    glColor4f(0.1f, 0.5f, 0.9f, 1); glVertex2f(8, 8);
    glVertex2f(-8, 8);
    glEnd();
    glPopMatrix();
    glBegin(GL_POLYGON);
    for (int i = 0; i < 7; i++) {
        float a = 6.2831853f * i / 7;
        glColor3f(0.5f + 0.5f * cosf(a), 0.5f + 0.5f * sinf(a), 0.4f);
        glVertex2f(14 + 10 * cosf(a), 46 + 10 * sinf(a));
    }
    glEnd();
    glLineWidth(2);
    glBegin(GL_LINE_LOOP);
    glColor3f(1, 1, 0);
    glVertex2f(2, 62); glVertex2f(30, 58); glVertex2f(20, 36);
    glEnd();
    glLineWidth(1);
    glPointSize(3);
    glBegin(GL_POINTS);
    for (int i = 0; i < 6; i++) {
        glColor3f(i / 6.0f, 1, 1 - i / 6.0f);
        glVertex2f(34 + 5 * i, 60);
    }
    glEnd();
    glPointSize(1);
    glRectf(50, 20, 62, 30);
}

static void test_errors_and_queries(void) {
    drain_errors();
    glNewList(0, GL_COMPILE);
    check_error("newlist_zero_invalid_value", GL_INVALID_VALUE);
    glNewList(1, GL_RENDER);
    check_error("newlist_bad_mode_invalid_enum", GL_INVALID_ENUM);
    glEndList();
    check_error("endlist_without_newlist_invalid_operation", GL_INVALID_OPERATION);
    check_int("genlists_negative_returns_0", 0, glGenLists(-1));
    check_error("genlists_negative_invalid_value", GL_INVALID_VALUE);
    check_int("genlists_zero_returns_0", 0, glGenLists(0));
    check_error("genlists_zero_no_error", GL_NO_ERROR);
    glDeleteLists(1, -1);
    check_error("deletelists_negative_invalid_value", GL_INVALID_VALUE);
    glCallLists(-1, GL_UNSIGNED_BYTE, "");
    check_error("calllists_negative_invalid_value", GL_INVALID_VALUE);
    glCallLists(1, GL_DOUBLE, "\0\0\0\0\0\0\0\0");
    check_error("calllists_bad_type_invalid_enum", GL_INVALID_ENUM);

    GLuint base = glGenLists(3);
    check_true("genlists_nonzero", base != 0, "a nonzero name");
    check_true("genlists_reserves_names", glIsList(base) && glIsList(base + 2), "glIsList true for the range");
    check_true("islist_unused_false", !glIsList(base + 1000), "glIsList false for an unused name");
    GLint v = -1;
    glGetIntegerv(GL_MAX_LIST_NESTING, &v);
    check_true("max_list_nesting_at_least_64", v >= 64, ">= 64");
    glGetIntegerv(GL_LIST_INDEX, &v);
    check_int("list_index_outside_0", 0, v);
    glGetIntegerv(GL_LIST_MODE, &v);
    check_int("list_mode_outside_0", 0, v);

    glNewList(base, GL_COMPILE);
    glGetIntegerv(GL_LIST_INDEX, &v);
    check_int("list_index_while_compiling", base, v);
    glGetIntegerv(GL_LIST_MODE, &v);
    check_hex("list_mode_while_compiling", GL_COMPILE, v);
    glNewList(base + 1, GL_COMPILE);
    check_error("newlist_inside_newlist_invalid_operation", GL_INVALID_OPERATION);
    glGetIntegerv(GL_LIST_INDEX, &v);
    check_int("nested_newlist_keeps_first", base, v);
    glEndList();
    check_error("endlist_no_error", GL_NO_ERROR);
    glBegin(GL_POINTS);
    glNewList(base, GL_COMPILE);
    glEnd();
    check_error("newlist_inside_begin_invalid_operation", GL_INVALID_OPERATION);
    glGetIntegerv(GL_LIST_INDEX, &v);
    check_int("newlist_inside_begin_starts_no_list", 0, v);
    glDeleteLists(base, 3);
    check_true("deletelists_frees", !glIsList(base) && !glIsList(base + 2), "glIsList false after delete");
    drain_errors();
}

/* GL_COMPILE records without executing; errors of compiled commands arise on execution;
 * the 5.4 commands that are not compiled execute at once. */
static void test_compile_semantics(void) {
    reset();
    drain_errors();
    GLuint l = glGenLists(1);
    float c[4];
    glColor4f(0.25f, 0.25f, 0.25f, 1);
    glNewList(l, GL_COMPILE);
    glColor4f(1, 0, 0, 1);
    glEnable(GL_BLEND);
    glEnable(0x1234); /* bad enum: recorded, raised by glCallList */
    glPixelStorei(GL_UNPACK_ALIGNMENT, 2); /* not compiled: executes now */
    GLint align = 0;
    glGetIntegerv(GL_UNPACK_ALIGNMENT, &align); /* glGet executes now */
    GLenum err_in_compile = glGetError();
    GLuint other = glGenLists(1); /* executes now */
    glListBase(7);
    glEndList();
    check_int("compile_pixelstore_executes_now", 2, align);
    check_error("compile_defers_errors", GL_NO_ERROR);
    check_hex("compile_geterror_sees_none", GL_NO_ERROR, err_in_compile);
    check_true("compile_genlists_executes_now", other != 0 && other != l && glIsList(other), "a new name");
    glGetFloatv(GL_CURRENT_COLOR, c);
    check_near("compile_does_not_set_color", 0.25, c[0], 1e-6);
    check_true("compile_does_not_enable", !glIsEnabled(GL_BLEND), "GL_BLEND still off");
    GLint lb = -1;
    glGetIntegerv(GL_LIST_BASE, &lb);
    check_int("compile_does_not_set_list_base", 0, lb);

    glCallList(l);
    check_error("calllist_raises_recorded_error", GL_INVALID_ENUM);
    glGetFloatv(GL_CURRENT_COLOR, c);
    check_near("calllist_sets_color", 1.0, c[0], 1e-6);
    check_true("calllist_enables", glIsEnabled(GL_BLEND), "GL_BLEND on");
    glGetIntegerv(GL_LIST_BASE, &lb);
    check_int("calllist_sets_list_base", 7, lb);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glListBase(0);
    glDisable(GL_BLEND);

    /* GL_COMPILE_AND_EXECUTE: executes while compiling, and the list repeats it. */
    glColor4f(0.25f, 0.25f, 0.25f, 1);
    glNewList(l, GL_COMPILE_AND_EXECUTE);
    glColor4f(0, 1, 0, 1);
    glEndList();
    glGetFloatv(GL_CURRENT_COLOR, c);
    check_near("compile_and_execute_sets_now", 1.0, c[1], 1e-6);
    glColor4f(0.25f, 0.25f, 0.25f, 1);
    glCallList(l);
    glGetFloatv(GL_CURRENT_COLOR, c);
    check_true("redefined_list_replaces_old", c[0] == 0 && c[1] == 1, "the new definition (0, 1, ...)");

    /* GL_LIST_BIT restores glListBase. */
    glListBase(3);
    glPushAttrib(GL_LIST_BIT);
    glListBase(9);
    glPopAttrib();
    glGetIntegerv(GL_LIST_BASE, &lb);
    check_int("list_bit_restores_list_base", 3, lb);
    glListBase(0);
    glDeleteLists(l, 1);
    glDeleteLists(other, 1);
    drain_errors();
}

static void test_scene_images(void) {
    reset();
    scene();
    snapshot_ref();

    GLuint l = glGenLists(4);
    glNewList(l, GL_COMPILE);
    scene();
    glEndList();
    reset();
    glCallList(l);
    compare("list_scene_equals_direct");

    reset();
    glNewList(l + 1, GL_COMPILE_AND_EXECUTE);
    scene();
    glEndList();
    compare("compile_and_execute_image_equals_direct");
    reset();
    glCallList(l + 1);
    compare("compile_and_execute_list_equals_direct");

    /* Nested: l+2 calls l+3, which is defined after l+2 (resolved when executed). */
    glNewList(l + 2, GL_COMPILE);
    glCallList(l + 3);
    glEndList();
    glNewList(l + 3, GL_COMPILE);
    scene();
    glEndList();
    reset();
    glCallList(l + 2);
    compare("nested_list_equals_direct");

    /* Deleted: calling draws nothing; re-created: draws again. */
    glDeleteLists(l + 3, 1);
    reset();
    glCallList(l + 2);
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, fb);
    int drawn = 0;
    for (int i = 0; i < W * H; i++) drawn += fb[4 * i] != 13;
    check_int("deleted_list_draws_nothing", 0, drawn);
    glNewList(l + 3, GL_COMPILE);
    scene();
    glEndList();
    reset();
    glCallList(l + 2);
    compare("recreated_list_equals_direct");
    glDeleteLists(l, 4);
}

/* Attributes a block does not set come from the state when the list runs; those it sets
 * become current after it. */
static void test_attribute_inheritance(void) {
    GLuint l = glGenLists(1);
    glNewList(l, GL_COMPILE);
    glBegin(GL_TRIANGLES);
    glVertex2f(4, 4); /* color not set yet in the block: the caller's */
    glColor3f(0, 0, 1);
    glVertex2f(60, 8);
    glVertex2f(20, 60);
    glColor3f(0.5f, 0.75f, 0.25f); /* after the last vertex: becomes current */
    glEnd();
    glBegin(GL_LINES);
    glVertex2f(2, 40); /* all vertices take the color current here */
    glVertex2f(62, 44);
    glEnd();
    glEndList();

    reset();
    glColor3f(1, 0, 0);
    glBegin(GL_TRIANGLES);
    glVertex2f(4, 4);
    glColor3f(0, 0, 1);
    glVertex2f(60, 8);
    glVertex2f(20, 60);
    glColor3f(0.5f, 0.75f, 0.25f);
    glEnd();
    glBegin(GL_LINES);
    glVertex2f(2, 40);
    glVertex2f(62, 44);
    glEnd();
    snapshot_ref();
    reset();
    glColor3f(1, 0, 0);
    glCallList(l);
    compare("unset_attribute_from_caller");
    float c[4];
    glGetFloatv(GL_CURRENT_COLOR, c);
    check_true("block_leaves_last_color", c[0] == 0.5f && c[1] == 0.75f && c[2] == 0.25f, "(0.5, 0.75, 0.25)");

    /* The same list with another caller color must give another image. */
    reset();
    glColor3f(0, 1, 0);
    glCallList(l);
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, fb);
    int diff = 0;
    for (int i = 0; i < W * H * 4; i++) diff += fb[i] != ref[i];
    check_true("caller_color_changes_image", diff > 0, "a different image");

    /* Lighting with a material change inside glBegin/glEnd (not a pure block). */
    glNewList(l, GL_COMPILE);
    glBegin(GL_QUADS);
    glNormal3f(0, 0, 1);
    glVertex2f(4, 4);
    glVertex2f(30, 4);
    float red[4] = {1, 0.2f, 0.2f, 1}, blue[4] = {0.2f, 0.2f, 1, 1};
    glMaterialfv(GL_FRONT, GL_DIFFUSE, red);
    glVertex2f(30, 30);
    glVertex2f(4, 30);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, blue);
    glNormal3f(0.3f, 0.3f, 0.9f);
    glVertex2f(34, 34);
    glVertex2f(60, 34);
    glVertex2f(60, 60);
    glVertex2f(34, 60);
    glEnd();
    glEndList();
    float grey[4] = {0.8f, 0.8f, 0.8f, 1};
    reset();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, grey);
    glBegin(GL_QUADS);
    glNormal3f(0, 0, 1);
    glVertex2f(4, 4);
    glVertex2f(30, 4);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, red);
    glVertex2f(30, 30);
    glVertex2f(4, 30);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, blue);
    glNormal3f(0.3f, 0.3f, 0.9f);
    glVertex2f(34, 34);
    glVertex2f(60, 34);
    glVertex2f(60, 60);
    glVertex2f(34, 60);
    glEnd();
    snapshot_ref();
    reset();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, grey);
    glCallList(l);
    compare("material_inside_begin_equals_direct");
    glDisable(GL_LIGHTING);

    /* A list of bare vertices called between glBegin and glEnd joins the caller's primitive. */
    glNewList(l, GL_COMPILE);
    glColor3f(1, 0.5f, 0);
    glVertex2f(60, 4);
    glVertex2f(32, 60);
    glEndList();
    reset();
    glBegin(GL_TRIANGLES);
    glVertex2f(4, 4);
    glColor3f(1, 0.5f, 0);
    glVertex2f(60, 4);
    glVertex2f(32, 60);
    glEnd();
    snapshot_ref();
    reset();
    glBegin(GL_TRIANGLES);
    glVertex2f(4, 4);
    glCallList(l);
    glEnd();
    compare("calllist_inside_begin_equals_direct");
    check_error("calllist_inside_begin_no_error", GL_NO_ERROR);
    glDeleteLists(l, 1);
}

/* glCallLists with every type, through glListBase: each name translates by its own amount,
 * so the final modelview tells which lists ran, in which order they cannot matter, but
 * how many times each ran does. */
static void test_call_lists_types(void) {
    reset();
    GLuint base = glGenLists(300);
    /* List base + k translates x by k + 1. */
    for (int k = 0; k < 300; k++) {
        glNewList(base + k, GL_COMPILE);
        glTranslatef((float)(k + 1), 0, 0);
        glEndList();
    }
    struct {
        const char *name;
        GLenum ty;
        unsigned char data[12];
        int n;
        float expect; /* sum of (offset + 1) */
    } cases[] = {
        {"byte", GL_BYTE, {1, 2, 3}, 3, 2 + 3 + 4},
        {"unsigned_byte", GL_UNSIGNED_BYTE, {200, 5}, 2, 201 + 6},
        {"2_bytes", GL_2_BYTES, {1, 2, 0, 7}, 2, 259 + 8},
        {"3_bytes", GL_3_BYTES, {0, 1, 10, 0, 0, 4}, 2, 267 + 5},
        {"4_bytes", GL_4_BYTES, {0, 0, 0, 9, 0, 0, 1, 0}, 2, 10 + 257},
    };
    for (unsigned i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        glLoadIdentity();
        glListBase(base);
        glCallLists(cases[i].n, cases[i].ty, cases[i].data);
        float m[16];
        glGetFloatv(GL_MODELVIEW_MATRIX, m);
        check_near(N("calllists_%s", cases[i].name), cases[i].expect, m[12], 1e-3);
    }
    GLshort s[3] = {4, 9, 299};
    GLushort us[2] = {100, 1};
    GLint iv[2] = {17, 0};
    GLuint uiv[2] = {250, 3};
    GLfloat fv[2] = {2.0f, 11.0f};
    struct {
        const char *name;
        GLenum ty;
        const void *p;
        int n;
        float expect;
    } typed[] = {
        {"short", GL_SHORT, s, 3, 5 + 10 + 300},
        {"unsigned_short", GL_UNSIGNED_SHORT, us, 2, 101 + 2},
        {"int", GL_INT, iv, 2, 18 + 1},
        {"unsigned_int", GL_UNSIGNED_INT, uiv, 2, 251 + 4},
        {"float", GL_FLOAT, fv, 2, 3 + 12},
    };
    for (unsigned i = 0; i < sizeof typed / sizeof typed[0]; i++) {
        glLoadIdentity();
        glListBase(base);
        glCallLists(typed[i].n, typed[i].ty, typed[i].p);
        float m[16];
        glGetFloatv(GL_MODELVIEW_MATRIX, m);
        check_near(N("calllists_%s", typed[i].name), typed[i].expect, m[12], 1e-3);
    }
    /* A negative byte offset reaches below the base. */
    glLoadIdentity();
    glListBase(base + 5);
    GLbyte neg[1] = {-3};
    glCallLists(1, GL_BYTE, neg);
    float m[16];
    glGetFloatv(GL_MODELVIEW_MATRIX, m);
    check_near("calllists_negative_byte", 3, m[12], 1e-3);

    /* glCallLists compiled into a list uses the base current when the list runs. */
    GLuint outer = glGenLists(1);
    GLubyte two[2] = {0, 1};
    glNewList(outer, GL_COMPILE);
    glCallLists(2, GL_UNSIGNED_BYTE, two);
    glEndList();
    glLoadIdentity();
    glListBase(base + 10);
    glCallList(outer);
    glGetFloatv(GL_MODELVIEW_MATRIX, m);
    check_near("compiled_calllists_uses_execution_base", 11 + 12, m[12], 1e-3);

    /* Nesting: a chain of 80 lists, each translating by 1 and calling the next, stops at
     * GL_MAX_LIST_NESTING levels; a list calling itself terminates the same way. */
    GLint maxn = 0;
    glGetIntegerv(GL_MAX_LIST_NESTING, &maxn);
    GLuint chain = glGenLists(80);
    for (int k = 0; k < 80; k++) {
        glNewList(chain + k, GL_COMPILE);
        glTranslatef(1, 0, 0);
        glCallList(chain + k + 1);
        glEndList();
    }
    glLoadIdentity();
    glCallList(chain);
    glGetFloatv(GL_MODELVIEW_MATRIX, m);
    check_near("nesting_stops_at_max_list_nesting", maxn, m[12], 1e-3);
    glNewList(chain, GL_COMPILE);
    glTranslatef(1, 0, 0);
    glCallList(chain);
    glEndList();
    glLoadIdentity();
    glCallList(chain);
    glGetFloatv(GL_MODELVIEW_MATRIX, m);
    check_near("self_recursion_terminates", maxn, m[12], 1e-3);
    check_error("nesting_no_error", GL_NO_ERROR);
    glLoadIdentity();
    glListBase(0);
    glDeleteLists(base, 300);
    glDeleteLists(chain, 80);
    glDeleteLists(outer, 1);
}

/* Pixel data and vertex arrays are dereferenced when the list is compiled (5.4). */
static void test_data_copied_at_compile(void) {
    static GLubyte tex[2 + 8 * 8 * 4]; /* 2 bytes of skip before the image */
    for (int i = 0; i < 64; i++) {
        GLubyte *t = tex + 2 + 4 * i;
        t[0] = (GLubyte)(i * 4), t[1] = (GLubyte)(255 - i * 3), t[2] = (GLubyte)((i % 8) * 30), t[3] = 255;
    }
    GLuint to;
    glGenTextures(1, &to);
    glBindTexture(GL_TEXTURE_2D, to);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);

    reset();
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex + 2);
    glEnable(GL_TEXTURE_2D);
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0); glVertex2f(4, 4);
    glTexCoord2f(1, 0); glVertex2f(60, 4);
    glTexCoord2f(1, 1); glVertex2f(60, 60);
    glTexCoord2f(0, 1); glVertex2f(4, 60);
    glEnd();
    snapshot_ref();

    GLuint l = glGenLists(2);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glNewList(l, GL_COMPILE);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex + 2);
    glEnable(GL_TEXTURE_2D);
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0); glVertex2f(4, 4);
    glTexCoord2f(1, 0); glVertex2f(60, 4);
    glTexCoord2f(1, 1); glVertex2f(60, 60);
    glTexCoord2f(0, 1); glVertex2f(4, 60);
    glEnd();
    glEndList();
    /* Change the client memory and the unpack state after compiling: no effect. */
    memset(tex, 0x55, sizeof tex);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 8);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 3);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 1, 1, 0, GL_RGB, GL_UNSIGNED_BYTE, tex);
    reset();
    glCallList(l);
    compare("teximage_unpacked_at_compile");
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glDisable(GL_TEXTURE_2D);

    /* glDrawArrays and glDrawElements in a list, arrays overwritten after compiling. */
    static float pos[6][2] = {{4, 4}, {40, 6}, {10, 40}, {60, 30}, {50, 60}, {20, 62}};
    static GLubyte col[6][4] = {{255, 0, 0, 255}, {0, 255, 0, 255}, {0, 0, 255, 255},
                                {255, 255, 0, 255}, {0, 255, 255, 255}, {255, 0, 255, 255}};
    static GLushort idx[6] = {5, 4, 3, 2, 1, 0};
    reset();
    glBegin(GL_TRIANGLE_STRIP);
    for (int i = 0; i < 6; i++) glColor4ubv(col[i]), glVertex2fv(pos[i]);
    glEnd();
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 6; i++) glColor4ubv(col[idx[i]]), glVertex2f(pos[idx[i]][0] * 0.5f, pos[idx[i]][1] * 0.5f);
    glEnd();
    snapshot_ref();
    glVertexPointer(2, GL_FLOAT, 0, pos);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, col);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glNewList(l + 1, GL_COMPILE);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 6);
    glPushMatrix();
    glScalef(0.5f, 0.5f, 1);
    glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_SHORT, idx);
    glPopMatrix();
    glEndList();
    glDisableClientState(GL_VERTEX_ARRAY); /* client state: executed, not compiled */
    glDisableClientState(GL_COLOR_ARRAY);
    memset(pos, 0, sizeof pos);
    memset(idx, 0, sizeof idx);
    reset();
    glCallList(l + 1);
    compare("draw_arrays_dereferenced_at_compile");
    check_error("data_lists_no_error", GL_NO_ERROR);
    glDeleteLists(l, 2);
    glDeleteTextures(1, &to);
}

static void textured_quad(GLuint tex) {
    glBindTexture(GL_TEXTURE_2D, tex);
    glEnable(GL_TEXTURE_2D);
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0); glVertex2f(8, 8);
    glTexCoord2f(1, 0); glVertex2f(56, 8);
    glTexCoord2f(1, 1); glVertex2f(56, 56);
    glTexCoord2f(0, 1); glVertex2f(8, 56);
    glEnd();
    glDisable(GL_TEXTURE_2D);
}

/* Lists and texture objects are shared with a context created with a sharelist. */
static void test_sharing(OSMesaContext first, void *buf) {
    GLuint l = glGenLists(1);
    glNewList(l, GL_COMPILE);
    scene();
    glEndList();
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    static const GLubyte texels[4][4] = {{255, 0, 0, 255}, {0, 255, 0, 255}, {0, 0, 255, 255}, {255, 255, 0, 255}};
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    glBindTexture(GL_TEXTURE_2D, 0);
    static unsigned char texref[W * H * 4];
    reset();
    textured_quad(tex);
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, texref);
    reset();
    scene();
    snapshot_ref();

    static unsigned char buf2[W * H * 4];
    OSMesaContext second = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, first);
    OSMesaContext alone = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    check_true("sharing_context_created", second != NULL && alone != NULL, "two contexts");
    OSMesaMakeCurrent(second, buf2, GL_UNSIGNED_BYTE, W, H);
    check_true("shared_islist", glIsList(l), "the first context's list");
    reset();
    glCallList(l);
    compare("shared_list_equals_direct");
    GLuint l2 = glGenLists(1); /* the namespace is shared: a new name, not l */
    check_true("shared_genlists_distinct", l2 != l, "a name other than the first context's list");
    check_true("shared_istexture", glIsTexture(tex), "the first context's texture");
    GLuint tex2;
    glGenTextures(1, &tex2);
    check_true("shared_gentextures_distinct", tex2 != tex, "a texture name other than the first context's");
    glBindTexture(GL_TEXTURE_2D, tex2); /* a name becomes a texture object when bound */
    glBindTexture(GL_TEXTURE_2D, 0);
    memcpy(ref, texref, sizeof ref);
    reset();
    textured_quad(tex);
    compare("shared_texture_equals_first_context");
    OSMesaMakeCurrent(alone, buf2, GL_UNSIGNED_BYTE, W, H);
    check_true("unshared_no_list", !glIsList(l), "no list in an unshared context");
    check_true("unshared_no_texture", !glIsTexture(tex), "no texture object in an unshared context");
    OSMesaMakeCurrent(first, buf, GL_UNSIGNED_BYTE, W, H);
    check_true("second_context_list_visible", glIsList(l2), "the list reserved in the second context");
    OSMesaDestroyContext(second);
    OSMesaDestroyContext(alone);
    check_true("list_survives_sharer_destroy", glIsList(l), "list still there");
    check_true("second_context_texture_visible", glIsTexture(tex2), "the texture name generated in the second context");
    glDeleteLists(l, 1);
    glDeleteLists(l2, 1);
    glDeleteTextures(1, &tex);
    glDeleteTextures(1, &tex2);
}

/* Big blocks (hundreds of vertices: their draws are deferred to the raster threads, which
 * read a list's vertices in place when the block gives every recorded attribute per vertex):
 * lit with normals, textured with texture coordinates, fogged, and one whose first vertices
 * take the caller's color and normal (the block sets them only later, so it is copied). */
static void big_blocks(int late_attributes) {
    static const GLubyte texels[4 * 4 * 4] = {
        255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 0, 255,
        0, 255, 255, 255, 255, 0, 255, 255, 90, 90, 90, 255, 200, 40, 40, 255,
        10, 200, 10, 255, 40, 40, 200, 255, 220, 220, 220, 255, 0, 0, 0, 255,
        255, 128, 0, 255, 128, 0, 255, 255, 0, 128, 255, 255, 128, 255, 0, 255,
    };
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_COLOR_MATERIAL);
    glEnable(GL_TEXTURE_2D);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 0.0f);
    glFogf(GL_FOG_END, 2.0f);
    glColor3f(0.2f, 0.9f, 0.4f);
    glNormal3f(0.3f, 0.3f, 0.9f);
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < 300; i++) {
        float x = (float)(i % 20) * 3.0f, y = (float)(i / 20) * 4.0f;
        if (!late_attributes || i >= 30) {
            glColor3f(0.3f + 0.002f * i, 0.5f, 0.9f - 0.002f * i);
            glNormal3f(0.1f * (i % 5), 0.2f, 0.5f + 0.1f * (i % 4));
        }
        glTexCoord2f(x / 60.0f, y / 60.0f);
        glVertex3f(2 + x, 2 + y, -0.5f);
        glTexCoord2f((x + 3) / 60.0f, y / 60.0f);
        glVertex3f(5 + x, 2 + y, -0.5f);
        glTexCoord2f(x / 60.0f, (y + 4) / 60.0f);
        glVertex3f(2 + x, 6 + y, -0.5f);
    }
    glEnd();
    glDisable(GL_FOG);
    glDisable(GL_TEXTURE_2D);
    glDisable(GL_COLOR_MATERIAL);
    glDisable(GL_LIGHT0);
    glDisable(GL_LIGHTING);
}

static void test_big_blocks(void) {
    GLuint l = glGenLists(2);
    for (int late = 0; late < 2; late++) {
        reset();
        big_blocks(late);
        snapshot_ref();
        glNewList(l + late, GL_COMPILE);
        big_blocks(late);
        glEndList();
        reset();
        glCallList(l + late);
        compare(late ? "big_block_late_attributes_equals_direct" : "big_lit_textured_block_equals_direct");
    }
    glDeleteLists(l, 2);
}

/* A grid mesh sent as independent primitives, so each grid vertex is sent several times
 * (the list replays each chunk's distinct vertices once and assembles by index): lit, with
 * colors and texture coordinates, reaching past the window (vertices outside the view
 * volume change how quads are split), and with vertices at the same position but another
 * color, which must stay apart. */
static void shared_vertex_mesh(GLenum mode) {
    enum { N = 34 };
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_COLOR_MATERIAL);
    glBegin(mode);
    for (int j = 0; j < N - 1; j++) {
        for (int i = 0; i < N - 1; i++) {
            int corner[4][2] = {{i, j}, {i + 1, j}, {i + 1, j + 1}, {i, j + 1}};
            int order[6] = {0, 1, 2, 0, 2, 3};
            int n = mode == GL_QUADS ? 4 : 6;
            for (int k = 0; k < n; k++) {
                int *c = corner[mode == GL_QUADS ? k : order[k]];
                float x = -4.0f + 2.2f * c[0], y = -4.0f + 2.2f * c[1];
                /* Every 7th cell repaints its own corners: same positions, other colors. */
                float tint = (i + j) % 7 == 0 ? 0.5f : 0.0f;
                glColor3f(0.2f + 0.02f * c[0], 0.8f - 0.02f * c[1], tint);
                glNormal3f(0.1f * (c[0] % 3), 0.1f * (c[1] % 4), 1.0f);
                glTexCoord2f(c[0] / 33.0f, c[1] / 33.0f);
                glVertex3f(x, y, -0.25f + 0.01f * ((c[0] + c[1]) % 5));
            }
        }
    }
    glEnd();
    glDisable(GL_COLOR_MATERIAL);
    glDisable(GL_LIGHT0);
    glDisable(GL_LIGHTING);
}

static void test_shared_vertex_meshes(void) {
    GLenum modes[4] = {GL_TRIANGLES, GL_QUADS, GL_LINES, GL_POINTS};
    const char *names[4] = {"shared_vertex_triangles_equal_direct", "shared_vertex_quads_equal_direct",
                            "shared_vertex_lines_equal_direct", "shared_vertex_points_equal_direct"};
    GLuint l = glGenLists(1);
    for (int m = 0; m < 4; m++) {
        reset();
        clear();
        shared_vertex_mesh(modes[m]);
        snapshot_ref();
        glNewList(l, GL_COMPILE);
        shared_vertex_mesh(modes[m]);
        glEndList();
        reset();
        clear();
        glCallList(l);
        compare(names[m]);
    }
    glDeleteLists(l, 1);
}

/* Commands that are not allowed between glBegin and glEnd stay single commands in a list
 * (2.6.3, 5.4): a list holding glRect or glDrawArrays called between glBegin and glEnd raises
 * GL_INVALID_OPERATION and draws nothing of that command, while the list's loose vertices join
 * the primitive in progress; glDrawArrays compiled inside a glBegin block of a
 * GL_COMPILE_AND_EXECUTE list is the error when compiled and whenever the list runs. */
static void test_commands_inside_begin_end(void) {
    static const float quad[4][2] = {{0, 0}, {W, 0}, {W, H}, {0, H}};
    reset();
    drain_errors();
    /* The loose vertices draw the left half green; the rect would cover the window in red. */
    GLuint l = glGenLists(1);
    glNewList(l, GL_COMPILE);
    glColor3f(0, 1, 0);
    glVertex2f(0, 0), glVertex2f(W / 2, 0), glVertex2f(W / 2, H), glVertex2f(0, H);
    glColor3f(1, 0, 0);
    glRectf(0, 0, W, H);
    glEndList();
    check_error("rect_list_compiles", GL_NO_ERROR);
    glBegin(GL_QUADS);
    glCallList(l);
    glEnd();
    check_error("rect_list_inside_begin_end", GL_INVALID_OPERATION);
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, fb);
    check_true("rect_list_loose_vertices_drawn", fb[(H / 2 * W + 4) * 4 + 1] == 255 && fb[(H / 2 * W + 4) * 4] == 0,
               "green at the left");
    check_true("rect_list_rect_not_drawn", fb[(H / 2 * W + W - 4) * 4] == 13, "the clear color at the right");

    clear();
    glVertexPointer(2, GL_FLOAT, 0, quad);
    glEnableClientState(GL_VERTEX_ARRAY);
    glNewList(l, GL_COMPILE);
    glColor3f(0, 1, 0);
    glVertex2f(0, 0), glVertex2f(W / 2, 0), glVertex2f(W / 2, H), glVertex2f(0, H);
    glColor3f(1, 0, 0);
    glDrawArrays(GL_QUADS, 0, 4);
    glEndList();
    glBegin(GL_QUADS);
    glCallList(l);
    glEnd();
    check_error("drawarrays_list_inside_begin_end", GL_INVALID_OPERATION);
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, fb);
    check_true("drawarrays_list_loose_vertices_drawn", fb[(H / 2 * W + 4) * 4 + 1] == 255, "green at the left");
    check_true("drawarrays_list_draw_not_drawn", fb[(H / 2 * W + W - 4) * 4] == 13, "the clear color at the right");

    glNewList(l, GL_COMPILE_AND_EXECUTE);
    glBegin(GL_POINTS);
    glDrawArrays(GL_POINTS, 0, 1);
    glEnd();
    glEndList();
    check_error("drawarrays_in_compile_and_execute_block", GL_INVALID_OPERATION);
    glCallList(l);
    check_error("drawarrays_in_compile_and_execute_block_called", GL_INVALID_OPERATION);
    glNewList(l, GL_COMPILE);
    glBegin(GL_POINTS);
    glRectf(0, 0, 1, 1);
    glEnd();
    glEndList();
    glCallList(l);
    check_error("rect_in_compiled_block_called", GL_INVALID_OPERATION);
    glDisableClientState(GL_VERTEX_ARRAY);

    /* Outside glBegin/glEnd the same lists draw. */
    clear();
    glNewList(l, GL_COMPILE);
    glColor3f(1, 0, 0);
    glRectf(0, 0, W, H);
    glEndList();
    glCallList(l);
    check_error("rect_list_outside", GL_NO_ERROR);
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, fb);
    check_true("rect_list_outside_draws", fb[(H / 2 * W + W - 4) * 4] == 255, "red");
    glDeleteLists(l, 1);
    reset();
}

int main(void) {
    static unsigned char buf[W * H * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H)) {
        printf("FAIL context\n");
        return 1;
    }
    test_errors_and_queries();
    test_compile_semantics();
    test_scene_images();
    test_big_blocks();
    test_shared_vertex_meshes();
    test_attribute_inheritance();
    test_call_lists_types();
    test_data_copied_at_compile();
    test_commands_inside_begin_end();
    test_sharing(ctx, buf);
    OSMesaDestroyContext(ctx);
    return api_done();
}
