/*
 * constrained.c: models with holonomic constraints phi(q) = 0, M qdd = F + Phi_q' lambda, and
 * velocity constraints A(q) qd = 0 (their rows stacked under Phi_q: G = [Phi_q; A], the
 * multipliers lambda then mu in one vector, the biases gamma then -(dA/dt) qd).
 *
 * The index-1 form: at every evaluation M qdd - Phi_q' lambda = F and Phi_q qdd = gamma
 * (gamma = -(d Phi_q/dt) qd, generated) are solved through the Schur complement
 * S = Phi_q M^-1 Phi_q', so that the state stays x = (q, qd) as for every other model.  It drifts
 * off phi = 0 and Phi_q qd = 0 like any integration of an index-1 form; the projection puts a
 * state back on both, the same that makes the initial state consistent: minimum-norm
 * Gauss-Newton steps dq = -Phi_q' (Phi_q Phi_q')^-1 phi until the correction is rounding, then
 * qd -= M^-1 G' (G M^-1 G')^-1 G qd (Phi_q qd = 0 and A qd = 0 together), so that all hold to
 * rounding whatever the integrator's tolerance.  The projected CVODE (cvode_proj.c) applies it after every step; an
 * integrator that does not project (RK4) is projected after every advance (sim.c).
 *
 * Requires: eom.h, rhs.c (rt_inputs_at: the inputs and the time the forces get), dense.c
 *   (rt_cholesky, rt_describe_state); a model with nconstraints + nvelocity > 0 and its
 *   generated constraint functions.
 * Produces: rt_constrained_init and rt_constrained_init_given (buffers, the initial rates left
 *   out solved, the initial projection and its warning), rt_velocity_residuals (A qd),
 *   rt_nmultipliers and rt_multiplier_name,
 *   rt_constrained_rhs (sim.c makes it sim->rhs), rt_constrained_project,
 *   rt_constrained_lambda, rt_constrained_residuals (phi and Phi_q qd at the state),
 *   rt_constrained_free.
 * Breaks: a set of constraints whose Phi_q has no full row rank at a state is an error naming
 *   the constraints and the state (in sim->error), never a NaN.
 */
#include "eom.h"

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* A constraint whose pivot in S falls below this fraction of its diagonal depends on those
 * before it (at double precision, 1e-10 leaves five digits for the conditioning of the rest). */
#define RT_RANK_TOL 1e-10
/* Gauss-Newton on phi(q) = 0: at most this many steps; below this residual (relative to
 * 1 + |q|) they end where the correction is rounding or stops shrinking quadratically. */
#define RT_PROJ_ITERS 50
#define RT_PROJ_TOL 1e-14
/* A Newton correction this small, relative to 1 + |q|, is rounding. */
#define RT_ROUNDING (8 * DBL_EPSILON)

typedef struct {
	int nq, nc;     /* nc: every row, the holonomic ones (nh), then the velocity ones */
	int nh;
	double *M, *F, *G, *A, *S, *d, *g, *y, *phi;
	double *x0;     /* the state a projection started from (2 nq), for its lengths and messages */
} Cons;

static Cons *cons_of(RtSim *sim)
{
	return sim->cons;
}

static int project(RtSim *sim, double *x, double *dq, double *dv, const int *given);

int rt_constrained_init(RtSim *sim)
{
	return rt_constrained_init_given(sim, NULL);
}

int rt_constrained_init_given(RtSim *sim, const int *given)
{
	const RtModel *m = sim->model;
	int nq = m->nq, nc = rt_nmultipliers(m);
	Cons *c = calloc(1, sizeof *c);
	sim->cons = c;
	sim->lambda = calloc((size_t)nc, sizeof *sim->lambda);
	size_t need = (size_t)nq * (size_t)nq + 2 * (size_t)nc * (size_t)nq + (size_t)nc * (size_t)nc +
	              5 * (size_t)nc + 3 * (size_t)nq;
	double *w = c ? calloc(need, sizeof *w) : NULL;
	if (!w || !sim->lambda) {
		snprintf(sim->error, sizeof sim->error, "out of memory");
		return -1;
	}
	c->nq = nq;
	c->nc = nc;
	c->nh = m->nconstraints;
	c->M = w, w += nq * nq;
	c->F = w, w += nq;
	c->x0 = w, w += 2 * nq;
	c->G = w, w += nc * nq;
	c->A = w, w += nc * nq;
	c->S = w, w += nc * nc;
	c->d = w, w += nc;
	c->g = w, w += nc;
	c->y = w, w += nc;
	c->phi = w, w += nc;
	double dq = 0, dv = 0;
	if (project(sim, sim->x, &dq, &dv, given))
		return -1;
	if (dq > 1e-12 || dv > 1e-12)
		snprintf(sim->warning, sizeof sim->warning,
		         "the initial state was projected onto the constraints: q moved by %.3g, qd by "
		         "%.3g (Euclidean norms)", dq, dv);
	return 0;
}

