/*
 * canon.c: the canonical form.
 *
 * Requires: any DAG.  Produces: for every expression, a node that encodes its normal form, so
 * that two expressions with the same normal form give the same pointer; the forms themselves
 * (CanonForm) with their derivatives taken term by term, for derivations that work on them.
 *
 * The normal form is a sum of terms  c * m * t  with c an exact rational, m a monomial (product of
 * variables with nonzero integer exponents: symbols and atoms) and t either nothing or one sin or
 * cos of a normalised linear combination of coordinates, parameters, pi and 1.  Products of trig
 * factors are turned into sums, so every trig polynomial has exactly one such form.  Functions
 * outside that class (tan, exp, log, sqrt, abs, sign, min, max, atan2, non-integer powers,
 * negative powers of sums, sin or cos of nonlinear arguments, sin or cos of the time) become
 * atoms: variables whose arguments are themselves canonical.  A form with atoms is still a
 * valid rewriting, but two equal expressions may then have different forms; canon_has_atoms
 * says when that can happen.
 *
 * A linear argument L is normalised as follows: its first term (in symbol order, constant last)
 * has a positive coefficient, sin(-L) = -sin(L), cos(-L) = cos(L); and its multiple of pi lies in
 * [0, 1/2) by the shifts sin(L + pi) = -sin(L) and sin(L + pi/2) = cos(L), cos(L + pi/2) = -sin(L).
 *
 * A 3-D model's forms are made in the product mode (canon_set_product, after canon_reset):
 * there sin and cos of a linear argument are expanded by the addition formulas into products of
 * sin and cos of its single terms (an integer multiple n v by the multiple-angle formulas in v,
 * a constant or a fractional multiple c v as an angle of its own), which are monomial variables,
 * and sin^2 is rewritten 1 - cos^2 wherever it arises.  That keeps the products of the
 * rotations of different joints as products: a chain's orientations have as many terms as the
 * product of their rotations has, where the sums of angles of the planar form would double them
 * at every joint.  The basis (powers of cos, times sin or not, per angle) is unique for
 * independent angles; angles that are fractions of one another (v and v/2) are not reduced
 * against each other, so there equal expressions may compare different (never the reverse).
 *
 * Breaks: the order of node creation (the forms are memoised per node and built on first use),
 * which fixes the order of the terms the emitter prints: canonicalise in the same order to get
 * the same files.  canon_reset (called by the pipeline) forgets every form; canon_forget only
 * the polynomials (in the side arena), which come back as the same nodes.
 */
#include "eomgen.h"

#include <assert.h>
#include <stdlib.h>
#include <string.h>

/* ---- monomials ---- */

typedef struct {
	Node *v;
	int64_t e;
} Factor;

typedef struct Mono Mono;
struct Mono {
	uint32_t id;
	int n;
	uint64_t hash;
	Node *node;
	Mono *chain;        /* next in its interning bucket list */
	Factor f[];         /* ordered by v->id; in the monomial, one cache line less to compare */
};

/* ---- linear arguments of sin and cos ---- */

typedef struct {
	Node *v;            /* a symbol (coordinate, parameter, pi); NULL for the constant 1 */
	Rat c;
} LinTerm;

typedef struct Lin Lin;
struct Lin {
	uint32_t id;
	uint64_t hash;
	int n;
	LinTerm *t;         /* ordered by v->id, constant last */
	Node *node;
	Lin *chain;
};

enum { TRIG_NONE, TRIG_SIN, TRIG_COS };

typedef struct {
	Rat c;
	Mono *m;
	int trig;
	Lin *arg;           /* NULL iff trig == TRIG_NONE */
} Term;

struct CanonForm {
	int n;
	Term *t;            /* ordered by (arg id, trig, mono id), like terms merged, no zeros */
	Node *node;
};
typedef CanonForm Poly;

/* A normalised trig factor: sign * kind(arg); kind TRIG_NONE means the constant sign. */
typedef struct {
	int sign, kind;
	Lin *arg;
} Trig;

static Mono *mono_divide(Mono *m, Node *v, int64_t k);
static Map mono_tab, lin_tab, lin_cache;
static Map elem_tab;    /* product mode: sin and cos of single angles, by node id, to their partner */
static int product_mode;
static uint32_t nmono, nlin;
static Mono *one;
static Poly **memo;     /* by node id */
static uint32_t memo_cap;

static uint64_t hash_words(uint64_t h, uint64_t v)
{
	return (h ^ v) * 0x100000001b3ull + (h >> 29);
}

/* ---- interning ---- */

static Mono *mono_intern(const Factor *f, int n)
{
	uint64_t h = 0xcbf29ce484222325ull;
	for (int i = 0; i < n; i++)
		h = hash_words(hash_words(h, f[i].v->id), (uint64_t)f[i].e);
	Mono *head = map_get(&mono_tab, h);
	for (Mono *m = head; m; m = m->chain) {
		if (m->n != n)
			continue;
		int same = 1;
		for (int i = 0; i < n && same; i++)
			same = m->f[i].v == f[i].v && m->f[i].e == f[i].e;
		if (same)
			return m;
	}
	Mono *m = arena_alloc(sizeof *m + sizeof(Factor) * (size_t)n);
	m->id = nmono++;
	m->hash = h;
	m->n = n;
	if (n)
		memcpy(m->f, f, sizeof(Factor) * (size_t)n);
	m->chain = head;
	map_put(&mono_tab, h, m);
	if (!n)
		one = m;
	return m;
}

/* The monomial 1 lives in the arena: made anew after every reset. */
static Mono *unit(void)
{
	if (!one)
		one = mono_intern(NULL, 0);
	return one;
}

static Mono *mono_var(Node *v, int64_t e)
{
	Factor f = {v, e};
	return mono_intern(&f, 1);
}

/* a b, merged afresh each time: a table of the products made (1.9 million of them on a 100-link
 * chain, 64 MB) cost more in cache misses than the merge and the interning it saved. */
static Mono *mono_mul(Mono *a, Mono *b)
{
	if (a == one)
		return b;
	if (b == one)
		return a;
	Factor buf[32];
	int cap = a->n + b->n;
	Factor *f = cap > 32 ? arena_alloc(sizeof *f * (size_t)cap) : buf;
	int i = 0, j = 0, n = 0;
	while (i < a->n || j < b->n) {
		if (j == b->n || (i < a->n && a->f[i].v->id < b->f[j].v->id))
			f[n++] = a->f[i++];
		else if (i == a->n || b->f[j].v->id < a->f[i].v->id)
			f[n++] = b->f[j++];
		else {
			int64_t e;
			if (__builtin_add_overflow(a->f[i].e, b->f[j].e, &e))
				fatal("exponent overflow");
			if (e)
				f[n++] = (Factor){a->f[i].v, e};
			i++;
			j++;
		}
	}
	return mono_intern(f, n);
}

static Mono *mono_pow(Mono *a, int64_t k)
{
	Factor buf[32];
	Factor *f = a->n > 32 ? arena_alloc(sizeof *f * (size_t)a->n) : buf;
	for (int i = 0; i < a->n; i++) {
		f[i].v = a->f[i].v;
		if (__builtin_mul_overflow(a->f[i].e, k, &f[i].e))
			fatal("exponent overflow");
	}
	return mono_intern(f, a->n);
}

static int lt_order(const LinTerm *a, const LinTerm *b)
{
	if (!a->v || !b->v)
		return !a->v - !b->v;
	return (a->v->id > b->v->id) - (a->v->id < b->v->id);
}

static Lin *lin_intern(LinTerm *t, int n)
{
	uint64_t h = 0x84222325cbf29ce4ull;
	for (int i = 0; i < n; i++) {
		h = hash_words(h, t[i].v ? t[i].v->id + 1u : 0);
		h = hash_words(hash_words(h, (uint64_t)t[i].c.num), (uint64_t)t[i].c.den);
	}
	Lin *head = map_get(&lin_tab, h);
	for (Lin *l = head; l; l = l->chain) {
		if (l->n != n)
			continue;
		int same = 1;
		for (int i = 0; i < n && same; i++)
			same = l->t[i].v == t[i].v && l->t[i].c.num == t[i].c.num &&
			       l->t[i].c.den == t[i].c.den;
		if (same)
			return l;
	}
	Lin *l = arena_alloc(sizeof *l);
	l->id = nlin++;
	l->hash = h;
	l->n = n;
	l->t = arena_alloc(sizeof(LinTerm) * (size_t)(n ? n : 1));
	memcpy(l->t, t, sizeof(LinTerm) * (size_t)n);
	l->chain = head;
	map_put(&lin_tab, h, l);
	return l;
}

