/*
 * share.c: sums rewritten to share the terms they have in common.
 *
 * Requires: any DAG.  Produces: share_sums, for a set of expressions (the coordinates of a
 * mechanism's bodies), the same values with every common part of two of their sums computed
 * once and nested into the sums that contain it, as  x_5 = ((L1 + L2) + L3) + L4 + h5  for the
 * bodies of a chain whose x were written  L1 + ... + L4 + h5.  A chain's coordinates, written
 * out as sums over the links above each body, are then the prefix sums they stand for, and what
 * is derived from them by a sweep that keeps nested sums (share_time, diff_vjp) costs the order
 * of the number of bodies, not its square.  The nesting is made of ex_raw sums, which the
 * constructors would flatten back: share_time is the derivative along the motion that keeps it.
 * The common parts are found as SymPy's cse finds common arguments of sums: every
 * intersection of two sums that has two terms or more, then each sum covered greedily by the
 * largest parts it contains.
 *
 * Breaks nothing: new nodes only; scratch memory is released.
 */
#include "eomgen.h"

#include <stdlib.h>
#include <string.h>

typedef struct {
	Node **t;       /* the terms, by id */
	int n;
	Node *node;     /* their sum, nested */
} Part;

typedef struct {
	Part *p;
	int n, cap;
} Parts;

static int by_id(const void *a, const void *b)
{
	uint32_t x = (*(Node *const *)a)->id, y = (*(Node *const *)b)->id;
	return (x > y) - (x < y);
}

/* The terms common to a and b (both by id) into out; their count. */
static int intersect(Node **a, int na, Node **b, int nb, Node **out)
{
	int i = 0, j = 0, n = 0;
	while (i < na && j < nb) {
		if (a[i] == b[j]) {
			out[n++] = a[i];
			i++, j++;
		} else if (a[i]->id < b[j]->id) {
			i++;
		} else {
			j++;
		}
	}
	return n;
}

/* Is every term of p among the terms of t that are not yet taken? */
static int covers(const Part *p, Node **t, const char *taken, int n)
{
	int j = 0;
	for (int i = 0; i < p->n; i++) {
		while (j < n && t[j]->id < p->t[i]->id)
			j++;
		if (j == n || t[j] != p->t[i] || taken[j])
			return 0;
		j++;
	}
	return 1;
}

static int find(const Parts *ps, Node **t, int n)
{
	for (int k = 0; k < ps->n; k++)
		if (ps->p[k].n == n && !memcmp(ps->p[k].t, t, sizeof *t * (size_t)n))
			return k;
	return -1;
}

/* The sum of terms t (by id) from the largest known parts it contains, greedily, and the
 * terms left over. */
static Node *cover(const Parts *ps, Node **t, int n)
{
	size_t top = scratch_mark();
	char *taken = scratch_alloc((size_t)n + 1);
	memset(taken, 0, (size_t)n + 1);
	Node **args = scratch_alloc(sizeof *args * (size_t)(n + 1));
	int na = 0, left = n;
	while (left >= 2) {
		const Part *best = NULL;
		for (int k = 0; k < ps->n; k++) {
			const Part *p = &ps->p[k];
			if (p->n >= 2 && p->n <= left && (!best || p->n > best->n) && covers(p, t, taken, n))
				best = p;
		}
		if (!best)
			break;
		int j = 0;
		for (int i = 0; i < best->n; i++) {
			while (t[j] != best->t[i])
				j++;
			taken[j] = 1;
		}
		args[na++] = best->node;
		left -= best->n;
	}
	Node *r;
	if (!na) {
		r = ex_addv(t, n);
	} else {
		int nparts = na;
		for (int i = 0; i < n; i++)
			if (!taken[i])
				args[na++] = t[i];
		r = na == 1 ? args[0] : nparts ? ex_raw(EX_ADD, 0, args, na) : ex_addv(args, na);
	}
	scratch_release(top);
	return r;
}

static void push(Parts *ps, Node **t, int n, Node *node)
{
	if (ps->n == ps->cap) {
		int ncap = ps->cap ? 2 * ps->cap : 16;
		ps->p = scratch_grow(ps->p, sizeof *ps->p * (size_t)ps->cap, sizeof *ps->p * (size_t)ncap);
		ps->cap = ncap;
	}
	Node **copy = scratch_alloc(sizeof *copy * (size_t)(n ? n : 1));
	memcpy(copy, t, sizeof *copy * (size_t)n);
	ps->p[ps->n++] = (Part){copy, n, node};
}

