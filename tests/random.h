/* random.h: the tests' random numbers: xorshift64, the same sequence on every machine. */
#ifndef RANDOM_H
#define RANDOM_H

#include <stdint.h>

static uint64_t rng = 0x9e3779b97f4a7c15ull;

/* Uniform in [lo, hi). */
static double uniform(double lo, double hi)
{
	rng ^= rng << 13;
	rng ^= rng >> 7;
	rng ^= rng << 17;
	return lo + (hi - lo) * (double)(rng >> 11) / 9007199254740992.0;
}

#endif
