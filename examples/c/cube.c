/*
 * cube.c - a rotated RGB color cube in perspective (glFrustum), with the depth
 * test and back-face culling. Each corner's color is its position in the cube,
 * so the faces show smooth gradients.
 *
 * Usage: cube output.ppm
 */
#include <stdio.h>
#include <stdlib.h>
#include <GL/osmesa.h>
#include <GL/gl.h>
#include "ppm.h"

#define WIDTH 320
#define HEIGHT 240

/* The corners of [-1,1]^3; corner i has bit 0 = x, bit 1 = y, bit 2 = z. */
static void corner(int i)
{
   GLfloat x = (i & 1) ? 1.0f : 0.0f;
   GLfloat y = (i & 2) ? 1.0f : 0.0f;
   GLfloat z = (i & 4) ? 1.0f : 0.0f;
   glColor3f(x, y, z);
   glVertex3f(2.0f * x - 1.0f, 2.0f * y - 1.0f, 2.0f * z - 1.0f);
}

/* Faces, counter-clockwise seen from outside. */
static const int faces[6][4] = {
   {1, 3, 7, 5},   /* +x */
   {0, 4, 6, 2},   /* -x */
   {2, 6, 7, 3},   /* +y */
   {0, 1, 5, 4},   /* -y */
   {4, 5, 7, 6},   /* +z */
   {0, 2, 3, 1},   /* -z */
};

static void render_image(void)
{
   const GLfloat aspect = (GLfloat) WIDTH / (GLfloat) HEIGHT;
   int f, v;

   glViewport(0, 0, WIDTH, HEIGHT);
   glMatrixMode(GL_PROJECTION);
   glLoadIdentity();
   glFrustum(-aspect, aspect, -1.0, 1.0, 2.0, 20.0);
   glMatrixMode(GL_MODELVIEW);
   glLoadIdentity();
   glTranslatef(0.0f, 0.0f, -6.0f);

   glClearColor(0.2f, 0.2f, 0.2f, 1.0f);
   glClearDepth(1.0);
   glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

   glEnable(GL_DEPTH_TEST);
   glDepthFunc(GL_LESS);
   glEnable(GL_CULL_FACE);
   glCullFace(GL_BACK);
   glShadeModel(GL_SMOOTH);

   glPushMatrix();
   glRotatef(30.0f, 1.0f, 0.0f, 0.0f);
   glRotatef(-35.0f, 0.0f, 1.0f, 0.0f);
   glBegin(GL_QUADS);
   for (f = 0; f < 6; f++)
      for (v = 0; v < 4; v++)
         corner(faces[f][v]);
   glEnd();
   glPopMatrix();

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

   ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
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
