/*
 * primitives.c - the ten glBegin primitive types side by side, smooth shaded,
 * except GL_TRIANGLE_FAN which uses flat shading to show its triangles.
 *
 *   top row:    POINTS  LINES  LINE_STRIP  LINE_LOOP  POLYGON
 *   bottom row: TRIANGLES  TRIANGLE_STRIP  TRIANGLE_FAN  QUADS  QUAD_STRIP
 *
 * Usage: primitives output.ppm
 */
#include <stdio.h>
#include <stdlib.h>
#include <math.h>
#include <GL/osmesa.h>
#include <GL/gl.h>
#include "ppm.h"

#define WIDTH 480
#define HEIGHT 192

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* A color wheel: t in [0, 1). */
static void hue(float t)
{
   float a = (float) (2.0 * M_PI) * t;
   glColor3f(0.5f + 0.5f * cosf(a),
             0.5f + 0.5f * cosf(a - 2.0944f),
             0.5f + 0.5f * cosf(a + 2.0944f));
}

static void draw(GLenum mode)
{
   int i;

   glBegin(mode);
   switch (mode) {
   case GL_POINTS:
      for (i = 0; i < 81; i++) {
         hue(i / 81.0f);
         glVertex2f(-0.8f + 0.2f * (i % 9), -0.8f + 0.2f * (i / 9));
      }
      break;
   case GL_LINES:
      for (i = 0; i < 12; i++) {
         float a = (float) (2.0 * M_PI) * i / 12.0f;
         glColor3f(1.0f, 1.0f, 1.0f);
         glVertex2f(0.2f * cosf(a), 0.2f * sinf(a));
         hue(i / 12.0f);
         glVertex2f(0.9f * cosf(a), 0.9f * sinf(a));
      }
      break;
   case GL_LINE_STRIP:
      for (i = 0; i < 9; i++) {
         hue(i / 9.0f);
         glVertex2f(-0.9f + 0.225f * i, (i & 1) ? 0.7f : -0.7f);
      }
      break;
   case GL_LINE_LOOP:
      for (i = 0; i < 5; i++) {
         float a = (float) (M_PI / 2.0 + 4.0 * M_PI * i / 5.0);
         hue(i / 5.0f);
         glVertex2f(0.9f * cosf(a), 0.9f * sinf(a));
      }
      break;
   case GL_POLYGON:
      for (i = 0; i < 8; i++) {
         float a = (float) (2.0 * M_PI) * (i + 0.5f) / 8.0f;
         hue(i / 8.0f);
         glVertex2f(0.9f * cosf(a), 0.9f * sinf(a));
      }
      break;
   case GL_TRIANGLES:
      glColor3f(1, 0, 0); glVertex2f(-0.9f, -0.9f);
      glColor3f(0, 1, 0); glVertex2f(0.3f, -0.9f);
      glColor3f(0, 0, 1); glVertex2f(-0.9f, 0.3f);
      glColor3f(1, 1, 0); glVertex2f(0.9f, -0.3f);
      glColor3f(0, 1, 1); glVertex2f(0.9f, 0.9f);
      glColor3f(1, 0, 1); glVertex2f(-0.3f, 0.9f);
      break;
   case GL_TRIANGLE_STRIP:
      for (i = 0; i < 10; i++) {
         float x = -0.9f + 0.2f * i;
         hue(i / 10.0f);
         glVertex2f(x, (i & 1) ? -0.5f + 0.3f * sinf(3.0f * x) : 0.5f + 0.3f * sinf(3.0f * x));
      }
      break;
   case GL_TRIANGLE_FAN:
      glColor3f(1.0f, 1.0f, 1.0f);
      glVertex2f(0.0f, 0.0f);
      for (i = 0; i <= 10; i++) {
         float a = (float) (2.0 * M_PI) * i / 10.0f;
         hue(i / 10.0f);
         glVertex2f(0.9f * cosf(a), 0.9f * sinf(a));
      }
      break;
   case GL_QUADS:
      glColor3f(1, 0, 0); glVertex2f(-0.9f, -0.9f);
      glColor3f(0, 1, 0); glVertex2f(0.0f, -0.9f);
      glColor3f(0, 0, 1); glVertex2f(0.0f, 0.0f);
      glColor3f(1, 1, 1); glVertex2f(-0.9f, 0.0f);
      glColor3f(1, 1, 0); glVertex2f(0.1f, 0.1f);
      glColor3f(0, 1, 1); glVertex2f(0.9f, 0.2f);
      glColor3f(1, 0, 1); glVertex2f(0.8f, 0.9f);
      glColor3f(0, 0, 0); glVertex2f(0.2f, 0.8f);
      break;
   case GL_QUAD_STRIP:
      for (i = 0; i < 7; i++) {
         float a = (float) M_PI * i / 6.0f;
         hue(i / 7.0f);
         glVertex2f(-0.9f * cosf(a), 0.9f * sinf(a) - 0.6f);
         glColor3f(0.1f, 0.1f, 0.1f);
         glVertex2f(-0.4f * cosf(a), 0.4f * sinf(a) - 0.6f);
      }
      break;
   }
   glEnd();
}

static void render_image(void)
{
   static const GLenum modes[10] = {
      GL_TRIANGLES, GL_TRIANGLE_STRIP, GL_TRIANGLE_FAN, GL_QUADS, GL_QUAD_STRIP,
      GL_POINTS, GL_LINES, GL_LINE_STRIP, GL_LINE_LOOP, GL_POLYGON,
   };
   int i;

   glViewport(0, 0, WIDTH, HEIGHT);
   glMatrixMode(GL_PROJECTION);
   glLoadIdentity();
   glOrtho(0.0, 5.0, 0.0, 2.0, -1.0, 1.0);
   glMatrixMode(GL_MODELVIEW);
   glLoadIdentity();

   glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
   glClear(GL_COLOR_BUFFER_BIT);

   for (i = 0; i < 10; i++) {
      glShadeModel(modes[i] == GL_TRIANGLE_FAN ? GL_FLAT : GL_SMOOTH);
      glPushMatrix();
      glTranslatef(0.5f + (i % 5), 0.5f + (i / 5), 0.0f);
      glScalef(0.45f, 0.45f, 1.0f);
      draw(modes[i]);
      glPopMatrix();
   }

   glFinish();
}

int main(int argc, char *argv[])
{
   OSMesaContext ctx;
   GLubyte *buffer;

   if (argc < 2) {
      fprintf(stderr, "Usage: %s output.ppm\n", argv[0]);
      return 1;
   }

   ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
   if (!ctx) {
      fprintf(stderr, "OSMesaCreateContextExt failed!\n");
      return 1;
   }

   buffer = (GLubyte *) malloc(WIDTH * HEIGHT * 4 * sizeof(GLubyte));
   if (!buffer) {
      fprintf(stderr, "Alloc image buffer failed!\n");
      return 1;
   }

   if (!OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, WIDTH, HEIGHT)) {
      fprintf(stderr, "OSMesaMakeCurrent failed!\n");
      return 1;
   }

   render_image();

   if (!write_ppm(argv[1], buffer, WIDTH, HEIGHT))
      return 1;

   free(buffer);
   OSMesaDestroyContext(ctx);
   return 0;
}
