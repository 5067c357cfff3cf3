/*
 * common.c: products and sums rewritten to compute the arguments they share once.
 *
 * Requires: the roots of one generated function, as lower.c leaves them (ex_raw nodes).
 * Produces: common_args, the same values in which a set of two or more arguments that several
 * products (or several sums) hold is one product (sum) of its own, used by each of them:
 *     a b c x,  a b c y  and  a b d   become   t = a b;  u = t c;  u x,  u y  and  t d.
 * The emitter's CSE shares what is one node; this finds what is one part of several nodes, as
 * SymPy's cse finds common arguments of sums and products.  Here, in rounds: every pair of
 * arguments that two functions or more hold is counted, and the most held first becomes, with
 * every other argument all its holders share, one part that replaces them in each holder;
 * until a round changes nothing.  Before that, a product or sum used once is merged into its
 * parent of the same kind (and the numbers of a product into one), so that the factored
 * forms' nesting does not hide what two cells share.  Signs (the numbers 1 and -1) are not
 * matched.  Functions of more than COMMON_MAX_ARGS arguments take parts but add no pairs, and
 * a DAG of more than COMMON_MAX_NODES nodes is left as it is (the pass costs about 2 us a node:
 * the 5-rod chain's Jacobians, of 22 000 and 29 000, took half of its generation).
 *
 * Breaks nothing: new nodes only (ex_raw), equal in value, not canonical; the pairs' table is
 * malloc'ed for one round (common_reset frees what an error left); scratch is released.
 */
#include "eomgen.h"

#include <stdlib.h>
#include <string.h>

#define COMMON_MAX_ARGS 16
#define COMMON_MAX_NODES 20000
#define COMMON_ROUNDS 12

typedef struct {
	int *f;         /* functions that held the argument when it was added (some may not now) */
	int n, cap;
} List;

/* A node of the DAG, or a part made here, by its local number. */
typedef struct {
	Node *node;
	uint32_t uses;  /* parents in the DAG (a root counts two) */
	int func;       /* its function's index, or -1 */
	int merged;     /* merged into the arguments of its one parent */
	List holders;   /* the functions that hold it as an argument */
	Node *done;     /* rewritten */
} Local;

typedef struct {
	int *a;         /* the arguments' local numbers, ascending (a product's numbers are one) */
	int n;
	int self;       /* its node's local number */
	int changed;
} Func;

typedef struct {
	ExKind kind;
	Map number;     /* node id + 1 -> local number + 1 */
	Local *l;
	int nl, capl;
	Func *fn;
	int nfn, capfn;
	int *seen;      /* by function: the stamp of the last holding_both that took it */
	int stamp;
} Common;

typedef struct {
	int a, b, count;
} Pair;

/* One round's pairs (room for pairs_cap), and an open-addressing table of them sized for the
 * round: slot_key the pair's key + 1 (0: empty), slot_pair its index in pairs; malloc'ed,
 * counted against the memory limit, freed at the round's end or by common_reset. */
static Pair *pairs;
static int npairs;
static size_t pairs_cap;
static uint64_t *slot_key;
static int *slot_pair;
static uint32_t nslots;

#define PAIR_BYTES(most, n) (sizeof *pairs * (most) + (sizeof *slot_key + sizeof *slot_pair) * (n))

void common_reset(void)
{
	util_tables(PAIR_BYTES(pairs_cap, nslots), 0);
	pairs_cap = 0;
	free(pairs);
	free(slot_key);
	free(slot_pair);
	pairs = NULL;
	slot_key = NULL;
	slot_pair = NULL;
	npairs = 0;
	nslots = 0;
}

/* Room for at most most pairs. */
static void pairs_room(size_t most)
{
	uint32_t n = 1024;
	while (n < 2 * most + 1)
		n *= 2;
	util_tables(0, PAIR_BYTES(most, n));
	pairs_cap = most;
	pairs = malloc(sizeof *pairs * (most ? most : 1));
	slot_key = calloc(n, sizeof *slot_key);
	slot_pair = malloc(sizeof *slot_pair * n);
	if (!pairs || !slot_key || !slot_pair)
		fatal("out of memory (%zu pairs of arguments)", most);
	nslots = n;
}

