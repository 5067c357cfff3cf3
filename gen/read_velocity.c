/*
 * read_velocity.c: constraints on velocities and initial rates: `constraint NAME velocity EXPR`,
 * `rolling NAME BODY radius R [axis AX, AY, AZ]` and `velocities NAME = EXPR ...`, each read by
 * the function under its grammar rule (read.c dispatches them), and the rollings turned into
 * constraints once the file, and with it the ground, is read.
 *
 * Requires: read.h (the parser, its tokens and expressions), diff.c and canon.c (the linearity
 *   of a velocity constraint, decided at its line).  Produces: Model.vcons, Model.rolling,
 *   Model.qd_init, and for each rolling one more Model.cons (its contact's height) and two more
 *   Model.vcons (no slip), with FILE:LINE:COL errors.  Breaks: nothing.
 *
 * A rolling disk of radius r, axis a (in the world: R times the axis in body axes), centre c,
 * on the ground plane through the origin with the unit normal n: with s = |a x n| =
 * sqrt(1 - (n.a)^2), the unit vector in the disk's plane towards the ground's side is
 * u = (n - (n.a) a) / s, the contact point is c - r u (the disk's lowest point), its height
 * n.c - r s, and the material point there moves at v = dc/dt + W (-r u), W = (dR/dt) R' (the
 * angular velocity's cross product in world axes).  The no-slip rows are v along the forward
 * direction t1 = (a x n) / s and along t2 = n x t1.  A disk whose plane is parallel to the
 * ground (s = 0) has no lowest point: its rows are not finite there.
 */
#include "read.h"

#include <math.h>
#include <string.h>

static int is_constraint_name(const Model *m, const char *s, size_t len, int *line)
{
	for (int i = 0; i < m->ncons; i++)
		if (strlen(m->cons[i].name) == len && !memcmp(m->cons[i].name, s, len))
			return *line = m->cons[i].loc.line, 1;
	for (int i = 0; i < m->nvcons; i++)
		if (strlen(m->vcons[i].name) == len && !memcmp(m->vcons[i].name, s, len))
			return *line = m->vcons[i].loc.line, 1;
	for (int i = 0; i < m->nrolling; i++)
		if (strlen(m->rolling[i].name) == len && !memcmp(m->rolling[i].name, s, len))
			return *line = m->rolling[i].loc.line, 1;
	return 0;
}

void rd_check_constraint_name(Parser *ps, const Tok *ct)
{
	int line;
	if (ct->kind != TK_IDENT)
		fatal_at(ct->loc, "expected a constraint name but found %s", rd_describe(ct));
	if (is_constraint_name(ps->m, ct->s, (size_t)ct->len, &line))
		fatal_at(ct->loc, "constraint '%.*s' is already declared at line %d", ct->len, ct->s,
		         line);
	rd_check_identifier(ps, ct, "constraint");
}

/* The name of a velocity symbol, for messages. */
static const char *rate_name(const Model *m, int j)
{
	return ex_sym_info(ex_sym_info(m->q[j].sym)->vel)->name;
}

/* constraint = "constraint" IDENT "velocity" expr NEWLINE     A(q, p) qd = 0, the expression
 * linear and homogeneous in the velocities (dot() allowed) */
