/*
 * cvode_core.c: what the two CVODE integrators share (cvode.c's, and cvode_proj.c's projected
 * one): the setup after the SUNDIALS examples, the counters, an advance and a restart, and the
 * messages of a failed call; in a build without CVODE, the one stand-in of both.
 *
 * Requires: cvode_core.h, eom.h, dense.c (rt_describe_state), rhs.c (rt_power: W's rate);
 *   libsundials_cvode, unless RT_NO_CVODE.
 * Produces: rt_have_cvode, rt_thread_cpu and rt_cpu_spent (the clock of
 *   RtOptions.cpu_deadline, which the integrators check); with CVODE, the functions of
 *   cvode_core.h.  CVODE's errors and
 *   warnings go to its error handler here, which keeps the latest for the message of the call
 *   that fails (cleared before every CVode and CVodeReInit), never to stderr.  With
 *   RT_NO_CVODE (cvode.c and cvode_proj.c then empty): rt_cvode_ops, rt_cvode_proj_ops and
 *   rt_cvode_root_ops, whose init and advance fail with "this build has no CVODE".
 * Breaks: nothing.
 */
#include "eom.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

double rt_thread_cpu(void)
{
#ifdef CLOCK_THREAD_CPUTIME_ID
	struct timespec ts;
	if (clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts) == 0)
		return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
#endif
	return (double)clock() / CLOCKS_PER_SEC;
}

int rt_cpu_spent(RtSim *sim, double t)
{
	if (!(sim->opt.cpu_deadline > 0) || rt_thread_cpu() < sim->opt.cpu_deadline)
		return 0;
	snprintf(sim->error, sizeof sim->error, "the integration's CPU time limit is spent at "
	         "t = %.17g", t);
	return 1;
}

#ifdef RT_NO_CVODE

int rt_have_cvode(void)
{
	return 0;
}

static int none_init(RtSim *sim)
{
	snprintf(sim->error, sizeof sim->error,
	         "this build has no CVODE (SUNDIALS); use --integrator rk4");
	return -1;
}

static int none_advance(RtSim *sim, double tout)
{
	(void)tout;
	return none_init(sim);
}

static void none_stats(RtSim *sim)
{
	(void)sim;
}

static void none_free(RtSim *sim)
{
	sim->integ = NULL;
}

static int none_roots_init(RtSim *sim, const RtRoots *roots)
{
	(void)roots;
	return none_init(sim);
}

static int none_roots_advance(RtSim *sim, double tout, int *which)
{
	(void)which;
	return none_advance(sim, tout);
}

const RtIntegratorOps rt_cvode_ops = {
	.name = "CVODE",
	.init = none_init,
	.advance = none_advance,
	.stats = none_stats,
	.free = none_free,
	.roots = &rt_cvode_root_ops,
};
const RtIntegratorOps rt_cvode_proj_ops = {
	.name = "CVODE",
	.init = none_init,
	.advance = none_advance,
	.stats = none_stats,
	.free = none_free,
	.projects = 1,
};
const RtRootOps rt_cvode_root_ops = {none_roots_init, none_roots_advance, none_init};

#else

#include "cvode_core.h"

int rt_have_cvode(void)
{
	return 1;
}

int rt_cvode_failed(RtSim *sim, const char *call, int flag)
{
	char *name = CVodeGetReturnFlagName(flag);
	const RtCvodeCore *c = sim->integ;
	size_t len = strlen(sim->error);
	if (len)    /* the right-hand side said why */
		snprintf(sim->error + len, sizeof sim->error - len, " [%s: %s]", call, name);
	else {
		char msg[320];
		if (c && c->said[0])
			snprintf(msg, sizeof msg, "%s failed with %s (%s)", call, name, c->said);
		else
			snprintf(msg, sizeof msg, "%s failed with %s", call, name);
		rt_describe_state(sim, sim->t, sim->x, msg);
	}
	free(name);
	return -1;
}

/* CVODE's errors and warnings: kept, in one line, for the message of the call that fails. */
static void said(int code, const char *module, const char *function, char *msg, void *data)
{
	(void)code;
	(void)module;
	RtCvodeCore *c = data;
	size_t n = (size_t)snprintf(c->said, sizeof c->said, "%s: %s", function, msg);
	for (size_t i = 0; i < n && i < sizeof c->said; i++)
		if (c->said[i] == '\n')
			c->said[i] = ' ';
}

int rt_cvode_core_check(RtSim *sim, RtCvodeCore *c, double t)
{
	sunrealtype tcur;
	if (CVodeGetCurrentTime(c->mem, &tcur) != CV_SUCCESS || tcur >= t)
		return 0;
	char msg[160];
	snprintf(msg, sizeof msg, "the integration cannot advance past t = %.17g: its step size "
	         "fell to 0", (double)tcur);
	rt_describe_state(sim, (double)tcur, sim->x, msg);
	return -1;
}

int rt_cvode_oom(RtSim *sim, const char *call)
{
	snprintf(sim->error, sizeof sim->error, "%s failed (out of memory)", call);
	return -1;
}

/* The integrator's f, then W' = the power of the non-conservative forces (rt_power). */
static int rhs_with_work(sunrealtype t, N_Vector y, N_Vector ydot, void *user)
{
	RtSim *sim = user;
	const RtCvodeCore *c = sim->integ;
	int r = c->f(t, y, ydot, user);
	if (r || !c->nw)
		return r;
	r = rt_power(sim, t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot) + sim->n);
	return r > 0 ? 1 : r;
}