static int local_of(Common *c, Node *e)
{
	intptr_t k = (intptr_t)map_get(&c->number, (uint64_t)e->id + 1);
	if (k)
		return (int)k - 1;
	if (c->nl == c->capl) {
		int ncap = c->capl ? 2 * c->capl : 256;
		c->l = scratch_grow(c->l, sizeof *c->l * (size_t)c->capl, sizeof *c->l * (size_t)ncap);
		c->capl = ncap;
	}
	c->l[c->nl] = (Local){.node = e, .func = -1};
	map_put(&c->number, (uint64_t)e->id + 1, (void *)(intptr_t)(c->nl + 1));
	return c->nl++;
}

static int is_sign(const Common *c, int k)
{
	const Node *e = c->l[k].node;
	return e->kind == EX_NUM && e->num.den == 1 && (e->num.num == 1 || e->num.num == -1);
}

/* Number every node under the roots and count its parents; 0 past COMMON_MAX_NODES. */
static int number_dag(Common *c, Node **roots, int n)
{
	int cap = 256, sp = 0;
	Node **stack = scratch_alloc(sizeof *stack * (size_t)cap);
	for (int i = 0; i < n; i++) {
		int seen = c->nl, r = local_of(c, roots[i]);
		c->l[r].uses += 2;
		if (r < seen)
			continue;
		stack[sp++] = roots[i];
		while (sp) {
			Node *e = stack[--sp];
			for (int k = 0; k < e->nargs; k++) {
				int before = c->nl, a = local_of(c, e->args[k]);
				c->l[a].uses++;
				if (a < before)
					continue;
				if (c->nl > COMMON_MAX_NODES)
					return 0;
				if (sp == cap) {
					stack = scratch_grow(stack, sizeof *stack * (size_t)cap,
					                     sizeof *stack * (size_t)cap * 2);
					cap *= 2;
				}
				stack[sp++] = e->args[k];
			}
		}
	}
	return 1;
}

static int by_local(const void *a, const void *b)
{
	int x = *(const int *)a, y = *(const int *)b;
	return (x > y) - (x < y);
}

/* The arguments of e, its once-used children of its kind merged in. */
static void flat_args(Common *c, Node *e, int **out, int *n, int *cap)
{
	for (int k = 0; k < e->nargs; k++) {
		int a = local_of(c, e->args[k]);
		Node *an = e->args[k];
		if (an->kind == c->kind && an->nargs > 0 && c->l[a].uses == 1) {
			c->l[a].merged = 1;
			flat_args(c, an, out, n, cap);
			continue;
		}
		if (*n == *cap) {
			*out = scratch_grow(*out, sizeof **out * (size_t)*cap, sizeof **out * (size_t)*cap * 2);
			*cap *= 2;
		}
		(*out)[(*n)++] = a;
	}
}

static void hold(Common *c, int arg, int f)
{
	List *l = &c->l[arg].holders;
	if (l->n && l->f[l->n - 1] == f)
		return;
	if (l->n == l->cap) {
		int ncap = l->cap ? 2 * l->cap : 4;
		l->f = scratch_grow(l->f, sizeof *l->f * (size_t)l->cap, sizeof *l->f * (size_t)ncap);
		l->cap = ncap;
	}
	l->f[l->n++] = f;
}

/* Every node of the kind with two arguments or more that is not merged into its parent. */
static void collect(Common *c)
{
	int nodes = c->nl;
	for (int k = 0; k < nodes; k++) {
		Node *e = c->l[k].node;
		if (e->kind != c->kind || e->nargs < 2)
			continue;
		int na = 0, cap = e->nargs + 4;
		int *a = scratch_alloc(sizeof *a * (size_t)cap);
		flat_args(c, e, &a, &na, &cap);
		int nums = 0;
		for (int j = 0; j < na && c->kind == EX_MUL; j++)
			nums += c->l[a[j]].node->kind == EX_NUM;
		if (nums > 1) {
			Rat num = rat(1, 1);
			int m = 0;
			for (int j = 0; j < na; j++)
				if (c->l[a[j]].node->kind == EX_NUM)
					num = rat_mul(num, c->l[a[j]].node->num);
				else
					a[m++] = a[j];
			a[m++] = local_of(c, ex_num(num));
			na = m;
		}
		qsort(a, (size_t)na, sizeof *a, by_local);
		if (c->nfn == c->capfn) {
			int ncap = c->capfn ? 2 * c->capfn : 64;
			c->fn = scratch_grow(c->fn, sizeof *c->fn * (size_t)c->capfn, sizeof *c->fn * (size_t)ncap);
			c->capfn = ncap;
		}
		c->fn[c->nfn++] = (Func){a, na, k, 0};
	}
	/* those merged into a parent of their kind are parts of its arguments, not functions */
	int m = 0;
	for (int i = 0; i < c->nfn; i++)
		if (!c->l[c->fn[i].self].merged)
			c->fn[m++] = c->fn[i];
	c->nfn = m;
	for (int i = 0; i < c->nfn; i++) {
		c->l[c->fn[i].self].func = i;
		for (int k = 0; k < c->fn[i].n; k++)
			if (!is_sign(c, c->fn[i].a[k]))
				hold(c, c->fn[i].a[k], i);
	}
}

