/*
 * emit.c: the generated files, through the templates.
 *
 * Requires: a Model, its two canonical Eoms, and what the pipeline derived for it: the energy
 * (kin_energy) before emit_methods, the Jacobians (jac_derive) and the Kinematics (kin_derive)
 * before emit_model; this file prints and derives nothing; stage.c writes the files.  Produces:
 * NAME_lagrange.{h,c}, NAME_tmt.{h,c} and NAME_model.{h,c} in the output folder (with a 3-D
 * model's NAME_DIM and orientations in the last, from the spatial templates), staged and
 * committed only once all of them are complete; and the registry of models for the runtime.  Every template is read by its tag in emit_template_names (the one
 * table of them, which eomsim's cache key covers whole).  Every {{KEY}} of a template is filled
 * here, in one table; no
 * pass pastes C together.  The only model text that reaches the files is checked identifiers.
 * Every function body and every value is made (and checked against the limits) before the first
 * file is written.  A method file's functions (mass, forces, dynamics, accel, the Jacobians)
 * past CSE_PIECE_BYTES call static pieces of themselves, defined at the file's top (PIECES).
 * Breaks: a model whose files would not compile (a constant out of range, a statement over
 * CSE_MAX_BYTES or a model file's or event's function over it, NAME_BAKED over EMIT_MAX_BAKED) or a registry where two models
 * (or one model twice) would define one name (emit_symbols: every file-scope name of the
 * templates) is refused.
 */
#include "eomgen.h"

#include <ctype.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
	const char *key;
	const char *val;
} Var;

typedef struct {
	Var v[96];
	int n;
} Vars;

static void set(Vars *vs, const char *key, const char *val)
{
	for (int i = 0; i < vs->n; i++)
		if (!strcmp(vs->v[i].key, key)) {
			vs->v[i].val = val;
			return;
		}
	if (vs->n == (int)(sizeof vs->v / sizeof *vs->v))
		fatal("internal: more than %d template variables", vs->n);
	vs->v[vs->n++] = (Var){key, val};
}

static char *fmt_int(int v)
{
	Str s = {0};
	str_printf(&s, "%d", v);
	return s.buf;
}

/* Fill a template; an unknown placeholder is an error in the template file.  Measured first, so
 * that the text (a big model's file: megabytes) is written into one buffer of its size rather
 * than into ever larger ones, each left in the arena. */
static void fill(Str *out, const char *tmpl, const char *tname, const Vars *vs)
{
	for (int pass = 0; pass < 2; pass++) {
		const char *p = tmpl;
		int line = 1;
		size_t size = 0;
		while (*p) {
			if (p[0] == '{' && p[1] == '{') {
				const char *e = strstr(p + 2, "}}");
				const char *k = p + 2;
				if (!e) {
					Source s = {tname, tmpl, strlen(tmpl)};
					fatal_at((Loc){&s, line, 0}, "unterminated '{{' in template");
				}
				size_t n = (size_t)(e - k);
				const char *val = NULL;
				for (int i = 0; i < vs->n; i++)
					if (strlen(vs->v[i].key) == n && !memcmp(vs->v[i].key, k, n))
						val = vs->v[i].val;
				if (!val) {
					Source s = {tname, tmpl, strlen(tmpl)};
					fatal_at((Loc){&s, line, 0}, "unknown placeholder '{{%.*s}}' in template",
					         (int)(n > 40 ? 40 : n), k);
				}
				if (pass)
					str_puts(out, val);
				else
					size += strlen(val);
				p = e + 2;
				continue;
			}
			if (*p == '\n')
				line++;
			if (pass)
				str_putc(out, *p);
			size++;
			p++;
		}
		if (!pass)
			str_reserve(out, size);
	}
}

const char *const emit_template_names[EMIT_TEMPLATES] = {
	[EMIT_METHOD_H] = "method.h.in",
	[EMIT_METHOD_C] = "method.c.in",
	[EMIT_MODEL_H] = "model.h.in",
	[EMIT_MODEL_C] = "model.c.in",
	[EMIT_EVENT_H] = "method_event.h.in",
	[EMIT_EVENT_C] = "method_event.c.in",
	[EMIT_EVENT_TERMS] = "method_event_terms.c.in",
	[EMIT_EVENT_SET] = "method_event_set.c.in",
	[EMIT_REGISTRY] = "registry.c.in",
	[EMIT_REGISTRY_MODEL] = "registry_model.c.in",
	[EMIT_MODEL_SPATIAL_H] = "model_spatial.h.in",
	[EMIT_MODEL_SPATIAL_C] = "model_spatial.c.in",
	[EMIT_MODEL_VELOCITY_H] = "model_velocity.h.in",
	[EMIT_MODEL_VELOCITY_C] = "model_velocity.c.in",
};

/* The template of tag which (emit_template_names), whole; its path in *path. */
static char *load_template(const char *dir, EmitTemplate which, char **path)
{
	const char *name = emit_template_names[which];
	Str p = {0};
	str_printf(&p, "%s/%s", dir, name);
	size_t len;
	const char *why = "";
	char *t = read_file(p.buf, &len, &why);
	if (!t)
		fatal("cannot read template '%s': %s", p.buf, why);
	if (strlen(t) != len)
		fatal("template '%s' holds a NUL byte", p.buf);
	*path = p.buf;
	return t;
}

static char *upper(const char *s)
{
	Str u = {0};
	for (; *s; s++)
		str_putc(&u, (char)toupper((unsigned char)*s));
	return u.buf;
}

static char *names_init(const Decl *d, int n)
{
	Str s = {0};
	str_puts(&s, "{ ");
	for (int i = 0; i < n; i++)
		str_printf(&s, "%s\"%s\"", i ? ", " : "", ex_sym_info(d[i].sym)->name);
	str_puts(&s, n ? " }" : "0 }");
	return s.buf;
}

/* A value out of range for the real type is blamed on its declaration. */
static char *values_init(const Decl *d, int n, const RealType *rt)
{
	Str s = {0};
	Loc saved = ctx_enter((Loc){0});
	str_puts(&s, "{ ");
	for (int i = 0; i < n; i++) {
		if (i)
			str_puts(&s, ", ");
		ctx_enter(d[i].loc);
		str_real(&s, d[i].has_init ? d[i].init : 0.0, rt->suffix[0] == 'f');
	}
	ctx_leave(saved);
	str_puts(&s, n ? " }" : "0 }");
	return s.buf;
}

static char *names_list(const Decl *d, int n, const char *arr)
{
	Str s = {0};
	for (int i = 0; i < n; i++)
		str_printf(&s, "%s%s[%d] %s", i ? ", " : "", arr, i, ex_sym_info(d[i].sym)->name);
	if (!n)
		str_puts(&s, "none");
	return s.buf;
}

/* "l = 1, m = 5" for comments, "l=1,m=5" for the macro. */
static char *baked_list(const Model *m, const char *sep, const char *none)
{
	Str s = {0};
	for (int i = 0; i < m->nbake; i++)
		str_printf(&s, "%s%s%s%s", i ? sep : "", m->bake[i].name, sep[1] ? " = " : "=",
		           m->bake[i].text);
	return s.buf ? s.buf : (char *)none;
}

/* NAME_BAKED is one string literal, and C99 compilers need accept none longer than 4095
 * characters (-Woverlength-strings under -pedantic); splitting it into adjacent literals would not
 * help, the limit applies after concatenation. */
#define EMIT_MAX_BAKED 4095

static char *baked_macro(const Model *m)
{
	char *s = baked_list(m, ",", "");
	size_t n = strlen(s);
	if (n > EMIT_MAX_BAKED)
		fatal("the list of baked parameters in %s_BAKED is %zu characters long and exceeds the "
		      "limit of %d characters of a C99 string literal (EMIT_MAX_BAKED)", upper(m->name), n,
		      EMIT_MAX_BAKED);
	return s;
}

