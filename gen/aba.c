/*
 * aba.c: the accelerations of a tree of bodies by the articulated-body recursion.
 *
 * Requires: a Model, planar or 3-D (its bodies' coordinates as the model wrote them).  Produces,
 * when the bodies form a tree the recursion serves, qdd = M^-1 F as expressions of q, qd, p, u
 * whose size grows as the number of bodies (Featherstone's articulated-body algorithm, emitted
 * flat), with a pivot per coordinate; otherwise nothing, and accel keeps the L D L' solve.
 *
 * A body's velocity is v = (xd, yd, phid) in the plane and v = (the centre of mass's velocity
 * in the world, the angular velocity in body axes) in space, v = T qd.  The tree is found from
 * the expressions alone: a body's parent is the body whose coordinates (the columns of T that
 * are not zero) are the largest proper subset of its own (the ground for none), and its joint
 * the coordinates left over (none: a body welded to its parent; up to the body's freedoms: a
 * universal joint, a ball, a free body).  The recursion needs
 *     v_b = X_b v_p + S_b qd_joint,
 * the parent's velocity carried over rigidly: in the plane X = I + w e3', w = (-(y_b - y_p) +
 * K_x, x_b - x_p + K_y, K_phi), K a multiple of the parent's angular rate read off a column
 * where that rate is a constant multiple of a coordinate's (absolute angles: the joint's rate is
 * qd_j - phid_p); in space X = [I, -[r]x R_p; 0, R_b' R_p], r = pos_b - pos_p.  T_b - X_b T_p
 * must vanish on every column of the parent: by the canonical form, or in the structured form
 * by exact arithmetic modulo a prime (identity.c), all at once.  A model that fails (a closed
 * loop's coordinates, a coordinate two branches share) is left to the dense solve.  With D_b
 * the body's mass and inertia, f_b its applied forces (and, in space, R' tau - w x I w), g_b the
 * convective accelerations (qdd = 0), c_b = g_b - X_b g_p and Q the generalized forces of the
 * force lines and the potential, from the leaves in:
 *     I_b = D_b + sum_c X_c' Ia_c X_c,  B_b = f_b + sum_c X_c' (Ba_c - Ia_c c_c),
 *     U = I_b S, S' U = L diag(delta) L' (the pivots delta), e = Q_joint + S' B_b,
 *     W = U L^-T,  Ia_b = I_b - W diag(delta)^-1 W',  Ba_b = B_b - W diag(delta)^-1 L^-1 e;
 * then from the root out: z = X_b a_p + c_b, qdd_joint = (S' U)^-1 (e - U' z), a_b = z +
 * S qdd_joint.  That is the Gauss elimination of M qdd = F along the tree, so qdd is the dense
 * solve's up to rounding; the pipeline checks it against M and F before it is used.  Sums are
 * kept whole (ex_raw) so that each ancestor refers to its children's quantities instead of
 * copying their terms.
 *
 * Breaks nothing: new nodes only; scratch memory is released.
 */
#include "eomgen.h"

#include <string.h>

#define DMAX 6     /* a body's velocity: (xd, yd, phid) in the plane, (v, w) in space */

typedef struct {
	Node *m[DMAX * DMAX];   /* row-major, stride DMAX */
} Mat;

typedef struct {
	Node *v[DMAX];
} Vec;

/* Sums that keep their arguments whole (ex_raw): the recursion's quantities are sums of a
 * child's and its own, and the constructors' flattening would copy every descendant's terms
 * into each ancestor, the square of the number of bodies. */
static Node *rsum(Node **t, int n)
{
	Node *a[DMAX + 2];
	int k = 0;
	for (int i = 0; i < n; i++)
		if (!ex_is_zero(t[i]))
			a[k++] = t[i];
	return k == 0 ? ex_int(0) : k == 1 ? a[0] : ex_raw(EX_ADD, 0, a, k);
}

static Node *radd(Node *a, Node *b)
{
	return rsum((Node *[]){a, b}, 2);
}

static Node *rneg(Node *a)
{
	if (a->kind == EX_NUM)
		return ex_num(rat_neg(a->num));
	return ex_raw(EX_MUL, 0, (Node *[]){ex_int(-1), a}, 2);
}

static Node *rsub(Node *a, Node *b)
{
	return ex_is_zero(b) ? a : radd(a, rneg(b));
}

