/* The state-combination sweep's scene (examples/bench.rs --sweep): one workload drawn under
 * the state the SOFTGL_SWEEP environment variable names, so the same scene measures every
 * combination on softgl and on Mesa. SOFTGL_SWEEP is a space-separated list of key=value
 * settings over a baseline (perspective projection, smooth shading, depth test LEQUAL with
 * writes, nothing else enabled):
 *
 *   work=full|small     20 full-screen quads tilted in z, or 64 x 48 cells of two small
 *                       triangles each (16 x 16 pixels per cell), 4 layers
 *   prim=fill|lines|points   the workload's cells drawn as triangles, as their outlines (GL_LINES), or
 *                       as one point per vertex
 *   proj=persp|ortho  shade=smooth|flat
 *   depth=off|less|lequal|lequal_nowrite
 *   blend=off|over|add|modulate   (SRC_ALPHA,ONE_MINUS_SRC_ALPHA / ONE,ONE / DST_COLOR,ZERO)
 *   fog=off|linear|exp|exp2|linear_vertex|coord   (per fragment; GL_FASTEST; fog coordinates)
 *   alpha=off|on        GL_GREATER 0.3
 *   tex=off|modulate|replace|decal|blend|add|two|combine
 *   filter=nearest|linear|trilinear   fmt=rgba|rgb|luminance|alpha
 *   light=0|1|8  twoside=0|1  local=0|1  colormat=0|1
 *   stencil=0|1  offset=0|1  stipple=0|1  scissor=0|1  cmask=0|1  logic=0|1
 *   width=N (lines and points)  smooth=0|1 (antialiased lines/points)  lstipple=0|1
 * 1024x768, depth 24, stencil 8. */
#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define W 1024
#define H 768

static char cfg[1024];

/* The value of `key` in SOFTGL_SWEEP, or `def`; the result stays valid for the next 7 calls. */
static const char *opt(const char *key, const char *def)
{
    static char vals[8][64];
    static int next;
    char *val = vals[next++ & 7];
    size_t kl = strlen(key);
    for (const char *p = cfg; *p;) {
        while (*p == ' ')
            p++;
        if (strncmp(p, key, kl) == 0 && p[kl] == '=') {
            const char *v = p + kl + 1;
            size_t n = strcspn(v, " ");
            if (n >= sizeof vals[0])
                n = sizeof vals[0] - 1;
            memcpy(val, v, n);
            val[n] = 0;
            return val;
        }
        p += strcspn(p, " ");
    }
    return def;
}

static int is(const char *key, const char *def, const char *v) { return strcmp(opt(key, def), v) == 0; }
static int num(const char *key, int def)
{
    const char *v = opt(key, NULL);
    return v ? atoi(v) : def;
}

void scene_config(int *width, int *height, int *depth_bits, int *stencil_bits, int *accum_bits)
{
    const char *e = getenv("SOFTGL_SWEEP");
    snprintf(cfg, sizeof cfg, "%s", e ? e : "");
    *width = W;
    *height = H;
    *depth_bits = 24;
    *stencil_bits = 8;
    *accum_bits = 0;
}

static GLuint tex[2];

/* A 256 x 256 texture (and its mipmaps) in `fmt`: a smooth color pattern with a fine checker,
 * so every filter does work and magnification and minification both occur. */
static void make_texture(GLuint name, GLenum fmt, int seed)
{
    static unsigned char img[256 * 256 * 4];
    glBindTexture(GL_TEXTURE_2D, name);
    int comps = fmt == GL_RGBA ? 4 : fmt == GL_RGB ? 3 : 1;
    for (int level = 0, s = 256; s >= 1; level++, s /= 2) {
        for (int y = 0; y < s; y++)
            for (int x = 0; x < s; x++) {
                float u = (x + 0.5f) / s, v = (y + 0.5f) / s;
                int chk = ((x * 256 / s) / 8 + (y * 256 / s) / 8 + seed) & 1;
                unsigned char c[4] = {(unsigned char)(255 * u), (unsigned char)(255 * v),
                                      (unsigned char)(chk ? 230 : 40), (unsigned char)(128 + 127 * chk)};
                for (int k = 0; k < comps; k++)
                    img[(y * s + x) * comps + k] = comps == 1 ? c[3 - 2 * seed] : c[k];
            }
        glTexImage2D(GL_TEXTURE_2D, level, fmt, s, s, 0, fmt, GL_UNSIGNED_BYTE, img);
    }
    GLenum mag = is("filter", "linear", "nearest") ? GL_NEAREST : GL_LINEAR;
    GLenum min = is("filter", "linear", "nearest") ? GL_NEAREST
                 : is("filter", "linear", "trilinear") ? GL_LINEAR_MIPMAP_LINEAR
                                                        : GL_LINEAR;
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, mag);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, min);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
}

