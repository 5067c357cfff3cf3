/*
 * cse.c: common subexpressions and the flat C of one function body.
 *
 * Requires: root nodes (canonical forms of the cells).  Produces: C statements that compute
 * out[i] = root i, with every node used more than once computed once into a local temporary.
 * Because nodes are hash-consed, a shared subexpression is a shared pointer: CSE is counting
 * parents and scheduling, not searching.  Every sin and cos is its own temporary, integer powers
 * become products (a shared power is a temporary of its own), constants are printed with the
 * fewest digits that read back to the same value.
 *
 * Output cells that are a canonical zero are written by one loop per array when there are more
 * than CSE_ZERO_LINES of them.  The outputs come after every temporary; in the compact schedule
 * (cse_set_compact: 3-D models) each cell comes as soon as its value is complete instead, so
 * that what it alone uses is not kept across the rest of the function (the compilers spill
 * less), the output arrays are visited largest first, and a function of at most
 * CSE_COMPACT_NODES nodes is cut into pieces of CSE_COMPACT_PIECE_BYTES.  Limits keep every
 * function within what the compilers take: a line nests at most CSE_MAX_NESTING brackets (a
 * deeper subexpression becomes a temporary of its own, so this only changes the output of deep
 * expressions); a function that may be split
 * (CseSplit) goes on in a new static piece past CSE_PIECE_BYTES, the temporaries that a later
 * piece uses passed through a local array w[] of the calling body, and only one statement over
 * CSE_MAX_BYTES is refused; any other function holds at most CSE_MAX_BYTES of C (past that the
 * model is refused).  Every temporary of the scheduling comes from the scratch arena, so an
 * error that jumps back to a caller leaks nothing.
 */
#include "eomgen.h"

#include <ctype.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
	Str *out;           /* the piece being written */
	size_t start;       /* out->len when the function (split: the statement) began */
	const char *fname;  /* the function's name, for the size limit's error */
	const RealType *rt;
	uint32_t *uses;     /* by node id */
	int *temp;          /* by node id: temporary number, or -1 */
	uint32_t *nest;     /* by node id: brackets its inline text nests at most */
	int ntemp;
	OpCount *ops;
	const CseSplit *split;  /* NULL: one body */
	Str *piece;         /* split: the pieces' bodies */
	int npiece, cappiece;
	int *def;           /* split: by temporary, the piece that computes it */
	int *slot;          /* split: by temporary, its cell of w[], or -1 */
	int nslot;
	size_t piece_bytes; /* split: a piece ends past this */
} Cse;

/* The compact schedule (cse_set_compact), for every function from here on. */
static int compact;

void cse_set_compact(int on)
{
	compact = on;
}

static void print_real(Str *s, const RealType *rt, double v)
{
	str_real(s, v, rt->suffix[0] == 'f');
}

static void print_num(Cse *c, Rat r)
{
	double v = (double)r.num / (double)r.den;
	if (c->rt->suffix[0] == 'f')
		v = (double)(float)((double)r.num / (double)r.den);
	print_real(c->out, c->rt, v);
}

static int is_leaf(const Node *e)
{
	return e->kind == EX_NUM || e->kind == EX_SYM;
}

/* Shared nodes get temporaries, but a scaled leaf (-q[2], 0.5*p[1]) is cheaper to repeat. */
static int needs_temp(const Cse *c, const Node *e)
{
	if (is_leaf(e))
		return 0;
	if (e->kind == EX_MUL && e->nargs == 2 && e->args[0]->kind == EX_NUM && is_leaf(e->args[1]))
		return 0;
	if (e->kind == EX_FN || (e->kind == EX_POW && !(e->args[1]->kind == EX_NUM &&
	                                                e->args[1]->num.den == 1)))
		return 1;
	return c->uses[e->id] > 1;
}

static void expr(Cse *c, Node *e, int prec);

static const char *array_of(SymClass cls)
{
	switch (cls) {
	case SYM_Q: return "q";
	case SYM_QD: return "qd";
	case SYM_P: return "p";
	case SYM_U: return "u";
	case SYM_QDD: return "qdd";
	case SYM_PI:
	case SYM_T: break;
	}
	return NULL;
}

