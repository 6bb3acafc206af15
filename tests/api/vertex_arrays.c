/* Vertex arrays (2.8) and buffer objects (2.9): every draw path must produce exactly the
 * image of the same vertices sent in immediate mode (bit for bit: the same attributes reach
 * the same vertex stage), and buffer objects must give the spec's errors and query values.
 * The reference image is always the immediate-mode one, so no expected image is produced by
 * the path under test. Buffer reads past a buffer object's store give GL_INVALID_OPERATION
 * and draw nothing (softgl's documented choice; GL 1.5 leaves it undefined). */
#define GL_GLEXT_PROTOTYPES
#include "check.h"

#define W 64
#define H 64
#define NV 48 /* vertices: 16 triangles */

static unsigned char fb[W * H * 4], ref[W * H * 4];
static float pos[NV][4], col[NV][4], nrm[NV][3], tc[NV][4];
static unsigned char colub[NV][4];

static void make_mesh(void) {
    for (int i = 0; i < NV; i++) {
        int t = i / 3, k = i % 3;
        float cx = 8 + 16 * (t % 4), cy = 8 + 16 * (t / 4);
        float a = 2.0944f * k + 0.3f * t;
        pos[i][0] = cx + 9 * cosf(a), pos[i][1] = cy + 9 * sinf(a), pos[i][2] = 0.1f * k - 0.1f, pos[i][3] = 1;
        col[i][0] = (i * 37 % 256) / 255.0f, col[i][1] = (i * 91 % 256) / 255.0f;
        col[i][2] = (i * 53 % 256) / 255.0f, col[i][3] = 1;
        for (int c = 0; c < 4; c++) colub[i][c] = (unsigned char)(col[i][c] * 255 + 0.5f);
        nrm[i][0] = 0.3f * cosf(a), nrm[i][1] = 0.3f * sinf(a), nrm[i][2] = 0.9f;
        tc[i][0] = 0.1f * k + 0.05f * t, tc[i][1] = 0.7f - 0.2f * k, tc[i][2] = 0, tc[i][3] = 1;
    }
}

static void setup_state(int light, int tex) {
    pixel_ortho(W, H);
    glDisable(GL_DITHER);
    glClearColor(0.1f, 0.1f, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    if (light) {
        glEnable(GL_LIGHTING);
        glEnable(GL_LIGHT0);
        glEnable(GL_COLOR_MATERIAL);
    } else {
        glDisable(GL_LIGHTING);
    }
    if (tex)
        glEnable(GL_TEXTURE_2D);
    else
        glDisable(GL_TEXTURE_2D);
}

/* Immediate mode with the attribute set of an interleaved format: t/c/n/v sizes (c: 0 none,
 * 1 = 4ub, 3 = 3f, 4 = 4f). */
static void immediate(int t, int c, int n, int v) {
    glBegin(GL_TRIANGLES);
    for (int i = 0; i < NV; i++) {
        if (t == 2) glTexCoord2fv(tc[i]);
        if (t == 4) glTexCoord4fv(tc[i]);
        if (c == 1) glColor4ubv(colub[i]);
        if (c == 3) glColor3fv(col[i]);
        if (c == 4) glColor4fv(col[i]);
        if (n) glNormal3fv(nrm[i]);
        if (v == 2) glVertex2fv(pos[i]);
        if (v == 3) glVertex3fv(pos[i]);
        if (v == 4) glVertex4fv(pos[i]);
    }
    glEnd();
}

static int compare(const char *name) {
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, fb);
    int diff = 0, nonbg = 0;
    for (int i = 0; i < W * H * 4; i++) diff += fb[i] != ref[i];
    for (int i = 0; i < W * H; i++) nonbg += ref[4 * i] != 26 || ref[4 * i + 1] != 26;
    return check(diff == 0 && nonbg > 100, name, "0 differing bytes over %d drawn pixels, got %d differing", nonbg,
                 diff);
}

static void snapshot_ref(void) { glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, ref); }

static void disable_arrays(void) {
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
}

static GLuint tex;

