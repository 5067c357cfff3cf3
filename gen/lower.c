/*
 * lower.c: rewrites for emission only: sin and cos from the coordinates' own, and the unrolled
 * L D L' solve of the generated accel over M's nonzero pattern (a minimum-degree elimination
 * order, qdd written in the coordinates' order), as static pieces when it is long.
 *
 * Requires: the roots of one generated function in canonical form (after the cross-check; the
 * canonical DAG itself is left as it is).  Produces: new roots in which sin(L) and cos(L) of a
 * linear combination L of symbols with integer coefficients are built by angle addition from
 * sin and cos of each symbol, on the prefixes of L (so that s(a+b) is shared by s(a+b+c)), and
 * integer multiples by the double-angle recurrences; the symbols' sin and cos come first, in
 * pairs, so that compilers fuse each pair into one sincos.  A cost model (a call costs as much as
 * LOWER_CALL operations, a fused pair LOWER_PAIR) picks which symbols get their sin and cos
 * computed; an argument with a symbol outside that set, a constant or a fractional coefficient
 * keeps its direct call.  The new nodes are built with ex_raw, which never reorders or expands,
 * so the schedule keeps every shared partial sum a temporary of its own.
 * Breaks: nothing; the rewritten roots are equal in value, not in canonical form, and must not be
 * given to canon or the cross-check.
 */
#include "eomgen.h"

#include <stdlib.h>
#include <string.h>

#define LOWER_CALL 20   /* one sin or cos, in operations */
#define LOWER_PAIR 28   /* sin and cos of the same argument, fused */
#define LOWER_MAX_MULTIPLE 64

enum { NEED_SIN = 1, NEED_COS = 2 };
enum { IT_BASE, IT_MULT, IT_SUM };

typedef struct {
	int kind;
	int part;           /* IT_BASE: index in the part list */
	int a, b;           /* IT_MULT: items of (k-1)x (or x when k = 2) and x;
	                       IT_SUM: the prefix and the last term (a multiple of a symbol) */
	int sign;           /* IT_SUM: the sign of the last term */
	int64_t k;          /* IT_MULT: the multiple */
	unsigned need;      /* NEED_* bits under the plan being costed */
	Node *s, *c;        /* built for the chosen plan */
} Item;

typedef struct {
	Node *node;         /* the argument of sin or cos */
	int item;           /* the item of the whole argument; -1: always a direct call */
	unsigned need;      /* which of sin and cos the roots use */
	int *parts, nparts; /* the symbols it needs */
	Node *fs, *fc;      /* the original sin and cos nodes */
} Arg;

typedef struct {
	Item *it;
	int nit, capit;
	Arg *arg;
	int narg, caparg;
	Node **part;        /* symbol nodes, in order of first appearance */
	int npart, cappart;
	Map items;          /* node id + 1 -> item index + 1 */
	Map args;           /* node id + 1 -> arg index + 1 */
	Map done;           /* rewriting: old node id + 1 -> new node */
} Lower;

static void *grow(void *p, int *cap, int need, size_t size)
{
	if (need <= *cap)
		return p;
	int old = *cap;
	*cap = *cap ? *cap * 2 : 64;
	if (*cap < need)
		*cap = need;
	return scratch_grow(p, size * (size_t)old, size * (size_t)*cap);
}

static Node *raw2(ExKind k, Node *a, Node *b)
{
	Node *v[2] = {a, b};
	return ex_raw(k, 0, v, 2);
}

static Node *raw3(ExKind k, Node *a, Node *b, Node *c)
{
	Node *v[3] = {a, b, c};
	return ex_raw(k, 0, v, 3);
}