static char *ops_text(const char *what, const OpCount *o)
{
	Str s = {0};
	str_printf(&s, "%s: %d additions, %d multiplications, %d divisions, %d function calls", what,
	           o->adds, o->muls, o->divs, o->calls);
	return s.buf;
}

/* Does code use the scalar name (the time t), as a whole identifier? */
static int uses_scalar(const Str *code, const char *name)
{
	size_t n = strlen(name);
	for (const char *p = code->buf; p && (p = strstr(p, name)); p++)
		if ((p == code->buf || !(isalnum((unsigned char)p[-1]) || p[-1] == '_')) &&
		    !(isalnum((unsigned char)p[n]) || p[n] == '_'))
			return 1;
	return 0;
}

static int uses(const Str *code, const char *arr)
{
	if (!strcmp(arr, "t"))
		return uses_scalar(code, arr);
	Str pat = {0};
	str_printf(&pat, "%s[", arr);
	for (const char *p = code->buf; p && (p = strstr(p, pat.buf)); p++)
		if (p == code->buf || !(isalnum((unsigned char)p[-1]) || p[-1] == '_'))
			return 1;
	return 0;
}

/* The (void) casts keep -Wextra quiet for arrays a model never reads. */
static char *function_body(Node **roots, int n, const char *out, const char *const *ins,
                           const char *fname, const RealType *rt, OpCount *ops)
{
	Str code = {0};
	cse_function(&code, roots, n, out, fname, rt, ops);
	Str s = {0};
	for (const char *const *a = ins; *a; a++)
		if (!uses(&code, *a))
			str_printf(&s, "\t(void)%s;\n", *a);
	str_puts(&s, code.buf ? code.buf : "");
	return s.buf;
}

/* "biped_lagrange" and "mass": the function's name, for the size limit's error. */
static char *fn_name(const char *prefix, const char *what)
{
	Str s = {0};
	str_printf(&s, "%s_%s", prefix, what);
	return s.buf;
}

/* ---- the bodies of mass, forces, dynamics (sin and cos lowered) and accel ---- */

/* Where a method file's function may be split: its C name cname, its parameters ins (the time
 * t a scalar, the others arrays; a name of outs in ins is skipped) then outs. */
typedef struct {
	const char *cname;
	Str *pieces;        /* the file's pieces (PIECES) */
} SplitTo;

static CseSplit split_of(const SplitTo *to, const char *const *ins, const char *const *outs,
                         int nouts, const RealType *rt)
{
	Str params = {0}, args = {0};
	for (const char *const *a = ins; *a; a++) {
		int out = 0;
		for (int k = 0; k < nouts; k++)
			out |= !strcmp(*a, outs[k]);
		if (out)
			continue;
		if (!strcmp(*a, "t"))
			str_printf(&params, "%s%s t", params.len ? ", " : "", rt->real);
		else
			str_printf(&params, "%sconst %s *%s", params.len ? ", " : "", rt->real, *a);
		str_printf(&args, "%s%s", args.len ? ", " : "", *a);
	}
	for (int k = 0; k < nouts; k++) {
		str_printf(&params, "%s%s *%s", params.len ? ", " : "", rt->real, outs[k]);
		str_printf(&args, "%s%s", args.len ? ", " : "", outs[k]);
	}
	return (CseSplit){to->cname, params.buf, args.buf, to->pieces};
}

static int compact;

void emit_set_compact(int on)
{
	compact = on;
	cse_set_compact(on);
}

/* The body of a method file's function: over CSE_PIECE_BYTES, calls of its pieces (SplitTo);
 * to NULL, one body under CSE_MAX_BYTES. */
static char *lowered_body(Node **roots, const int *counts, const char *const *outs, int nouts,
                          const char *const *ins, const char *fname, const SplitTo *to,
                          const RealType *rt, OpCount *ops)
{
	int n = 0;
	for (int k = 0; k < nouts; k++)
		n += counts[k];
	Lowered lw;
	lower_trig(roots, n, &lw);
	if (compact)
		common_args(lw.roots, n);
	Str code = {0};
	CseSplit split = {0};
	if (to)
		split = split_of(to, ins, outs, nouts, rt);
	int pieces = cse_emit_parts(&code, lw.pre, lw.npre, lw.roots, counts, outs, nouts, fname, rt,
	                            ops, to ? &split : NULL);
	Str s = {0};
	for (const char *const *a = ins; *a && pieces == 1; a++)
		if (!uses(&code, *a))
			str_printf(&s, "\t(void)%s;\n", *a);
	if (!s.len)
		return code.buf ? code.buf : "";    /* no copy of a long body */
	str_puts(&s, code.buf ? code.buf : "");
	return s.buf;
}

long emit_cost(Node **roots, int n)
{
	static const RealType rt = {"double", ""};
	static const char *const outs[] = {"F"}, *const ins[] = {NULL};
	Str pieces = {0};
	OpCount ops = {0};
	lowered_body(roots, &n, outs, 1, ins, "cost", &(SplitTo){"cost", &pieces}, &rt, &ops);
	return (long)ops.adds + ops.muls + ops.divs + ops.calls;
}

long emit_solve_cost(Node **M, int n)
{
	static const RealType rt = {"double", ""};
	unsigned char *nz = arena_alloc((size_t)(n * n + 1));
	for (int i = 0; i < n * n; i++)
		nz[i] = !ex_is_zero(M[i]);
	Str code = {0};
	OpCount ops = {0};
	lower_ldlt(&code, n, nz, &rt, &ops);
	return (long)ops.adds + ops.muls + ops.divs + ops.calls;
}

static SplitTo *split_to(Str *pieces, const char *prefix, const char *what)
{
	SplitTo *to = arena_alloc(sizeof *to);
	*to = (SplitTo){fn_name(prefix, what), pieces};
	return to;
}

/* accel by the articulated-body recursion (aba.c): qdd and each coordinate's pivot (into work)
 * in one pass from q, qd, p, u, then the pivots checked. */
static void accel_aba_vars(Vars *vs, const Eom *e, const EmitOpts *o, const char *prefix,
                           const char *const *in, Str *pieces, OpCount *ops)
{
	static const char *const outs[] = {"qdd", "work"};
	int n = e->n, counts[2] = {n, n};
	Node **roots = arena_alloc(sizeof *roots * (size_t)(2 * n));
	memcpy(roots, e->accel, sizeof *roots * (size_t)n);
	memcpy(roots + n, e->pivot, sizeof *roots * (size_t)n);
	Str body = {0};
	str_puts(&body, lowered_body(roots, counts, outs, 2, in, fn_name(prefix, "accel"),
	                             split_to(pieces, prefix, "accel"), o->rt, ops));
	str_printf(&body, "\tfor (int k = 0; k < %d; k++)\n\t\tif (!(work[k] > 0))\n\t\t\treturn k + 1;\n", n);
	set(vs, "ACCEL_PRELUDE", "");
	set(vs, "ACCEL_BODY", body.buf);
	set(vs, "ACCEL_OPS", ops_text("the articulated-body recursion", ops));
	set(vs, "ACCEL_WORK", fmt_int(n * n));     /* as the other file's: both define the macro */
	set(vs, "ACCEL_DOC", "the articulated-body recursion over the model's tree of bodies (Featherstone's\n"
	    " * algorithm, emitted flat: its operations grow as the number of bodies), from q, qd, p and u\n"
	    " * directly: no allocation, no static state.  work: ACCEL_WORK reals owned by the caller; the\n"
	    " * first NQ take each coordinate's pivot (its joint's articulated inertia).  Returns 0, or k >= 1\n"
	    " * when the pivot of coordinate k - 1 is not positive (M is not positive definite, or not\n"
	    " * finite): qdd is then not the solution.");
}

