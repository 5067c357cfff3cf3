/*
 * identity.c: equality of expressions by exact arithmetic modulo a prime at random points.
 *
 * Requires: any DAG.  Produces: ident_compare, for pairs of expressions, a verdict each: equal,
 * different, or outside the class this test decides; and the bound on the probability that
 * "equal" is wrong.  This is how the structured form (canon.c, canon_set_structured) proves the
 * derivations equal where the expanded canonical form would grow exponentially (a chain of
 * rotations: every joint doubles the terms of the orientations below it).  And ident_fp, a
 * node's fingerprint: its values at two fixed random points of its own (integer multiples of
 * the symbols in sin and cos only), memoised per node until ident_fp_reset, by which the
 * structured form keeps one node per value (canon.c).
 *
 * The class: polynomials in the symbols, their integer powers (negative ones of symbols only)
 * and sin and cos of linear combinations of symbols with rational coefficients, pi and 1.  Each
 * symbol s gets a random value x_s modulo p = 2^61 - 1, and independently a random point w_s on
 * the unit circle modulo p, (c, s) = ((1 - t^2) / (1 + t^2), 2 t / (1 + t^2)) for a random t
 * (1 + t^2 is never 0 since p = 3 mod 4): cos and sin of k s / D_s are the parts of w_s^k, D_s
 * the common denominator of s's coefficients in the arguments.  pi's half-integer multiples are
 * exact quarter turns; its other multiples and the constant 1 are angles of their own.  A
 * difference A - B that is zero as a function of real angles is zero in the quotient by
 * c^2 + s^2 = 1, whose points the parametrisation t reaches: every point then gives 0 exactly.
 * A difference that is not zero is a nonzero rational function whose numerator, cleared of the
 * powers of (1 + t^2) and of the symbols' negative powers, has total degree at most d (the
 * bound this file computes along the DAG), and so vanishes at a random point with probability
 * at most d / p (Schwartz-Zippel); at IDENT_POINTS independent points, at most (d / p)^points.
 * A nonzero value at any point proves the two different.  Treating pi and 1 as free angles,
 * and the angles and the symbols as independent, can only miss identities that need their
 * values (never claim a false one): such cells compare different here, and callers fall back
 * on the canonical form or on floating point only for the cells outside the class.
 *
 * Breaks nothing: reads the DAG; ident_compare allocates only scratch memory, the fingerprints
 * malloc'ed tables, counted against the memory limit (util_tables), that ident_fp_reset
 * (canon_reset, called by the engine) frees.
 */
#include "eomgen.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define P ((1ull << 61) - 1)

static uint64_t addm(uint64_t a, uint64_t b)
{
	uint64_t r = a + b;
	return r >= P ? r - P : r;
}

static uint64_t subm(uint64_t a, uint64_t b)
{
	return a >= b ? a - b : a + P - b;
}

static uint64_t mulm(uint64_t a, uint64_t b)
{
	__uint128_t z = (__uint128_t)a * b;
	uint64_t r = (uint64_t)(z & P) + (uint64_t)(z >> 61);
	r = (r & P) + (r >> 61);
	return r >= P ? r - P : r;
}

static uint64_t powm(uint64_t a, uint64_t k)
{
	uint64_t r = 1;
	for (; k; k >>= 1, a = mulm(a, a))
		if (k & 1)
			r = mulm(r, a);
	return r;
}

static uint64_t invm(uint64_t a)
{
	return powm(a, P - 2);
}

static uint64_t of_int(int64_t v)
{
	uint64_t m = (uint64_t)(v < 0 ? -(v + 1) : v) % P;    /* no overflow at INT64_MIN */
	if (v < 0)
		m = subm(subm(0, m), 1);
	return m;
}

/* A point on the unit circle, c + i s with i^2 = -1. */
typedef struct {
	uint64_t c, s;
} Circ;

static Circ circ_mul(Circ a, Circ b)
{
	return (Circ){subm(mulm(a.c, b.c), mulm(a.s, b.s)), addm(mulm(a.c, b.s), mulm(a.s, b.c))};
}

static Circ circ_pow(Circ a, int64_t k)
{
	if (k < 0) {
		a.s = subm(0, a.s);     /* the conjugate is the inverse on the circle */
		k = -k;
	}
	Circ r = {1, 0};
	for (; k; k >>= 1, a = circ_mul(a, a))
		if (k & 1)
			r = circ_mul(r, a);
	return r;
}

/* ---- the linear arguments of sin and cos ---- */