/* The state into c->y: sim->x, then W. */
static void state_in(const RtSim *sim, RtCvodeCore *c)
{
	double *y = N_VGetArrayPointer(c->y);
	memcpy(y, sim->x, sizeof(double) * (size_t)sim->n);
	if (c->nw)
		y[sim->n] = sim->nc_work;
}

static void state_out(RtSim *sim, const RtCvodeCore *c)
{
	const double *y = N_VGetArrayPointer(c->y);
	memcpy(sim->x, y, sizeof(double) * (size_t)sim->n);
	if (c->nw)
		sim->nc_work = y[sim->n];
}

int rt_cvode_core_init(RtSim *sim, RtCvodeCore *c, int lmm, CVRhsFn f)
{
	int flag;
	c->f = f;
	c->nw = sim->opt.work && sim->model->power;
	sunindextype n = sim->n + c->nw;
	if ((flag = SUNContext_Create(NULL, &c->ctx)) != 0)
		return rt_cvode_failed(sim, "SUNContext_Create", flag);
	if (!(c->y = N_VNew_Serial(n, c->ctx)))
		return rt_cvode_oom(sim, "N_VNew_Serial");
	state_in(sim, c);
	if (!(c->mem = CVodeCreate(lmm, c->ctx)))
		return rt_cvode_oom(sim, "CVodeCreate");
	if ((flag = CVodeSetErrHandlerFn(c->mem, said, c)) != CV_SUCCESS)
		return rt_cvode_failed(sim, "CVodeSetErrHandlerFn", flag);
	if ((flag = CVodeInit(c->mem, rhs_with_work, sim->t, c->y)) != CV_SUCCESS)
		return rt_cvode_failed(sim, "CVodeInit", flag);
	if ((flag = CVodeSetUserData(c->mem, sim)) != CV_SUCCESS)
		return rt_cvode_failed(sim, "CVodeSetUserData", flag);
	if ((flag = CVodeSStolerances(c->mem, sim->opt.rtol, sim->opt.atol)) != CV_SUCCESS)
		return rt_cvode_failed(sim, "CVodeSStolerances", flag);
	if ((flag = CVodeSetMaxNumSteps(c->mem, 1000000)) != CV_SUCCESS)
		return rt_cvode_failed(sim, "CVodeSetMaxNumSteps", flag);
	if (!(c->A = SUNDenseMatrix(n, n, c->ctx)))
		return rt_cvode_oom(sim, "SUNDenseMatrix");
	if (!(c->ls = SUNLinSol_Dense(c->y, c->A, c->ctx)))
		return rt_cvode_oom(sim, "SUNLinSol_Dense");
	if ((flag = CVodeSetLinearSolver(c->mem, c->ls, c->A)) != CVLS_SUCCESS)
		return rt_cvode_failed(sim, "CVodeSetLinearSolver", flag);
	return 0;
}

void rt_cvode_core_stats(const RtCvodeCore *c, RtStats *s)
{
	long v;
	int q;
	sunrealtype h;
	if (!c->mem)
		return;
	if (CVodeGetNumSteps(c->mem, &v) == CV_SUCCESS)
		s->steps = v;
	if (CVodeGetNumRhsEvals(c->mem, &v) == CV_SUCCESS)
		s->rhs_evals = v;
	if (CVodeGetNumJacEvals(c->mem, &v) == CVLS_SUCCESS)
		s->jac_evals = v;
	if (CVodeGetNumLinRhsEvals(c->mem, &v) == CVLS_SUCCESS)
		s->lin_rhs_evals = v;
	if (CVodeGetNumErrTestFails(c->mem, &v) == CV_SUCCESS)
		s->err_test_fails = v;
	if (CVodeGetNumNonlinSolvIters(c->mem, &v) == CV_SUCCESS)
		s->nonlin_iters = v;
	if (CVodeGetNumNonlinSolvConvFails(c->mem, &v) == CV_SUCCESS)
		s->nonlin_fails = v;
	if (CVodeGetLastOrder(c->mem, &q) == CV_SUCCESS)
		s->order = q;
	if (CVodeGetLastStep(c->mem, &h) == CV_SUCCESS)
		s->last_step = h;
}

int rt_cvode_core_advance(RtSim *sim, RtCvodeCore *c, double tout)
{
	sunrealtype t;
	c->said[0] = 0;
	int flag = CVode(c->mem, tout, c->y, &t, CV_NORMAL);
	if (flag < 0) {
		/* the state where CVODE stopped, if it got past sim->t and can say (its output vector
		 * is not that); else sim->x, sim->t as they were */
		sunrealtype tcur;
		if (CVodeGetCurrentTime(c->mem, &tcur) == CV_SUCCESS && tcur > sim->t &&
		    CVodeGetDky(c->mem, tcur, 0, c->y) == CV_SUCCESS) {
			state_out(sim, c);
			sim->t = tcur;
		}
		return rt_cvode_failed(sim, "CVode", flag);
	}
	state_out(sim, c);
	sim->t = t;
	if (rt_cvode_core_check(sim, c, t))
		return -1;
	return flag;
}

int rt_cvode_core_reinit(RtSim *sim, RtCvodeCore *c)
{
	c->said[0] = 0;
	state_in(sim, c);
	int flag = CVodeReInit(c->mem, sim->t, c->y);
	return flag == CV_SUCCESS ? 0 : rt_cvode_failed(sim, "CVodeReInit", flag);
}

void rt_cvode_core_free(RtCvodeCore *c)
{
	if (c->mem)
		CVodeFree(&c->mem);
	if (c->ls)
		SUNLinSolFree(c->ls);
	if (c->A)
		SUNMatDestroy(c->A);
	if (c->y)
		N_VDestroy(c->y);
	if (c->ctx)
		SUNContext_Free(&c->ctx);
}

#endif
