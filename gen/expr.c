/*
 * expr.c: exact rational arithmetic and the hash-consed expression DAG.
 *
 * Every node is made by intern(): structurally equal nodes are one node, so equality is pointer
 * equality.  The constructors apply only local, always-valid rewrites (flattening, constant
 * folding, collecting equal terms and equal bases, integer powers of powers); the canonical form
 * (canon.c) is where expressions are normalised for real.  Arguments of sums and products are
 * ordered by node id (numbers first), which makes the constructors commutative.
 *
 * Requires: the arena (util.c).  Produces: rationals that overflow into an error, never wrap;
 * nodes; queries and evaluation over the DAG.  Breaks: nothing of the phases above it; the limits
 * of the DAG (nodes, exponents, constant singularities) end in errors at the current context.
 */
#include "eomgen.h"

#include <assert.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* ---- rationals ---- */

static int64_t gcd64(int64_t a, int64_t b)
{
	if (a < 0)
		a = -a;
	if (b < 0)
		b = -b;
	while (b) {
		int64_t t = a % b;
		a = b;
		b = t;
	}
	return a;
}

static NORETURN void overflow(void)
{
	fatal("coefficient overflow: an exact rational exceeds 64 bits");
}

static int64_t mul64(int64_t a, int64_t b)
{
	int64_t r;
	if (__builtin_mul_overflow(a, b, &r))
		overflow();
	return r;
}

static int64_t add64(int64_t a, int64_t b)
{
	int64_t r;
	if (__builtin_add_overflow(a, b, &r))
		overflow();
	return r;
}

Rat rat(int64_t num, int64_t den)
{
	assert(den != 0);
	if (num == INT64_MIN || den == INT64_MIN)
		overflow();
	if (den < 0) {
		num = -num;
		den = -den;
	}
	int64_t g = gcd64(num, den);
	if (g > 1) {
		num /= g;
		den /= g;
	}
	if (num == 0)
		den = 1;
	return (Rat){num, den};
}

#ifdef __SIZEOF_INT128__
__extension__ typedef __int128 Wide;

/* With 128-bit intermediates a sum overflows only when its reduced value does not fit. */
Rat rat_add(Rat a, Rat b)
{
	if (a.den == 1 && b.den == 1)
		return rat(add64(a.num, b.num), 1);
	int64_t g = gcd64(a.den, b.den);
	int64_t da = a.den / g, db = b.den / g;
	Wide num = (Wide)a.num * db + (Wide)b.num * da, den = (Wide)a.den * db;
	Wide x = num < 0 ? -num : num, y = den;
	while (y) {
		Wide t = x % y;
		x = y;
		y = t;
	}
	if (x > 1) {
		num /= x;
		den /= x;
	}
	if (num > INT64_MAX || num <= INT64_MIN || den > INT64_MAX)
		overflow();
	return rat((int64_t)num, (int64_t)den);
}
#else
Rat rat_add(Rat a, Rat b)
{
	if (a.den == 1 && b.den == 1)
		return rat(add64(a.num, b.num), 1);
	int64_t g = gcd64(a.den, b.den);
	int64_t da = a.den / g, db = b.den / g;
	return rat(add64(mul64(a.num, db), mul64(b.num, da)), mul64(a.den, db));
}
#endif

Rat rat_neg(Rat a)
{
	return rat(-a.num, a.den);
}

Rat rat_sub(Rat a, Rat b)
{
	return rat_add(a, rat_neg(b));
}

Rat rat_mul(Rat a, Rat b)
{
	int64_t g1 = gcd64(a.num, b.den), g2 = gcd64(b.num, a.den);
	if (g1 == 0)
		g1 = 1;
	if (g2 == 0)
		g2 = 1;
	return rat(mul64(a.num / g1, b.num / g2), mul64(a.den / g2, b.den / g1));
}

Rat rat_div(Rat a, Rat b)
{
	assert(b.num != 0);
	return rat_mul(a, rat(b.den, b.num));
}

