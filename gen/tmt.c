/*
 * tmt.c: the equations of motion by the TMT method (virtual power).
 *
 * Requires: a Model.  Produces: raw M and F with M qdd = F, where the body coordinates are
 * stacked into x = (x, y, phi per body), T_ij = dx_i/dq_j,
 *   M = T' diag(m, m, I) T,
 *   g_i = sum_jk d2x_i/dq_j dq_k qd_j qd_k     (the full Hessian: cross terms included),
 *   F = Q + T' (f - diag(m) g),
 * f being gravity and the loads, and -dV/dq of the extra potential part of Q.  T' (f - diag(m) g)
 * is not formed from T: it is the gradient over q of sum_i (f - diag(m) g)_i x_i with the
 * weights held, one reverse sweep (diff_vjp), g the coordinates' derivative along the motion
 * taken twice, over coordinates whose common sums are shared first (share.c): for a chain, the
 * prefix sums over its links, so that F costs the order of the number of links where n
 * Jacobian columns would cost its square.  In a 3-D model,
 * from the Jacobians Jv = dpos/dq and Jw = dw/dqd (w in body axes, lagrange_omega):
 *   M = sum m Jv'Jv + Jw' I Jw,
 *   F = Q + sum Jv' (f - m (dJv/dt) qd) + Jw' (R' tau - I (dJw/dt) qd - w x (I w)) - dV/dq,
 * (dJv/dt) qd being the time derivative of pos taken twice and (dJw/dt) qd = sum_k dw/dq_k qd_k
 * (w is linear in qd).  Breaks nothing:
 * the Model is read only.  Errors deep in the algebra point at the body of the row being built,
 * at the potential, or at the model line for sums over bodies.
 */
#include "eomgen.h"

typedef struct {
	Node *x;        /* the coordinate */
	Node *mass;     /* its entry of diag(m, m, I) */
	Node *f;        /* applied force along it */
	Loc loc;        /* its body, for errors */
} Row;

/* What the sums over a 3-D body take from it. */
typedef struct {
	Node **jv, **jw;        /* 3 rows of n each: Jv, Jw (jw NULL: no rotation) */
	Node *I[9];
	Node *fv[3];            /* f - m (dJv/dt) qd */
	Node *fw[3];            /* R' tau - I (dJw/dt) qd - w x (I w) */
	int rigid;
} Spatial;

static Node *sum_of(Node **t, int n)
{
	return n ? ex_addv(t, n) : ex_int(0);
}

/* a b: in the structured form a node that keeps a and b whole (ex_raw), so that the emitter
 * computes each once, where the constructor would flatten their factors into one product. */
static Node *product(Node *a, Node *b)
{
	return canon_structured() ? ex_raw(EX_MUL, 0, (Node *[]){a, b}, 2) : ex_mul(a, b);
}

static int *qsyms(const Model *m)
{
	int *s = arena_alloc(sizeof *s * (size_t)(m->nq ? m->nq : 1));
	for (int j = 0; j < m->nq; j++)
		s[j] = m->q[j].sym;
	return s;
}

/* M[j,k] = sum m Jv_j . Jv_k + Jw_j' I Jw_k, the products of the Jacobians' entries. */
static Node *mass_cell3(const Model *m, const Spatial *sp, int j, int k, Node **terms)
{
	int n = m->nq, nt = 0;
	for (int b = 0; b < m->nbodies; b++) {
		const Spatial *s = &sp[b];
		ctx_enter(m->bodies[b].loc);
		for (int c = 0; c < 3; c++)
			if (!ex_is_zero(s->jv[c * n + j]) && !ex_is_zero(s->jv[c * n + k]))
				terms[nt++] = ex_mulv((Node *[]){m->bodies[b].mass, s->jv[c * n + j],
				                                 s->jv[c * n + k]}, 3);
		if (!s->rigid)
			continue;
		for (int a = 0; a < 3; a++)
			for (int c = 0; c < 3; c++)
				if (!ex_is_zero(s->jw[a * n + j]) && !ex_is_zero(s->jw[c * n + k]) &&
				    !ex_is_zero(s->I[3 * a + c]))
					terms[nt++] = ex_mulv((Node *[]){s->I[3 * a + c], s->jw[a * n + j],
					                                 s->jw[c * n + k]}, 3);
	}
	ctx_enter(m->name_loc);
	return sum_of(terms, nt);
}

/* The structured form's M, its products shared: per body the columns m Jv_k and I Jw_k once,
 * then M[j,k] = sum Jv_j . (m Jv_k) + Jw_j . (I Jw_k) for j <= k, and M[k,j] the same cell
 * (a product of the same two columns), each product kept whole (product).  The expanded form needs none of it: its terms are
 * collected whatever the products. */