static int by_size(const void *a, const void *b)
{
	const Part *x = a, *y = b;
	return (x->n > y->n) - (x->n < y->n);
}

void share_sums(Node *const *e, int n, Node **out)
{
	size_t top = scratch_mark();
	Part *sums = scratch_alloc(sizeof *sums * (size_t)(n ? n : 1));
	int ns = 0;
	for (int i = 0; i < n; i++) {
		out[i] = e[i];
		if (e[i]->kind != EX_ADD)
			continue;
		Node **t = scratch_alloc(sizeof *t * (size_t)e[i]->nargs);
		memcpy(t, e[i]->args, sizeof *t * (size_t)e[i]->nargs);
		qsort(t, (size_t)e[i]->nargs, sizeof *t, by_id);
		sums[ns++] = (Part){t, e[i]->nargs, e[i]};
	}
	/* smallest first, the roots' order kept among equal sizes (the index in node) */
	int *order = scratch_alloc(sizeof *order * (size_t)(ns ? ns : 1));
	for (int k = 0; k < ns; k++)
		order[k] = k;
	for (int a = 1; a < ns; a++)
		for (int b = a; b > 0 && sums[order[b - 1]].n > sums[order[b]].n; b--) {
			int x = order[b];
			order[b] = order[b - 1];
			order[b - 1] = x;
		}
	Parts known = {0};
	int most = 1;
	for (int k = 0; k < ns; k++)
		most = sums[k].n > most ? sums[k].n : most;
	Node **c = scratch_alloc(sizeof *c * (size_t)most);
	for (int k = 0; k < ns; k++) {
		Part *s = &sums[order[k]];
		/* the new common parts with the sums before it, smallest first */
		Parts fresh = {0};
		for (int i = 0; i < k; i++) {
			const Part *o = &sums[order[i]];
			int nc = intersect(s->t, s->n, o->t, o->n, c);
			if (nc >= 2 && nc < s->n && find(&known, c, nc) < 0 && find(&fresh, c, nc) < 0)
				push(&fresh, c, nc, NULL);
		}
		if (fresh.n)
			qsort(fresh.p, (size_t)fresh.n, sizeof *fresh.p, by_size);
		for (int i = 0; i < fresh.n; i++)
			push(&known, fresh.p[i].t, fresh.p[i].n, cover(&known, fresh.p[i].t, fresh.p[i].n));
		Node *node = cover(&known, s->t, s->n);
		if (find(&known, s->t, s->n) < 0)
			push(&known, s->t, s->n, node);
		s->node = node;
	}
	for (int k = 0, j = 0; k < n; k++)
		if (e[k]->kind == EX_ADD)
			out[k] = sums[j++].node;
	scratch_release(top);
}

/* ---- the derivative along the motion that keeps the nesting ---- */

static Map time_memo;

static int nested(const Node *e)
{
	if (e->kind != EX_ADD)
		return 0;
	for (int i = 0; i < e->nargs; i++)
		if (e->args[i]->kind == EX_ADD)
			return 1;
	return 0;
}

Node *share_time(Node *e)
{
	if (!nested(e))
		return diff_time(e);
	Node *r = map_get(&time_memo, e->id);
	if (r)
		return r;
	size_t top = scratch_mark();
	Node **t = scratch_alloc(sizeof *t * (size_t)e->nargs);
	int nt = 0;
	for (int i = 0; i < e->nargs; i++) {
		Node *d = share_time(e->args[i]);
		if (!ex_is_zero(d))
			t[nt++] = d;
	}
	int inner = 0;
	for (int i = 0; i < nt; i++)
		inner |= t[i]->kind == EX_ADD;
	r = nt == 0 ? ex_int(0) : nt == 1 ? t[0] : inner ? ex_raw(EX_ADD, 0, t, nt) : ex_addv(t, nt);
	scratch_release(top);
	map_put(&time_memo, e->id, r);
	return r;
}

void share_reset(void)
{
	map_clear(&time_memo);
}
