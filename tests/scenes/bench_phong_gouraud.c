/* bench_phong_gouraud (benchmark): bench_phong's sphere with glShadeModel(GL_SMOOTH), lit
 * per vertex (Gouraud shading). */
#define SHADE_MODEL GL_SMOOTH
#include "bench_phong.c"