static void mass3_structured(const Model *m, const Spatial *sp, Eom *out, Node **terms)
{
	int n = m->nq, nb = m->nbodies;
	Node ***mjv = arena_alloc(sizeof *mjv * (size_t)nb), ***ijw = arena_alloc(sizeof *ijw * (size_t)nb);
	for (int b = 0; b < nb; b++) {
		const Spatial *s = &sp[b];
		ctx_enter(m->bodies[b].loc);
		mjv[b] = arena_alloc(sizeof **mjv * (size_t)(3 * n));
		for (int i = 0; i < 3 * n; i++)
			mjv[b][i] = ex_mul(m->bodies[b].mass, s->jv[i]);
		if (!s->rigid)
			continue;
		ijw[b] = arena_alloc(sizeof **ijw * (size_t)(3 * n));
		for (int a = 0; a < 3; a++)
			for (int k = 0; k < n; k++)
				ijw[b][a * n + k] = ex_addv((Node *[]){ex_mul(s->I[3 * a], s->jw[k]),
				                                       ex_mul(s->I[3 * a + 1], s->jw[n + k]),
				                                       ex_mul(s->I[3 * a + 2], s->jw[2 * n + k])}, 3);
	}
	for (int j = 0; j < n; j++)
		for (int k = j; k < n; k++) {
			int nt = 0;
			for (int b = 0; b < nb; b++) {
				const Spatial *s = &sp[b];
				ctx_enter(m->bodies[b].loc);
				for (int c = 0; c < 3; c++)
					if (!ex_is_zero(s->jv[c * n + j]) && !ex_is_zero(s->jv[c * n + k]))
						terms[nt++] = product(s->jv[c * n + j], mjv[b][c * n + k]);
				for (int a = 0; a < 3 && s->rigid; a++)
					if (!ex_is_zero(s->jw[a * n + j]) && !ex_is_zero(ijw[b][a * n + k]))
						terms[nt++] = product(s->jw[a * n + j], ijw[b][a * n + k]);
			}
			ctx_enter(m->name_loc);
			out->M[j * n + k] = out->M[k * n + j] = sum_of(terms, nt);
		}
}

static void tmt_derive3(const Model *m, Eom *out)
{
	int n = m->nq, nb = m->nbodies;
	Loc outer = ctx_enter(m->name_loc);
	Spatial *sp = arena_alloc(sizeof *sp * (size_t)nb);
	for (int b = 0; b < nb; b++) {
		const Body *bd = &m->bodies[b];
		Spatial *s = &sp[b];
		ctx_enter(bd->loc);
		Node *pos[3] = {bd->x, bd->y, bd->z}, *g[3] = {m->gx, m->gy, m->gz};
		Node *f[3] = {bd->fx, bd->fy, bd->fz};
		s->jv = arena_alloc(sizeof *s->jv * (size_t)(3 * n));
		for (int c = 0; c < 3; c++) {
			for (int j = 0; j < n; j++)
				s->jv[c * n + j] = diff(pos[c], m->q[j].sym);
			Node *fc = ex_mul(bd->mass, g[c]);
			if (f[c])
				fc = ex_add(fc, f[c]);
			s->fv[c] = ex_sub(fc, ex_mul(bd->mass, diff_time(diff_time(pos[c]))));
		}
		s->rigid = bd->I3[0] || bd->tq[0];
		if (!s->rigid)
			continue;
		Node *w[3], *Iw[3], *wd[3], *tb[3] = {0};
		lagrange_omega(bd, w);
		if (bd->I3[0]) {
			lagrange_inertia(bd, s->I);
		} else {
			for (int k = 0; k < 9; k++)
				s->I[k] = ex_int(0);
		}
		if (bd->tq[0])
			lagrange_torque_body(bd, tb);
		s->jw = arena_alloc(sizeof *s->jw * (size_t)(3 * n));
		for (int a = 0; a < 3; a++) {
			for (int j = 0; j < n; j++)
				s->jw[a * n + j] = diff(w[a], m->qd[j]);
			wd[a] = diff_time(w[a]);
		}
		for (int a = 0; a < 3; a++)
			Iw[a] = ex_addv((Node *[]){ex_mul(s->I[3 * a], w[0]), ex_mul(s->I[3 * a + 1], w[1]),
			                           ex_mul(s->I[3 * a + 2], w[2])}, 3);
		for (int a = 0; a < 3; a++) {
			int b1 = (a + 1) % 3, b2 = (a + 2) % 3;
			Node *t[5];
			int nt = 0;
			if (tb[0])
				t[nt++] = tb[a];
			for (int c = 0; c < 3; c++)
				t[nt++] = ex_neg(ex_mul(s->I[3 * a + c], wd[c]));
			t[nt++] = ex_neg(ex_sub(ex_mul(w[b1], Iw[b2]), ex_mul(w[b2], Iw[b1])));
			s->fw[a] = ex_addv(t, nt);
		}
	}

	out->method = "tmt";
	out->n = n;
	out->M = arena_alloc(sizeof(Node *) * (size_t)(n * n));
	out->F = arena_alloc(sizeof(Node *) * (size_t)n);
	Node **terms = arena_alloc(sizeof *terms * (size_t)(12 * nb + 2));
	if (canon_structured()) {
		mass3_structured(m, sp, out, terms);
	} else {
		for (int j = 0; j < n; j++)
			for (int k = 0; k < n; k++)
				out->M[j * n + k] = mass_cell3(m, sp, j, k, terms);
	}
	for (int j = 0; j < n; j++) {
		int nt = 0;
		for (int b = 0; b < nb; b++) {
			const Spatial *s = &sp[b];
			ctx_enter(m->bodies[b].loc);
			for (int c = 0; c < 3; c++)
				if (!ex_is_zero(s->jv[c * n + j]))
					terms[nt++] = product(s->jv[c * n + j], s->fv[c]);
			for (int a = 0; a < 3 && s->rigid; a++)
				if (!ex_is_zero(s->jw[a * n + j]))
					terms[nt++] = product(s->jw[a * n + j], s->fw[a]);
		}
		ctx_enter(m->name_loc);
		Node *F = ex_add(sum_of(terms, nt), m->force[j]);
		ctx_enter(m->potential_loc.src ? m->potential_loc : m->name_loc);
		out->F[j] = ex_sub(F, diff(m->potential, m->q[j].sym));
	}
	ctx_leave(outer);
}