Rat rat_pow(Rat a, int64_t n)
{
	Rat r = rat(1, 1);
	if (n < 0) {
		assert(a.num != 0);
		a = rat(a.den, a.num);
		n = -n;
	}
	while (n) {
		if (n & 1)
			r = rat_mul(r, a);
		n >>= 1;
		if (n)
			a = rat_mul(a, a);
	}
	return r;
}

int rat_cmp(Rat a, Rat b)
{
	Rat d = rat_sub(a, b);
	return (d.num > 0) - (d.num < 0);
}

int rat_is(Rat a, int64_t n)
{
	return a.den == 1 && a.num == n;
}

double rat_to_double(Rat a)
{
	return (double)a.num / (double)a.den;
}

/* ---- symbols ---- */

double ex_sign(double x)
{
	return (double)((x > 0) - (x < 0));
}

/* ORDER FnKind */
const FnInfo fn_info[FN_COUNT] = {
	[FN_SIN] = {.name = "sin", .cname = "sin", .nargs = 1, .eval = sin},
	[FN_COS] = {.name = "cos", .cname = "cos", .nargs = 1, .eval = cos},
	[FN_TAN] = {.name = "tan", .cname = "tan", .nargs = 1, .eval = tan},
	[FN_EXP] = {.name = "exp", .cname = "exp", .nargs = 1, .eval = exp},
	[FN_LOG] = {.name = "log", .cname = "log", .nargs = 1, .eval = log},
	[FN_SQRT] = {.name = "sqrt", .cname = "sqrt", .nargs = 1, .eval = sqrt},
	[FN_ABS] = {.name = "abs", .cname = "fabs", .nargs = 1, .eval = fabs},
	[FN_SIGN] = {.name = "sign", .cname = NULL, .nargs = 1, .eval = ex_sign},
	[FN_MIN] = {.name = "min", .cname = "fmin", .nargs = 2, .eval2 = fmin},
	[FN_MAX] = {.name = "max", .cname = "fmax", .nargs = 2, .eval2 = fmax},
	[FN_ATAN2] = {.name = "atan2", .cname = "atan2", .nargs = 2, .eval2 = atan2},
};

/* ORDER SymClass */
const SymClassInfo sym_classes[SYM_NCLASSES] = {
	{"coordinate", "q"}, {"velocity", "qd"}, {"parameter", "p"}, {"input", "u"},
	{"acceleration", "qdd"}, {"pi", NULL}, {"time", NULL},
};

static Symbol *syms;
static int nsyms, capsyms;

/* ---- the node table ---- */

static Node **table;     /* malloc'ed, counted against the memory limit (util_tables) */
static uint32_t tcap, tcount;

static Node **table_alloc(uint32_t cap)
{
	util_tables(0, sizeof(Node *) * cap);
	Node **t = util_table_get(sizeof(Node *) * cap);
	if (!t) {
		util_tables(sizeof(Node *) * cap, 0);
		fatal("out of memory");
	}
	return t;
}

/* -1, 0 and 1, asked for at every step of the derivatives and the forms: kept at hand once made,
 * forgotten with the table. */
static Node *small_int[3];

static void table_free(void)
{
	memset(small_int, 0, sizeof small_int);
	if (table)
		util_tables(sizeof *table * tcap, 0);
	util_table_put(table, sizeof *table * tcap);
	table = NULL;
	tcap = tcount = 0;
}

/* The symbols live in the arena, the table is the module's (a grown one is freed, where in the
 * arena the tables it outgrew stayed, as much again): ex_init starts them afresh, ex_reset
 * forgets them before the arena is freed. */
void ex_init(void)
{
	table_free();
	table = table_alloc(1u << 16);
	tcap = 1u << 16;
	syms = NULL;
	nsyms = capsyms = 0;
	ex_symbol("pi", SYM_PI, 0);
}

