/* bench_tex_sphere (benchmark): a lit, textured sphere of 102080 triangles (320 slices x 160
 * stacks, pole triangles not duplicated) in immediate mode, glBegin(GL_TRIANGLES) + glNormal3f +
 * glTexCoord2f + glVertex3f per vertex. 128x128 RGB texture, GL_LINEAR min and mag (bilinear),
 * MODULATE. One positional light, white specular (shininess 30). The sphere rotates with the
 * frame number. glFrustum, depth test GL_LESS, dither off. 1024x768, depth 24. */
#include <GL/gl.h>
#include <math.h>

#define SLICES 320
#define STACKS 160

void scene_config(int *width, int *height, int *depth_bits, int *stencil_bits, int *accum_bits)
{
    *width = 1024;
    *height = 768;
    *depth_bits = 24;
    *stencil_bits = 0;
    *accum_bits = 0;
}

static float grid[SLICES + 1][STACKS + 1][3];
static unsigned char tex[128 * 128 * 3];
static GLuint name;

static void build(void)
{
    const float pi = 3.14159265f;
    for (int i = 0; i <= SLICES; i++)
        for (int j = 0; j <= STACKS; j++) {
            float lon = 2.0f * pi * (float)i / SLICES;
            float lat = pi * (float)j / STACKS - 0.5f * pi;
            grid[i][j][0] = cosf(lat) * cosf(lon);
            grid[i][j][1] = sinf(lat);
            grid[i][j][2] = cosf(lat) * sinf(lon);
        }
    for (int y = 0; y < 128; y++)
        for (int x = 0; x < 128; x++) {
            unsigned char *p = tex + 3 * (y * 128 + x);
            int line = (x % 16) < 2 || (y % 16) < 2;
            p[0] = (unsigned char)(line ? 250 : 60 + x);
            p[1] = (unsigned char)(line ? 240 : 40 + y);
            p[2] = (unsigned char)(line ? 80 : 200 - y);
        }
    glGenTextures(1, &name);
}

static void vert(int i, int j)
{
    const float *g = grid[i][j];
    glNormal3f(g[0], g[1], g[2]);
    glTexCoord2f((float)i / SLICES * 2.0f, (float)j / STACKS);
    glVertex3f(g[0], g[1], g[2]);
}

static void lightv(GLenum l, GLenum p, float a, float b, float c, float d)
{
    GLfloat v[4] = {a, b, c, d};
    glLightfv(l, p, v);
}

static void matv(GLenum p, float a, float b, float c, float d)
{
    GLfloat v[4] = {a, b, c, d};
    glMaterialfv(GL_FRONT_AND_BACK, p, v);
}

void scene_draw(int frame)
{
    
    if (!name)
        build();
    glViewport(0, 0, 1024, 768);
    glDisable(GL_DITHER);
    glDisable(GL_CULL_FACE);
    glDisable(GL_BLEND);
    glDisable(GL_FOG);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glShadeModel(GL_SMOOTH);
    glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST);
    glClearColor(0.02f, 0.02f, 0.05f, 1.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    glBindTexture(GL_TEXTURE_2D, name);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, 128, 128, 0, GL_RGB, GL_UNSIGNED_BYTE, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);

    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.5 * 1024 / 768, 0.5 * 1024 / 768, -0.5, 0.5, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    GLfloat gamb[4] = {0.15f, 0.15f, 0.15f, 1.0f};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, gamb);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_FALSE);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
    glDisable(GL_COLOR_MATERIAL);
    glDisable(GL_NORMALIZE);
    glDisable(GL_RESCALE_NORMAL);
    for (int i = 0; i < 8; i++)
        glDisable(GL_LIGHT0 + i);
    lightv(GL_LIGHT0, GL_POSITION, -2.0f, 2.0f, 1.0f, 1.0f);
    lightv(GL_LIGHT0, GL_AMBIENT, 0.0f, 0.0f, 0.0f, 1.0f);
    lightv(GL_LIGHT0, GL_DIFFUSE, 1.0f, 0.95f, 0.9f, 1.0f);
    lightv(GL_LIGHT0, GL_SPECULAR, 1.0f, 1.0f, 1.0f, 1.0f);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 180.0f);
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 1.0f);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.0f);
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.0f);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHTING);
    matv(GL_AMBIENT, 0.5f, 0.5f, 0.5f, 1.0f);
    matv(GL_DIFFUSE, 0.9f, 0.9f, 0.9f, 1.0f);
    matv(GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1.0f);
    matv(GL_EMISSION, 0.0f, 0.0f, 0.0f, 1.0f);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 30.0f);

    glTranslatef(0.0f, 0.0f, -3.0f);
    glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(30.0f + 3.0f * (float)frame, 0.0f, 1.0f, 0.0f);

    glBegin(GL_TRIANGLES);
    for (int i = 0; i < SLICES; i++)
        for (int j = 0; j < STACKS; j++) {
            if (j != 0)
                vert(i, j), vert(i + 1, j), vert(i + 1, j + 1);
            if (j != STACKS - 1)
                vert(i, j), vert(i + 1, j + 1), vert(i, j + 1);
        }
    glEnd();
    glDisable(GL_LIGHTING);
    glDisable(GL_TEXTURE_2D);
}
