/*
 * sim.c: models by name, the Cholesky solve, the right-hand side, and the fixed-step RK4.
 *
 * Nothing here depends on SUNDIALS: a build without it integrates with RK4 alone.
 */
#include "eom.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

const RtModel *rt_find_model(const char *name)
{
	for (int i = 0; rt_models[i]; i++)
		if (!strcmp(rt_models[i]->name, name))
			return rt_models[i];
	return NULL;
}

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
	int nq = sim->model->nq;
	double *M = sim->work, *F = M + nq * nq;
	for (int i = 0; i < 2 * nq; i++)
		if (!isfinite(x[i]))
			return 1;
	sim->method->mass(x, sim->p, M);
	sim->method->forces(x, x + nq, sim->p, sim->u, F);
	int bad = rt_cholesky(nq, M);
	if (bad) {
		char msg[128];
		snprintf(msg, sizeof msg, "the mass matrix is not positive definite (pivot %d, %s)", bad,
		         sim->model->q_names[bad - 1]);
		rt_describe_state(sim, t, x, msg);
		return -1;
	}
	rt_cholesky_solve(nq, M, F);
	for (int i = 0; i < nq; i++) {
		xdot[i] = x[nq + i];
		xdot[nq + i] = F[i];
		if (!isfinite(F[i]))
			return 1;
	}
	return 0;
}

int rt_sim_init(RtSim *sim, const RtModel *m, int method, const double *p, const double *u,
                const double *q0, const double *qd0, const RtOptions *opt)
{
	memset(sim, 0, sizeof *sim);
	sim->model = m;
	sim->method = &m->methods[method];
	sim->p = p;
	sim->u = u;
	sim->n = 2 * m->nq;
	sim->opt = *opt;
	sim->x = calloc((size_t)sim->n, sizeof *sim->x);
	sim->work = calloc((size_t)(m->nq * m->nq + m->nq + 5 * sim->n), sizeof *sim->work);
	if (!sim->x || !sim->work) {
		snprintf(sim->error, sizeof sim->error, "out of memory");
		return -1;
	}
	memcpy(sim->x, q0, sizeof(double) * (size_t)m->nq);
	memcpy(sim->x + m->nq, qd0, sizeof(double) * (size_t)m->nq);
	for (int i = 0; i < sim->n; i++)
		if (!isfinite(sim->x[i])) {
			rt_describe_state(sim, 0, sim->x, "the initial state is not finite");
			return -1;
		}
	double *k = sim->work + m->nq * m->nq + m->nq;
	int r = rt_rhs(sim, 0, sim->x, k);
	if (r) {
		if (r > 0)
			rt_describe_state(sim, 0, sim->x, "the accelerations are not finite");
		return -1;
	}
	if (opt->integrator == RT_CVODE)
		return rt_cvode_init(sim);
	if (!(opt->step > 0)) {
		snprintf(sim->error, sizeof sim->error, "the RK4 step must be positive");
		return -1;
	}
	return 0;
}

/* Classical RK4 with steps of at most opt.step that land exactly on tout. */
static int rk4_advance(RtSim *sim, double tout)
{
	int n = sim->n;
	double *k1 = sim->work + sim->model->nq * sim->model->nq + sim->model->nq;
	double *k2 = k1 + n, *k3 = k2 + n, *k4 = k3 + n, *y = k4 + n;
	double span = tout - sim->t;
	if (span <= 0)
		return 0;
	long steps = (long)ceil(span / sim->opt.step - 1e-9);
	if (steps < 1)
		steps = 1;
	double t0 = sim->t;
	for (long s = 0; s < steps; s++) {
		double t = t0 + span * (double)s / (double)steps;
		double h = t0 + span * (double)(s + 1) / (double)steps - t;
		double *x = sim->x;
		int r = rt_rhs(sim, t, x, k1);
		for (int i = 0; i < n && !r; i++)
			y[i] = x[i] + h / 2 * k1[i];
		r = r ? r : rt_rhs(sim, t + h / 2, y, k2);
		for (int i = 0; i < n && !r; i++)
			y[i] = x[i] + h / 2 * k2[i];
		r = r ? r : rt_rhs(sim, t + h / 2, y, k3);
		for (int i = 0; i < n && !r; i++)
			y[i] = x[i] + h * k3[i];
		r = r ? r : rt_rhs(sim, t + h, y, k4);
		if (r) {
			if (r > 0)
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
	sim->stats.order = 4;
	return 0;
}

int rt_sim_advance(RtSim *sim, double tout)
{
	int r = sim->opt.integrator == RT_CVODE ? rt_cvode_advance(sim, tout) : rk4_advance(sim, tout);
	for (int i = 0; i < sim->n && !r; i++)
		if (!isfinite(sim->x[i])) {
			rt_describe_state(sim, sim->t, sim->x, "the state is not finite");
			r = -1;
		}
	return r;
}

void rt_sim_free(RtSim *sim)
{
	if (sim->cvode)
		rt_cvode_free(sim);
	free(sim->x);
	free(sim->work);
	sim->x = sim->work = NULL;
}
