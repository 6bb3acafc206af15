/* The image the Red Book's imaging examples draw. The book reads Data/leeds.bin (a photograph
 * not bundled here); these minimal versions make a 256 x 256 RGB image of the same kind
 * instead: smooth gradients, rings and a few flat patches, so that color tables, filters,
 * histograms and minmax have something to show. Shared by colortable.c, colormatrix.c,
 * convolution.c, histogram.c and minmax.c. */
#include <math.h>
#include <stdlib.h>

static GLubyte *readImage(GLsizei *width, GLsizei *height)
{
    const int w = 256, h = 256;
    GLubyte *p = malloc((size_t)w * h * 3);
    for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) {
            double dx = x - 128.0, dy = y - 110.0, r = sqrt(dx * dx + dy * dy);
            double ring = 0.5 + 0.5 * cos(r / 6.0);
            GLubyte *q = p + ((size_t)y * w + x) * 3;
            q[0] = (GLubyte)(x * 0.6 + 100.0 * ring);
            q[1] = (GLubyte)(y * 0.7 + 60.0 * (1.0 - ring));
            q[2] = (GLubyte)(255.0 * ring * (r < 90.0));
            if (x > 180 && y > 180) q[0] = q[1] = q[2] = 200; /* a flat patch */
            if (x < 40 && y > 200) q[0] = 30, q[1] = 160, q[2] = 60;
        }
    *width = w;
    *height = h;
    return p;
}

/* The Red Book's programs of this kind stop when the imaging subset is missing. */
static void require_imaging(void)
{
    if (!glutExtensionSupported("GL_ARB_imaging")) {
        fprintf(stderr, "This program requires the GL_ARB_imaging extension\n");
        exit(1);
    }
}