static void make_texture(void) {
    unsigned char t[8 * 8 * 4];
    for (int i = 0; i < 64; i++) t[4 * i] = (unsigned char)(i * 4), t[4 * i + 1] = (unsigned char)(255 - i * 3),
                                 t[4 * i + 2] = (unsigned char)((i & 9) * 20), t[4 * i + 3] = 255;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, t);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
}

static void interleaved_formats(void) {
    static const struct { GLenum f; const char *name; int t, c, n, v; } F[14] = {
        {GL_V2F, "V2F", 0, 0, 0, 2},
        {GL_V3F, "V3F", 0, 0, 0, 3},
        {GL_C4UB_V2F, "C4UB_V2F", 0, 1, 0, 2},
        {GL_C4UB_V3F, "C4UB_V3F", 0, 1, 0, 3},
        {GL_C3F_V3F, "C3F_V3F", 0, 3, 0, 3},
        {GL_N3F_V3F, "N3F_V3F", 0, 0, 1, 3},
        {GL_C4F_N3F_V3F, "C4F_N3F_V3F", 0, 4, 1, 3},
        {GL_T2F_V3F, "T2F_V3F", 2, 0, 0, 3},
        {GL_T4F_V4F, "T4F_V4F", 4, 0, 0, 4},
        {GL_T2F_C4UB_V3F, "T2F_C4UB_V3F", 2, 1, 0, 3},
        {GL_T2F_C3F_V3F, "T2F_C3F_V3F", 2, 3, 0, 3},
        {GL_T2F_N3F_V3F, "T2F_N3F_V3F", 2, 0, 1, 3},
        {GL_T2F_C4F_N3F_V3F, "T2F_C4F_N3F_V3F", 2, 4, 1, 3},
        {GL_T4F_C4F_N3F_V4F, "T4F_C4F_N3F_V4F", 4, 4, 1, 4},
    };
    static unsigned char data[NV * 64];
    for (int k = 0; k < 14; k++) {
        int t = F[k].t, c = F[k].c, n = F[k].n, v = F[k].v;
        int stride = 4 * t + (c == 1 ? 4 : 4 * c) + 12 * n + 4 * v;
        for (int i = 0; i < NV; i++) {
            unsigned char *p = data + i * stride;
            memcpy(p, tc[i], 4 * t), p += 4 * t;
            if (c == 1) memcpy(p, colub[i], 4), p += 4;
            else memcpy(p, col[i], 4 * c), p += 4 * c;
            if (n) memcpy(p, nrm[i], 12), p += 12;
            memcpy(p, pos[i], 4 * v);
        }
        glColor4f(1, 1, 1, 1);
        glNormal3f(0, 0, 1);
        glTexCoord4f(0, 0, 0, 1);
        setup_state(n, t);
        immediate(t, c, n, v);
        snapshot_ref();
        glColor4f(1, 1, 1, 1);
        glNormal3f(0, 0, 1);
        glTexCoord4f(0, 0, 0, 1);
        setup_state(n, t);
        glInterleavedArrays(F[k].f, 0, data);
        glDrawArrays(GL_TRIANGLES, 0, NV);
        compare(N("interleaved_%s", F[k].name));
        disable_arrays();
    }
    /* A non-zero stride (padding after each vertex) selects the same elements. */
    static float padded[NV][6];
    for (int i = 0; i < NV; i++) memcpy(padded[i], pos[i], 12), padded[i][3] = padded[i][4] = padded[i][5] = -1e9f;
    glColor4f(1, 1, 1, 1);
    setup_state(0, 0);
    immediate(0, 0, 0, 3);
    snapshot_ref();
    setup_state(0, 0);
    glInterleavedArrays(GL_V3F, 24, padded);
    glDrawArrays(GL_TRIANGLES, 0, NV);
    compare("interleaved_V3F_stride24");
    disable_arrays();
}

static void set_arrays(const void *p, const void *c, const void *n, const void *t) {
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(3, GL_FLOAT, 16, p);
    glEnableClientState(GL_COLOR_ARRAY);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, c);
    glEnableClientState(GL_NORMAL_ARRAY);
    glNormalPointer(GL_FLOAT, 0, n);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glTexCoordPointer(2, GL_FLOAT, 16, t);
}