static void leaf(Cse *c, Node *e)
{
	if (e->kind == EX_NUM) {
		print_num(c, e->num);
		return;
	}
	Symbol *s = ex_sym_info(e->op);
	if (s->cls == SYM_PI) {
		print_real(c->out, c->rt, EX_PI);
		return;
	}
	if (s->cls == SYM_T) {
		str_puts(c->out, "t");
		return;
	}
	str_printf(c->out, "%s[%d]", array_of(s->cls), s->index);
}

/* base^n for n >= 1 as a product of the base; the base is a leaf or a temporary. */
static void power(Cse *c, Node *base, int64_t n)
{
	for (int64_t i = 0; i < n; i++) {
		if (i) {
			str_putc(c->out, '*');
			c->ops->muls++;
		}
		expr(c, base, 3);
	}
}

/* A factor printed after '/': a negative integer power with no temporary of its own (a shared
 * reciprocal is a temporary, multiplied in like any other factor). */
static int is_denominator(const Cse *c, const Node *f)
{
	return c->temp[f->id] < 0 && f->kind == EX_POW && f->args[1]->kind == EX_NUM && f->args[1]->num.den == 1 &&
	       f->args[1]->num.num < 0;
}

/* Precedence: 1 sum, 2 product, 3 atom.  A factor with a negative integer exponent goes to the
 * denominator.  flip prints the product negated (its sign was printed as a " - "). */
static void product(Cse *c, Node *e, int prec, int flip)
{
	int start = 0;
	Rat k = rat(1, 1);
	if (e->args[0]->kind == EX_NUM) {
		k = e->args[0]->num;
		start = 1;
	}
	if (flip)
		k = rat_neg(k);
	int neg = k.num < 0;
	if (neg) {
		k = rat_neg(k);
		if (prec > 1)
			str_putc(c->out, '(');
		str_putc(c->out, '-');
	}
	int nnum = 0, nden = 0, paren = 0;
	if (!rat_is(k, 1)) {
		print_num(c, k);
		nnum++;
	}
	for (int i = start; i < e->nargs; i++) {
		Node *f = e->args[i];
		if (is_denominator(c, f)) {
			nden++;
			paren |= f->args[1]->num.num < -1;
			continue;
		}
		if (nnum++) {
			str_putc(c->out, '*');
			c->ops->muls++;
		}
		expr(c, f, 2);
	}
	if (!nnum)
		print_real(c->out, c->rt, 1.0);
	if (nden) {
		paren |= nden > 1;
		str_puts(c->out, paren ? "/(" : "/");
		c->ops->divs++;
		int d = 0;
		for (int i = start; i < e->nargs; i++) {
			Node *f = e->args[i];
			if (!is_denominator(c, f))
				continue;
			if (d++) {
				str_putc(c->out, '*');
				c->ops->muls++;
			}
			power(c, f->args[0], -f->args[1]->num.num);
		}
		if (paren)
			str_putc(c->out, ')');
	}
	if (neg && prec > 1)
		str_putc(c->out, ')');
}

static int is_negative_term(const Node *t)
{
	if (t->kind == EX_NUM)
		return t->num.num < 0;
	return t->kind == EX_MUL && t->args[0]->kind == EX_NUM && t->args[0]->num.num < 0;
}

static void sum(Cse *c, Node *e, int prec)
{
	if (prec > 1)
		str_putc(c->out, '(');
	for (int i = 0; i < e->nargs; i++) {
		Node *t = e->args[i];
		int neg = i > 0 && is_negative_term(t) && c->temp[t->id] < 0;
		if (i) {
			str_puts(c->out, neg ? " - " : " + ");
			c->ops->adds++;
		}
		if (!neg)
			expr(c, t, 1);
		else if (t->kind == EX_NUM)
			print_num(c, rat_neg(t->num));
		else
			product(c, t, 1, 1);
	}
	if (prec > 1)
		str_putc(c->out, ')');
}

static void body(Cse *c, Node *e, int prec);

static NORETURN void too_big(const Cse *c)
{
	if (c->split)
		fatal("a statement of the generated function %s exceeds the limit of %d bytes of C "
		      "(CSE_MAX_BYTES)", c->fname, CSE_MAX_BYTES);
	fatal("the generated function %s exceeds the limit of %d bytes of C per function "
	      "(CSE_MAX_BYTES)", c->fname, CSE_MAX_BYTES);
}