void ex_reset(void)
{
	table_free();
	syms = NULL;
	nsyms = capsyms = 0;
}

uint32_t ex_count(void)
{
	return tcount;
}

static uint32_t mix(uint32_t h, uint64_t v)
{
	h ^= (uint32_t)v + 0x9e3779b9u + (h << 6) + (h >> 2);
	h ^= (uint32_t)(v >> 32) + 0x9e3779b9u + (h << 6) + (h >> 2);
	return h;
}

static uint32_t hash_of(ExKind kind, int op, Rat num, Node **args, int nargs)
{
	uint32_t h = mix((uint32_t)kind * 31u, (uint64_t)(uint32_t)op);
	h = mix(h, (uint64_t)num.num);
	h = mix(h, (uint64_t)num.den);
	for (int i = 0; i < nargs; i++)
		h = mix(h, args[i]->id);
	return h;
}

static void grow_table(void)
{
	uint32_t ncap = tcap * 2, count = tcount;
	Node **nt = table_alloc(ncap);
	for (uint32_t i = 0; i < tcap; i++) {
		Node *n = table[i];
		if (!n)
			continue;
		uint32_t j = n->hash & (ncap - 1);
		while (nt[j])
			j = (j + 1) & (ncap - 1);
		nt[j] = n;
	}
	table_free();
	table = nt;
	tcap = ncap;
	tcount = count;
}

static Node *intern(ExKind kind, int op, Rat num, Node **args, int nargs)
{
	uint32_t h = hash_of(kind, op, num, args, nargs);
	uint32_t i = h & (tcap - 1);
	for (Node *n; (n = table[i]); i = (i + 1) & (tcap - 1)) {
		if (n->hash != h || n->kind != kind || n->op != op || n->nargs != nargs ||
		    n->num.num != num.num || n->num.den != num.den)
			continue;
		int same = 1;
		for (int k = 0; k < nargs && same; k++)
			same = n->args[k] == args[k];
		if (same)
			return n;
	}
	Node *n = arena_alloc(sizeof *n);
	n->kind = kind;
	n->op = op;
	n->num = num;
	n->hash = h;
	if (tcount == EX_MAX_NODES)
		fatal("expression too large: more than %u nodes", EX_MAX_NODES);
	n->id = tcount++;
	n->nargs = nargs;
	if (kind == EX_SYM)
		n->syms = ex_sym_bit(op);
	for (int k = 0; k < nargs; k++) {
		if (args[k]->depth >= n->depth)
			n->depth = args[k]->depth + 1;
		n->syms |= args[k]->syms;
	}
	if (nargs) {
		n->args = arena_alloc((size_t)nargs * sizeof *args);
		memcpy(n->args, args, (size_t)nargs * sizeof *args);
	}
	table[i] = n;
	if (tcount * 2 > tcap)
		grow_table();
	return n;
}

int ex_symbol(const char *name, SymClass cls, int index)
{
	if (nsyms == capsyms) {
		int ncap = capsyms ? capsyms * 2 : 64;
		Symbol *ns = arena_alloc((size_t)ncap * sizeof *ns);
		if (nsyms)
			memcpy(ns, syms, (size_t)nsyms * sizeof *ns);
		syms = ns;
		capsyms = ncap;
	}
	Symbol *s = &syms[nsyms];
	s->name = name;
	s->cls = cls;
	s->index = index;
	s->node = intern(EX_SYM, nsyms, rat(0, 1), NULL, 0);
	return nsyms++;
}

uint64_t ex_sym_bit(int sym)
{
	assert(sym >= 0 && sym <= nsyms);
	const Symbol *s = &syms[sym];
	int bit = s->cls == SYM_Q ? s->index % 24 : s->cls == SYM_QD ? 24 + s->index % 24
	        : 48 + sym % 16;
	return (uint64_t)1 << bit;
}

Symbol *ex_sym_info(int sym)
{
	assert(sym >= 0 && sym < nsyms);
	return &syms[sym];
}

