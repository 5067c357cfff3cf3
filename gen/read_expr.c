/*
 * read_expr.c: the reader's lower half: the tokens of a model file, its names, and its
 * expressions.
 *
 * Requires: read.h, the engine (ex_*: the symbols and nodes it makes are the engine's).
 * Produces: the tokens of a text (rd_tokenize; its messages name the model file or, for
 *   read_expression, the expression), the names declared so far and their lookup with a
 *   suggestion for a misspelt one (every name checked, a coordinate's C_dot reserved for its
 *   velocity), and expressions read into DAG nodes with lets and body and
 *   point fields substituted, dot() applied, each checked for the classes of symbols it may
 *   use; an expression's value is typed (Val: a scalar, a vector or a rotation, of 1, 3 or 9
 *   nodes), with rotx, roty, rotz, rot and cross, and a type error is the model's error at its
 *   operator or argument; a product of rotations is remembered with its two factors
 *   (read_rotation_factors, for the angular velocity by the composition rule, lagrange.c).  A scalar expression makes the nodes it made before types existed, in
 *   the same order (the generated files depend on the order).  The grammar of an expression, one rule above each function that reads it.
 * Breaks: nothing; the statements (read.c, read_event.c) build on it.
 *
 * expr      = term { ("+" | "-") term }
 * NUMBER    = as number.h says, without a sign (a sign is an operator)
 */
#include "read.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* ---- tokens ---- */

static int is_alpha(int c)
{
	return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
}

static int is_digit(int c)
{
	return c >= '0' && c <= '9';
}

/* The end of the number that starts at p: the longest run of what a number is made of, and any
 * letters, digits or dots glued to it, so that "2a" and "1.2.3" are one malformed number rather
 * than a number and a name. */
static const char *number_end(const char *p, const char *end)
{
	while (p < end && (is_digit(*p) || *p == '.'))
		p++;
	if (p < end && (*p == 'e' || *p == 'E')) {
		p++;
		if (p < end && (*p == '+' || *p == '-'))
			p++;
		while (p < end && is_digit(*p))
			p++;
	}
	while (p < end && (is_alpha(*p) || is_digit(*p) || *p == '.'))
		p++;
	return p;
}

/* Tokens of the whole file, so that a later line can be looked at (later_body).  Every line,
 * comments and its last token included, is held to MAX_LINE bytes. */
void rd_tokenize(Parser *ps)
{
	const Source *src = &ps->m->src;
	const char *p = src->text, *end = p + src->len;
	const char *text = ps->text ? ps->text : "the model file";
	int line = 1, col = 1, cap = 1024;
	ps->toks = arena_alloc(sizeof(Tok) * (size_t)cap);
	while (1) {
		if (col - 1 > MAX_LINE)
			fatal_at((Loc){src, line, MAX_LINE + 1}, "line longer than %d characters", MAX_LINE);
		if (ps->ntok + 1 >= cap) {
			Tok *nt = arena_alloc(sizeof(Tok) * (size_t)cap * 2);
			memcpy(nt, ps->toks, sizeof(Tok) * (size_t)cap);
			ps->toks = nt;
			cap *= 2;
		}
		Tok *t = &ps->toks[ps->ntok];
		t->loc = (Loc){src, line, col};
		if (p == end) {
			if (ps->ntok && ps->toks[ps->ntok - 1].kind != TK_NL) {
				t->kind = TK_NL;
				t->s = p;
				t->len = 0;
				ps->ntok++;
				continue;
			}
			t->kind = TK_EOF;
			t->s = p;
			t->len = 0;
			ps->ntok++;
			return;
		}
		unsigned char c = (unsigned char)*p;
		if (c == '\n') {
			t->kind = TK_NL;
			t->s = p;
			t->len = 1;
			ps->ntok++;
			p++;
			line++;
			col = 1;
			continue;
		}
		if (c == ' ' || c == '\t' || c == '\r') {
			p++;
			col++;
			continue;
		}
		if (c == '#') {
			while (p < end && *p != '\n' && col - 1 <= MAX_LINE) {
				if (*p == 0)
					fatal_at((Loc){src, line, col}, "NUL byte in %s", text);
				p++;
				col++;
			}
			continue;
		}
		const char *start = p;
		if (is_alpha(c)) {
			while (p < end && (is_alpha(*p) || is_digit(*p)))
				p++;
			t->kind = TK_IDENT;
		} else if (is_digit(c) || (c == '.' && p + 1 < end && is_digit(p[1]))) {
			p = number_end(p, end);
			Number n;
			if (number_parse(start, (size_t)(p - start), 0, &n, NULL) != NUMBER_OK)
				fatal_at(t->loc, "malformed number '%.*s'",
				         (int)(p - start > SHOW_TOKEN ? SHOW_TOKEN : p - start), start);
			t->kind = TK_NUM;
		} else if (strchr("+-*/^(),=.<>", c) && c) {
			p++;
			t->kind = TK_PUNCT;
		} else if (c == 0) {
			fatal_at(t->loc, "NUL byte in %s", text);
		} else if (c < 32 || c >= 127) {
			fatal_at(t->loc, "non-text byte 0x%02x in %s", c, text);
		} else {
			fatal_at(t->loc, "unexpected character '%c'", c);
		}
		t->s = start;
		t->len = (int)(p - start);
		col += t->len;
		ps->ntok++;
	}
}

/* A length cut to at most max, for quoting the start of a long token. */
int rd_clip(int len, int max)
{
	return len > max ? max : len;
}

Tok *rd_peek(Parser *ps)
{
	return &ps->toks[ps->pos];
}

Tok *rd_next(Parser *ps)
{
	Tok *t = &ps->toks[ps->pos];
	if (t->kind != TK_EOF)
		ps->pos++;
	return t;
}

int rd_is_punct(const Tok *t, char c)
{
	return t->kind == TK_PUNCT && t->s[0] == c;
}

int rd_is_word(const Tok *t, const char *w)
{
	return t->kind == TK_IDENT && (size_t)t->len == strlen(w) && !memcmp(t->s, w, (size_t)t->len);
}