static int is_pi(const Node *v)
{
	return v && v->kind == EX_SYM && ex_sym_info(v->op)->cls == SYM_PI;
}

/* Normalise kind(sum t[0..n)) into sign * kind'(L); t is ordered and merged, may be changed. */
static Trig trig_normalize(int kind, LinTerm *t, int n)
{
	Rat pc = rat(0, 1);
	int w = 0;
	for (int i = 0; i < n; i++) {
		if (!t[i].c.num)
			continue;
		if (is_pi(t[i].v))
			pc = t[i].c;
		else
			t[w++] = t[i];
	}
	n = w;
	int sign = 1;
	if (n && t[0].c.num < 0) {
		for (int i = 0; i < n; i++)
			t[i].c = rat_neg(t[i].c);
		pc = rat_neg(pc);
		if (kind == TRIG_SIN)
			sign = -sign;
	}
	/* pc mod 2 into [0, 2), then the shifts by pi and pi/2. */
	int64_t q = pc.num / (2 * pc.den);
	pc = rat_sub(pc, rat(2 * q, 1));
	if (pc.num < 0)
		pc = rat_add(pc, rat(2, 1));
	if (rat_cmp(pc, rat(1, 1)) >= 0) {
		pc = rat_sub(pc, rat(1, 1));
		sign = -sign;
	}
	if (rat_cmp(pc, rat(1, 2)) >= 0) {
		pc = rat_sub(pc, rat(1, 2));
		if (kind == TRIG_COS)
			sign = -sign;
		kind = kind == TRIG_SIN ? TRIG_COS : TRIG_SIN;
	}
	if (!n && !pc.num)
		return (Trig){kind == TRIG_COS ? sign : 0, TRIG_NONE, NULL};
	if (pc.num) {
		/* pi goes in symbol order among the other terms; the constant stays last. */
		LinTerm *u = arena_alloc(sizeof *u * (size_t)(n + 1));
		int k = 0, placed = 0;
		for (int i = 0; i < n; i++) {
			if (!placed && (!t[i].v || t[i].v->id > ex_sym(0)->id)) {
				u[k++] = (LinTerm){ex_sym(0), pc};
				placed = 1;
			}
			u[k++] = t[i];
		}
		if (!placed)
			u[k++] = (LinTerm){ex_sym(0), pc};
		return (Trig){sign, kind, lin_intern(u, k)};
	}
	return (Trig){sign, kind, lin_intern(t, n)};
}

/* a + s*b, normalised, for kind; cached since the same angle sums recur across cells. */
static Trig lin_combine(int kind, Lin *a, Lin *b, int s)
{
	uint64_t key = (uint64_t)a->id << 34 | (uint64_t)b->id << 2 | (uint64_t)(s < 0) << 1 |
	               (uint64_t)(kind == TRIG_COS);
	Trig *hit = map_get(&lin_cache, key);
	if (hit)
		return *hit;
	LinTerm buf[32];
	int cap = a->n + b->n;
	LinTerm *t = cap > 32 ? arena_alloc(sizeof *t * (size_t)cap) : buf;
	int i = 0, j = 0, n = 0;
	while (i < a->n || j < b->n) {
		int c = i == a->n ? 1 : j == b->n ? -1 : lt_order(&a->t[i], &b->t[j]);
		if (c < 0)
			t[n++] = a->t[i++];
		else if (c > 0) {
			t[n] = b->t[j++];
			if (s < 0)
				t[n].c = rat_neg(t[n].c);
			n++;
		} else {
			t[n] = a->t[i];
			t[n].c = s < 0 ? rat_sub(a->t[i].c, b->t[j].c) : rat_add(a->t[i].c, b->t[j].c);
			if (t[n].c.num)
				n++;
			i++;
			j++;
		}
	}
	Trig r = trig_normalize(kind, t, n);
	Trig *store = arena_alloc(sizeof *store);
	*store = r;
	map_put(&lin_cache, key, store);
	return r;
}

/* ---- polynomials ---- */

static int term_order(const void *pa, const void *pb)
{
	const Term *a = pa, *b = pb;
	uint32_t xa = a->arg ? a->arg->id + 1 : 0, xb = b->arg ? b->arg->id + 1 : 0;
	if (xa != xb)
		return xa < xb ? -1 : 1;
	if (a->trig != b->trig)
		return a->trig < b->trig ? -1 : 1;
	return (a->m->id > b->m->id) - (a->m->id < b->m->id);
}

/* A term's place in term_order, in two words, for sort_terms. */
typedef struct {
	uint64_t hi;        /* arg id + 1 (0: no trig), then trig */
	uint32_t lo;        /* mono id */
	uint32_t at;        /* its index before the sort */
} TermKey;

static int key_less(const TermKey *a, const TermKey *b)
{
	return a->hi != b->hi ? a->hi < b->hi : a->lo < b->lo;
}

/* t[0..n) in term_order: a bottom-up merge sort of 16-byte keys, the terms moved once at the
 * end (qsort of the 40-byte terms through term_order was a tenth of a 100-link chain's
 * generation).  Equal keys are like terms, merged by collect, so their order is free. */
static void sort_terms(Term *t, int n)
{
	if (n < 2)
		return;
	size_t top = scratch_mark();
	TermKey *a = scratch_alloc_raw(sizeof *a * (size_t)n), *b = scratch_alloc_raw(sizeof *b * (size_t)n);
	for (int i = 0; i < n; i++) {
		uint64_t arg = t[i].arg ? (uint64_t)t[i].arg->id + 1 : 0;
		a[i] = (TermKey){arg << 2 | (uint64_t)t[i].trig, t[i].m->id, (uint32_t)i};
	}
	for (int w = 1; w < n; w *= 2) {
		for (int lo = 0; lo < n; lo += 2 * w) {
			int mid = lo + w < n ? lo + w : n, hi = lo + 2 * w < n ? lo + 2 * w : n;
			int i = lo, j = mid, k = lo;
			while (i < mid && j < hi)
				b[k++] = key_less(&a[j], &a[i]) ? a[j++] : a[i++];
			while (i < mid)
				b[k++] = a[i++];
			while (j < hi)
				b[k++] = a[j++];
		}
		TermKey *s = a;
		a = b;
		b = s;
	}
	Term *sorted = scratch_alloc_raw(sizeof *sorted * (size_t)n);
	for (int i = 0; i < n; i++)
		sorted[i] = t[a[i].at];
	memcpy(t, sorted, sizeof *t * (size_t)n);
	scratch_release(top);
}

/* Sort and merge like terms in place; returns the new count. */
static int collect(Term *t, int n)
{
	sort_terms(t, n);
	int w = 0;
	for (int i = 0; i < n; i++) {
		if (w && term_order(&t[w - 1], &t[i]) == 0)
			t[w - 1].c = rat_add(t[w - 1].c, t[i].c);
		else
			t[w++] = t[i];
	}
	int k = 0;
	for (int i = 0; i < w; i++)
		if (t[i].c.num)
			t[k++] = t[i];
	return k;
}

static Poly *poly_make(Term *t, int n)
{
	if (n > CANON_MAX_TERMS)
		fatal("expression too large: more than %d terms in canonical form", CANON_MAX_TERMS);
	Poly *p = side_alloc(sizeof *p);
	p->n = n;
	p->t = side_alloc(sizeof(Term) * (size_t)(n ? n : 1));
	if (n)
		memcpy(p->t, t, sizeof(Term) * (size_t)n);
	return p;
}

static Poly *poly_const(Rat c)
{
	Term t = {c, unit(), TRIG_NONE, NULL};
	return poly_make(&t, c.num ? 1 : 0);
}

static Poly *poly_var(Node *v)
{
	Term t = {rat(1, 1), mono_var(v, 1), TRIG_NONE, NULL};
	return poly_make(&t, 1);
}

