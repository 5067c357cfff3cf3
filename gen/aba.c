/*
 * aba.c: the accelerations of a planar tree of bodies by the articulated-body recursion.
 *
 * Requires: a planar Model (its bodies' x, y, phi as the model wrote them).  Produces, when the
 * bodies form a tree the recursion serves, qdd = M^-1 F as expressions of q, qd, p, u whose
 * size grows as the number of bodies (Featherstone's articulated-body algorithm, emitted flat),
 * with the pivot of each coordinate; otherwise nothing, and accel keeps the L D L' solve.
 *
 * The tree is found from the expressions alone.  Each body's velocity v = (xd, yd, phid) = T q̇
 * (T = d(x, y, phi)/dq); its parent is the body whose coordinates it depends on are the largest
 * proper subset of its own (the ground for none), and its joint the one coordinate left over, or
 * none (a body welded to its parent).  The recursion needs
 *     v_b = X_b v_p + s_b qd_j,   X_b = I + w_b e3',
 * the parent's velocity carried over by a rigid offset (x_b - x_p, y_b - y_p) turning with the
 * parent, plus a multiple K of the parent's angular rate (absolute angles: the joint's rate is
 * qd_j - phid_p).  K is read off one column of T and the identity is checked for every column
 * in canonical form; any body that fails it (a closed loop, a coordinate shared by two
 * branches, a joint of two coordinates) leaves the model to the dense solve.  With D_b =
 * diag(m, m, I), f_b = (m gx + fx, m gy + fy, tau), the convective accelerations g (the
 * coordinates' second derivative with qdd = 0) and Q_j the generalized force of the force
 * lines and the potential, from the leaves in:
 *     I_b = D_b + sum_c X_c' Ia_c X_c,  B_b = f_b + sum_c X_c' (Ba_c - Ia_c c_c),
 *     c_b = g_b - X_b g_p,  U = I_b s,  d = s' U (the pivot),  e = Q_j + s' B_b,
 *     Ia_b = I_b - U U' / d,  Ba_b = B_b - U e / d;
 * then from the root out: z = X_b a_p + c_b, qdd_j = (e - U' z) / d, a_b = z + s qdd_j.
 * That is the Gauss elimination of M qdd = F along the tree, so qdd is the dense solve's up to
 * rounding; the pipeline checks it against M and F before it is used.
 *
 * Breaks nothing: new nodes only.
 */
#include "eomgen.h"

#include <string.h>

typedef struct {
	Node *m[9];
} Mat;

typedef struct {
	Node *v[3];
} Vec;

/* Sums that keep their arguments whole (ex_raw): the recursion's quantities are sums of a
 * child's and its own, and the constructors' flattening would copy every descendant's terms
 * into each ancestor, the square of the number of bodies. */
static Node *rsum(Node **t, int n)
{
	Node *a[4];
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
	return ex_raw(EX_MUL, 0, (Node *[]){a, b}, 2);
}

static Node *dot3(const Vec *a, const Vec *b)
{
	return rsum((Node *[]){rmul(a->v[0], b->v[0]), rmul(a->v[1], b->v[1]),
	                       rmul(a->v[2], b->v[2])}, 3);
}

static Vec mat_vec(const Mat *a, const Vec *x)
{
	Vec r;
	for (int i = 0; i < 3; i++)
		r.v[i] = rsum((Node *[]){rmul(a->m[3 * i], x->v[0]), rmul(a->m[3 * i + 1], x->v[1]),
		                         rmul(a->m[3 * i + 2], x->v[2])}, 3);
	return r;
}

/* X = I + w e3': X v = v + w v_3 and X' v = v + e3 (w . v). */
static Vec x_times(const Vec *w, const Vec *v)
{
	Vec r;
	for (int i = 0; i < 3; i++)
		r.v[i] = radd(v->v[i], rmul(w->v[i], v->v[2]));
	return r;
}

static Vec xt_times(const Vec *w, const Vec *v)
{
	Vec r = *v;
	r.v[2] = radd(v->v[2], dot3(w, v));
	return r;
}

/* X' A X for symmetric A: A X (its third column plus A w), then X' of each column. */
static Mat congruence(const Vec *w, const Mat *a)
{
	Mat ax, r;
	Vec aw = mat_vec(a, w);
	for (int i = 0; i < 3; i++) {
		ax.m[3 * i] = a->m[3 * i];
		ax.m[3 * i + 1] = a->m[3 * i + 1];
		ax.m[3 * i + 2] = radd(a->m[3 * i + 2], aw.v[i]);
	}
	for (int j = 0; j < 3; j++) {
		Vec col = {{ax.m[j], ax.m[3 + j], ax.m[6 + j]}};
		Vec c = xt_times(w, &col);
		for (int i = 0; i < 3; i++)
			r.m[3 * i + j] = c.v[i];
	}
	return r;
}