/* DYNAMICS_BODY, DYNAMICS_OPS, ACCEL_BODY, ACCEL_OPS, ACCEL_WORK of one method's files. */
static void dynamics_vars(Vars *vs, const Eom *e, const EmitOpts *o, const char *prefix,
                          const char *const *in, Str *pieces)
{
	static const char *const outs[] = {"M", "F"};
	int n = e->n, counts[2] = {n * n, n};
	Node **roots = arena_alloc(sizeof *roots * (size_t)(n * n + n + 1));
	memcpy(roots, e->M, sizeof *roots * (size_t)(n * n));
	memcpy(roots + n * n, e->F, sizeof *roots * (size_t)n);
	OpCount dyn = {0}, solve = {0};
	set(vs, "DYNAMICS_BODY", lowered_body(roots, counts, outs, 2, in, fn_name(prefix, "dynamics"),
	                                      split_to(pieces, prefix, "dynamics"), o->rt, &dyn));
	set(vs, "DYNAMICS_OPS", ops_text("mass matrix and forces", &dyn));
	if (e->accel) {
		accel_aba_vars(vs, e, o, prefix, in, pieces, &solve);
	} else {
		Str code = {0};
		unsigned char *nz = arena_alloc((size_t)(n * n + 1));
		for (int i = 0; i < n * n; i++)
			nz[i] = !(e->M[i]->kind == EX_NUM && e->M[i]->num.num == 0);
		lower_ldlt(&code, n, nz, o->rt, &solve);
		Str body = {0}, pre = {0};
		lower_split_solve(&body, code.buf ? code.buf : "", fn_name(prefix, "accel"), o->rt, pieces);
		str_printf(&pre, "\t%s *M = work;\n\t%s_dynamics(%sq, qd, p, u, M, qdd);\n", o->rt->real,
		           prefix, in[0] && !strcmp(in[0], "t") ? "t, " : "");
		set(vs, "ACCEL_PRELUDE", pre.buf);
		set(vs, "ACCEL_BODY", body.buf ? body.buf : "");
		set(vs, "ACCEL_OPS", ops_text("the L D L' solve after dynamics", &solve));
		set(vs, "ACCEL_WORK", fmt_int(n * n));
		set(vs, "ACCEL_DOC", "M and F by dynamics, then an unrolled L D L' factorisation and solve:\n"
		    " * no square root, no allocation, no static state.  work: ACCEL_WORK reals owned by the caller;\n"
		    " * M is written there (and left there).  The solve runs over M's cells that are not identically\n"
		    " * zero, in a minimum-degree order.  Returns 0, or k >= 1 when the k-th pivot D_k of that order\n"
		    " * is not positive (M is not positive definite, or not finite): qdd then holds F, not the\n"
		    " * solution.");
	}
	if (o->verbose)
		fprintf(util_deferred(), "%s: %s; %s\n", prefix, ops_text("dynamics", &dyn),
		        ops_text("solve", &solve));
}

/* ---- points and constraints: positions, their Jacobians, their biases (kinematics.c) ---- */

/* POINT_* and CONSTRAINT_* of the model file.  Points: the named points in the order of the
 * file, then every body's centre of mass under the body's name. */
static void point_vars(Vars *vs, const Model *m, const Kinematics *kin, const EmitOpts *o)
{
	int np = kin->npoints, nc = m->ncons, nq = m->nq;
	Str names = {0}, list = {0};
	str_puts(&names, "{ ");
	for (int i = 0; i < np; i++) {
		int body = i >= m->npoints;
		const char *name = body ? m->bodies[i - m->npoints].name : m->points[i].name;
		str_printf(&names, "%s\"%s\"", i ? ", " : "", name);
		str_printf(&list, "%s%d %s%s", i ? ", " : "", i, name, body ? " (centre of mass)" : "");
	}
	str_puts(&names, " }");
	int d = kin->dim;
	const char *xy = d == 3 ? "xyz" : "xy";
	const char *const pos_in[] = {"q", "p", xy, NULL};
	static const char *const jac_in[] = {"q", "p", "J", NULL};
	static const char *const bias_in[] = {"q", "qd", "p", "b", NULL};
	OpCount po = {0}, jo = {0}, bo = {0};
	set(vs, "POINTS_BODY", function_body(kin->point_xy, d * np, xy, pos_in,
	                                     fn_name(m->name, "points"), o->rt, &po));
	set(vs, "POINT_JACOBIANS_BODY", function_body(kin->point_J, d * np * nq, "J", jac_in,
	                                              fn_name(m->name, "point_jacobians"), o->rt, &jo));
	set(vs, "POINT_BIAS_BODY", function_body(kin->point_bias, d * np, "b", bias_in,
	                                         fn_name(m->name, "point_bias"), o->rt, &bo));
	set(vs, "POINTS_OPS", ops_text("points", &po));
	set(vs, "POINT_JACOBIANS_OPS", ops_text("point Jacobians", &jo));
	set(vs, "POINT_BIAS_OPS", ops_text("point biases", &bo));
	set(vs, "NPOINTS", fmt_int(np));
	set(vs, "POINT_NAMES", names.buf);
	set(vs, "POINT_LIST", list.buf ? list.buf : "none");

	Str cnames = {0}, clist = {0};
	str_puts(&cnames, "{ ");
	for (int i = 0; i < nc; i++) {
		str_printf(&cnames, "%s\"%s\"", i ? ", " : "", m->cons[i].name);
		str_printf(&clist, "%s%d %s", i ? ", " : "", i, m->cons[i].name);
	}
	str_puts(&cnames, nc ? " }" : "0 }");
	static const char *const phi_in[] = {"q", "p", "phi", NULL};
	static const char *const phq_in[] = {"q", "p", "Phi_q", NULL};
	static const char *const gam_in[] = {"q", "qd", "p", "gamma", NULL};
	OpCount co = {0}, cjo = {0}, cbo = {0};
	set(vs, "CONSTRAINTS_BODY", function_body(kin->phi, nc, "phi", phi_in,
	                                          fn_name(m->name, "constraints"), o->rt, &co));
	set(vs, "CONSTRAINT_JACOBIAN_BODY", function_body(kin->Phi_q, nc * nq, "Phi_q", phq_in,
	                                                  fn_name(m->name, "constraint_jacobian"),
	                                                  o->rt, &cjo));
	set(vs, "CONSTRAINT_BIAS_BODY", function_body(kin->gamma, nc, "gamma", gam_in,
	                                              fn_name(m->name, "constraint_bias"), o->rt, &cbo));
	set(vs, "CONSTRAINTS_OPS", ops_text("constraints", &co));
	set(vs, "CONSTRAINT_JACOBIAN_OPS", ops_text("constraint Jacobian", &cjo));
	set(vs, "CONSTRAINT_BIAS_OPS", ops_text("constraint bias", &cbo));
	set(vs, "NCONSTRAINTS", fmt_int(nc));
	set(vs, "CONSTRAINT_NAMES", cnames.buf);
	set(vs, "CONSTRAINT_LIST", clist.buf ? clist.buf : "none");
}

/* JAC_Q_BODY, JAC_QD_BODY, JAC_U_BODY and JAC_OPS: dR/dq, dR/dqd, dR/du (jacobian.c), one
 * function each so that a NULL output costs nothing; each split into pieces when long. */