void tmt_derive(const Model *m, Eom *out)
{
	if (m->dim == 3) {
		tmt_derive3(m, out);
		return;
	}
	int n = m->nq, nr = 0;
	Row *rows = arena_alloc(sizeof *rows * (size_t)(3 * m->nbodies));
	for (int b = 0; b < m->nbodies; b++) {
		const Body *bd = &m->bodies[b];
		Node *fx = ex_mul(bd->mass, m->gx), *fy = ex_mul(bd->mass, m->gy);
		if (bd->fx)
			fx = ex_add(fx, bd->fx);
		if (bd->fy)
			fy = ex_add(fy, bd->fy);
		rows[nr++] = (Row){bd->x, bd->mass, fx, bd->loc};
		rows[nr++] = (Row){bd->y, bd->mass, fy, bd->loc};
		if (bd->inertia || bd->tau)
			rows[nr++] = (Row){bd->phi, bd->inertia ? bd->inertia : ex_int(0),
			                   bd->tau ? bd->tau : ex_int(0), bd->loc};
	}
	Node **T = arena_alloc(sizeof *T * (size_t)(nr * n));
	Loc outer = ctx_enter(m->name_loc);
	for (int i = 0; i < nr; i++) {
		ctx_enter(rows[i].loc);
		for (int j = 0; j < n; j++)
			T[i * n + j] = diff(rows[i].x, m->q[j].sym);
	}

	out->method = "tmt";
	out->n = n;
	out->M = arena_alloc(sizeof(Node *) * (size_t)(n * n));
	out->F = arena_alloc(sizeof(Node *) * (size_t)n);
	Node **terms = arena_alloc(sizeof *terms * (size_t)(nr > n * n ? nr : n * n));
	for (int j = 0; j < n; j++)
		for (int k = 0; k < n; k++) {
			int nt = 0;
			for (int i = 0; i < nr; i++)
				if (!ex_is_zero(T[i * n + j]) && !ex_is_zero(T[i * n + k])) {
					ctx_enter(rows[i].loc);
					terms[nt++] = ex_mulv((Node *[]){rows[i].mass, T[i * n + j], T[i * n + k]}, 3);
				}
			ctx_enter(m->name_loc);
			out->M[j * n + k] = ex_addv(terms, nt);
		}

	/* F = T' (f - diag(m) g) by one sweep of (f - diag(m) g) . x over q, g the convective
	 * accelerations d2x/dt2 with qdd = 0 (d2x_i/dq_j dq_k qd_j qd_k), the coordinates' common
	 * sums shared so that a chain's cost grows as its length */
	Node **x = arena_alloc(sizeof *x * (size_t)(nr ? nr : 1));
	Node **lam = arena_alloc(sizeof *lam * (size_t)(nr ? nr : 1));
	for (int i = 0; i < nr; i++)
		x[i] = rows[i].x;
	share_sums(x, nr, x);
	for (int i = 0; i < nr; i++) {
		ctx_enter(rows[i].loc);
		lam[i] = ex_sub(rows[i].f, ex_mul(rows[i].mass, share_time(share_time(x[i]))));
	}
	Node **fq = arena_alloc(sizeof *fq * (size_t)(n ? n : 1));
	diff_vjp(x, lam, nr, qsyms(m), n, fq);
	for (int j = 0; j < n; j++) {
		ctx_enter(m->name_loc);
		Node *F = ex_add(fq[j], m->force[j]);
		ctx_enter(m->potential_loc.src ? m->potential_loc : m->name_loc);
		F = ex_sub(F, diff(m->potential, m->q[j].sym));
		out->F[j] = F;
	}
	ctx_leave(outer);
}
