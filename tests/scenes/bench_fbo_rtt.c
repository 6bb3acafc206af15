/* bench_fbo_rtt (benchmark): render to texture. Each frame draws 20 overlapping Gouraud
 * full-viewport quads with depth test into a 512 x 512 RGBA8 texture through a framebuffer object with a
 * 24-bit depth renderbuffer (5.2 Mpix), then the window (1024x768) shows that texture on
 * two full-screen layers, LINEAR, the second blended (1.6 Mpix), as a reflection or glow
 * pass does. The texture is sampled in the frame it is drawn, so every frame pays the
 * framebuffer object's binding, drawing and copy into the texture. Depth 24. */
#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>
#include <math.h>

#define QUADS 20
#define T 512

void scene_config(int *width, int *height, int *depth_bits, int *stencil_bits, int *accum_bits)
{
    *width = 1024;
    *height = 768;
    *depth_bits = 24;
    *stencil_bits = 0;
    *accum_bits = 0;
}

static float colors[QUADS][4][3];
static GLuint tex, fb, depth;

static void build(void)
{
    for (int q = 0; q < QUADS; q++)
        for (int c = 0; c < 4; c++)
            for (int k = 0; k < 3; k++)
                colors[q][c][k] = 0.5f + 0.5f * sinf(0.41f * q + 1.3f * c + 2.3f * k);
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, T, T, 0, GL_RGBA, GL_UNSIGNED_BYTE, 0);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glGenRenderbuffersEXT(1, &depth);
    glBindRenderbufferEXT(GL_RENDERBUFFER_EXT, depth);
    glRenderbufferStorageEXT(GL_RENDERBUFFER_EXT, GL_DEPTH_COMPONENT24, T, T);
    glGenFramebuffersEXT(1, &fb);
    glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, fb);
    glFramebufferTexture2DEXT(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT0_EXT, GL_TEXTURE_2D, tex, 0);
    glFramebufferRenderbufferEXT(GL_FRAMEBUFFER_EXT, GL_DEPTH_ATTACHMENT_EXT, GL_RENDERBUFFER_EXT, depth);
    glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, 0);
}

void scene_draw(int frame)
{
    if (!fb)
        build();
    glDisable(GL_DITHER);
    glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, fb);
    glViewport(0, 0, T, T);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glShadeModel(GL_SMOOTH);
    glDisable(GL_TEXTURE_2D);
    glDisable(GL_BLEND);
    glClearColor(0.1f, 0.1f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glRotatef(3.0f * frame, 0, 0, 1);
    glBegin(GL_QUADS);
    for (int q = 0; q < QUADS; q++) {
        /* Back to front (glOrtho maps eye z -0.9 to window depth 0.95), so every fragment
         * passes; a half-side of 1.5 covers the viewport at any rotation. */
        float z = -0.9f + 1.8f * q / QUADS, e = 1.5f;
        glColor3fv(colors[q][0]);
        glVertex3f(-e, -e, z);
        glColor3fv(colors[q][1]);
        glVertex3f(e, -e, z);
        glColor3fv(colors[q][2]);
        glVertex3f(e, e, z);
        glColor3fv(colors[q][3]);
        glVertex3f(-e, e, z);
    }
    glEnd();
    glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, 0);

    glViewport(0, 0, 1024, 768);
    glDisable(GL_DEPTH_TEST);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    glEnable(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    for (int layer = 0; layer < 2; layer++) {
        if (layer) {
            glEnable(GL_BLEND);
            glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        }
        glColor4f(1, 1, 1, layer ? 0.4f : 1.0f);
        float o = layer ? 0.05f : 0.0f;
        glBegin(GL_QUADS);
        glTexCoord2f(o, o);
        glVertex2f(-1, -1);
        glTexCoord2f(1 - o, o);
        glVertex2f(1, -1);
        glTexCoord2f(1 - o, 1 - o);
        glVertex2f(1, 1);
        glTexCoord2f(o, 1 - o);
        glVertex2f(-1, 1);
        glEnd();
    }
    glDisable(GL_BLEND);
    glDisable(GL_TEXTURE_2D);
}