/* A term of a linear argument as (symbol, integer coefficient); 0 when it is anything else. */
static int term_of(const Node *t, Node **sym, int64_t *k)
{
	if (t->kind == EX_SYM) {
		*sym = (Node *)t;
		*k = 1;
	} else if (t->kind == EX_MUL && t->nargs == 2 && t->args[0]->kind == EX_NUM &&
	           t->args[0]->num.den == 1 && t->args[1]->kind == EX_SYM) {
		*sym = t->args[1];
		*k = t->args[0]->num.num;
	} else {
		return 0;
	}
	return ex_sym_info((*sym)->op)->cls != SYM_PI && *k != 0 && *k <= LOWER_MAX_MULTIPLE &&
	       *k >= -LOWER_MAX_MULTIPLE;
}

static int part_of(Lower *lw, Node *sym)
{
	for (int i = 0; i < lw->npart; i++)
		if (lw->part[i] == sym)
			return i;
	lw->part = grow(lw->part, &lw->cappart, lw->npart + 1, sizeof *lw->part);
	lw->part[lw->npart] = sym;
	return lw->npart++;
}

static int new_item(Lower *lw, Node *key, Item it)
{
	lw->it = grow(lw->it, &lw->capit, lw->nit + 1, sizeof *lw->it);
	lw->it[lw->nit] = it;
	map_put(&lw->items, (uint64_t)key->id + 1, (void *)(intptr_t)(lw->nit + 1));
	return lw->nit++;
}

static int find_item(Lower *lw, Node *key)
{
	return (int)(intptr_t)map_get(&lw->items, (uint64_t)key->id + 1) - 1;
}

/* The item of k*x, k >= 1. */
static int multiple_item(Lower *lw, Node *sym, int64_t k)
{
	Node *key = k == 1 ? sym : raw2(EX_MUL, ex_int(k), sym);
	int i = find_item(lw, key);
	if (i >= 0)
		return i;
	if (k == 1)
		return new_item(lw, key, (Item){.kind = IT_BASE, .part = part_of(lw, sym)});
	int base = multiple_item(lw, sym, 1);
	int prev = k == 2 ? base : multiple_item(lw, sym, k - 1);
	return new_item(lw, key, (Item){.kind = IT_MULT, .a = prev, .b = base, .k = k});
}

/* The item of the linear combination of terms t[0..n), all lowerable, t[0] positive. */
static int sum_item(Lower *lw, Node **t, int n)
{
	Node *sym;
	int64_t k;
	if (n == 1) {
		term_of(t[0], &sym, &k);
		return multiple_item(lw, sym, k);
	}
	Node *key = ex_raw(EX_ADD, 0, t, n);
	int i = find_item(lw, key);
	if (i >= 0)
		return i;
	int a = sum_item(lw, t, n - 1);
	term_of(t[n - 1], &sym, &k);
	int b = multiple_item(lw, sym, k < 0 ? -k : k);
	return new_item(lw, key, (Item){.kind = IT_SUM, .a = a, .b = b, .sign = k < 0 ? -1 : 1});
}

static void add_arg(Lower *lw, Node *fn)
{
	Node *a = fn->args[0];
	int i = (int)(intptr_t)map_get(&lw->args, (uint64_t)a->id + 1) - 1;
	if (i < 0) {
		lw->arg = grow(lw->arg, &lw->caparg, lw->narg + 1, sizeof *lw->arg);
		i = lw->narg++;
		map_put(&lw->args, (uint64_t)a->id + 1, (void *)(intptr_t)(i + 1));
		Arg *g = &lw->arg[i];
		*g = (Arg){.node = a, .item = -1};
		Node **t = a->kind == EX_ADD ? a->args : &a;
		int n = a->kind == EX_ADD ? a->nargs : 1;
		int ok = 1;
		Node *sym;
		int64_t k;
		for (int j = 0; j < n && ok; j++)
			ok = term_of(t[j], &sym, &k) && (j || k > 0);
		if (ok) {
			g->parts = arena_alloc(sizeof *g->parts * (size_t)n);
			for (int j = 0; j < n; j++) {
				term_of(t[j], &sym, &k);
				int p = part_of(lw, sym);
				int seen = 0;
				for (int m = 0; m < g->nparts; m++)
					seen |= g->parts[m] == p;
				if (!seen)
					g->parts[g->nparts++] = p;
			}
			g->item = sum_item(lw, t, n);
		}
	}
	Arg *g = &lw->arg[i];
	if (fn->op == FN_SIN) {
		g->need |= NEED_SIN;
		g->fs = fn;
	} else {
		g->need |= NEED_COS;
		g->fc = fn;
	}
}