/* Append the product of two terms (one or two terms, by product-to-sum) to out. */
static int term_mul(const Term *a, const Term *b, Term *out)
{
	Rat c = rat_mul(a->c, b->c);
	Mono *m = mono_mul(a->m, b->m);
	if (a->trig == TRIG_NONE || b->trig == TRIG_NONE) {
		const Term *t = a->trig == TRIG_NONE ? b : a;
		out[0] = (Term){c, m, t->trig, t->arg};
		return 1;
	}
	/*
	 * sin a sin b = (cos(a-b) - cos(a+b))/2    cos a cos b = (cos(a-b) + cos(a+b))/2
	 * sin a cos b = (sin(a+b) + sin(a-b))/2    cos a sin b = (sin(a+b) - sin(a-b))/2
	 */
	Rat h = rat_mul(c, rat(1, 2));
	int ka, sa, sd;
	if (a->trig == TRIG_SIN && b->trig == TRIG_SIN)
		ka = TRIG_COS, sa = -1, sd = 1;
	else if (a->trig == TRIG_COS && b->trig == TRIG_COS)
		ka = TRIG_COS, sa = 1, sd = 1;
	else if (a->trig == TRIG_SIN)
		ka = TRIG_SIN, sa = 1, sd = 1;
	else
		ka = TRIG_SIN, sa = 1, sd = -1;
	Trig s = lin_combine(ka, a->arg, b->arg, 1);
	Trig d = lin_combine(ka, a->arg, b->arg, -1);
	int n = 0;
	if (s.sign)
		out[n++] = (Term){sa * s.sign > 0 ? h : rat_neg(h), m, s.kind, s.arg};
	if (d.sign)
		out[n++] = (Term){sd * d.sign > 0 ? h : rat_neg(h), m, d.kind, d.arg};
	return n;
}

/* Product mode: the exponent of the first sin factor of m that is 2 or more, with its cos. */
static int square_of_sin(const Mono *m, int *at, Node **cosine)
{
	for (int i = 0; i < m->n; i++) {
		if (m->f[i].e < 2)
			continue;
		Node *v = m->f[i].v;
		if (v->kind != EX_FN || v->op != FN_SIN)
			continue;
		Node *c = map_get(&elem_tab, v->id);
		if (c) {
			*at = i;
			*cosine = c;
			return 1;
		}
	}
	return 0;
}

/* Product mode: the terms t[0..n) with every sin^2 of a single angle rewritten 1 - cos^2,
 * collected. */
static Poly *reduce_squares(const Term *t, int n)
{
	size_t cap = (size_t)n + 16, top = scratch_mark();
	Term *w = scratch_alloc(sizeof *w * cap);
	memcpy(w, t, sizeof *w * (size_t)n);
	size_t k = (size_t)n;
	for (size_t i = 0; i < k;) {
		int at;
		Node *c;
		if (!square_of_sin(w[i].m, &at, &c)) {
			i++;
			continue;
		}
		if (k == cap) {
			w = scratch_grow(w, sizeof *w * cap, sizeof *w * cap * 2);
			cap *= 2;
		}
		Mono *rest = mono_divide(w[i].m, w[i].m->f[at].v, 2);
		w[k] = (Term){rat_neg(w[i].c), mono_mul(rest, mono_var(c, 2)), TRIG_NONE, NULL};
		w[i].m = rest;
		k++;
	}
	if (k > (size_t)CANON_MAX_TERMS * 2)
		fatal("expression too large: more than %d terms in canonical form", CANON_MAX_TERMS);
	int m = collect(w, (int)k);
	Poly *p = poly_make(w, m);
	scratch_release(top);
	return p;
}

/* a b; with transient set (and not in the product mode), a product that the caller is about
 * to multiply again: left in the scratch arena, for the caller to release. */
static Poly *poly_mul_as(const Poly *a, const Poly *b, int transient)
{
	if (!a->n || !b->n)
		return poly_const(rat(0, 1));
	/* Each pair of terms gives one or two (a product of trig factors is a sum of two). */
	size_t pairs = (size_t)a->n * (size_t)b->n, cap = pairs * 2;
	if (pairs > (size_t)CANON_MAX_TERMS)
		fatal("expression too large: a product of %d by %d terms has more than %d term "
		      "products, the limit of terms in a canonical form", a->n, b->n, CANON_MAX_TERMS);
	transient &= !product_mode;
	size_t top = scratch_mark();
	Poly *r = transient ? scratch_alloc(sizeof *r) : NULL;
	Term *t = scratch_alloc_raw(sizeof *t * cap);
	int n = 0;
	if (a == b) {
		/* a square: each pair of distinct terms once, twice over */
		for (int i = 0; i < a->n; i++) {
			n += term_mul(&a->t[i], &a->t[i], t + n);
			for (int j = i + 1; j < a->n; j++) {
				int k = term_mul(&a->t[i], &a->t[j], t + n);
				for (int e = n; e < n + k; e++)
					t[e].c = rat_add(t[e].c, t[e].c);
				n += k;
			}
		}
	} else {
		for (int i = 0; i < a->n; i++)
			for (int j = 0; j < b->n; j++)
				n += term_mul(&a->t[i], &b->t[j], t + n);
	}
	if (transient) {
		n = collect(t, n);
		if (n > CANON_MAX_TERMS)
			fatal("expression too large: more than %d terms in canonical form", CANON_MAX_TERMS);
		*r = (Poly){n, t, NULL};
		return r;
	}
	if (product_mode) {
		Poly *p = reduce_squares(t, n);
		scratch_release(top);
		return p;
	}
	n = collect(t, n);
	Poly *p = poly_make(t, n);
	scratch_release(top);
	return p;
}

static Poly *poly_mul(const Poly *a, const Poly *b)
{
	return poly_mul_as(a, b, 0);
}

static Poly *poly_sum(Poly **ps, int np)
{
	size_t cap = 0;
	for (int i = 0; i < np; i++)
		cap += (size_t)ps[i]->n;
	size_t top = scratch_mark();
	Term *t = scratch_alloc_raw(sizeof *t * cap);
	int n = 0;
	for (int i = 0; i < np; i++) {
		memcpy(t + n, ps[i]->t, sizeof *t * (size_t)ps[i]->n);
		n += ps[i]->n;
	}
	n = collect(t, n);
	Poly *p = poly_make(t, n);
	scratch_release(top);
	return p;
}

static Poly *poly_pow(const Poly *b, int64_t n)
{
	assert(n > 0);
	Poly *r = NULL;
	Poly *x = (Poly *)b;
	while (n) {
		if (n & 1)
			r = r ? poly_mul(r, x) : x;
		n >>= 1;
		if (n)
			x = poly_mul(x, x);
	}
	return r;
}

/* ---- back to nodes ---- */

static Node *mono_node(Mono *m)
{
	if (m->node)
		return m->node;
	Node *buf[32];
	Node **f = m->n > 32 ? arena_alloc(sizeof *f * (size_t)m->n) : buf;
	for (int i = 0; i < m->n; i++) {
		Node *args[2] = {m->f[i].v, ex_int(m->f[i].e)};
		f[i] = m->f[i].e == 1 ? m->f[i].v : ex_raw(EX_POW, 0, args, 2);
	}
	m->node = m->n ? ex_raw(EX_MUL, 0, f, m->n) : ex_int(1);
	return m->node;
}

static Node *lin_node(Lin *l)
{
	if (l->node)
		return l->node;
	Node **t = arena_alloc(sizeof *t * (size_t)l->n);
	for (int i = 0; i < l->n; i++) {
		Node *v = l->t[i].v;
		Rat c = l->t[i].c;
		if (!v)
			t[i] = ex_num(c);
		else if (rat_is(c, 1))
			t[i] = v;
		else {
			Node *args[2] = {ex_num(c), v};
			t[i] = ex_raw(EX_MUL, 0, args, 2);
		}
	}
	l->node = ex_raw(EX_ADD, 0, t, l->n);
	return l->node;
}

static Node *coef_term(Rat c, Mono *m)
{
	if (m == one)
		return ex_num(c);
	Node *mn = mono_node(m);
	if (rat_is(c, 1))
		return mn;
	Node *args[2] = {ex_num(c), mn};
	return ex_raw(EX_MUL, 0, args, 2);
}

static void memo_set(Node *e, Poly *p);