int ex_nsyms(void)
{
	return nsyms;
}

/* ---- constructors ---- */

/* A node exactly as given: the canonical form encodes its own structure with these. */
Node *ex_raw(ExKind kind, int op, Node **args, int n)
{
	if (n == 1 && (kind == EX_ADD || kind == EX_MUL))
		return args[0];
	return intern(kind, op, rat(0, 1), args, n);
}


Node *ex_num(Rat r)
{
	if (r.den == 1 && r.num >= -1 && r.num <= 1) {
		Node **at = &small_int[r.num + 1];
		return *at ? *at : (*at = intern(EX_NUM, 0, r, NULL, 0));
	}
	return intern(EX_NUM, 0, r, NULL, 0);
}

Node *ex_int(int64_t n)
{
	return ex_num(rat(n, 1));
}

Node *ex_sym(int sym)
{
	return ex_sym_info(sym)->node;
}

int ex_is_zero(const Node *e)
{
	return e->kind == EX_NUM && e->num.num == 0;
}

int ex_is_num(const Node *e, int64_t n)
{
	return e->kind == EX_NUM && rat_is(e->num, n);
}

/* Numbers first, then creation order. */
static int order(const void *a, const void *b)
{
	const Node *x = *(Node *const *)a, *y = *(Node *const *)b;
	int nx = x->kind != EX_NUM, ny = y->kind != EX_NUM;
	if (nx != ny)
		return nx - ny;
	return (x->id > y->id) - (x->id < y->id);
}

typedef struct {
	Node *base;
	Rat c;          /* coefficient in sums, integer exponent in products */
} Pair;

static int pair_order(const void *a, const void *b)
{
	const Pair *x = a, *y = b;
	return (x->base->id > y->base->id) - (x->base->id < y->base->id);
}

/* Scratch arrays for the constructors, released before they return (a long chain's sums made
 * a tenth of its arena of them); they recurse only through ex_pow of a product. */
static Pair *scratch(int n)
{
	return scratch_alloc((size_t)(n > 0 ? n : 1) * sizeof(Pair));
}

static Node **scratch_nodes(int n)
{
	return scratch_alloc((size_t)(n > 0 ? n : 1) * sizeof(Node *));
}

/* Order pairs by base and add up the numbers of equal bases; returns how many remain. */
static int merge_pairs(Pair *p, int np)
{
	qsort(p, (size_t)np, sizeof *p, pair_order);
	int w = 0;
	for (int i = 0; i < np; i++) {
		if (w && p[w - 1].base == p[i].base)
			p[w - 1].c = rat_add(p[w - 1].c, p[i].c);
		else
			p[w++] = p[i];
	}
	return w;
}

static Node *split_coef(Node *t, Rat *c)
{
	if (t->kind == EX_MUL && t->args[0]->kind == EX_NUM) {
		*c = t->args[0]->num;
		if (t->nargs == 2)
			return t->args[1];
		return intern(EX_MUL, 0, rat(0, 1), t->args + 1, t->nargs - 1);
	}
	*c = rat(1, 1);
	return t;
}

static Node *addv(Node **args, int n)
{
	int total = 0;
	for (int i = 0; i < n; i++)
		total += args[i]->kind == EX_ADD ? args[i]->nargs : 1;
	Pair *p = total > 64 ? scratch(total) : (Pair[64]){{0}};
	Rat k = rat(0, 1);
	int np = 0;
	for (int i = 0; i < n; i++) {
		Node *a = args[i];
		int m = a->kind == EX_ADD ? a->nargs : 1;
		Node **aa = a->kind == EX_ADD ? a->args : &args[i];
		for (int j = 0; j < m; j++) {
			if (aa[j]->kind == EX_NUM) {
				k = rat_add(k, aa[j]->num);
				continue;
			}
			p[np].base = split_coef(aa[j], &p[np].c);
			np++;
		}
	}
	int w = merge_pairs(p, np);
	Node *buf[64];
	Node **out = w + 1 > 64 ? scratch_nodes(w + 1) : buf;
	int no = 0;
	if (k.num)
		out[no++] = ex_num(k);
	for (int i = 0; i < w; i++)
		if (p[i].c.num)
			out[no++] = rat_is(p[i].c, 1) ? p[i].base : ex_mul(ex_num(p[i].c), p[i].base);
	if (no == 0)
		return ex_int(0);
	if (no == 1)
		return out[0];
	qsort(out, (size_t)no, sizeof *out, order);
	return intern(EX_ADD, 0, rat(0, 1), out, no);
}

