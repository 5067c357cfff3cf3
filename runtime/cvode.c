/*
 * cvode.c: the CVODE integrator (SUNDIALS 6), behind RtIntegratorOps, after the SUNDIALS
 * examples: every call's return checked and reported by its flag name, one cleanup path
 * freeing in reverse order of creation, a right-hand side that returns 1 on a non-finite value
 * so that CVODE retries a smaller step.
 *
 * Requires: eom.h, rhs.c (rt_rhs, rt_describe_state); libsundials_cvode, unless RT_NO_CVODE.
 * Produces: rt_cvode_ops, rt_have_cvode.  Built with RT_NO_CVODE, a stand-in whose init says
 *   CVODE is not in this build.
 */
#include "eom.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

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

const RtIntegratorOps rt_cvode_ops = {"CVODE", none_init, none_advance, none_stats, none_free};

#else

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

typedef struct {
	SUNContext ctx;
	N_Vector y;
	SUNMatrix A;
	SUNLinearSolver ls;
	void *mem;
} Cvode;

int rt_have_cvode(void)
{
	return 1;
}

static int rhs(sunrealtype t, N_Vector y, N_Vector ydot, void *user)
{
	return rt_rhs(user, t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
}

static int failed(RtSim *sim, const char *call, int flag)
{
	char *name = CVodeGetReturnFlagName(flag);
	size_t len = strlen(sim->error);
	if (len)    /* the right-hand side said why */
		snprintf(sim->error + len, sizeof sim->error - len, " [%s: %s]", call, name);
	else {
		char msg[128];
		snprintf(msg, sizeof msg, "%s failed with %s", call, name);
		rt_describe_state(sim, sim->t, sim->x, msg);
	}
	free(name);
	return -1;
}

static int null_failed(RtSim *sim, const char *call)
{
	snprintf(sim->error, sizeof sim->error, "%s failed (out of memory)", call);
	return -1;
}

static int cvode_init(RtSim *sim)
{
	Cvode *c = calloc(1, sizeof *c);
	if (!c)
		return null_failed(sim, "calloc");
	sim->integ = c;
	int flag;
	if ((flag = SUNContext_Create(NULL, &c->ctx)) != 0)
		return failed(sim, "SUNContext_Create", flag);
	c->y = N_VNew_Serial(sim->n, c->ctx);
	if (!c->y)
		return null_failed(sim, "N_VNew_Serial");
	memcpy(N_VGetArrayPointer(c->y), sim->x, sizeof(double) * (size_t)sim->n);
	c->mem = CVodeCreate(sim->opt.lmm_bdf ? CV_BDF : CV_ADAMS, c->ctx);
	if (!c->mem)
		return null_failed(sim, "CVodeCreate");
	if ((flag = CVodeInit(c->mem, rhs, sim->t, c->y)) != CV_SUCCESS)
		return failed(sim, "CVodeInit", flag);
	if ((flag = CVodeSetUserData(c->mem, sim)) != CV_SUCCESS)
		return failed(sim, "CVodeSetUserData", flag);
	if ((flag = CVodeSStolerances(c->mem, sim->opt.rtol, sim->opt.atol)) != CV_SUCCESS)
		return failed(sim, "CVodeSStolerances", flag);
	if ((flag = CVodeSetMaxNumSteps(c->mem, 1000000)) != CV_SUCCESS)
		return failed(sim, "CVodeSetMaxNumSteps", flag);
	c->A = SUNDenseMatrix(sim->n, sim->n, c->ctx);
	if (!c->A)
		return null_failed(sim, "SUNDenseMatrix");
	c->ls = SUNLinSol_Dense(c->y, c->A, c->ctx);
	if (!c->ls)
		return null_failed(sim, "SUNLinSol_Dense");
	if ((flag = CVodeSetLinearSolver(c->mem, c->ls, c->A)) != CVLS_SUCCESS)
		return failed(sim, "CVodeSetLinearSolver", flag);
	return 0;
}

static void cvode_stats(RtSim *sim)
{
	Cvode *c = sim->integ;
	if (!c || !c->mem)
		return;
	RtStats *s = &sim->stats;
	long v;
	int q;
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
	sunrealtype h;
	if (CVodeGetLastStep(c->mem, &h) == CV_SUCCESS)
		s->last_step = h;
}

static int cvode_advance(RtSim *sim, double tout)
{
	Cvode *c = sim->integ;
	if (tout <= sim->t)
		return 0;
	sunrealtype t;
	sim->error[0] = 0;
	int flag = CVode(c->mem, tout, c->y, &t, CV_NORMAL);
	memcpy(sim->x, N_VGetArrayPointer(c->y), sizeof(double) * (size_t)sim->n);
	sim->t = t;
	if (flag < 0)
		return failed(sim, "CVode", flag);
	return 0;
}

static void cvode_free(RtSim *sim)
{
	Cvode *c = sim->integ;
	if (!c)
		return;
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
	free(c);
	sim->integ = NULL;
}

const RtIntegratorOps rt_cvode_ops = {"CVODE", cvode_init, cvode_advance, cvode_stats,
                                      cvode_free};

#endif