static void setup_texture(void)
{
    const char *t = opt("tex", "off");
    if (strcmp(t, "off") == 0)
        return;
    const char *f = opt("fmt", "rgba");
    GLenum fmt = strcmp(f, "rgb") == 0 ? GL_RGB : strcmp(f, "luminance") == 0 ? GL_LUMINANCE
                 : strcmp(f, "alpha") == 0 ? GL_ALPHA : GL_RGBA;
    static const GLfloat env_color[4] = {0.2f, 0.4f, 0.9f, 1.0f};
    int units = strcmp(t, "two") == 0 ? 2 : 1;
    glGenTextures(units, tex);
    for (int u = 0; u < units; u++) {
        glActiveTexture(GL_TEXTURE0 + u);
        make_texture(tex[u], u == 0 ? fmt : GL_LUMINANCE, u);
        glEnable(GL_TEXTURE_2D);
        GLenum mode = strcmp(t, "replace") == 0 ? GL_REPLACE : strcmp(t, "decal") == 0 ? GL_DECAL
                      : strcmp(t, "blend") == 0 ? GL_BLEND : strcmp(t, "add") == 0 ? GL_ADD
                      : strcmp(t, "combine") == 0 ? GL_COMBINE : GL_MODULATE;
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, mode);
        glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, env_color);
        if (mode == GL_COMBINE) {
            glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_INTERPOLATE);
            glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_TEXTURE);
            glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_PRIMARY_COLOR);
            glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE2_RGB, GL_CONSTANT);
            glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND2_RGB, GL_SRC_ALPHA);
            glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_MODULATE);
        }
    }
    glActiveTexture(GL_TEXTURE0);
}

static void setup_state(void)
{
    glDisable(GL_DITHER);
    glViewport(0, 0, W, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (is("proj", "persp", "ortho"))
        glOrtho(-1, 1, -1, 1, 1, 30);
    else
        glFrustum(-0.2, 0.2, -0.15, 0.15, 1, 30);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glShadeModel(is("shade", "smooth", "flat") ? GL_FLAT : GL_SMOOTH);

    const char *d = opt("depth", "lequal");
    if (strcmp(d, "off") == 0) {
        glDisable(GL_DEPTH_TEST);
    } else {
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(strcmp(d, "less") == 0 ? GL_LESS : GL_LEQUAL);
        glDepthMask(strcmp(d, "lequal_nowrite") == 0 ? GL_FALSE : GL_TRUE);
    }
    const char *b = opt("blend", "off");
    if (strcmp(b, "off") != 0) {
        glEnable(GL_BLEND);
        if (strcmp(b, "add") == 0)
            glBlendFunc(GL_ONE, GL_ONE);
        else if (strcmp(b, "modulate") == 0)
            glBlendFunc(GL_DST_COLOR, GL_ZERO);
        else
            glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    }
    const char *f = opt("fog", "off");
    if (strcmp(f, "off") != 0) {
        static const GLfloat fogc[4] = {0.5f, 0.55f, 0.6f, 1.0f};
        glEnable(GL_FOG);
        glFogfv(GL_FOG_COLOR, fogc);
        glFogi(GL_FOG_MODE, strcmp(f, "exp") == 0 ? GL_EXP : strcmp(f, "exp2") == 0 ? GL_EXP2 : GL_LINEAR);
        glFogf(GL_FOG_DENSITY, strcmp(f, "exp2") == 0 ? 0.08f : 0.12f);
        glFogf(GL_FOG_START, 1.0f);
        glFogf(GL_FOG_END, 28.0f);
        glHint(GL_FOG_HINT, strcmp(f, "linear_vertex") == 0 ? GL_FASTEST : GL_DONT_CARE);
        glFogi(GL_FOG_COORD_SRC, strcmp(f, "coord") == 0 ? GL_FOG_COORD : GL_FRAGMENT_DEPTH);
    }
    if (is("alpha", "off", "on")) {
        glEnable(GL_ALPHA_TEST);
        glAlphaFunc(GL_GREATER, 0.3f);
    }
    setup_texture();
    int lights = num("light", 0);
    if (lights > 0) {
        glEnable(GL_LIGHTING);
        for (int i = 0; i < lights; i++) {
            GLfloat pos[4] = {cosf(i * 0.8f) * 3, sinf(i * 0.8f) * 3, 2.0f, i % 2 ? 1.0f : 0.0f};
            GLfloat dif[4] = {0.6f - 0.05f * i, 0.5f, 0.3f + 0.05f * i, 1};
            GLfloat spec[4] = {0.5f, 0.5f, 0.5f, 1};
            glLightfv(GL_LIGHT0 + i, GL_POSITION, pos);
            glLightfv(GL_LIGHT0 + i, GL_DIFFUSE, dif);
            glLightfv(GL_LIGHT0 + i, GL_SPECULAR, spec);
            glEnable(GL_LIGHT0 + i);
        }
        GLfloat mspec[4] = {0.6f, 0.6f, 0.6f, 1};
        glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, mspec);
        glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 24);
        glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, num("twoside", 0));
        glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, num("local", 0));
        if (num("colormat", 0)) {
            glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
            glEnable(GL_COLOR_MATERIAL);
        }
    }
    if (num("stencil", 0)) {
        glEnable(GL_STENCIL_TEST);
        glStencilFunc(GL_ALWAYS, 1, 0xFF);
        glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
    }
    if (num("offset", 0)) {
        glEnable(GL_POLYGON_OFFSET_FILL);
        glPolygonOffset(1.0f, 2.0f);
    }
    if (num("stipple", 0)) {
        static GLubyte pat[128];
        for (int i = 0; i < 128; i++)
            pat[i] = (i / 4) % 2 ? 0xAA : 0x55;
        glEnable(GL_POLYGON_STIPPLE);
        glPolygonStipple(pat);
    }
    if (num("scissor", 0)) {
        glEnable(GL_SCISSOR_TEST);
        glScissor(37, 21, W - 90, H - 60);
    }
    if (num("cmask", 0))
        glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE);
    if (num("logic", 0)) {
        glEnable(GL_COLOR_LOGIC_OP);
        glLogicOp(GL_XOR);
    }
    float width = (float)num("width", 1);
    glLineWidth(width);
    glPointSize(width);
    if (num("smooth", 0)) {
        /* Antialiased lines and points blend their coverage (the usual pairing). */
        glEnable(GL_LINE_SMOOTH);
        glEnable(GL_POINT_SMOOTH);
        if (is("blend", "off", "off")) {
            glEnable(GL_BLEND);
            glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        }
    }
    if (num("lstipple", 0)) {
        glEnable(GL_LINE_STIPPLE);
        glLineStipple(2, 0xF0F3);
    }
}