Node *ex_addv(Node **args, int n)
{
	size_t top = scratch_mark();
	Node *r = addv(args, n);
	scratch_release(top);
	return r;
}

/* Every integer power node is made here, so the exponent limit holds for what the algebra
 * builds ((x^1000)^1000, x^600*x^600) as well as for what the model text says. */
static Node *raw_pow(Node *b, int64_t e)
{
	if (e == 1)
		return b;
	if (e > EX_MAX_EXPONENT || e < -EX_MAX_EXPONENT)
		fatal("exponent %lld is outside -%d..%d after simplification", (long long)e,
		      EX_MAX_EXPONENT, EX_MAX_EXPONENT);
	Node *args[2] = {b, ex_int(e)};
	return intern(EX_POW, 0, rat(0, 1), args, 2);
}

static Node *mulv(Node **args, int n)
{
	int total = 0;
	for (int i = 0; i < n; i++)
		total += args[i]->kind == EX_MUL ? args[i]->nargs : 1;
	Pair *p = total > 64 ? scratch(total) : (Pair[64]){{0}};
	Rat k = rat(1, 1);
	int np = 0;
	for (int i = 0; i < n; i++) {
		Node *a = args[i];
		int m = a->kind == EX_MUL ? a->nargs : 1;
		Node **aa = a->kind == EX_MUL ? a->args : &args[i];
		for (int j = 0; j < m; j++) {
			Node *f = aa[j];
			if (f->kind == EX_NUM) {
				if (f->num.num == 0)
					return f;
				k = rat_mul(k, f->num);
				continue;
			}
			if (f->kind == EX_POW && f->args[1]->kind == EX_NUM && f->args[1]->num.den == 1) {
				p[np].base = f->args[0];
				p[np].c = f->args[1]->num;
			} else {
				p[np].base = f;
				p[np].c = rat(1, 1);
			}
			np++;
		}
	}
	int w = merge_pairs(p, np);
	Node *buf[64];
	Node **out = w + 1 > 64 ? scratch_nodes(w + 1) : buf;
	int no = 0;
	if (!rat_is(k, 1))
		out[no++] = ex_num(k);
	for (int i = 0; i < w; i++)
		if (p[i].c.num)
			out[no++] = raw_pow(p[i].base, p[i].c.num);
	if (no == 0)
		return ex_int(1);
	if (no == 1)
		return out[0];
	if (no == 2 && out[0]->kind == EX_NUM && out[1]->kind == EX_ADD) {
		/* k*(a + b) = k*a + k*b, so that sums cancel term by term */
		Node *s = out[1];
		Node **t = scratch_nodes(s->nargs);
		for (int i = 0; i < s->nargs; i++)
			t[i] = ex_mul(out[0], s->args[i]);
		return ex_addv(t, s->nargs);
	}
	qsort(out, (size_t)no, sizeof *out, order);
	return intern(EX_MUL, 0, rat(0, 1), out, no);
}

Node *ex_mulv(Node **args, int n)
{
	size_t top = scratch_mark();
	Node *r = mulv(args, n);
	scratch_release(top);
	return r;
}