const char *rd_describe(const Tok *t)
{
	static char buf[SHOW_TOKEN + 3];
	switch (t->kind) {
	case TK_NL: return "end of line";
	case TK_EOF: return "end of file";
	default:
		snprintf(buf, sizeof buf, "'%.*s'", rd_clip(t->len, SHOW_TOKEN), t->s);
		return buf;
	}
}

void rd_expect(Parser *ps, char c)
{
	Tok *t = rd_peek(ps);
	if (!rd_is_punct(t, c))
		fatal_at(t->loc, "expected '%c' but found %s", c, rd_describe(t));
	rd_next(ps);
}

void rd_expect_eol(Parser *ps)
{
	Tok *t = rd_peek(ps);
	if (t->kind != TK_NL && t->kind != TK_EOF)
		fatal_at(t->loc, "expected end of line but found %s", rd_describe(t));
	rd_next(ps);
}

/* ---- names ---- */


/* C keywords and the names of <math.h> that a generated file may see. */
static const char *const reserved_c[] = {
	"auto", "break", "case", "char", "const", "continue", "default", "do", "double", "else",
	"enum", "extern", "float", "for", "goto", "if", "inline", "int", "long", "register",
	"restrict", "return", "short", "signed", "sizeof", "static", "struct", "switch", "typedef",
	"union", "unsigned", "void", "volatile", "while", "asm", "bool", "true", "false", "NULL",
	"acos", "asin", "atan", "atan2", "ceil", "cosh", "fabs", "floor", "fmod", "frexp", "ldexp",
	"log10", "modf", "pow", "sinh", "tanh", "cbrt", "hypot", "round", "trunc", "fma", "fmin",
	"fmax", "erf", "erfc", "lgamma", "tgamma", "expm1", "log1p", "log2", "exp2", "M_PI",
	"INFINITY", "NAN", "HUGE_VAL", "main",
};

void *rd_grow(void *a, int n, int *cap, int first, size_t size)
{
	if (n < *cap)
		return a;
	*cap = *cap ? *cap * 2 : first;
	void *na = arena_alloc(size * (size_t)*cap);
	if (n)
		memcpy(na, a, size * (size_t)n);
	return na;
}

static int is_fn_name(const char *s, int len)
{
	for (int k = 0; k < FN_COUNT; k++)
		if ((size_t)len == strlen(fn_info[k].name) && !memcmp(s, fn_info[k].name, (size_t)len))
			return k;
	return -1;
}

/* "a" or "an" before what. */
static const char *article(const char *what)
{
	return what[0] && strchr("aeiou", what[0]) ? "an" : "a";
}

static int same_name(const char *a, const char *b, int lb)
{
	return strlen(a) == (size_t)lb && !memcmp(a, b, (size_t)lb);
}

/* A coordinate C names its velocity C_dot (in --qd0, in --input's expressions, in the CSV's
 * columns), so no other name of the model, of any kind, may be C_dot: the one of the two that
 * comes second is the error. */
static void reserve_velocity(Parser *ps, const Tok *t, const char *name, const char *what)
{
	int len = (int)strlen(name);
	if (len > 4 && !strcmp(name + len - 4, "_dot")) {
		Name *c = rd_lookup(ps, name, len - 4);
		if (c && c->kind == N_COORD)
			fatal_at(t->loc, "'%s' is the velocity of coordinate '%s' (line %d) and cannot be "
			         "%s %s name", name, c->name, c->loc.line, article(what), what);
	}
	if (strcmp(what, "coordinate") || len + 4 > MAX_IDENT)
		return;
	char dot[MAX_IDENT + 1];
	snprintf(dot, sizeof dot, "%s_dot", name);
	const Model *m = ps->m;
	int line = 0;
	Name *o = rd_lookup(ps, dot, len + 4);
	if (o)
		line = o->loc.line;
	for (int i = 0; i < m->nevents && !line; i++)
		if (same_name(m->events[i].name, dot, len + 4))
			line = m->events[i].loc.line;
	for (int i = 0; i < m->ncons && !line; i++)
		if (same_name(m->cons[i].name, dot, len + 4))
			line = m->cons[i].loc.line;
	if (line)
		fatal_at(t->loc, "coordinate '%s' names its velocity '%s', which is already declared at "
		         "line %d", name, dot, line);
}

void rd_check_identifier(Parser *ps, const Tok *t, const char *what)
{
	char buf[MAX_IDENT + 1];
	snprintf(buf, sizeof buf, "%.*s", rd_clip(t->len, MAX_IDENT), t->s);
	if (t->len > MAX_IDENT)
		fatal_at(t->loc, "%s name '%.*s...' is longer than %d characters", what, SHOW_NAME, buf,
		         MAX_IDENT);
	if (ps->is_keyword(t->s, t->len))
		fatal_at(t->loc, "'%s' is a keyword and cannot be %s %s name", buf, article(what), what);
	/* rotx, roty, rotz, rot and cross are functions of 3-D models only: a planar model written
	 * before them may use those names */
	if (is_fn_name(t->s, t->len) >= 0 || (ps->dim == 3 && rd_spatial_fn(t->s, t->len) >= 0))
		fatal_at(t->loc, "'%s' is a function and cannot be %s %s name", buf, article(what), what);
	for (size_t i = 0; i < sizeof reserved_c / sizeof *reserved_c; i++)
		if (!strcmp(buf, reserved_c[i]))
			fatal_at(t->loc, "'%s' is reserved in C and cannot be %s %s name", buf, article(what), what);
	if (buf[0] == '_' && (buf[1] == '_' || (buf[1] >= 'A' && buf[1] <= 'Z')))
		fatal_at(t->loc, "'%s' is a reserved C identifier and cannot be %s %s name", buf, article(what), what);
	if (strcmp(what, "model"))
		reserve_velocity(ps, t, buf, what);
}

/* Name hash to the index + 1 of the latest name with that hash; one parse at a time, emptied by
 * read_reset (also after an error). */
static Map by_hash;
static Map factors;     /* the products of rotations read, by rotation_key of the product */

static Eval constants;
static int constants_on;

void read_reset(void)
{
	read_parse_done();
	map_clear(&factors);
}

/* The end of a read: the names and the constants' values go; the products of rotations stay
 * for the derivations (read_rotation_factors) until the next read_reset. */