enum { MAX_LIN = 64 };

typedef struct {
	int n;
	int sym[MAX_LIN];   /* a symbol, or the index ex_nsyms() for the constant 1 */
	Rat c[MAX_LIN];
} Lin;

static int lin_add(Lin *l, int sym, Rat c)
{
	for (int i = 0; i < l->n; i++)
		if (l->sym[i] == sym) {
			l->c[i] = rat_add(l->c[i], c);
			return 1;
		}
	if (l->n == MAX_LIN)
		return 0;
	l->sym[l->n] = sym;
	l->c[l->n++] = c;
	return 1;
}

/* e * scale into l: 0 when e is not linear. */
static int linear(Node *e, Rat scale, Lin *l)
{
	switch (e->kind) {
	case EX_NUM:
		return lin_add(l, ex_nsyms(), rat_mul(scale, e->num));
	case EX_SYM:
		return lin_add(l, e->op, scale);
	case EX_ADD:
		for (int i = 0; i < e->nargs; i++)
			if (!linear(e->args[i], scale, l))
				return 0;
		return 1;
	case EX_MUL: {
		Node *rest = NULL;
		for (int i = 0; i < e->nargs; i++) {
			if (e->args[i]->kind == EX_NUM)
				scale = rat_mul(scale, e->args[i]->num);
			else if (rest)
				return 0;
			else
				rest = e->args[i];
		}
		return rest ? linear(rest, scale, l) : lin_add(l, ex_nsyms(), scale);
	}
	default:
		return 0;
	}
}

/* ---- the pass over the DAG: the class, the degree bound, the denominators ---- */

typedef struct {
	uint32_t cap;
	unsigned char *seen, *outside;
	uint64_t *deg, *neg;        /* saturating bounds: positive degree, negative exponents */
	int64_t *den;               /* per symbol (and the constant 1): the common denominator */
	/* per point */
	uint64_t *val;
	uint32_t *stamp, cur;
	uint64_t *x;                /* per symbol: its value */
	Circ *w;                    /* per symbol (and 1): its point on the circle */
	uint64_t rng;
} Pass;

static uint64_t sat_add(uint64_t a, uint64_t b)
{
	return a + b < a ? UINT64_MAX : a + b;
}

static uint64_t sat_mul(uint64_t a, uint64_t b)
{
	return b && a > UINT64_MAX / b ? UINT64_MAX : a * b;
}

static int64_t gcd64(int64_t a, int64_t b)
{
	while (b) {
		int64_t t = a % b;
		a = b;
		b = t;
	}
	return a < 0 ? -a : a;
}

static int is_pi(int sym)
{
	return sym < ex_nsyms() && ex_sym_info(sym)->cls == SYM_PI;
}

/* Which nodes are outside the class, and the common denominator of each symbol's
 * coefficients in the arguments of sin and cos. */
static void scan(Pass *ps, Node *e)
{
	uint32_t id = e->id;
	if (ps->seen[id])
		return;
	ps->seen[id] = 1;
	int out = 0;
	switch (e->kind) {
	case EX_NUM:
	case EX_SYM:
		break;
	case EX_ADD:
	case EX_MUL:
		for (int i = 0; i < e->nargs; i++) {
			scan(ps, e->args[i]);
			out |= ps->outside[e->args[i]->id];
		}
		break;
	case EX_POW: {
		Node *b = e->args[0], *k = e->args[1];
		scan(ps, b);
		out = ps->outside[b->id] || k->kind != EX_NUM || k->num.den != 1 ||
		      (k->num.num < 0 && b->kind != EX_SYM);
		break;
	}
	case EX_FN: {
		Lin l = {0};
		if ((e->op != FN_SIN && e->op != FN_COS) || !linear(e->args[0], rat(1, 1), &l)) {
			out = 1;
			break;
		}
		for (int i = 0; i < l.n && !out; i++) {
			int s = l.sym[i];
			if (!l.c[i].num || (is_pi(s) && l.c[i].den <= 2))
				continue;
			int64_t d = ps->den[s], g = gcd64(d, l.c[i].den);
			if (d / g > INT64_MAX / l.c[i].den)
				out = 1;
			else
				ps->den[s] = d / g * l.c[i].den;
		}
		break;
	}
	}
	ps->outside[id] = (unsigned char)out;
}

