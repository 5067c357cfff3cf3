/*
 * diff.c: symbolic differentiation on the DAG.
 *
 * diff(e, s) is the partial derivative of e with respect to symbol s; diff_time(e) is the
 * derivative along the motion with velocities held fixed, sum_k de/dq_k qd_k: for a velocity-free
 * e that is de/dt, and for the momenta of Lagrange's equations it is (d2T/dqd dq) qd.  Results
 * are memoised per (node, variable), so differentiating a shared DAG costs its size, not the
 * size of its tree, and a subgraph whose symbol bits (Node.syms) rule the variable out is not
 * visited at all.
 *
 * diff_gradient(e, syms) is every partial derivative of e at once, by the reverse mode: one sweep
 * from e down to the symbols accumulates each node's adjoint (de/dnode) from its parents', so the
 * gradient costs a small multiple of e's own size however many symbols there are, where n calls
 * of diff would cost n times that (Lagrange's dT/dq of a long spatial chain).  diff_vjp(roots,
 * seeds) is the same sweep started from several roots with the given adjoints: sum_r seed_r
 * de_r/ds for every s at once, the seeds held constant (J' f of the TMT method's forces).
 *
 * Requires: nodes of the DAG (expr.c).  Produces: derivative nodes, unsimplified beyond what the
 * constructors do.  Breaks nothing; diff_reset (called by the pipeline) empties the memo.
 */
#include "eomgen.h"

#include <assert.h>
#include <stdlib.h>
#include <string.h>

#define TIME (-1)

static Map memo;     /* (node id, variable) to the derivative */

static uint64_t memo_key(const Node *e, int var)
{
	return (uint64_t)e->id << 32 | (uint32_t)(var - TIME);
}

static Node *d(Node *e, int var);

/* The derivative of fn(a) or fn(a, b), given da and db (db NULL for one argument).
 *   d|a| = sign(a) da, d sign(a) = 0: a step's derivative is zero wherever it exists, and the
 *   impulse at 0 is not a function (the reader refuses sign where that impulse would be a force:
 *   in body coordinates, the potential and dot()).
 *   d min(a, b) = (da + db)/2 - sign(a - b) (da - db)/2, d max likewise with +: min = (a + b)/2 -
 *   |a - b|/2; at a = b they take the mean of the one-sided derivatives.
 *   d atan2(y, x) = (x dy - y dx)/(x^2 + y^2). */
static Node *chain(Node *e, Node *da, Node *db)
{
	Node *a = e->args[0], *b = e->nargs == 2 ? e->args[1] : NULL;
	Node *outer = NULL;
	switch ((FnKind)e->op) {  /* ORDER FnKind */
	case FN_SIN: outer = ex_fn(FN_COS, a); break;
	case FN_COS: outer = ex_neg(ex_fn(FN_SIN, a)); break;
	case FN_TAN: outer = ex_add(ex_int(1), ex_powi(e, 2)); break;
	case FN_EXP: outer = e; break;
	case FN_LOG: outer = ex_powi(a, -1); break;
	case FN_SQRT: outer = ex_div(ex_num(rat(1, 2)), e); break;
	case FN_ABS: outer = ex_fn(FN_SIGN, a); break;
	case FN_SIGN: return ex_int(0);
	case FN_MIN:
	case FN_MAX: {
		Node *half = ex_num(rat(e->op == FN_MIN ? -1 : 1, 2));
		Node *mean = ex_mul(ex_num(rat(1, 2)), ex_add(da, db));
		Node *s = ex_fn(FN_SIGN, ex_sub(a, b));
		return ex_add(mean, ex_mul(ex_mul(half, s), ex_sub(da, db)));
	}
	case FN_ATAN2: {
		Node *num = ex_sub(ex_mul(b, da), ex_mul(a, db));
		return ex_div(num, ex_add(ex_powi(a, 2), ex_powi(b, 2)));
	}
	case FN_COUNT: assert(0);
	}
	return ex_mul(outer, da);
}

static Node *d_leaf(Node *e, int var)
{
	if (var != TIME)
		return ex_int(e->op == var);
	Symbol *s = ex_sym_info(e->op);
	return s->cls == SYM_Q ? ex_sym(s->vel) : ex_int(0);
}