void rd_velocity_constraint(Parser *ps, Tok *ct)
{
	Model *m = ps->m;
	rd_check_constraint_name(ps, ct);
	rd_next(ps);        /* "velocity" */
	VConstraint c = {0};
	c.name = arena_strndup(ct->s, (size_t)ct->len);
	c.expr = rd_expr_at(ps, &c.loc, 1);
	Str what = {0};
	str_printf(&what, "velocity constraint '%s'", c.name);
	rd_restrict_to(ps, c.expr, c.loc, 1u << SYM_U, what.buf,
	               "a velocity constraint A(q) qd = 0 is of coordinates, velocities and "
	               "parameters");
	Node *rest = c.expr;
	int any = 0;
	for (int j = 0; j < m->nq; j++) {
		int vj = ex_sym_info(m->q[j].sym)->vel;
		Node *a = canon(diff(c.expr, vj));
		if (ex_depends_on_class(a, SYM_QD))
			fatal_at(c.loc, "%s is not linear in the velocities: its coefficient of '%s' "
			         "depends on the velocities", what.buf, rate_name(m, j));
		any |= !ex_is_zero(a);
		rest = ex_sub(rest, ex_mul(a, ex_sym(vj)));
	}
	if (!any)
		fatal_at(c.loc, "%s has no velocity in it: write a constraint of the coordinates "
		         "without 'velocity'", what.buf);
	if (!ex_is_zero(canon(rest)))
		fatal_at(c.loc, "%s has a term without a velocity: A(q) qd = 0 is linear and "
		         "homogeneous in the velocities", what.buf);
	m->vcons = rd_grow(m->vcons, m->nvcons, &ps->capv, 8, sizeof *m->vcons);
	m->vcons[m->nvcons++] = c;
	rd_expect_eol(ps);
}

/* A value of parameters only, and its constant value in *v when it has one (returns 1). */
static int parameter_value(Parser *ps, Node *e, Loc at, const char *what, double *v)
{
	rd_restrict_to(ps, e, at, CONSTANT_IN_MOTION, what, "a disk's radius and axis may use "
	               "parameters only");
	return ex_constant(e, v);
}

/* rolling = "rolling" IDENT IDENT "radius" expr [ "axis" expr "," expr "," expr ] NEWLINE
 * the body named second, earlier in the file, a rigid body of a 3-D model */
void rd_rolling_line(Parser *ps, Tok *t)
{
	Model *m = ps->m;
	if (ps->dim != 3)
		fatal_at(t->loc, "rolling needs a 3-D model: the disk rolls on the ground plane (give "
		         "the bodies pos and R)");
	Tok *ct = rd_next(ps);
	rd_check_constraint_name(ps, ct);
	Rolling r = {0};
	r.name = arena_strndup(ct->s, (size_t)ct->len);
	r.loc = ct->loc;
	Tok *bt = rd_next(ps);
	if (bt->kind != TK_IDENT)
		fatal_at(bt->loc, "expected a body name but found %s", rd_describe(bt));
	Name *n = rd_lookup(ps, bt->s, bt->len);
	if (!n && rd_later_body(ps, bt))
		fatal_at(bt->loc, "body '%.*s' is defined later, at line %d; a rolling follows its body",
		         bt->len, bt->s, rd_later_body(ps, bt));
	if (!n)
		rd_unknown(ps, bt, "body", N_BODY);
	if (n->kind != N_BODY)
		fatal_at(bt->loc, "'%s' is not a body", n->name);
	r.body = n->index;
	const Body *b = &m->bodies[r.body];
	if (!b->R[0])
		fatal_at(bt->loc, "body '%s' has no R: a rolling disk is a rigid body with an "
		         "orientation", b->name);
	Tok *k = rd_next(ps);
	if (!rd_is_word(k, "radius"))
		fatal_at(k->loc, "expected 'radius' but found %s", rd_describe(k));
	Loc at;
	double v;
	r.radius = rd_expr_at(ps, &at, 0);
	if (parameter_value(ps, r.radius, at, "the radius of a rolling disk", &v) && !(v > 0))
		fatal_at(at, "the radius of rolling '%s' is not positive (%g)", r.name, v);
	r.axis[0] = ex_int(0), r.axis[1] = ex_int(1), r.axis[2] = ex_int(0);
	if (rd_is_word(rd_peek(ps), "axis")) {
		rd_next(ps);
		Loc first = rd_peek(ps)->loc;
		double len2 = 0;
		int constant = 1;
		for (int c = 0; c < 3; c++) {
			if (c) {
				Tok *comma = rd_peek(ps);
				if (!rd_is_punct(comma, ','))
					fatal_at(comma->loc, "axis takes 'AX, AY, AZ' but found %s",
					         rd_describe(comma));
				rd_next(ps);
			}
			r.axis[c] = rd_expr_at(ps, &at, 0);
			constant &= parameter_value(ps, r.axis[c], at, "the axis of a rolling disk", &v);
			len2 += v * v;
		}
		if (constant && !(fabs(sqrt(len2) - 1) <= 1e-12))
			fatal_at(first, "the axis of rolling '%s' is not a unit vector (its length is %.17g)",
			         r.name, sqrt(len2));
	}
	m->rolling = rd_grow(m->rolling, m->nrolling, &ps->caprl, 4, sizeof *m->rolling);
	m->rolling[m->nrolling++] = r;
	rd_expect_eol(ps);
}