static int holds(const Func *f, int a)
{
	int lo = 0, hi = f->n - 1;
	while (lo <= hi) {
		int mid = (lo + hi) / 2;
		if (f->a[mid] == a)
			return 1;
		if (f->a[mid] < a)
			lo = mid + 1;
		else
			hi = mid - 1;
	}
	return 0;
}

/* f's arguments less part (both ascending), plus with. */
static void replace(Func *f, const int *part, int np, int with)
{
	int *a = scratch_alloc(sizeof *a * (size_t)(f->n - np + 1));
	int n = 0, j = 0;
	for (int i = 0; i < f->n; i++) {
		if (j < np && f->a[i] == part[j]) {
			j++;
			continue;
		}
		a[n++] = f->a[i];
	}
	a[n++] = with;
	qsort(a, (size_t)n, sizeof *a, by_local);
	f->a = a;
	f->n = n;
	f->changed = 1;
}

static void count_pair(int a, int b)
{
	uint64_t key = ((uint64_t)(uint32_t)a << 32 | (uint32_t)b) + 1;
	uint32_t i = (uint32_t)((key * 0x9e3779b97f4a7c15ull) >> 40) & (nslots - 1);
	while (slot_key[i] && slot_key[i] != key)
		i = (i + 1) & (nslots - 1);
	if (!slot_key[i]) {
		slot_key[i] = key;
		slot_pair[i] = npairs;
		pairs[npairs++] = (Pair){a, b, 0};
	}
	pairs[slot_pair[i]].count++;
}

static int by_count(const void *x, const void *y)
{
	const Pair *p = x, *q = y;
	if (p->count != q->count)
		return q->count - p->count;
	if (p->a != q->a)
		return p->a - q->a;
	return p->b - q->b;
}

/* The functions that hold both a and b, each once, from the shorter of their lists, into out. */
static int holding_both(Common *c, int a, int b, int *out)
{
	const List *la = &c->l[a].holders, *lb = &c->l[b].holders;
	const List *l = la->n <= lb->n ? la : lb;
	int other = l == la ? b : a, self = l == la ? a : b, n = 0;
	c->stamp++;
	for (int k = 0; k < l->n; k++) {
		int i = l->f[k];
		const Func *f = &c->fn[i];
		if (c->seen[i] != c->stamp && holds(f, self) && holds(f, other)) {
			c->seen[i] = c->stamp;
			out[n++] = i;
		}
	}
	return n;
}

/* part (ascending, n) narrowed to what f also holds; the new count. */
static int narrow(int *part, int n, const Func *f)
{
	int i = 0, j = 0, m = 0;
	while (i < n && j < f->n) {
		if (part[i] == f->a[j]) {
			part[m++] = part[i];
			i++, j++;
		} else if (part[i] < f->a[j]) {
			i++;
		} else {
			j++;
		}
	}
	return m;
}