static Node *d_uncached(Node *e, int var)
{
	switch (e->kind) {
	case EX_NUM:
		return ex_int(0);
	case EX_SYM:
		return d_leaf(e, var);
	case EX_ADD: {
		Node *buf[64];
		size_t top = scratch_mark();
		Node **t = e->nargs > 64 ? scratch_alloc((size_t)e->nargs * sizeof *t) : buf;
		for (int i = 0; i < e->nargs; i++)
			t[i] = d(e->args[i], var);
		Node *r = ex_addv(t, e->nargs);
		scratch_release(top);
		return r;
	}
	case EX_MUL: {
		int n = e->nargs;
		Node *buf[64], *fbuf[64];
		size_t top = scratch_mark();
		Node **t = n > 64 ? scratch_alloc((size_t)n * sizeof *t) : buf;
		Node **f = n > 64 ? scratch_alloc((size_t)n * sizeof *f) : fbuf;
		int nt = 0;
		for (int i = 0; i < n; i++) {
			Node *di = d(e->args[i], var);
			if (ex_is_zero(di))
				continue;
			for (int k = 0; k < n; k++)
				f[k] = k == i ? di : e->args[k];
			t[nt++] = ex_mulv(f, n);
		}
		Node *r = ex_addv(t, nt);
		scratch_release(top);
		return r;
	}
	case EX_POW: {
		Node *b = e->args[0], *x = e->args[1];
		Node *db = d(b, var), *dx = d(x, var);
		Node *r = ex_int(0);
		if (!ex_is_zero(db))
			r = ex_mul(ex_mul(x, ex_pow(b, ex_sub(x, ex_int(1)))), db);
		if (!ex_is_zero(dx))
			r = ex_add(r, ex_mul(ex_mul(e, ex_fn(FN_LOG, b)), dx));
		return r;
	}
	case EX_FN: {
		Node *da = d(e->args[0], var);
		if (e->nargs == 2) {
			Node *db = d(e->args[1], var);
			return ex_is_zero(da) && ex_is_zero(db) ? da : chain(e, da, db);
		}
		return ex_is_zero(da) ? da : chain(e, da, NULL);
	}
	}
	assert(0);
	return NULL;
}

static Node *d(Node *e, int var)
{
	/* no coordinate (along the motion), or not the variable: nothing to visit */
	if (e->kind == EX_NUM || !(e->syms & (var == TIME ? EX_SYMS_Q : ex_sym_bit(var))))
		return ex_int(0);
	Node *r = map_get(&memo, memo_key(e, var));
	if (!r) {
		r = d_uncached(e, var);
		map_put(&memo, memo_key(e, var), r);
	}
	return r;
}

Node *diff(Node *e, int sym)
{
	assert(sym >= 0);
	return d(e, sym);
}

Node *diff_time(Node *e)
{
	return d(e, TIME);
}

/* ---- the gradient by the reverse mode ---- */

typedef struct Contrib Contrib;
struct Contrib {
	Node *v;
	Contrib *next;
};

typedef struct {
	Node **order;           /* the nodes to visit, by decreasing id (parents before arguments) */
	int n, cap;
	int32_t *at;            /* node id -> index in order + 1, 0 when not visited */
	Contrib **adj;          /* per index: the terms of the node's adjoint */
	uint64_t mask;
	int keep;               /* adjoints that are sums of sums kept nested (diff_vjp) */
} Sweep;

/* The sweeps' node index, all zeros between sweeps: each sweep clears the entries it set, so
 * that a sweep costs the nodes it visits, not the whole DAG (a large model's Jacobians take a
 * sweep per row).  An error inside a sweep leaves entries set; diff_reset, which the engine
 * calls before the next model, frees it. */
static int32_t *index_of;
static uint32_t index_cap;

static int32_t *sweep_index(uint32_t count)
{
	if (count > index_cap) {
		uint32_t cap = count + count / 2 + 1024;
		int32_t *a = realloc(index_of, sizeof *a * cap);
		if (!a)
			fatal("out of memory (a sweep over %u nodes)", count);
		memset(a + index_cap, 0, sizeof *a * (cap - index_cap));
		index_of = a;
		index_cap = cap;
	}
	return index_of;
}

static void collect_nodes(Sweep *w, Node *e)
{
	if (e->kind == EX_NUM || !(e->syms & w->mask) || w->at[e->id])
		return;
	w->at[e->id] = -1;
	for (int i = 0; i < e->nargs; i++)
		collect_nodes(w, e->args[i]);
	if (w->n == w->cap) {
		int ncap = w->cap ? 2 * w->cap : 256;
		w->order = scratch_grow(w->order, sizeof *w->order * (size_t)w->cap,
		                        sizeof *w->order * (size_t)ncap);
		w->cap = ncap;
	}
	w->order[w->n++] = e;
}