/* Temporary t where it is used: a local of the current piece, or the cell of w[] that the
 * piece computing it stores it in (that store is added to that piece here, on first use). */
static void temp_ref(Cse *c, int t)
{
	if (!c->split || c->def[t] == c->npiece - 1) {
		str_printf(c->out, "t%d", t);
		return;
	}
	if (c->slot[t] < 0) {
		c->slot[t] = c->nslot++;
		str_printf(&c->piece[c->def[t]], "\tw[%d] = t%d;\n", c->slot[t], t);
	}
	str_printf(c->out, "w[%d]", c->slot[t]);
}

/* Before each statement: split, a piece past its size (CSE_PIECE_BYTES) ends and the next
 * begins. */
static void statement(Cse *c)
{
	if (!c->split) {
		if (c->out->len - c->start > CSE_MAX_BYTES)
			too_big(c);
		return;
	}
	if (!c->npiece || c->out->len > c->piece_bytes) {
		if (c->npiece == c->cappiece) {
			int cap = c->cappiece ? 2 * c->cappiece : 8;
			c->piece = scratch_grow(c->piece, sizeof *c->piece * (size_t)c->cappiece,
			                        sizeof *c->piece * (size_t)cap);
			c->cappiece = cap;
		}
		c->piece[c->npiece] = (Str){0};
		c->out = &c->piece[c->npiece++];
	}
	c->start = c->out->len;
}

static void expr(Cse *c, Node *e, int prec)
{
	if (c->out->len - c->start > CSE_MAX_BYTES)
		too_big(c);
	if (e->kind == EX_NUM || e->kind == EX_SYM) {
		if (e->kind == EX_NUM && e->num.num < 0 && prec > 1) {
			str_putc(c->out, '(');
			leaf(c, e);
			str_putc(c->out, ')');
			return;
		}
		leaf(c, e);
		return;
	}
	int t = c->temp[e->id];
	if (t >= 0) {
		temp_ref(c, t);
		return;
	}
	body(c, e, prec);
}

static void body(Cse *c, Node *e, int prec)
{
	switch (e->kind) {
	case EX_NUM:
	case EX_SYM:
		expr(c, e, prec);
		return;
	case EX_ADD:
		sum(c, e, prec);
		return;
	case EX_MUL:
		product(c, e, prec, 0);
		return;
	case EX_POW: {
		Node *x = e->args[1];
		if (x->kind == EX_NUM && x->num.den == 1) {
			int64_t n = x->num.num;
			if (n < 0) {
				if (prec > 2)
					str_putc(c->out, '(');
				print_real(c->out, c->rt, 1.0);
				str_putc(c->out, '/');
				c->ops->divs++;
				if (n < -1)
					str_putc(c->out, '(');
				power(c, e->args[0], -n);
				if (n < -1)
					str_putc(c->out, ')');
				if (prec > 2)
					str_putc(c->out, ')');
				return;
			}
			if (prec > 2 && n > 1)
				str_putc(c->out, '(');
			power(c, e->args[0], n);
			if (prec > 2 && n > 1)
				str_putc(c->out, ')');
			return;
		}
		str_printf(c->out, "pow%s(", c->rt->suffix);
		c->ops->calls++;
		expr(c, e->args[0], 0);
		str_puts(c->out, ", ");
		expr(c, x, 0);
		str_putc(c->out, ')');
		return;
	}
	case EX_FN:
		if (!fn_info[e->op].cname) {
			/* sign(x), branch-free: its argument is a leaf or a temporary (count) */
			str_printf(c->out, "(%s)((", c->rt->real);
			expr(c, e->args[0], 3);
			str_puts(c->out, " > 0) - (");
			expr(c, e->args[0], 3);
			str_puts(c->out, " < 0))");
			c->ops->adds++;
			return;
		}
		str_printf(c->out, "%s%s(", fn_info[e->op].cname, c->rt->suffix);
		c->ops->calls++;
		for (int i = 0; i < e->nargs; i++) {
			if (i)
				str_puts(c->out, ", ");
			expr(c, e->args[i], 0);
		}
		str_putc(c->out, ')');
		return;
	}
}

