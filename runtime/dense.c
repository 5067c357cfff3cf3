/*
 * dense.c: the runtime's dense linear algebra and its description of a state for errors.
 *
 * Requires: eom.h.  Produces: rt_cholesky and rt_cholesky_solve (M = L L', for the right-hand
 *   sides of free and constrained models), and rt_describe_state (the time and the state by
 *   name, for every error of the runtime).  Breaks nothing.
 * The lowest layer of the runtime: it calls only <math.h> and <stdio.h>.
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