/* Every sin and cos under the roots, once. */
static void collect(Lower *lw, Node **roots, int n)
{
	unsigned char *seen = scratch_alloc(ex_count());
	int cap = 256, sp = 0;
	Node **stack = scratch_alloc(sizeof *stack * (size_t)cap);
	for (int r = 0; r < n; r++) {
		stack[sp++] = roots[r];
		while (sp) {
			Node *e = stack[--sp];
			if (seen[e->id])
				continue;
			seen[e->id] = 1;
			if (e->kind == EX_FN && (e->op == FN_SIN || e->op == FN_COS))
				add_arg(lw, e);
			stack = grow(stack, &cap, sp + e->nargs, sizeof *stack);
			for (int i = 0; i < e->nargs; i++)
				stack[sp++] = e->args[i];
		}
	}
}

static void need(Lower *lw, int i, unsigned bits)
{
	Item *it = &lw->it[i];
	unsigned fresh = bits & ~it->need;
	if (!fresh)
		return;
	it->need |= fresh;
	if (it->kind == IT_MULT && it->k == 2)
		need(lw, it->a, fresh & NEED_SIN ? NEED_SIN | NEED_COS : NEED_SIN);
	else if (it->kind != IT_BASE) {
		need(lw, it->a, NEED_SIN | NEED_COS);
		need(lw, it->b, NEED_SIN | NEED_COS);
	}
}

static long call_cost(unsigned need)
{
	return need == (NEED_SIN | NEED_COS) ? LOWER_PAIR : need ? LOWER_CALL : 0;
}

static int lowered(const Arg *g, const unsigned char *base)
{
	if (g->item < 0)
		return 0;
	for (int j = 0; j < g->nparts; j++)
		if (!base[g->parts[j]])
			return 0;
	return 1;
}

/* The cost of the plan in which exactly the parts marked in base get their own sin and cos. */
static long plan(Lower *lw, const unsigned char *base)
{
	for (int i = 0; i < lw->nit; i++)
		lw->it[i].need = 0;
	long cost = 0;
	for (int i = 0; i < lw->narg; i++) {
		Arg *g = &lw->arg[i];
		if (lowered(g, base))
			need(lw, g->item, g->need);
		else
			cost += call_cost(g->need);
	}
	for (int i = 0; i < lw->nit; i++) {
		Item *it = &lw->it[i];
		if (it->kind == IT_BASE)
			cost += call_cost(it->need);
		else
			cost += 3 * ((it->need & NEED_SIN ? 1 : 0) + (it->need & NEED_COS ? 1 : 0));
	}
	return cost;
}

/* Greedy: from all parts, drop the one that saves most while one does; from none, add likewise;
 * keep the cheaper end. */
static void choose(Lower *lw, unsigned char *base)
{
	int n = lw->npart;
	unsigned char *try = scratch_alloc((size_t)n + 1);
	unsigned char *best = scratch_alloc((size_t)n + 1);
	long best_cost = -1;
	for (int from = 1; from >= 0; from--) {
		memset(try, from, (size_t)n);
		long cost = plan(lw, try);
		for (;;) {
			int pick = -1;
			long pick_cost = cost;
			for (int p = 0; p < n; p++) {
				if (try[p] != from)
					continue;
				try[p] = (unsigned char)!from;
				long c = plan(lw, try);
				try[p] = (unsigned char)from;
				if (c < pick_cost) {
					pick_cost = c;
					pick = p;
				}
			}
			if (pick < 0)
				break;
			try[pick] = (unsigned char)!from;
			cost = pick_cost;
		}
		if (best_cost < 0 || cost < best_cost) {
			best_cost = cost;
			memcpy(best, try, (size_t)n);
		}
	}
	memcpy(base, best, (size_t)n);
}

