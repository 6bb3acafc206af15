/* bench_list (benchmark): bench_smalltris's sphere of 204160 triangles (the same glColor3f +
 * glVertex3f commands) compiled once into a display list with GL_COMPILE, replayed by one
 * glCallList per frame. Compare with bench_smalltris (immediate mode) and bench_elements
 * (glDrawElements) on identical geometry. 1024x768, depth 24. */
#define SPHERE_LIST
#include "bench_smalltris.c"
