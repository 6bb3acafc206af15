/*
 * ppm.h - write an RGBA image, bottom row first (OSMesa's default layout and what
 * glReadPixels returns), as a binary PPM (P6), the way Mesa's osdemo.c does.
 */
#ifndef PPM_H
#define PPM_H

#include <stdio.h>
#include <GL/gl.h>

static int write_ppm(const char *filename, const GLubyte *buffer, int width, int height)
{
   const int binary = 1;
   FILE *f = fopen(filename, "w");
   int x, y;

   if (!f) {
      perror(filename);
      return 0;
   }
   fprintf(f, binary ? "P6\n" : "P3\n");
   fprintf(f, "# ppm-file created by osdemo.c\n");
   fprintf(f, "%i %i\n", width, height);
   fprintf(f, "255\n");
   fclose(f);
   f = fopen(filename, "ab");  /* reopen in binary append mode */
   if (!f) {
      perror(filename);
      return 0;
   }
   for (y = height - 1; y >= 0; y--) {
      const GLubyte *row = buffer + y * width * 4;
      for (x = 0; x < width; x++) {
         fputc(row[x * 4 + 0], f);   /* write red */
         fputc(row[x * 4 + 1], f);   /* write green */
         fputc(row[x * 4 + 2], f);   /* write blue */
      }
   }
   return fclose(f) == 0;
}

#endif