void read_parse_done(void)
{
	map_clear(&by_hash);
	if (constants_on)
		eval_end(&constants);
	constants_on = 0;
}

static uint64_t name_hash(const char *s, int len)
{
	uint64_t h = 0xcbf29ce484222325ull;
	for (int i = 0; i < len; i++)
		h = (h ^ (unsigned char)s[i]) * 0x100000001b3ull;
	return h | 1;
}

Name *rd_lookup(Parser *ps, const char *s, int len)
{
	uintptr_t i = (uintptr_t)map_get(&by_hash, name_hash(s, len));
	for (; i; i = (uintptr_t)ps->names[i - 1].next) {
		Name *n = &ps->names[i - 1];
		if ((size_t)len == strlen(n->name) && !memcmp(n->name, s, (size_t)len))
			return n;
	}
	return NULL;
}

int rd_edit_distance(const char *a, int la, const char *b, int lb)
{
	if (la > MAX_IDENT || lb > MAX_IDENT)
		return 99;
	int row[MAX_IDENT + 1];
	for (int j = 0; j <= lb; j++)
		row[j] = j;
	for (int i = 1; i <= la; i++) {
		int prev = row[0];
		row[0] = i;
		for (int j = 1; j <= lb; j++) {
			int cur = row[j];
			int sub = prev + (a[i - 1] != b[j - 1]);
			int best = row[j] + 1 < row[j - 1] + 1 ? row[j] + 1 : row[j - 1] + 1;
			row[j] = sub < best ? sub : best;
			prev = cur;
		}
	}
	return row[lb];
}

/* The declared name (of kind, or any kind for -1) nearest to s, when it is near enough to be a
 * likely typo: no suggestion for names of one or two letters, one edit up to five, two above. */
static const char *nearest(Parser *ps, const char *s, int len, int kind)
{
	const char *best = NULL;
	int bd = len <= 2 ? 0 : len <= 5 ? 1 : 2;
	for (int i = 0; i < ps->nnames; i++) {
		if (kind >= 0 && ps->names[i].kind != (NameKind)kind)
			continue;
		const char *n = ps->names[i].name;
		int d = rd_edit_distance(s, len, n, (int)strlen(n));
		if (d && d <= bd && (!best || d < bd)) {
			best = n;
			bd = d;
		}
	}
	return best;
}

NORETURN void rd_unknown(Parser *ps, const Tok *t, const char *what, int kind)
{
	if (ps->defining && (size_t)t->len == strlen(ps->defining) &&
	    !memcmp(t->s, ps->defining, (size_t)t->len))
		fatal_at(t->loc, "'%s' is used in its own definition", ps->defining);
	const char *near = nearest(ps, t->s, t->len, kind);
	if (near)
		fatal_at(t->loc, "unknown %s '%.*s'; did you mean '%s'?", what, rd_clip(t->len, MAX_IDENT),
		         t->s, near);
	fatal_at(t->loc, "unknown %s '%.*s'", what, rd_clip(t->len, MAX_IDENT), t->s);
}

Name *rd_declare(Parser *ps, const Tok *t, NameKind kind, const char *what)
{
	rd_check_identifier(ps, t, what);
	if (rd_is_word(t, "t"))
		fatal_at(t->loc, "'t' is the time and cannot be %s %s name", article(what), what);
	Name *old = rd_lookup(ps, t->s, t->len);
	if (old)
		fatal_at(t->loc, "'%s' is already declared at line %d", old->name, old->loc.line);
	if (ps->nnames == MAX_NAMES)
		fatal_at(t->loc, "more than %d names", MAX_NAMES);
	ps->names = rd_grow(ps->names, ps->nnames, &ps->capnames, 64, sizeof *ps->names);
	Name *n = &ps->names[ps->nnames++];
	n->name = arena_strndup(t->s, (size_t)t->len);
	n->kind = kind;
	n->loc = t->loc;
	uint64_t h = name_hash(t->s, t->len);
	n->next = (int)(uintptr_t)map_get(&by_hash, h);
	map_put(&by_hash, h, (void *)(uintptr_t)ps->nnames);
	return n;
}

/* The line of a body named like t that is declared after t, or 0. */
int rd_later_body(Parser *ps, const Tok *t)
{
	for (int i = ps->pos; i + 1 < ps->ntok; i++) {
		Tok *k = &ps->toks[i];
		if (rd_is_word(k, "body") && (i == 0 || ps->toks[i - 1].kind == TK_NL) &&
		    ps->toks[i + 1].kind == TK_IDENT && ps->toks[i + 1].len == t->len &&
		    !memcmp(ps->toks[i + 1].s, t->s, (size_t)t->len))
			return k->loc.line;
	}
	return 0;
}

/* ---- expressions ---- */

static Val value(Parser *ps);

static void enter(Parser *ps, const Tok *t)
{
	if (++ps->depth > MAX_DEPTH)
		fatal_at(t->loc, "expression nested deeper than %d levels", MAX_DEPTH);
}

static Val scalar(Node *e)
{
	Val v = {1, {e}};
	return v;
}

static Val vector3(Node *x, Node *y, Node *z)
{
	Val v = {3, {x, y, z}};
	return v;
}

const char *rd_type_name(int n)
{
	return n == 1 ? "a scalar" : n == 3 ? "a vector" : "a rotation";
}

/* The scalar v, or an error at loc: what takes a scalar. */
static Node *need_scalar(Val v, Loc loc, const char *what)
{
	if (v.n != 1)
		fatal_at(loc, "%s takes a scalar, not %s", what, rd_type_name(v.n));
	return v.v[0];
}

/* The rotation of angle a about the unit axis (nx, ny, nz), R = c I + s [n]x + (1 - c) n n';
 * about x, y or z in the closed forms of rotx, roty and rotz. */