static void build(Lower *lw, int i)
{
	Item *it = &lw->it[i];
	if (it->s || it->c || !it->need)
		return;
	unsigned need_bits = it->need;
	if (it->kind == IT_BASE) {
		Node *x = lw->part[it->part];
		it->s = need_bits & NEED_SIN ? ex_raw(EX_FN, FN_SIN, &x, 1) : NULL;
		it->c = need_bits & NEED_COS ? ex_raw(EX_FN, FN_COS, &x, 1) : NULL;
		return;
	}
	build(lw, it->a);
	build(lw, it->b);
	it = &lw->it[i];
	Item *a = &lw->it[it->a], *b = &lw->it[it->b];
	Node *m1 = ex_int(-1);
	if (it->kind == IT_MULT && it->k == 2) {
		/* sin 2x = 2 sin x cos x, cos 2x = 1 - 2 sin^2 x */
		if (need_bits & NEED_SIN)
			it->s = raw3(EX_MUL, ex_int(2), a->s, a->c);
		if (need_bits & NEED_COS)
			it->c = raw2(EX_ADD, ex_int(1), raw3(EX_MUL, ex_int(-2), a->s, a->s));
		return;
	}
	/* sin(a + b) = sa cb + ca sb, cos(a + b) = ca cb - sa sb; b negated flips the sb terms */
	int sign = it->kind == IT_SUM ? it->sign : 1;
	if (need_bits & NEED_SIN)
		it->s = raw2(EX_ADD, raw2(EX_MUL, a->s, b->c),
		             sign > 0 ? raw2(EX_MUL, a->c, b->s) : raw3(EX_MUL, m1, a->c, b->s));
	if (need_bits & NEED_COS)
		it->c = raw2(EX_ADD, raw2(EX_MUL, a->c, b->c),
		             sign > 0 ? raw3(EX_MUL, m1, a->s, b->s) : raw2(EX_MUL, a->s, b->s));
}

static Node *rewrite(Lower *lw, Node *e)
{
	if (e->kind == EX_NUM || e->kind == EX_SYM)
		return e;
	Node *r = map_get(&lw->done, (uint64_t)e->id + 1);
	if (r)
		return r;
	r = NULL;
	if (e->kind == EX_FN && (e->op == FN_SIN || e->op == FN_COS)) {
		int i = (int)(intptr_t)map_get(&lw->args, (uint64_t)e->args[0]->id + 1) - 1;
		Arg *g = &lw->arg[i];
		if (g->item >= 0 && lw->it[g->item].need)
			r = e->op == FN_SIN ? lw->it[g->item].s : lw->it[g->item].c;
	}
	if (!r) {
		Node *buf[16];
		Node **na = e->nargs > 16 ? arena_alloc(sizeof *na * (size_t)e->nargs) : buf;
		int changed = 0;
		for (int i = 0; i < e->nargs; i++) {
			na[i] = rewrite(lw, e->args[i]);
			changed |= na[i] != e->args[i];
		}
		r = changed ? ex_raw(e->kind, e->op, na, e->nargs) : e;
	}
	map_put(&lw->done, (uint64_t)e->id + 1, r);
	return r;
}

static int by_id(const void *a, const void *b)
{
	const Node *x = *(Node *const *)a, *y = *(Node *const *)b;
	return x->id < y->id ? -1 : x->id > y->id;
}