/* A term of a sum being factored: c times the monomial f[0..n), a monomial's own factors or,
 * once a variable has been taken out, a copy in the scratch arena (interned again only at the
 * leaves: the quotients of every level were most of the factoring's time). */
typedef struct {
	Rat c;
	int n;
	const Factor *f;
} CoefTerm;

/* m / v^k; v's exponent in m is at least k > 0. */
static Mono *mono_divide(Mono *m, Node *v, int64_t k)
{
	Factor buf[32];
	Factor *f = m->n > 32 ? arena_alloc(sizeof *f * (size_t)m->n) : buf;
	int n = 0;
	for (int i = 0; i < m->n; i++) {
		f[n] = m->f[i];
		if (f[n].v == v)
			f[n].e -= k;
		if (f[n].e)
			n++;
	}
	return mono_intern(f, n);
}

#define FACTOR_MAX_TERMS 2000
#define FACTOR_MAX_PRODUCT 1000000



/*
 * sum c_i m_i as a node, factored for evaluation: a variable that every term holds is pulled out
 * (to its smallest power), otherwise the variable that most terms hold (in the product mode the
 * first in the order below) splits the sum as v*(...) + (...), recursively.  Shared sub-sums
 * are then shared nodes.  The node expands back to exactly this sum, so the form stays one per
 * polynomial.
 */
/* Product mode: the sum is split by the first variable, in one order for every cell, that two
 * or more of its terms hold: velocities, then sines and cosines of a symbol, other functions,
 * parameters, the rest; within each, by the symbol's number (sin before cos), or by id.  The
 * velocity terms of a force come out as sums of qd_j (sum of qd_k C_jk), and because every
 * cell is split in the same order, the sub-sums two cells have in common are one node. */
static uint64_t var_rank(const Node *v)
{
	uint64_t cls = 4, key = v->id;
	if (v->kind == EX_SYM) {
		SymClass sc = ex_sym_info(v->op)->cls;
		cls = sc == SYM_QD ? 0 : sc == SYM_P ? 3 : 4;
		key = (uint64_t)v->op;
	} else if (v->kind == EX_FN && v->args[0]->kind == EX_SYM &&
	           (v->op == FN_SIN || v->op == FN_COS)) {
		cls = 1;
		key = 2 * (uint64_t)v->args[0]->op + (v->op == FN_COS);
	} else if (v->kind == EX_FN) {
		cls = 2;
	}
	return cls << 40 | key;
}

/* How many terms hold each variable, by node id: split_variable's tally, zero between calls (it
 * clears the entries it set).  malloc'ed, counted against the memory limit (util_tables). */
static uint32_t *held_by;
static uint32_t held_cap;

static void held_reserve(uint32_t ids)
{
	if (ids <= held_cap)
		return;
	uint32_t ncap = held_cap ? held_cap : 1u << 14;
	while (ncap < ids)
		ncap *= 2;
	util_tables(sizeof *held_by * held_cap, sizeof *held_by * ncap);
	uint32_t *nh = calloc(ncap, sizeof *nh);
	if (!nh)
		fatal("out of memory");
	free(held_by);
	held_by = nh;
	held_cap = ncap;
}

/* The variable that splits t[0..n), among those two or more of its terms hold: in the product
 * mode (by_rank) the first by the rule above, else the one the most terms hold, the lowest id
 * among equals; *held: how many terms hold it.  Tallied by node id in one pass (the sums of a
 * chain's forces have many thousands of terms, and sorting their variables was a tenth of a
 * 100-link chain's generation). */
static Node *split_variable(const CoefTerm *t, int n, int by_rank, int *held)
{
	held_reserve(ex_count());
	size_t nv = 0;
	for (int i = 0; i < n; i++)
		nv += (size_t)t[i].n;
	size_t top = scratch_mark();
	Node **v = scratch_alloc_raw(sizeof *v * (nv ? nv : 1));
	size_t nd = 0;      /* the distinct variables, in v[0..nd) */
	for (int i = 0; i < n; i++)
		for (int k = 0; k < t[i].n; k++)
			if (t[i].f[k].e > 0 && !held_by[t[i].f[k].v->id]++)
				v[nd++] = t[i].f[k].v;
	Node *best = NULL;
	int count = 1;
	for (size_t i = 0; i < nd; i++) {
		int c = (int)held_by[v[i]->id];
		held_by[v[i]->id] = 0;
		if (by_rank ? c > 1 && (!best || var_rank(v[i]) < var_rank(best))
		            : c > count || (c == count && best && v[i]->id < best->id)) {
			best = v[i];
			count = c;
		}
	}
	scratch_release(top);
	*held = count;
	return best;
}

static int64_t factor_exponent(const CoefTerm *t, const Node *v)
{
	for (int i = 0; i < t->n; i++)
		if (t->f[i].v == v)
			return t->f[i].e;
	return 0;
}

static Node *leaf_term(const CoefTerm *t)
{
	return coef_term(t->c, mono_intern(t->f, t->n));
}

static Node *factor_sum(CoefTerm *t, int n)
{
	if (n == 1)
		return leaf_term(&t[0]);
	Node *best = NULL;
	int best_held = 0;
	if (product_mode ? n <= FACTOR_MAX_PRODUCT : n <= FACTOR_MAX_TERMS)
		best = split_variable(t, n, product_mode, &best_held);
	if (!best) {
		size_t top = scratch_mark();
		Node **terms = scratch_alloc(sizeof *terms * (size_t)n);
		for (int i = 0; i < n; i++)
			terms[i] = leaf_term(&t[i]);
		Node *sum = ex_raw(EX_ADD, 0, terms, n);
		scratch_release(top);
		return sum;
	}
	size_t top = scratch_mark();
	CoefTerm *with = scratch_alloc_raw(sizeof *with * (size_t)n);
	CoefTerm *rest = scratch_alloc_raw(sizeof *rest * (size_t)n);
	int nw = 0, nr = 0;
	int64_t k = INT64_MAX;
	for (int i = 0; i < n; i++) {
		int64_t e = factor_exponent(&t[i], best);
		if (e > 0 && e < k)
			k = e;
	}
	if (best_held < n)
		k = 1;
	for (int i = 0; i < n; i++) {
		if (factor_exponent(&t[i], best) <= 0) {
			rest[nr++] = t[i];
			continue;
		}
		/* the term divided by best^k: its factors copied, best's exponent lowered */
		Factor *f = scratch_alloc_raw(sizeof *f * (size_t)t[i].n);
		int m = 0;
		for (int j = 0; j < t[i].n; j++) {
			f[m] = t[i].f[j];
			if (f[m].v == best)
				f[m].e -= k;
			if (f[m].e)
				m++;
		}
		with[nw++] = (CoefTerm){t[i].c, m, f};
	}
	Node *args[2] = {mono_node(mono_var(best, k)), factor_sum(with, nw)};
	Node *prod = ex_raw(EX_MUL, 0, args, 2);
	if (nr) {
		Node *sum[2] = {prod, factor_sum(rest, nr)};
		prod = ex_raw(EX_ADD, 0, sum, 2);
	}
	scratch_release(top);
	return prod;
}

/* Terms sharing a trig factor are grouped: (sum of c*m) * trig.  With remember unset the node's
 * form is not memoised (p is transient: in the scratch arena). */
static Node *poly_node_as(Poly *p, int remember)
{
	if (p->node)
		return p->node;
	if (!p->n) {
		p->node = ex_int(0);
		return p->node;
	}
	size_t top = scratch_mark();
	Node **groups = scratch_alloc_raw(sizeof *groups * (size_t)p->n);
	CoefTerm *terms = scratch_alloc_raw(sizeof *terms * (size_t)p->n);
	int ng = 0;
	for (int i = 0; i < p->n;) {
		int j = i, nt = 0;
		while (j < p->n && p->t[j].arg == p->t[i].arg && p->t[j].trig == p->t[i].trig) {
			terms[nt++] = (CoefTerm){p->t[j].c, p->t[j].m->n, p->t[j].m->f};
			j++;
		}
		Node *coef = factor_sum(terms, nt);
		if (p->t[i].trig == TRIG_NONE) {
			groups[ng++] = coef;
		} else {
			/* c*m*trig for a single term, so that its sign stays visible to the emitter */
			Node *tr = ex_fn(p->t[i].trig == TRIG_SIN ? FN_SIN : FN_COS, lin_node(p->t[i].arg));
			Node *args[3];
			int na = 0;
			if (nt == 1 && !rat_is(p->t[i].c, 1))
				args[na++] = ex_num(p->t[i].c);
			if (nt > 1 || p->t[i].m != one)
				args[na++] = nt > 1 ? coef : mono_node(p->t[i].m);
			args[na++] = tr;
			groups[ng++] = ex_raw(EX_MUL, 0, args, na);
		}
		i = j;
	}
	p->node = ex_raw(EX_ADD, 0, groups, ng);
	scratch_release(top);
	if (remember)
		memo_set(p->node, p);
	return p->node;
}