static Val rotation(int axis, Node *const *n, Node *a)
{
	Node *c = ex_fn(FN_COS, a), *s = ex_fn(FN_SIN, a);
	Node *o = ex_int(0), *one = ex_int(1);
	Val r = {9, {0}};
	if (axis == 0) {
		Node *v[9] = {one, o, o, o, c, ex_neg(s), o, s, c};
		memcpy(r.v, v, sizeof v);
	} else if (axis == 1) {
		Node *v[9] = {c, o, s, o, one, o, ex_neg(s), o, c};
		memcpy(r.v, v, sizeof v);
	} else if (axis == 2) {
		Node *v[9] = {c, ex_neg(s), o, s, c, o, o, o, one};
		memcpy(r.v, v, sizeof v);
	} else {
		Node *k = ex_sub(one, c);
		Node *skew[9] = {o, ex_neg(n[2]), n[1], n[2], o, ex_neg(n[0]), ex_neg(n[1]), n[0], o};
		for (int i = 0; i < 3; i++)
			for (int j = 0; j < 3; j++)
				r.v[3 * i + j] = ex_add(ex_add(i == j ? c : o, ex_mul(s, skew[3 * i + j])),
				                        ex_mulv((Node *[]){k, n[i], n[j]}, 3));
	}
	return r;
}

typedef struct {
	Node *r[9], *a[9], *b[9];
} Factors;

static uint64_t rotation_key(Node *const *r)
{
	uint64_t h = 0x9e3779b97f4a7c15ull;
	for (int k = 0; k < 9; k++)
		h = (h ^ r[k]->id) * 0x100000001b3ull;
	return h;
}

int read_rotation_factors(Node *const *r, Node **a, Node **b)
{
	const Factors *f = map_get(&factors, rotation_key(r));
	if (!f || memcmp(f->r, r, sizeof f->r))
		return 0;
	memcpy(a, f->a, sizeof f->a);
	memcpy(b, f->b, sizeof f->b);
	return 1;
}

/* a * b of rotations (3 by 3) or of a rotation and a vector (3 by 1); a product of rotations is
 * remembered with its factors (read_rotation_factors). */
static Val matmul(Val a, Val b)
{
	int cols = b.n / 3;
	Val r = {b.n, {0}};
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < cols; j++) {
			Node *t[3];
			for (int k = 0; k < 3; k++)
				t[k] = ex_mul(a.v[3 * i + k], b.v[k * cols + j]);
			r.v[i * cols + j] = ex_addv(t, 3);
		}
	if (b.n == 9 && !read_rotation_factors(r.v, (Node *[9]){0}, (Node *[9]){0})) {
		Factors *f = arena_alloc(sizeof *f);
		memcpy(f->r, r.v, sizeof f->r);
		memcpy(f->a, a.v, sizeof f->a);
		memcpy(f->b, b.v, sizeof f->b);
		map_put(&factors, rotation_key(r.v), f);
	}
	return r;
}

static Val scale(Node *s, Val v)
{
	for (int i = 0; i < v.n; i++)
		v.v[i] = ex_mul(s, v.v[i]);
	return v;
}

/* a * b by their types, or an error at the operator. */
static Val times(Val a, Val b, const Tok *op)
{
	if (a.n == 1 && b.n == 1)
		return scalar(ex_mul(a.v[0], b.v[0]));
	if (a.n == 1 && b.n == 3)
		return scale(a.v[0], b);
	if (a.n == 3 && b.n == 1)
		return scale(b.v[0], a);
	if (a.n == 9 && b.n != 1)
		return matmul(a, b);
	if (a.n == 3 && b.n == 3)
		fatal_at(op->loc, "a vector times a vector: use cross(A, B), or write the products of "
		         "the components");
	fatal_at(op->loc, "%s times %s", rd_type_name(a.n), rd_type_name(b.n));
}

/* field_ref = IDENT "." ("x" | "y" | "phi")      IDENT a body declared earlier
 *           | IDENT "." ("x" | "y" | "z" | "pos" | "R")       in a 3-D model */
static Val body_field(Parser *ps, Name *n, const Tok *field)
{
	Body *b = &ps->m->bodies[n->index];
	Node *v = NULL;
	if (ps->dim == 3) {
		if (rd_is_word(field, "pos")) {
			if (!b->x || !b->y || !b->z)
				fatal_at(field->loc, "body '%s' has no position yet", b->name);
			return vector3(b->x, b->y, b->z);
		}
		if (rd_is_word(field, "R")) {
			if (!b->R[0])
				fatal_at(field->loc, "body '%s' has no R yet", b->name);
			Val r = {9, {0}};
			memcpy(r.v, b->R, sizeof r.v);
			return r;
		}
		if (rd_is_word(field, "x"))
			v = b->x;
		else if (rd_is_word(field, "y"))
			v = b->y;
		else if (rd_is_word(field, "z"))
			v = b->z;
		else
			fatal_at(field->loc, "a body of a 3-D model has fields x, y, z, pos and R, not %s",
			         rd_describe(field));
	} else if (rd_is_word(field, "x"))
		v = b->x;
	else if (rd_is_word(field, "y"))
		v = b->y;
	else if (rd_is_word(field, "phi"))
		v = b->phi;
	else
		fatal_at(field->loc, "a body has fields x, y and phi, not %s", rd_describe(field));
	if (!v)
		fatal_at(field->loc, "body '%s' has no %.*s yet", b->name, field->len, field->s);
	return scalar(v);
}

/* point_ref = IDENT "." ("x" | "y")                IDENT a point declared earlier
 *           | IDENT "." ("x" | "y" | "z" | "pos")  in a 3-D model */
static Val point_field(Parser *ps, Name *n, const Tok *field)
{
	Point *k = &ps->m->points[n->index];
	Node *v = NULL;
	if (ps->dim == 3 && rd_is_word(field, "pos")) {
		if (!k->x || !k->y || !k->z)
			fatal_at(field->loc, "point '%s' has no position yet", k->name);
		return vector3(k->x, k->y, k->z);
	}
	if (rd_is_word(field, "x"))
		v = k->x;
	else if (rd_is_word(field, "y"))
		v = k->y;
	else if (ps->dim == 3 && rd_is_word(field, "z"))
		v = k->z;
	else if (ps->dim == 3)
		fatal_at(field->loc, "a point of a 3-D model has fields x, y, z and pos, not %s",
		         rd_describe(field));
	else
		fatal_at(field->loc, "a point has fields x and y, not %s", rd_describe(field));
	if (!v)
		fatal_at(field->loc, "point '%s' has no %.*s yet", k->name, field->len, field->s);
	return scalar(v);
}

