/*
 * print.c: the equations of motion in readable form, as text or as LaTeX.
 *
 * Requires: a Model and a canonical Eom (the two derivations agree, so either will do).
 * Produces: M and F cell by cell, each cell its canonical form expanded into terms
 * c * monomial * trig, the terms of one trig factor grouped, with the model's names:
 * `l^2*m*cos(alpha + beta)/2` as text, `\frac{l^{2} m \cos\left(\alpha + \beta\right)}{2}` in a
 * LaTeX bmatrix.  Velocities print as alpha_dot and \dot{\alpha}; Greek names set as Greek.
 * Then the ground and the events (when the model has them), as text in the model's own lines
 * (ground, event, impact, set) with canonical expressions, or in LaTeX one display each.  A
 * 3-D model's bodies come first: each one's position as a vector, its R as a rotation (rows) and
 * its angular velocity w in body axes, text (x, y, z) and [[r11, r12, r13], ...] or LaTeX
 * column vectors and matrices.
 * Breaks nothing.
 */
#include "eomgen.h"

#include <ctype.h>
#include <string.h>

typedef struct {
	const Model *m;
	PrintStyle style;
	Str *out;
} Printer;

static int latex(const Printer *p)
{
	return p->style == PRINT_LATEX;
}

/* ---- names ---- */

static const char *const greek[] = {
	"alpha", "beta", "gamma", "delta", "epsilon", "zeta", "eta", "theta", "iota", "kappa",
	"lambda", "mu", "nu", "xi", "pi", "rho", "sigma", "tau", "upsilon", "phi", "chi", "psi",
	"omega", "Gamma", "Delta", "Theta", "Lambda", "Xi", "Pi", "Sigma", "Upsilon", "Phi", "Psi",
	"Omega",
};

/* One part of a name: a Greek letter, one letter or digit run as it is, else upright. */
static void latex_word(Str *s, const char *w, size_t n)
{
	for (size_t i = 0; i < sizeof greek / sizeof *greek; i++)
		if (strlen(greek[i]) == n && !memcmp(greek[i], w, n)) {
			str_printf(s, "\\%s", greek[i]);
			return;
		}
	size_t digits = 0;
	while (digits < n && isdigit((unsigned char)w[digits]))
		digits++;
	if (n == 1 || digits == n)
		str_printf(s, "%.*s", (int)n, w);
	else
		str_printf(s, "\\mathrm{%.*s}", (int)n, w);
}

/* theta_1 and theta1 as \theta_{1}, l as l, Qa as \mathrm{Qa}. */
static void latex_name(Str *s, const char *name)
{
	size_t n = strlen(name);
	const char *us = strchr(name, '_');
	size_t base = us ? (size_t)(us - name) : n;
	while (!us && base > 1 && isdigit((unsigned char)name[base - 1]))
		base--;
	if (base == 0 || base == n) {
		latex_word(s, name, n);
		return;
	}
	latex_word(s, name, base);
	const char *sub = name + base + (us ? 1 : 0);
	str_puts(s, "_{");
	latex_word(s, sub, strlen(sub));
	str_putc(s, '}');
}

static void symbol(const Printer *p, const Node *e)
{
	const Symbol *s = ex_sym_info(e->op);
	if (!latex(p)) {
		str_puts(p->out, s->name);
		return;
	}
	if (s->cls == SYM_QD) {
		str_puts(p->out, "\\dot{");
		latex_name(p->out, ex_sym_info(p->m->q[s->index].sym)->name);
		str_putc(p->out, '}');
	} else {
		latex_name(p->out, s->name);
	}
}

/* ---- expressions: atoms and the arguments of sin and cos ---- */

enum { PREC_ADD = 1, PREC_MUL, PREC_POW, PREC_ATOM };

static void expr(const Printer *p, const Node *e, int prec);

static void open_paren(const Printer *p)
{
	str_puts(p->out, latex(p) ? "\\left(" : "(");
}

static void close_paren(const Printer *p)
{
	str_puts(p->out, latex(p) ? "\\right)" : ")");
}

static void rational(const Printer *p, Rat r, int prec)
{
	if (r.den == 1) {
		if (r.num < 0 && prec > PREC_ADD)
			str_printf(p->out, latex(p) ? "\\left(%lld\\right)" : "(%lld)", (long long)r.num);
		else
			str_printf(p->out, "%lld", (long long)r.num);
	} else if (latex(p)) {
		str_printf(p->out, "%s\\frac{%lld}{%lld}", r.num < 0 ? "-" : "",
		           (long long)(r.num < 0 ? -r.num : r.num), (long long)r.den);
	} else {
		str_printf(p->out, prec > PREC_ADD ? "(%lld/%lld)" : "%lld/%lld", (long long)r.num,
		           (long long)r.den);
	}
}

