/*
 * cvode.c: the CVODE integrator (SUNDIALS 6), behind RtIntegratorOps, after the SUNDIALS
 * examples: every call's return checked and reported by its flag name, one cleanup path
 * freeing in reverse order of creation, a right-hand side that returns 1 on a non-finite value
 * so that CVODE retries a smaller step.
 *
 * Requires: eom.h, cvode_core.c; a simulation whose sim->rhs sim.c has chosen (the
 *   integrator evaluates it); libsundials_cvode.  Built with RT_NO_CVODE it is empty:
 *   cvode_core.c holds the stand-in.
 * Produces: rt_cvode_ops.  The Jacobian of the first-order system,
 *   J = [[0, I], [-M^-1 R_q, -M^-1 R_qd]] from the model's generated Jacobians of
 *   R = M qdd - F (qdd taken from CVODE's f(t, y)), through CVodeSetJacFn, unless the method
 *   has none or opt.jac_fd asks for CVODE's difference quotients.  rt_cvode_root_ops: walk.c's
 *   root functions and directions through CVodeRootInit; a root that does not stop is
 *   integrated past (passed again within one step, it is held at its side while its value is
 *   rounding: cvode_roots_advance); a restart is CVodeReInit, with the counts before it
 *   carried over so that the statistics cover the whole run.  opt.cpu_deadline is looked at
 *   every 64 right-hand sides and at every root passed (a right-hand side past it fails the
 *   integration).  The setup, counters and messages shared with the projected CVODE
 *   (cvode_proj.c): cvode_core.c.
 */
#ifndef RT_NO_CVODE

#include "eom.h"
#include "cvode_core.h"

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
	RtCvodeCore core;       /* first: the projected integrator of cvode_proj.c has one too */
	double *jwork;          /* the analytic Jacobian's M, Rq, Rqd (nq*nq each) */
	/* root finding: walk.c's functions, CVodeGetRootInfo's answer, and the counts of the
	 * integrations before the latest CVodeReInit (which sets CVODE's own to zero) */
	const RtRoots *roots;
	int *rootdir, *found;
	/* passed[i]: root i's passes since the latest event; a root passed again is held: while
	 * |g_i| <= hold[i] (its rounding) CVODE sees hold_sign[i] * hold[i], the side it came
	 * from (hold[i] = 0: not held); gx, gwork: a state and two rows of root values for the
	 * band's estimate */
	double *hold, *gx, *gwork;
	int *hold_sign, *passed;
	int roots_on;           /* CVODE has them now: rt_sim_advance turns them off */
	long evals;             /* right-hand sides, for the CPU time limit's checks */
	RtStats base;
} Cvode;