/* NUMBER, exactly: a model's numbers are rationals (the text was checked by tokenize). */
Node *rd_number(const Tok *t)
{
	Number n;
	if (number_parse(t->s, (size_t)t->len, 0, &n, NULL) != NUMBER_OK || !n.exact)
		fatal_at(t->loc, "number '%.*s' does not fit an exact 64-bit rational",
		         rd_clip(t->len, SHOW_TOKEN), t->s);
	return ex_num(rat(n.num, n.den));
}

static int symbol_of_class(Parser *ps, Node *e, unsigned mask);
static int has_fn(Parser *ps, Node *e, FnKind fn);

/* The functions of vectors and rotations, beside FnKind's scalar ones. */
static const char *const spatial_fns[] = {"rotx", "roty", "rotz", "rot", "cross"};
enum { SP_ROTX, SP_ROTY, SP_ROTZ, SP_ROT, SP_CROSS, SP_COUNT };

int rd_spatial_fn(const char *s, int len)
{
	for (int k = 0; k < SP_COUNT; k++)
		if ((size_t)len == strlen(spatial_fns[k]) && !memcmp(s, spatial_fns[k], (size_t)len))
			return k;
	return -1;
}

/* spatial_call = ("rotx" | "roty" | "rotz") "(" expr ")" | "rot" "(" expr "," expr "," expr ","
 *                expr ")" | "cross" "(" expr "," expr ")"
 * rot's axis is a constant unit vector; cross takes two vectors. */
static Val spatial_call(Parser *ps, int fn)
{
	Tok *open = rd_next(ps);
	int nargs = fn == SP_ROT ? 4 : fn == SP_CROSS ? 2 : 1;
	Val a[4];
	Loc at[4];
	enter(ps, open);
	for (int k = 0; k < nargs; k++) {
		Tok *c = rd_peek(ps);
		if (k) {
			if (!rd_is_punct(c, ','))
				fatal_at(c->loc, "%s() takes %d arguments but found %s", spatial_fns[fn], nargs,
				         rd_describe(c));
			rd_next(ps);
		}
		at[k] = rd_peek(ps)->loc;
		a[k] = value(ps);
	}
	Tok *c = rd_peek(ps);
	if (rd_is_punct(c, ','))
		fatal_at(c->loc, "%s() takes %d argument%s, not more", spatial_fns[fn], nargs,
		         nargs > 1 ? "s" : "");
	if (!rd_is_punct(c, ')'))
		fatal_at(c->loc, "expected ')' to close the '(' at column %d but found %s",
		         open->loc.col, rd_describe(c));
	rd_next(ps);
	ps->depth--;
	if (fn == SP_CROSS) {
		for (int k = 0; k < 2; k++)
			if (a[k].n != 3)
				fatal_at(at[k], "cross() takes two vectors, not %s", rd_type_name(a[k].n));
		Node **u = a[0].v, **v = a[1].v;
		return vector3(ex_sub(ex_mul(u[1], v[2]), ex_mul(u[2], v[1])),
		               ex_sub(ex_mul(u[2], v[0]), ex_mul(u[0], v[2])),
		               ex_sub(ex_mul(u[0], v[1]), ex_mul(u[1], v[0])));
	}
	Str what = {0};
	str_printf(&what, "%s()", spatial_fns[fn]);
	for (int k = 0; k < nargs; k++)
		need_scalar(a[k], at[k], what.buf);
	if (fn != SP_ROT)
		return rotation(fn, NULL, a[0].v[0]);
	Node *n[3] = {a[0].v[0], a[1].v[0], a[2].v[0]};
	double len2 = 0, x[3];
	for (int k = 0; k < 3; k++) {
		if (!ex_constant(n[k], &x[k]))
			fatal_at(at[k], "rot()'s axis is a constant: its components may not use "
			         "coordinates or parameters");
		len2 += x[k] * x[k];
	}
	Node *sq = canon(ex_addv((Node *[]){ex_powi(n[0], 2), ex_powi(n[1], 2), ex_powi(n[2], 2)}, 3));
	int unit = sq->kind == EX_NUM ? rat_is(sq->num, 1) : fabs(len2 - 1) <= 1e-12;
	if (!unit)
		fatal_at(at[0], "rot()'s axis (%g, %g, %g) is not a unit vector (its length is %.15g)",
		         x[0], x[1], x[2], sqrt(len2));
	return rotation(SP_ROT, n, a[3].v[0]);
}

/* call = (FUNCTION | "dot") "(" expr [ "," expr ] ")" | spatial_call
 * dot() only in force, load and event lines; two arguments for min, max and atan2(y, x) */