/* velocities = "velocities" rate { [","] rate } NEWLINE
 * rate       = IDENT "=" expr           a coordinate's initial rate, of parameters only */
void rd_velocities_line(Parser *ps, Tok *t)
{
	(void)t;
	Model *m = ps->m;
	if (rd_peek(ps)->kind != TK_IDENT)
		fatal_at(rd_peek(ps)->loc, "expected a coordinate name but found %s",
		         rd_describe(rd_peek(ps)));
	while (rd_peek(ps)->kind == TK_IDENT) {
		Tok *ct = rd_next(ps);
		int i = rd_coordinate(ps, ct);
		if (ps->capr <= i) {
			int cap = i + 16;
			Node **a = arena_alloc(sizeof *a * (size_t)cap);
			memset(a, 0, sizeof *a * (size_t)cap);
			if (m->qd_init)
				memcpy(a, m->qd_init, sizeof *a * (size_t)ps->capr);
			m->qd_init = a;
			ps->capr = cap;
		}
		if (m->qd_init[i])
			fatal_at(ct->loc, "the rate of '%.*s' is given twice", ct->len, ct->s);
		rd_expect(ps, '=');
		Loc at;
		Node *e = rd_expr_at(ps, &at, 0);
		Str what = {0};
		str_printf(&what, "the initial rate of '%.*s'", ct->len, ct->s);
		rd_restrict_to(ps, e, at, CONSTANT_IN_MOTION, what.buf, "initial rates are of "
		               "parameters only");
		m->qd_init[i] = e;
		if (rd_is_punct(rd_peek(ps), ','))
			rd_next(ps);
	}
	rd_expect_eol(ps);
}

static Node *dot3(Node *const *a, Node *const *b)
{
	return ex_add(ex_add(ex_mul(a[0], b[0]), ex_mul(a[1], b[1])), ex_mul(a[2], b[2]));
}

static void cross3(Node *const *a, Node *const *b, Node **out)
{
	out[0] = ex_sub(ex_mul(a[1], b[2]), ex_mul(a[2], b[1]));
	out[1] = ex_sub(ex_mul(a[2], b[0]), ex_mul(a[0], b[2]));
	out[2] = ex_sub(ex_mul(a[0], b[1]), ex_mul(a[1], b[0]));
}

/* v divided by sqrt(v.v), unless v.v is the constant 1. */
static void unit3(Node **v)
{
	Node *len2 = canon(dot3(v, v));
	if (ex_is_num(len2, 1))
		return;
	Node *len = ex_fn(FN_SQRT, dot3(v, v));
	for (int c = 0; c < 3; c++)
		v[c] = ex_div(v[c], len);
}

static const char *suffixed(const char *name, int k)
{
	Str s = {0};
	str_printf(&s, "%s_%d", name, k);
	return s.buf;
}