/* A term of a sum with a negative leading coefficient prints after " - ". */
static int negative(const Node *e)
{
	if (e->kind == EX_NUM)
		return e->num.num < 0;
	return e->kind == EX_MUL && e->args[0]->kind == EX_NUM && e->args[0]->num.num < 0;
}

static void product(const Printer *p, const Node *e, int negate)
{
	int first = 0;
	if (e->args[0]->kind == EX_NUM) {
		Rat c = negate ? rat_neg(e->args[0]->num) : e->args[0]->num;
		first = 1;
		if (rat_is(c, -1))
			str_putc(p->out, '-');
		else if (!rat_is(c, 1)) {
			rational(p, c, PREC_MUL);
			str_puts(p->out, latex(p) ? " " : "*");
		}
	}
	for (int i = first; i < e->nargs; i++) {
		if (i > first)
			str_puts(p->out, latex(p) ? " " : "*");
		expr(p, e->args[i], PREC_MUL + 1);
	}
}

static void function(const Printer *p, const Node *e)
{
	const char *name = fn_info[e->op].name;
	if (latex(p) && !strcmp(name, "sqrt")) {
		str_puts(p->out, "\\sqrt{");
		expr(p, e->args[0], PREC_ADD);
		str_putc(p->out, '}');
		return;
	}
	if (latex(p) && !strcmp(name, "exp")) {
		str_puts(p->out, "e^{");
		expr(p, e->args[0], PREC_ADD);
		str_putc(p->out, '}');
		return;
	}
	if (latex(p)) {
		static const char *const known[] = {"sin", "cos", "tan", "log"};
		int k = 0;
		for (size_t i = 0; i < sizeof known / sizeof *known; i++)
			k |= !strcmp(known[i], name);
		str_printf(p->out, k ? "\\%s" : "\\operatorname{%s}", name);
	} else {
		str_puts(p->out, name);
	}
	open_paren(p);
	for (int i = 0; i < e->nargs; i++) {
		if (i)
			str_puts(p->out, ", ");
		expr(p, e->args[i], PREC_ADD);
	}
	close_paren(p);
}

static void expr(const Printer *p, const Node *e, int prec)
{
	int mine = e->kind == EX_ADD ? PREC_ADD : e->kind == EX_MUL ? PREC_MUL
	         : e->kind == EX_POW ? PREC_POW : PREC_ATOM;
	int paren = mine < prec;
	if (paren)
		open_paren(p);
	switch (e->kind) {
	case EX_NUM:
		rational(p, e->num, paren ? PREC_ADD : prec);
		break;
	case EX_SYM:
		symbol(p, e);
		break;
	case EX_ADD:
		for (int i = 0; i < e->nargs; i++) {
			const Node *t = e->args[i];
			int neg = negative(t);
			if (i)
				str_puts(p->out, neg ? " - " : " + ");
			else if (neg)
				str_putc(p->out, '-');
			if (!neg)
				expr(p, t, PREC_ADD);
			else if (t->kind == EX_NUM)
				rational(p, rat_neg(t->num), PREC_ADD);
			else
				product(p, t, 1);
		}
		break;
	case EX_MUL:
		product(p, e, 0);
		break;
	case EX_POW:
		expr(p, e->args[0], PREC_POW + 1);
		str_puts(p->out, latex(p) ? "^{" : "^");
		expr(p, e->args[1], latex(p) ? PREC_ADD : PREC_ATOM);
		if (latex(p))
			str_putc(p->out, '}');
		break;
	case EX_FN:
		function(p, e);
		break;
	}
	if (paren)
		close_paren(p);
}

/* ---- canonical forms: terms grouped by their trig factor ---- */

static void power_of(const Printer *p, Node *v, int64_t e)
{
	expr(p, v, PREC_POW + 1);
	if (e != 1)
		str_printf(p->out, latex(p) ? "^{%lld}" : "^%lld", (long long)e);
}

/* The factors of t with exponents of one sign, joined; returns how many. */
static int factors(const Printer *p, const CanonTerm *t, int sign, int count_only)
{
	int n = 0;
	for (int k = 0; k < t->nf; k++) {
		if ((t->e[k] > 0) != (sign > 0))
			continue;
		if (!count_only) {
			if (n)
				str_puts(p->out, latex(p) ? " " : "*");
			power_of(p, t->v[k], t->e[k] > 0 ? t->e[k] : -t->e[k]);
		}
		n++;
	}
	return n;
}