static Node *poly_node(Poly *p)
{
	return poly_node_as(p, 1);
}

/* ---- from nodes ---- */

static Poly *to_poly(Node *e);

static void memo_set(Node *e, Poly *p)
{
	if (e->id >= memo_cap) {
		uint32_t ncap = memo_cap ? memo_cap : 1u << 14;
		while (ncap <= e->id)
			ncap *= 2;
		Poly **nm = util_table_get(sizeof *nm * ncap);
		if (!nm)
			fatal("out of memory");
		if (memo_cap)
			memcpy(nm, memo, sizeof *nm * memo_cap);
		util_table_put(memo, sizeof *memo * memo_cap);
		memo = nm;
		memo_cap = ncap;
	}
	memo[e->id] = p;
}

static Poly *atom(Node *a)
{
	return a->kind == EX_NUM ? poly_const(a->num) : to_poly(a);
}

/* The linear combination that p is, or 0 when p is not linear in q, p, pi with rational
 * coefficients. */
static int as_linear(const Poly *p, LinTerm *out)
{
	for (int i = 0; i < p->n; i++) {
		const Term *t = &p->t[i];
		if (t->trig != TRIG_NONE)
			return 0;
		if (t->m == one) {
			out[i] = (LinTerm){NULL, t->c};
			continue;
		}
		if (t->m->n != 1 || t->m->f[0].e != 1 || t->m->f[0].v->kind != EX_SYM)
			return 0;
		SymClass c = ex_sym_info(t->m->f[0].v->op)->cls;
		if (c != SYM_Q && c != SYM_P && c != SYM_PI)
			return 0;
		out[i] = (LinTerm){t->m->f[0].v, t->c};
	}
	return 1;
}

/* Product mode: sin and cos of the single angle c v (c > 0; v NULL for the constant c), as the
 * monomial variables they are, each registered with its partner. */
static void elem_pair(Node *v, Rat c, Poly **sp, Poly **cp)
{
	LinTerm t = {v, c};
	Node *arg = lin_node(lin_intern(&t, 1));
	Node *s = ex_fn(FN_SIN, arg), *co = ex_fn(FN_COS, arg);
	if (!map_get(&elem_tab, s->id)) {
		map_put(&elem_tab, s->id, co);
		map_put(&elem_tab, co->id, s);
	}
	*sp = poly_var(s);
	*cp = poly_var(co);
}

static Poly *poly_scale(const Poly *a, Rat c)
{
	size_t top = scratch_mark();
	Term *t = scratch_alloc(sizeof *t * (size_t)(a->n ? a->n : 1));
	for (int i = 0; i < a->n; i++) {
		t[i] = a->t[i];
		t[i].c = rat_mul(a->t[i].c, c);
	}
	Poly *p = poly_make(t, c.num ? a->n : 0);
	scratch_release(top);
	return p;
}

/* sin and cos of u + w from those of u and of w. */
static void angle_sum(Poly *su, Poly *cu, Poly *sw, Poly *cw, Poly **s, Poly **c)
{
	Poly *ss[2] = {poly_mul(su, cw), poly_mul(cu, sw)};
	Poly *cc[2] = {poly_mul(cu, cw), poly_scale(poly_mul(su, sw), rat(-1, 1))};
	*s = poly_sum(ss, 2);
	*c = poly_sum(cc, 2);
}

#define MULTIPLE_MAX 64

/* Product mode: sign * kind(L) of a normalised L, by the addition formulas over its terms. */
static Poly *trig_product(Trig tr)
{
	Poly *s = poly_const(rat(0, 1)), *c = poly_const(rat(1, 1));
	for (int i = 0; i < tr.arg->n; i++) {
		LinTerm t = tr.arg->t[i];
		int neg = t.c.num < 0;
		Rat a = neg ? rat_neg(t.c) : t.c;
		Poly *st, *ct;
		if (t.v && !is_pi(t.v) && a.den == 1 && a.num <= MULTIPLE_MAX) {
			Poly *s1, *c1;
			elem_pair(t.v, rat(1, 1), &s1, &c1);
			st = s1;
			ct = c1;
			for (int64_t k = 1; k < a.num; k++)
				angle_sum(st, ct, s1, c1, &st, &ct);
		} else {
			elem_pair(t.v, a, &st, &ct);
		}
		if (neg)
			st = poly_scale(st, rat(-1, 1));
		angle_sum(s, c, st, ct, &s, &c);
	}
	return poly_scale(tr.kind == TRIG_SIN ? s : c, rat(tr.sign, 1));
}

static Poly *trig_poly(FnKind fn, Poly *arg)
{
	LinTerm *lt = arena_alloc(sizeof *lt * (size_t)(arg->n ? arg->n : 1));
	if (!as_linear(arg, lt))
		return poly_var(ex_fn(fn, poly_node(arg)));
	qsort(lt, (size_t)arg->n, sizeof *lt, (int (*)(const void *, const void *))lt_order);
	Trig tr = trig_normalize(fn == FN_SIN ? TRIG_SIN : TRIG_COS, lt, arg->n);
	if (product_mode && tr.kind != TRIG_NONE)
		return trig_product(tr);
	if (tr.kind == TRIG_NONE)
		return poly_const(rat(tr.sign, 1));
	Term t = {rat(tr.sign, 1), unit(), tr.kind, tr.arg};
	return poly_make(&t, 1);
}

static int mono_has_elem(const Mono *m)
{
	for (int i = 0; i < m->n && product_mode; i++)
		if (map_get(&elem_tab, m->f[i].v->id))
			return 1;
	return 0;
}

/* p^n for a negative n: exact for a single term without trig, otherwise an atom 1/P' with P'
 * the base divided by its leading coefficient. */
static Poly *poly_negpow(Poly *b, int64_t n)
{
	if (!b->n)
		fatal("division by zero");
	Rat c = b->t[0].c;
	if (b->n == 1 && b->t[0].trig == TRIG_NONE && !mono_has_elem(b->t[0].m)) {
		Term t = {rat_pow(c, n), mono_pow(b->t[0].m, n), TRIG_NONE, NULL};
		return poly_make(&t, 1);
	}
	Term *t = arena_alloc(sizeof *t * (size_t)b->n);
	for (int i = 0; i < b->n; i++) {
		t[i] = b->t[i];
		t[i].c = rat_div(b->t[i].c, c);
	}
	Node *inv = ex_pow(poly_node(poly_make(t, b->n)), ex_int(-1));
	Term r = {rat_pow(c, n), mono_var(inv, -n), TRIG_NONE, NULL};
	return poly_make(&r, 1);
}

static Poly *to_poly_uncached(Node *e)
{
	switch (e->kind) {
	case EX_NUM:
		return poly_const(e->num);
	case EX_SYM:
		return poly_var(e);
	case EX_ADD: {
		size_t top = scratch_mark();
		Poly **ps = scratch_alloc(sizeof *ps * (size_t)e->nargs);
		for (int i = 0; i < e->nargs; i++)
			ps[i] = to_poly(e->args[i]);
		Poly *r = poly_sum(ps, e->nargs);
		scratch_release(top);
		return r;
	}
	case EX_MUL: {
		/* the partial products are transient: only e's own is kept */
		size_t top = scratch_mark();
		Poly *r = to_poly(e->args[0]);
		for (int i = 1; i < e->nargs; i++)
			r = poly_mul_as(r, to_poly(e->args[i]), i < e->nargs - 1);
		scratch_release(top);
		return r;
	}
	case EX_POW: {
		Poly *b = to_poly(e->args[0]);
		Node *x = e->args[1];
		if (x->kind == EX_NUM && x->num.den == 1) {
			int64_t n = x->num.num;
			if (n > 0)
				return poly_pow(b, n);
			return poly_negpow(b, n);
		}
		return poly_var(ex_pow(poly_node(b), poly_node(atom(x))));
	}
	case EX_FN: {
		Poly *a = to_poly(e->args[0]);
		if (e->op == FN_SIN || e->op == FN_COS)   /* ORDER FnKind: the trig class */
			return trig_poly((FnKind)e->op, a);
		Node *f;
		if (e->nargs == 2)
			f = ex_fn2((FnKind)e->op, poly_node(a), poly_node(to_poly(e->args[1])));
		else
			f = ex_fn((FnKind)e->op, poly_node(a));
		return f->kind == EX_NUM ? poly_const(f->num) : poly_var(f);
	}
	}
	assert(0);
	return NULL;
}