static void jacobian_vars(Vars *vs, const Eom *e, const EmitOpts *o, const char *prefix,
                          int uses_t, Str *pieces)
{
	/* with the time first where the model uses it, as the forces take it */
	static const char *const in_qs[] = {"t", "q", "qd", "qdd", "p", "u", NULL};
	static const char *const ins[] = {"t", "q", "qd", "p", "u", NULL};
	static const char *const in_us[] = {"t", "q", "qd", "p", "u", "Ru", NULL};   /* NU may be 0 */
	const char *const *in_q = in_qs + !uses_t, *const *in = ins + !uses_t;
	const char *const *in_u = in_us + !uses_t;
	static const char *const oq[] = {"Rq"}, *const oqd[] = {"Rqd"}, *const ou[] = {"Ru"};
	int nn = e->n * e->n, nu = e->n * e->nu;
	OpCount a = {0}, b = {0}, c = {0};
	set(vs, "JAC_Q_BODY", lowered_body(e->Rq, &nn, oq, 1, in_q, fn_name(prefix, "jacobians (dR/dq)"),
	                                   split_to(pieces, prefix, "jac_q"), o->rt, &a));
	set(vs, "JAC_QD_BODY", lowered_body(e->Rqd, &nn, oqd, 1, in, fn_name(prefix,
	                                    "jacobians (dR/dqd)"), split_to(pieces, prefix, "jac_qd"),
	                                    o->rt, &b));
	set(vs, "JAC_U_BODY", lowered_body(e->Ru, &nu, ou, 1, in_u, fn_name(prefix,
	                                   "jacobians (dR/du)"), split_to(pieces, prefix, "jac_u"),
	                                   o->rt, &c));
	Str s = {0};
	str_printf(&s, "%s; %s; %s", ops_text("dR/dq", &a), ops_text("dR/dqd", &b),
	           ops_text("dR/du", &c));
	set(vs, "JAC_OPS", s.buf);
	if (o->verbose)
		fprintf(stderr, "%s: %s\n", prefix, s.buf);
}

static void common_vars(Vars *vs, const char *model, const RealType *rt);

/* ---- events: guard, condition, the impact's terms, the relabelling and the reset ---- */

typedef struct {
	char *h, *hpath, *c, *cpath, *terms, *tpath, *set, *spath;
} EventTemplates;

/* Text as comment lines of at most 96 columns, each starting with lead. */
static char *wrap(const char *text, const char *lead)
{
	Str s = {0};
	const char *p = text;
	while (*p) {
		size_t room = 96 - strlen(lead) - 1, n = strlen(p);
		if (n > room) {
			n = room;
			while (n && p[n] != ' ')
				n--;
			if (!n)
				n = strcspn(p, " ");
		}
		str_printf(&s, "%s%.*s\n", lead, (int)n, p);
		p += n;
		while (*p == ' ')
			p++;
	}
	return s.buf ? s.buf : (char *)"";
}

static const char *point_title(const Model *m, int i)
{
	Str s = {0};
	if (i < m->npoints)
		str_printf(&s, "point %s", m->points[i].name);
	else
		str_printf(&s, "the centre of mass of body %s", m->bodies[i - m->npoints].name);
	return s.buf;
}

static char *event_summary(const Model *m, const Event *ev)
{
	Str s = {0};
	if (ev->point >= 0) {
		str_printf(&s, "an impact of %s", point_title(m, ev->point));
		if (ev->release)
			str_printf(&s, ", the origin released (solved in the coordinates (%s, q), "
			           "extended by a free translation of the whole model)",
			           m->dim == 3 ? "x0, y0, z0" : "x0, y0");
		if (ev->nx)
			str_puts(&s, ": its velocity along the normal becomes -e times its value");
		else
			str_printf(&s, ": %s components of its velocity become -e times their values "
			           "(e = 0: it stops)", m->dim == 3 ? "all three" : "both");
	}
	if (ev->set) {
		str_puts(&s, ev->point >= 0 ? "; then the relabelling of" : "the relabelling of");
		for (int j = 0; j < m->nq; j++)
			if (ev->set[j])
				str_printf(&s, " %s", ex_sym_info(m->q[j].sym)->name);
	}
	str_putc(&s, '.');
	return s.buf;
}

/* One event of one method's files: the declarations to decl, the code to code, the descriptor
 * entry to table. */
static void event_files(const Model *m, const Event *ev, int meth, const char *prefix,
                        const EmitOpts *o, const EventTemplates *t, Str *decl, Str *code,
                        Str *table)
{
	static const char *const guard_in[] = {"q", "p", NULL};
	static const char *const cond_in[] = {"q", "qd", "p", NULL};
	static const char *const terms_in[] = {"q", "qd", "p", "nrm", NULL};
	static const char *const guard_out[] = {"g"}, *const cond_out[] = {"c"};
	static const char *const terms_out[] = {"M", "G", "b", "nrm"};
	static const char *const set_out[] = {"qs", "qds"};
	const RealType *rt = o->rt;
	int nq = m->nq, ne = ev->ne, k = ev->nimp;
	Vars vs = {0};
	common_vars(&vs, m->name, rt);
	set(&vs, "PREFIX", prefix);
	set(&vs, "EVENT", ev->name);
	Str sum = {0};
	str_printf(&sum, "Event %s: %s", ev->name, event_summary(m, ev));
	set(&vs, "EV_DIRECTION", ev->direction < 0 ? "falling (from positive to negative)"
	                                           : "rising (from negative to positive)");
	set(&vs, "EV_CONDITION", !ev->cond ? "always (the event has no condition)"
	                         : ev->cond_sign > 0 ? "the event's condition is positive"
	                                             : "the event's condition is negative");
	Str sw = {0};
	str_printf(&sw, "/*%s", wrap(sum.buf, " * ") + 2);
	set(&vs, "EV_SUMMARY", sw.buf);
	Str rs = {0};
	str_printf(&rs, "The reset map at the event: %s q_out, qd_out: NQ values each, and they may be "
	           "q and qd themselves (all of the input is read before any output is written); "
	           "impulse: %s.  Returns 0, k >= 1 when the k-th pivot of the impact's mass matrix "
	           "is not positive, or -1 when the impact's constraint rows are (numerically) "
	           "dependent; q_out and qd_out are then not written.%s",
	           ev->point < 0 ? "the relabelling q_out = S(q), qd_out = S_q(q) qd." :
	           "the impact, M (qd+ - qd-) = G' L with G qd+ = -e G qd- (solved by the Schur "
	           "complement), then the relabelling q_out = S(q), qd_out = S_q(q) qd+.",
	           k == 3 ? "3 values, the impulse on the mechanism at the point (world x, y, z)" :
	           k == 2 ? "2 values, the impulse on the mechanism at the point (world x, y)" :
	           k == 1 ? "1 value, the impulse on the mechanism along the unit normal (the "
	           "normal is normalised)" : "not written (no impact); it may be NULL",
	           event_check_doc(ev));
	Str rw = {0};
	str_printf(&rw, "/*%s", wrap(rs.buf, " * ") + 2);
	set(&vs, "EV_RESET", rw.buf);
	Str fname = {0};
	str_printf(&fname, "%s_event_%s", prefix, ev->name);
	OpCount go = {0}, co = {0}, to = {0}, so = {0};
	int one = 1;
	Node *guard = ev->guard;
	set(&vs, "EV_GUARD_BODY", lowered_body(&guard, &one, guard_out, 1, guard_in,
	                                       fn_name(fname.buf, "guard"), NULL, rt, &go));
	set(&vs, "EV_GUARD_OPS", ops_text("guard", &go));
	Str en = {0};
	if (ev->cond) {
		Node *cond = ev->cond;
		str_printf(&en, "\t%s c[1];\n%s\treturn c[0] %c 0;\n", rt->real,
		           lowered_body(&cond, &one, cond_out, 1, cond_in, fn_name(fname.buf, "enabled"),
		                        NULL, rt, &co), ev->cond_sign > 0 ? '>' : '<');
	} else {
		str_puts(&en, "\t(void)q;\n\t(void)qd;\n\t(void)p;\n\treturn 1;\n");
	}
	set(&vs, "EV_ENABLED_BODY", en.buf);
	Str helpers = {0}, reset = {0};
	event_check_code(&reset, ev, rt);
	if (ev->point >= 0) {
		int nn = ev->nx ? m->dim : 0;
		int counts[4] = {ne * ne, k * ne, k, nn};
		Node **roots = arena_alloc(sizeof *roots * (size_t)(ne * ne + k * ne + k + 3));
		memcpy(roots, ev->Me[meth], sizeof *roots * (size_t)(ne * ne));
		memcpy(roots + ne * ne, ev->G, sizeof *roots * (size_t)(k * ne));
		memcpy(roots + ne * ne + k * ne, ev->b, sizeof *roots * (size_t)k);
		if (ev->nx)
			memcpy(roots + ne * ne + k * ne + k, ev->nrm, sizeof *roots * (size_t)nn);
		set(&vs, "EV_NE", fmt_int(ne));
		set(&vs, "EV_NIMP", fmt_int(k));
		set(&vs, "EV_EXTENDED", !ev->release ? "" : m->dim == 3 ?
		    ", in the coordinates (x0, y0, z0, q)" : ", in the coordinates (x0, y0, q)");
		set(&vs, "EV_TERMS_BODY", lowered_body(roots, counts, terms_out, 4, terms_in,
		                                       fn_name(fname.buf, "terms"), NULL, rt, &to));
		set(&vs, "EV_TERMS_OPS", ops_text("impact terms", &to));
		fill(&helpers, t->terms, t->tpath, &vs);
		const char *r = rt->real;
		str_printf(&reset, "\t%s M[%d], G[%d], b[%d], nrm[%d], W[%d], qdp[%d];\n", r, ne * ne,
		           k * ne, k, m->dim, k * ne, nq);
		str_printf(&reset, "\t%s_terms(q, qd, p, M, G, b, nrm);\n", fname.buf);
		event_solve_code(&reset, ev, nq, rt);
	} else {
		str_puts(&reset, "\t(void)impulse;\n");
	}
	const char *qv = ev->point >= 0 ? "qdp" : "qd";
	if (ev->set) {
		int counts[2] = {nq, nq};
		Node **roots = arena_alloc(sizeof *roots * (size_t)(2 * nq));
		memcpy(roots, ev->S, sizeof *roots * (size_t)nq);
		memcpy(roots + nq, ev->Sd, sizeof *roots * (size_t)nq);
		set(&vs, "EV_SET_BODY", lowered_body(roots, counts, set_out, 2, cond_in,
		                                     fn_name(fname.buf, "set"), NULL, rt, &so));
		set(&vs, "EV_SET_OPS", ops_text("relabelling", &so));
		fill(&helpers, t->set, t->spath, &vs);
		str_printf(&reset, "\t%s qs[%d], qds[%d];\n\t%s_set(q, %s, p, qs, qds);\n", rt->real, nq,
		           nq, fname.buf, qv);
		for (int j = 0; j < nq; j++)
			str_printf(&reset, "\tq_out[%d] = qs[%d];\n\tqd_out[%d] = qds[%d];\n", j, j, j, j);
	} else {
		for (int j = 0; j < nq; j++)
			str_printf(&reset, "\tq_out[%d] = q[%d];\n\tqd_out[%d] = %s[%d];\n", j, j, j, qv, j);
	}
	set(&vs, "EV_HELPERS", helpers.buf ? helpers.buf : "");
	set(&vs, "EV_RESET_BODY", reset.buf);
	fill(decl, t->h, t->hpath, &vs);
	fill(code, t->c, t->cpath, &vs);
	str_printf(table, " \\\n\t{\"%s\", %d, %d, %d, %d, %s_guard, \\\n\t %s_enabled, %s},",
	           ev->name, ev->direction, ev->point, ev->release, k, fname.buf, fname.buf, fname.buf);
	if (o->verbose)
		fprintf(util_deferred(), "%s: %s; %s; %s\n", fname.buf, ops_text("guard", &go),
		        ops_text("impact terms", &to), ops_text("relabelling", &so));
}