/* |c| * monomial [* trig], as a numerator over a denominator where there is one. */
static void term(const Printer *p, const CanonTerm *t, int with_trig)
{
	int64_t num = t->c.num < 0 ? -t->c.num : t->c.num, den = t->c.den;
	int nnum = factors(p, t, 1, 1) + (with_trig && t->trig), nden = factors(p, t, -1, 1);
	const char *times = latex(p) ? " " : "*";
	int has_den = den != 1 || nden;
	if (latex(p) && has_den)
		str_puts(p->out, "\\frac{");
	if (num != 1 || !nnum) {
		str_printf(p->out, "%lld", (long long)num);
		if (nnum)
			str_puts(p->out, times);
	}
	factors(p, t, 1, 0);
	if (with_trig && t->trig) {
		if (factors(p, t, 1, 1))
			str_puts(p->out, times);
		expr(p, t->trig, PREC_ATOM);
	}
	if (!has_den)
		return;
	if (latex(p)) {
		str_puts(p->out, "}{");
		if (den != 1 || !nden)
			str_printf(p->out, "%lld%s", (long long)den, nden ? " " : "");
		factors(p, t, -1, 0);
		str_putc(p->out, '}');
		return;
	}
	int paren = (den != 1) + nden > 1;
	str_puts(p->out, paren ? "/(" : "/");
	if (den != 1)
		str_printf(p->out, "%lld%s", (long long)den, nden ? "*" : "");
	factors(p, t, -1, 0);
	if (paren)
		str_putc(p->out, ')');
}

static void canonical(const Printer *p, Node *cell)
{
	CanonTerm *t;
	int n = canon_expand(cell, &t);
	if (!n) {
		str_putc(p->out, '0');
		return;
	}
	for (int i = 0; i < n;) {
		int j = i;
		while (j < n && t[j].trig == t[i].trig)
			j++;
		int group = t[i].trig && j - i > 1;
		int neg = t[i].c.num < 0;
		for (int k = i; group && k < j; k++)    /* a group of negative terms: -(...)*trig */
			neg &= t[k].c.num < 0;
		if (group && neg)
			str_puts(p->out, i ? " - " : "-");
		else if (i)
			str_puts(p->out, !group && neg ? " - " : " + ");
		else if (!group && neg)
			str_putc(p->out, '-');
		if (!group) {
			for (int k = i; k < j; k++) {
				if (k > i)
					str_puts(p->out, t[k].c.num < 0 ? " - " : " + ");
				term(p, &t[k], 1);
			}
		} else {
			open_paren(p);
			for (int k = i; k < j; k++) {
				int minus = (t[k].c.num < 0) != neg;
				if (k > i)
					str_puts(p->out, minus ? " - " : " + ");
				else if (minus)
					str_putc(p->out, '-');
				term(p, &t[k], 0);
			}
			close_paren(p);
			str_puts(p->out, latex(p) ? " " : "*");
			expr(p, t[i].trig, PREC_ATOM);
		}
		i = j;
	}
}

/* ---- the whole system ---- */

static void header(const Printer *p)
{
	const Model *m = p->m;
	Str *o = p->out;
	if (latex(p)) {
		str_printf(o, "%% model %s: \\mathbf{M}(q)\\,\\ddot{q} = \\mathbf{F}(q, \\dot{q}, u), "
		           "from the canonical form both derivations share (eomgen)\n", m->name);
		str_puts(o, "% q = (");
	} else {
		str_printf(o, "# model %s: M(q) qdd = F(q, qd, u), from the canonical form both "
		           "derivations share\n# q = (", m->name);
	}
	for (int i = 0; i < m->nq; i++)
		str_printf(o, "%s%s", i ? ", " : "", ex_sym_info(m->q[i].sym)->name);
	str_puts(o, ")\n");
}

/* ---- the ground and the events ---- */

/* A model's name inside LaTeX's \text{}: only the underscore of a C identifier needs care. */
static void text_name(const Printer *p, const char *name)
{
	for (const char *c = name; *c; c++) {
		if (*c == '_')
			str_putc(p->out, '\\');
		str_putc(p->out, *c);
	}
}

/* ---- 3-D: vectors and rotations ---- */

