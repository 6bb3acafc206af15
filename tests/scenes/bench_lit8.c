/* bench_lit8 (benchmark): bench_lit1's sphere of 204160 triangles in immediate mode, lit by
 * EIGHT positional lights (LIGHT0..7, colors scaled by 1/8), white specular (shininess 32),
 * global ambient 0.1. 1024x768, depth 24. */
#define NLIGHTS 8
#include "bench_lit1.c"
