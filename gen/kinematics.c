/*
 * kinematics.c: what the model file's functions compute, derived before emission.
 *
 * Requires: a Model read, after the cross-check (the pipeline runs this phase only when it
 *   writes files); lagrange.c for the energy, diff.c and canon.c.  Produces: a Kinematics, every
 *   cell in canonical form: the energy T and V (kin_energy, before emission begins); the rest by
 *   kin_derive, after the Jacobians: each body's centre of mass (and in 3-D its R); the power P of the
 *   generalized forces and of the bodies' loads; the named points (then every body's centre of
 *   mass) with their Jacobians d xy / dq and biases (d/dt J) qd; the holonomic constraints phi
 *   with Phi_q and gamma = -(d/dt Phi_q) qd; the ground's normal; the velocity constraints'
 *   rows A and biases -(d/dt A) qd.  emit.c prints them and
 *   derives nothing.  Breaks: nothing; the nodes are the engine's, in the arena.
 */
#include "eomgen.h"

/* Jacobian rows d roots[i] / dq (n rows of nq, row-major) and biases diff_time(diff_time(root)),
 * which is (d/dt J) qd for a velocity-free root, times sign; roots in place, all canonical. */
static void rows(const Model *m, Node **roots, int n, Node **J, Node **bias, Rat sign)
{
	for (int i = 0; i < n; i++) {
		for (int j = 0; j < m->nq; j++)
			J[i * m->nq + j] = canon(diff(roots[i], m->q[j].sym));
		bias[i] = canon(ex_mul(ex_num(sign), diff_time(diff_time(roots[i]))));
		roots[i] = canon(roots[i]);
	}
}

/* P = sum_j qd_j Q_j: the force lines, and the loads through the body Jacobians, whose virtual
 * power is fx dot(x) + fy dot(y) + tau dot(phi); in 3-D f . dot(pos) + (R' tau) . w. */
static Node *power_of(const Model *m)
{
	Node *P = ex_int(0);
	for (int j = 0; j < m->nq; j++)
		P = ex_add(P, ex_mul(ex_sym(m->qd[j]), m->force[j]));
	for (int b = 0; b < m->nbodies && m->dim == 3; b++) {
		const Body *bd = &m->bodies[b];
		Node *f[3] = {bd->fx, bd->fy, bd->fz}, *pos[3] = {bd->x, bd->y, bd->z};
		for (int c = 0; c < 3; c++)
			if (f[c])
				P = ex_add(P, ex_mul(f[c], diff_time(pos[c])));
		if (bd->tq[0]) {
			Node *w[3], *tb[3];
			lagrange_omega(bd, w);
			lagrange_torque_body(bd, tb);
			for (int a = 0; a < 3; a++)
				P = ex_add(P, ex_mul(tb[a], w[a]));
		}
	}
	for (int b = 0; b < m->nbodies && m->dim == 2; b++) {
		const Body *bd = &m->bodies[b];
		if (bd->fx)
			P = ex_add(P, ex_mul(bd->fx, diff_time(bd->x)));
		if (bd->fy)
			P = ex_add(P, ex_mul(bd->fy, diff_time(bd->y)));
		if (bd->tau)
			P = ex_add(P, ex_mul(bd->tau, diff_time(bd->phi)));
	}
	return canon(P);
}

/* The velocity constraints' rows A_ij = d (A qd)_i / d qd_j and biases -(d/dt A) qd, which is
 * -diff_time(A qd) for an expression linear in qd (the reader checked it), all canonical.
 * Made after everything else, so that a model without them makes the same nodes as before. */
static void velocity_rows(const Model *m, Kinematics *k)
{
	int nv = m->nvcons, nq = m->nq;
	k->A = arena_alloc(sizeof *k->A * (size_t)(nv * nq + 1));
	k->A_bias = arena_alloc(sizeof *k->A_bias * (size_t)(nv + 1));
	for (int i = 0; i < nv; i++) {
		for (int j = 0; j < nq; j++)
			k->A[i * nq + j] = canon(diff(m->vcons[i].expr, m->qd[j]));
		k->A_bias[i] = canon(ex_neg(diff_time(m->vcons[i].expr)));
	}
}

/* T and V: the Lagrange derivation's forms where it took them (lagrange_on_forms), else T and V
 * made again and brought into canonical form. */
void kin_energy(const Model *m, const Eom *lag, Kinematics *k)
{
	if (lag->T) {
		k->T = lag->T;
		k->V = lag->V;
		return;
	}
	Node *T, *V;
	lagrange_energy(m, &T, &V);
	k->T = canon(T);
	k->V = canon(V);
}

/* The order of the steps is the order in which emission used to make these nodes: the node ids,
 * and with them the generated files, stay as they were. */
void kin_derive(const Model *m, Kinematics *k)
{
	int nb = m->nbodies, nq = m->nq, nc = m->ncons, d = k->dim = m->dim;
	k->body_xy = arena_alloc(sizeof *k->body_xy * (size_t)(d * nb + 1));
	for (int b = 0; b < nb; b++) {
		k->body_xy[d * b] = canon(m->bodies[b].x);
		k->body_xy[d * b + 1] = canon(m->bodies[b].y);
		if (d == 3)
			k->body_xy[d * b + 2] = canon(m->bodies[b].z);
	}
	if (d == 3) {
		k->body_R = arena_alloc(sizeof *k->body_R * (size_t)(9 * nb + 1));
		for (int b = 0; b < nb; b++)
			for (int c = 0; c < 9; c++)
				k->body_R[9 * b + c] = m->bodies[b].R[0] ? m->bodies[b].R[c] : ex_int(c % 4 == 0);
	}
	k->power = power_of(m);

	int np = k->npoints = m->npoints + nb;
	k->point_xy = arena_alloc(sizeof *k->point_xy * (size_t)(d * np + 1));
	k->point_J = arena_alloc(sizeof *k->point_J * (size_t)(d * np * nq + 1));
	k->point_bias = arena_alloc(sizeof *k->point_bias * (size_t)(d * np + 1));
	for (int i = 0; i < np; i++) {
		int body = i >= m->npoints;
		const Body *bd = body ? &m->bodies[i - m->npoints] : NULL;
		k->point_xy[d * i] = body ? bd->x : m->points[i].x;
		k->point_xy[d * i + 1] = body ? bd->y : m->points[i].y;
		if (d == 3)
			k->point_xy[d * i + 2] = body ? bd->z : m->points[i].z;
	}
	rows(m, k->point_xy, d * np, k->point_J, k->point_bias, rat(1, 1));

	k->phi = arena_alloc(sizeof *k->phi * (size_t)(nc + 1));
	k->Phi_q = arena_alloc(sizeof *k->Phi_q * (size_t)(nc * nq + 1));
	k->gamma = arena_alloc(sizeof *k->gamma * (size_t)(nc + 1));
	for (int i = 0; i < nc; i++)
		k->phi[i] = m->cons[i].phi;
	rows(m, k->phi, nc, k->Phi_q, k->gamma, rat(-1, 1));

	for (int c = 0; c < d; c++)
		k->ground[c] = canon(m->ground[c]);
	velocity_rows(m, k);
}