/* One rolling: its contact constraint and its two no-slip rows (the header's formulas). */
static void roll(Model *m, const Rolling *r, int *capc, int *capv)
{
	const Body *b = &m->bodies[r->body];
	Loc prev = ctx_enter(r->loc);
	Node *n[3] = {m->ground[0], m->ground[1], m->ground[2]}, *a[3], *ax[3];
	unit3(n);
	for (int c = 0; c < 3; c++)
		ax[c] = r->axis[c];
	unit3(ax);
	for (int i = 0; i < 3; i++)
		a[i] = dot3(&b->R[3 * i], (Node *[3]){ax[0], ax[1], ax[2]}) ;
	Node *centre[3] = {b->x, b->y, b->z}, *na = dot3(n, a);
	Node *s = ex_fn(FN_SQRT, ex_sub(ex_int(1), ex_mul(na, na)));
	Node *d[3], *t1[3], *t2[3], *v[3];
	for (int c = 0; c < 3; c++)     /* contact - centre = -r u */
		d[c] = ex_div(ex_mul(ex_neg(r->radius), ex_sub(n[c], ex_mul(na, a[c]))), s);
	cross3(a, n, t1);
	for (int c = 0; c < 3; c++)
		t1[c] = ex_div(t1[c], s);
	cross3(n, t1, t2);
	Node *Rd[9];
	for (int c = 0; c < 9; c++)
		Rd[c] = diff_time(b->R[c]);
	for (int i = 0; i < 3; i++) {
		v[i] = diff_time(centre[i]);
		for (int k = 0; k < 3; k++) {
			Node *w = ex_int(0);    /* W[i][k] = sum_j dR[i][j]/dt R[k][j] */
			for (int j = 0; j < 3; j++)
				w = ex_add(w, ex_mul(Rd[3 * i + j], b->R[3 * k + j]));
			v[i] = ex_add(v[i], ex_mul(w, d[k]));
		}
	}
	m->cons = rd_grow(m->cons, m->ncons, capc, 8, sizeof *m->cons);
	m->cons[m->ncons++] = (Constraint){r->name, r->loc, ex_sub(dot3(n, centre),
	                                                          ex_mul(r->radius, s))};
	m->vcons = rd_grow(m->vcons, m->nvcons, capv, 8, sizeof *m->vcons);
	m->vcons[m->nvcons++] = (VConstraint){suffixed(r->name, 1), r->loc, dot3(t1, v)};
	m->vcons = rd_grow(m->vcons, m->nvcons, capv, 8, sizeof *m->vcons);
	m->vcons[m->nvcons++] = (VConstraint){suffixed(r->name, 2), r->loc, dot3(t2, v)};
	ctx_leave(prev);
}

void rd_finish_velocity(Parser *ps)
{
	Model *m = ps->m;
	int nc = m->ncons, nv = m->nvcons;
	for (int i = 0; i < m->nrolling; i++)
		roll(m, &m->rolling[i], &ps->capc, &ps->capv);
	/* a rolling's NAME_1 and NAME_2 beside the names written in the file */
	for (int i = nv; i < m->nvcons; i++) {
		const VConstraint *c = &m->vcons[i];
		for (int j = 0; j < m->ncons; j++)
			if (!strcmp(m->cons[j].name, c->name))
				fatal_at(j < nc ? m->cons[j].loc : c->loc, "constraint '%s' has the name of "
				         "a rolling's no-slip constraint (at line %d): choose another name",
				         c->name, c->loc.line);
		for (int j = 0; j < nv; j++)
			if (!strcmp(m->vcons[j].name, c->name))
				fatal_at(m->vcons[j].loc, "constraint '%s' has the name of a rolling's no-slip "
				         "constraint (at line %d): choose another name", c->name, c->loc.line);
	}
	if (m->qd_init && ps->capr < m->nq) {
		Node **a = arena_alloc(sizeof *a * (size_t)m->nq);
		memset(a, 0, sizeof *a * (size_t)m->nq);
		memcpy(a, m->qd_init, sizeof *a * (size_t)ps->capr);
		m->qd_init = a;
	}
	if ((m->nvcons || m->qd_init) && m->nevents)
		fatal_at(m->events[0].loc, "events with velocity constraints or initial rates are not "
		         "supported: model '%s' has %s", m->name, m->nvcons ? "a velocity constraint"
		         : "a velocities line");
}
