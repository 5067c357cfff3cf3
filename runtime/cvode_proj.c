/*
 * cvode_proj.c: CVODE (BDF) on the index-1 form of a constrained model, projected onto phi = 0
 * and Phi_q qd = 0 after every step, behind RtIntegratorOps.
 *
 * CVODE's projection interface (CVodeSetProjFn, BDF only) puts every accepted step back on
 * both constraints, and the output between steps too, with constrained.c's projection (the one
 * that makes the initial state consistent), so that both hold to rounding whatever the
 * integrator's tolerance.
 *
 * Requires: eom.h, constrained.c (rt_constrained_project), cvode_core.c (the setup, counters
 *   and messages shared with cvode.c); a simulation of a model with constraints whose sim->rhs
 *   is rt_constrained_rhs (sim.c); libsundials_cvode.  Built with RT_NO_CVODE it is empty:
 *   cvode_core.c holds the stand-in.
 * Produces: rt_cvode_proj_ops (projects = 1: sim.c does not project its outputs again).
 *   opt.cpu_deadline is looked at every CVODE_CPU_EVERY right-hand sides, as in cvode.c.
 * Breaks: nothing.
 */
#ifndef RT_NO_CVODE

#include "eom.h"
#include "cvode_core.h"

#include <cvode/cvode_proj.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
	RtCvodeCore core;
	double *xp;     /* the projected state */
	long evals;     /* right-hand sides, for the CPU time limit's checks */
} Proj;

static int proj_rhs(sunrealtype t, N_Vector y, N_Vector ydot, void *user)
{
	RtSim *sim = user;
	Proj *p = sim->integ;
	if (++p->evals % CVODE_CPU_EVERY == 0 && rt_cpu_spent(sim, t))
		return -1;  /* unrecoverable: CVode returns CV_RHSFUNC_FAIL with sim->error */
	return sim->rhs(sim, t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
}

/* corr = P(ycur) - ycur.  The error estimate is left as CVODE has it (CVodeSetProjErrEst off,
 * in proj_init): projected onto the tangent space it would hide the part of the step's error
 * that the projection takes out, and let the steps grow until that part, though on the
 * constraints, shows in the energy (the four-bar's drifted 7 times as far). */
static int proj_fn(sunrealtype t, N_Vector ycur, N_Vector corr, sunrealtype eps, N_Vector err,
                   void *user)
{
	(void)eps;
	(void)err;
	RtSim *sim = user;
	Proj *p = sim->integ;
	int n = sim->n;
	const double *y = N_VGetArrayPointer(ycur);
	double *cr = N_VGetArrayPointer(corr);
	memcpy(p->xp, y, sizeof(double) * (size_t)n);
	double save = sim->t;
	sim->t = t;
	int r = rt_constrained_project(sim, p->xp, NULL, NULL);
	sim->t = save;
	if (r)
		return 1;   /* recoverable: CVODE retries a smaller step */
	for (int i = 0; i < n; i++)
		cr[i] = p->xp[i] - y[i];
	for (sunindextype i = n; i < N_VGetLength(corr); i++)
		cr[i] = 0;      /* W (cvode_core.h): not projected */
	return 0;
}

static int proj_init(RtSim *sim)
{
	Proj *p = calloc(1, sizeof *p);
	if (!p)
		return rt_cvode_oom(sim, "calloc");
	sim->integ = p;
	int flag;
	if (!(p->xp = calloc((size_t)sim->n, sizeof *p->xp)))
		return rt_cvode_oom(sim, "calloc");
	if (rt_cvode_core_init(sim, &p->core, CV_BDF, proj_rhs))    /* projection is BDF's only */
		return -1;
	if ((flag = CVodeSetProjFn(p->core.mem, proj_fn)) != CV_SUCCESS)
		return rt_cvode_failed(sim, "CVodeSetProjFn", flag);
	if ((flag = CVodeSetProjErrEst(p->core.mem, SUNFALSE)) != CV_SUCCESS)
		return rt_cvode_failed(sim, "CVodeSetProjErrEst", flag);
	return 0;
}

static void proj_stats(RtSim *sim)
{
	Proj *p = sim->integ;
	if (p)
		rt_cvode_core_stats(&p->core, &sim->stats);
}

static int proj_advance(RtSim *sim, double tout)
{
	Proj *p = sim->integ;
	if (tout <= sim->t)
		return 0;
	sim->error[0] = 0;
	if (rt_cvode_core_advance(sim, &p->core, tout) < 0)
		return -1;
	/* CVODE's output at tout is its interpolant between two projected steps, off the
	 * constraints by its tolerance: projected too (its own history is left as it is) */
	return rt_constrained_project(sim, sim->x, NULL, NULL);
}

static void proj_free(RtSim *sim)
{
	Proj *p = sim->integ;
	if (!p)
		return;
	rt_cvode_core_free(&p->core);
	free(p->xp);
	free(p);
	sim->integ = NULL;
}

const RtIntegratorOps rt_cvode_proj_ops = {
	.name = "CVODE",
	.init = proj_init,
	.advance = proj_advance,
	.stats = proj_stats,
	.free = proj_free,
	.projects = 1,
};

#endif