static Poly *to_poly(Node *e)
{
	if (e->id < memo_cap && memo[e->id])
		return memo[e->id];
	Poly *p = to_poly_uncached(e);
	memo_set(e, p);
	return p;
}

/* ---- derivatives of canonical forms ---- */

/* The weights of a derivative: one term w for every symbol (canon_gradient), or one per slot,
 * by[slot] (canon_form_along); and where its terms go: to the slot's bucket, or all to bucket 0. */
typedef struct {
	const Term *w;
	const Term *const *by;
	int one_bucket;
} Weights;

/* The terms of w d t/dv for every symbol v with a slot, for a term t of a form, appended to
 * out[bucket] (out NULL: counted in count[bucket] instead): the exponent of v in t's monomial
 * comes down, and kind(L)' is the other kind of the same argument times v's coefficient in L,
 * its sign by the kind (an argument in the normal form of trig_normalize is one for both
 * kinds). */
static void term_derive(const Term *t, const Weights *ws, const int *slot, Term **out, int *count)
{
	for (int k = 0; k < t->m->n; k++) {
		const Factor *f = &t->m->f[k];
		int s = f->v->kind == EX_SYM ? slot[f->v->op] : -1;
		if (s < 0)
			continue;
		int to = ws->one_bucket ? 0 : s;
		if (!out) {
			count[to]++;
			continue;
		}
		Term d = {rat_mul(t->c, rat(f->e, 1)), mono_divide(t->m, f->v, 1), t->trig, t->arg};
		term_mul(&d, ws->by ? ws->by[s] : ws->w, out[to]++);
	}
	Mono *wm = NULL;    /* with one weight: t's monomial times w's, for every term of the argument */
	for (int k = 0; t->arg && k < t->arg->n; k++) {
		const LinTerm *l = &t->arg->t[k];
		int s = l->v && l->v->kind == EX_SYM ? slot[l->v->op] : -1;
		if (s < 0)
			continue;
		int to = ws->one_bucket ? 0 : s;
		if (!out) {
			count[to]++;
			continue;
		}
		const Term *w = ws->by ? ws->by[s] : ws->w;
		Mono *m = ws->by ? mono_mul(t->m, w->m) : wm ? wm : (wm = mono_mul(t->m, w->m));
		Rat c = rat_mul(rat_mul(t->c, l->c), w->c);
		*out[to]++ = (Term){t->trig == TRIG_SIN ? c : rat_neg(c), m,
		                    t->trig == TRIG_SIN ? TRIG_COS : TRIG_SIN, t->arg};
	}
}

/* Does a term hold an atom (a function outside the class, 1/P) that depends on a symbol with a
 * slot (their bits: mask)? */
static int term_atom_depends(const Term *t, uint64_t mask)
{
	for (int k = 0; k < t->m->n; k++)
		if (t->m->f[k].v->kind != EX_SYM && (t->m->f[k].v->syms & mask))
			return 1;
	return 0;
}

static uint64_t slot_mask(const int *slot)
{
	uint64_t mask = 0;
	for (int s = 0; s < ex_nsyms(); s++)
		if (slot[s] >= 0)
			mask |= ex_sym_bit(s);
	return mask;
}

/* A weight's one term, or NULL where it is not one term without trig or holds an atom that
 * depends on a symbol with a slot. */
static const Term *weight_term(Node *w, uint64_t mask)
{
	Poly *p = to_poly(w);
	if (p->n != 1 || p->t[0].trig != TRIG_NONE || term_atom_depends(&p->t[0], mask))
		return NULL;
	return &p->t[0];
}

/* The derivative terms of the forms p[0..n), weights ws[i] for p[i], into nbucket forms:
 * counted, then each bucket's terms written to a segment of one array and collected into its
 * form.  Returns 0 where a term holds an atom that depends on a symbol with a slot. */
static int derive_forms(Poly *const *p, const Weights *ws, int n, const int *slot, uint64_t mask,
                        int nbucket, Poly **out, int transient)
{
	size_t top = scratch_mark();
	int *count = scratch_alloc(sizeof *count * (size_t)(nbucket + 1));
	for (int i = 0; i < n; i++)
		for (int k = 0; k < p[i]->n; k++) {
			if (term_atom_depends(&p[i]->t[k], mask)) {
				scratch_release(top);
				return 0;
			}
			term_derive(&p[i]->t[k], &ws[i], slot, NULL, count);
		}
	size_t total = 0;
	for (int b = 0; b < nbucket; b++)
		total += (size_t)count[b];
	Term *all = scratch_alloc_raw(sizeof *all * (total ? total : 1));
	Term **at = scratch_alloc(sizeof *at * (size_t)(nbucket + 1));
	Term **fill = scratch_alloc(sizeof *fill * (size_t)(nbucket + 1));
	for (int b = 0; b < nbucket; b++) {
		at[b] = fill[b] = all;
		all += count[b];
	}
	for (int i = 0; i < n; i++)
		for (int k = 0; k < p[i]->n; k++)
			term_derive(&p[i]->t[k], &ws[i], slot, fill, NULL);
	for (int b = 0; b < nbucket; b++) {
		int m = collect(at[b], (int)(fill[b] - at[b]));
		if (!transient) {
			out[b] = poly_make(at[b], m);
			continue;
		}
		if (m > CANON_MAX_TERMS)
			fatal("expression too large: more than %d terms in canonical form", CANON_MAX_TERMS);
		out[b] = scratch_alloc(sizeof *out[b]);
		*out[b] = (Poly){m, at[b], NULL};
	}
	if (!transient)
		scratch_release(top);
	return 1;
}

CanonForm *canon_form(Node *e)
{
	return to_poly(e);
}

Node *canon_form_node(CanonForm *f)
{
	return poly_node(f);
}

/* With transient set, the forms are left in the scratch arena, for the caller to release. */
static int gradient_as(CanonForm *const *e, Node *const *w, int n, const int *slot, int nslot,
                       CanonForm **out, int transient)
{
	if (canon_structured() || product_mode)
		return 0;
	uint64_t mask = slot_mask(slot);
	size_t top = scratch_mark();
	Weights *ws = scratch_alloc(sizeof *ws * (size_t)(n ? n : 1));
	for (int i = 0; i < n; i++)
		if (!(ws[i].w = weight_term(w[i], mask))) {
			scratch_release(top);
			return 0;
		}
	int ok = derive_forms(e, ws, n, slot, mask, nslot, out, transient);
	if (!ok || !transient)
		scratch_release(top);
	return ok;
}

int canon_form_gradient(CanonForm *const *e, Node *const *w, int n, const int *slot, int nslot,
                        CanonForm **out)
{
	return gradient_as(e, w, n, slot, nslot, out, 0);
}

/* The derivatives' forms are transient here: only their nodes are kept (the Jacobians' cells,
 * each used once; their forms were a fifth of a 100-link chain's memory). */
int canon_gradient(Node *const *e, Node *const *w, int n, const int *slot, int nslot, Node **out)
{
	if (canon_structured() || product_mode)
		return 0;       /* before to_poly: the structured form's cells are not to be expanded */
	size_t top = scratch_mark();
	Poly **p = scratch_alloc(sizeof *p * (size_t)(n + nslot + 1)), **d = p + n;
	for (int i = 0; i < n; i++)
		p[i] = to_poly(e[i]);
	int ok = gradient_as(p, w, n, slot, nslot, d, 1);
	for (int k = 0; k < nslot && ok; k++)
		out[k] = poly_node_as(d[k], 0);
	scratch_release(top);
	return ok;
}

