/*
 * rk4.c: the classical fixed-step Runge-Kutta integrator, behind RtIntegratorOps.
 *
 * Requires: eom.h, rhs.c (rt_rhs, rt_describe_state); opt.step > 0.
 * Produces: rt_rk4_ops; rt_rk4_steps.  Each output interval is cut into ceil(span / step)
 *   equal steps, so that every output time is landed on exactly; a run whose steps would pass
 *   RT_RK4_MAX_STEPS is refused before the interval that would pass it, with the limit named.
 * Nothing here depends on SUNDIALS.
 */
#include "eom.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

typedef struct {
	double *k1, *k2, *k3, *k4, *y;    /* the stages, n each, in one block */
} Rk4;

double rt_rk4_steps(double span, double h)
{
	double steps = ceil(span / h - 1e-9);
	return steps < 1 ? 1 : steps;
}

static int rk4_init(RtSim *sim)
{
	if (!(sim->opt.step > 0)) {
		snprintf(sim->error, sizeof sim->error, "the RK4 step must be positive");
		return -1;
	}
	Rk4 *r = calloc(1, sizeof *r);
	double *k = calloc(5 * (size_t)sim->n, sizeof *k);
	if (!r || !k) {
		free(r);
		free(k);
		snprintf(sim->error, sizeof sim->error, "out of memory");
		return -1;
	}
	r->k1 = k;
	r->k2 = k + sim->n;
	r->k3 = r->k2 + sim->n;
	r->k4 = r->k3 + sim->n;
	r->y = r->k4 + sim->n;
	sim->integ = r;
	sim->stats.order = 4;
	return 0;
}

static int rk4_advance(RtSim *sim, double tout)
{
	Rk4 *r = sim->integ;
	int n = sim->n;
	double *k1 = r->k1, *k2 = r->k2, *k3 = r->k3, *k4 = r->k4, *y = r->y;
	double span = tout - sim->t;
	if (span <= 0)
		return 0;
	double need = rt_rk4_steps(span, sim->opt.step);
	if (need > (double)(RT_RK4_MAX_STEPS - sim->stats.steps)) {
		snprintf(sim->error, sizeof sim->error,
		         "RK4 needs %.3g steps of at most %g to reach t = %g, more than its limit of "
		         "%ld steps (RT_RK4_MAX_STEPS)",
		         need + (double)sim->stats.steps, sim->opt.step, tout, RT_RK4_MAX_STEPS);
		return -1;
	}
	long steps = (long)need;
	double t0 = sim->t;
	for (long s = 0; s < steps; s++) {
		double t = t0 + span * (double)s / (double)steps;
		double h = t0 + span * (double)(s + 1) / (double)steps - t;
		double *x = sim->x;
		int bad = rt_rhs(sim, t, x, k1);
		for (int i = 0; i < n && !bad; i++)
			y[i] = x[i] + h / 2 * k1[i];
		bad = bad ? bad : rt_rhs(sim, t + h / 2, y, k2);
		for (int i = 0; i < n && !bad; i++)
			y[i] = x[i] + h / 2 * k2[i];
		bad = bad ? bad : rt_rhs(sim, t + h / 2, y, k3);
		for (int i = 0; i < n && !bad; i++)
			y[i] = x[i] + h * k3[i];
		bad = bad ? bad : rt_rhs(sim, t + h, y, k4);
		if (bad) {
			if (bad > 0)
				rt_describe_state(sim, t, x, "the state or its derivative is not finite");
			return -1;
		}
		for (int i = 0; i < n; i++)
			x[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
		sim->stats.steps++;
		sim->stats.rhs_evals += 4;
		sim->stats.last_step = h;
		sim->t = s + 1 == steps ? tout : t + h;
	}
	return 0;
}

static void rk4_stats(RtSim *sim)
{
	(void)sim;    /* counted as it goes */
}

static void rk4_free(RtSim *sim)
{
	Rk4 *r = sim->integ;
	if (r)
		free(r->k1);
	free(r);
	sim->integ = NULL;
}

const RtIntegratorOps rt_rk4_ops = {"RK4", rk4_init, rk4_advance, rk4_stats, rk4_free};