void lower_trig(Node **roots, int n, Lowered *out)
{
	size_t top = scratch_mark();
	Lower lw = {.items = {.in_scratch = 1}, .args = {.in_scratch = 1}, .done = {.in_scratch = 1}};
	collect(&lw, roots, n);
	unsigned char *base = scratch_alloc((size_t)lw.npart + 1);
	choose(&lw, base);
	plan(&lw, base);
	for (int i = 0; i < lw.nit; i++)
		build(&lw, i);
	out->roots = arena_alloc(sizeof *out->roots * (size_t)(n ? n : 1));
	for (int i = 0; i < n; i++)
		out->roots[i] = rewrite(&lw, roots[i]);
	/* first the parts' sin and cos, then the direct pairs, each pair adjacent */
	out->pre = arena_alloc(sizeof *out->pre * (size_t)(2 * (lw.nit + lw.narg) + 1));
	out->npre = 0;
	out->calls = 0;
	Node **sorted = arena_alloc(sizeof *sorted * (size_t)(lw.npart + 1));
	if (lw.npart)
		memcpy(sorted, lw.part, sizeof *sorted * (size_t)lw.npart);
	qsort(sorted, (size_t)lw.npart, sizeof *sorted, by_id);
	for (int p = 0; p < lw.npart; p++)      /* in symbol order */
		for (int i = 0; i < lw.nit; i++) {
			Item *it = &lw.it[i];
			if (it->kind != IT_BASE || !it->need || lw.part[it->part] != sorted[p])
				continue;
			if (it->s)
				out->pre[out->npre++] = it->s;
			if (it->c)
				out->pre[out->npre++] = it->c;
			out->calls += (it->s != NULL) + (it->c != NULL);
		}
	for (int i = 0; i < lw.narg; i++) {
		Arg *g = &lw.arg[i];
		if (g->item >= 0 && lw.it[g->item].need)
			continue;
		out->calls += (g->fs != NULL) + (g->fc != NULL);
		if (g->fs && g->fc) {
			out->pre[out->npre++] = g->fs;
			out->pre[out->npre++] = g->fc;
		}
	}
	scratch_release(top);
}

/* The symbolic L D L' of a symmetric pattern: an elimination order by minimum degree (ties to
 * the lowest index, so a dense matrix keeps its own order) and the pattern of L in that order. */
typedef struct {
	int n;
	int *perm;              /* position -> coordinate */
	unsigned char *l;       /* l[i * n + j], j < i: L_ij is not identically zero */
} Pattern;

static void pattern_of(Pattern *pt, int n, const unsigned char *nz)
{
	size_t nn = (size_t)n * (size_t)n;
	pt->n = n;
	pt->perm = arena_alloc(sizeof *pt->perm * (size_t)(n + 1));
	pt->l = arena_alloc(nn + 1);
	unsigned char *g = scratch_alloc(nn + 1);          /* the elimination graph */
	int *deg = scratch_alloc(sizeof *deg * (size_t)(n + 1));
	int *pos = scratch_alloc(sizeof *pos * (size_t)(n + 1));
	unsigned char *gone = scratch_alloc((size_t)n + 1);
	for (int i = 0; i < n; i++)
		for (int j = 0; j < n; j++)
			if (i != j && (!nz || nz[i * n + j] || nz[j * n + i]))
				g[i * n + j] = 1;
	for (int i = 0; i < n; i++)
		for (int j = 0; j < n; j++)
			deg[i] += g[i * n + j];
	for (int k = 0; k < n; k++) {
		int v = -1;
		for (int i = 0; i < n; i++)
			if (!gone[i] && (v < 0 || deg[i] < deg[v]))
				v = i;
		pt->perm[k] = v;
		pos[v] = k;
		gone[v] = 1;
		/* its neighbours left become a clique; they are column k of L */
		for (int a = 0; a < n; a++) {
			if (!g[v * n + a] || gone[a])
				continue;
			deg[a]--;
			for (int b = 0; b < n; b++)
				if (b != a && g[v * n + b] && !gone[b] && !g[a * n + b]) {
					g[a * n + b] = 1;
					deg[a]++;
				}
		}
	}
	for (int v = 0; v < n; v++)
		for (int a = 0; a < n; a++)
			if (pos[a] > pos[v] && g[v * n + a])
				pt->l[pos[a] * n + pos[v]] = 1;
}