/* Count parents in the subgraph reachable from the roots; visit order is the schedule. */
static void count(Cse *c, Node **roots, int n, Node ***order, int *norder)
{
	uint32_t cap = ex_count();
	unsigned char *state = scratch_alloc(cap);     /* 0 new, 1 open, 2 done */
	size_t scap = 1024, sp = 0;
	Node **stack = scratch_alloc(sizeof *stack * scap);
	Node **ord = scratch_alloc(sizeof *ord * cap);
	int no = 0;
	for (int r = 0; r < n; r++) {
		c->uses[roots[r]->id]++;
		stack[sp++] = roots[r];
		while (sp) {
			Node *e = stack[sp - 1];
			if (state[e->id] == 2) {
				sp--;
				continue;
			}
			if (state[e->id] == 0) {
				state[e->id] = 1;
				/* sign prints its argument twice: a use more makes it a temporary */
				if (e->kind == EX_FN && !fn_info[e->op].cname)
					c->uses[e->args[0]->id]++;
				for (int i = e->nargs - 1; i >= 0; i--) {
					Node *a = e->args[i];
					c->uses[a->id]++;
					if (state[a->id])
						continue;
					if (sp == scap) {
						stack = scratch_grow(stack, sizeof *stack * scap,
						                     sizeof *stack * scap * 2);
						scap *= 2;
					}
					stack[sp++] = a;
				}
				continue;
			}
			state[e->id] = 2;
			ord[no++] = e;
			sp--;
		}
	}
	*order = ord;
	*norder = no;
}

/* An upper bound on the brackets the inline text of e nests: a leaf is one (q[0], or (-0.5)),
 * a temporary none, and no node adds more than two around its arguments (the sign and the
 * denominator of a product, "(1.0/(" of a reciprocal power). */
static uint32_t nesting(const Cse *c, const Node *e)
{
	if (is_leaf(e))
		return 1;
	uint32_t d = 0;
	for (int i = 0; i < e->nargs; i++) {
		const Node *a = e->args[i];
		uint32_t da = c->temp[a->id] >= 0 ? 0 : c->nest[a->id];
		if (da > d)
			d = da;
	}
	return d + 2;
}

static int is_zero(const Node *e)
{
	return e->kind == EX_NUM && e->num.num == 0;
}

/* Does code use name as a whole identifier: an array (name[) or, for t, the scalar? */
int cse_uses(const char *code, const char *name)
{
	size_t n = strlen(name);
	int scalar = !strcmp(name, "t");
	for (const char *p = code; p && (p = strstr(p, name)); p++) {
		if (p != code && (isalnum((unsigned char)p[-1]) || p[-1] == '_'))
			continue;
		if (scalar ? !(isalnum((unsigned char)p[n]) || p[n] == '_') : p[n] == '[')
			return 1;
	}
	return 0;
}

/* The pieces as static functions into split->pieces, and into code the body that calls them
 * in order with one work array w[] for the temporaries that one piece computes and a later one
 * uses. */
static void assemble(Cse *c, Str *code)
{
	const CseSplit *sp = c->split;
	const char *r = c->rt->real;
	for (int k = 0; k < c->npiece; k++) {
		Str *b = &c->piece[k];
		str_printf(sp->pieces, "\n/* part %d of %d of %s */\nstatic void %s_part%d(%s", k + 1,
		           c->npiece, sp->name, sp->name, k, sp->params);
		if (c->nslot)
			str_printf(sp->pieces, ", %s *w", r);
		str_puts(sp->pieces, ")\n{\n");
		const char *a = sp->args;
		while (*a) {
			size_t n = strcspn(a, ", ");
			Str name = {0};
			str_putn(&name, a, n);
			if (!cse_uses(b->buf ? b->buf : "", name.buf))
				str_printf(sp->pieces, "\t(void)%s;\n", name.buf);
			a += n;
			a += strspn(a, ", ");
		}
		if (c->nslot && !cse_uses(b->buf ? b->buf : "", "w"))
			str_puts(sp->pieces, "\t(void)w;\n");
		str_puts(sp->pieces, b->buf ? b->buf : "");
		str_puts(sp->pieces, "}\n");
	}
	if (c->nslot)
		str_printf(code, "\t%s w[%d];\n", r, c->nslot);
	for (int k = 0; k < c->npiece; k++)
		str_printf(code, "\t%s_part%d(%s%s);\n", sp->name, k, sp->args, c->nslot ? ", w" : "");
}

