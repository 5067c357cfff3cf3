/*
 * rhs.c: the right-hand side xdot = (qd, M^-1 F) and its linear algebra.
 *
 * Requires: eom.h; a simulation's model, method, parameters, inputs and work array (M, F); the
 *   input hook of its options, evaluated before the forces when set.
 * Produces: rt_cholesky, rt_cholesky_solve, rt_rhs, and rt_describe_state (the time and the
 *   state by name, for every error of the runtime).
 * The lowest layer of the runtime: it calls only the generated functions and <math.h>.
 */
#include "eom.h"

#include <math.h>
#include <stdio.h>

int rt_cholesky(int n, double *A)
{
	for (int j = 0; j < n; j++) {
		double d = A[j * n + j];
		for (int k = 0; k < j; k++)
			d -= A[j * n + k] * A[j * n + k];
		if (!(d > 0))
			return j + 1;
		d = sqrt(d);
		A[j * n + j] = d;
		for (int i = j + 1; i < n; i++) {
			double s = A[i * n + j];
			for (int k = 0; k < j; k++)
				s -= A[i * n + k] * A[j * n + k];
			A[i * n + j] = s / d;
		}
	}
	return 0;
}

void rt_cholesky_solve(int n, const double *L, double *b)
{
	for (int i = 0; i < n; i++) {
		double s = b[i];
		for (int k = 0; k < i; k++)
			s -= L[i * n + k] * b[k];
		b[i] = s / L[i * n + i];
	}
	for (int i = n - 1; i >= 0; i--) {
		double s = b[i];
		for (int k = i + 1; k < n; k++)
			s -= L[k * n + i] * b[k];
		b[i] = s / L[i * n + i];
	}
}

/* "t = 0.5, alpha = 0.1, beta = -0.2, alpha_dot = 0, beta_dot = 1" into sim->error after msg. */
void rt_describe_state(RtSim *sim, double t, const double *x, const char *msg)
{
	const RtModel *m = sim->model;
	size_t len = (size_t)snprintf(sim->error, sizeof sim->error, "%s (%s) at t = %.17g", msg,
	                              sim->method->name, t);
	for (int i = 0; i < 2 * m->nq && len < sizeof sim->error; i++)
		len += (size_t)snprintf(sim->error + len, sizeof sim->error - len, ", %s%s = %.17g",
		                        m->q_names[i % m->nq], i < m->nq ? "" : "_dot", x[i]);
}

int rt_rhs(RtSim *sim, double t, const double *x, double *xdot)
{
	if (sim->model->nconstraints)
		return rt_constrained_rhs(sim, t, x, xdot);
	int nq = sim->model->nq;
	double *M = sim->work, *F = M + nq * nq;
	for (int i = 0; i < 2 * nq; i++)
		if (!isfinite(x[i]))
			return 1;
	/* the inputs as given or computed, then the time (eom.h) */
	int nu = sim->model->nu;
	for (int i = 0; i < nu; i++)
		sim->ut[i] = sim->u ? sim->u[i] : 0;
	sim->ut[nu] = t;
	if (sim->opt.input && sim->opt.input(sim->opt.input_ctx, t, x, sim->ut)) {
		rt_describe_state(sim, t, x, "the inputs cannot be evaluated");
		return -1;
	}
	int bad;
	if (sim->method->accel) {
		bad = sim->method->accel(x, x + nq, sim->p, sim->ut, F, M);
	} else {
		sim->method->mass(x, sim->p, M);
		sim->method->forces(x, x + nq, sim->p, sim->ut, F);
		bad = rt_cholesky(nq, M);
		if (!bad)
			rt_cholesky_solve(nq, M, F);
	}
	if (bad) {
		char msg[128];
		snprintf(msg, sizeof msg, "the mass matrix is not positive definite (pivot %d, %s)", bad,
		         sim->model->q_names[bad - 1]);
		rt_describe_state(sim, t, x, msg);
		return -1;
	}
	for (int i = 0; i < nq; i++) {
		xdot[i] = x[nq + i];
		xdot[nq + i] = F[i];
		if (!isfinite(F[i]))
			return 1;
	}
	return 0;
}