/* n canonical entries as a vector (n 3) or a rotation (n 9, row-major). */
static void spatial(const Printer *p, Node *const *v, int n)
{
	Str *o = p->out;
	int rows = 3, cols = n / 3;
	if (latex(p)) {
		str_puts(o, cols == 1 ? "\\begin{pmatrix} " : "\\begin{bmatrix} ");
		for (int r = 0; r < rows; r++)
			for (int c = 0; c < cols; c++) {
				if (c)
					str_puts(o, " & ");
				else if (r)
					str_puts(o, " \\\\ ");
				canonical(p, v[r * cols + c]);
			}
		str_puts(o, cols == 1 ? " \\end{pmatrix}" : " \\end{bmatrix}");
		return;
	}
	str_puts(o, cols == 1 ? "(" : "[");
	for (int r = 0; r < rows; r++) {
		if (r)
			str_puts(o, ", ");
		if (cols > 1)
			str_putc(o, '[');
		for (int c = 0; c < cols; c++) {
			if (c)
				str_puts(o, ", ");
			canonical(p, v[r * cols + c]);
		}
		if (cols > 1)
			str_putc(o, ']');
	}
	str_puts(o, cols == 1 ? ")" : "]");
}

/* Each body's position, R and angular velocity (3-D models only). */
static void bodies(const Printer *p)
{
	const Model *m = p->m;
	Str *o = p->out;
	str_puts(o, latex(p) ? "% the bodies: position (world), orientation R (world from body), "
	         "angular velocity w (body axes)\n" : "# the bodies: position (world), orientation R "
	         "(world from body), angular velocity w (body axes)\n");
	for (int b = 0; b < m->nbodies; b++) {
		const Body *bd = &m->bodies[b];
		Node *pos[3] = {canon(bd->x), canon(bd->y), canon(bd->z)}, *R[9], *w[3];
		if (latex(p)) {
			str_puts(o, "\\[\n\\text{");
			text_name(p, bd->name);
			str_puts(o, ": } p = ");
		} else {
			str_printf(o, "body %s\n  pos = ", bd->name);
		}
		spatial(p, pos, 3);
		if (bd->R[0]) {
			for (int k = 0; k < 9; k++)
				R[k] = canon(bd->R[k]);
			lagrange_omega(bd, w);
			str_puts(o, latex(p) ? ", \\quad R = " : "\n  R = ");
			spatial(p, R, 9);
			str_puts(o, latex(p) ? ", \\quad \\omega = " : "\n  w = ");
			spatial(p, w, 3);
		}
		str_puts(o, latex(p) ? "\n\\]\n" : "\n");
	}
}

static const char *impact_point(const Model *m, int i)
{
	return i < m->npoints ? m->points[i].name : m->bodies[i - m->npoints].name;
}

/* As the model's own lines (ground, event, impact, set) with every expression in canonical form:
 * the impact's options as they act (restitution 0 when none was given). */
static void event_text(const Printer *p, const Event *ev)
{
	const Model *m = p->m;
	Str *o = p->out;
	str_printf(o, "event %s when ", ev->name);
	canonical(p, ev->guard);
	str_puts(o, ev->direction < 0 ? " falling" : " rising");
	if (ev->cond) {
		str_puts(o, " if ");
		canonical(p, ev->cond);
		str_puts(o, ev->cond_sign > 0 ? " > 0" : " < 0");
	}
	str_putc(o, '\n');
	if (ev->point >= 0) {
		str_printf(o, "  impact %s", impact_point(m, ev->point));
		if (ev->release)
			str_puts(o, " release");
		if (ev->nx) {
			str_puts(o, " normal ");
			canonical(p, ev->nrm[0]);
			str_puts(o, ", ");
			canonical(p, ev->nrm[1]);
			if (ev->nz) {
				str_puts(o, ", ");
				canonical(p, ev->nrm[2]);
			}
		}
		if (!ev->release) {
			str_puts(o, " restitution ");
			canonical(p, canon(ev->rest));
		}
		str_putc(o, '\n');
	}
	if (!ev->set)
		return;
	str_puts(o, "  set ");
	for (int j = 0, n = 0; j < m->nq; j++)
		if (ev->set[j]) {
			str_printf(o, "%s%s = ", n++ ? ", " : "", ex_sym_info(m->q[j].sym)->name);
			canonical(p, ev->S[j]);
		}
	str_putc(o, '\n');
}

/* One displayed line each: the crossing and its condition; the impact; the relabelling, new
 * values with a superscript plus. */