/* The degree of sin or cos of l in the circle variables, once every denominator is known. */
static uint64_t trig_degree(const Pass *ps, const Lin *l)
{
	uint64_t d = 0;
	for (int i = 0; i < l->n; i++) {
		int s = l->sym[i];
		if (!l->c[i].num || (is_pi(s) && l->c[i].den <= 2))
			continue;
		Rat k = rat_mul(l->c[i], rat(ps->den[s], 1));
		d = sat_add(d, (uint64_t)(k.num < 0 ? -k.num : k.num));
	}
	return d;
}

/* The degree bounds of a node of the class, once the denominators are final: deg, the total
 * degree in the symbols and the circle variables, and neg, the symbols' negative exponents. */
static void degree(Pass *ps, Node *e, unsigned char *done)
{
	if (done[e->id] || ps->outside[e->id])
		return;
	done[e->id] = 1;
	uint64_t deg = 0, neg = 0;
	switch (e->kind) {
	case EX_NUM:
		break;
	case EX_SYM:
		deg = 1;
		break;
	case EX_ADD:
	case EX_MUL:
		for (int i = 0; i < e->nargs; i++) {
			Node *a = e->args[i];
			degree(ps, a, done);
			if (e->kind == EX_ADD) {
				deg = deg > ps->deg[a->id] ? deg : ps->deg[a->id];
				neg = neg > ps->neg[a->id] ? neg : ps->neg[a->id];
			} else {
				deg = sat_add(deg, ps->deg[a->id]);
				neg = sat_add(neg, ps->neg[a->id]);
			}
		}
		break;
	case EX_POW: {
		Node *b = e->args[0];
		int64_t k = e->args[1]->num.num;
		degree(ps, b, done);
		if (k < 0) {
			neg = (uint64_t)-k;
		} else {
			deg = sat_mul(ps->deg[b->id], (uint64_t)k);
			neg = sat_mul(ps->neg[b->id], (uint64_t)k);
		}
		break;
	}
	case EX_FN: {
		Lin l = {0};
		linear(e->args[0], rat(1, 1), &l);
		deg = trig_degree(ps, &l);
		break;
	}
	}
	ps->deg[e->id] = deg;
	ps->neg[e->id] = neg;
}

/* ---- evaluation at one point ---- */

static uint64_t next(uint64_t *rng)
{
	uint64_t z = (*rng += 0x9e3779b97f4a7c15ull);
	z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
	z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
	return z ^ (z >> 31);
}

static uint64_t uniform(uint64_t *rng)
{
	uint64_t v;
	do
		v = next(rng) >> 3;
	while (v >= P);
	return v;
}

/* A symbol's random value, nonzero (a negative power may need it), and its random angle. */
static void random_symbol(uint64_t *rng, uint64_t *x, Circ *w)
{
	do
		*x = uniform(rng);
	while (!*x);
	uint64_t t = uniform(rng), t2 = mulm(t, t), r = invm(addm(1, t2));
	*w = (Circ){mulm(subm(1, t2), r), mulm(addm(t, t), r)};
}

/* A new point: every symbol's value and angle, and the constant 1's angle. */
static void new_point(Pass *ps, int nsyms)
{
	for (int s = 0; s <= nsyms; s++)
		random_symbol(&ps->rng, &ps->x[s], &ps->w[s]);
	ps->cur++;
}

/* The point of the circle at the angle l: each symbol's angle w[s] taken k times, k its
 * coefficient times den[s] (den NULL: 1), the constant 1's angle one, half-integer multiples of
 * pi as quarter turns.  0 where a k is not an integer. */
static int angle(const Lin *l, const int64_t *den, const Circ *w, Circ one, Circ *z)
{
	*z = (Circ){1, 0};
	for (int i = 0; i < l->n; i++) {
		int s = l->sym[i];
		if (!l->c[i].num)
			continue;
		if (is_pi(s) && l->c[i].den <= 2) {
			/* a multiple of pi/2: a quarter turn i^k */
			int64_t k = (l->c[i].num * (2 / l->c[i].den)) % 4;
			*z = circ_mul(*z, circ_pow((Circ){0, 1}, k < 0 ? k + 4 : k));
			continue;
		}
		Rat k = den ? rat_mul(l->c[i], rat(den[s], 1)) : l->c[i];
		if (k.den != 1)
			return 0;
		*z = circ_mul(*z, circ_pow(s == ex_nsyms() ? one : w[s], k.num));
	}
	return 1;
}

