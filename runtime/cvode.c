/*
 * cvode.c: the CVODE integrator (SUNDIALS 6), behind RtIntegratorOps, after the SUNDIALS
 * examples: every call's return checked and reported by its flag name, one cleanup path
 * freeing in reverse order of creation, a right-hand side that returns 1 on a non-finite value
 * so that CVODE retries a smaller step.
 *
 * Requires: eom.h, rhs.c (rt_rhs, rt_describe_state); libsundials_cvode, unless RT_NO_CVODE.
 * Produces: rt_cvode_ops, rt_have_cvode.  The Jacobian of the first-order system,
 *   J = [[0, I], [-M^-1 R_q, -M^-1 R_qd]] from the model's generated Jacobians of
 *   R = M qdd - F (qdd taken from CVODE's f(t, y)), through CVodeSetJacFn, unless the method has
 *   none or opt.jac_fd asks for CVODE's difference quotients.  Built with RT_NO_CVODE, a stand-in whose init says
 *   CVODE is not in this build.
 */
#include "eom.h"

#include <math.h>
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
	double *jwork;          /* the analytic Jacobian's M, Rq, Rqd (nq*nq each) */
} Cvode;

int rt_have_cvode(void)
{
	return 1;
}

static int rhs(sunrealtype t, N_Vector y, N_Vector ydot, void *user)
{
	return rt_rhs(user, t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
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
	if (sim->method->jacobians && !sim->opt.jac_fd) {
		int nq = sim->model->nq;
		c->jwork = malloc(sizeof(double) * (size_t)(3 * nq * nq + nq));
		if (!c->jwork)
			return null_failed(sim, "malloc");
		if ((flag = CVodeSetJacFn(c->mem, jac)) != CVLS_SUCCESS)
			return failed(sim, "CVodeSetJacFn", flag);
		sim->stats.analytic_jac = 1;
	}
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
	free(c->jwork);
	free(c);
	sim->integ = NULL;
}

const RtIntegratorOps rt_cvode_ops = {"CVODE", cvode_init, cvode_advance, cvode_stats,
                                      cvode_free};

#endif