CanonForm *canon_form_along(CanonForm *e, const int *slot, Node *const *w, int nslot)
{
	if (canon_structured() || product_mode)
		return NULL;
	uint64_t mask = slot_mask(slot);
	size_t top = scratch_mark();
	const Term **by = scratch_alloc(sizeof *by * (size_t)(nslot + 1));
	for (int k = 0; k < nslot; k++)
		if (!(by[k] = weight_term(w[k], mask))) {
			scratch_release(top);
			return NULL;
		}
	Weights ws = {NULL, by, 1};
	Poly *r = NULL;
	if (!derive_forms(&e, &ws, 1, slot, mask, 1, &r, 0))
		r = NULL;
	scratch_release(top);
	return r;
}

CanonForm *canon_form_lin(CanonForm *const *e, const Rat *c, int n)
{
	size_t total = 0;
	for (int i = 0; i < n; i++)
		total += (size_t)e[i]->n;
	size_t top = scratch_mark();
	Term *t = scratch_alloc_raw(sizeof *t * (total ? total : 1));
	int k = 0;
	for (int i = 0; i < n; i++)
		for (int j = 0; j < e[i]->n && c[i].num; j++) {
			t[k] = e[i]->t[j];
			t[k++].c = rat_mul(e[i]->t[j].c, c[i]);
		}
	Poly *r = poly_make(t, collect(t, k));
	scratch_release(top);
	return r;
}

/* ---- interface ---- */

/* The forms canon_keep copied into the arena, by node id (the map, so that a node is kept once)
 * and in order (the list, to memoise them again after canon_forget). */
static Map kept_tab;
static Node **kept;
static Poly **kept_form;
static int nkept, capkept;


#define FP_P ((1ull << 61) - 1)

static int structured;     /* canon_set_structured */
static Map tidy_memo;       /* the structured form's rewritings (tidy) */
static Map value_tab;       /* tidy's nodes by their fingerprint: one node per value */

void canon_reset(void)
{
	map_clear(&mono_tab);
	map_clear(&lin_tab);
	map_clear(&lin_cache);
	map_clear(&elem_tab);
	map_clear(&kept_tab);
	kept = NULL;
	kept_form = NULL;
	nkept = capkept = 0;
	map_clear(&tidy_memo);
	map_clear(&value_tab);
	ident_fp_reset();
	product_mode = 0;
	structured = 0;
	util_table_put(memo, sizeof *memo * memo_cap);
	memo = NULL;
	memo_cap = 0;
	util_tables(sizeof *held_by * held_cap, 0);
	free(held_by);
	held_by = NULL;
	held_cap = 0;
	side_free_all();
	nmono = nlin = 0;
	one = NULL;
}

void canon_keep(Node *const *e, int n)
{
	for (int i = 0; i < n; i++) {
		if (map_get(&kept_tab, e[i]->id))
			continue;
		Poly *p = to_poly(e[i]), *q = arena_alloc(sizeof *q);
		*q = (Poly){p->n, arena_alloc(sizeof(Term) * (size_t)(p->n ? p->n : 1)), p->node};
		memcpy(q->t, p->t, sizeof(Term) * (size_t)p->n);
		if (nkept == capkept) {
			int ncap = capkept ? 2 * capkept : 256;
			Node **nk = arena_alloc(sizeof *nk * (size_t)ncap);
			Poly **nf = arena_alloc(sizeof *nf * (size_t)ncap);
			if (nkept) {
				memcpy(nk, kept, sizeof *nk * (size_t)nkept);
				memcpy(nf, kept_form, sizeof *nf * (size_t)nkept);
			}
			kept = nk;
			kept_form = nf;
			capkept = ncap;
		}
		kept[nkept] = e[i];
		kept_form[nkept++] = q;
		map_put(&kept_tab, e[i]->id, q);
		memo_set(e[i], q);
	}
}

/* The polynomials of the nodes seen so far, in the side arena, are most of a big model's memory
 * (a 100-link chain's raw cells: 580 MB) and are not needed once its cells are in canonical
 * form: dropped, and made again for a node that comes back.  The monomials and linear
 * arguments stay, and with their ids every form comes back as the node it was; the forms
 * canon_keep copied stay memoised. */
void canon_forget(void)
{
	if (memo)
		memset(memo, 0, sizeof *memo * memo_cap);
	side_free_all();
	for (int i = 0; i < nkept; i++)
		memo_set(kept[i], kept_form[i]);
}


void canon_set_product(int on)
{
	product_mode = on;
}

void canon_set_structured(int on)
{
	structured = on;
	product_mode = on;      /* for canon_expand, which --print still uses */
}

int canon_structured(void)
{
	return structured;
}

/* The structured form's one rewriting: the sign of a trig argument out, sin(-x) = -sin(x) and
 * cos(-x) = cos(x), so that roty(-lam) and roty(lam) share their sines and cosines.  Memoised
 * per node; canon_reset forgets them. */

static int negative(Node *a, Node **pos)
{
	if (a->kind == EX_NUM && a->num.num < 0) {
		*pos = ex_num(rat_neg(a->num));
		return 1;
	}
	if (a->kind == EX_MUL && a->args[0]->kind == EX_NUM && a->args[0]->num.num < 0) {
		*pos = ex_mul(ex_num(rat_neg(a->args[0]->num)), ex_mulv(a->args + 1, a->nargs - 1));
		return 1;
	}
	return 0;
}

/* t / f for a term t that has f as a factor. */
static Node *without_factor(Node *t, Node *f)
{
	if (t == f)
		return ex_int(1);
	Node *buf[64];
	Node **a = t->nargs > 64 ? arena_alloc(sizeof *a * (size_t)t->nargs) : buf;
	int n = 0, dropped = 0;
	for (int i = 0; i < t->nargs; i++) {
		if (!dropped && t->args[i] == f)
			dropped = 1;
		else
			a[n++] = t->args[i];
	}
	return ex_mulv(a, n);
}

static int has_factor(Node *t, Node *f)
{
	if (t == f)
		return 1;
	if (t->kind != EX_MUL)
		return 0;
	for (int i = 0; i < t->nargs; i++)
		if (t->args[i] == f)
			return 1;
	return 0;
}

/* The factors taken out of sums: symbols, and sin and cos of symbols (the products of larger
 * shared subexpressions are left to the emitter's CSE, which factoring would defeat). */
static int leaf_factor(const Node *f)
{
	return f->kind == EX_SYM ||
	       (f->kind == EX_FN && (f->op == FN_SIN || f->op == FN_COS) && f->args[0]->kind == EX_SYM);
}

/* A sum with the factor that most of its terms share taken out, greedily, as
 * a b c + a b d + e = a (b (c + d)) + e: the emitter then multiplies once per factor. */
static Node *tidy_sum(Node **t, int n);

static Node *factor_terms(Node **t, int n)
{
	if (n < 2)
		return n ? t[0] : ex_int(0);
	Map count = {0};
	Node *best = NULL;
	intptr_t most = 1;
	for (int i = 0; i < n; i++) {
		int nf = t[i]->kind == EX_MUL ? t[i]->nargs : 1;
		for (int k = 0; k < nf; k++) {
			Node *f = t[i]->kind == EX_MUL ? t[i]->args[k] : t[i];
			if (!leaf_factor(f) || (k && t[i]->args[k - 1] == f))
				continue;
			intptr_t c = (intptr_t)map_get(&count, f->id) + 1;
			map_put(&count, f->id, (void *)c);
			if (c > most || (c == most && best && f->id < best->id)) {
				most = c;
				best = f;
			}
		}
	}
	map_clear(&count);
	if (!best)
		return ex_addv(t, n);
	size_t top = scratch_mark();
	Node **with = scratch_alloc(sizeof *with * (size_t)n), **rest = scratch_alloc(sizeof *rest * (size_t)n);
	int nw = 0, nr = 0;
	for (int i = 0; i < n; i++) {
		if (has_factor(t[i], best))
			with[nw++] = without_factor(t[i], best);
		else
			rest[nr++] = t[i];
	}
	Node *r = ex_add(ex_mul(best, tidy_sum(with, nw)), tidy_sum(rest, nr));
	scratch_release(top);
	return r;
}

