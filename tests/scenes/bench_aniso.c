/* bench_aniso (benchmark): anisotropic filtering (EXT_texture_filter_anisotropic). A floor
 * running to the horizon in perspective (gluPerspective-like frustum, eye 1 unit above a
 * 400 x 400 plane, looking slightly down), textured with a 512 x 512 RGBA8 mipmapped texture
 * (a high-frequency checker-and-stripe pattern, box-filtered mipmaps built here), repeated
 * 64 times across, LINEAR_MIPMAP_LINEAR with GL_TEXTURE_MAX_ANISOTROPY_EXT 16, MODULATE with
 * smooth vertex colors, scrolled with the frame number; above the horizon a flat sky quad.
 * 1024x768, depth 24, dither off. The floor covers 426 232 pixels (54% of the screen); most
 * of it has footprints beyond 2:1, the far part beyond 16:1 (16 probes). */
#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>
#include <string.h>

void scene_config(int *width, int *height, int *depth_bits, int *stencil_bits, int *accum_bits)
{
    *width = 1024;
    *height = 768;
    *depth_bits = 24;
    *stencil_bits = 0;
    *accum_bits = 0;
}

enum { TS = 512 };
static unsigned char lv[TS * TS * 4], nx[TS * TS * 4];
static GLuint tex;

static void build(void)
{
    for (int y = 0; y < TS; y++)
        for (int x = 0; x < TS; x++) {
            unsigned char *p = lv + 4 * (y * TS + x);
            int c = ((x >> 3) ^ (y >> 3)) & 1, stripe = (x & 1) && ((y >> 5) & 1);
            p[0] = (unsigned char)(c ? 230 : 40);
            p[1] = (unsigned char)(stripe ? 255 : (c ? 200 : 60));
            p[2] = (unsigned char)(((x * 7 + y * 3) & 63) * 4);
            p[3] = 255;
        }
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    int n = TS;
    for (int level = 0;; level++) {
        glTexImage2D(GL_TEXTURE_2D, level, GL_RGBA8, n, n, 0, GL_RGBA, GL_UNSIGNED_BYTE, lv);
        if (n == 1)
            break;
        int m = n / 2;
        for (int y = 0; y < m; y++)
            for (int x = 0; x < m; x++)
                for (int k = 0; k < 4; k++) {
                    int s = lv[4 * (2 * y * n + 2 * x) + k] + lv[4 * (2 * y * n + 2 * x + 1) + k] +
                            lv[4 * ((2 * y + 1) * n + 2 * x) + k] + lv[4 * ((2 * y + 1) * n + 2 * x + 1) + k];
                    nx[4 * (y * m + x) + k] = (unsigned char)((s + 2) / 4);
                }
        memcpy(lv, nx, (size_t)m * m * 4);
        n = m;
    }
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_ANISOTROPY_EXT, 16.0f);
}

void scene_draw(int frame)
{
    if (!tex)
        build();
    glDisable(GL_DITHER);
    glViewport(0, 0, 1024, 768);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.1333, 0.1333, -0.1, 0.1, 0.1, 1000);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glRotatef(5, 1, 0, 0);
    glTranslatef(0, -1, 0);
    glShadeModel(GL_SMOOTH);

    /* Sky: untextured, behind the floor's horizon. */
    glDisable(GL_TEXTURE_2D);
    glBegin(GL_QUADS);
    glColor3f(0.5f, 0.7f, 1.0f);
    glVertex3f(-1500, 0, -900);
    glVertex3f(1500, 0, -900);
    glColor3f(0.2f, 0.3f, 0.8f);
    glVertex3f(1500, 600, -900);
    glVertex3f(-1500, 600, -900);
    glEnd();

    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glBindTexture(GL_TEXTURE_2D, tex);
    float o = 0.02f * frame;
    glBegin(GL_QUADS);
    glColor3f(1, 1, 1);
    glTexCoord2f(0, o);
    glVertex3f(-200, 0, 0);
    glColor3f(1, 0.9f, 0.8f);
    glTexCoord2f(64, o);
    glVertex3f(200, 0, 0);
    glColor3f(0.8f, 0.9f, 1);
    glTexCoord2f(64, o + 64);
    glVertex3f(200, 0, -400);
    glColor3f(0.9f, 1, 0.8f);
    glTexCoord2f(0, o + 64);
    glVertex3f(-200, 0, -400);
    glEnd();
    glDisable(GL_TEXTURE_2D);
    glDisable(GL_DEPTH_TEST);
}
