/*
 * rk4.c: the classical fixed-step Runge-Kutta integrator, behind RtIntegratorOps.
 *
 * Requires: eom.h, rhs.c (rt_power), dense.c (rt_describe_state); a simulation whose sim->rhs
 *   sim.c has chosen (every stage evaluates it); opt.step > 0.
 * Produces: rt_rk4_ops; rt_rk4_steps.  Each output interval is cut into ceil(span / step)
 *   equal steps, so that every output time is landed on exactly; a run whose steps would pass
 *   RT_RK4_MAX_STEPS is refused before the interval that would pass it, with the limit named.
 *   rt_rk4_root_ops: walk.c's root functions checked at the end of every step, a crossing
 *   located on the RK4 solution itself (a step of theta h from the step's start, theta found
 *   by regula falsi, Illinois) to 1e-13 s; the next interval starts at the root.  With
 *   opt.work, W (sim->nc_work) by the same stages: RK4 on (x, W) with W' = rt_power.  A run
 *   past opt.cpu_deadline (looked at every 256 steps) stops with an error.
 * Nothing here depends on SUNDIALS.
 */
#include "eom.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The CPU time limit (opt.cpu_deadline) is looked at every this many steps. */
#define RK4_CPU_EVERY 256

typedef struct {
	double *k1, *k2, *k3, *k4, *y;    /* the stages, n each, in one block */
	/* root finding: walk.c's functions; their values at sim->t (g0, valid when have_g0), at
	 * the step's end (g1) and at a trial point (gm); the state at the step's end (x1) and at
	 * a trial point (xm); the roots crossed in a step and where */
	const RtRoots *roots;
	double *g0, *g1, *gm, *x1, *xm, *theta;
	int *cross;
	int have_g0;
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

/* A stage: k = f(t, y) and, when pw is not NULL, *pw = W's rate there.  0, 1 for a non-finite
 * value, or -1 (sim->error). */
static int stage(RtSim *sim, double t, const double *y, double *k, double *pw)
{
	int bad = sim->rhs(sim, t, y, k);
	return bad || !pw ? bad : rt_power(sim, t, y, pw);
}

/* One step of h from (t, x) into out (which may be x); with w (W at t, replaced by W at t + h)
 * the work too, by the same stages.  0, or -1 with sim->error. */
static int rk4_step(RtSim *sim, double t, const double *x, double h, double *out, double *w)
{
	Rk4 *r = sim->integ;
	int n = sim->n;
	double *k1 = r->k1, *k2 = r->k2, *k3 = r->k3, *k4 = r->k4, *y = r->y;
	double p[4] = {0, 0, 0, 0};
	int bad = stage(sim, t, x, k1, w ? &p[0] : NULL);
	for (int i = 0; i < n && !bad; i++)
		y[i] = x[i] + h / 2 * k1[i];
	bad = bad ? bad : stage(sim, t + h / 2, y, k2, w ? &p[1] : NULL);
	for (int i = 0; i < n && !bad; i++)
		y[i] = x[i] + h / 2 * k2[i];
	bad = bad ? bad : stage(sim, t + h / 2, y, k3, w ? &p[2] : NULL);
	for (int i = 0; i < n && !bad; i++)
		y[i] = x[i] + h * k3[i];
	bad = bad ? bad : stage(sim, t + h, y, k4, w ? &p[3] : NULL);
	sim->stats.rhs_evals += 4;
	if (bad) {
		if (bad > 0)
			rt_describe_state(sim, t, x, "the state or its derivative is not finite");
		return -1;
	}
	for (int i = 0; i < n; i++)
		out[i] = x[i] + h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
	if (w)
		*w += h / 6 * (p[0] + 2 * p[1] + 2 * p[2] + p[3]);
	return 0;
}

/* sim->nc_work when W is integrated, else NULL. */
static double *work_of(RtSim *sim)
{
	return sim->opt.work && sim->model->power ? &sim->nc_work : NULL;
}

/* The steps toward tout: ceil(span / step) equal ones, or -1 (with sim->error) past the limit. */
static long rk4_plan(RtSim *sim, double tout)
{
	double need = rt_rk4_steps(tout - sim->t, sim->opt.step);
	if (need > (double)(RT_RK4_MAX_STEPS - sim->stats.steps)) {
		snprintf(sim->error, sizeof sim->error,
		         "RK4 needs %.3g steps of at most %g to reach t = %g, more than its limit of "
		         "%ld steps (RT_RK4_MAX_STEPS)",
		         need + (double)sim->stats.steps, sim->opt.step, tout, RT_RK4_MAX_STEPS);
		return -1;
	}
	return (long)need;
}

static int rk4_advance(RtSim *sim, double tout)
{
	Rk4 *r = sim->integ;
	double span = tout - sim->t;
	if (span <= 0)
		return 0;
	long steps = rk4_plan(sim, tout);
	if (steps < 0)
		return -1;
	double t0 = sim->t;
	r->have_g0 = 0;
	for (long s = 0; s < steps; s++) {
		double t = t0 + span * (double)s / (double)steps;
		double h = t0 + span * (double)(s + 1) / (double)steps - t;
		if (rk4_step(sim, t, sim->x, h, sim->x, work_of(sim)))
			return -1;
		sim->stats.steps++;
		sim->stats.last_step = h;
		sim->t = s + 1 == steps ? tout : t + h;
		if (s % RK4_CPU_EVERY == RK4_CPU_EVERY - 1 && rt_cpu_spent(sim, sim->t))
			return -1;
	}
	return 0;
}

/* ---- root finding ---- */

static int rk4_roots_init(RtSim *sim, const RtRoots *roots)
{
	Rk4 *r = sim->integ;
	int n = sim->n, m = roots->n;
	double *g = calloc(4 * (size_t)m + 2 * (size_t)n + 1, sizeof *g);
	r->cross = calloc((size_t)m + 1, sizeof *r->cross);
	if (!g || !r->cross) {
		free(g);
		snprintf(sim->error, sizeof sim->error, "out of memory");
		return -1;
	}
	r->roots = roots;
	r->g0 = g;
	r->g1 = g + m;
	r->gm = r->g1 + m;
	r->theta = r->gm + m;
	r->x1 = r->theta + m;
	r->xm = r->x1 + n;
	r->have_g0 = 0;
	return 0;
}

static int roots_at(RtSim *sim, double t, const double *x, double *g)
{
	Rk4 *r = sim->integ;
	sim->stats.root_evals++;
	return r->roots->g(sim, t, x, g);
}

/* Whether root i crosses zero in its direction from a to b: from the wrong side of zero (not
 * from zero itself: a root just returned is not crossed again) to zero or the other side. */
static int crosses(int direction, double a, double b)
{
	if (direction > 0)
		return a < 0 && b >= 0;
	if (direction < 0)
		return a > 0 && b <= 0;
	return (a < 0 && b >= 0) || (a > 0 && b <= 0);
}

/* The crossing of root i in the step of h from (t, x): theta in (0, 1] with the state of an RK4
 * step of theta h on the crossed side, found by the Illinois variant of regula falsi on the
 * bracket [0, 1] to 1e-13 s (or 4 units of roundoff of t); the RK4 solution itself, not an
 * interpolant, so the state at the event is as accurate as at any step.  -1 on an error. */
static double rk4_locate(RtSim *sim, int i, double t, const double *x, double h)
{
	Rk4 *r = sim->integ;
	int dir = r->roots->direction[i];
	double lo = 0, hi = 1, glo = r->g0[i], ghi = r->g1[i];
	double tol = (1e-13 + 4 * 2.2e-16 * fabs(t)) / h;
	int side = 0;
	for (int it = 0; it < 200 && hi - lo > tol; it++) {
		double th = lo + (hi - lo) * glo / (glo - ghi);
		if (!(th > lo && th < hi))    /* rounding at the bracket's ends */
			th = (lo + hi) / 2;
		if (rk4_step(sim, t, x, th * h, r->xm, NULL) || roots_at(sim, t + th * h, r->xm, r->gm))
			return -1;
		double gm = r->gm[i];
		if (crosses(dir, glo, gm)) {
			hi = th;
			ghi = gm;
			if (side == 1)
				glo /= 2;
			side = 1;
		} else {
			lo = th;
			glo = gm;
			if (side == -1)
				ghi /= 2;
			side = -1;
		}
	}
	return hi;
}

/* As rk4_advance, with the roots of every step located; the first that stops ends the
 * advance there (its state an RK4 step from the step's start), the others are passed. */
static int rk4_roots_advance(RtSim *sim, double tout, int *which)
{
	Rk4 *r = sim->integ;
	const RtRoots *roots = r->roots;
	int m = roots->n, n = sim->n;
	double span = tout - sim->t;
	if (span <= 0)
		return 0;
	long steps = rk4_plan(sim, tout);
	if (steps < 0)
		return -1;
	if (!r->have_g0 && roots_at(sim, sim->t, sim->x, r->g0))
		return -1;
	r->have_g0 = 1;
	double t0 = sim->t;
	for (long s = 0; s < steps; s++) {
		double t = t0 + span * (double)s / (double)steps;
		double h = t0 + span * (double)(s + 1) / (double)steps - t;
		double tnext = s + 1 == steps ? tout : t + h;
		double *w = work_of(sim), w1 = sim->nc_work, wm;
		if (rk4_step(sim, t, sim->x, h, r->x1, w ? &w1 : NULL) ||
		    roots_at(sim, tnext, r->x1, r->g1)) {
			r->have_g0 = 0;
			return -1;
		}
		sim->stats.steps++;
		sim->stats.last_step = h;
		if (s % RK4_CPU_EVERY == RK4_CPU_EVERY - 1 && rt_cpu_spent(sim, sim->t)) {
			r->have_g0 = 0;
			return -1;
		}
		int nc = 0;
		for (int i = 0; i < m; i++)
			if (crosses(roots->direction[i], r->g0[i], r->g1[i])) {
				double th = rk4_locate(sim, i, t, sim->x, h);
				if (th < 0) {
					r->have_g0 = 0;
					return -1;
				}
				/* in order of theta */
				int k = nc++;
				for (; k > 0 && r->theta[k - 1] > th; k--) {
					r->theta[k] = r->theta[k - 1];
					r->cross[k] = r->cross[k - 1];
				}
				r->theta[k] = th;
				r->cross[k] = i;
			}
		for (int k = 0; k < nc; k++) {
			double th = r->theta[k], te = th == 1 ? tnext : t + th * h;
			wm = sim->nc_work;
			if (rk4_step(sim, t, sim->x, th * h, r->xm, w ? &wm : NULL)) {
				r->have_g0 = 0;
				return -1;
			}
			if (roots->stops(sim, r->cross[k], te, r->xm)) {
				memcpy(sim->x, r->xm, sizeof(double) * (size_t)n);
				sim->nc_work = wm;
				sim->t = te;
				r->have_g0 = 0;
				*which = r->cross[k];
				return 1;
			}
			sim->stats.roots_passed++;
		}
		memcpy(sim->x, r->x1, sizeof(double) * (size_t)n);
		memcpy(r->g0, r->g1, sizeof(double) * (size_t)m);
		sim->nc_work = w1;
		sim->t = tnext;
	}
	return 0;
}

static int rk4_restart(RtSim *sim)
{
	Rk4 *r = sim->integ;
	r->have_g0 = 0;
	return 0;
}

static void rk4_stats(RtSim *sim)
{
	(void)sim;    /* counted as it goes */
}

static void rk4_free(RtSim *sim)
{
	Rk4 *r = sim->integ;
	if (r) {
		free(r->k1);
		free(r->g0);
		free(r->cross);
	}
	free(r);
	sim->integ = NULL;
}

const RtIntegratorOps rt_rk4_ops = {
	.name = "RK4",
	.init = rk4_init,
	.advance = rk4_advance,
	.stats = rk4_stats,
	.free = rk4_free,
	.roots = &rt_rk4_root_ops,
};
const RtRootOps rt_rk4_root_ops = {rk4_roots_init, rk4_roots_advance, rk4_restart};