static uint64_t value(Pass *ps, Node *e)
{
	uint32_t id = e->id;
	if (ps->stamp[id] == ps->cur)
		return ps->val[id];
	uint64_t v = 0;
	switch (e->kind) {
	case EX_NUM:
		v = mulm(of_int(e->num.num), invm(of_int(e->num.den)));
		break;
	case EX_SYM:
		v = ps->x[e->op];
		break;
	case EX_ADD:
		for (int i = 0; i < e->nargs; i++)
			v = addm(v, value(ps, e->args[i]));
		break;
	case EX_MUL:
		v = 1;
		for (int i = 0; i < e->nargs; i++)
			v = mulm(v, value(ps, e->args[i]));
		break;
	case EX_POW: {
		int64_t k = e->args[1]->num.num;
		uint64_t b = value(ps, e->args[0]);
		v = k < 0 ? invm(powm(b, (uint64_t)-k)) : powm(b, (uint64_t)k);
		break;
	}
	case EX_FN: {
		Lin l = {0};
		Circ z;
		linear(e->args[0], rat(1, 1), &l);
		angle(&l, ps->den, ps->w, ps->w[ex_nsyms()], &z);
		v = e->op == FN_SIN ? z.s : z.c;
		break;
	}
	}
	ps->stamp[id] = ps->cur;
	ps->val[id] = v;
	return v;
}

double ident_compare(Node **a, Node **b, int n, signed char *verdict)
{
	uint32_t cap = ex_count();
	int nsyms = ex_nsyms();
	size_t top = scratch_mark();
	Pass ps = {.cap = cap, .rng = 0x2545f4914f6cdd1dull};
	ps.seen = scratch_alloc(cap);
	ps.outside = scratch_alloc(cap);
	ps.deg = scratch_alloc(sizeof *ps.deg * cap);
	ps.neg = scratch_alloc(sizeof *ps.neg * cap);
	ps.den = scratch_alloc(sizeof *ps.den * (size_t)(nsyms + 1));
	for (int s = 0; s <= nsyms; s++)
		ps.den[s] = 1;
	for (int i = 0; i < n; i++) {
		scan(&ps, a[i]);
		scan(&ps, b[i]);
	}
	unsigned char *done = scratch_alloc(cap);
	uint64_t worst = 0;
	for (int i = 0; i < n; i++) {
		degree(&ps, a[i], done);
		degree(&ps, b[i], done);
		int out = ps.outside[a[i]->id] || ps.outside[b[i]->id];
		verdict[i] = out ? -1 : a[i] == b[i] ? 1 : 2;   /* 2: undecided yet */
		if (verdict[i] != 2)
			continue;
		/* the cleared numerator of a - b: twice the circle degrees, plus the symbols' */
		uint64_t d = sat_add(sat_mul(2, sat_add(ps.deg[a[i]->id], ps.deg[b[i]->id])),
		                     sat_add(ps.neg[a[i]->id], ps.neg[b[i]->id]));
		worst = d > worst ? d : worst;
	}
	ps.val = scratch_alloc(sizeof *ps.val * cap);
	ps.stamp = scratch_alloc(sizeof *ps.stamp * cap);
	ps.x = scratch_alloc(sizeof *ps.x * (size_t)(nsyms + 1));
	ps.w = scratch_alloc(sizeof *ps.w * (size_t)(nsyms + 1));
	for (int k = 0; k < IDENT_POINTS; k++) {
		new_point(&ps, nsyms);
		for (int i = 0; i < n; i++)
			if (verdict[i] == 2 && value(&ps, a[i]) != value(&ps, b[i]))
				verdict[i] = 0;
	}
	for (int i = 0; i < n; i++)
		if (verdict[i] == 2)
			verdict[i] = 1;
	scratch_release(top);
	/* the chance that some "equal" is wrong: at most n (d / p)^points */
	double per = (double)worst / (double)P;
	return worst ? fmin(1.0, n * pow(per, IDENT_POINTS)) : 0.0;
}

/* ---- fingerprints: every node's values at two fixed random points ---- */

enum { FP_UNKNOWN, FP_KNOWN, FP_OUTSIDE };

static struct {
	uint32_t cap;               /* nodes that state and val hold */
	unsigned char *state;       /* per node: FP_UNKNOWN, FP_KNOWN or FP_OUTSIDE */
	uint64_t (*val)[2];
	int nsyms;                  /* symbols that x and w hold */
	uint64_t *x[2];             /* per point, per symbol: its value */
	Circ *w[2], one[2];         /* per point: the symbols' angles, and the constant 1's */
	uint64_t rng;
} fp;