typedef struct {
	int parent;             /* body index, -1: the ground */
	int joint;              /* its coordinate, -1: welded to its parent */
	int ndeps;
	char *deps;             /* nq flags */
	Node *pose[3];          /* x, y, phi (0 for a point mass) */
	Node **T;               /* 3 x nq */
	Vec w, s, c, f;
	Node *D[3];
	Node *Q;
	Mat I;                  /* articulated inertia, then Ia */
	Vec B;                  /* bias force, then Ba */
	Vec U;
	Node *d, *e;
	Vec a;
} Link;

/* The body's parent and joint from the coordinates the bodies depend on; 0 when they do not
 * make a tree with one coordinate or none per joint. */
static int tree(Link *l, int nb, int n, int *order)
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
		l[b].joint = -1;
		int own = 0;
		for (int k = 0; k < n; k++)
			if (l[b].deps[k] && (best < 0 || !l[best].deps[k])) {
				l[b].joint = k;
				own++;
			}
		if (own > 1)
			return 0;
	}
	/* every coordinate the joint of one body */
	for (int k = 0; k < n; k++) {
		int owners = 0;
		for (int b = 0; b < nb; b++)
			owners += l[b].joint == k;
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

/* w of X_b = I + w e3' from the parent's Jacobian; 0 when no such X carries every column. */
static int carry(const Model *m, Link *l, Link *p)
{
	int n = m->nq;
	Node *zero3[3] = {ex_int(0), ex_int(0), ex_int(0)};
	Node *const *pp = p ? p->pose : zero3;
	Node *dx = ex_sub(l->pose[0], pp[0]), *dy = ex_sub(l->pose[1], pp[1]);
	Node *K[3] = {ex_int(0), ex_int(0), ex_int(0)};
	if (p) {
		/* K from a column where the parent turns at a constant rate per coordinate rate */
		for (int k = 0; k < n; k++) {
			Node *tp = p->T[2 * n + k];
			if (!p->deps[k] || tp->kind != EX_NUM || ex_is_zero(tp))
				continue;
			Node *inv = ex_num(rat_div(rat(1, 1), tp->num));
			K[0] = ex_mul(inv, ex_sub(l->T[k], ex_sub(p->T[k], ex_mul(dy, tp))));
			K[1] = ex_mul(inv, ex_sub(l->T[n + k], ex_add(p->T[n + k], ex_mul(dx, tp))));
			K[2] = ex_mul(inv, ex_sub(l->T[2 * n + k], tp));
			break;
		}
		for (int k = 0; k < n; k++) {
			if (!p->deps[k])
				continue;
			Node *tx = p->T[k], *ty = p->T[n + k], *tp = p->T[2 * n + k];
			Node *r[3] = {
				ex_sub(l->T[k], ex_addv((Node *[]){tx, ex_neg(ex_mul(dy, tp)), ex_mul(K[0], tp)}, 3)),
				ex_sub(l->T[n + k], ex_addv((Node *[]){ty, ex_mul(dx, tp), ex_mul(K[1], tp)}, 3)),
				ex_sub(l->T[2 * n + k], ex_add(tp, ex_mul(K[2], tp))),
			};
			for (int i = 0; i < 3; i++)
				if (!ex_is_zero(canon_exact(r[i])))
					return 0;
		}
	}
	l->w = (Vec){{ex_add(ex_neg(dy), K[0]), ex_add(dx, K[1]), K[2]}};
	return 1;
}

int aba_derive(const Model *m, Aba *out)
{
	int n = m->nq, nb = m->nbodies;
	memset(out, 0, sizeof *out);
	if (m->dim == 3 || nb == 0 || n == 0)
		return 0;
	size_t top = scratch_mark();
	Link *l = scratch_alloc(sizeof *l * (size_t)nb);
	memset(l, 0, sizeof *l * (size_t)nb);
	int *order = scratch_alloc(sizeof *order * (size_t)nb);
	for (int b = 0; b < nb; b++) {
		const Body *bd = &m->bodies[b];
		l[b].pose[0] = bd->x;
		l[b].pose[1] = bd->y;
		l[b].pose[2] = bd->phi ? bd->phi : ex_int(0);
		l[b].T = scratch_alloc(sizeof *l[b].T * (size_t)(3 * n));
		l[b].deps = scratch_alloc((size_t)n);
		for (int k = 0; k < n; k++) {
			int dep = 0;
			for (int i = 0; i < 3; i++) {
				l[b].T[i * n + k] = diff(l[b].pose[i], m->q[k].sym);
				dep |= !ex_is_zero(l[b].T[i * n + k]);
			}
			l[b].deps[k] = (char)dep;
			l[b].ndeps += dep;
		}
	}
	int ok = tree(l, nb, n, order);
	for (int i = 0; ok && i < nb; i++) {
		int b = order[i];
		ok = carry(m, &l[b], l[b].parent >= 0 ? &l[l[b].parent] : NULL);
	}
	if (!ok) {
		scratch_release(top);
		return 0;
	}
	/* the inputs of the recursion, per body */
	for (int b = 0; b < nb; b++) {
		const Body *bd = &m->bodies[b];
		Link *k = &l[b];
		Loc prev = ctx_enter(bd->loc);
		k->D[0] = k->D[1] = bd->mass;
		k->D[2] = bd->inertia ? bd->inertia : ex_int(0);
		Node *fx = ex_mul(bd->mass, m->gx), *fy = ex_mul(bd->mass, m->gy);
		k->f = (Vec){{bd->fx ? ex_add(fx, bd->fx) : fx, bd->fy ? ex_add(fy, bd->fy) : fy,
		              bd->tau ? bd->tau : ex_int(0)}};
		if (k->joint >= 0) {
			int j = k->joint;
			k->s = (Vec){{k->T[j], k->T[n + j], k->T[2 * n + j]}};
			k->Q = ex_sub(m->force[j], diff(m->potential, m->q[j].sym));
		}
		ctx_leave(prev);
	}
	for (int b = 0; b < nb; b++) {
		Link *k = &l[b], *p = k->parent >= 0 ? &l[k->parent] : NULL;
		Vec g, gp = {{ex_int(0), ex_int(0), ex_int(0)}};
		for (int i = 0; i < 3; i++) {
			g.v[i] = convective(k->pose[i]);
			if (p)
				gp.v[i] = convective(p->pose[i]);
		}
		/* c = g_b - X g_p = (g_b - g_p) - w gp_3: the difference first, where sums cancel */
		for (int i = 0; i < 3; i++)
			k->c.v[i] = ex_sub(ex_sub(g.v[i], gp.v[i]), ex_mul(k->w.v[i], gp.v[2]));
		for (int i = 0; i < 9; i++)
			k->I.m[i] = i % 4 == 0 ? k->D[i / 4] : ex_int(0);
		k->B = k->f;
	}
	/* from the leaves in */
	for (int i = nb - 1; i >= 0; i--) {
		Link *k = &l[order[i]];
		if (k->joint >= 0) {
			k->U = mat_vec(&k->I, &k->s);
			k->d = dot3(&k->s, &k->U);
			k->e = radd(k->Q, dot3(&k->s, &k->B));
			Node *inv = ex_pow(k->d, ex_int(-1));
			Vec ui;
			for (int r = 0; r < 3; r++)
				ui.v[r] = rmul(k->U.v[r], inv);
			for (int r = 0; r < 3; r++) {
				for (int c = 0; c < 3; c++)
					k->I.m[3 * r + c] = rsub(k->I.m[3 * r + c], rmul(ui.v[r], k->U.v[c]));
				k->B.v[r] = rsub(k->B.v[r], rmul(ui.v[r], k->e));
			}
		}
		if (k->parent < 0)
			continue;
		Link *p = &l[k->parent];
		Mat C = congruence(&k->w, &k->I);
		Vec ic = mat_vec(&k->I, &k->c), bc;
		for (int r = 0; r < 3; r++)
			bc.v[r] = rsub(k->B.v[r], ic.v[r]);
		Vec E = xt_times(&k->w, &bc);
		for (int r = 0; r < 9; r++)
			p->I.m[r] = radd(p->I.m[r], C.m[r]);
		for (int r = 0; r < 3; r++)
			p->B.v[r] = radd(p->B.v[r], E.v[r]);
	}
	/* from the root out */
	out->qdd = arena_alloc(sizeof *out->qdd * (size_t)n);
	out->pivot = arena_alloc(sizeof *out->pivot * (size_t)n);
	for (int i = 0; i < nb; i++) {
		Link *k = &l[order[i]];
		Vec z = k->c;
		if (k->parent >= 0) {
			Vec xa = x_times(&k->w, &l[k->parent].a);
			for (int r = 0; r < 3; r++)
				z.v[r] = radd(xa.v[r], k->c.v[r]);
		}
		k->a = z;
		if (k->joint < 0)
			continue;
		Node *qdd = rmul(rsub(k->e, dot3(&k->U, &z)), ex_pow(k->d, ex_int(-1)));
		out->qdd[k->joint] = qdd;
		out->pivot[k->joint] = k->d;
		for (int r = 0; r < 3; r++)
			k->a.v[r] = radd(z.v[r], rmul(k->s.v[r], qdd));
	}
	out->n = n;
	scratch_release(top);
	return 1;
}
