/*
 * stencil_reflection.c - a planar reflection with the stencil buffer: the floor is drawn
 * into the stencil buffer only (color and depth writes off), the scene is drawn mirrored
 * in the floor's plane where the stencil is set (so the reflection stays inside the
 * floor), then the floor is blended over it and the scene is drawn normally.
 *
 * Usage: stencil_reflection output.ppm
 */
#include <stdio.h>
#include <stdlib.h>
#include <math.h>
#include <GL/osmesa.h>
#include <GL/gl.h>
#include "ppm.h"

#define WIDTH 320
#define HEIGHT 240

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* A torus-like ring of spheres' stand-in: a lit, smooth-shaded sphere of latitude bands. */
static void sphere(float r, int slices, int stacks)
{
   int i, j;
   for (j = 0; j < stacks; j++) {
      double a0 = M_PI * j / stacks - M_PI / 2, a1 = M_PI * (j + 1) / stacks - M_PI / 2;
      glBegin(GL_QUAD_STRIP);
      for (i = 0; i <= slices; i++) {
         double lon = 2 * M_PI * i / slices;
         glNormal3d(cos(a1) * cos(lon), sin(a1), -cos(a1) * sin(lon));
         glVertex3d(r * cos(a1) * cos(lon), r * sin(a1), -r * cos(a1) * sin(lon));
         glNormal3d(cos(a0) * cos(lon), sin(a0), -cos(a0) * sin(lon));
         glVertex3d(r * cos(a0) * cos(lon), r * sin(a0), -r * cos(a0) * sin(lon));
      }
      glEnd();
   }
}

static void scene(void)
{
   static const GLfloat red[4] = {0.9f, 0.2f, 0.15f, 1}, green[4] = {0.2f, 0.8f, 0.3f, 1};
   static const GLfloat blue[4] = {0.25f, 0.35f, 0.95f, 1};
   glPushMatrix();
   glTranslatef(-1.1f, 0.7f, 0);
   glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, red);
   sphere(0.7f, 32, 16);
   glPopMatrix();
   glPushMatrix();
   glTranslatef(0.6f, 1.3f, -0.6f);
   glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, green);
   sphere(0.5f, 32, 16);
   glPopMatrix();
   glPushMatrix();
   glTranslatef(0.9f, 0.45f, 0.8f);
   glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, blue);
   sphere(0.45f, 32, 16);
   glPopMatrix();
}

static void floor_quad(void)
{
   glBegin(GL_QUADS);
   glNormal3f(0, 1, 0);
   glVertex3f(-3, 0, 3);
   glVertex3f(3, 0, 3);
   glVertex3f(3, 0, -3);
   glVertex3f(-3, 0, -3);
   glEnd();
}

int main(int argc, char *argv[])
{
   static const GLfloat light[4] = {1, 3, 2, 0}, white[4] = {1, 1, 1, 1};
   static const GLfloat floor_color[4] = {0.6f, 0.6f, 0.65f, 0.55f};
   GLubyte *buffer;
   OSMesaContext ctx;

   if (argc < 2) {
      fprintf(stderr, "usage: %s output.ppm\n", argv[0]);
      return 1;
   }
   ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
   buffer = malloc(WIDTH * HEIGHT * 4);
   if (!ctx || !buffer || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, WIDTH, HEIGHT)) {
      fprintf(stderr, "OSMesa context failed\n");
      return 1;
   }
   glViewport(0, 0, WIDTH, HEIGHT);
   glMatrixMode(GL_PROJECTION);
   glLoadIdentity();
   glFrustum(-0.5 * WIDTH / HEIGHT, 0.5 * WIDTH / HEIGHT, -0.5, 0.5, 1, 20);
   glMatrixMode(GL_MODELVIEW);
   glLoadIdentity();
   glTranslatef(0, -1.0f, -6.5f);
   glRotatef(22, 1, 0, 0);
   glLightfv(GL_LIGHT0, GL_POSITION, light);
   glLightfv(GL_LIGHT0, GL_SPECULAR, white);
   glMaterialfv(GL_FRONT, GL_SPECULAR, white);
   glMaterialf(GL_FRONT, GL_SHININESS, 40);
   glEnable(GL_LIGHT0);
   glEnable(GL_DEPTH_TEST);
   glEnable(GL_CULL_FACE);
   glClearColor(0.08f, 0.08f, 0.12f, 1);
   glClearStencil(0);
   glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);

   /* 1. The floor into the stencil buffer only. */
   glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
   glDepthMask(GL_FALSE);
   glEnable(GL_STENCIL_TEST);
   glStencilFunc(GL_ALWAYS, 1, 0xFF);
   glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
   floor_quad();
   glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
   glDepthMask(GL_TRUE);

   /* 2. The mirrored scene where the floor is (mirroring flips the winding, and the light
    * is mirrored with it). */
   glStencilFunc(GL_EQUAL, 1, 0xFF);
   glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
   glPushMatrix();
   glScalef(1, -1, 1);
   glLightfv(GL_LIGHT0, GL_POSITION, light);
   glFrontFace(GL_CW);
   glEnable(GL_LIGHTING);
   scene();
   glDisable(GL_LIGHTING);
   glFrontFace(GL_CCW);
   glPopMatrix();
   glLightfv(GL_LIGHT0, GL_POSITION, light);
   glDisable(GL_STENCIL_TEST);

   /* 3. The floor blended over the reflection, then the scene itself. */
   glEnable(GL_BLEND);
   glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
   glColor4fv(floor_color);
   floor_quad();
   glDisable(GL_BLEND);
   glEnable(GL_LIGHTING);
   scene();
   glFinish();

   if (!write_ppm(argv[1], buffer, WIDTH, HEIGHT))
      return 1;
   OSMesaDestroyContext(ctx);
   free(buffer);
   return 0;
}