static int by_id_down(const void *a, const void *b)
{
	uint32_t x = (*(Node *const *)a)->id, y = (*(Node *const *)b)->id;
	return x < y ? 1 : x > y ? -1 : 0;
}

static void add_to(Sweep *w, Node *e, Node *v)
{
	if (e->kind == EX_NUM || !(e->syms & w->mask) || ex_is_zero(v))
		return;
	Contrib *c = scratch_alloc(sizeof *c);
	int k = w->at[e->id] - 1;
	c->v = v;
	c->next = w->adj[k];
	w->adj[k] = c;
}

static void sweep(Node *const *roots, Node *const *seeds, int nroots, const int *syms, int n,
                  Node **out, int keep)
{
	size_t top = scratch_mark();
	Sweep w = {.keep = keep};
	for (int j = 0; j < n; j++)
		w.mask |= ex_sym_bit(syms[j]);
	w.at = sweep_index(ex_count());
	for (int r = 0; r < nroots; r++)
		collect_nodes(&w, roots[r]);
	if (w.n)
		qsort(w.order, (size_t)w.n, sizeof *w.order, by_id_down);
	for (int k = 0; k < w.n; k++)
		w.at[w.order[k]->id] = k + 1;
	w.adj = scratch_alloc(sizeof *w.adj * (size_t)(w.n ? w.n : 1));
	Node **adjoint = scratch_alloc(sizeof *adjoint * (size_t)(w.n ? w.n : 1));
	for (int j = 0; j < n; j++)
		out[j] = ex_int(0);
	for (int r = 0; r < nroots; r++)
		add_to(&w, roots[r], seeds[r]);
	for (int k = 0; k < w.n; k++) {
		Node *x = w.order[k];
		int nt = 0;
		for (Contrib *c = w.adj[k]; c; c = c->next)
			nt++;
		if (!nt)
			continue;
		Node **t = scratch_alloc(sizeof *t * (size_t)nt);
		nt = 0;
		for (Contrib *c = w.adj[k]; c; c = c->next)
			t[nt++] = c->v;
		int inner = 0;
		for (int i = 0; w.keep && i < nt; i++)
			inner |= t[i]->kind == EX_ADD;
		Node *A = adjoint[k] = nt == 1 ? t[0] : inner ? ex_raw(EX_ADD, 0, t, nt) : ex_addv(t, nt);
		switch (x->kind) {
		case EX_NUM:
			break;
		case EX_SYM:
			for (int j = 0; j < n; j++)
				if (syms[j] == x->op)
					out[j] = A;
			break;
		case EX_ADD:
			for (int i = 0; i < x->nargs; i++)
				add_to(&w, x->args[i], A);
			break;
		case EX_MUL: {
			Node **f = scratch_alloc(sizeof *f * (size_t)x->nargs);
			for (int i = 0; i < x->nargs; i++) {
				Node *a = x->args[i];
				if (a->kind == EX_NUM || !(a->syms & w.mask))
					continue;
				int nf = 0;
				f[nf++] = A;
				for (int m = 0; m < x->nargs; m++)
					if (m != i)
						f[nf++] = x->args[m];
				add_to(&w, a, ex_mulv(f, nf));
			}
			break;
		}
		case EX_POW: {
			Node *b = x->args[0], *p = x->args[1];
			add_to(&w, b, ex_mulv((Node *[]){A, p, ex_pow(b, ex_sub(p, ex_int(1)))}, 3));
			if (p->syms & w.mask)
				add_to(&w, p, ex_mulv((Node *[]){A, x, ex_fn(FN_LOG, b)}, 3));
			break;
		}
		case EX_FN:
			if (x->nargs == 2) {
				add_to(&w, x->args[0], chain(x, A, ex_int(0)));
				add_to(&w, x->args[1], chain(x, ex_int(0), A));
			} else {
				add_to(&w, x->args[0], chain(x, A, NULL));
			}
			break;
		}
	}
	for (int k = 0; k < w.n; k++)
		w.at[w.order[k]->id] = 0;
	scratch_release(top);
}

void diff_gradient(Node *e, const int *syms, int n, Node **out)
{
	Node *one = ex_int(1);
	sweep(&e, &one, 1, syms, n, out, 0);
}

void diff_vjp(Node *const *roots, Node *const *seeds, int nroots, const int *syms, int n,
              Node **out)
{
	sweep(roots, seeds, nroots, syms, n, out, 1);
}

void diff_reset(void)
{
	map_clear(&memo);
	free(index_of);
	index_of = NULL;
	index_cap = 0;
}
