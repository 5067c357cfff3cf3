/*
 * lagrange.c: the equations of motion by Lagrange's equations.
 *
 * Requires: a Model.  Produces: raw M and F with M qdd = F, where
 *   T = sum 1/2 m (xd^2 + yd^2) + 1/2 I phid^2,   V = -sum m (gx x + gy y) + potential,
 *   M = d2T/dqd dqd,   F = Q + dT/dq - dV/dq - (d2T/dqd dq) qd.
 * In a 3-D model T = sum 1/2 m v.v + 1/2 w' I w and V = -sum m g.pos + potential, w the
 * body-axes angular velocity from w~ = R' dR/dt (lagrange_omega, shared with tmt.c; for a
 * product R = A B the model wrote, by the composition rule w = B' w_A + w_B), and the
 * loads' part of Q is f . dpos/dq_j + (R' tau) . dw/dqd_j.
 * The last term is computed as the derivative of the momenta dT/dqd along qd (diff_time), which is
 * that sum without forming every second partial.  In the structured form of a 3-D model,
 * dT/dq - d(dT/dqd)/dt is taken body by body from v and w, so that its terms cancel where the
 * whole T's derivatives would keep them apart (translation_forces, rotation_forces: a rotation's
 * part in the shorter form w x Jw that identity.c proves equal to it).  A planar model of more
 * than LAGRANGE_FORMS_MIN_Q coordinates takes them on the canonical forms of T and V instead,
 * differentiated term by term (lagrange_forms).  Q holds the force lines and the loads mapped
 * through the body Jacobians.  Breaks nothing: the Model is read only.
 * Errors deep in the algebra point at the body whose energy is being built, or at the
 * potential.
 */
#include "eomgen.h"

#define LAGRANGE_FORWARD_MAX_Q 10
#define LAGRANGE_FORMS_MIN_Q 10

/* w of the rotation R: for a product R = A B that the model wrote, by the composition rule
 * w = B' w_A + w_B; otherwise from R' dR/dt. */
static void omega_of(Node *const *R, Node **w)
{
	Node *A[9], *B[9];
	if (read_rotation_factors(R, A, B)) {
		Node *wa[3], *wb[3];
		omega_of(A, wa);
		omega_of(B, wb);
		for (int a = 0; a < 3; a++) {
			Node *t[4];
			for (int k = 0; k < 3; k++)
				t[k] = ex_mul(B[3 * k + a], wa[k]);
			t[3] = wb[a];
			w[a] = canon(ex_addv(t, 4));
		}
		return;
	}
	Node *Rd[9];
	for (int k = 0; k < 9; k++)
		Rd[k] = diff_time(R[k]);
	/* (R' Rd)_ij = sum_k R_ki Rd_kj; w = (W32, W13, W21) */
	static const int ij[3][2] = {{2, 1}, {0, 2}, {1, 0}};
	for (int a = 0; a < 3; a++) {
		Node *t[3];
		for (int k = 0; k < 3; k++)
			t[k] = ex_mul(R[3 * k + ij[a][0]], Rd[3 * k + ij[a][1]]);
		w[a] = canon_exact(ex_addv(t, 3));
	}
}

void lagrange_omega(const Body *b, Node **w)
{
	omega_of(b->R, w);
}

void lagrange_inertia(const Body *b, Node **I)
{
	/* Ixx, Iyy, Izz, Ixy, Iyz, Izx into the symmetric tensor, row-major */
	static const int at[9] = {0, 3, 5, 3, 1, 4, 5, 4, 2};
	for (int k = 0; k < 9; k++)
		I[k] = b->I3[at[k]];
}

void lagrange_torque_body(const Body *b, Node **tb)
{
	for (int a = 0; a < 3; a++) {
		Node *t[3];
		for (int k = 0; k < 3; k++)
			t[k] = ex_mul(b->R[3 * k + a], b->tq[k]);
		tb[a] = ex_addv(t, 3);
	}
}

