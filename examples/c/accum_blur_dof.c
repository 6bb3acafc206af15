/*
 * accum_blur_dof.c - two accumulation-buffer techniques (glAccum, 4.2.4) side by side.
 * Left, motion blur: a spinning, moving lit cube drawn at 12 instants of a shutter
 * interval, each added with weight 1/12 (GL_ACCUM), the sum returned (GL_RETURN). Right,
 * depth of field: three spheres at different distances drawn from 12 eye positions on a
 * small disc, every view's frustum sheared so that the plane of the middle sphere stays
 * fixed on the screen: it is sharp, the nearer and farther spheres blur.
 *
 * Usage: accum_blur_dof output.ppm
 */
#include <stdio.h>
#include <stdlib.h>
#include <math.h>
#include <GL/osmesa.h>
#include <GL/gl.h>
#include "ppm.h"

#define PANEL 320
#define WIDTH (2 * PANEL)
#define HEIGHT 240
#define PASSES 12

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static void cube(void)
{
   static const float n[6][3] = {{0, 0, 1}, {0, 0, -1}, {1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}};
   static const float v[6][4][3] = {
      {{-1, -1, 1}, {1, -1, 1}, {1, 1, 1}, {-1, 1, 1}},
      {{1, -1, -1}, {-1, -1, -1}, {-1, 1, -1}, {1, 1, -1}},
      {{1, -1, 1}, {1, -1, -1}, {1, 1, -1}, {1, 1, 1}},
      {{-1, -1, -1}, {-1, -1, 1}, {-1, 1, 1}, {-1, 1, -1}},
      {{-1, 1, 1}, {1, 1, 1}, {1, 1, -1}, {-1, 1, -1}},
      {{-1, -1, -1}, {1, -1, -1}, {1, -1, 1}, {-1, -1, 1}}};
   int f, k;
   glBegin(GL_QUADS);
   for (f = 0; f < 6; f++) {
      glNormal3fv(n[f]);
      for (k = 0; k < 4; k++)
         glVertex3fv(v[f][k]);
   }
   glEnd();
}

static void sphere(float r)
{
   int i, j;
   for (j = 0; j < 16; j++) {
      double a0 = M_PI * j / 16 - M_PI / 2, a1 = M_PI * (j + 1) / 16 - M_PI / 2;
      glBegin(GL_QUAD_STRIP);
      for (i = 0; i <= 32; i++) {
         double lon = 2 * M_PI * i / 32;
         glNormal3d(cos(a1) * cos(lon), sin(a1), -cos(a1) * sin(lon));
         glVertex3d(r * cos(a1) * cos(lon), r * sin(a1), -r * cos(a1) * sin(lon));
         glNormal3d(cos(a0) * cos(lon), sin(a0), -cos(a0) * sin(lon));
         glVertex3d(r * cos(a0) * cos(lon), r * sin(a0), -r * cos(a0) * sin(lon));
      }
      glEnd();
   }
}

/* A frustum for an eye moved by (dx, dy) in its own plane, sheared so that the plane at
 * distance `focus` maps to the same window as for the unmoved eye (the classic jittered
 * depth-of-field projection). */
static void dof_frustum(double l, double r, double b, double t, double n, double f, double dx, double dy,
                        double focus)
{
   glMatrixMode(GL_PROJECTION);
   glLoadIdentity();
   glFrustum(l - dx * n / focus, r - dx * n / focus, b - dy * n / focus, t - dy * n / focus, n, f);
   glMatrixMode(GL_MODELVIEW);
   glLoadIdentity();
   glTranslated(-dx, -dy, 0);
}

