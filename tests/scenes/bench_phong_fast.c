/* bench_phong_fast (benchmark): bench_phong with GL_PHONG_HINT_WIN GL_FASTEST (approximate
 * normalizations and specular powers, base::light::Fast). */
#define PHONG_HINT GL_FASTEST
#include "bench_phong.c"