void ident_fp_reset(void)
{
	util_tables((1 + sizeof *fp.val) * fp.cap +
	            2 * (sizeof *fp.x[0] + sizeof *fp.w[0]) * (size_t)fp.nsyms, 0);
	free(fp.state);
	free(fp.val);
	for (int k = 0; k < 2; k++) {
		free(fp.x[k]);
		free(fp.w[k]);
	}
	memset(&fp, 0, sizeof fp);
}

/* p from old to size bytes, counted against the memory limit */
static void *grown(void *p, size_t old, size_t size)
{
	util_tables(old, size);
	void *q = realloc(p, size);
	if (!q)
		fatal("out of memory (fingerprints of %u nodes)", ex_count());
	return q;
}

/* Room for every node and symbol made so far; new symbols get their random values. */
static void fp_room(void)
{
	if (!fp.rng) {
		fp.rng = 0x9d2c5680a4f1b3e7ull;
		for (int k = 0; k < 2; k++) {
			uint64_t x;
			random_symbol(&fp.rng, &x, &fp.one[k]);
		}
	}
	if (ex_count() > fp.cap) {
		uint32_t cap = ex_count() + ex_count() / 2 + 1024;
		fp.state = grown(fp.state, fp.cap, cap);
		memset(fp.state + fp.cap, FP_UNKNOWN, cap - fp.cap);
		fp.val = grown(fp.val, sizeof *fp.val * fp.cap, sizeof *fp.val * cap);
		fp.cap = cap;
	}
	int nsyms = ex_nsyms();
	if (nsyms > fp.nsyms) {
		for (int k = 0; k < 2; k++) {
			fp.x[k] = grown(fp.x[k], sizeof *fp.x[k] * (size_t)fp.nsyms,
			                sizeof *fp.x[k] * (size_t)nsyms);
			fp.w[k] = grown(fp.w[k], sizeof *fp.w[k] * (size_t)fp.nsyms,
			                sizeof *fp.w[k] * (size_t)nsyms);
		}
		for (int s = fp.nsyms; s < nsyms; s++)
			for (int k = 0; k < 2; k++)
				random_symbol(&fp.rng, &fp.x[k][s], &fp.w[k][s]);
		fp.nsyms = nsyms;
	}
}

static int fp_value(Node *e, uint64_t v[2])
{
	uint32_t id = e->id;
	if (fp.state[id] != FP_UNKNOWN) {
		v[0] = fp.val[id][0];
		v[1] = fp.val[id][1];
		return fp.state[id] == FP_KNOWN;
	}
	uint64_t a[2];
	int ok = 1;
	switch (e->kind) {
	case EX_NUM:
		v[0] = v[1] = mulm(of_int(e->num.num), invm(of_int(e->num.den)));
		break;
	case EX_SYM:
		v[0] = fp.x[0][e->op];
		v[1] = fp.x[1][e->op];
		break;
	case EX_ADD:
	case EX_MUL:
		v[0] = v[1] = e->kind == EX_MUL;
		for (int i = 0; i < e->nargs && ok; i++) {
			ok = fp_value(e->args[i], a);
			for (int k = 0; k < 2; k++)
				v[k] = e->kind == EX_MUL ? mulm(v[k], a[k]) : addm(v[k], a[k]);
		}
		break;
	case EX_POW: {
		Node *n = e->args[1];
		int64_t k = n->num.num;
		ok = n->kind == EX_NUM && n->num.den == 1 && (k >= 0 || e->args[0]->kind == EX_SYM) &&
		     fp_value(e->args[0], a);
		for (int j = 0; j < 2 && ok; j++)
			v[j] = k < 0 ? invm(powm(a[j], (uint64_t)-k)) : powm(a[j], (uint64_t)k);
		break;
	}
	case EX_FN: {
		Lin l = {0};
		Circ z[2];
		ok = (e->op == FN_SIN || e->op == FN_COS) && linear(e->args[0], rat(1, 1), &l);
		for (int k = 0; k < 2 && ok; k++) {
			ok = angle(&l, NULL, fp.w[k], fp.one[k], &z[k]);
			v[k] = e->op == FN_SIN ? z[k].s : z[k].c;
		}
		break;
	}
	}
	fp.state[id] = ok ? FP_KNOWN : FP_OUTSIDE;
	fp.val[id][0] = v[0];
	fp.val[id][1] = v[1];
	return ok;
}

int ident_fp(Node *e, uint64_t v[2])
{
	fp_room();
	return fp_value(e, v);
}