static int has(const Pattern *pt, int i, int j)
{
	return pt->l[i * pt->n + j];
}

/* The sum of the products a{i}_{k}*b{j}_{k} (flip 1: a{k}_{i}*b{k}; 2: a{i}_{k}*b{k}) over the ks
 * of ks[0..n), as a
 * balanced tree of additions: a long sum printed left to right is one chain of dependent
 * additions, which the compiler may not reorder and the processor then waits on one by one; the
 * tree's halves are independent.  Three terms or fewer print left to right. */
static void products(Str *s, const char *a, const char *b, int i, int j, const int *ks, int n,
                     int flip, int top)
{
	if (n == 1) {
		if (flip == 1)
			str_printf(s, "%s%d_%d*%s%d", a, ks[0], i, b, ks[0]);
		else if (flip == 2)
			str_printf(s, "%s%d_%d*%s%d", a, i, ks[0], b, ks[0]);
		else
			str_printf(s, "%s%d_%d*%s%d_%d", a, i, ks[0], b, j, ks[0]);
		return;
	}
	if (n <= 3) {
		if (!top)
			str_putc(s, '(');
		for (int t = 0; t < n; t++) {
			if (t)
				str_puts(s, " + ");
			products(s, a, b, i, j, ks + t, 1, flip, 0);
		}
		if (!top)
			str_putc(s, ')');
		return;
	}
	int h = n / 2;
	if (!top)
		str_putc(s, '(');
	products(s, a, b, i, j, ks, h, flip, 0);
	str_puts(s, " + ");
	products(s, a, b, i, j, ks + h, n - h, flip, 0);
	if (!top)
		str_putc(s, ')');
}

/* " - (sum)" of those products (" - p" for one, nothing for none), counted. */
static void minus_products(Str *s, const char *a, const char *b, int i, int j, const int *ks,
                           int m, int flip, OpCount *ops)
{
	if (!m)
		return;
	str_puts(s, m > 1 ? " - (" : " - ");
	products(s, a, b, i, j, ks, m, flip, 1);
	if (m > 1)
		str_putc(s, ')');
	ops->adds += m;
	ops->muls += m;
}

/* "A - sum_k x_k y_k" over the k < m where L_ik and L_jk are not zero, for x_k = e{i}_{k} and
 * y_k = l{j}_{k}. */
static void minus_dot(Str *s, const Pattern *pt, const char *a, int m, int i, int j, OpCount *ops)
{
	int terms = 0;
	int *ks = scratch_alloc(sizeof *ks * (size_t)(m ? m : 1));
	for (int k = 0; k < m; k++)
		if (has(pt, i, k) && (i == j || has(pt, j, k)))
			ks[terms++] = k;
	str_puts(s, a);
	minus_products(s, "e", "l", i, j, ks, terms, 0, ops);
}

/*
 * M = L D L' in the order of pt, unrolled into named values (positions, not coordinates): M (the
 * caller's work array) holds the matrix, of which the lower triangle is read once.  Row i:
 * e_ij = (L D)_ij = A_ij - sum_{k<j} e_ik l_jk, l_ij = e_ij / D_j, D_i = A_ii - sum_{k<i} e_ik l_ik
 * and r_i = 1 / D_i, each only where L is not identically zero; a pivot that is not positive (or
 * NaN) returns its 1-based index in the elimination order.
 */