static Val call(Parser *ps, Tok *t)
{
	int sp = rd_spatial_fn(t->s, t->len);
	if (sp >= 0 && !rd_lookup(ps, t->s, t->len))
		return spatial_call(ps, sp);
	Tok *open = rd_next(ps);
	int fn = is_fn_name(t->s, t->len);
	int isdot = rd_is_word(t, "dot");
	if (fn < 0 && !isdot) {
		if (rd_lookup(ps, t->s, t->len))
			fatal_at(t->loc, "'%.*s' is not a function", t->len, t->s);
		fatal_at(t->loc, "unknown function '%.*s' (known: sin cos tan exp log sqrt abs sign min "
		         "max atan2, and dot in force and load lines)", rd_clip(t->len, SHOW_TOKEN), t->s);
	}
	if (isdot && !ps->dot_ok)
		fatal_at(t->loc, "dot() is allowed only in force and load lines (and in an event's condition)");
	int nargs = isdot ? 1 : fn_info[fn].nargs;
	Str what = {0};
	str_printf(&what, "%.*s()", t->len, t->s);
	enter(ps, open);
	Loc aat = rd_peek(ps)->loc;
	Node *a = need_scalar(value(ps), aat, what.buf), *b = NULL;
	Tok *c = rd_peek(ps);
	if (nargs == 2) {
		if (!rd_is_punct(c, ','))
			fatal_at(c->loc, "%.*s() takes two arguments but found %s", t->len, t->s,
			         rd_describe(c));
		rd_next(ps);
		Loc bat = rd_peek(ps)->loc;
		b = need_scalar(value(ps), bat, what.buf);
		c = rd_peek(ps);
		if (rd_is_punct(c, ','))
			fatal_at(c->loc, "%.*s() takes two arguments, not more", t->len, t->s);
	}
	if (rd_is_punct(c, ',') && nargs == 1)
		fatal_at(c->loc, "%.*s() takes one argument", t->len, t->s);
	if (!rd_is_punct(c, ')'))
		fatal_at(c->loc, "expected ')' to close the '(' at column %d but found %s",
		         open->loc.col, rd_describe(c));
	rd_next(ps);
	ps->depth--;
	if (isdot) {
		if (symbol_of_class(ps, a, 1u << SYM_QD) >= 0)
			fatal_at(t->loc, "dot() of an expression that already holds a velocity");
		/* diff_time holds inputs fixed: their derivative is unknown, not zero. */
		int u = symbol_of_class(ps, a, 1u << SYM_U);
		if (u >= 0)
			fatal_at(t->loc, "dot() of an expression that holds the input '%s', whose time "
			         "derivative is unknown", ex_sym_info(u)->name);
		if (symbol_of_class(ps, a, 1u << SYM_T) >= 0)
			fatal_at(t->loc, "dot() of an expression that holds the time 't': dot() is the "
			         "derivative along the coordinates only");
		if (has_fn(ps, a, FN_SIGN))
			fatal_at(t->loc, "dot() of an expression that holds sign(), whose derivative is an "
			         "impulse, not a function");
		Loc prev = ctx_enter(t->loc);
		Node *d = diff_time(a);
		ctx_leave(prev);
		return scalar(d);
	}
	if (a->kind == EX_NUM && ((fn == FN_SQRT && a->num.num < 0) ||
	                          (fn == FN_LOG && a->num.num <= 0)))
		fatal_at(t->loc, "%s of the constant %g is not a real number", fn_info[fn].name,
		         rat_to_double(a->num));
	if (b)
		return scalar(ex_fn2((FnKind)fn, a, b));
	return scalar(ex_fn((FnKind)fn, a));
}

/* primary = NUMBER | "pi" | "t" | call | IDENT | field_ref | point_ref | "(" expr ")"
 *         | "(" expr "," expr "," expr ")"                a vector of three scalars
 *   ("t": the time, where the reader allows it and no "(" follows; "R" in a body's lines,
 *   unless it is a declared name: that body's orientation) */
static Val primary(Parser *ps)
{
	Tok *t = rd_next(ps);
	if (rd_is_punct(t, '(')) {
		enter(ps, t);
		Loc at = rd_peek(ps)->loc;
		Val e = value(ps);
		Tok *c = rd_peek(ps);
		if (rd_is_punct(c, ',')) {
			Val v = {3, {0}};
			v.v[0] = need_scalar(e, at, "a vector's component");
			for (int k = 1; k < 3; k++) {
				c = rd_peek(ps);
				if (!rd_is_punct(c, ','))
					fatal_at(c->loc, "a vector has three components '(x, y, z)' but found %s",
					         rd_describe(c));
				rd_next(ps);
				at = rd_peek(ps)->loc;
				v.v[k] = need_scalar(value(ps), at, "a vector's component");
			}
			c = rd_peek(ps);
			if (rd_is_punct(c, ','))
				fatal_at(c->loc, "a vector has three components '(x, y, z)', not more");
			e = v;
		}
		if (!rd_is_punct(c, ')'))
			fatal_at(c->loc, "expected ')' to close the '(' at column %d but found %s", t->loc.col,
			         rd_describe(c));
		rd_next(ps);
		ps->depth--;
		return e;
	}
	if (t->kind == TK_NUM)
		return scalar(rd_number(t));
	if (t->kind != TK_IDENT)
		fatal_at(t->loc, "expected an expression but found %s", rd_describe(t));
	if (rd_is_word(t, "pi"))
		return scalar(ex_sym(0));
	if (rd_is_word(t, "t") && ps->tsym && !rd_is_punct(rd_peek(ps), '(')) {
		if (*ps->tsym < 0)
			*ps->tsym = ex_symbol("t", SYM_T, 0);
		return scalar(ex_sym(*ps->tsym));
	}
	if (rd_is_punct(rd_peek(ps), '('))
		return call(ps, t);
	Name *n = rd_lookup(ps, t->s, t->len);
	if (!n && rd_is_word(t, "R") && ps->cur_body >= 0 && ps->m->bodies[ps->cur_body].R[0]) {
		Val r = {9, {0}};
		memcpy(r.v, ps->m->bodies[ps->cur_body].R, sizeof r.v);
		return r;
	}
	if (!n) {
		if (is_fn_name(t->s, t->len) >= 0 || rd_is_word(t, "dot") ||
		    rd_spatial_fn(t->s, t->len) >= 0)
			fatal_at(t->loc, "function '%.*s' needs an argument in parentheses", t->len, t->s);
		int later = rd_later_body(ps, t);
		if (later)
			fatal_at(t->loc, "body '%.*s' is defined later, at line %d; a body may use only "
			         "earlier bodies", t->len, t->s, later);
		if (rd_is_word(t, "R") && ps->dim == 3 && ps->cur_body >= 0)
			fatal_at(t->loc, "body '%s' has no R yet: its R line comes first",
			         ps->m->bodies[ps->cur_body].name);
		rd_unknown(ps, t, "name", -1);
	}
	if (n->kind == N_BODY) {
		if (!rd_is_punct(rd_peek(ps), '.')) {
			if (ps->dim == 3)
				fatal_at(t->loc, "'%s' is a body; use %s.pos, %s.R, %s.x, %s.y or %s.z",
				         n->name, n->name, n->name, n->name, n->name, n->name);
			fatal_at(t->loc, "'%s' is a body; use %s.x, %s.y or %s.phi", n->name, n->name, n->name,
			         n->name);
		}
		rd_next(ps);
		Tok *f = rd_next(ps);
		return body_field(ps, n, f);
	}
	if (n->kind == N_POINT) {
		if (!rd_is_punct(rd_peek(ps), '.')) {
			if (ps->dim == 3)
				fatal_at(t->loc, "'%s' is a point; use %s.pos, %s.x, %s.y or %s.z", n->name,
				         n->name, n->name, n->name, n->name);
			fatal_at(t->loc, "'%s' is a point; use %s.x or %s.y", n->name, n->name, n->name);
		}
		rd_next(ps);
		return point_field(ps, n, rd_next(ps));
	}
	if (rd_is_punct(rd_peek(ps), '.'))
		fatal_at(rd_peek(ps)->loc, "'%s' is not a body", n->name);
	if (n->kind == N_LET)
		return n->val ? *n->val : scalar(n->node);
	return scalar(ex_sym(n->index));
}

