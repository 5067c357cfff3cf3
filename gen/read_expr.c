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
 *   use.  The grammar of an expression, one rule above each function that reads it.
 * Breaks: nothing; the statements (read.c, read_event.c) build on it.
 *
 * expr      = term { ("+" | "-") term }
 * NUMBER    = as number.h says, without a sign (a sign is an operator)
 */
#include "read.h"

#include <errno.h>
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
	if (is_fn_name(t->s, t->len) >= 0)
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

static Eval constants;
static int constants_on;

void read_reset(void)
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

static Node *expr(Parser *ps);

static void enter(Parser *ps, const Tok *t)
{
	if (++ps->depth > MAX_DEPTH)
		fatal_at(t->loc, "expression nested deeper than %d levels", MAX_DEPTH);
}

/* field_ref = IDENT "." ("x" | "y" | "phi")      IDENT a body declared earlier */
static Node *body_field(Parser *ps, Name *n, const Tok *field)
{
	Body *b = &ps->m->bodies[n->index];
	Node *v = NULL;
	if (rd_is_word(field, "x"))
		v = b->x;
	else if (rd_is_word(field, "y"))
		v = b->y;
	else if (rd_is_word(field, "phi"))
		v = b->phi;
	else
		fatal_at(field->loc, "a body has fields x, y and phi, not %s", rd_describe(field));
	if (!v)
		fatal_at(field->loc, "body '%s' has no %.*s yet", b->name, field->len, field->s);
	return v;
}

