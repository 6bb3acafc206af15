/*
 * fog_cueing.c - fog as depth cueing: a row of lit cubes marching away from the viewer,
 * drawn without fog (left) and with linear fog to the background color (right), so that
 * distance reads as fading, the classic depth-cueing use of GL_FOG (3.10). The fog
 * distance is the eye-space |z| of each fragment (GL_FOG_HINT GL_NICEST: per fragment).
 *
 * Usage: fog_cueing output.ppm
 */
#include <stdio.h>
#include <stdlib.h>
#include <GL/osmesa.h>
#include <GL/gl.h>
#include "ppm.h"

#define PANEL 320
#define WIDTH (2 * PANEL)
#define HEIGHT 240

static void cube(void)
{
   /* Six faces, each with its normal, counter-clockwise seen from outside. */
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

int main(int argc, char *argv[])
{
   static const GLfloat bg[4] = {0.55f, 0.62f, 0.72f, 1}, light[4] = {0.4f, 1, 0.8f, 0};
   static const GLfloat color[4] = {0.85f, 0.35f, 0.2f, 1};
   GLubyte *buffer;
   OSMesaContext ctx;
   int panel, i;

   if (argc < 2) {
      fprintf(stderr, "usage: %s output.ppm\n", argv[0]);
      return 1;
   }
   ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
   buffer = malloc(WIDTH * HEIGHT * 4);
   if (!ctx || !buffer || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, WIDTH, HEIGHT)) {
      fprintf(stderr, "OSMesa context failed\n");
      return 1;
   }
   glClearColor(bg[0], bg[1], bg[2], bg[3]);
   glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
   glEnable(GL_DEPTH_TEST);
   glEnable(GL_LIGHTING);
   glEnable(GL_LIGHT0);
   glEnable(GL_COLOR_MATERIAL);
   glEnable(GL_NORMALIZE); /* the cubes are scaled */
   glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
   glFogi(GL_FOG_MODE, GL_LINEAR);
   glFogf(GL_FOG_START, 4);
   glFogf(GL_FOG_END, 26);
   glFogfv(GL_FOG_COLOR, bg);
   glHint(GL_FOG_HINT, GL_NICEST);

   for (panel = 0; panel < 2; panel++) {
      glViewport(panel * PANEL, 0, PANEL, HEIGHT);
      glMatrixMode(GL_PROJECTION);
      glLoadIdentity();
      glFrustum(-0.5 * PANEL / HEIGHT, 0.5 * PANEL / HEIGHT, -0.5, 0.5, 1, 40);
      glMatrixMode(GL_MODELVIEW);
      glLoadIdentity();
      glLightfv(GL_LIGHT0, GL_POSITION, light);
      if (panel)
         glEnable(GL_FOG);
      else
         glDisable(GL_FOG);
      for (i = 0; i < 10; i++) {
         glPushMatrix();
         glTranslatef(-1.3f + 0.5f * i, -0.5f + 0.12f * i, -3.5f - 2.2f * i);
         glRotatef(30.0f + 17.0f * i, 0.3f, 1, 0.2f);
         glScalef(0.4f, 0.4f, 0.4f);
         glColor4fv(color);
         cube();
         glPopMatrix();
      }
   }
   glFinish();

   if (!write_ppm(argv[1], buffer, WIDTH, HEIGHT))
      return 1;
   OSMesaDestroyContext(ctx);
   free(buffer);
   return 0;
}