static void draw_paths(void) {
    /* reference: lit, textured, ub colors, 3-component positions */
    setup_state(1, 1);
    immediate(2, 1, 1, 3);
    snapshot_ref();

    setup_state(1, 1);
    set_arrays(pos, colub, nrm, tc);
    glDrawArrays(GL_TRIANGLES, 0, NV);
    compare("drawarrays_client");

    setup_state(1, 1);
    for (int i = 0; i < NV; i += 3) {
        glBegin(GL_TRIANGLES);
        glArrayElement(i), glArrayElement(i + 1), glArrayElement(i + 2);
        glEnd();
    }
    compare("arrayelement");

    /* the same triangles by index: reversed storage, indices undo it */
    static float rpos[NV][4], rnrm[NV][3], rtc[NV][4];
    static unsigned char rcol[NV][4];
    static GLubyte iub[NV];
    static GLushort ius[NV];
    static GLuint iui[NV];
    for (int i = 0; i < NV; i++) {
        int j = NV - 1 - i;
        memcpy(rpos[j], pos[i], 16), memcpy(rnrm[j], nrm[i], 12), memcpy(rtc[j], tc[i], 16), memcpy(rcol[j], colub[i], 4);
        iub[i] = (GLubyte)j, ius[i] = (GLushort)j, iui[i] = (GLuint)j;
    }
    set_arrays(rpos, rcol, rnrm, rtc);
    setup_state(1, 1);
    glDrawElements(GL_TRIANGLES, NV, GL_UNSIGNED_BYTE, iub);
    compare("drawelements_ubyte");
    setup_state(1, 1);
    glDrawElements(GL_TRIANGLES, NV, GL_UNSIGNED_SHORT, ius);
    compare("drawelements_ushort");
    setup_state(1, 1);
    glDrawRangeElements(GL_TRIANGLES, 0, NV - 1, NV, GL_UNSIGNED_INT, iui);
    compare("drawrangeelements_uint");
    setup_state(1, 1);
    {
        GLsizei cnt[2] = {24, 24};
        const GLvoid *ix[2] = {ius, ius + 24};
        glMultiDrawElements(GL_TRIANGLES, cnt, GL_UNSIGNED_SHORT, ix, 2);
    }
    compare("multidrawelements");
    set_arrays(pos, colub, nrm, tc);
    setup_state(1, 1);
    {
        GLint first[3] = {0, 18, 30};
        GLsizei cnt[3] = {18, 12, 18};
        glMultiDrawArrays(GL_TRIANGLES, first, cnt, 3);
    }
    compare("multidrawarrays");

    /* buffer objects: positions+texcoords in one VBO, colors and normals in another */
    GLuint b[3];
    glGenBuffers(3, b);
    glBindBuffer(GL_ARRAY_BUFFER, b[0]);
    glBufferData(GL_ARRAY_BUFFER, sizeof pos + sizeof tc, NULL, GL_STATIC_DRAW);
    glBufferSubData(GL_ARRAY_BUFFER, 0, sizeof pos, pos);
    glBufferSubData(GL_ARRAY_BUFFER, sizeof pos, sizeof tc, tc);
    glVertexPointer(3, GL_FLOAT, 16, (void *)0);
    glTexCoordPointer(2, GL_FLOAT, 16, (void *)sizeof pos);
    glBindBuffer(GL_ARRAY_BUFFER, b[1]);
    glBufferData(GL_ARRAY_BUFFER, sizeof colub + sizeof nrm, NULL, GL_DYNAMIC_DRAW);
    unsigned char *m = glMapBuffer(GL_ARRAY_BUFFER, GL_WRITE_ONLY);
    check_true("map_pointer", m != NULL, "non-null");
    if (m) memcpy(m, colub, sizeof colub), memcpy(m + sizeof colub, nrm, sizeof nrm);
    {
        GLint mapped = 0;
        void *mp = NULL;
        glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_MAPPED, &mapped);
        glGetBufferPointerv(GL_ARRAY_BUFFER, GL_BUFFER_MAP_POINTER, &mp);
        check_int("buffer_mapped", 1, mapped);
        check_ptr("buffer_map_pointer", m, mp);
    }
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, (void *)0);
    glNormalPointer(GL_FLOAT, 0, (void *)sizeof colub);
    /* drawing from a mapped buffer is an error and draws nothing */
    setup_state(1, 1);
    glDrawArrays(GL_TRIANGLES, 0, NV);
    check_error("draw_while_mapped", GL_INVALID_OPERATION);
    check_int("unmap", GL_TRUE, glUnmapBuffer(GL_ARRAY_BUFFER));
    check_int("unmap_again_false", GL_FALSE, glUnmapBuffer(GL_ARRAY_BUFFER));
    check_error("unmap_again", GL_INVALID_OPERATION);
    setup_state(1, 1);
    glDrawArrays(GL_TRIANGLES, 0, NV);
    compare("drawarrays_vbo");
    {
        GLint vb = 0, cb = 0, ab = 0;
        glGetIntegerv(GL_VERTEX_ARRAY_BUFFER_BINDING, &vb);
        glGetIntegerv(GL_COLOR_ARRAY_BUFFER_BINDING, &cb);
        glGetIntegerv(GL_ARRAY_BUFFER_BINDING, &ab);
        check_int("vertex_array_buffer_binding", b[0], vb);
        check_int("color_array_buffer_binding", b[1], cb);
        check_int("array_buffer_binding", b[1], ab);
    }
    /* indices in an element array buffer, offset 2 * 12 bytes into it */
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, b[2]);
    {
        GLuint idx[NV + 12];
        for (int i = 0; i < 12; i++) idx[i] = 999999;
        for (int i = 0; i < NV; i++) idx[12 + i] = (GLuint)i;
        glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof idx, idx, GL_STATIC_DRAW);
    }
    setup_state(1, 1);
    glDrawElements(GL_TRIANGLES, NV, GL_UNSIGNED_INT, (void *)(12 * sizeof(GLuint)));
    compare("drawelements_vbo");
    /* reading past the store: error, nothing drawn */
    setup_state(1, 1);
    glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_INT, (void *)0);
    check_error("index_past_vbo", GL_INVALID_OPERATION);
    glDrawElements(GL_TRIANGLES, NV, GL_UNSIGNED_INT, (void *)(13 * sizeof(GLuint)));
    check_error("indices_past_store", GL_INVALID_OPERATION);
    glDrawArrays(GL_TRIANGLES, 3, NV);
    check_error("drawarrays_past_vbo", GL_INVALID_OPERATION);
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, fb);
    {
        int drawn = 0;
        for (int i = 0; i < W * H; i++) drawn += fb[4 * i] != 26 || fb[4 * i + 1] != 26;
        check_int("nothing_drawn_on_error", 0, drawn);
    }
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);

    /* queries and errors */
    {
        GLint v = 0;
        glBindBuffer(GL_ARRAY_BUFFER, b[0]);
        glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, &v);
        check_int("buffer_size", (long long)(sizeof pos + sizeof tc), v);
        glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_USAGE, &v);
        check_int("buffer_usage", GL_STATIC_DRAW, v);
        glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_ACCESS, &v);
        check_int("buffer_access", GL_READ_WRITE, v);
        float back[4] = {0};
        glGetBufferSubData(GL_ARRAY_BUFFER, 16, 16, back);
        check_near("getbuffersubdata", pos[1][0], back[0], 0);
        glBufferSubData(GL_ARRAY_BUFFER, sizeof pos + sizeof tc - 4, 8, back);
        check_error("subdata_past_end", GL_INVALID_VALUE);
        glBufferSubData(GL_ARRAY_BUFFER, -1, 4, back);
        check_error("subdata_negative_offset", GL_INVALID_VALUE);
        glBufferData(GL_ARRAY_BUFFER, -1, NULL, GL_STATIC_DRAW);
        check_error("bufferdata_negative_size", GL_INVALID_VALUE);
        glBufferData(GL_ARRAY_BUFFER, 4, NULL, GL_TEXTURE_2D);
        check_error("bufferdata_bad_usage", GL_INVALID_ENUM);
        glBindBuffer(GL_TEXTURE_2D, b[0]);
        check_error("bind_bad_target", GL_INVALID_ENUM);
        glMapBuffer(GL_ARRAY_BUFFER, GL_TEXTURE_2D);
        check_error("map_bad_access", GL_INVALID_ENUM);
        glMapBuffer(GL_ARRAY_BUFFER, GL_READ_ONLY);
        glMapBuffer(GL_ARRAY_BUFFER, GL_READ_ONLY);
        check_error("map_twice", GL_INVALID_OPERATION);
        glBufferSubData(GL_ARRAY_BUFFER, 0, 4, back);
        check_error("subdata_while_mapped", GL_INVALID_OPERATION);
        glUnmapBuffer(GL_ARRAY_BUFFER);
        glBindBuffer(GL_ARRAY_BUFFER, 0);
        glBufferData(GL_ARRAY_BUFFER, 4, NULL, GL_STATIC_DRAW);
        check_error("bufferdata_no_buffer", GL_INVALID_OPERATION);
        glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, &v);
        check_error("getparam_no_buffer", GL_INVALID_OPERATION);
        check_int("isbuffer", 1, glIsBuffer(b[0]));
        glBindBuffer(GL_ARRAY_BUFFER, b[1]);
        glDeleteBuffers(3, b);
        check_int("isbuffer_deleted", 0, glIsBuffer(b[0]));
        glGetIntegerv(GL_ARRAY_BUFFER_BINDING, &v);
        check_int("binding_reverts_on_delete", 0, v);
        glGetIntegerv(GL_VERTEX_ARRAY_BUFFER_BINDING, &v);
        check_int("array_binding_reverts_on_delete", 0, v);
        check_error("no_stray_error", GL_NO_ERROR);
    }
    disable_arrays();
}