void rt_constrained_free(RtSim *sim)
{
	Cons *c = cons_of(sim);
	if (c)
		free(c->M);
	free(c);
	free(sim->lambda);
	sim->cons = NULL;
	sim->lambda = NULL;
}

/* "the constraints 'a', 'b' are redundant or singular ..." (or "the constraint 'a' is ...")
 * and the state, into sim->error. */
static int singular(RtSim *sim, double t, const double *x, int k)
{
	const RtModel *m = sim->model;
	int nc = cons_of(sim)->nc;
	char msg[256];
	size_t len = (size_t)snprintf(msg, sizeof msg, "the constraint%s", nc > 1 ? "s" : "");
	for (int i = 0; i < nc && len < sizeof msg; i++)
		len += (size_t)snprintf(msg + len, sizeof msg - len, "%s '%s'", i ? "," : "",
		                        rt_multiplier_name(m, i));
	if (len < sizeof msg)
		snprintf(msg + len, sizeof msg - len, " %s redundant or singular: %s has no full "
		         "row rank ('%s' %s)", nc > 1 ? "are" : "is", m->nvelocity ? "[Phi_q; A]" :
		         "Phi_q", rt_multiplier_name(m, k),
		         k ? "depends on those before it" : "does not change with q here");
	rt_describe_state(sim, t, x, msg);
	return -1;
}

/* Factor S (nc x nc, nc its first rows: all, or the holonomic ones) in place; k >= 0 the
 * constraint that depends on those before it, or -1. */
static int factor(Cons *c, int nc)
{
	for (int i = 0; i < nc; i++)
		c->d[i] = c->S[i * nc + i];
	int bad = rt_cholesky(nc, c->S);
	if (bad)
		return bad - 1;
	for (int i = 0; i < nc; i++)
		if (!(c->S[i * nc + i] * c->S[i * nc + i] > RT_RANK_TOL * c->d[i]))
			return i;
	return -1;
}

/* S = G G' of the holonomic rows and its factor; 0, or -1 (singular) with sim->error. */
static int gram(RtSim *sim, double t, const double *x)
{
	Cons *c = cons_of(sim);
	int nq = c->nq, nc = c->nh;
	for (int a = 0; a < nc; a++)
		for (int b = 0; b < nc; b++) {
			double s = 0;
			for (int i = 0; i < nq; i++)
				s += c->G[a * nq + i] * c->G[b * nq + i];
			c->S[a * nc + b] = s;
		}
	int k = factor(c, nc);
	return k >= 0 ? singular(sim, t, x, k) : 0;
}

/* Every row of the constraints' Jacobian at q: Phi_q, then A. */
static void rows_at(RtSim *sim, const double *q, double *G)
{
	const RtModel *m = sim->model;
	Cons *c = cons_of(sim);
	if (c->nh)
		m->constraint_jacobian(q, sim->p, G);
	if (c->nc > c->nh)
		m->velocity_jacobian(q, sim->p, G + c->nh * c->nq);
}

/* qd -= M^-1 G' (G M^-1 G')^-1 G qd at q, twice (the second pass takes what rounding left of
 * G qd after the first): the velocity the constraints' impulse leaves, the closest in the
 * kinetic energy's metric, so that T changes only to second order in G qd.  With given (NULL:
 * none), the rates given[i] marks are held and only the others change, the closest in the
 * metric of M's rows and columns of those (the consistent initial rates of a model's
 * velocities lines); 1 when those cannot meet every row (nothing changed, no error).  G in
 * place; 0, or -1 with sim->error. */