static void event_latex(const Printer *p, const Event *ev)
{
	const Model *m = p->m;
	Str *o = p->out;
	str_puts(o, "\\[\n\\text{event ");
	text_name(p, ev->name);
	str_puts(o, ": } ");
	canonical(p, ev->guard);
	str_puts(o, ev->direction < 0 ? " \\text{ falls through } 0" : " \\text{ rises through } 0");
	if (ev->cond) {
		str_puts(o, " \\text{ while } ");
		canonical(p, ev->cond);
		str_puts(o, ev->cond_sign > 0 ? " > 0" : " < 0");
	}
	str_puts(o, "\n\\]\n");
	if (ev->point >= 0) {
		str_puts(o, "\\[\n\\text{impact of ");
		text_name(p, impact_point(m, ev->point));
		if (ev->release)
			str_puts(o, ", released (it stops and becomes the origin)}");
		else if (ev->nx)
			str_puts(o, " along the normal } ");
		else
			str_puts(o, m->dim == 3 ? ", all three components}" : ", both components}");
		if (ev->nx) {
			open_paren(p);
			canonical(p, ev->nrm[0]);
			str_puts(o, ", ");
			canonical(p, ev->nrm[1]);
			if (ev->nz) {
				str_puts(o, ", ");
				canonical(p, ev->nrm[2]);
			}
			close_paren(p);
		}
		if (!ev->release) {
			str_puts(o, "\\text{, restitution } ");
			canonical(p, canon(ev->rest));
		}
		str_puts(o, "\n\\]\n");
	}
	if (!ev->set)
		return;
	str_puts(o, "\\[\n");
	for (int j = 0, n = 0; j < m->nq; j++)
		if (ev->set[j]) {
			if (n++)
				str_puts(o, ", \\quad ");
			latex_name(o, ex_sym_info(m->q[j].sym)->name);
			str_puts(o, "^{+} = ");
			canonical(p, ev->S[j]);
		}
	str_puts(o, "\n\\]\n");
}

/* The ground when the model has a ground line or events, then each event. */
static void events(const Printer *p)
{
	const Model *m = p->m;
	Str *o = p->out;
	if (!m->nevents && !m->ground_loc.src)
		return;
	if (latex(p)) {
		str_puts(o, "% the ground (through the origin, with this normal) and the events\n\\[\n"
		         "\\text{ground: } n = ");
		open_paren(p);
		canonical(p, canon(m->ground[0]));
		str_puts(o, ", ");
		canonical(p, canon(m->ground[1]));
		if (m->ground[2]) {
			str_puts(o, ", ");
			canonical(p, canon(m->ground[2]));
		}
		close_paren(p);
		str_puts(o, "\n\\]\n");
	} else {
		str_puts(o, "# the ground (through the origin, with this normal) and the events\nground ");
		canonical(p, canon(m->ground[0]));
		str_puts(o, ", ");
		canonical(p, canon(m->ground[1]));
		if (m->ground[2]) {
			str_puts(o, ", ");
			canonical(p, canon(m->ground[2]));
		}
		str_putc(o, '\n');
	}
	for (int i = 0; i < m->nevents; i++)
		(latex(p) ? event_latex : event_text)(p, &m->events[i]);
}

void print_eom(FILE *f, const Model *m, const Eom *e, PrintStyle style)
{
	Str out = {0};
	Printer p = {m, style, &out};
	int n = e->n;
	header(&p);
	if (m->dim == 3)
		bodies(&p);
	if (style == PRINT_LATEX) {
		str_puts(&out, "\\[\n\\mathbf{M} = \\begin{bmatrix}\n");
		for (int i = 0; i < n; i++) {
			for (int j = 0; j < n; j++) {
				if (j)
					str_puts(&out, " & ");
				canonical(&p, e->M[i * n + j]);
			}
			str_puts(&out, i + 1 < n ? " \\\\\n" : "\n");
		}
		str_puts(&out, "\\end{bmatrix}\n\\]\n\\[\n\\mathbf{F} = \\begin{bmatrix}\n");
		for (int i = 0; i < n; i++) {
			canonical(&p, e->F[i]);
			str_puts(&out, i + 1 < n ? " \\\\\n" : "\n");
		}
		str_puts(&out, "\\end{bmatrix}\n\\]\n");
	} else {
		for (int c = 0; c < n * n + n; c++) {
			int i = c < n * n ? c / n : c - n * n;
			if (c < n * n)
				str_printf(&out, "M[%s,%s] = ", ex_sym_info(m->q[i].sym)->name,
				           ex_sym_info(m->q[c % n].sym)->name);
			else
				str_printf(&out, "F[%s] = ", ex_sym_info(m->q[i].sym)->name);
			canonical(&p, c < n * n ? e->M[c] : e->F[i]);
			str_putc(&out, '\n');
		}
	}
	events(&p);
	fputs(out.buf, f);
}
