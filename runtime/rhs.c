/*
 * rhs.c: the inputs with the time, and the right-hand side xdot = (qd, M^-1 F) of a model
 * without constraints.
 *
 * Requires: eom.h, dense.c (Cholesky, the state described for errors); a simulation's model,
 *   method, parameters, inputs and work array (M, F); the input hook of its options,
 *   evaluated before the forces.
 * Produces: rt_inputs_at (sim->ut: the inputs as given or computed, then t), for every
 *   right-hand side (this one and constrained.c's) and the power; rt_unconstrained_rhs,
 *   through the generated accel where the model has it, else mass, forces and Cholesky;
 *   rt_power, the model's power at the inputs the right-hand sides apply (W's integrand).
 *   Breaks nothing.  It calls only the generated functions and dense.c.
 */
#include "eom.h"

#include <math.h>
#include <stdio.h>

int rt_inputs_at(RtSim *sim, double t, const double *x)
{
	int nu = sim->model->nu;
	for (int i = 0; i < nu; i++)
		sim->ut[i] = sim->u ? sim->u[i] : 0;
	sim->ut[nu] = t;
	if (sim->opt.input && sim->opt.input(sim->opt.input_ctx, t, x, sim->ut)) {
		rt_describe_state(sim, t, x, "the inputs cannot be evaluated");
		return -1;
	}
	return 0;
}

int rt_power(RtSim *sim, double t, const double *x, double *P)
{
	*P = 0;
	if (!sim->model->power)
		return 0;
	if (rt_inputs_at(sim, t, x))
		return -1;
	sim->model->power(x, x + sim->model->nq, sim->p, sim->ut, P);
	return isfinite(*P) ? 0 : 1;
}

int rt_unconstrained_rhs(RtSim *sim, double t, const double *x, double *xdot)
{
	int nq = sim->model->nq;
	double *M = sim->work, *F = M + nq * nq;
	for (int i = 0; i < 2 * nq; i++)
		if (!isfinite(x[i]))
			return 1;
	if (rt_inputs_at(sim, t, x))
		return -1;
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