/* glMultiDrawArrays/Elements stand for a sequence of glDrawArrays/Elements, and a command in
 * error has no effect (2.5): with one bad primitive among good ones nothing is drawn. */
static int blank(void) {
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, fb);
    for (int i = 0; i < W * H * 4; i++)
        if (fb[i] != 0)
            return 0;
    return 1;
}

static void multi_draw_errors(void) {
    static const float quad[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    static const GLubyte ix[4] = {0, 1, 2, 3};
    disable_arrays();
    glDisable(GL_LIGHTING);
    glDisable(GL_TEXTURE_2D);
    glColor3f(1, 1, 1);
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, quad);
    glClearColor(0, 0, 0, 0);

    static const GLint first[2] = {0, 0};
    static const GLsizei count[2] = {4, -1};
    glClear(GL_COLOR_BUFFER_BIT);
    drain_errors();
    glMultiDrawArrays(GL_TRIANGLE_FAN, first, count, 2);
    check_error("MultiDrawArrays_negative_second_count", GL_INVALID_VALUE);
    check_true("MultiDrawArrays_negative_second_count_draws_nothing", blank(), "a blank image");
    static const GLint bad_first[2] = {0, -1};
    static const GLsizei four[2] = {4, 4};
    glMultiDrawArrays(GL_TRIANGLE_FAN, bad_first, four, 2);
    check_error("MultiDrawArrays_negative_second_first", GL_INVALID_VALUE);
    check_true("MultiDrawArrays_negative_second_first_draws_nothing", blank(), "a blank image");
    glMultiDrawArrays(GL_TRIANGLE_FAN, first, four, -1);
    check_error("MultiDrawArrays_negative_primcount", GL_INVALID_VALUE);

    const GLvoid *ixs[2] = {ix, ix};
    glMultiDrawElements(GL_TRIANGLE_FAN, count, GL_UNSIGNED_BYTE, ixs, 2);
    check_error("MultiDrawElements_negative_second_count", GL_INVALID_VALUE);
    check_true("MultiDrawElements_negative_second_count_draws_nothing", blank(), "a blank image");
    /* With an element buffer: the second range runs past its 4 bytes. */
    GLuint eb;
    glGenBuffers(1, &eb);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, eb);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof ix, ix, GL_STATIC_DRAW);
    const GLvoid *offs[2] = {(const GLvoid *)0, (const GLvoid *)2};
    glMultiDrawElements(GL_TRIANGLE_FAN, four, GL_UNSIGNED_BYTE, offs, 2);
    check_error("MultiDrawElements_second_range_outside_buffer", GL_INVALID_OPERATION);
    check_true("MultiDrawElements_second_range_outside_buffer_draws_nothing", blank(), "a blank image");
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    glDeleteBuffers(1, &eb);
    /* The good case draws. */
    glMultiDrawArrays(GL_TRIANGLE_FAN, first, four, 1);
    check_error("MultiDrawArrays_good_no_error", GL_NO_ERROR);
    check_true("MultiDrawArrays_good_draws", !blank(), "a drawn image");
    disable_arrays();
}