/* EVENTS_DECL and EVENTS_CODE of one method's files: nothing for a model without events. */
static void events_vars(Vars *vs, const Model *m, int meth, const char *prefix,
                        const EmitOpts *o, const EventTemplates *t)
{
	Str decl = {0}, code = {0}, table = {0};
	for (int i = 0; i < m->nevents; i++)
		event_files(m, &m->events[i], meth, prefix, o, t, &decl, &code, &table);
	if (m->nevents) {
		Str d = {0};
		str_printf(&d, "\n/* The events as the runtime's RtEvent entries (eom.h): name, direction, "
		           "point, release,\n * nimpulse, guard, enabled, reset. */\n#define %s_EVENTS {%s \\\n}\n%s",
		           upper(prefix), table.buf, decl.buf);
		decl = d;
	}
	set(vs, "EVENTS_DECL", decl.buf ? decl.buf : "");
	set(vs, "EVENTS_CODE", code.buf ? code.buf : "");
}

/* What differs between a planar and a 3-D model's file: the array of positions (xy, xyz), the
 * comments that count their components, and in 3-D NAME_DIM and the orientations (from the
 * spatial templates; nothing in a planar model). */
static void spatial_vars(Vars *vs, const Model *m, const Kinematics *kin, const EmitOpts *o)
{
	int d = kin->dim;
	set(vs, "XY", d == 3 ? "xyz" : "xy");
	set(vs, "DIM", fmt_int(d));
	if (d == 2) {
		set(vs, "POSITIONS_DOC", "xy[2*i], xy[2*i + 1]: the centre of mass of body i, in the "
		    "world frame.");
		set(vs, "POINTS_DOC", "xy[2*i], xy[2*i + 1]: the\n * position of point i in the world "
		    "frame (2*NPOINTS values).");
		set(vs, "POINT_JACOBIANS_DOC", "J: 2*NPOINTS rows of NQ, row-major; row 2*i + c is "
		    "d(x, y)_c of point i / dq.");
		set(vs, "GROUND_DOC", "The ground: the line through the origin with this normal (unit "
		    "length, pointing to the\n * mechanism's side), of the parameters only (the model's "
		    "ground line; 0, 1 without one).");
		set(vs, "SPATIAL_DECL", "");
		set(vs, "SPATIAL_CODE", "");
		return;
	}
	set(vs, "POSITIONS_DOC", "xyz[3*i], xyz[3*i + 1], xyz[3*i + 2]: the centre of mass of body "
	    "i, in the world frame.");
	set(vs, "POINTS_DOC", "xyz[3*i + c]: the\n * position of point i in the world frame "
	    "(3*NPOINTS values, c = 0, 1, 2 for x, y, z).");
	set(vs, "POINT_JACOBIANS_DOC", "J: 3*NPOINTS rows of NQ, row-major; row 3*i + c is d(x, y, "
	    "z)_c of point i / dq.");
	set(vs, "GROUND_DOC", "The ground: the plane through the origin with this normal (unit "
	    "length, pointing to the\n * mechanism's side), of the parameters only (the model's "
	    "ground line; 0, 0, 1 without one).");
	static const char *const in[] = {"q", "p", NULL};
	OpCount ro = {0};
	int nr = 9 * m->nbodies;
	static const char *const out[] = {"R"};
	set(vs, "ORIENTATIONS_BODY", lowered_body(kin->body_R, &nr, out, 1, in,
	                                          fn_name(m->name, "orientations"), NULL, o->rt,
	                                          &ro));
	set(vs, "ORIENTATIONS_OPS", ops_text("orientations", &ro));
	char *hpath, *cpath;
	char *h = load_template(o->tmpldir, EMIT_MODEL_SPATIAL_H, &hpath);
	char *c = load_template(o->tmpldir, EMIT_MODEL_SPATIAL_C, &cpath);
	Str decl = {0}, code = {0};
	fill(&decl, h, hpath, vs);
	fill(&code, c, cpath, vs);
	set(vs, "SPATIAL_DECL", decl.buf);
	set(vs, "SPATIAL_CODE", code.buf);
}