static Node *rmul(Node *a, Node *b)
{
	if (ex_is_zero(a) || ex_is_zero(b))
		return ex_int(0);
	if (ex_is_num(a, 1))
		return b;
	if (ex_is_num(b, 1))
		return a;
	if (a->kind == EX_NUM && b->kind == EX_NUM)
		return ex_num(rat_mul(a->num, b->num));
	return ex_raw(EX_MUL, 0, (Node *[]){a, b}, 2);
}

static Node *dot(const Node *const *a, const Node *const *b, int d, int stride)
{
	Node *t[DMAX];
	for (int i = 0; i < d; i++)
		t[i] = rmul((Node *)a[i * stride], (Node *)b[i]);
	return rsum(t, d);
}

static Vec mat_vec(const Mat *a, const Vec *x, int d)
{
	Vec r;
	for (int i = 0; i < d; i++)
		r.v[i] = dot((const Node *const *)&a->m[DMAX * i], (const Node *const *)x->v, d, 1);
	return r;
}

/* a' x */
static Vec matt_vec(const Mat *a, const Vec *x, int d)
{
	Vec r;
	for (int i = 0; i < d; i++)
		r.v[i] = dot((const Node *const *)&a->m[i], (const Node *const *)x->v, d, DMAX);
	return r;
}

/* X' A X */
static Mat congruence(const Mat *x, const Mat *a, int d)
{
	Mat ax, r;
	for (int j = 0; j < d; j++) {
		Vec col, c;
		for (int i = 0; i < d; i++)
			col.v[i] = x->m[DMAX * i + j];
		c = mat_vec(a, &col, d);
		for (int i = 0; i < d; i++)
			ax.m[DMAX * i + j] = c.v[i];
	}
	for (int j = 0; j < d; j++) {
		Vec col, c;
		for (int i = 0; i < d; i++)
			col.v[i] = ax.m[DMAX * i + j];
		c = matt_vec(x, &col, d);
		for (int i = 0; i < d; i++)
			r.m[DMAX * i + j] = c.v[i];
	}
	return r;
}

typedef struct {
	int parent;             /* body index, -1: the ground */
	int nj;                 /* its joint's coordinates (0: welded to its parent) */
	int joint[DMAX];
	int ndeps;
	char *deps;             /* nq flags */
	Node **T;               /* d x nq: the velocity's Jacobian, d(v)/d(qd) */
	Node *g[DMAX];          /* the convective acceleration (qdd = 0) */
	Node *pos[3];           /* x, y, phi in the plane; the centre of mass in space */
	Node *const *R;         /* space: world from body, NULL for a point mass */
	Mat X, D;
	Vec s[DMAX];            /* the joint's columns of T */
	Vec c, f;
	Node *Q[DMAX];
	Mat I;                  /* articulated inertia, then Ia */
	Vec B;                  /* bias force, then Ba */
	Vec U[DMAX];            /* I s */
	Node *L[DMAX * DMAX], *delta[DMAX];     /* s' I s = L diag(delta) L' */
	Vec W[DMAX];            /* U L^-T */
	Node *e[DMAX];          /* Q + s' B */
	Vec a;
} Link;

/* The body's parent and joint from the coordinates the bodies depend on; 0 when they do not
 * make a tree (two branches share a coordinate, or a coordinate moves no body). */
static int tree(Link *l, int nb, int n, int d, int *order)
{
	for (int b = 0; b < nb; b++) {
		int best = -1;
		for (int c = 0; c < nb; c++) {
			if (c == b || l[c].ndeps > l[b].ndeps || (l[c].ndeps == l[b].ndeps && c > b))
				continue;
			int sub = 1;
			for (int k = 0; k < n && sub; k++)
				sub = !l[c].deps[k] || l[b].deps[k];
			if (!sub)
				continue;
			if (best < 0 || l[c].ndeps > l[best].ndeps) {
				best = c;
			} else if (l[c].ndeps == l[best].ndeps) {
				if (memcmp(l[c].deps, l[best].deps, (size_t)n))
					return 0;           /* two branches: not a tree */
				best = c > best ? c : best;
			}
		}
		l[b].parent = best;
		l[b].nj = 0;
		for (int k = 0; k < n; k++)
			if (l[b].deps[k] && (best < 0 || !l[best].deps[k])) {
				if (l[b].nj == d)
					return 0;           /* more coordinates than the body has freedoms */
				l[b].joint[l[b].nj++] = k;
			}
	}
	/* every coordinate the joint of one body */
	for (int k = 0; k < n; k++) {
		int owners = 0;
		for (int b = 0; b < nb; b++)
			for (int a = 0; a < l[b].nj; a++)
				owners += l[b].joint[a] == k;
		if (owners != 1)
			return 0;
	}
	/* parents first: fewer dependencies, then the lower index */
	for (int b = 0; b < nb; b++)
		order[b] = b;
	for (int i = 1; i < nb; i++)
		for (int j = i; j > 0; j--) {
			const Link *x = &l[order[j - 1]], *y = &l[order[j]];
			if (x->ndeps < y->ndeps || (x->ndeps == y->ndeps && order[j - 1] < order[j]))
				break;
			int t = order[j];
			order[j] = order[j - 1];
			order[j - 1] = t;
		}
	return 1;
}

