/*
 * rhs_ns.c: ns per call of a built-in model's right-hand side, xdot = (qd, qdd), by each method.
 *
 * Requires: the runtime library (libeomrt.a with its models).  usage: rhs_ns MODEL; prints one
 * line per method: the ns of thread CPU time per rt_rhs at the model's initial state (for a
 * constrained model the constraints solved with the multipliers, as CVODE evaluates it), the best
 * of 7 rounds, and the largest |xdot| difference between the methods.
 */
#define _POSIX_C_SOURCE 200809L
#include <eom.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

static double now(void)
{
	struct timespec t;
	clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
	return (double)t.tv_sec * 1e9 + (double)t.tv_nsec;
}

int main(int argc, char **argv)
{
	const RtModel *m = argc > 1 ? rt_find_model(argv[1]) : NULL;
	if (!m) {
		fprintf(stderr, "usage: rhs_ns MODEL (a model of this build)\n");
		return 2;
	}
	int n = 2 * m->nq;
	double *xd[2] = {calloc((size_t)n, sizeof(double)), calloc((size_t)n, sizeof(double))};
	static const char *const names[2] = {"lagrange", "tmt"};
	for (int meth = 0; meth < 2; meth++) {
		RtSim sim;
		if (rt_sim_init(&sim, m, meth == 0 ? RT_LAGRANGE : RT_TMT, NULL, NULL, NULL, NULL, NULL)) {
			fprintf(stderr, "rhs_ns: %s\n", sim.error);
			return 1;
		}
		double best = 1e300;
		long calls = 20000;
		for (int round = 0; round < 7; round++) {
			double t0 = now();
			for (long k = 0; k < calls; k++)
				if (rt_rhs(&sim, 0, sim.x, xd[meth])) {
					fprintf(stderr, "rhs_ns: %s\n", sim.error);
					return 1;
				}
			double per = (now() - t0) / (double)calls;
			best = per < best ? per : best;
		}
		printf("%s %.0f\n", names[meth], best);
		rt_sim_free(&sim);
	}
	double diff = 0;
	for (int i = 0; i < n; i++)
		diff = fmax(diff, fabs(xd[0][i] - xd[1][i]) / fmax(1, fabs(xd[0][i])));
	printf("difference %.2g\n", diff);
	return 0;
}