/* VELOCITY_DECL and VELOCITY_CODE of the model file: the velocity constraints' A and biases and
 * the initial rates (from the velocity templates), or nothing for a model with neither. */
static void velocity_vars(Vars *vs, const Model *m, const Kinematics *kin, const EmitOpts *o)
{
	int nv = m->nvcons, nq = m->nq;
	if (!nv && !m->qd_init) {
		set(vs, "VELOCITY_DECL", "");
		set(vs, "VELOCITY_CODE", "");
		return;
	}
	Str names = {0}, list = {0}, given = {0};
	str_puts(&names, "{ ");
	for (int i = 0; i < nv; i++) {
		str_printf(&names, "%s\"%s\"", i ? ", " : "", m->vcons[i].name);
		str_printf(&list, "%s%d %s", i ? ", " : "", i, m->vcons[i].name);
	}
	str_puts(&names, nv ? " }" : "0 }");
	Node **rates = arena_alloc(sizeof *rates * (size_t)nq);
	str_puts(&given, "{ ");
	for (int i = 0; i < nq; i++) {
		Node *r = m->qd_init ? m->qd_init[i] : NULL;
		rates[i] = r ? canon(r) : ex_int(0);
		str_printf(&given, "%s%d", i ? ", " : "", r != NULL);
	}
	str_puts(&given, " }");
	static const char *const a_in[] = {"q", "p", "A", NULL};
	static const char *const b_in[] = {"q", "qd", "p", "b", NULL};
	static const char *const v_in[] = {"p", "qd", NULL};
	OpCount ao = {0}, bo = {0}, vo = {0};
	set(vs, "VELOCITY_JACOBIAN_BODY", function_body(kin->A, nv * nq, "A", a_in,
	                                                fn_name(m->name, "velocity_jacobian"), o->rt,
	                                                &ao));
	set(vs, "VELOCITY_BIAS_BODY", function_body(kin->A_bias, nv, "b", b_in,
	                                            fn_name(m->name, "velocity_bias"), o->rt, &bo));
	set(vs, "VELOCITIES_BODY", function_body(rates, nq, "qd", v_in,
	                                         fn_name(m->name, "velocities"), o->rt, &vo));
	set(vs, "VELOCITY_JACOBIAN_OPS", ops_text("velocity constraint Jacobian", &ao));
	set(vs, "VELOCITY_BIAS_OPS", ops_text("velocity constraint bias", &bo));
	set(vs, "VELOCITIES_OPS", ops_text("initial rates", &vo));
	set(vs, "NVELOCITY", fmt_int(nv));
	set(vs, "VELOCITY_NAMES", names.buf);
	set(vs, "VELOCITY_LIST", list.buf ? list.buf : "none");
	set(vs, "VELOCITY_GIVEN", given.buf);
	set(vs, "VELOCITIES_FN", m->qd_init ? fn_name(m->name, "velocities") : "NULL");
	char *hpath, *cpath;
	char *h = load_template(o->tmpldir, EMIT_MODEL_VELOCITY_H, &hpath);
	char *c = load_template(o->tmpldir, EMIT_MODEL_VELOCITY_C, &cpath);
	Str decl = {0}, code = {0};
	fill(&decl, h, hpath, vs);
	fill(&code, c, cpath, vs);
	set(vs, "VELOCITY_DECL", decl.buf);
	set(vs, "VELOCITY_CODE", code.buf);
}

/* NEVENTS, EVENT_NAMES, EVENT_LIST and the ground of the model file. */
static void ground_vars(Vars *vs, const Model *m, const Kinematics *kin, const EmitOpts *o)
{
	static const char *const in[] = {"p", NULL};
	Str names = {0}, list = {0};
	str_puts(&names, "{ ");
	for (int i = 0; i < m->nevents; i++) {
		str_printf(&names, "%s\"%s\"", i ? ", " : "", m->events[i].name);
		str_printf(&list, "%s%d %s", i ? ", " : "", i, m->events[i].name);
	}
	str_puts(&names, m->nevents ? " }" : "0 }");
	set(vs, "NEVENTS", fmt_int(m->nevents));
	set(vs, "EVENT_NAMES", names.buf);
	set(vs, "EVENT_LIST", list.buf ? list.buf : "none");
	Node *n[3] = {kin->ground[0], kin->ground[1], kin->ground[2]};
	OpCount go = {0};
	int d = kin->dim;
	set(vs, "GROUND_BODY", function_body(n, d, "normal", in, fn_name(m->name, "ground"), o->rt,
	                                     &go));
	Str sq = {0}, dv = {0};
	for (int c = 0; c < d; c++) {
		str_printf(&sq, "%snormal[%d]*normal[%d]", c ? " + " : "", c, c);
		str_printf(&dv, "\tnormal[%d] /= s;\n", c);
	}
	set(vs, "GROUND_SQUARES", sq.buf);
	set(vs, "GROUND_DIVIDE", dv.buf);
	set(vs, "GROUND_OPS", ops_text("ground", &go));
	set(vs, "SQRT", o->rt->suffix[0] == 'f' ? "sqrtf" : "sqrt");
}

static void common_vars(Vars *vs, const char *model, const RealType *rt)
{
	set(vs, "EXTRA_INCLUDES", "");
	set(vs, "MODEL", model);
	set(vs, "MODEL_UPPER", upper(model));
	set(vs, "REAL", rt->real);
}

/* The forces and the power take the time first when the model uses it; the signatures of the
 * other models stay as they were. */
static void time_vars(Vars *vs, const Model *m, const RealType *rt)
{
	Str arg = {0};
	if (m->tsym >= 0)
		str_printf(&arg, "%s t, ", rt->real);
	set(vs, "T_ARG", arg.buf ? arg.buf : "");
	set(vs, "T_PASS", m->tsym >= 0 ? "t, " : "");
	set(vs, "FORCES_TAKE_T", m->tsym >= 0 ? "1" : "0");
}

static void stage(const EmitOpts *o, const char *tmpl, const char *tpath,
                  const Vars *vs, const char *name)
{
	Str text = {0};
	fill(&text, tmpl, tpath, vs);
	out_stage(o->outdir, name, &text);
}

/* One header and one source: their variables, filled before any file is written. */
typedef struct {
	Vars vs;
	const char *htmpl, *hpath, *ctmpl, *cpath;
	char *hname, *cname;
	Str *pieces;            /* a method file's: the pieces of its split functions */
} FilePair;

static void pair_names(FilePair *fp, const char *prefix)
{
	Str hn = {0}, cn = {0};
	str_printf(&hn, "%s.h", prefix);
	str_printf(&cn, "%s.c", prefix);
	fp->hname = hn.buf;
	fp->cname = cn.buf;
}

static const char *const force_in[] = {"q", "qd", "p", "u", NULL};
static const char *const force_in_t[] = {"t", "q", "qd", "p", "u", NULL};

struct EmitFiles {
	FilePair fp[3];         /* NAME_lagrange, NAME_tmt, NAME_model */
};

