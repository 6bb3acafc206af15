/* bench_gears_immediate (benchmark): bench_gears with the gear commands issued directly
 * every frame instead of through display lists, to measure what the lists gain. */
#define GEARS_IMMEDIATE
#include "bench_gears.c"
