/* Shared lighting-case helpers for the hard-case programs (H26-H28, lighting_oracle):
 * lit_defaults() restores the spec's initial lighting state (2.14, table 6.x) with light 0
 * as a white directional light along +z, and small setters and a one-pixel readback. */
#ifndef HC_LIGHTING_H
#define HC_LIGHTING_H

#include "harness.h"

/* Lighting state back to the initial values (table 6.x), set with the identity modelview. */
static void lit_defaults(void) {
    static const GLfloat zero[4] = {0, 0, 0, 1}, one[4] = {1, 1, 1, 1}, pos[4] = {0, 0, 1, 0},
                         dir[3] = {0, 0, -1}, gamb[4] = {0.2f, 0.2f, 0.2f, 1},
                         mamb[4] = {0.2f, 0.2f, 0.2f, 1}, mdif[4] = {0.8f, 0.8f, 0.8f, 1};
    glDisable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glDisable(GL_LIGHTING);
    glDisable(GL_NORMALIZE);
    glDisable(GL_RESCALE_NORMAL);
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    glLoadIdentity();
    for (int i = 0; i < 8; i++) {
        GLenum l = GL_LIGHT0 + i;
        glDisable(l);
        glLightfv(l, GL_AMBIENT, zero);
        glLightfv(l, GL_DIFFUSE, i == 0 ? one : zero);
        glLightfv(l, GL_SPECULAR, i == 0 ? one : zero);
        glLightfv(l, GL_POSITION, pos);
        glLightfv(l, GL_SPOT_DIRECTION, dir);
        glLightf(l, GL_SPOT_EXPONENT, 0);
        glLightf(l, GL_SPOT_CUTOFF, 180);
        glLightf(l, GL_CONSTANT_ATTENUATION, 1);
        glLightf(l, GL_LINEAR_ATTENUATION, 0);
        glLightf(l, GL_QUADRATIC_ATTENUATION, 0);
    }
    glPopMatrix();
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, gamb);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, 0);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 0);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, mamb);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, mdif);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, zero);
    glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, zero);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 0);
    glNormal3f(0, 0, 1);
    glColor4f(1, 1, 1, 1);
}

static void lit_mat(GLenum face, GLenum pname, float r, float g, float b, float a) {
    GLfloat v[4] = {r, g, b, a};
    glMaterialfv(face, pname, v);
}

static void lit_light(GLenum l, GLenum pname, float x, float y, float z, float w) {
    GLfloat v[4] = {x, y, z, w};
    glLightfv(l, pname, v);
}

static void lit_model_ambient(float r, float g, float b, float a) {
    GLfloat v[4] = {r, g, b, a};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, v);
}

static void lit_read(int x, int y, unsigned char *p) {
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
}

#endif