/* The zero cells of one output array by one loop, if it has more than CSE_ZERO_LINES of them;
 * whether it does. */
static int zero_loop(Cse *c, Node **roots, int n, const char *name)
{
	int zeros = 0;
	for (int i = 0; i < n; i++)
		zeros += is_zero(roots[i]);
	if (zeros <= CSE_ZERO_LINES)
		return 0;
	statement(c);
	str_printf(c->out, "\tfor (int i = 0; i < %d; i++)\n\t\t%s[i] = ", n, name);
	print_real(c->out, c->rt, 0.0);
	str_puts(c->out, ";\n");
	return 1;
}

static void cell(Cse *c, const char *name, int i, Node *e)
{
	statement(c);
	str_printf(c->out, "\t%s[%d] = ", name, i);
	expr(c, e, 0);
	str_puts(c->out, ";\n");
}

/* The outputs of one array: its zero cells by one loop (zero_loop), then the others; or every
 * cell in order. */
static void outputs(Cse *c, Node **roots, int n, const char *name)
{
	int loop = zero_loop(c, roots, n, name);
	for (int i = 0; i < n; i++)
		if (!loop || !is_zero(roots[i]))
			cell(c, name, i, roots[i]);
}

/* The compact schedule's outputs: which cells stand at each node, by node id, linked. */
typedef struct {
	Map first;          /* node id + 1 -> output index + 1 */
	int *next;          /* by output: the next output of the same node + 1, or 0 */
	int *array;         /* by output: its array */
	int *index;         /* by output: its index in its array */
	char *loop;         /* by array: its zero cells written by a loop */
} Cells;

static void cells_of(Cse *c, Cells *cs, Node **roots, const int *counts, const char *const *names,
                     int nparts)
{
	int n = 0;
	for (int k = 0; k < nparts; k++)
		n += counts[k];
	cs->first = (Map){.in_scratch = 1};
	cs->next = scratch_alloc(sizeof *cs->next * (size_t)(n + 1));
	cs->array = scratch_alloc(sizeof *cs->array * (size_t)(n + 1));
	cs->index = scratch_alloc(sizeof *cs->index * (size_t)(n + 1));
	cs->loop = scratch_alloc((size_t)nparts + 1);
	for (int k = 0, at = 0; k < nparts; at += counts[k++]) {
		cs->loop[k] = (char)zero_loop(c, roots + at, counts[k], names[k]);
		for (int i = 0; i < counts[k]; i++) {
			cs->array[at + i] = k;
			cs->index[at + i] = i;
		}
	}
	for (int i = n - 1; i >= 0; i--) {
		uint64_t key = (uint64_t)roots[i]->id + 1;
		cs->next[i] = (int)(intptr_t)map_get(&cs->first, key);
		map_put(&cs->first, key, (void *)(intptr_t)(i + 1));
	}
}

/* The compact schedule visits the output arrays largest first (their DAGs' sizes): a force's
 * cells hold most of what the mass matrix's cells use, and computed first they leave less to
 * keep for the rest (the 2-rod chain's dynamics 71 -> 65 ns, the 4-rod's Lagrange 727 -> 707). */
static Node **largest_first(Node **all, int npre, const int *counts, int nparts)
{
	int n = 0;
	for (int k = 0; k < nparts; k++)
		n += counts[k];
	Node **v = scratch_alloc(sizeof *v * (size_t)(npre + n + 1));
	int *order = scratch_alloc(sizeof *order * (size_t)(nparts + 1));
	int *at = scratch_alloc(sizeof *at * (size_t)(nparts + 1));
	size_t *size = scratch_alloc(sizeof *size * (size_t)(nparts + 1));
	for (int k = 0, a = npre; k < nparts; a += counts[k++]) {
		at[k] = a;
		size[k] = ex_size(all + a, counts[k]);
		order[k] = k;
		for (int j = k; j > 0 && size[order[j - 1]] < size[order[j]]; j--) {
			int t = order[j];
			order[j] = order[j - 1];
			order[j - 1] = t;
		}
	}
	memcpy(v, all, sizeof *v * (size_t)npre);
	for (int k = 0, w = npre; k < nparts; w += counts[order[k++]])
		memcpy(v + w, all + at[order[k]], sizeof *v * (size_t)counts[order[k]]);
	return v;
}