/* The factors of a term but its number, and that number's sign. */
static Node **term_factors(Node *t, int *nf, int *negative)
{
	int num = t->kind == EX_MUL && t->args[0]->kind == EX_NUM;
	*negative = num && t->args[0]->num.num < 0;
	if (t->kind != EX_MUL) {
		*nf = 1;
		return NULL;
	}
	*nf = t->nargs - num;
	return t->args + num;
}

/* Is term a before term b in an order that a term's sign does not change: their factors but
 * the number, by id, compared as words. */
static int term_before(Node *a, Node *b)
{
	int na, nb, sa, sb;
	Node **fa = term_factors(a, &na, &sa), **fb = term_factors(b, &nb, &sb);
	for (int i = 0; i < na && i < nb; i++) {
		uint32_t x = fa ? fa[i]->id : a->id, y = fb ? fb[i]->id : b->id;
		if (x != y)
			return x < y;
	}
	return na < nb;
}

/* A term's number: its coefficient, or the constant itself. */
static Rat term_number(Node *t)
{
	if (t->kind == EX_NUM)
		return t->num;
	return t->kind == EX_MUL && t->args[0]->kind == EX_NUM ? t->args[0]->num : rat(1, 1);
}

/* A sum's sign and common number out: k S' with S''s first term in that order positive, k the
 * number all its terms share when they share one up to sign (2 a - 2 b = 2 (a - b)), else 1
 * or -1; kept so (ex_raw: the constructor would distribute k again), so that X, -X and 2 X are
 * one sum, which the emitter computes once. */
static Node *sign_out(Node *s)
{
	if (s->kind != EX_ADD)
		return s;
	Node *lead = NULL;
	Rat k = term_number(s->args[0]);
	if (k.num < 0)
		k = rat_neg(k);
	for (int i = 0; i < s->nargs; i++) {
		Rat c = term_number(s->args[i]);
		if (rat_cmp(c, k) && rat_cmp(c, rat_neg(k)))
			k = rat(1, 1);
		if (s->args[i]->kind != EX_NUM && (!lead || term_before(s->args[i], lead)))
			lead = s->args[i];
	}
	int nf, negative = 0;
	if (lead)
		term_factors(lead, &nf, &negative);
	if (negative)
		k = rat_neg(k);
	if (rat_is(k, 1))
		return s;
	size_t top = scratch_mark();
	Node **t = scratch_alloc(sizeof *t * (size_t)s->nargs);
	Node *inv = ex_num(rat_div(rat(1, 1), k));
	for (int i = 0; i < s->nargs; i++)
		t[i] = ex_mul(inv, s->args[i]);
	Node *rest = ex_addv(t, s->nargs);
	scratch_release(top);
	return ex_raw(EX_MUL, 0, (Node *[]){ex_num(k), rest}, 2);
}

/* One node per value: r, or the node of the same value that tidy made first in this scope (or
 * minus the node of minus that value, or 0).  Values are fingerprints, exact values modulo
 * p = 2^61 - 1 at two random points (identity.c, ident_fp): two different expressions of total
 * degree at most d agree at both with probability at most (d / p)^2, below 2e-29 for d up to
 * 10^4, so that among the N nodes of a model a wrong merge has a chance below N^2 (d / p)^2,
 * 2e-17 for a million; and one derivation's wrong merge would show: each derivation has a
 * scope of its own (canon_scope), and the cross-check compares the two at points of its own.  Nodes outside
 * the fingerprints' class (sqrt, atan2, ...) are left as they are.  The derivations make many
 * such pairs: X and -X from the constructors' distribution of numbers over sums, and one value
 * reached by two orders of differentiation (the Hessian's d2x/dq_j dq_k and d2x/dq_k dq_j),
 * which the emitter's CSE, comparing nodes, would compute twice. */
static Node *value_number(Node *r)
{
	uint64_t v[2], o[2];
	if (r->kind == EX_NUM || r->kind == EX_SYM || !ident_fp(r, v))
		return r;
	if (!v[0] && !v[1])
		return ex_int(0);
	Node *same = map_get(&value_tab, v[0]);
	if (same && ident_fp(same, o) && o[1] == v[1])
		return same;
	uint64_t n0 = v[0] ? FP_P - v[0] : 0, n1 = v[1] ? FP_P - v[1] : 0;
	Node *neg = map_get(&value_tab, n0);
	if (neg && ident_fp(neg, o) && o[1] == n1)
		return neg->kind == EX_ADD ? ex_raw(EX_MUL, 0, (Node *[]){ex_int(-1), neg}, 2) : ex_neg(neg);
	if (!same)
		map_put(&value_tab, v[0], r);
	return r;
}

/* A sum of tidied terms, factored, its sign out, numbered by its value. */
static Node *tidy_sum(Node **t, int n)
{
	return value_number(sign_out(factor_terms(t, n)));
}

/* A new scope for value_number: each derivation's cells are tidied in one of their own. */
void canon_scope(void)
{
	map_clear(&tidy_memo);
	map_clear(&value_tab);
}

static Node *tidy(Node *e)
{
	if (e->kind == EX_NUM || e->kind == EX_SYM)
		return e;
	Node *r = map_get(&tidy_memo, e->id);
	if (r)
		return r;
	size_t top = scratch_mark();
	Node **a = scratch_alloc(sizeof *a * (size_t)e->nargs);
	int same = 1;
	for (int i = 0; i < e->nargs; i++) {
		a[i] = tidy(e->args[i]);
		same &= a[i] == e->args[i];
	}
	Node *pos;
	if (e->kind == EX_FN && (e->op == FN_SIN || e->op == FN_COS) && negative(a[0], &pos))
		r = e->op == FN_SIN ? ex_neg(ex_fn(FN_SIN, pos)) : ex_fn(FN_COS, pos);
	else if (e->kind == EX_ADD)
		r = tidy_sum(a, e->nargs);
	else if (same)
		r = e;
	else if (e->kind == EX_MUL)
		r = ex_mulv(a, e->nargs);
	else if (e->kind == EX_POW)
		r = ex_pow(a[0], a[1]);
	else if (e->nargs == 2)
		r = ex_fn2((FnKind)e->op, a[0], a[1]);
	else
		r = ex_fn((FnKind)e->op, a[0]);
	scratch_release(top);
	if (e->kind != EX_ADD)
		r = value_number(r);    /* tidy_sum numbered the sums */
	map_put(&tidy_memo, e->id, r);
	return r;
}

Node *canon(Node *e)
{
	return structured ? e : poly_node(to_poly(e));
}

Node *canon_exact(Node *e)
{
	return poly_node(to_poly(e));
}

Node *canon_cell(Node *e)
{
	return structured ? tidy(e) : poly_node(to_poly(e));
}

size_t canon_terms(Node *e)
{
	return structured ? 0 : (size_t)to_poly(e)->n;
}

int canon_expand(Node *e, CanonTerm **out)
{
	Poly *p = to_poly(e);
	CanonTerm *t = arena_alloc(sizeof *t * (size_t)(p->n ? p->n : 1));
	for (int i = 0; i < p->n; i++) {
		const Term *s = &p->t[i];
		t[i].c = s->c;
		t[i].nf = s->m->n;
		t[i].v = arena_alloc(sizeof *t[i].v * (size_t)(s->m->n ? s->m->n : 1));
		t[i].e = arena_alloc(sizeof *t[i].e * (size_t)(s->m->n ? s->m->n : 1));
		for (int k = 0; k < s->m->n; k++) {
			t[i].v[k] = s->m->f[k].v;
			t[i].e[k] = s->m->f[k].e;
		}
		t[i].trig = s->trig == TRIG_NONE ? NULL
		            : ex_fn(s->trig == TRIG_SIN ? FN_SIN : FN_COS, lin_node(s->arg));
	}
	*out = t;
	return p->n;
}

int canon_has_atoms(Node *e)
{
	if (structured)
		return 1;
	Poly *p = to_poly(e);
	for (int i = 0; i < p->n; i++)
		for (int k = 0; k < p->t[i].m->n; k++)
			if (p->t[i].m->f[k].v->kind != EX_SYM && !map_get(&elem_tab, p->t[i].m->f[k].v->id))
				return 1;
	return 0;
}