/* point_ref = IDENT "." ("x" | "y")                IDENT a point declared earlier */
static Node *point_field(Parser *ps, Name *n, const Tok *field)
{
	Point *k = &ps->m->points[n->index];
	Node *v = NULL;
	if (rd_is_word(field, "x"))
		v = k->x;
	else if (rd_is_word(field, "y"))
		v = k->y;
	else
		fatal_at(field->loc, "a point has fields x and y, not %s", rd_describe(field));
	if (!v)
		fatal_at(field->loc, "point '%s' has no %.*s yet", k->name, field->len, field->s);
	return v;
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

/* call = (FUNCTION | "dot") "(" expr [ "," expr ] ")"
 * dot() only in force, load and event lines; two arguments for min, max and atan2(y, x) */
static Node *call(Parser *ps, Tok *t)
{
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
	enter(ps, open);
	Node *a = expr(ps), *b = NULL;
	Tok *c = rd_peek(ps);
	if (nargs == 2) {
		if (!rd_is_punct(c, ','))
			fatal_at(c->loc, "%.*s() takes two arguments but found %s", t->len, t->s,
			         rd_describe(c));
		rd_next(ps);
		b = expr(ps);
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
		return d;
	}
	if (a->kind == EX_NUM && ((fn == FN_SQRT && a->num.num < 0) ||
	                          (fn == FN_LOG && a->num.num <= 0)))
		fatal_at(t->loc, "%s of the constant %g is not a real number", fn_info[fn].name,
		         rat_to_double(a->num));
	if (b)
		return ex_fn2((FnKind)fn, a, b);
	return ex_fn((FnKind)fn, a);
}

/* primary = NUMBER | "pi" | "t" | call | IDENT | field_ref | point_ref | "(" expr ")"
 *   ("t": the time, where the reader allows it and no "(" follows) */
static Node *primary(Parser *ps)
{
	Tok *t = rd_next(ps);
	if (rd_is_punct(t, '(')) {
		enter(ps, t);
		Node *e = expr(ps);
		Tok *c = rd_peek(ps);
		if (!rd_is_punct(c, ')'))
			fatal_at(c->loc, "expected ')' to close the '(' at column %d but found %s", t->loc.col,
			         rd_describe(c));
		rd_next(ps);
		ps->depth--;
		return e;
	}
	if (t->kind == TK_NUM)
		return rd_number(t);
	if (t->kind != TK_IDENT)
		fatal_at(t->loc, "expected an expression but found %s", rd_describe(t));
	if (rd_is_word(t, "pi"))
		return ex_sym(0);
	if (rd_is_word(t, "t") && ps->tsym && !rd_is_punct(rd_peek(ps), '(')) {
		if (*ps->tsym < 0)
			*ps->tsym = ex_symbol("t", SYM_T, 0);
		return ex_sym(*ps->tsym);
	}
	if (rd_is_punct(rd_peek(ps), '('))
		return call(ps, t);
	Name *n = rd_lookup(ps, t->s, t->len);
	if (!n) {
		if (is_fn_name(t->s, t->len) >= 0 || rd_is_word(t, "dot"))
			fatal_at(t->loc, "function '%.*s' needs an argument in parentheses", t->len, t->s);
		int later = rd_later_body(ps, t);
		if (later)
			fatal_at(t->loc, "body '%.*s' is defined later, at line %d; a body may use only "
			         "earlier bodies", t->len, t->s, later);
		rd_unknown(ps, t, "name", -1);
	}
	if (n->kind == N_BODY) {
		if (!rd_is_punct(rd_peek(ps), '.'))
			fatal_at(t->loc, "'%s' is a body; use %s.x, %s.y or %s.phi", n->name, n->name, n->name,
			         n->name);
		rd_next(ps);
		Tok *f = rd_next(ps);
		return body_field(ps, n, f);
	}
	if (n->kind == N_POINT) {
		if (!rd_is_punct(rd_peek(ps), '.'))
			fatal_at(t->loc, "'%s' is a point; use %s.x or %s.y", n->name, n->name, n->name);
		rd_next(ps);
		return point_field(ps, n, rd_next(ps));
	}
	if (rd_is_punct(rd_peek(ps), '.'))
		fatal_at(rd_peek(ps)->loc, "'%s' is not a body", n->name);
	if (n->kind == N_LET)
		return n->node;
	return ex_sym(n->index);
}

static Node *unary(Parser *ps);

/* power = primary [ "^" unary ]            right-associative: 2^3^2 = 2^9, -x^2 = -(x^2) */
static Node *power(Parser *ps)
{
	Node *b = primary(ps);
	Tok *t = rd_peek(ps);
	if (!rd_is_punct(t, '^'))
		return b;
	rd_next(ps);
	enter(ps, t);
	Node *e = unary(ps);
	ps->depth--;
	if (ex_is_zero(b) && e->kind == EX_NUM && e->num.num < 0)
		fatal_at(t->loc, "division by zero");
	if (e->kind == EX_NUM && e->num.den == 1 && (e->num.num > 1000 || e->num.num < -1000))
		fatal_at(t->loc, "exponent %lld is outside -1000..1000", (long long)e->num.num);
	Loc prev = ctx_enter(t->loc);
	Node *r = ex_pow(b, e);
	ctx_leave(prev);
	return r;
}

/* unary = ("-" | "+") unary | power */
static Node *unary(Parser *ps)
{
	Tok *t = rd_peek(ps);
	if (rd_is_punct(t, '-') || rd_is_punct(t, '+')) {
		rd_next(ps);
		enter(ps, t);
		Node *e = unary(ps);
		ps->depth--;
		return t->s[0] == '-' ? ex_neg(e) : e;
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
 * The product is made once, at the end, in the context of its last operator. */
static Node *term(Parser *ps)
{
	Operands f = {0};
	push(&f, unary(ps));
	Loc outer = {0};
	int ops = 0;
	for (;;) {
		Tok *t = rd_peek(ps);
		if (!rd_is_punct(t, '*') && !rd_is_punct(t, '/'))
			break;
		rd_next(ps);
		Node *r = unary(ps);
		Loc was = ctx_enter(t->loc);
		if (!ops++)
			outer = was;
		if (t->s[0] == '*')
			push(&f, r);
		else if (ex_is_zero(r) || ex_is_zero(canon(r)))
			fatal_at(t->loc, "division by zero");
		else
			push(&f, ex_powi(r, -1));
	}
	Node *e = f.n == 1 ? f.v[0] : ex_mulv(f.v, f.n);
	if (ops)
		ctx_leave(outer);
	return e;
}

/* expr = term { ("+" | "-") term }
 * The sum is made once, at the end, in the context of its last operator. */
static Node *expr(Parser *ps)
{
	Operands t = {0};
	push(&t, term(ps));
	Loc outer = {0};
	int ops = 0;
	for (;;) {
		Tok *op = rd_peek(ps);
		if (!rd_is_punct(op, '+') && !rd_is_punct(op, '-'))
			break;
		rd_next(ps);
		Node *r = term(ps);
		Loc was = ctx_enter(op->loc);
		if (!ops++)
			outer = was;
		push(&t, op->s[0] == '+' ? r : ex_neg(r));
	}
	Node *e = t.n == 1 ? t.v[0] : ex_addv(t.v, t.n);
	if (ops)
		ctx_leave(outer);
	return e;
}

/* One expression of a statement, in the error context of its first token (which *loc receives,
 * for later messages). */
Node *rd_expr_at(Parser *ps, Loc *loc, int dot_ok)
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
	Node *e = expr(ps);
	ctx_leave(prev);
	ps->dot_ok = 0;
	if (e->depth > EX_MAX_DEPTH)
		fatal_at(start, "expression nested deeper than %d levels (counting lets and body "
		         "fields)", EX_MAX_DEPTH);
	return e;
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