static int velocity_onto(RtSim *sim, const double *x, double *qd, const int *given)
{
	Cons *c = cons_of(sim);
	int nq = c->nq, nc = c->nc;
	sim->method->mass(x, sim->p, c->M);
	for (int i = 0; i < nq && given; i++)
		if (given[i])
			for (int j = 0; j < nq; j++)
				c->M[i * nq + j] = c->M[j * nq + i] = i == j;
	int bad = rt_cholesky(nq, c->M);
	if (bad) {
		char msg[128];
		snprintf(msg, sizeof msg, "the mass matrix is not positive definite (pivot %d, %s)", bad,
		         sim->model->q_names[bad - 1]);
		rt_describe_state(sim, sim->t, x, msg);
		return -1;
	}
	for (int a = 0; a < nc; a++) {
		memcpy(c->A + a * nq, c->G + a * nq, sizeof(double) * (size_t)nq);
		for (int i = 0; i < nq && given; i++)
			if (given[i])
				c->A[a * nq + i] = 0;
		rt_cholesky_solve(nq, c->M, c->A + a * nq);
	}
	for (int a = 0; a < nc; a++)
		for (int b = 0; b < nc; b++) {
			double s = 0;
			for (int i = 0; i < nq; i++)
				s += c->G[a * nq + i] * c->A[b * nq + i];
			c->S[a * nc + b] = s;
		}
	int k = factor(c, nc);
	if (k >= 0 && given)
		return 1;
	if (k >= 0)
		return singular(sim, sim->t, x, k);
	for (int pass = 0; pass < 2; pass++) {
		for (int a = 0; a < nc; a++) {
			double s = 0;
			for (int i = 0; i < nq; i++)
				s += c->G[a * nq + i] * qd[i];
			c->y[a] = s;
		}
		rt_cholesky_solve(nc, c->S, c->y);
		for (int a = 0; a < nc; a++)
			for (int i = 0; i < nq; i++)
				qd[i] -= c->A[a * nq + i] * c->y[a];
	}
	return 0;
}

static double norm_inf(const double *v, int n)
{
	double s = 0;
	for (int i = 0; i < n; i++)
		s = fmax(s, fabs(v[i]));
	return s;
}

int rt_constrained_project(RtSim *sim, double *x, double *dq, double *dv)
{
	return project(sim, x, dq, dv, NULL);
}

/* rt_constrained_project, and with given (NULL: none) the rates not given solved first from
 * the velocity constraints (velocity_onto), which dv does not count. */
static int project(RtSim *sim, double *x, double *dq, double *dv, const int *given)
{
	const RtModel *m = sim->model;
	Cons *c = cons_of(sim);
	int nq = c->nq, nc = c->nh;
	memcpy(c->x0, x, sizeof(double) * (size_t)(2 * nq));
	/* Newton until its correction stops shrinking (at rounding, where it can shrink no more):
	 * a state on phi = 0 to the last bits, whatever tolerance the integrator had */
	double last = INFINITY, before = INFINITY, r = 0;
	int it = 0;
	for (; nc; it++) {
		m->constraints(x, sim->p, c->phi);
		r = norm_inf(c->phi, nc);
		double scale = 1 + norm_inf(x, nq);
		if (!(r > 0) || it == RT_PROJ_ITERS ||
		    (r <= RT_PROJ_TOL * scale && (last <= RT_ROUNDING * scale || last > before / 2)))
			break;
		m->constraint_jacobian(x, sim->p, c->G);
		if (gram(sim, sim->t, x))
			return -1;
		memcpy(c->y, c->phi, sizeof(double) * (size_t)nc);
		rt_cholesky_solve(nc, c->S, c->y);
		before = last;
		last = 0;
		for (int i = 0; i < nq; i++) {
			double step = 0;
			for (int a = 0; a < nc; a++)
				step += c->G[a * nq + i] * c->y[a];
			x[i] -= step;
			last = fmax(last, fabs(step));
		}
		if (!isfinite(last) || !isfinite(norm_inf(x, nq))) {
			rt_describe_state(sim, sim->t, c->x0, "the projection onto the constraints "
			                  "diverged");
			return -1;
		}
	}
	if (!(r <= 1e-9 * (1 + norm_inf(x, nq)))) {
		char msg[160];
		snprintf(msg, sizeof msg, "no state near this one satisfies the constraints (|phi| = "
		         "%.3g after %d Gauss-Newton steps)", r, it);
		rt_describe_state(sim, sim->t, c->x0, msg);
		return -1;
	}
	rows_at(sim, x, c->G);
	if (given) {
		int k = velocity_onto(sim, x, x + nq, given);
		if (k < 0)
			return -1;
		memcpy(c->x0 + nq, x + nq, sizeof(double) * (size_t)nq);
	}
	if (velocity_onto(sim, x, x + nq, NULL))
		return -1;
	double s = 0, v = 0;
	for (int i = 0; i < nq; i++) {
		s += (x[i] - c->x0[i]) * (x[i] - c->x0[i]);
		v += (x[nq + i] - c->x0[nq + i]) * (x[nq + i] - c->x0[nq + i]);
	}
	if (dq)
		*dq = sqrt(s);
	if (dv)
		*dv = sqrt(v);
	return 0;
}

