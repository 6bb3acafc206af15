/*
 * sphere.c - two interpenetrating Gouraud-shaded spheres in perspective.
 *
 * There is no glLight here: each vertex's color is computed on the CPU from a
 * simple diffuse + specular model and passed with glColor3f, and the
 * rasterizer interpolates it (Gouraud shading). The depth test draws the
 * curve where the spheres intersect.
 *
 * Usage: sphere output.ppm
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

static const float light[3] = {-0.48f, 0.64f, 0.6f};   /* unit length */

/* Color of a vertex with unit normal n (eye space) on a surface of color c. */
static void shade(const float n[3], const float c[3])
{
   float d = n[0] * light[0] + n[1] * light[1] + n[2] * light[2];
   float h[3] = {light[0], light[1], light[2] + 1.0f};   /* half vector, viewer at +z */
   float hl = sqrtf(h[0] * h[0] + h[1] * h[1] + h[2] * h[2]);
   float s = (n[0] * h[0] + n[1] * h[1] + n[2] * h[2]) / hl;
   float r, g, b;

   if (d < 0.0f)
      d = 0.0f;
   s = (d > 0.0f && s > 0.0f) ? powf(s, 40.0f) : 0.0f;
   r = c[0] * (0.15f + 0.85f * d) + 0.6f * s;
   g = c[1] * (0.15f + 0.85f * d) + 0.6f * s;
   b = c[2] * (0.15f + 0.85f * d) + 0.6f * s;
   glColor3f(r > 1.0f ? 1.0f : r, g > 1.0f ? 1.0f : g, b > 1.0f ? 1.0f : b);
}

static void vertex(float lat, float lng, float radius, const float c[3])
{
   float n[3];
   n[0] = cosf(lat) * sinf(lng);
   n[1] = sinf(lat);
   n[2] = cosf(lat) * cosf(lng);
   shade(n, c);
   glVertex3f(radius * n[0], radius * n[1], radius * n[2]);
}

/* A sphere centred at the current origin, one quad strip per latitude band. */
static void sphere(float radius, int stacks, int slices, const float c[3])
{
   int i, j;

   for (i = 0; i < stacks; i++) {
      float lat0 = (float) (-M_PI / 2.0 + M_PI * i / stacks);
      float lat1 = (float) (-M_PI / 2.0 + M_PI * (i + 1) / stacks);
      glBegin(GL_QUAD_STRIP);
      for (j = 0; j <= slices; j++) {
         float lng = (float) (2.0 * M_PI * j / slices);
         vertex(lat1, lng, radius, c);
         vertex(lat0, lng, radius, c);
      }
      glEnd();
   }
}

static void render_image(void)
{
   static const float orange[3] = {1.0f, 0.55f, 0.1f};
   static const float blue[3] = {0.2f, 0.45f, 1.0f};
   const GLfloat aspect = (GLfloat) WIDTH / (GLfloat) HEIGHT;

   glViewport(0, 0, WIDTH, HEIGHT);
   glMatrixMode(GL_PROJECTION);
   glLoadIdentity();
   glFrustum(-aspect, aspect, -1.0, 1.0, 3.0, 30.0);
   glMatrixMode(GL_MODELVIEW);
   glLoadIdentity();
   glTranslatef(0.0f, 0.0f, -8.0f);

   glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
   glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

   glEnable(GL_DEPTH_TEST);
   glEnable(GL_CULL_FACE);
   glShadeModel(GL_SMOOTH);

   /* Only translations: object-space normals are eye-space normals. */
   glPushMatrix();
   glTranslatef(-0.6f, 0.0f, 0.0f);
   sphere(1.6f, 32, 48, orange);
   glPopMatrix();

   glPushMatrix();
   glTranslatef(1.3f, -0.4f, 0.6f);
   sphere(1.0f, 24, 36, blue);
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