static Val unary(Parser *ps);

/* power = primary [ "^" unary ]            right-associative: 2^3^2 = 2^9, -x^2 = -(x^2) */
static Val power(Parser *ps)
{
	Loc bat = rd_peek(ps)->loc;
	Val bv = primary(ps);
	Tok *t = rd_peek(ps);
	if (!rd_is_punct(t, '^'))
		return bv;
	Node *b = need_scalar(bv, bat, "'^'");
	rd_next(ps);
	enter(ps, t);
	Loc eat = rd_peek(ps)->loc;
	Node *e = need_scalar(unary(ps), eat, "'^'");
	ps->depth--;
	if (ex_is_zero(b) && e->kind == EX_NUM && e->num.num < 0)
		fatal_at(t->loc, "division by zero");
	if (e->kind == EX_NUM && e->num.den == 1 && (e->num.num > 1000 || e->num.num < -1000))
		fatal_at(t->loc, "exponent %lld is outside -1000..1000", (long long)e->num.num);
	Loc prev = ctx_enter(t->loc);
	Node *r = ex_pow(b, e);
	ctx_leave(prev);
	return scalar(r);
}

/* unary = ("-" | "+") unary | power */
static Val unary(Parser *ps)
{
	Tok *t = rd_peek(ps);
	if (rd_is_punct(t, '-') || rd_is_punct(t, '+')) {
		rd_next(ps);
		enter(ps, t);
		Val e = unary(ps);
		ps->depth--;
		if (t->s[0] == '+')
			return e;
		if (e.n == 9)
			fatal_at(t->loc, "the negative of a rotation is not a rotation");
		for (int i = 0; i < e.n; i++)
			e.v[i] = ex_neg(e.v[i]);
		return e;
	}
	return power(ps);
}

/* A growing list of operands, so that a sum or product of n operands is made once, not n times. */
typedef struct {
	Node **v;
	int n, cap;
	Node *buf[16];
} Operands;

static void push(Operands *o, Node *e)
{
	if (o->n == o->cap) {
		int cap = o->cap ? o->cap * 2 : 16;
		Node **v = arena_alloc(sizeof *v * (size_t)cap);
		if (o->n)
			memcpy(v, o->v, sizeof *v * (size_t)o->n);
		o->v = v;
		o->cap = cap;
	}
	o->v[o->n++] = e;
}

/* term = unary { ("*" | "/") unary }
 * The product of scalars is made once, at the end, in the context of its last operator; once a
 * vector or rotation comes, the product is made from left to right by the operands' types. */
static Val term(Parser *ps)
{
	Operands f = {0};
	Val acc = unary(ps);
	int typed = acc.n != 1;
	if (!typed)
		push(&f, acc.v[0]);
	Loc outer = {0};
	int ops = 0;
	for (;;) {
		Tok *t = rd_peek(ps);
		if (!rd_is_punct(t, '*') && !rd_is_punct(t, '/'))
			break;
		rd_next(ps);
		Val rv = unary(ps);
		Loc was = ctx_enter(t->loc);
		if (!ops++)
			outer = was;
		if (t->s[0] == '/') {
			if (rv.n != 1)
				fatal_at(t->loc, "a division by %s", rd_type_name(rv.n));
			if (typed && acc.n == 9)
				fatal_at(t->loc, "a rotation divided by a scalar is not a rotation");
		}
		if (!typed && rv.n != 1) {
			typed = 1;
			Node *s = f.n == 1 ? f.v[0] : ex_mulv(f.v, f.n);
			acc = times(scalar(s), rv, t);
			continue;
		}
		Node *r = rv.v[0];
		if (t->s[0] == '*') {
			if (typed)
				acc = times(acc, rv, t);
			else
				push(&f, r);
		} else if (ex_is_zero(r) || ex_is_zero(canon(r))) {
			fatal_at(t->loc, "division by zero");
		} else if (typed) {
			acc = scale(ex_powi(r, -1), acc);
		} else {
			push(&f, ex_powi(r, -1));
		}
	}
	if (!typed)
		acc = scalar(f.n == 1 ? f.v[0] : ex_mulv(f.v, f.n));
	if (ops)
		ctx_leave(outer);
	return acc;
}

/* expr = term { ("+" | "-") term }
 * The sum is made once, at the end, in the context of its last operator; the terms are all
 * scalars or all vectors (a sum of rotations is not a rotation). */
static Val value(Parser *ps)
{
	Operands t[3] = {{0}};
	Val first = term(ps);
	for (int i = 0; i < first.n && first.n != 9; i++)
		push(&t[i], first.v[i]);
	Loc outer = {0};
	int ops = 0;
	for (;;) {
		Tok *op = rd_peek(ps);
		if (!rd_is_punct(op, '+') && !rd_is_punct(op, '-'))
			break;
		if (first.n == 9)
			fatal_at(op->loc, "a sum of rotations is not a rotation");
		rd_next(ps);
		Val r = term(ps);
		Loc was = ctx_enter(op->loc);
		if (!ops++)
			outer = was;
		if (r.n != first.n)
			fatal_at(op->loc, "%s %s %s", rd_type_name(first.n), op->s[0] == '+' ? "plus" :
			         "minus", rd_type_name(r.n));
		for (int i = 0; i < r.n; i++)
			push(&t[i], op->s[0] == '+' ? r.v[i] : ex_neg(r.v[i]));
	}
	if (first.n != 9)
		for (int i = 0; i < first.n; i++)
			first.v[i] = t[i].n == 1 ? t[i].v[0] : ex_addv(t[i].v, t[i].n);
	if (ops)
		ctx_leave(outer);
	return first;
}

/* One expression of a statement, in the error context of its first token (which *loc receives,
 * for later messages). */