void rt_constrained_residuals(const RtSim *sim, double *phi, double *phi_dot)
{
	const RtModel *m = sim->model;
	Cons *c = sim->cons;    /* its buffer for Phi_q: the simulation itself is not changed */
	int nq = c->nq, nc = c->nh;
	if (!nc)
		return;
	m->constraints(sim->x, sim->p, phi);
	m->constraint_jacobian(sim->x, sim->p, c->G);
	for (int a = 0; a < nc; a++) {
		double s = 0;
		for (int i = 0; i < nq; i++)
			s += c->G[a * nq + i] * sim->x[nq + i];
		phi_dot[a] = s;
	}
}

void rt_velocity_residuals(const RtSim *sim, double *a_qd)
{
	const RtModel *m = sim->model;
	Cons *c = sim->cons;
	int nq = c->nq, nv = c->nc - c->nh;
	if (!nv)
		return;
	m->velocity_jacobian(sim->x, sim->p, c->G);
	for (int a = 0; a < nv; a++) {
		double s = 0;
		for (int i = 0; i < nq; i++)
			s += c->G[a * nq + i] * sim->x[nq + i];
		a_qd[a] = s;
	}
}

int rt_nmultipliers(const RtModel *m)
{
	return m->nconstraints + m->nvelocity;
}

const char *rt_multiplier_name(const RtModel *m, int i)
{
	return i < m->nconstraints ? m->constraint_names[i]
	                           : m->velocity_names[i - m->nconstraints];
}

/* qdd (nq) and lambda (nc) at (t, x), the forces at the inputs and the time as rt_inputs_at
 * gives them: 0, 1 for a non-finite value, -1 with sim->error. */
static int solve(RtSim *sim, double t, const double *x, double *qdd, double *lambda)
{
	const RtModel *m = sim->model;
	Cons *c = cons_of(sim);
	int nq = c->nq, nc = c->nc;
	for (int i = 0; i < 2 * nq; i++)
		if (!isfinite(x[i]))
			return 1;
	if (rt_inputs_at(sim, t, x))
		return -1;
	sim->method->mass(x, sim->p, c->M);
	sim->method->forces(x, x + nq, sim->p, sim->ut, c->F);
	int bad = rt_cholesky(nq, c->M);
	if (bad) {
		char msg[128];
		snprintf(msg, sizeof msg, "the mass matrix is not positive definite (pivot %d, %s)", bad,
		         m->q_names[bad - 1]);
		rt_describe_state(sim, t, x, msg);
		return -1;
	}
	rt_cholesky_solve(nq, c->M, c->F);
	rows_at(sim, x, c->G);
	if (c->nh)
		m->constraint_bias(x, x + nq, sim->p, c->g);
	if (nc > c->nh)
		m->velocity_bias(x, x + nq, sim->p, c->g + c->nh);
	for (int a = 0; a < nc; a++) {
		memcpy(c->A + a * nq, c->G + a * nq, sizeof(double) * (size_t)nq);
		rt_cholesky_solve(nq, c->M, c->A + a * nq);
	}
	for (int a = 0; a < nc; a++) {
		double r = c->g[a];
		for (int i = 0; i < nq; i++)
			r -= c->G[a * nq + i] * c->F[i];
		lambda[a] = r;
		for (int b = 0; b < nc; b++) {
			double s = 0;
			for (int i = 0; i < nq; i++)
				s += c->G[a * nq + i] * c->A[b * nq + i];
			c->S[a * nc + b] = s;
		}
	}
	int k = factor(c, nc);
	if (k >= 0)
		return singular(sim, t, x, k);
	rt_cholesky_solve(nc, c->S, lambda);
	for (int i = 0; i < nq; i++) {
		double s = c->F[i];
		for (int a = 0; a < nc; a++)
			s += c->A[a * nq + i] * lambda[a];
		qdd[i] = s;
		if (!isfinite(s))
			return 1;
	}
	return 0;
}

int rt_constrained_rhs(RtSim *sim, double t, const double *x, double *xdot)
{
	int nq = sim->model->nq;
	int r = solve(sim, t, x, xdot + nq, sim->lambda);
	if (!r)
		memcpy(xdot, x + nq, sizeof(double) * (size_t)nq);
	return r;
}

int rt_constrained_lambda(RtSim *sim)
{
	int nq = sim->model->nq;
	double *qdd = calloc((size_t)nq, sizeof *qdd);
	if (!qdd) {
		snprintf(sim->error, sizeof sim->error, "out of memory");
		return -1;
	}
	int r = solve(sim, sim->t, sim->x, qdd, sim->lambda);
	free(qdd);
	if (r > 0)
		rt_describe_state(sim, sim->t, sim->x, "the constraint forces are not finite");
	return r ? -1 : 0;
}