EmitFiles *emit_methods(const Model *m, const Eom *lag, const Eom *tmt, const EmitOpts *o)
{
	ctx_enter((Loc){0});  /* from here on, errors are about files, not the model */
	const char **syms;
	int nsyms = emit_symbols(m, &syms);
	const char *const *symv = syms;
	emit_registry_check(&m->name, &m->src.file, &symv, &nsyms, 1);
	char *hpath, *cpath, *ehpath, *ecpath;
	char *htmpl = load_template(o->tmpldir, EMIT_METHOD_H, &hpath);
	char *ctmpl = load_template(o->tmpldir, EMIT_METHOD_C, &cpath);
	char *ehtmpl = load_template(o->tmpldir, EMIT_MODEL_H, &ehpath);
	char *ectmpl = load_template(o->tmpldir, EMIT_MODEL_C, &ecpath);
	const Eom *eoms[2] = {lag, tmt};
	static const char *const titles[2] = {"Lagrange's equations",
	                                      "the TMT method (virtual power)"};
	EmitFiles *files = arena_alloc(sizeof *files);
	FilePair *fp = files->fp;
	fp[0] = (FilePair){.htmpl = htmpl, .hpath = hpath, .ctmpl = ctmpl, .cpath = cpath};
	fp[1] = fp[0];
	fp[2] = (FilePair){.htmpl = ehtmpl, .hpath = ehpath, .ctmpl = ectmpl, .cpath = ecpath};
	char *q_init = values_init(m->q, m->nq, o->rt);
	char *p_defaults = values_init(m->p, m->np, o->rt);
	char *u_defaults = values_init(m->u, m->nu, o->rt);
	char *baked = baked_macro(m);
	EventTemplates et = {0};
	if (m->nevents) {
		et.h = load_template(o->tmpldir, EMIT_EVENT_H, &et.hpath);
		et.c = load_template(o->tmpldir, EMIT_EVENT_C, &et.cpath);
		et.terms = load_template(o->tmpldir, EMIT_EVENT_TERMS, &et.tpath);
		et.set = load_template(o->tmpldir, EMIT_EVENT_SET, &et.spath);
	}
	for (int k = 0; k < 2; k++) {
		const Eom *e = eoms[k];
		Vars *vs = &fp[k].vs;
		Str prefix = {0}, banner = {0}, guard = {0};
		str_printf(&prefix, "%s_%s", m->name, e->method);
		str_printf(&banner, "/* Generated by eomgen from model %s by %s. Do not edit: change the "
		           "model and regenerate. */", m->name, titles[k]);
		str_printf(&guard, "%s_H", upper(prefix.buf));
		common_vars(vs, m->name, o->rt);
		time_vars(vs, m, o->rt);
		set(vs, "BANNER", banner.buf);
		set(vs, "GUARD", guard.buf);
		set(vs, "PREFIX", prefix.buf);
		set(vs, "METHOD", e->method);
		set(vs, "METHOD_TITLE", titles[k]);
		set(vs, "NQ", fmt_int(m->nq));
		set(vs, "NP", fmt_int(m->np));
		set(vs, "NU", fmt_int(m->nu));
		set(vs, "Q_NAMES", names_init(m->q, m->nq));
		set(vs, "P_NAMES", names_init(m->p, m->np));
		set(vs, "U_NAMES", names_init(m->u, m->nu));
		set(vs, "Q_INIT", q_init);
		set(vs, "P_DEFAULTS", p_defaults);
		set(vs, "U_DEFAULTS", u_defaults);
		set(vs, "Q_LIST", names_list(m->q, m->nq, "q"));
		set(vs, "P_LIST", names_list(m->p, m->np, "p"));
		set(vs, "U_LIST", names_list(m->u, m->nu, "u"));
		set(vs, "EXTRA_INCLUDES", o->includes);
		set(vs, "BAKED_LIST", baked_list(m, ", ", "none"));
		set(vs, "BAKED", baked);
		OpCount mo = {0}, fo = {0};
		static const char *const mass_in[] = {"q", "p", NULL};
		const char *const *fin = m->tsym >= 0 ? force_in_t : force_in;
		int nm = e->n * e->n;
		static const char *const mass_out[] = {"M"}, *const force_out[] = {"F"};
		Str *pieces = fp[k].pieces = arena_alloc(sizeof *pieces);
		set(vs, "MASS_BODY", lowered_body(e->M, &nm, mass_out, 1, mass_in,
		                                  fn_name(prefix.buf, "mass"),
		                                  split_to(pieces, prefix.buf, "mass"), o->rt, &mo));
		set(vs, "FORCES_BODY", lowered_body(e->F, &e->n, force_out, 1, fin,
		                                    fn_name(prefix.buf, "forces"),
		                                    split_to(pieces, prefix.buf, "forces"), o->rt, &fo));
		dynamics_vars(vs, e, o, prefix.buf, fin, pieces);
		events_vars(vs, m, k, prefix.buf, o, &et);
		set(vs, "MASS_OPS", ops_text("mass matrix", &mo));
		set(vs, "FORCES_OPS", ops_text("forces", &fo));
		if (o->verbose)
			fprintf(util_deferred(), "%s: %s; %s\n", prefix.buf, ops_text("mass", &mo),
			        ops_text("forces", &fo));
		pair_names(&fp[k], prefix.buf);
	}
	return files;
}

void emit_model(EmitFiles *files, const Model *m, const Eom *lag, const Eom *tmt,
                const Kinematics *kin, const EmitOpts *o)
{
	ctx_enter((Loc){0});
	FilePair *fp = files->fp;
	const Eom *eoms[2] = {lag, tmt};
	for (int k = 0; k < 2; k++) {
		Str prefix = {0};
		str_printf(&prefix, "%s_%s", m->name, eoms[k]->method);
		jacobian_vars(&fp[k].vs, eoms[k], o, prefix.buf, m->tsym >= 0, fp[k].pieces);
		set(&fp[k].vs, "PIECES", fp[k].pieces->buf ? fp[k].pieces->buf : "");
	}

	Vars *vs = &fp[2].vs;
	Str prefix = {0}, banner = {0}, guard = {0};
	str_printf(&prefix, "%s_model", m->name);
	str_printf(&banner, "/* Generated by eomgen from model %s. Do not edit: change the model and "
	           "regenerate. */", m->name);
	str_printf(&guard, "%s_H", upper(prefix.buf));
	common_vars(vs, m->name, o->rt);
	time_vars(vs, m, o->rt);
	set(vs, "BANNER", banner.buf);
	set(vs, "GUARD", guard.buf);
	set(vs, "PREFIX", prefix.buf);
	OpCount eo = {0}, po = {0}, wo = {0};
	static const char *const energy_in[] = {"q", "qd", "p", NULL};
	Node *tv[2] = {kin->T, kin->V};
	set(vs, "ENERGY_BODY", function_body(tv, 2, "TV", energy_in, fn_name(m->name, "energy"),
	                                     o->rt, &eo));
	set(vs, "ENERGY_OPS", ops_text("energy", &eo));
	Str bnames = {0}, blist = {0};
	str_puts(&bnames, "{ ");
	for (int b = 0; b < m->nbodies; b++) {
		str_printf(&bnames, "%s\"%s\"", b ? ", " : "", m->bodies[b].name);
		str_printf(&blist, "%s%d %s", b ? ", " : "", b, m->bodies[b].name);
	}
	str_puts(&bnames, " }");
	int d = kin->dim;
	const char *xy = d == 3 ? "xyz" : "xy";
	const char *const positions_in[] = {"q", "p", xy, NULL};
	set(vs, "POSITIONS_BODY", function_body(kin->body_xy, d * m->nbodies, xy, positions_in,
	                                        fn_name(m->name, "positions"), o->rt, &po));
	set(vs, "POSITIONS_OPS", ops_text("positions", &po));
	spatial_vars(vs, m, kin, o);
	Node *power = kin->power;
	set(vs, "POWER_BODY", function_body(&power, 1, "P", m->tsym >= 0 ? force_in_t : force_in,
	                                    fn_name(m->name, "power"), o->rt, &wo));
	set(vs, "POWER_OPS", ops_text("power", &wo));
	set(vs, "NBODIES", fmt_int(m->nbodies));
	set(vs, "BODY_NAMES", bnames.buf);
	set(vs, "BODY_LIST", blist.buf);
	point_vars(vs, m, kin, o);
	ground_vars(vs, m, kin, o);
	velocity_vars(vs, m, kin, o);
	pair_names(&fp[2], prefix.buf);

	for (int k = 0; k < 3; k++) {
		stage(o, fp[k].htmpl, fp[k].hpath, &fp[k].vs, fp[k].hname);
		stage(o, fp[k].ctmpl, fp[k].cpath, &fp[k].vs, fp[k].cname);
	}
	out_commit();
}