Node *ex_add(Node *a, Node *b)
{
	if (ex_is_zero(a))
		return b;
	if (ex_is_zero(b))
		return a;
	Node *v[2] = {a, b};
	return ex_addv(v, 2);
}

Node *ex_mul(Node *a, Node *b)
{
	if (ex_is_num(a, 1))
		return b;
	if (ex_is_num(b, 1))
		return a;
	Node *v[2] = {a, b};
	return ex_mulv(v, 2);
}

Node *ex_neg(Node *a)
{
	return ex_mul(ex_int(-1), a);
}

Node *ex_sub(Node *a, Node *b)
{
	return ex_add(a, ex_neg(b));
}

Node *ex_powi(Node *a, int64_t n)
{
	return ex_pow(a, ex_int(n));
}

Node *ex_div(Node *a, Node *b)
{
	return ex_mul(a, ex_powi(b, -1));
}

Node *ex_pow(Node *a, Node *b)
{
	if (b->kind == EX_NUM && b->num.den == 1) {
		int64_t n = b->num.num;
		if (n == 0)
			return ex_int(1);
		if (n == 1)
			return a;
		if (a->kind == EX_NUM) {
			if (a->num.num == 0 && n < 0)
				fatal("division by zero");
			return ex_num(rat_pow(a->num, n));
		}
		if (a->kind == EX_POW && a->args[1]->kind == EX_NUM && a->args[1]->num.den == 1)
			return ex_powi(a->args[0], mul64(a->args[1]->num.num, n));
		if (a->kind == EX_MUL) {
			Node *buf[64];
			size_t top = scratch_mark();
			Node **f = a->nargs > 64 ? scratch_nodes(a->nargs) : buf;
			for (int i = 0; i < a->nargs; i++)
				f[i] = ex_powi(a->args[i], n);
			Node *r = ex_mulv(f, a->nargs);
			scratch_release(top);
			return r;
		}
		return raw_pow(a, n);
	}
	if (b->kind == EX_NUM && rat_is(rat_mul(b->num, rat(2, 1)), 1))
		return ex_fn(FN_SQRT, a);
	if (ex_is_zero(a) && b->kind == EX_NUM && b->num.num > 0)
		return a;
	/* Constant singularities the algebra reaches, refused like those the text writes. */
	if (ex_is_zero(a) && b->kind == EX_NUM)
		fatal("division by zero");
	if (a->kind == EX_NUM && a->num.num < 0 && b->kind == EX_NUM)
		fatal("the constant %g to the power %g is not a real number",
		      rat_to_double(a->num), rat_to_double(b->num));
	if (ex_is_num(a, 1))
		return a;
	Node *args[2] = {a, b};
	return intern(EX_POW, 0, rat(0, 1), args, 2);
}

static int isqrt64(int64_t v, int64_t *r)
{
	if (v < 0)
		return 0;
	int64_t s = (int64_t)sqrt((double)v);
	while (s > 0 && s * s > v)
		s--;
	while ((s + 1) * (s + 1) <= v)
		s++;
	*r = s;
	return s * s == v;
}

Node *ex_fn(FnKind fn, Node *a)
{
	if (a->kind == EX_NUM) {
		Rat v = a->num;
		int64_t rn, rd;
		switch (fn) {   /* ORDER FnKind */
		case FN_SIN:
		case FN_TAN:
			if (v.num == 0)
				return a;
			break;
		case FN_COS:
		case FN_EXP:
			if (v.num == 0)
				return ex_int(1);
			break;
		case FN_LOG:
			if (v.num <= 0)
				fatal("log of the constant %g is not a real number", rat_to_double(v));
			if (rat_is(v, 1))
				return ex_int(0);
			break;
		case FN_SQRT:
			if (v.num < 0)
				fatal("sqrt of the constant %g is not a real number", rat_to_double(v));
			if (isqrt64(v.num, &rn) && isqrt64(v.den, &rd))
				return ex_num(rat(rn, rd));
			break;
		case FN_ABS:    /* exact: |v| of a rational is a rational */
			return v.num < 0 ? ex_num(rat_neg(v)) : a;
		case FN_SIGN:
			return ex_int((v.num > 0) - (v.num < 0));
		case FN_MIN:
		case FN_MAX:
		case FN_ATAN2:
		case FN_COUNT:
			assert(0);
		}
	}
	/* |(|x|)| = |x|, sign(|x|) is not folded (it is 0 at 0), sign(sign(x)) = sign(x). */
	if (a->kind == EX_FN && a->op == (int)fn && (fn == FN_ABS || fn == FN_SIGN))
		return a;
	Node *args[1] = {a};
	return intern(EX_FN, (int)fn, rat(0, 1), args, 1);
}