int cse_emit_parts(Str *code, Node **pre, int npre, Node **roots, const int *counts,
                   const char *const *names, int nparts, const char *fname, const RealType *rt,
                   OpCount *ops, const CseSplit *split)
{
	int n = 0;
	for (int k = 0; k < nparts; k++)
		n += counts[k];
	size_t mark = scratch_mark();
	Node **all = scratch_alloc(sizeof *all * (size_t)(npre + n + 1));
	if (npre)
		memcpy(all, pre, sizeof *all * (size_t)npre);
	if (n)
		memcpy(all + npre, roots, sizeof *all * (size_t)n);
	Cse c = {0};
	c.out = code;
	c.start = code->len;
	c.fname = fname;
	c.rt = rt;
	c.ops = ops;
	c.split = split;
	uint32_t cap = ex_count() + 4096;
	c.uses = scratch_alloc(sizeof *c.uses * cap);
	c.temp = scratch_alloc(sizeof *c.temp * cap);
	c.nest = scratch_alloc(sizeof *c.nest * cap);
	for (uint32_t i = 0; i < cap; i++)
		c.temp[i] = -1;
	Node **order;
	int norder;
	count(&c, compact ? largest_first(all, npre, counts, nparts) : all, npre + n, &order,
	      &norder);
	if (split) {
		c.def = scratch_alloc(sizeof *c.def * (size_t)(norder + 1));
		c.slot = scratch_alloc(sizeof *c.slot * (size_t)(norder + 1));
	}
	c.piece_bytes = compact && norder <= CSE_COMPACT_NODES ? CSE_COMPACT_PIECE_BYTES
	                                                       : CSE_PIECE_BYTES;
	Cells cs;
	if (compact)
		cells_of(&c, &cs, roots, counts, names, nparts);
	for (int i = 0; i < norder; i++) {
		Node *e = order[i];
		/* Inline text stays two brackets under the bound, so that the body of any temporary
		 * (its arguments plus at most two) is within it. */
		uint32_t d = nesting(&c, e);
		if (!needs_temp(&c, e) && !(d > CSE_MAX_NESTING - 2 && !is_leaf(e))) {
			c.nest[e->id] = d;
		} else {
			statement(&c);
			str_printf(c.out, "\tconst %s t%d = ", rt->real, c.ntemp);
			body(&c, e, 0);
			str_puts(c.out, ";\n");
			if (split) {
				c.def[c.ntemp] = c.npiece - 1;
				c.slot[c.ntemp] = -1;
			}
			c.temp[e->id] = c.ntemp++;
		}
		/* compact: the cells of this node now, while what they use is fresh */
		for (int o = compact ? (int)(intptr_t)map_get(&cs.first, (uint64_t)e->id + 1) : 0; o;
		     o = cs.next[o - 1])
			if (!cs.loop[cs.array[o - 1]] || !is_zero(e))
				cell(&c, names[cs.array[o - 1]], cs.index[o - 1], e);
	}
	for (int k = 0, at = npre; k < nparts && !compact; at += counts[k++])
		outputs(&c, all + at, counts[k], names[k]);
	if (!split && code->len - c.start > CSE_MAX_BYTES)
		too_big(&c);
	int pieces = split && c.npiece > 1 ? c.npiece : 1;
	if (split && c.npiece == 1)
		str_puts(code, c.piece[0].buf ? c.piece[0].buf : "");
	else if (split)
		assemble(&c, code);
	scratch_release(mark);
	return pieces;
}

void cse_function(Str *code, Node **roots, int n, const char *outname, const char *fname,
                  const RealType *rt, OpCount *ops)
{
	cse_emit_parts(code, NULL, 0, roots, &n, &outname, 1, fname, rt, ops, NULL);
}

void cse_emit(Str *code, Node **roots, int n, const char *outname, const RealType *rt,
              OpCount *ops)
{
	Str fname = {0};
	str_printf(&fname, "computing %s", outname);
	cse_function(code, roots, n, outname, fname.buf, rt, ops);
}