static int rhs(sunrealtype t, N_Vector y, N_Vector ydot, void *user)
{
	RtSim *sim = user;
	Cvode *c = sim->integ;
	if (++c->evals % CVODE_CPU_EVERY == 0 && rt_cpu_spent(sim, t))
		return -1;  /* unrecoverable: CVode returns CV_RHSFUNC_FAIL with sim->error */
	return sim->rhs(sim, t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
}

/* J = d(qd, qdd)/d(q, qd) with M qdd = F: dqdd/dq = -M^-1 R_q, dqdd/dqd = -M^-1 R_qd, R_q at the
 * qdd of fy.  Dense SUNMatrix: column-major. */
static int jac(sunrealtype t, N_Vector y, N_Vector fy, SUNMatrix J, void *user, N_Vector t1,
               N_Vector t2, N_Vector t3)
{
	(void)t1;
	(void)t2;
	(void)t3;
	RtSim *sim = user;
	Cvode *c = sim->integ;
	int nq = sim->model->nq;
	const double *x = N_VGetArrayPointer(y), *xdot = N_VGetArrayPointer(fy);
	double *M = c->jwork, *Rq = M + nq * nq, *Rqd = Rq + nq * nq;
	sim->method->mass(x, sim->p, M);
	if (rt_cholesky(nq, M))
		return 1;   /* recoverable: rhs reports the pivot when it meets it */
	/* the inputs of the latest evaluation, at this time (u[nu] = t, for models that use it) */
	sim->ut[sim->model->nu] = t;
	sim->method->jacobians(x, x + nq, xdot + nq, sim->p, sim->ut, Rq, Rqd, NULL);
	SUNMatZero(J);
	for (int i = 0; i < nq; i++)
		SM_ELEMENT_D(J, i, nq + i) = 1.0;
	double *col = Rqd + nq * nq;    /* the nq reals after Rqd */
	for (int k = 0; k < 2 * nq; k++) {
		const double *R = k < nq ? Rq : Rqd;
		int kk = k % nq;
		for (int i = 0; i < nq; i++)
			col[i] = R[i * nq + kk];
		rt_cholesky_solve(nq, M, col);
		for (int i = 0; i < nq; i++) {
			if (!isfinite(col[i]))
				return 1;
			SM_ELEMENT_D(J, nq + i, k) = -col[i];
		}
	}
	return 0;
}

static int cvode_init(RtSim *sim)
{
	Cvode *c = calloc(1, sizeof *c);
	if (!c)
		return rt_cvode_oom(sim, "calloc");
	sim->integ = c;
	int flag;
	if (rt_cvode_core_init(sim, &c->core, sim->opt.lmm_bdf ? CV_BDF : CV_ADAMS, rhs))
		return -1;
	if (sim->method->jacobians && !sim->opt.jac_fd) {
		int nq = sim->model->nq;
		c->jwork = malloc(sizeof(double) * (size_t)(3 * nq * nq + nq));
		if (!c->jwork)
			return rt_cvode_oom(sim, "malloc");
		if ((flag = CVodeSetJacFn(c->core.mem, jac)) != CVLS_SUCCESS)
			return rt_cvode_failed(sim, "CVodeSetJacFn", flag);
		sim->stats.analytic_jac = 1;
	}
	return 0;
}

static void cvode_stats(RtSim *sim)
{
	Cvode *c = sim->integ;
	if (!c || !c->core.mem)
		return;
	RtStats *s = &sim->stats;
	long v;
	rt_cvode_core_stats(&c->core, s);
	if (c->roots && CVodeGetNumGEvals(c->core.mem, &v) == CV_SUCCESS)
		s->root_evals = v;
	s->steps += c->base.steps;
	s->rhs_evals += c->base.rhs_evals;
	s->jac_evals += c->base.jac_evals;
	s->lin_rhs_evals += c->base.lin_rhs_evals;
	s->err_test_fails += c->base.err_test_fails;
	s->nonlin_iters += c->base.nonlin_iters;
	s->nonlin_fails += c->base.nonlin_fails;
	s->root_evals += c->base.root_evals;
}

static int cvode_advance(RtSim *sim, double tout)
{
	Cvode *c = sim->integ;
	if (tout <= sim->t)
		return 0;
	sim->error[0] = 0;
	int flag;
	/* rt_sim_advance integrates as if there were no roots */
	if (c->roots_on && (flag = CVodeRootInit(c->core.mem, 0, NULL)) != CV_SUCCESS)
		return rt_cvode_failed(sim, "CVodeRootInit", flag);
	c->roots_on = 0;
	return rt_cvode_core_advance(sim, &c->core, tout) < 0 ? -1 : 0;
}

/* ---- root finding ---- */

static int root_fn(sunrealtype t, N_Vector y, sunrealtype *gout, void *user)
{
	RtSim *sim = user;
	Cvode *c = sim->integ;
	/* CVODE cannot be told why: the message stays in sim->error, the flag names the call */
	if (c->roots->g(sim, t, N_VGetArrayPointer(y), gout))
		return -1;
	for (int i = 0; i < c->roots->n; i++)
		if (c->hold[i] > 0 && fabs(gout[i]) <= c->hold[i])
			gout[i] = c->hold_sign[i] * c->hold[i];
	return 0;
}

/* The rounding band of root i at the state x of a pass: 1e3 unit roundoffs of the root's
 * scale, 1 plus the sum over the coordinates of |dg/dq_j| (1 + |q_j|) (central differences at
 * 1e-6 of each coordinate's scale), so that a root of any units is held only where its value
 * is rounding.  0 when the root functions cannot be evaluated (the root then is not held). */
static double hold_band(RtSim *sim, int i, double t, const double *x)
{
	Cvode *c = sim->integ;
	int nr = c->roots->n, nq = sim->model->nq;
	double scale = 1;
	memcpy(c->gx, x, sizeof *c->gx * (size_t)sim->n);
	for (int j = 0; j < nq; j++) {
		double h = 1e-6 * (1 + fabs(x[j]));
		c->gx[j] = x[j] + h;
		int bad = c->roots->g(sim, t, c->gx, c->gwork);
		c->gx[j] = x[j] - h;
		bad |= c->roots->g(sim, t, c->gx, c->gwork + nr);
		c->gx[j] = x[j];
		double d = fabs(c->gwork[i] - c->gwork[nr + i]) / 2e-6;
		if (bad || !isfinite(d))
			return 0;
		scale += d;
	}
	return 1e3 * DBL_EPSILON * scale;
}

static int roots_on(RtSim *sim)
{
	Cvode *c = sim->integ;
	const RtRoots *roots = c->roots;
	int flag;
	if ((flag = CVodeRootInit(c->core.mem, roots->n, root_fn)) != CV_SUCCESS)
		return rt_cvode_failed(sim, "CVodeRootInit", flag);
	if ((flag = CVodeSetRootDirection(c->core.mem, c->rootdir)) != CV_SUCCESS)
		return rt_cvode_failed(sim, "CVodeSetRootDirection", flag);
	/* a guard is zero where a reset leaves the state (the feet swapped): not a warning */
	if ((flag = CVodeSetNoInactiveRootWarn(c->core.mem)) != CV_SUCCESS)
		return rt_cvode_failed(sim, "CVodeSetNoInactiveRootWarn", flag);
	c->roots_on = 1;
	return 0;
}

static int cvode_roots_init(RtSim *sim, const RtRoots *roots)
{
	Cvode *c = sim->integ;
	c->roots = roots;
	size_t nr = (size_t)roots->n + 1;
	c->rootdir = calloc(nr, sizeof *c->rootdir);
	c->found = calloc(nr, sizeof *c->found);
	c->hold_sign = calloc(2 * nr, sizeof *c->hold_sign);
	c->hold = calloc(3 * nr + (size_t)sim->n, sizeof *c->hold);
	if (!c->rootdir || !c->found || !c->hold_sign || !c->hold)
		return rt_cvode_oom(sim, "calloc");
	c->gwork = c->hold + nr;
	c->gx = c->gwork + 2 * nr;
	c->passed = c->hold_sign + nr;
	for (int i = 0; i < roots->n; i++)
		c->rootdir[i] = roots->direction[i];
	return roots_on(sim);
}

static int cvode_restart(RtSim *sim);

/* CVODE returns a root at the first point past the sign change that its tolerance
 * ((|t| + |h|) * 100 * unit roundoff) allows.  A root that does not stop is passed by a restart
 * there: going on without one, CVODE fails (CV_ILL_INPUT, "root found at and very near") when
 * the guard stays exactly zero a little longer, as cos(alpha) - cos(beta) does for a while
 * where alpha and beta agree to the last bits; at a restart such a guard is set aside until it
 * leaves zero.
 * A guard can also stay within rounding of zero without being zero: the biped's
 * cos(alpha) - cos(beta) along beta = -alpha, beta' = -alpha' (the legs scissoring through
 * each other, where a heel strike at the scuff leaves them) is zero to second order, and its
 * computed value changes sign every few ulps of time.  Each change is a root that does not
 * stop (the guard does not move), and the restart after it lets CVODE find the next within
 * its root tolerance, from a first step as small: the integration crept on by about 1e-20 s
 * a root, for ever.  So a root passed a second time since the latest event is held at the
 * side it came from while its value is within its rounding band (hold_band): CVODE then steps
 * on as over a constant, and the root counts again once its value leaves the band, found
 * there if it leaves on the other side.  A first pass (the biped's scuff at mid-stance) is
 * not held, so that the next crossing of that guard (its heel strike) is found at its zero,
 * not at the band's edge. */
static int cvode_roots_advance(RtSim *sim, double tout, int *which)
{
	Cvode *c = sim->integ;
	if (tout <= sim->t)
		return 0;
	sim->error[0] = 0;
	/* back from rt_sim_advance: the roots again, and a restart so that CVODE looks at them
	 * from here */
	if (!c->roots_on && (roots_on(sim) || cvode_restart(sim)))
		return -1;
	for (;;) {
		int flag = rt_cvode_core_advance(sim, &c->core, tout);
		double t = sim->t;
		if (flag < 0)
			return -1;
		if (flag != CV_ROOT_RETURN)
			return 0;
		if ((flag = CVodeGetRootInfo(c->core.mem, c->found)) != CV_SUCCESS)
			return rt_cvode_failed(sim, "CVodeGetRootInfo", flag);
		for (int i = 0; i < c->roots->n; i++)
			if (c->found[i] && c->roots->stops(sim, i, t, sim->x)) {
				*which = i;
				return 1;
			}
		for (int i = 0; i < c->roots->n; i++)
			if (c->found[i] && ++c->passed[i] > 1) {
				c->hold[i] = hold_band(sim, i, t, sim->x);
				c->hold_sign[i] = -c->found[i];
			}
		sim->stats.roots_passed++;
		if (rt_cpu_spent(sim, t))
			return -1;
		if (cvode_restart(sim))
			return -1;
		if (t >= tout)  /* passed at the output time itself: CVode would be too close */
			return 0;
	}
}

static int cvode_restart(RtSim *sim)
{
	Cvode *c = sim->integ;
	cvode_stats(sim);
	c->base = sim->stats;   /* the counts walk.c keeps (events, roots_passed) are not summed */
	return rt_cvode_core_reinit(sim, &c->core);
}

/* A restart at a new state (an event's reset, or by hand): no root is held any more. */
static int cvode_roots_restart(RtSim *sim)
{
	Cvode *c = sim->integ;
	for (int i = 0; c->roots && i < c->roots->n; i++) {
		c->hold[i] = 0;
		c->passed[i] = 0;
	}
	return cvode_restart(sim);
}

static void cvode_free(RtSim *sim)
{
	Cvode *c = sim->integ;
	if (!c)
		return;
	rt_cvode_core_free(&c->core);
	free(c->jwork);
	free(c->rootdir);
	free(c->found);
	free(c->hold);
	free(c->hold_sign);
	free(c);
	sim->integ = NULL;
}

const RtIntegratorOps rt_cvode_ops = {
	.name = "CVODE",
	.init = cvode_init,
	.advance = cvode_advance,
	.stats = cvode_stats,
	.free = cvode_free,
	.roots = &rt_cvode_root_ops,
};
const RtRootOps rt_cvode_root_ops = {cvode_roots_init, cvode_roots_advance,
                                     cvode_roots_restart};

#endif