int main(int argc, char *argv[])
{
   static const GLfloat light[4] = {0.5f, 1, 1, 0}, white[4] = {1, 1, 1, 1};
   static const GLfloat colors[3][4] = {{0.9f, 0.25f, 0.2f, 1}, {0.25f, 0.8f, 0.3f, 1}, {0.3f, 0.4f, 0.95f, 1}};
   const double aspect = (double)PANEL / HEIGHT;
   GLubyte *buffer;
   OSMesaContext ctx;
   int k;

   if (argc < 2) {
      fprintf(stderr, "usage: %s output.ppm\n", argv[0]);
      return 1;
   }
   ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 16, NULL);
   buffer = malloc(WIDTH * HEIGHT * 4);
   if (!ctx || !buffer || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, WIDTH, HEIGHT)) {
      fprintf(stderr, "OSMesa context failed\n");
      return 1;
   }
   glEnable(GL_DEPTH_TEST);
   glEnable(GL_LIGHTING);
   glEnable(GL_LIGHT0);
   glEnable(GL_COLOR_MATERIAL);
   glEnable(GL_NORMALIZE);
   glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
   glLightfv(GL_LIGHT0, GL_SPECULAR, white);
   glMaterialfv(GL_FRONT, GL_SPECULAR, white);
   glMaterialf(GL_FRONT, GL_SHININESS, 30);
   glClearColor(0.1f, 0.1f, 0.14f, 1);
   glClearAccum(0, 0, 0, 0);
   glClear(GL_ACCUM_BUFFER_BIT);

   /* Left panel: motion blur. Both panels accumulate into one buffer, each within its own
    * viewport (glAccum works on the scissor box's pixels when the scissor test is on). */
   glEnable(GL_SCISSOR_TEST);
   {
      static const GLfloat dim[4] = {0.25f, 0.25f, 0.25f, 1};
      glMaterialfv(GL_FRONT, GL_SPECULAR, dim); /* flat faces: keep their color */
   }
   glViewport(0, 0, PANEL, HEIGHT);
   glScissor(0, 0, PANEL, HEIGHT);
   for (k = 0; k < PASSES; k++) {
      double t = (double)k / (PASSES - 1);
      glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
      glMatrixMode(GL_PROJECTION);
      glLoadIdentity();
      glFrustum(-0.5 * aspect, 0.5 * aspect, -0.5, 0.5, 1, 20);
      glMatrixMode(GL_MODELVIEW);
      glLoadIdentity();
      glLightfv(GL_LIGHT0, GL_POSITION, light);
      glTranslated(-1.0 + 2.0 * t, 0, -5);
      glRotated(20 + 70 * t, 0.2, 1, 0.4);
      glScaled(0.6, 0.6, 0.6); /* with GL_NORMALIZE: the normals keep unit length */
      glColor4fv(colors[0]);
      cube();
      glAccum(GL_ACCUM, 1.0f / PASSES);
   }
   glAccum(GL_RETURN, 1.0f);

   glMaterialfv(GL_FRONT, GL_SPECULAR, white);

   /* Right panel: depth of field, focused on the green sphere (eye distance 6). */
   glViewport(PANEL, 0, PANEL, HEIGHT);
   glScissor(PANEL, 0, PANEL, HEIGHT);
   for (k = 0; k < PASSES; k++) {
      double a = 2 * M_PI * k / PASSES, rad = 0.12 * (k % 2 ? 1.0 : 0.5);
      glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
      dof_frustum(-0.5 * aspect, 0.5 * aspect, -0.5, 0.5, 1, 30, rad * cos(a), rad * sin(a), 6);
      glLightfv(GL_LIGHT0, GL_POSITION, light);
      glPushMatrix();
      glTranslated(-1.2, -0.3, -3.5);
      glColor4fv(colors[0]);
      sphere(0.5f);
      glPopMatrix();
      glPushMatrix();
      glTranslated(0.2, 0, -6);
      glColor4fv(colors[1]);
      sphere(0.7f);
      glPopMatrix();
      glPushMatrix();
      glTranslated(1.9, 0.6, -11);
      glColor4fv(colors[2]);
      sphere(1.0f);
      glPopMatrix();
      glAccum(GL_ACCUM, 1.0f / PASSES);
   }
   glAccum(GL_RETURN, 1.0f);
   glDisable(GL_SCISSOR_TEST);
   glFinish();

   if (!write_ppm(argv[1], buffer, WIDTH, HEIGHT))
      return 1;
   OSMesaDestroyContext(ctx);
   free(buffer);
   return 0;
}