/* One vertex at (x, y) in [-1, 1]^2 of layer z (eye-space depth -z_eye), with the attributes
 * every state might read. */
static void vertex(float x, float y, float z, int k)
{
    float r = 0.5f + 0.5f * sinf(0.7f * k + 3 * x), g = 0.5f + 0.5f * sinf(0.7f * k + 2.1f + 2 * y),
          b = 0.5f + 0.5f * sinf(0.7f * k + 4.2f + x * y);
    glColor4f(r, g, b, 0.25f + 0.6f * (0.5f + 0.5f * x * y));
    float nx = 0.4f * x, ny = 0.4f * y, nz = 1.0f;
    glNormal3f(nx, ny, nz);
    glMultiTexCoord2f(GL_TEXTURE0, 2 * x + 0.3f * k, 2 * y);
    glMultiTexCoord2f(GL_TEXTURE1, 3 * y, 3 * x);
    glFogCoordf(z * 0.9f);
    /* Perspective: the layer fills the view at depth z (frustum half-width 0.2 at 1). */
    float s = is("proj", "persp", "ortho") ? 1.0f : 0.2f * z;
    glVertex3f(x * s, y * s * 0.75f, -z);
}

void scene_draw(int frame)
{
    /* The state (and the textures) once: every frame draws under the same state. */
    static int ready;
    if (!ready) {
        setup_state();
        ready = 1;
    }
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClearDepth(1.0);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    const char *prim = opt("prim", "fill");
    int full = is("work", "full", "full");
    int layers = full ? 20 : 4;
    int nx = full ? 1 : 64, ny = full ? 1 : 48;
    for (int l = 0; l < layers; l++) {
        int k = (l + frame) % layers;
        /* Back to front, each layer tilted in z (left edge farther). */
        float zf = 27.0f - 1.2f * l, zn = zf - 1.0f;
        if (strcmp(prim, "points") == 0)
            glBegin(GL_POINTS);
        else if (strcmp(prim, "lines") == 0)
            glBegin(GL_LINES);
        else
            glBegin(GL_TRIANGLES);
        for (int j = 0; j < ny; j++)
            for (int i = 0; i < nx; i++) {
                float x0 = -1 + 2.0f * i / nx, x1 = -1 + 2.0f * (i + 1) / nx;
                float y0 = -1 + 2.0f * j / ny, y1 = -1 + 2.0f * (j + 1) / ny;
                float z0 = zf + (zn - zf) * (x0 + 1) / 2, z1 = zf + (zn - zf) * (x1 + 1) / 2;
                if (!full) {
                    /* Small triangles: a cell's two triangles inset, so cells do not share edges. */
                    float in = 0.15f * (x1 - x0);
                    x0 += in, x1 -= in, y0 += in * 4 / 3, y1 -= in * 4 / 3;
                }
                if (strcmp(prim, "points") == 0) {
                    vertex(x0, y0, z0, k);
                    vertex(x1, y1, z1, k);
                } else if (strcmp(prim, "lines") == 0) {
                    vertex(x0, y0, z0, k), vertex(x1, y0, z1, k);
                    vertex(x1, y0, z1, k), vertex(x1, y1, z1, k);
                    vertex(x1, y1, z1, k), vertex(x0, y0, z0, k);
                } else {
                    vertex(x0, y0, z0, k), vertex(x1, y0, z1, k), vertex(x1, y1, z1, k);
                    vertex(x0, y0, z0, k), vertex(x1, y1, z1, k), vertex(x0, y1, z0, k);
                }
            }
        glEnd();
    }
}
