/*
 * gradient_quads.c - smooth and flat shaded quads and the color mask, read
 * back with glReadPixels instead of from the OSMesa buffer.
 *
 *   top:          a 4x2 grid of quads with a different color at each corner
 *   bottom left:  a flat-shaded quad strip (each band takes the color of its
 *                 last vertex)
 *   bottom right: three white rectangles drawn with glColorMask letting only
 *                 red, green or blue through; the overlaps mix the channels
 *
 * Usage: gradient_quads output.ppm
 */
#include <stdio.h>
#include <stdlib.h>
#include <GL/osmesa.h>
#include <GL/gl.h>
#include "ppm.h"

#define WIDTH 320
#define HEIGHT 240

static const GLfloat palette[6][3] = {
   {1.0f, 0.0f, 0.0f}, {1.0f, 1.0f, 0.0f}, {0.0f, 1.0f, 0.0f},
   {0.0f, 1.0f, 1.0f}, {0.0f, 0.0f, 1.0f}, {1.0f, 0.0f, 1.0f},
};

static void rect(GLfloat x0, GLfloat y0, GLfloat x1, GLfloat y1)
{
   glBegin(GL_QUADS);
   glVertex2f(x0, y0);
   glVertex2f(x1, y0);
   glVertex2f(x1, y1);
   glVertex2f(x0, y1);
   glEnd();
}

static void render_image(void)
{
   int i, j;

   glViewport(0, 0, WIDTH, HEIGHT);
   glMatrixMode(GL_PROJECTION);
   glLoadIdentity();
   glOrtho(0.0, WIDTH, 0.0, HEIGHT, -1.0, 1.0);   /* one unit per pixel */
   glMatrixMode(GL_MODELVIEW);
   glLoadIdentity();

   glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
   glClear(GL_COLOR_BUFFER_BIT);

   /* Smooth quads, corner colors taken around the palette. */
   glShadeModel(GL_SMOOTH);
   glBegin(GL_QUADS);
   for (j = 0; j < 2; j++) {
      for (i = 0; i < 4; i++) {
         GLfloat x = 8.0f + 78.0f * i, y = 128.0f + 54.0f * j;
         int k = i + 2 * j;
         glColor3fv(palette[k % 6]);
         glVertex2f(x, y);
         glColor3fv(palette[(k + 1) % 6]);
         glVertex2f(x + 72.0f, y);
         glColor3fv(palette[(k + 2) % 6]);
         glVertex2f(x + 72.0f, y + 48.0f);
         glColor3f(1.0f, 1.0f, 1.0f);
         glVertex2f(x, y + 48.0f);
      }
   }
   glEnd();

   /* Flat quad strip: eight bands. */
   glShadeModel(GL_FLAT);
   glBegin(GL_QUAD_STRIP);
   for (i = 0; i <= 8; i++) {
      GLfloat g = i / 8.0f;
      glColor3f(g, g, 1.0f - g);
      glVertex2f(8.0f + 18.0f * i, 8.0f);
      glVertex2f(8.0f + 18.0f * i, 116.0f);
   }
   glEnd();

   /* Color mask "Venn diagram". */
   glColor3f(1.0f, 1.0f, 1.0f);
   glColorMask(GL_TRUE, GL_FALSE, GL_FALSE, GL_TRUE);
   rect(172.0f, 44.0f, 262.0f, 116.0f);
   glColorMask(GL_FALSE, GL_TRUE, GL_FALSE, GL_TRUE);
   rect(222.0f, 44.0f, 312.0f, 116.0f);
   glColorMask(GL_FALSE, GL_FALSE, GL_TRUE, GL_TRUE);
   rect(197.0f, 8.0f, 287.0f, 80.0f);
   glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);

   glFinish();
}

int main(int argc, char *argv[])
{
   OSMesaContext ctx;
   GLubyte *buffer, *pixels;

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
   pixels = (GLubyte *) malloc(WIDTH * HEIGHT * 4 * sizeof(GLubyte));
   if (!buffer || !pixels) {
      fprintf(stderr, "Alloc image buffer failed!\n");
      return 1;
   }

   if (!OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, WIDTH, HEIGHT)) {
      fprintf(stderr, "OSMesaMakeCurrent failed!\n");
      return 1;
   }

   render_image();

   /* Bottom row first, like the OSMesa buffer. */
   glPixelStorei(GL_PACK_ALIGNMENT, 1);
   glReadPixels(0, 0, WIDTH, HEIGHT, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
   if (glGetError() != GL_NO_ERROR) {
      fprintf(stderr, "glReadPixels failed!\n");
      return 1;
   }

   if (!write_ppm(argv[1], pixels, WIDTH, HEIGHT))
      return 1;

   free(pixels);
   free(buffer);
   OSMesaDestroyContext(ctx);
   return 0;
}