/* After glDrawArrays/glDrawElements the current values of enabled arrays are indeterminate
 * (2.8); softgl leaves them as they were, as Mesa does (docs/COVERAGE.md). glArrayElement is
 * the attribute commands, so it sets them. */
static void current_after_draws(void) {
    static const float quad[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    static const GLubyte red[4][4] = {{255, 0, 0, 255}, {255, 0, 0, 255}, {255, 0, 0, 255}, {255, 0, 0, 255}};
    static const float nrm[4][3] = {{1, 0, 0}, {1, 0, 0}, {1, 0, 0}, {1, 0, 0}};
    static const float tex[4][2] = {{0.5f, 0.25f}, {0.5f, 0.25f}, {0.5f, 0.25f}, {0.5f, 0.25f}};
    static const GLubyte ix[4] = {0, 1, 2, 3};
    disable_arrays();
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, quad);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, red);
    glNormalPointer(GL_FLOAT, 0, nrm);
    glTexCoordPointer(2, GL_FLOAT, 0, tex);
    for (int path = 0; path < 3; path++) {
        glColor4f(0.25f, 0.5f, 0.75f, 1);
        glNormal3f(0, 0, 1);
        glTexCoord2f(0, 0);
        const char *name = path == 0 ? "DrawArrays" : path == 1 ? "DrawElements" : "DrawRangeElements";
        if (path == 0)
            glDrawArrays(GL_QUADS, 0, 4);
        else if (path == 1)
            glDrawElements(GL_QUADS, 4, GL_UNSIGNED_BYTE, ix);
        else
            glDrawRangeElements(GL_QUADS, 0, 3, 4, GL_UNSIGNED_BYTE, ix);
        float c[4], n[3], t[4];
        glGetFloatv(GL_CURRENT_COLOR, c);
        glGetFloatv(GL_CURRENT_NORMAL, n);
        glGetFloatv(GL_CURRENT_TEXTURE_COORDS, t);
        check(c[0] == 0.25f && c[1] == 0.5f && c[2] == 0.75f, N("%s_keeps_current_color", name),
              "expected (0.25, 0.5, 0.75), got (%g, %g, %g)", c[0], c[1], c[2]);
        check(n[0] == 0 && n[2] == 1, N("%s_keeps_current_normal", name), "expected (0, 0, 1), got (%g, %g, %g)", n[0],
              n[1], n[2]);
        check(t[0] == 0 && t[1] == 0, N("%s_keeps_current_texcoord", name), "expected (0, 0), got (%g, %g)", t[0],
              t[1]);
    }
    glColor4f(0.25f, 0.5f, 0.75f, 1);
    glBegin(GL_POINTS);
    glArrayElement(2);
    glEnd();
    float c[4];
    glGetFloatv(GL_CURRENT_COLOR, c);
    check(c[0] == 1 && c[1] == 0 && c[2] == 0, "ArrayElement_sets_current_color", "expected (1, 0, 0), got (%g, %g, %g)",
          c[0], c[1], c[2]);
    disable_arrays();
    glColor4f(1, 1, 1, 1);
}

int main(void) {
    static unsigned char target[W * H * 4];
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, target, GL_UNSIGNED_BYTE, W, H)) {
        printf("FAIL context\n");
        return 1;
    }
    make_mesh();
    make_texture();
    interleaved_formats();
    draw_paths();
    multi_draw_errors();
    current_after_draws();
    OSMesaDestroyContext(ctx);
    return api_done();
}