/* The 3-D loads' virtual power along q_j: f . dpos/dq_j + (R' tau) . dw/dqd_j. */
static Node *load_power3(const Model *m, int j)
{
	int q = m->q[j].sym;
	Node *Q = ex_int(0);
	for (int b = 0; b < m->nbodies; b++) {
		const Body *bd = &m->bodies[b];
		Node *f[3] = {bd->fx, bd->fy, bd->fz}, *pos[3] = {bd->x, bd->y, bd->z};
		for (int c = 0; c < 3; c++)
			if (f[c])
				Q = ex_add(Q, ex_mul(f[c], diff(pos[c], q)));
		if (bd->tq[0]) {
			Node *w[3], *tb[3];
			lagrange_omega(bd, w);
			lagrange_torque_body(bd, tb);
			for (int a = 0; a < 3; a++)
				Q = ex_add(Q, ex_mul(tb[a], diff(w[a], m->qd[j])));
		}
	}
	return Q;
}

/* Q_j: the force lines on q_j plus the virtual power of the loads, fx dx/dq_j + fy dy/dq_j +
 * tau dphi/dq_j. */
static Node *generalized_force(const Model *m, int j)
{
	int q = m->q[j].sym;
	Node *Q = m->force[j];
	if (m->dim == 3)
		return ex_add(Q, load_power3(m, j));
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

/* T and V of a 3-D model. */
static void energy3(const Model *m, Node **kinetic, Node **potential)
{
	Node *half = ex_num(rat(1, 2));
	Node *T = ex_int(0), *V = m->potential;
	for (int b = 0; b < m->nbodies; b++) {
		const Body *bd = &m->bodies[b];
		Loc prev = ctx_enter(bd->loc);
		Node *pos[3] = {bd->x, bd->y, bd->z}, *g[3] = {m->gx, m->gy, m->gz}, *v2[3], *pot[3];
		for (int c = 0; c < 3; c++) {
			v2[c] = ex_powi(diff_time(pos[c]), 2);
			pot[c] = ex_mul(g[c], pos[c]);
		}
		T = ex_add(T, ex_mul(ex_mul(half, bd->mass), ex_addv(v2, 3)));
		if (bd->I3[0]) {
			Node *w[3], *I[9], *t[9];
			lagrange_omega(bd, w);
			lagrange_inertia(bd, I);
			for (int a = 0; a < 3; a++)
				for (int c = 0; c < 3; c++)
					t[3 * a + c] = ex_mulv((Node *[]){w[a], I[3 * a + c], w[c]}, 3);
			T = ex_add(T, ex_mul(half, ex_addv(t, 9)));
		}
		V = ex_sub(V, ex_mul(bd->mass, ex_addv(pot, 3)));
		ctx_leave(prev);
	}
	*kinetic = T;
	*potential = V;
}

void lagrange_energy(const Model *m, Node **kinetic, Node **potential)
{
	if (m->dim == 3) {
		energy3(m, kinetic, potential);
		return;
	}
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

/* dT/dq_j - d(dT/dqd_j)/dt of the bodies' translation, T = sum 1/2 m v.v, v = dpos/dt:
 *   dT/dq_j = sum m v . dv/dq_j,   d(dT/dqd_j)/dt = sum m (a . Jv_j + v . dJv_j/dt),
 * Jv_j = dpos/dq_j = dv/dqd_j, a = dv/dt.  The mixed partials dJv_j/dt = d2pos/dq_j dt and
 * dv/dq_j = d2pos/dt dq_j are one value (Schwarz) and are taken as one node, so that the two
 * sums cancel term by term: their DAGs, differentiated in the two orders, would keep apart
 * what only the canonical form could prove equal. */
static Node *translation_forces(const Model *m, int j)
{
	Node *F = ex_int(0);
	for (int b = 0; b < m->nbodies; b++) {
		const Body *bd = &m->bodies[b];
		Loc prev = ctx_enter(bd->loc);
		Node *pos[3] = {bd->x, bd->y, bd->z};
		for (int c = 0; c < 3; c++) {
			Node *v = diff_time(pos[c]), *jv = diff(pos[c], m->q[j].sym);
			Node *vq = diff(v, m->q[j].sym);
			Node *dtq = ex_mul(v, vq);
			Node *dpdt = ex_add(ex_mul(diff_time(v), jv), ex_mul(v, vq));
			F = ex_add(F, ex_mul(bd->mass, ex_sub(dtq, dpdt)));
		}
		ctx_leave(prev);
	}
	return F;
}

/* dT/dq_j - d(dT/dqd_j)/dt of a body's rotation, T = 1/2 w' I w, Jw_j = dw/dqd_j:
 *   dT/dq_j = (I w) . dw/dq_j,   d(dT/dqd_j)/dt = (I dw/dt) . Jw_j + (I w) . dJw_j/dt,
 * so the difference is (I w) . G_j - (I dw/dt) . Jw_j with G_j = dw/dq_j - dJw_j/dt.  From
 * w~ = R' dR/dt, G_j~ = dR/dq_j' dR/dt - dR/dt' dR/dq_j = [w~, Jw_j~], that is G_j = w x Jw_j,
 * and (I w) . (w x Jw_j) = Jw_j . ((I w) x w): the difference is Jw_j . h with one vector
 * h = (I w) x w - I dw/dt for the body.  That form is taken once identity.c has proven
 * G_j = w x Jw_j for every j (else G_j as derived, term by term). */
typedef struct {
	Node *w[3], *iw[3], *iwd[3];
	Node *h[3];             /* proven: (I w) x w - I dw/dt; else NULL */
	Node **g;               /* else: G_j, 3 per j */
} Rotation;

static void rotation_of(const Model *m, const Body *bd, Rotation *r)
{
	int n = m->nq;
	Node *I[9];
	lagrange_omega(bd, r->w);
	lagrange_inertia(bd, I);
	for (int a = 0; a < 3; a++) {
		Node *iw[3], *iwd[3];
		for (int c = 0; c < 3; c++) {
			iw[c] = ex_mul(I[3 * a + c], r->w[c]);
			iwd[c] = ex_mul(I[3 * a + c], diff_time(r->w[c]));
		}
		r->iw[a] = ex_addv(iw, 3);
		r->iwd[a] = ex_addv(iwd, 3);
	}
	Node **g = arena_alloc(sizeof *g * (size_t)(3 * n));
	Node **c = arena_alloc(sizeof *c * (size_t)(3 * n));
	for (int j = 0; j < n; j++) {
		Node *jw[3];
		for (int a = 0; a < 3; a++)
			jw[a] = diff(r->w[a], m->qd[j]);
		for (int a = 0; a < 3; a++) {
			int b1 = (a + 1) % 3, b2 = (a + 2) % 3;
			g[3 * j + a] = ex_sub(diff(r->w[a], m->q[j].sym), diff_time(jw[a]));
			c[3 * j + a] = ex_sub(ex_mul(r->w[b1], jw[b2]), ex_mul(r->w[b2], jw[b1]));
		}
	}
	size_t top = scratch_mark();
	signed char *verdict = scratch_alloc((size_t)(3 * n));
	ident_compare(g, c, 3 * n, verdict);
	int proven = 1;
	for (int i = 0; i < 3 * n; i++)
		proven &= verdict[i] == 1;
	scratch_release(top);
	r->g = proven ? NULL : g;
	for (int a = 0; a < 3 && proven; a++) {
		int b1 = (a + 1) % 3, b2 = (a + 2) % 3;
		r->h[a] = ex_sub(ex_sub(ex_mul(r->iw[b1], r->w[b2]), ex_mul(r->iw[b2], r->w[b1])),
		                 r->iwd[a]);
	}
}

static Node *rotation_forces(const Model *m, const Rotation *rot, int j)
{
	Node *F = ex_int(0);
	for (int b = 0; b < m->nbodies; b++) {
		const Body *bd = &m->bodies[b];
		const Rotation *r = &rot[b];
		if (!bd->I3[0])
			continue;
		Loc prev = ctx_enter(bd->loc);
		Node *t[6];
		for (int a = 0; a < 3; a++) {
			Node *jw = diff(r->w[a], m->qd[j]);
			if (r->g) {
				t[2 * a] = ex_mul(r->iw[a], r->g[3 * j + a]);
				t[2 * a + 1] = ex_neg(ex_mul(r->iwd[a], jw));
			} else {
				t[2 * a] = ex_mul(jw, r->h[a]);
				t[2 * a + 1] = ex_int(0);
			}
		}
		F = ex_add(F, ex_addv(t, 6));
		ctx_leave(prev);
	}
	return F;
}

/* Does lagrange_derive take Lagrange's equations on the canonical forms of T and V (a planar
 * model of more than LAGRANGE_FORMS_MIN_Q coordinates in the canonical form), its cells then
 * already canonical? */
static int lagrange_on_forms(const Model *m)
{
	return m->dim != 3 && !canon_structured() && m->nq > LAGRANGE_FORMS_MIN_Q;
}

/* Lagrange's equations on the canonical forms of T and V, differentiated term by term
 * (canon_form_gradient, canon_form_along): the momenta p = dT/dqd, M = dp/dqd, and
 * F = Q + dT/dq - dV/dq - (dp/dq) qd, only M and F made nodes.  The derivatives of T's DAG
 * build for every cell of M a sum over the bodies that the canonical form then expands again
 * (a 100-link chain: half a million nodes, a third of its generation); T's form holds each of
 * those terms once.  Returns 0, for the DAG's derivatives to be taken instead, where a form
 * holds an atom (a function outside the class, 1/P) that depends on a coordinate or a
 * velocity. */
static int lagrange_forms(const Model *m, Node *T, Node *V, Eom *out)
{
	int n = m->nq, ns = ex_nsyms();
	int *by_q = arena_alloc(sizeof *by_q * (size_t)ns), *by_qd = arena_alloc(sizeof *by_qd * (size_t)ns);
	Node **qd = arena_alloc(sizeof *qd * (size_t)n);
	for (int s = 0; s < ns; s++)
		by_q[s] = by_qd[s] = -1;
	for (int j = 0; j < n; j++) {
		by_q[m->q[j].sym] = j;
		by_qd[m->qd[j]] = j;
		qd[j] = ex_sym(m->qd[j]);
	}
	Node *one = ex_int(1);
	CanonForm *t = canon_form(T), *v = canon_form(V);
	CanonForm **p = arena_alloc(sizeof *p * (size_t)n), **dm = arena_alloc(sizeof *dm * (size_t)n);
	CanonForm **dTq = arena_alloc(sizeof *dTq * (size_t)n), **dVq = arena_alloc(sizeof *dVq * (size_t)n);
	if (!canon_form_gradient(&t, &one, 1, by_qd, n, p) ||
	    !canon_form_gradient(&t, &one, 1, by_q, n, dTq) ||
	    !canon_form_gradient(&v, &one, 1, by_q, n, dVq))
		return 0;
	static const Rat signs[4] = {{1, 1}, {1, 1}, {-1, 1}, {-1, 1}};
	for (int j = 0; j < n; j++) {
		CanonForm *terms[4] = {canon_form(generalized_force(m, j)), dTq[j], dVq[j],
		                       canon_form_along(p[j], by_q, qd, n)};
		/* d2T/dqd_j dqd_k is one form in both orders: the row's first j cells are the
		 * column's, and the velocities before qd_j leave the row's derivative (by_qd) */
		if (j)
			by_qd[m->qd[j - 1]] = -1;
		if (!terms[3] || !canon_form_gradient(&p[j], &one, 1, by_qd, n, dm))
			return 0;
		for (int k = 0; k < n; k++)
			out->M[j * n + k] = k < j ? out->M[k * n + j] : canon_form_node(dm[k]);
		out->F[j] = canon_form_node(canon_form_lin(terms, signs, 4));
		util_poll();
	}
	out->T = canon_form_node(t);
	out->V = canon_form_node(v);
	return 1;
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
	out->T = out->V = NULL;
	if (lagrange_on_forms(m) && lagrange_forms(m, T, V, out)) {
		ctx_leave(outer);
		return;
	}
	/* The structured form keeps F as derived, so how dT/dq - d(dT/dqd)/dt is taken decides its
	 * size.  A 3-D model takes it per body (translation_forces, rotation_forces), where the two
	 * sums cancel term by term (the reader holds inertias constant).  Measured on chains of
	 * rods on universal joints, the Lagrange file's dynamics: 3 rods (6 coordinates) 180 ns
	 * against 221 by the derivatives of the whole T, 5 rods 943 against 1 169; 10 rods 20 453
	 * additions and multiplications against 23 013 by the sweeps below.  A planar model of more
	 * than LAGRANGE_FORWARD_MAX_Q coordinates takes the gradients dT/dq, dV/dq and the momenta
	 * dT/dqd whose time derivative F takes from one reverse sweep each (diff_gradient): n
	 * forward derivatives of a chain's T would each rebuild its Hessians, an order of n more
	 * operations (M keeps the forward momenta: their second derivatives are the shorter).  The
	 * canonical form keeps the forward derivatives up to LAGRANGE_FORMS_MIN_Q coordinates (they
	 * make its nodes in the order its files were always printed in) and past it works on the
	 * forms (lagrange_forms, above). */
	int structured = canon_structured();
	Node **dTq = NULL, **dVq = NULL, **mom = NULL;
	Rotation *rot = NULL;
	if (structured && m->dim == 3) {
		rot = arena_alloc(sizeof *rot * (size_t)(m->nbodies ? m->nbodies : 1));
		for (int b = 0; b < m->nbodies; b++) {
			const Body *bd = &m->bodies[b];
			Loc prev = ctx_enter(bd->loc);
			if (bd->I3[0])
				rotation_of(m, bd, &rot[b]);
			ctx_leave(prev);
		}
	} else if (structured && n > LAGRANGE_FORWARD_MAX_Q) {
		int *qs = arena_alloc(sizeof *qs * (size_t)n), *qds = arena_alloc(sizeof *qds * (size_t)n);
		for (int j = 0; j < n; j++) {
			qs[j] = m->q[j].sym;
			qds[j] = m->qd[j];
		}
		dTq = arena_alloc(sizeof *dTq * (size_t)n);
		dVq = arena_alloc(sizeof *dVq * (size_t)n);
		mom = arena_alloc(sizeof *mom * (size_t)n);
		diff_gradient(T, qs, n, dTq);
		diff_gradient(V, qs, n, dVq);
		diff_gradient(T, qds, n, mom);
	}
	for (int j = 0; j < n; j++) {
		int q = m->q[j].sym;
		Node *p = diff(T, m->qd[j]);            /* momentum dT/dqd_j */
		for (int k = 0; k < n; k++) {
			/* d2T/dqd_j dqd_k is taken once for both cells (Schwarz): the two orders of
			 * differentiation would make two different DAGs of one value */
			if (k < j)
				out->M[j * n + k] = out->M[k * n + j];
			else
				out->M[j * n + k] = diff(p, m->qd[k]);
		}
		Node *F = generalized_force(m, j);
		if (rot) {
			F = ex_add(F, translation_forces(m, j));
			F = ex_add(F, rotation_forces(m, rot, j));
			out->F[j] = ex_sub(F, diff(V, q));
			continue;
		}
		if (mom)
			p = mom[j];     /* the same momentum, as the sweep made it: its dp/dt is shorter */
		F = ex_add(F, dTq ? dTq[j] : diff(T, q));
		F = ex_sub(F, dVq ? dVq[j] : diff(V, q));
		F = ex_sub(F, diff_time(p));
		out->F[j] = F;
	}
	ctx_leave(outer);
}