static void factor(Str *s, const Pattern *pt, const RealType *rt, OpCount *ops)
{
	const char *r = rt->real;
	int n = pt->n;
	for (int i = 0; i < n; i++) {
		int pi = pt->perm[i];
		for (int j = 0; j < i; j++) {
			if (!has(pt, i, j))
				continue;
			int pj = pt->perm[j], hi = pi > pj ? pi : pj, lo = pi > pj ? pj : pi;
			Str a = {0};
			str_printf(&a, "M[%d]", hi * n + lo);
			str_printf(s, "\tconst %s e%d_%d = ", r, i, j);
			/* A_ij from M, even where M's cell is zero: the pattern decides only the sums */
			minus_dot(s, pt, a.buf, j, i, j, ops);
			str_puts(s, ";\n");
		}
		for (int j = 0; j < i; j++) {
			if (!has(pt, i, j))
				continue;
			str_printf(s, "\tconst %s l%d_%d = e%d_%d*r%d;\n", r, i, j, i, j, j);
			ops->muls++;
		}
		Str a = {0};
		str_printf(&a, "M[%d]", pi * n + pi);
		str_printf(s, "\tconst %s d%d = ", r, i);
		minus_dot(s, pt, a.buf, i, i, i, ops);
		str_printf(s, ";\n\tif (!(d%d > 0))\n\t\treturn %d;\n\tconst %s r%d = ", i, i + 1, r, i);
		str_real(s, 1.0, rt->suffix[0] == 'f');
		str_printf(s, "/d%d;\n", i);
		ops->divs++;
	}
}

void lower_ldlt_factor(Str *s, int n, const RealType *rt, OpCount *ops)
{
	size_t top = scratch_mark();
	Pattern pt;
	pattern_of(&pt, n, NULL);
	factor(s, &pt, rt, ops);
	scratch_release(top);
}

/* M qdd = F by L D L' (factor; qdd holds F on entry), then L y = P F, x = D^-1 y - L' x and
 * qdd = P' x: the outputs in the coordinates' order. */
void lower_ldlt(Str *s, int n, const unsigned char *nz, const RealType *rt, OpCount *ops)
{
	const char *r = rt->real;
	size_t top = scratch_mark();
	Pattern pt;
	pattern_of(&pt, n, nz);
	factor(s, &pt, rt, ops);
	int *ks = scratch_alloc(sizeof *ks * (size_t)(n ? n : 1));
	for (int i = 0; i < n; i++) {
		str_printf(s, "\tconst %s y%d = qdd[%d]", r, i, pt.perm[i]);
		int m = 0;
		for (int k = 0; k < i; k++)
			if (has(&pt, i, k))
				ks[m++] = k;
		minus_products(s, "l", "y", i, i, ks, m, 2, ops);
		str_puts(s, ";\n");
	}
	for (int i = n - 1; i >= 0; i--) {
		str_printf(s, "\tconst %s x%d = y%d*r%d", r, i, i, i);
		ops->muls++;
		int m = 0;
		for (int k = i + 1; k < n; k++)
			if (has(&pt, k, i))
				ks[m++] = k;
		minus_products(s, "l", "x", i, i, ks, m, 1, ops);
		str_puts(s, ";\n");
	}
	for (int i = 0; i < n; i++)
		str_printf(s, "\tqdd[%d] = x%d;\n", pt.perm[i], i);
	scratch_release(top);
}

/* ---- a solve too long for one function: static pieces ---- */

/* The key of a value of the solve (e3_1, l3_1, d3, r3, y3, x3), or 0 for any other name. */
static uint64_t value_key(const char *p, size_t n)
{
	if (n < 2 || !strchr("elrdyx", p[0]))
		return 0;
	uint64_t i = 0, j = 0;
	size_t k = 1;
	for (; k < n && p[k] >= '0' && p[k] <= '9'; k++)
		i = i * 10 + (uint64_t)(p[k] - '0');
	if (k == 1)
		return 0;
	if (k < n) {
		if (p[k] != '_' || k + 1 == n)
			return 0;
		for (k++; k < n && p[k] >= '0' && p[k] <= '9'; k++)
			j = j * 10 + (uint64_t)(p[k] - '0');
		if (k < n)
			return 0;
		j++;
	}
	return (uint64_t)(unsigned char)p[0] << 56 | i << 28 | j;
}

typedef struct {
	int piece;          /* the piece that defines it */
	int slot;           /* its cell of w[], or -1 */
} Value;

static int is_ident(char c)
{
	return c == '_' || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
}