static Node *convective(Node *e)
{
	return diff_time(diff_time(e));
}

/* The residuals T_b - X T_p that must vanish, collected over all bodies and tested at once. */
typedef struct {
	Node **e;
	int n, cap;
} Residuals;

static void must_vanish(Residuals *r, Node *e)
{
	if (ex_is_zero(e))
		return;
	if (r->n == r->cap) {
		int ncap = r->cap ? 2 * r->cap : 64;
		r->e = scratch_grow(r->e, sizeof *r->e * (size_t)r->cap, sizeof *r->e * (size_t)ncap);
		r->cap = ncap;
	}
	r->e[r->n++] = e;
}

/* Do they all vanish identically: by the canonical form, or in the structured form (whose
 * rotations would expand exponentially) by exact arithmetic modulo a prime at random points,
 * all in one pass. */
static int all_vanish(const Residuals *r)
{
	if (!canon_structured()) {
		for (int i = 0; i < r->n; i++)
			if (!ex_is_zero(canon_exact(r->e[i])))
				return 0;
		return 1;
	}
	if (!r->n)
		return 1;
	Node **zero = scratch_alloc(sizeof *zero * (size_t)r->n);
	signed char *v = scratch_alloc((size_t)r->n);
	for (int i = 0; i < r->n; i++)
		zero[i] = ex_int(0);
	ident_compare(r->e, zero, r->n, v);
	for (int i = 0; i < r->n; i++)
		if (v[i] != 1)
			return 0;
	return 1;
}

/* X of v_b = X v_p + s qd_j, and into res what must vanish for every column of the parent's
 * Jacobian if the body is carried so.  In the plane X = I + w e3', w = (-(y_b - y_p) + K_x, x_b - x_p + K_y,
 * K_phi): the rigid carry-over plus K times the parent's angular rate, K read off a column
 * where that rate is a constant multiple of a coordinate's.  In space, with v the centre of
 * mass's velocity in the world and w the angular velocity in body axes,
 * X = [I, -[r]x R_p; 0, R_b' R_p], r = pos_b - pos_p. */