Val rd_value_at(Parser *ps, Loc *loc, int dot_ok)
{
	if (loc)
		*loc = rd_peek(ps)->loc;
	Tok *t = rd_peek(ps);
	if (t->kind == TK_NL || t->kind == TK_EOF)
		fatal_at(t->loc, "expected an expression but found %s", rd_describe(t));
	ps->dot_ok = dot_ok;
	ps->depth = 0;
	Loc start = t->loc;
	Loc prev = ctx_enter(start);
	Val e = value(ps);
	ctx_leave(prev);
	ps->dot_ok = 0;
	for (int i = 0; i < e.n; i++)
		if (e.v[i]->depth > EX_MAX_DEPTH)
			fatal_at(start, "expression nested deeper than %d levels (counting lets and body "
			         "fields)", EX_MAX_DEPTH);
	return e;
}

Node *rd_expr_at(Parser *ps, Loc *loc, int dot_ok)
{
	Loc at;
	Val e = rd_value_at(ps, &at, dot_ok);
	if (loc)
		*loc = at;
	if (e.n != 1)
		fatal_at(at, "expected a scalar here but found %s", rd_type_name(e.n));
	return e.v[0];
}

/* ---- symbols of an expression ---- */

/* The lowest-numbered symbol of e whose class is in mask (1 << SymClass), or -1.  It walks e
 * alone, with a stamp per node kept across calls: n checks of small expressions cost their
 * size, not n times the model's (100 000 defaults would otherwise take a mark array each). */
static int scan(Parser *ps, Node *e, unsigned mask, int fn, int *found);

static int symbol_of_class(Parser *ps, Node *e, unsigned mask)
{
	return scan(ps, e, mask, -1, NULL);
}

/* Does e hold a call of fn? */
static int has_fn(Parser *ps, Node *e, FnKind fn)
{
	int found = 0;
	scan(ps, e, 0, (int)fn, &found);
	return found;
}

/* symbol_of_class, and *found = 1 when a node of e is a call of fn (fn >= 0). */
static int scan(Parser *ps, Node *e, unsigned mask, int fn, int *found)
{
	uint32_t count = ex_count();
	if (count > ps->capseen) {
		ps->capseen = count > UINT32_MAX / 2 ? UINT32_MAX : count * 2;
		ps->seen = arena_alloc(sizeof *ps->seen * ps->capseen);
		ps->stamp = 0;
	}
	uint32_t stamp = ++ps->stamp;
	int best = -1;
	size_t sp = 0;
	if (!ps->capstack) {
		ps->capstack = 256;
		ps->stack = arena_alloc(sizeof *ps->stack * ps->capstack);
	}
	ps->stack[sp++] = e;
	while (sp) {
		Node *n = ps->stack[--sp];
		if (ps->seen[n->id] == stamp)
			continue;
		ps->seen[n->id] = stamp;
		if (n->kind == EX_SYM && (mask >> ex_sym_info(n->op)->cls & 1) && (best < 0 || n->op < best))
			best = n->op;
		if (fn >= 0 && n->kind == EX_FN && n->op == fn)
			*found = 1;
		if (sp + (size_t)n->nargs > ps->capstack) {
			size_t cap = ps->capstack;
			while (sp + (size_t)n->nargs > cap)
				cap *= 2;
			Node **ns = arena_alloc(sizeof *ns * cap);
			memcpy(ns, ps->stack, sizeof *ns * sp);
			ps->stack = ns;
			ps->capstack = cap;
		}
		for (int k = 0; k < n->nargs; k++)
			ps->stack[sp++] = n->args[k];
	}
	return best;
}

/* An expression that may not use some classes of symbols: what it is and what it may use.  The
 * time is refused everywhere but in force and load lines (and lets): the derivations assume
 * scleronomic coordinates, positions, masses and the potential independent of t (a moving
 * support would need the partial derivatives in t that they leave out). */
void rd_restrict_to(Parser *ps, Node *e, Loc loc, unsigned forbidden, const char *what,
                        const char *may)
{
	if (symbol_of_class(ps, e, 1u << SYM_T) >= 0)
		fatal_at(loc, "%s depends on the time 't': only force and load lines may (the "
		         "derivations assume positions, masses and the potential independent of time)",
		         what);
	int s = symbol_of_class(ps, e, forbidden);
	if (s >= 0)
		fatal_at(loc, "%s depends on the %s '%s': %s", what, sym_classes[ex_sym_info(s)->cls].what,
		         ex_sym_info(s)->name, may);
}

/* Masses, inertias and gravity are constants of the motion; they and the potential enter the
 * energy function, which takes (q, qd, p): no inputs either. */

/* The values of constant expressions (defaults) share one cache (`constants`, beside by_hash)
 * for the whole read, since a node's value does not change; read_reset frees it. */
double rd_constant_value(Parser *ps, Node *e, Loc loc)
{
	int s = symbol_of_class(ps, e, CONSTANT_IN_MOTION | 1u << SYM_P | 1u << SYM_T);
	if (s >= 0)
		fatal_at(loc, "a default value must be a constant, not use '%s'", ex_sym_info(s)->name);
	if (!constants_on) {
		eval_begin(&constants, NULL);
		constants_on = 1;
	}
	return eval(&constants, e);
}

/* The derivations differentiate body coordinates and the potential: the derivative of sign()
 * there would be an impulse, which no expression holds (diff takes it as 0). */
void rd_no_sign(Parser *ps, Node *e, Loc loc, const char *what)
{
	if (has_fn(ps, e, FN_SIGN))
		fatal_at(loc, "%s uses sign(), whose derivative is an impulse, not a function: sign() "
		         "may appear only in force and load lines", what);
}


int rd_coordinate(Parser *ps, Tok *t)
{
	if (t->kind != TK_IDENT)
		fatal_at(t->loc, "expected a coordinate name but found %s", rd_describe(t));
	Name *n = rd_lookup(ps, t->s, t->len);
	if (!n)
		rd_unknown(ps, t, "coordinate", N_COORD);
	if (n->kind != N_COORD)
		fatal_at(t->loc, "'%s' is not a coordinate", n->name);
	return ex_sym_info(n->index)->index;
}
