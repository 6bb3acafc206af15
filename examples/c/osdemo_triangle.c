/*
 * osdemo_triangle.c - the "hello world" of OSMesa: one smooth-shaded RGB triangle.
 *
 * Usage: osdemo_triangle output.ppm
 */
#include <stdio.h>
#include <stdlib.h>
#include <GL/osmesa.h>
#include <GL/gl.h>
#include "ppm.h"

#define WIDTH 256
#define HEIGHT 256

static void render_image(void)
{
   glViewport(0, 0, WIDTH, HEIGHT);
   glMatrixMode(GL_PROJECTION);
   glLoadIdentity();
   glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
   glMatrixMode(GL_MODELVIEW);
   glLoadIdentity();

   glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
   glClear(GL_COLOR_BUFFER_BIT);

   glShadeModel(GL_SMOOTH);
   glBegin(GL_TRIANGLES);
   glColor3f(1.0f, 0.0f, 0.0f);
   glVertex2f(-0.85f, -0.8f);
   glColor3f(0.0f, 1.0f, 0.0f);
   glVertex2f(0.85f, -0.8f);
   glColor3f(0.0f, 0.0f, 1.0f);
   glVertex2f(0.0f, 0.85f);
   glEnd();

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

   ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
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