/* min and max are commutative: their arguments are ordered by id, like those of sums.  Constant
 * arguments fold exactly for min and max; atan2 of constants is not a rational and stays. */
Node *ex_fn2(FnKind fn, Node *a, Node *b)
{
	assert(fn_info[fn].nargs == 2);
	if (fn == FN_MIN || fn == FN_MAX) {
		if (a == b)
			return a;
		if (a->kind == EX_NUM && b->kind == EX_NUM) {
			int c = rat_cmp(a->num, b->num);
			return (fn == FN_MIN) == (c < 0) ? a : b;
		}
		if (order(&a, &b) > 0) {
			Node *x = a;
			a = b;
			b = x;
		}
	}
	Node *args[2] = {a, b};
	return intern(EX_FN, (int)fn, rat(0, 1), args, 2);
}

/* ---- queries ---- */

/* Visit every node the roots reach, once each; mark[s] = 1 for each symbol s met when mark is
 * given.  Returns the number of nodes. */
static size_t walk(Node **roots, int n, unsigned char *mark)
{
	size_t top = scratch_mark();
	unsigned char *seen = scratch_alloc(tcount);
	size_t scap = 256, sp = 0, count = 0;
	Node **stack = scratch_alloc(sizeof *stack * scap);
	for (int i = 0; i < n; i++) {
		if (!roots[i])
			continue;
		stack[sp++] = roots[i];
		while (sp) {
			Node *e = stack[--sp];
			if (seen[e->id])
				continue;
			seen[e->id] = 1;
			count++;
			if (mark && e->kind == EX_SYM)
				mark[e->op] = 1;
			for (int k = 0; k < e->nargs; k++) {
				if (sp == scap) {
					stack = scratch_grow(stack, sizeof *stack * scap,
					                     sizeof *stack * scap * 2);
					scap *= 2;
				}
				stack[sp++] = e->args[k];
			}
		}
	}
	scratch_release(top);
	return count;
}

void ex_mark_symbols(Node **roots, int n, unsigned char *mark)
{
	walk(roots, n, mark);
}

int ex_depends_on_class(Node *e, SymClass cls)
{
	size_t top = scratch_mark();
	unsigned char *mark = scratch_alloc((size_t)nsyms);
	ex_mark_symbols(&e, 1, mark);
	int r = 0;
	for (int s = 0; s < nsyms && !r; s++)
		r = mark[s] && syms[s].cls == cls;
	scratch_release(top);
	return r;
}

size_t ex_size(Node **roots, int n)
{
	return walk(roots, n, NULL);
}

void ex_print(FILE *f, const Node *e)
{
	switch (e->kind) {
	case EX_NUM:
		if (e->num.den == 1)
			fprintf(f, "%lld", (long long)e->num.num);
		else
			fprintf(f, "(%lld/%lld)", (long long)e->num.num, (long long)e->num.den);
		return;
	case EX_SYM: {
		Symbol *s = ex_sym_info(e->op);
		fputs(s->name, f);
		return;
	}
	case EX_ADD:
	case EX_MUL:
		fputc('(', f);
		for (int i = 0; i < e->nargs; i++) {
			if (i)
				fputs(e->kind == EX_ADD ? " + " : "*", f);
			ex_print(f, e->args[i]);
		}
		fputc(')', f);
		return;
	case EX_POW:
		ex_print(f, e->args[0]);
		fputc('^', f);
		ex_print(f, e->args[1]);
		return;
	case EX_FN:
		fprintf(f, "%s(", fn_info[e->op].name);
		for (int i = 0; i < e->nargs; i++) {
			if (i)
				fputs(", ", f);
			ex_print(f, e->args[i]);
		}
		fputc(')', f);
		return;
	}
}