static void carry(const Model *m, Link *l, Link *p, int d, Residuals *res)
{
	int n = m->nq;
	for (int i = 0; i < d * d; i++)
		l->X.m[DMAX * (i / d) + i % d] = ex_int(i / d == i % d);
	if (!p)
		return;
	Node *r[3];
	for (int i = 0; i < 3; i++)
		r[i] = ex_sub(l->pos[i], p->pos[i]);
	if (d == 3) {
		Node *K[3] = {ex_int(0), ex_int(0), ex_int(0)};
		for (int k = 0; k < n; k++) {
			Node *tp = p->T[2 * n + k];
			if (!p->deps[k] || tp->kind != EX_NUM || ex_is_zero(tp))
				continue;
			Node *inv = ex_num(rat_div(rat(1, 1), tp->num));
			K[0] = ex_mul(inv, ex_sub(l->T[k], ex_sub(p->T[k], ex_mul(r[1], tp))));
			K[1] = ex_mul(inv, ex_sub(l->T[n + k], ex_add(p->T[n + k], ex_mul(r[0], tp))));
			K[2] = ex_mul(inv, ex_sub(l->T[2 * n + k], tp));
			break;
		}
		l->X.m[2] = ex_add(ex_neg(r[1]), K[0]);
		l->X.m[DMAX + 2] = ex_add(r[0], K[1]);
		l->X.m[2 * DMAX + 2] = ex_add(ex_int(1), K[2]);
	} else {
		static const int I3[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
		Node *Rp[9], *Rb[9];
		for (int k = 0; k < 9; k++) {
			Rp[k] = p->R ? p->R[k] : ex_int(I3[k]);
			Rb[k] = l->R ? l->R[k] : ex_int(I3[k]);
		}
		/* -[r]x = [0, rz, -ry; -rz, 0, rx; ry, -rx, 0] */
		Node *nx[9] = {ex_int(0), r[2], ex_neg(r[1]), ex_neg(r[2]), ex_int(0), r[0], r[1],
		               ex_neg(r[0]), ex_int(0)};
		for (int i = 0; i < 3; i++)
			for (int j = 0; j < 3; j++) {
				Node *a[3], *b[3];
				for (int k = 0; k < 3; k++) {
					a[k] = ex_mul(nx[3 * i + k], Rp[3 * k + j]);
					b[k] = ex_mul(Rb[3 * k + i], Rp[3 * k + j]);
				}
				l->X.m[DMAX * i + 3 + j] = ex_addv(a, 3);
				l->X.m[DMAX * (3 + i) + 3 + j] = l->R ? ex_addv(b, 3) : ex_int(0);
			}
	}
	for (int k = 0; k < n; k++) {
		if (!p->deps[k])
			continue;
		for (int i = 0; i < d; i++) {
			Node *t[DMAX + 1];
			for (int j = 0; j < d; j++)
				t[j] = ex_mul(l->X.m[DMAX * i + j], p->T[j * n + k]);
			must_vanish(res, ex_sub(l->T[i * n + k], ex_addv(t, d)));
		}
	}
}

/* The velocity of a body, its Jacobian, its convective acceleration, D, f and its position. */
static void body_rows(const Model *m, const Body *bd, Link *l, int d)
{
	int n = m->nq;
	Node *v[DMAX];
	for (int i = 0; i < d * d; i++)
		l->D.m[DMAX * (i / d) + i % d] = ex_int(0);
	if (d == 3) {
		l->pos[0] = bd->x;
		l->pos[1] = bd->y;
		l->pos[2] = bd->phi ? bd->phi : ex_int(0);
		for (int i = 0; i < 3; i++) {
			v[i] = l->pos[i];
			l->g[i] = convective(l->pos[i]);
		}
		l->D.m[0] = l->D.m[DMAX + 1] = bd->mass;
		l->D.m[2 * DMAX + 2] = bd->inertia ? bd->inertia : ex_int(0);
		Node *fx = ex_mul(bd->mass, m->gx), *fy = ex_mul(bd->mass, m->gy);
		l->f = (Vec){{bd->fx ? ex_add(fx, bd->fx) : fx, bd->fy ? ex_add(fy, bd->fy) : fy,
		              bd->tau ? bd->tau : ex_int(0)}};
		l->T = scratch_alloc(sizeof *l->T * (size_t)(3 * n));
		for (int i = 0; i < 3; i++)
			for (int k = 0; k < n; k++)
				l->T[i * n + k] = diff(v[i], m->q[k].sym);
	} else {
		Node *g[3] = {m->gx, m->gy, m->gz}, *f[3] = {bd->fx, bd->fy, bd->fz};
		l->pos[0] = bd->x;
		l->pos[1] = bd->y;
		l->pos[2] = bd->z;
		l->R = bd->R[0] ? bd->R : NULL;
		l->T = scratch_alloc(sizeof *l->T * (size_t)(6 * n));
		for (int i = 0; i < 3; i++) {
			l->g[i] = convective(l->pos[i]);
			l->D.m[DMAX * i + i] = bd->mass;
			Node *fc = ex_mul(bd->mass, g[i]);
			l->f.v[i] = f[i] ? ex_add(fc, f[i]) : fc;
			for (int k = 0; k < n; k++)
				l->T[i * n + k] = diff(l->pos[i], m->q[k].sym);
		}
		Node *w[3] = {ex_int(0), ex_int(0), ex_int(0)}, *I[9], *tb[3] = {0};
		int rigid = bd->I3[0] || bd->tq[0];
		for (int k = 0; k < 9; k++)
			I[k] = ex_int(0);
		if (rigid) {
			lagrange_omega(bd, w);
			if (bd->I3[0])
				lagrange_inertia(bd, I);
			if (bd->tq[0])
				lagrange_torque_body(bd, tb);
		}
		for (int a = 0; a < 3; a++) {
			for (int c = 0; c < 3; c++)
				l->D.m[DMAX * (3 + a) + 3 + c] = I[3 * a + c];
			l->g[3 + a] = rigid ? diff_time(w[a]) : ex_int(0);
			for (int k = 0; k < n; k++)
				l->T[(3 + a) * n + k] = rigid ? diff(w[a], m->qd[k]) : ex_int(0);
		}
		/* R' tau - w x (I w) */
		Node *Iw[3];
		for (int a = 0; a < 3; a++)
			Iw[a] = ex_addv((Node *[]){ex_mul(I[3 * a], w[0]), ex_mul(I[3 * a + 1], w[1]),
			                           ex_mul(I[3 * a + 2], w[2])}, 3);
		for (int a = 0; a < 3; a++) {
			int b1 = (a + 1) % 3, b2 = (a + 2) % 3;
			Node *gyro = ex_sub(ex_mul(w[b1], Iw[b2]), ex_mul(w[b2], Iw[b1]));
			l->f.v[3 + a] = ex_sub(tb[0] ? tb[a] : ex_int(0), gyro);
		}
	}
	l->deps = scratch_alloc((size_t)n);
	for (int k = 0; k < n; k++) {
		int dep = 0;
		for (int i = 0; i < d; i++)
			dep |= !ex_is_zero(l->T[i * n + k]);
		l->deps[k] = (char)dep;
		l->ndeps += dep;
	}
}

int aba_derive(const Model *m, Aba *out)
{
	int n = m->nq, nb = m->nbodies, d = m->dim == 3 ? 6 : 3;
	memset(out, 0, sizeof *out);
	if (nb == 0 || n == 0)
		return 0;
	size_t top = scratch_mark();
	Link *l = scratch_alloc(sizeof *l * (size_t)nb);
	memset(l, 0, sizeof *l * (size_t)nb);
	int *order = scratch_alloc(sizeof *order * (size_t)nb);
	for (int b = 0; b < nb; b++) {
		Loc prev = ctx_enter(m->bodies[b].loc);
		body_rows(m, &m->bodies[b], &l[b], d);
		ctx_leave(prev);
	}
	int ok = tree(l, nb, n, d, order);
	Residuals res = {0};
	for (int i = 0; ok && i < nb; i++) {
		int b = order[i];
		carry(m, &l[b], l[b].parent >= 0 ? &l[l[b].parent] : NULL, d, &res);
	}
	if (!ok || !all_vanish(&res)) {
		scratch_release(top);
		return 0;
	}
	for (int b = 0; b < nb; b++) {
		Link *k = &l[b], *p = k->parent >= 0 ? &l[k->parent] : NULL;
		for (int a = 0; a < k->nj; a++) {
			int j = k->joint[a];
			for (int i = 0; i < d; i++)
				k->s[a].v[i] = k->T[i * n + j];
			k->Q[a] = ex_sub(m->force[j], diff(m->potential, m->q[j].sym));
		}
		/* c = g_b - X g_p: where X is 1 on the diagonal, g_b - g_p first, where the sums of a
		 * chain's coordinates cancel */
		for (int i = 0; i < d; i++) {
			if (!p) {
				k->c.v[i] = k->g[i];
				continue;
			}
			Node *t[DMAX + 1];
			int nt = 0;
			Node *diag = k->X.m[DMAX * i + i];
			Node *lead = ex_is_num(diag, 1) ? ex_sub(k->g[i], p->g[i]) : k->g[i];
			for (int j = 0; j < d; j++)
				if (j != i || !ex_is_num(diag, 1))
					t[nt++] = rneg(rmul(k->X.m[DMAX * i + j], p->g[j]));
			k->c.v[i] = radd(lead, rsum(t, nt));
		}
		for (int i = 0; i < d * d; i++)
			k->I.m[DMAX * (i / d) + i % d] = k->D.m[DMAX * (i / d) + i % d];
		k->B = k->f;
	}
	/* from the leaves in */
	for (int i = nb - 1; i >= 0; i--) {
		Link *k = &l[order[i]];
		/* s' I s = L diag(delta) L', W = U L^-T, y = L^-1 e; Ia = I - sum W W' / delta,
		 * Ba = B - sum W y / delta */
		int nj = k->nj;
		Node *y[DMAX];
		for (int a = 0; a < nj; a++) {
			k->U[a] = mat_vec(&k->I, &k->s[a], d);
			k->e[a] = radd(k->Q[a], dot((const Node *const *)k->s[a].v,
			                            (const Node *const *)k->B.v, d, 1));
		}
		for (int a = 0; a < nj; a++) {
			for (int b = 0; b < a; b++) {
				Node *t = dot((const Node *const *)k->s[a].v, (const Node *const *)k->U[b].v, d, 1);
				for (int c = 0; c < b; c++)
					t = rsub(t, rmul(rmul(k->L[DMAX * a + c], k->L[DMAX * b + c]), k->delta[c]));
				k->L[DMAX * a + b] = rmul(t, ex_pow(k->delta[b], ex_int(-1)));
			}
			Node *t = dot((const Node *const *)k->s[a].v, (const Node *const *)k->U[a].v, d, 1);
			for (int c = 0; c < a; c++)
				t = rsub(t, rmul(rmul(k->L[DMAX * a + c], k->L[DMAX * a + c]), k->delta[c]));
			k->delta[a] = t;
			k->W[a] = k->U[a];
			y[a] = k->e[a];
			for (int c = 0; c < a; c++) {
				for (int r = 0; r < d; r++)
					k->W[a].v[r] = rsub(k->W[a].v[r], rmul(k->L[DMAX * a + c], k->W[c].v[r]));
				y[a] = rsub(y[a], rmul(k->L[DMAX * a + c], y[c]));
			}
		}
		for (int a = 0; a < nj; a++) {
			Node *inv = ex_pow(k->delta[a], ex_int(-1));
			Vec wi;
			for (int r = 0; r < d; r++)
				wi.v[r] = rmul(k->W[a].v[r], inv);
			for (int r = 0; r < d; r++) {
				for (int c = 0; c < d; c++)
					k->I.m[DMAX * r + c] = rsub(k->I.m[DMAX * r + c], rmul(wi.v[r], k->W[a].v[c]));
				k->B.v[r] = rsub(k->B.v[r], rmul(wi.v[r], y[a]));
			}
		}
		if (k->parent < 0)
			continue;
		Link *p = &l[k->parent];
		Mat C = congruence(&k->X, &k->I, d);
		Vec ic = mat_vec(&k->I, &k->c, d), bc;
		for (int r = 0; r < d; r++)
			bc.v[r] = rsub(k->B.v[r], ic.v[r]);
		Vec E = matt_vec(&k->X, &bc, d);
		for (int r = 0; r < d; r++) {
			for (int c = 0; c < d; c++)
				p->I.m[DMAX * r + c] = radd(p->I.m[DMAX * r + c], C.m[DMAX * r + c]);
			p->B.v[r] = radd(p->B.v[r], E.v[r]);
		}
	}
	/* from the root out */
	out->qdd = arena_alloc(sizeof *out->qdd * (size_t)n);
	out->pivot = arena_alloc(sizeof *out->pivot * (size_t)n);
	for (int i = 0; i < nb; i++) {
		Link *k = &l[order[i]];
		Vec z = k->c;
		if (k->parent >= 0) {
			Vec xa = mat_vec(&k->X, &l[k->parent].a, d);
			for (int r = 0; r < d; r++)
				z.v[r] = radd(xa.v[r], k->c.v[r]);
		}
		/* u = (L diag(delta) L')^-1 (e - U' z), a = z + sum s u */
		int nj = k->nj;
		Node *t[DMAX], *u[DMAX];
		for (int a = 0; a < nj; a++) {
			t[a] = rsub(k->e[a], dot((const Node *const *)k->U[a].v, (const Node *const *)z.v, d, 1));
			for (int c = 0; c < a; c++)
				t[a] = rsub(t[a], rmul(k->L[DMAX * a + c], t[c]));
		}
		for (int a = nj - 1; a >= 0; a--) {
			u[a] = rmul(t[a], ex_pow(k->delta[a], ex_int(-1)));
			for (int c = a + 1; c < nj; c++)
				u[a] = rsub(u[a], rmul(k->L[DMAX * c + a], u[c]));
		}
		k->a = z;
		for (int a = 0; a < nj; a++) {
			out->qdd[k->joint[a]] = u[a];
			out->pivot[k->joint[a]] = k->delta[a];
			for (int r = 0; r < d; r++)
				k->a.v[r] = radd(k->a.v[r], rmul(k->s[a].v[r], u[a]));
		}
	}
	out->n = n;
	scratch_release(top);
	return 1;
}
