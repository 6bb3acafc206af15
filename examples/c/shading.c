/*
 * shading.c - the three shading methods on one low-polygon sphere, side by side:
 * flat (one color per triangle), Gouraud (glShadeModel(GL_SMOOTH): lit at the vertices,
 * colors interpolated) and Phong (glShadeModel(GL_PHONG_WIN), GL_WIN_phong_shading: the
 * normal interpolated and the lighting equation evaluated at every pixel, so the specular
 * highlights that fall inside a triangle appear and the silhouette's facets stay but the
 * shading has none). Same lights, material and 12 x 8 sphere in each panel.
 *
 * Usage: shading output.ppm
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <math.h>
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>
#include "ppm.h"

#define PANEL 256
#define WIDTH (3 * PANEL)
#define HEIGHT PANEL
#define SLICES 12
#define STACKS 8

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static void sphere_vertex(int i, int j)
{
   double lon = 2 * M_PI * i / SLICES, lat = M_PI * j / STACKS - M_PI / 2;
   double x = cos(lat) * cos(lon), y = sin(lat), z = cos(lat) * sin(lon);
   glNormal3d(x, y, z);
   glVertex3d(x, y, z);
}

static void sphere(void)
{
   int i, j;
   glBegin(GL_TRIANGLES);
   for (i = 0; i < SLICES; i++)
      for (j = 0; j < STACKS; j++) {
         /* Counter-clockwise seen from outside; the last vertex is the provoking one
          * (flat shading's color). */
         sphere_vertex(i, j); sphere_vertex(i, j + 1); sphere_vertex(i + 1, j + 1);
         sphere_vertex(i, j); sphere_vertex(i + 1, j + 1); sphere_vertex(i + 1, j);
      }
   glEnd();
}

int main(int argc, char *argv[])
{
   static const GLenum models[3] = {GL_FLAT, GL_SMOOTH, GL_PHONG_WIN};
   static const GLfloat white[4] = {1, 1, 1, 1}, dir[4] = {-1, 1.2f, 1.5f, 0};
   static const GLfloat warm[4] = {0.9f, 0.6f, 0.3f, 1}, point[4] = {2.2f, -0.8f, -2.0f, 1};
   static const GLfloat amb[4] = {0.15f, 0.15f, 0.2f, 1}, diff[4] = {0.35f, 0.45f, 0.8f, 1};
   static const GLfloat spec[4] = {0.9f, 0.9f, 0.9f, 1};
   GLubyte *buffer;
   OSMesaContext ctx;
   const char *ext;
   int k;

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
   ext = (const char *)glGetString(GL_EXTENSIONS);
   if (!ext || !strstr(ext, "GL_WIN_phong_shading ")) {
      /* Elsewhere (Mesa) the third panel shades as the second. */
      fprintf(stderr, "note: no GL_WIN_phong_shading; the Phong panel is drawn with GL_SMOOTH\n");
   }

   glClearColor(0.06f, 0.06f, 0.1f, 1);
   glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
   glEnable(GL_DEPTH_TEST);
   glEnable(GL_LIGHTING);
   glEnable(GL_LIGHT0);
   glEnable(GL_LIGHT1);
   glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
   glLightfv(GL_LIGHT0, GL_SPECULAR, white);
   glLightfv(GL_LIGHT1, GL_DIFFUSE, warm);
   glLightfv(GL_LIGHT1, GL_SPECULAR, warm);
   glLightf(GL_LIGHT1, GL_QUADRATIC_ATTENUATION, 0.1f);
   glMaterialfv(GL_FRONT, GL_DIFFUSE, diff);
   glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
   glMaterialf(GL_FRONT, GL_SHININESS, 60);

   for (k = 0; k < 3; k++) {
      glViewport(k * PANEL, 0, PANEL, PANEL);
      glMatrixMode(GL_PROJECTION);
      glLoadIdentity();
      glFrustum(-0.5, 0.5, -0.5, 0.5, 1.5, 10);
      glMatrixMode(GL_MODELVIEW);
      glLoadIdentity();
      /* Lights in eye space. */
      glLightfv(GL_LIGHT0, GL_POSITION, dir);
      glLightfv(GL_LIGHT1, GL_POSITION, point);
      glTranslatef(0, 0, -4.2f);
      glRotatef(25, 1, 0, 0);
      glRotatef(20, 0, 1, 0);
      glShadeModel(models[k]);
      if (glGetError() != GL_NO_ERROR)
         glShadeModel(GL_SMOOTH);
      sphere();
   }
   glFinish();

   if (!write_ppm(argv[1], buffer, WIDTH, HEIGHT))
      return 1;
   OSMesaDestroyContext(ctx);
   free(buffer);
   return 0;
}
