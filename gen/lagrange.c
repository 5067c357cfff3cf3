/*
 * lagrange.c: the equations of motion by Lagrange's equations.
 *
 * Requires: a Model.  Produces: raw M and F with M qdd = F, where
 *   T = sum 1/2 m (xd^2 + yd^2) + 1/2 I phid^2,   V = -sum m (gx x + gy y) + potential,
 *   M = d2T/dqd dqd,   F = Q + dT/dq - dV/dq - (d2T/dqd dq) qd.
 * The last term is computed as the derivative of the momenta dT/dqd along qd (diff_time), which is
 * that sum without forming every second partial.  Q holds the force lines and the loads mapped
 * through the body Jacobians.  Breaks nothing: the Model is read only.  Errors deep in the
 * algebra point at the body whose energy is being built, or at the potential.
 */
#include "eomgen.h"

/* Q_j: the force lines on q_j plus the virtual power of the loads, fx dx/dq_j + fy dy/dq_j +
 * tau dphi/dq_j. */
static Node *generalized_force(const Model *m, int j)
{
	int q = m->q[j].sym;
	Node *Q = m->force[j];
	for (int b = 0; b < m->nbodies; b++) {
		const Body *bd = &m->bodies[b];
		if (bd->fx)
			Q = ex_add(Q, ex_mul(bd->fx, diff(bd->x, q)));
		if (bd->fy)
			Q = ex_add(Q, ex_mul(bd->fy, diff(bd->y, q)));
		if (bd->tau)
			Q = ex_add(Q, ex_mul(bd->tau, diff(bd->phi, q)));
	}
	return Q;
}

void lagrange_energy(const Model *m, Node **kinetic, Node **potential)
{
	Node *half = ex_num(rat(1, 2));
	Node *T = ex_int(0), *V = m->potential;
	for (int b = 0; b < m->nbodies; b++) {
		const Body *bd = &m->bodies[b];
		Loc prev = ctx_enter(bd->loc);
		Node *xd = diff_time(bd->x), *yd = diff_time(bd->y);
		Node *v2 = ex_add(ex_powi(xd, 2), ex_powi(yd, 2));
		T = ex_add(T, ex_mul(ex_mul(half, bd->mass), v2));
		if (bd->inertia)
			T = ex_add(T, ex_mul(ex_mul(half, bd->inertia), ex_powi(diff_time(bd->phi), 2)));
		Node *pot = ex_add(ex_mul(m->gx, bd->x), ex_mul(m->gy, bd->y));
		V = ex_sub(V, ex_mul(bd->mass, pot));
		ctx_leave(prev);
	}
	*kinetic = T;
	*potential = V;
}

void lagrange_derive(const Model *m, Eom *out)
{
	int n = m->nq;
	Node *T, *V;
	lagrange_energy(m, &T, &V);
	Loc outer = ctx_enter(m->name_loc);
	out->method = "lagrange";
	out->n = n;
	out->M = arena_alloc(sizeof(Node *) * (size_t)(n * n));
	out->F = arena_alloc(sizeof(Node *) * (size_t)n);
	for (int j = 0; j < n; j++) {
		int q = m->q[j].sym;
		Node *p = diff(T, m->qd[j]);            /* momentum dT/dqd_j */
		for (int k = 0; k < n; k++)
			out->M[j * n + k] = diff(p, m->qd[k]);
		Node *F = generalized_force(m, j);
		F = ex_add(F, diff(T, q));
		F = ex_sub(F, diff(V, q));
		F = ex_sub(F, diff_time(p));
		out->F[j] = F;
	}
	eom_measure(out);
	ctx_leave(outer);
}