void lower_split_solve(Str *code, const char *text, const char *name, const RealType *rt,
                       Str *pieces)
{
	const char *r = rt->real;
	size_t len = strlen(text);
	if (len <= CSE_PIECE_BYTES) {
		str_puts(code, text);
		return;
	}
	size_t top = scratch_mark();
	Map vals = {.in_scratch = 1};
	int cap = 8, np = 0, nslot = 0;
	Str *piece = scratch_alloc(sizeof *piece * (size_t)cap);
	for (const char *p = text; *p;) {
		/* one statement: a line, or the two lines of a pivot's check */
		const char *end = strchr(p, '\n');
		end = end ? end + 1 : p + strlen(p);
		if (!strncmp(p, "\tif (", 5) && *end) {
			const char *e2 = strchr(end, '\n');
			end = e2 ? e2 + 1 : end + strlen(end);
		}
		if (!np || piece[np - 1].len > CSE_PIECE_BYTES) {
			if (np == cap) {
				piece = scratch_grow(piece, sizeof *piece * (size_t)cap,
				                     sizeof *piece * (size_t)cap * 2);
				cap *= 2;
			}
			piece[np++] = (Str){0};
		}
		Str *s = &piece[np - 1];
		const char *q = p;
		uint64_t def = 0;
		Str decl = {0};
		str_printf(&decl, "\tconst %s ", r);
		if (!strncmp(q, decl.buf, decl.len)) {
			const char *nm = q + decl.len;
			size_t nn = strcspn(nm, " ");
			def = value_key(nm, nn);
			str_putn(s, q, decl.len + nn);
			q = nm + nn;
		}
		while (q < end) {
			if (*q >= '0' && *q <= '9') {
				const char *b = q;
				while (q < end && (is_ident(*q) || *q == '.' ||
				                   ((*q == '-' || *q == '+') && (q[-1] == 'e' || q[-1] == 'E'))))
					q++;
				str_putn(s, b, (size_t)(q - b));
				continue;
			}
			if (!is_ident(*q)) {
				str_putc(s, *q++);
				continue;
			}
			const char *b = q;
			while (q < end && is_ident(*q))
				q++;
			uint64_t key = value_key(b, (size_t)(q - b));
			Value *v = key ? map_get(&vals, key) : NULL;
			if (!v || v->piece == np - 1) {
				str_putn(s, b, (size_t)(q - b));
				continue;
			}
			if (v->slot < 0) {
				v->slot = nslot++;
				str_printf(&piece[v->piece], "\tw[%d] = %.*s;\n", v->slot, (int)(q - b), b);
			}
			str_printf(s, "w[%d]", v->slot);
		}
		if (def) {
			Value *v = scratch_alloc(sizeof *v);
			*v = (Value){np - 1, -1};
			map_put(&vals, def, v);
		}
		p = end;
	}
	for (int k = 0; k < np; k++) {
		const char *b = piece[k].buf ? piece[k].buf : "";
		str_printf(pieces, "\n/* part %d of %d of %s */\nstatic int %s_part%d(const %s *M, %s *qdd%s%s%s)\n{\n",
		           k + 1, np, name, name, k, r, r, nslot ? ", " : "", nslot ? r : "",
		           nslot ? " *w" : "");
		if (!cse_uses(b, "M"))
			str_puts(pieces, "\t(void)M;\n");
		if (!cse_uses(b, "qdd"))
			str_puts(pieces, "\t(void)qdd;\n");
		if (nslot && !cse_uses(b, "w"))
			str_puts(pieces, "\t(void)w;\n");
		str_printf(pieces, "%s\treturn 0;\n}\n", b);
	}
	if (nslot)
		str_printf(code, "\t%s w[%d];\n", r, nslot);
	str_puts(code, "\tint k;\n");
	for (int k = 0; k < np; k++)
		str_printf(code, "\tif ((k = %s_part%d(M, qdd%s)) != 0)\n\t\treturn k;\n", name, k,
		           nslot ? ", w" : "");
	scratch_release(top);
}