/* ---- evaluation ---- */

void eval_begin(Eval *ev, const double *vals)
{
	ev->vals = vals;
	ev->mark = scratch_mark();
	ev->cap = tcount + 1024;
	ev->cache = scratch_alloc(ev->cap * sizeof *ev->cache);
	ev->stamp = scratch_alloc(ev->cap * sizeof *ev->stamp);
	ev->cur = 1;
}

void eval_end(Eval *ev)
{
	scratch_release(ev->mark);
	ev->cache = NULL;
	ev->stamp = NULL;
}

double eval(Eval *ev, Node *e)
{
	if (e->id >= ev->cap) {
		uint32_t ncap = tcount + 1024;
		ev->cache = scratch_grow(ev->cache, ev->cap * sizeof *ev->cache,
		                         ncap * sizeof *ev->cache);
		ev->stamp = scratch_grow(ev->stamp, ev->cap * sizeof *ev->stamp,
		                         ncap * sizeof *ev->stamp);
		ev->cap = ncap;
	}
	if (ev->stamp[e->id] == ev->cur)
		return ev->cache[e->id];
	double v = 0;
	switch (e->kind) {
	case EX_NUM:
		v = rat_to_double(e->num);
		break;
	case EX_SYM:
		v = ex_sym_info(e->op)->cls == SYM_PI ? EX_PI : ev->vals[e->op];
		break;
	case EX_ADD:
		for (int i = 0; i < e->nargs; i++)
			v += eval(ev, e->args[i]);
		break;
	case EX_MUL:
		v = 1;
		for (int i = 0; i < e->nargs; i++)
			v *= eval(ev, e->args[i]);
		break;
	case EX_POW: {
		double b = eval(ev, e->args[0]);
		Node *x = e->args[1];
		if (x->kind == EX_NUM && x->num.den == 1) {
			int64_t n = x->num.num;
			double r = 1, bb = n < 0 ? 1 / b : b;
			for (int64_t k = n < 0 ? -n : n; k; k >>= 1, bb *= bb)
				if (k & 1)
					r *= bb;
			v = r;
		} else {
			v = pow(b, eval(ev, x));
		}
		break;
	}
	case EX_FN:
		if (e->nargs == 2) {
			double a = eval(ev, e->args[0]);
			v = fn_info[e->op].eval2(a, eval(ev, e->args[1]));
		} else {
			v = fn_info[e->op].eval(eval(ev, e->args[0]));
		}
		break;
	}
	ev->stamp[e->id] = ev->cur;
	ev->cache[e->id] = v;
	return v;
}

/* 1, and e's value in double in *v, when e has no symbol but pi (a constant that may not fold
 * to a rational: sqrt(2), log(10)); 0 when it depends on anything else. */
int ex_constant(Node *e, double *v)
{
	size_t top = scratch_mark();
	unsigned char *mark = scratch_alloc((size_t)ex_nsyms());
	ex_mark_symbols(&e, 1, mark);
	int constant = 1;
	for (int s = 0; s < ex_nsyms() && constant; s++)
		constant = !mark[s] || ex_sym_info(s)->cls == SYM_PI;
	scratch_release(top);
	if (!constant)
		return 0;
	Eval ev;
	eval_begin(&ev, NULL);     /* pi is the only symbol, and eval knows its value */
	*v = eval(&ev, e);
	eval_end(&ev);
	return 1;
}