/* Names that are one name to C: equal, or equal but for case (the macros and include guards are
 * the upper-cased name). */
static int same_upper(const char *a, const char *b)
{
	for (; *a && toupper((unsigned char)*a) == toupper((unsigned char)*b); a++, b++)
		;
	return toupper((unsigned char)*a) == toupper((unsigned char)*b);
}

/* ORDER: the file-scope names of the templates (every function, table and macro a model's
 * files and its registry entry define, and the files themselves), by the pattern that makes
 * them: @ is the model's name, $ its upper-cased name, % each method's prefix (@_lagrange,
 * @_tmt), ^ that prefix upper-cased, & each event's %_event_E.  The include guards are
 * ^_H and $_MODEL_H. */
static const char *const symbol_patterns[] = {
	/* method.{h,c}.in */
	"%.h", "%.c", "^_H", "$_REAL", "$_NQ", "$_NP", "$_NU", "$_Q_NAMES", "$_P_NAMES",
	"$_U_NAMES", "$_Q_INIT", "$_P_DEFAULTS", "$_U_DEFAULTS", "$_BAKED", "$_ACCEL_WORK",
	"$_FORCES_TAKE_T", "%_mass", "%_forces", "%_dynamics", "%_accel", "%_jacobians", "%_jac_q",
	"%_jac_qd", "%_jac_u", "^_EVENTS",
	/* method_event*.in */
	"&", "&_guard", "&_enabled", "&_set", "&_terms",
	/* model.{h,c}.in */
	"@_model.h", "@_model.c", "$_MODEL_H", "$_NBODIES", "$_BODY_NAMES", "$_NPOINTS",
	"$_POINT_NAMES", "$_NCONSTRAINTS", "$_CONSTRAINT_NAMES", "$_NEVENTS", "$_EVENT_NAMES",
	"@_energy", "@_positions", "@_points", "@_point_jacobians", "@_point_bias",
	"@_constraints", "@_constraint_jacobian", "@_constraint_bias", "@_power", "@_ground",
	/* model_velocity.{h,c}.in */
	"$_NVELOCITY", "$_VELOCITY_NAMES", "$_VELOCITY_FIELDS", "@_velocity_names",
	"@_velocity_jacobian", "@_velocity_bias", "@_velocities", "@_velocity_given",
	/* model_spatial.{h,c}.in */
	"$_DIM", "@_orientations",
	/* registry_model.c.in */
	"@_q_names", "@_p_names", "@_u_names", "@_q_init", "@_p_defaults", "@_u_defaults",
	"@_body_names", "@_point_names", "@_constraint_names", "%_rt", "%_jrt", "%_art",
	"@_power_rt", "%_events", "%_ev", "@_model",
};

static const char *const method_names[2] = {"lagrange", "tmt"};

/* One pattern for one method (k) and one event (e, or NULL for the patterns without &). */
static char *expand(const char *pat, const Model *m, int k, const char *e)
{
	Str prefix = {0}, s = {0};
	str_printf(&prefix, "%s_%s", m->name, method_names[k]);
	for (const char *c = pat; *c; c++)
		switch (*c) {
		case '@': str_puts(&s, m->name); break;
		case '$': str_puts(&s, upper(m->name)); break;
		case '%': str_puts(&s, prefix.buf); break;
		case '^': str_puts(&s, upper(prefix.buf)); break;
		case '&': str_printf(&s, "%s_event_%s", prefix.buf, e); break;
		default: str_putc(&s, *c);
		}
	return s.buf;
}

int emit_symbols(const Model *m, const char ***out)
{
	size_t np = sizeof symbol_patterns / sizeof *symbol_patterns;
	const char **names = arena_alloc(sizeof *names * np * 2 * (size_t)(m->nevents + 1));
	int n = 0;
	for (size_t i = 0; i < np; i++) {
		const char *pat = symbol_patterns[i];
		int per_method = strpbrk(pat, "%^&") != NULL, events = strchr(pat, '&') != NULL;
		for (int k = 0; k < (per_method ? 2 : 1); k++) {
			if (!events) {
				char *x = expand(pat, m, k, NULL);
				int seen = 0;   /* $_NQ is one macro, written by both methods' headers */
				for (int j = 0; j < n && !seen; j++)
					seen = !strcmp(names[j], x);
				if (!seen)
					names[n++] = x;
				continue;
			}
			for (int e = 0; e < m->nevents; e++)
				names[n++] = expand(pat, m, k, m->events[e].name);
		}
	}
	*out = names;
	return n;
}

typedef struct {
	const char *name;
	int model;
} Owned;

static int by_name(const void *a, const void *b)
{
	const Owned *x = a, *y = b;
	int c = strcmp(x->name, y->name);
	return c ? c : x->model - y->model;
}

void emit_registry_check(const char *const *names, const char *const *paths,
                         const char *const *const *syms, const int *nsyms, int n)
{
	ctx_enter((Loc){0});  /* about two files, not a line of one */
	for (int i = 0; i < n; i++)
		for (int j = 0; j < i; j++) {
			if (!strcmp(names[i], names[j]))
				fatal("model '%s' is in the registry twice: '%s' and '%s'", names[i],
				      paths[j], paths[i]);
			if (same_upper(names[i], names[j]))
				fatal("models '%s' ('%s') and '%s' ('%s') differ only in case: their macros "
				      "and include guards would clash", names[j], paths[j], names[i], paths[i]);
		}
	/* every name of every model, sorted: a name defined twice is two neighbours */
	size_t total = 0;
	for (int i = 0; i < n; i++)
		total += (size_t)nsyms[i];
	size_t top = scratch_mark();
	Owned *all = scratch_alloc(sizeof *all * (total + 1));
	size_t k = 0;
	for (int i = 0; i < n; i++)
		for (int j = 0; j < nsyms[i]; j++)
			all[k++] = (Owned){syms[i][j], i};
	qsort(all, total, sizeof *all, by_name);
	for (size_t j = 1; j < total; j++)
		if (!strcmp(all[j].name, all[j - 1].name)) {
			int a = all[j - 1].model, b = all[j].model;
			if (a == b)
				fatal("model '%s' ('%s') would define '%s' twice in its generated files: "
				      "rename one of its events", names[a], paths[a], all[j].name);
			fatal("models '%s' ('%s') and '%s' ('%s') would both define '%s' in the "
			      "registry's files: rename one of them (or the event that makes the name)",
			      names[a], paths[a], names[b], paths[b], all[j].name);
		}
	scratch_release(top);
}

/* eom_models.c: one descriptor per model, from registry_model.c.in, in the table of
 * registry.c.in. */
void emit_registry(const char *const *names, int n, const EmitOpts *o)
{
	ctx_enter((Loc){0});
	char *rpath, *mpath;
	char *rtmpl = load_template(o->tmpldir, EMIT_REGISTRY, &rpath);
	char *mtmpl = load_template(o->tmpldir, EMIT_REGISTRY_MODEL, &mpath);
	Str models = {0}, table = {0};
	for (int i = 0; i < n; i++) {
		Vars vs = {0};
		common_vars(&vs, names[i], o->rt);
		fill(&models, mtmpl, mpath, &vs);
		str_printf(&table, "\t&%s_model,\n", names[i]);
	}
	Vars vs = {0};
	set(&vs, "MODELS", models.buf ? models.buf : "");
	set(&vs, "TABLE", table.buf ? table.buf : "");
	stage(o, rtmpl, rpath, &vs, "eom_models.c");
	out_commit();
}