/* One round, as the header says; whether it changed anything. */
static int round_of(Common *c)
{
	size_t most = 0;
	for (int f = 0; f < c->nfn; f++)
		if (c->fn[f].n <= COMMON_MAX_ARGS)
			most += (size_t)c->fn[f].n * (size_t)(c->fn[f].n - 1) / 2;
	pairs_room(most);
	for (int f = 0; f < c->nfn; f++) {
		const Func *fn = &c->fn[f];
		if (fn->n > COMMON_MAX_ARGS)
			continue;
		for (int i = 0; i < fn->n; i++) {
			if (is_sign(c, fn->a[i]) || (i && fn->a[i] == fn->a[i - 1]))
				continue;
			for (int j = i + 1; j < fn->n; j++)
				if (!is_sign(c, fn->a[j]) && fn->a[j] != fn->a[j - 1])
					count_pair(fn->a[i], fn->a[j]);
		}
	}
	int kept = 0;
	for (int k = 0; k < npairs; k++)
		if (pairs[k].count >= 2)
			pairs[kept++] = pairs[k];
	qsort(pairs, (size_t)kept, sizeof *pairs, by_count);
	int *fs = scratch_alloc(sizeof *fs * (size_t)(c->nfn ? c->nfn : 1));
	int changed = 0;
	for (int k = 0; k < kept; k++) {
		int nf = holding_both(c, pairs[k].a, pairs[k].b, fs);
		if (nf < 2)
			continue;
		const Func *f0 = &c->fn[fs[0]];
		int *part = scratch_alloc(sizeof *part * (size_t)f0->n), n = 0;
		for (int i = 0; i < f0->n; i++)
			if (!is_sign(c, f0->a[i]) && (!n || part[n - 1] != f0->a[i]))
				part[n++] = f0->a[i];
		for (int i = 1; i < nf && n > 2; i++)
			n = narrow(part, n, &c->fn[fs[i]]);
		/* a holder that is the part itself stands for it */
		int with = -1;
		for (int i = 0; i < nf && with < 0; i++)
			if (c->fn[fs[i]].n == n)
				with = c->fn[fs[i]].self;
		if (with < 0) {
			Node **args = scratch_alloc(sizeof *args * (size_t)n);
			for (int i = 0; i < n; i++)
				args[i] = c->l[part[i]].node;
			with = local_of(c, ex_raw(c->kind, 0, args, n));
		}
		for (int i = 0; i < nf; i++)
			if (c->fn[fs[i]].self != with) {
				replace(&c->fn[fs[i]], part, n, with);
				hold(c, with, fs[i]);
			}
		changed = 1;
	}
	common_reset();
	return changed;
}

/* A product or sum as the emitter prints it best: its number first. */
static Node *node_of(ExKind kind, Node **a, int n)
{
	for (int k = 1; k < n; k++)
		if (a[k]->kind == EX_NUM) {
			Node *t = a[k];
			memmove(a + 1, a, sizeof *a * (size_t)k);
			a[0] = t;
			break;
		}
	return ex_raw(kind, 0, a, n);
}

/* The node of local k with the functions' new arguments, its memo in the scratch of the pass. */
static Node *rewrite(Common *c, int k)
{
	Local *l = &c->l[k];
	if (l->done)
		return l->done;
	Node *e = l->node, *r = e;
	if (l->func >= 0 && c->fn[l->func].changed) {
		const Func *f = &c->fn[l->func];
		Node **a = scratch_alloc(sizeof *a * (size_t)f->n);
		for (int i = 0; i < f->n; i++)
			a[i] = rewrite(c, f->a[i]);
		r = node_of(c->kind, a, f->n);
	} else if (e->nargs) {
		Node **a = scratch_alloc(sizeof *a * (size_t)e->nargs);
		int same = 1;
		for (int i = 0; i < e->nargs; i++) {
			a[i] = rewrite(c, local_of(c, e->args[i]));
			same &= a[i] == e->args[i];
		}
		r = same ? e : ex_raw(e->kind, e->op, a, e->nargs);
	}
	c->l[k].done = r;      /* c->l may have moved: a part's arguments are numbered late */
	return r;
}

static void pass(ExKind kind, Node **roots, int n)
{
	size_t top = scratch_mark();
	Common c = {.kind = kind, .number = {.in_scratch = 1}};
	int ok = number_dag(&c, roots, n);
	if (ok) {
		collect(&c);
		c.seen = scratch_alloc(sizeof *c.seen * (size_t)(c.nfn ? c.nfn : 1));
		for (int r = 0; r < COMMON_ROUNDS && round_of(&c); r++)
			;
		for (int i = 0; i < n; i++)
			roots[i] = rewrite(&c, local_of(&c, roots[i]));
	}
	scratch_release(top);
}

void common_args(Node **roots, int n)
{
	pass(EX_ADD, roots, n);
	pass(EX_MUL, roots, n);
}
