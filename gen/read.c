/*
 * read.c: the model file: its statements, dispatched from the one table `words`, and the file
 * itself.  The reader is four files, each calling only those below it: read.c (this one),
 * read_event.c (the ground and the events), read_velocity.c (velocity constraints, rollings,
 * initial rates), read_expr.c (tokens, names, expressions); read.h is their own header.
 *
 * Requires: a file, and ex_init (the symbols and nodes it makes are the engine's).  Produces: a
 * Model whose expressions are DAG nodes over the model's symbols (coordinates, their velocities,
 * parameters, inputs); lets and body references are substituted, dot() is applied.  The model is
 * planar or 3-D (Model.dim), decided before the first statement from its lines (is_spatial);
 * a 3-D body's pos and R are stored as their components, its inertia as the tensor's six
 * entries (checked where constant).  Every user
 * error stops here with FILE:LINE:COL and a caret; while an expression is built, the error
 * context (ctx_enter) is its own line, so an overflow deep in the engine points there too.
 * Breaks: the error context is left at the model line for the phases after.
 *
 * The grammar, one rule above each function that reads it:
 *
 * file      = { [statement] NEWLINE }            '#' starts a comment to the end of the line
 * statement = a line that starts with a word of the table `words`, which dispatches it
 * expr      = as read_expr.c says
 */
#include "read.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>



static const char *escape_path(const char *path);

/* ---- statements: one function each, dispatched from the table `words` ---- */

static Body *cur_body(Parser *ps)
{
	return ps->cur_body >= 0 ? &ps->m->bodies[ps->cur_body] : NULL;
}

/* A body's field lines (and an event's impact and set lines) end at the first other
 * statement. */
static void finish_body(Parser *ps)
{
	if (ps->cur_event >= 0) {
		Event *ev = &ps->m->events[ps->cur_event];
		ps->cur_event = -1;
		if (ev->point == -1 && !ev->set)
			fatal_at(ev->loc, "event '%s' has neither an impact nor a set line", ev->name);
	}
	if (ps->cur_point >= 0) {
		Point *k = &ps->m->points[ps->cur_point];
		ps->cur_point = -1;
		if (!k->x || !k->y)
			fatal_at(k->loc, "point '%s' has no %s coordinate", k->name, !k->x ? "x" : "y");
		if (ps->dim == 3 && !k->z)
			fatal_at(k->loc, "point '%s' has no z coordinate", k->name);
	}
	Body *b = cur_body(ps);
	ps->cur_body = -1;
	if (!b)
		return;
	if (!b->x || !b->y)
		fatal_at(b->loc, "body '%s' has no %s coordinate", b->name, !b->x ? "x" : "y");
	if (ps->dim == 3 && !b->z)
		fatal_at(b->loc, "body '%s' has no z coordinate", b->name);
	if (b->inertia && !b->phi)
		fatal_at(b->loc, "body '%s' has an inertia but no phi", b->name);
	if (b->I3[0] && !b->R[0])
		fatal_at(b->loc, "body '%s' has an inertia but no R: a rigid body's orientation is "
		         "its R line (a point mass has no inertia)", b->name);
}

/* Model names become C identifiers at file scope and, upper-cased, macro names and include
 * guards beside the runtime's (rt_..., RT_..., EOM_H): what may clash there is refused. */
static void check_model_name(const Tok *n)
{
	char up[MAX_IDENT + 1];
	int len = rd_clip(n->len, MAX_IDENT);
	for (int i = 0; i < len; i++)
		up[i] = n->s[i] >= 'a' && n->s[i] <= 'z' ? (char)(n->s[i] - 'a' + 'A') : n->s[i];
	up[len] = 0;
	if (n->s[0] == '_')
		fatal_at(n->loc, "model name '%.*s' begins with '_': such names are reserved at file "
		         "scope in C", len, n->s);
	if (!strncmp(up, "RT_", 3) || !strcmp(up, "RT") || !strcmp(up, "EOM"))
		fatal_at(n->loc, "model names 'rt', 'eom' and 'rt_...' are the runtime's");
}

/* model = "model" IDENT NEWLINE */
static void model_line(Parser *ps, Tok *t)
{
	Model *m = ps->m;
	if (m->name)
		fatal_at(t->loc, "a second 'model' line (the first is at line %d)", m->name_loc.line);
	Tok *n = rd_next(ps);
	if (n->kind != TK_IDENT)
		fatal_at(n->loc, "expected a model name but found %s", rd_describe(n));
	rd_check_identifier(ps, n, "model");
	check_model_name(n);
	m->name = arena_strndup(n->s, (size_t)n->len);
	m->name_loc = n->loc;
	rd_expect_eol(ps);
}

static Decl *grow_decls(Decl *d, int n, int *cap)
{
	return rd_grow(d, n, cap, 8, sizeof *d);
}

static Bake *baked(Model *m, const Tok *t)
{
	for (int i = 0; i < m->nbake; i++)
		if (strlen(m->bake[i].name) == (size_t)t->len && !memcmp(m->bake[i].name, t->s, (size_t)t->len))
			return &m->bake[i];
	return NULL;
}

/* declarations = ("coordinates" | "parameters" | "inputs") decl { [","] decl } NEWLINE
 * decl         = IDENT [ "=" expr ]              the default, a constant expression */
static void declarations(Parser *ps, Tok *kw)
{
	Model *m = ps->m;
	NameKind kind;
	const char *what;
	SymClass cls;
	if (rd_is_word(kw, "coordinates"))
		kind = N_COORD, what = "coordinate", cls = SYM_Q;
	else if (rd_is_word(kw, "parameters"))
		kind = N_PARAM, what = "parameter", cls = SYM_P;
	else
		kind = N_INPUT, what = "input", cls = SYM_U;
	if (rd_peek(ps)->kind != TK_IDENT)
		fatal_at(rd_peek(ps)->loc, "expected a %s name but found %s", what, rd_describe(rd_peek(ps)));
	while (rd_peek(ps)->kind == TK_IDENT) {
		Tok *t = rd_next(ps);
		Bake *bk = cls == SYM_P ? baked(m, t) : NULL;
		Name *n = rd_declare(ps, t, bk ? N_LET : kind, what);
		Decl d = {0};
		d.loc = t->loc;
		if (rd_is_punct(rd_peek(ps), '=')) {
			rd_next(ps);
			Loc vl;
			Node *v = rd_expr_at(ps, &vl, 0);
			d.init = rd_constant_value(ps, v, vl);
			d.has_init = 1;
		}
		if (bk) {
			n->node = ex_num(bk->value);
			bk->used = 1;
		} else if (cls == SYM_Q) {
			d.sym = ex_symbol(n->name, SYM_Q, m->nq);
			Str dn = {0};
			str_printf(&dn, "%s_dot", n->name);
			int qd = ex_symbol(dn.buf, SYM_QD, m->nq);
			ex_sym_info(d.sym)->vel = qd;
			m->q = grow_decls(m->q, m->nq, &ps->capq);
			m->q[m->nq++] = d;
		} else if (cls == SYM_P) {
			d.sym = ex_symbol(n->name, SYM_P, m->np);
			m->p = grow_decls(m->p, m->np, &ps->capp);
			m->p[m->np++] = d;
		} else {
			d.sym = ex_symbol(n->name, SYM_U, m->nu);
			m->u = grow_decls(m->u, m->nu, &ps->capu);
			m->u[m->nu++] = d;
		}
		if (!bk)
			n->index = d.sym;
		if (rd_is_punct(rd_peek(ps), ','))
			rd_next(ps);
	}
	rd_expect_eol(ps);
}

/* let = "let" IDENT "=" expr NEWLINE            the name is visible from the next line on; a
 *       scalar, a vector or a rotation */
static void let_line(Parser *ps, Tok *t)
{
	(void)t;
	Tok *n = rd_next(ps);
	if (n->kind != TK_IDENT)
		fatal_at(n->loc, "expected a name but found %s", rd_describe(n));
	rd_expect(ps, '=');
	ps->defining = arena_strndup(n->s, (size_t)n->len);
	Val v = rd_value_at(ps, NULL, 0);    /* before declaring: not visible in itself */
	ps->defining = NULL;
	Name *nm = rd_declare(ps, n, N_LET, "let");
	if (v.n == 1) {
		nm->node = v.v[0];
	} else {
		nm->val = arena_alloc(sizeof *nm->val);
		*nm->val = v;
	}
	rd_expect_eol(ps);
}

/* The eigenvalues of the symmetric 3 by 3 matrix a (row-major), in ascending order (the
 * trigonometric solution of the characteristic cubic). */
static void eigen3(const double *a, double *ev)
{
	double p1 = a[1] * a[1] + a[2] * a[2] + a[5] * a[5];
	double q = (a[0] + a[4] + a[8]) / 3;
	if (p1 == 0) {
		double d[3] = {a[0], a[4], a[8]};
		for (int i = 0; i < 3; i++)
			for (int j = i + 1; j < 3; j++)
				if (d[j] < d[i]) {
					double t = d[i];
					d[i] = d[j];
					d[j] = t;
				}
		memcpy(ev, d, sizeof d);
		return;
	}
	double p2 = (a[0] - q) * (a[0] - q) + (a[4] - q) * (a[4] - q) + (a[8] - q) * (a[8] - q) +
	            2 * p1;
	double p = sqrt(p2 / 6), b[9];
	for (int i = 0; i < 9; i++)
		b[i] = (a[i] - (i % 4 == 0 ? q : 0)) / p;
	double r = (b[0] * (b[4] * b[8] - b[5] * b[7]) - b[1] * (b[3] * b[8] - b[5] * b[6]) +
	            b[2] * (b[3] * b[7] - b[4] * b[6])) / 2;
	double phi = r <= -1 ? EX_PI / 3 : r >= 1 ? 0 : acos(r) / 3;
	ev[2] = q + 2 * p * cos(phi);
	ev[0] = q + 2 * p * cos(phi + 2 * EX_PI / 3);
	ev[1] = 3 * q - ev[0] - ev[2];
}

/* A constant inertia tensor (entries Ixx, Iyy, Izz, Ixy, Iyz, Izx) is positive definite and its
 * principal moments satisfy the triangle inequalities (each at most the sum of the other two:
 * a body's mass lies somewhere); one of parameters is taken as given. */
static void check_inertia(Node *const *I, Loc at, const char *body)
{
	double v[6];
	for (int k = 0; k < 6; k++)
		if (!ex_constant(I[k], &v[k]))
			return;
	double a[9] = {v[0], v[3], v[5], v[3], v[1], v[4], v[5], v[4], v[2]}, ev[3];
	eigen3(a, ev);
	double tr = v[0] + v[1] + v[2], tol = 1e-12 * fabs(tr);
	if (!(ev[0] > tol))
		fatal_at(at, "the inertia of body '%s' is not positive definite (its smallest principal "
		         "moment is %g)", body, ev[0]);
	if (ev[2] > ev[0] + ev[1] + tol)
		fatal_at(at, "the inertia of body '%s' violates the triangle inequality: its principal "
		         "moments %g, %g, %g, and %g exceeds the sum of the other two", body, ev[0],
		         ev[1], ev[2], ev[2]);
}

/* The inertia of a body of a 3-D model: "IXX, IYY, IZZ [, IXY, IYZ, IZX]" (the products 0
 * without them), each of parameters only. */
static void inertia3(Parser *ps, Body *b, Tok *k)
{
	Loc at, first = rd_peek(ps)->loc;
	int n = 0;
	for (;;) {
		b->I3[n] = rd_expr_at(ps, &at, 0);
		Str what = {0};
		str_printf(&what, "the inertia of body '%s'", b->name);
		rd_restrict_to(ps, b->I3[n], at, CONSTANT_IN_MOTION, what.buf,
		               "masses and inertias may use parameters only");
		n++;
		if (!rd_is_punct(rd_peek(ps), ','))
			break;
		if (n == 6)
			fatal_at(rd_peek(ps)->loc, "inertia takes 'IXX, IYY, IZZ' or 'IXX, IYY, IZZ, IXY, "
			         "IYZ, IZX', not more");
		rd_next(ps);
	}
	if (n != 3 && n != 6)
		fatal_at(n < 3 ? rd_peek(ps)->loc : at, "a body of a 3-D model takes its inertia as 'IXX, "
		         "IYY, IZZ' or 'IXX, IYY, IZZ, IXY, IYZ, IZX' (%d value%s given)", n,
		         n == 1 ? "" : "s");
	for (; n < 6; n++)
		b->I3[n] = ex_int(0);
	(void)k;
	check_inertia(b->I3, first, b->name);
}

/* body = "body" IDENT { ("mass" | "inertia") expr } NEWLINE { field }     a mass is required;
 *        in a 3-D model the inertia is "inertia" expr "," expr "," expr [ "," expr "," expr ","
 *        expr ] */
static void body_line(Parser *ps, Tok *kw)
{
	(void)kw;
	Model *m = ps->m;
	Tok *t = rd_next(ps);
	if (t->kind != TK_IDENT)
		fatal_at(t->loc, "expected a body name but found %s", rd_describe(t));
	Name *n = rd_declare(ps, t, N_BODY, "body");
	m->bodies = rd_grow(m->bodies, m->nbodies, &ps->capb, 8, sizeof *m->bodies);
	Body *b = &m->bodies[m->nbodies];
	memset(b, 0, sizeof *b);
	b->name = n->name;
	b->loc = t->loc;
	n->index = m->nbodies++;
	while (rd_peek(ps)->kind == TK_IDENT) {
		Tok *k = rd_next(ps);
		Node **slot;
		if (rd_is_word(k, "mass"))
			slot = &b->mass;
		else if (rd_is_word(k, "inertia"))
			slot = &b->inertia;
		else
			fatal_at(k->loc, "expected 'mass' or 'inertia' but found %s", rd_describe(k));
		if (*slot || (slot == &b->inertia && b->I3[0]))
			fatal_at(k->loc, "'%.*s' given twice", k->len, k->s);
		if (slot == &b->inertia && ps->dim == 3) {
			inertia3(ps, b, k);
			continue;
		}
		Loc at;
		*slot = rd_expr_at(ps, &at, 0);
		if (slot == &b->inertia && rd_is_punct(rd_peek(ps), ','))
			fatal_at(rd_peek(ps)->loc, "a planar model's inertia is one value, about the "
			         "centre of mass (a 3-D model's bodies have z, pos or R lines)");
		Str what = {0};
		str_printf(&what, "the %.*s of body '%s'", k->len, k->s, b->name);
		rd_restrict_to(ps, *slot, at, CONSTANT_IN_MOTION, what.buf,
		            "masses and inertias may use parameters only");
	}
	rd_expect_eol(ps);
	if (!b->mass)
		fatal_at(t->loc, "body '%s' has no mass", b->name);
	ps->cur_body = n->index;
}

/* point = "point" IDENT NEWLINE { field }        a named point without mass: x and y only */
static void point_line(Parser *ps, Tok *kw)
{
	(void)kw;
	Model *m = ps->m;
	Tok *t = rd_next(ps);
	if (t->kind != TK_IDENT)
		fatal_at(t->loc, "expected a point name but found %s", rd_describe(t));
	Name *n = rd_declare(ps, t, N_POINT, "point");
	m->points = rd_grow(m->points, m->npoints, &ps->capk, 8, sizeof *m->points);
	Point *k = &m->points[m->npoints];
	memset(k, 0, sizeof *k);
	k->name = n->name;
	k->loc = t->loc;
	n->index = m->npoints++;
	rd_expect_eol(ps);
	ps->cur_point = n->index;
}

/* pos = V: a vector for x, y, z, none of them given before. */
static void vector_field(Parser *ps, Tok *k, Node **xyz, const char *kind, const char *name)
{
	if (xyz[0] && xyz[1] && xyz[2])
		fatal_at(k->loc, "%s '%s' has its position already: give it once, by pos or by x, y "
		         "and z", kind, name);
	if (xyz[0] || xyz[1] || xyz[2])
		fatal_at(k->loc, "%s '%s' has pos and %s lines: give its position once", kind, name,
		         xyz[0] ? "x" : xyz[1] ? "y" : "z");
	if (!rd_is_punct(rd_peek(ps), '='))
		fatal_at(rd_peek(ps)->loc, "expected '=' after 'pos' but found %s",
		         rd_describe(rd_peek(ps)));
	rd_next(ps);
	Loc at;
	Val v = rd_value_at(ps, &at, 0);
	if (v.n != 3)
		fatal_at(at, "pos is a vector, not %s", rd_type_name(v.n));
	Str what = {0};
	str_printf(&what, "pos of %s '%s'", kind, name);
	for (int c = 0; c < 3; c++) {
		rd_restrict_to(ps, v.v[c], at, 1u << SYM_U, what.buf,
		               "positions are functions of coordinates and parameters");
		rd_no_sign(ps, v.v[c], at, what.buf);
		xyz[c] = v.v[c];
	}
	rd_expect_eol(ps);
}

/* A point's field line: x or y, as a body's (and z or pos in a 3-D model). */
static void point_field_line(Parser *ps, Tok *k)
{
	Point *pt = &ps->m->points[ps->cur_point];
	if (rd_is_word(k, "phi") || rd_is_word(k, "R"))
		fatal_at(k->loc, "point '%s' has no %.*s: a point has %s only", pt->name, k->len, k->s,
		         ps->dim == 3 ? "x, y and z (or pos)" : "x and y");
	if (rd_is_word(k, "pos")) {
		vector_field(ps, k, &pt->x, "point", pt->name);
		return;
	}
	Node **slot = rd_is_word(k, "x") ? &pt->x : rd_is_word(k, "y") ? &pt->y : &pt->z;
	if (*slot)
		fatal_at(k->loc, "point '%s' has %.*s twice", pt->name, k->len, k->s);
	if (!rd_is_punct(rd_peek(ps), '='))
		fatal_at(rd_peek(ps)->loc, "expected '=' after '%.*s' but found %s", k->len, k->s,
		         rd_describe(rd_peek(ps)));
	rd_next(ps);
	Loc at;
	*slot = rd_expr_at(ps, &at, 0);
	Str what = {0};
	str_printf(&what, "%.*s of point '%s'", k->len, k->s, pt->name);
	rd_restrict_to(ps, *slot, at, 1u << SYM_U, what.buf,
	            "point coordinates are functions of coordinates and parameters");
	rd_expect_eol(ps);
}

/* R = a rotation, of coordinates and parameters: the body's orientation, world from body. */
static void rotation_field(Parser *ps, Tok *k, Body *b)
{
	if (b->R[0])
		fatal_at(k->loc, "body '%s' has R twice", b->name);
	if (!rd_is_punct(rd_peek(ps), '='))
		fatal_at(rd_peek(ps)->loc, "expected '=' after 'R' but found %s",
		         rd_describe(rd_peek(ps)));
	rd_next(ps);
	Loc at;
	Val v = rd_value_at(ps, &at, 0);
	if (v.n != 9)
		fatal_at(at, "R is a rotation (a product of rotx, roty, rotz, rot and earlier bodies' R), "
		         "not %s", rd_type_name(v.n));
	Str what = {0};
	str_printf(&what, "R of body '%s'", b->name);
	for (int c = 0; c < 9; c++) {
		rd_restrict_to(ps, v.v[c], at, 1u << SYM_U, what.buf,
		               "an orientation is a function of coordinates and parameters");
		rd_no_sign(ps, v.v[c], at, what.buf);
		b->R[c] = v.v[c];
	}
	rd_expect_eol(ps);
}

/* field = ("x" | "y" | "phi") "=" expr NEWLINE   only after a body line, each at most once;
 *         in a 3-D model ("x" | "y" | "z") "=" expr | "pos" "=" vector | "R" "=" rotation */
static void field_line(Parser *ps, Tok *k)
{
	if (ps->cur_point >= 0) {
		point_field_line(ps, k);
		return;
	}
	Body *b = cur_body(ps);
	if (!b)
		fatal_at(k->loc, "'%.*s =' outside a body", k->len, k->s);
	if (ps->dim == 3 && rd_is_word(k, "phi"))
		fatal_at(k->loc, "phi is the angle of a planar body: a body of a 3-D model has its "
		         "orientation in an R line");
	if (rd_is_word(k, "pos")) {
		Node *xyz[3] = {b->x, b->y, b->z};
		vector_field(ps, k, xyz, "body", b->name);
		b->x = xyz[0], b->y = xyz[1], b->z = xyz[2];
		return;
	}
	if (rd_is_word(k, "R")) {
		rotation_field(ps, k, b);
		return;
	}
	Node **slot = rd_is_word(k, "x") ? &b->x : rd_is_word(k, "y") ? &b->y
	            : rd_is_word(k, "z") ? &b->z : &b->phi;
	if (*slot)
		fatal_at(k->loc, "body '%s' has %.*s twice", b->name, k->len, k->s);
	if (!rd_is_punct(rd_peek(ps), '='))
		fatal_at(rd_peek(ps)->loc, "expected '=' after '%.*s' but found %s", k->len, k->s,
		         rd_describe(rd_peek(ps)));
	rd_next(ps);
	Loc at;
	*slot = rd_expr_at(ps, &at, 0);
	Str what = {0};
	str_printf(&what, "%.*s of body '%s'", k->len, k->s, b->name);
	rd_restrict_to(ps, *slot, at, 1u << SYM_U, what.buf,
	            "body coordinates are functions of coordinates and parameters");
	rd_no_sign(ps, *slot, at, what.buf);
	rd_expect_eol(ps);
}

/* gravity = "gravity" expr "," expr NEWLINE      at most once; (0, 0) when absent */
static void gravity_line(Parser *ps, Tok *t)
{
	Model *m = ps->m;
	if (m->gx)
		fatal_at(t->loc, "gravity given twice");
	Loc gxl, gyl, gzl;
	const char *form = ps->dim == 3 ? "three components 'gx, gy, gz'" : "two components 'gx, gy'";
	m->gx = rd_expr_at(ps, &gxl, 0);
	Tok *c = rd_peek(ps);
	if (!rd_is_punct(c, ','))
		fatal_at(c->loc, "gravity takes %s but found %s", form, rd_describe(c));
	rd_next(ps);
	m->gy = rd_expr_at(ps, &gyl, 0);
	if (ps->dim == 3) {
		c = rd_peek(ps);
		if (!rd_is_punct(c, ','))
			fatal_at(c->loc, "gravity takes %s but found %s", form, rd_describe(c));
		rd_next(ps);
		m->gz = rd_expr_at(ps, &gzl, 0);
		rd_restrict_to(ps, m->gz, gzl, CONSTANT_IN_MOTION, "gravity", "a uniform field may use "
		            "parameters only");
	}
	if (rd_is_punct(rd_peek(ps), ','))
		fatal_at(rd_peek(ps)->loc, "gravity takes %s, not more", form);
	rd_restrict_to(ps, m->gx, gxl, CONSTANT_IN_MOTION, "gravity", "a uniform field may use "
	            "parameters only");
	rd_restrict_to(ps, m->gy, gyl, CONSTANT_IN_MOTION, "gravity", "a uniform field may use "
	            "parameters only");
	rd_expect_eol(ps);
}


/* Lines of one kind add up: the sum is made in the context of the line being read. */
static Node *sum(Node *a, Node *b)
{
	return a ? ex_add(a, b) : b;
}

/* force = "force" IDENT expr NEWLINE             IDENT a coordinate; dot() allowed */
static void force_line(Parser *ps, Tok *t)
{
	(void)t;
	Model *m = ps->m;
	int i = rd_coordinate(ps, rd_next(ps));
	m->force[i] = sum(m->force[i], rd_expr_at(ps, &m->force_loc[i], 1));
	rd_expect_eol(ps);
}

/* potential = "potential" expr NEWLINE           V(q, p), added to gravity's */
static void potential_line(Parser *ps, Tok *t)
{
	(void)t;
	Model *m = ps->m;
	Loc at;
	Node *v = rd_expr_at(ps, &at, 0);
	rd_restrict_to(ps, v, at, 1u << SYM_U, "the potential", "it is a function V(q, p) of "
	            "coordinates and parameters");
	rd_no_sign(ps, v, at, "the potential");
	m->potential = sum(m->potential, v);
	m->potential_loc = at;
	rd_expect_eol(ps);
}

/* A 3-D load: fx, fy, fz [, tx, ty, tz], in world axes, at the centre of mass. */
static void load3(Parser *ps, Body *b, Tok *bt)
{
	static const char *const form = "'fx, fy, fz' or 'fx, fy, fz, tx, ty, tz'";
	Node *v[6] = {0};
	int k = 0;
	Loc at;
	for (;;) {
		v[k] = rd_expr_at(ps, k ? NULL : &at, 1);
		k++;
		if (!rd_is_punct(rd_peek(ps), ','))
			break;
		if (k == 6)
			fatal_at(rd_peek(ps)->loc, "load takes %s, not more", form);
		rd_next(ps);
	}
	if (k != 3 && k != 6)
		fatal_at(rd_peek(ps)->loc, "a load of a 3-D model takes %s (%d value%s given)", form, k,
		         k == 1 ? "" : "s");
	if (k == 6 && !b->R[0])
		fatal_at(bt->loc, "a torque on body '%s', which has no R", b->name);
	b->load_loc = at;
	b->fx = sum(b->fx, v[0]);
	b->fy = sum(b->fy, v[1]);
	b->fz = sum(b->fz, v[2]);
	for (int c = 0; c < 3 && k == 6; c++)
		b->tq[c] = sum(b->tq[c], v[3 + c]);
	rd_expect_eol(ps);
}

/* load = "load" IDENT expr "," expr [ "," expr ] NEWLINE     fx, fy [, tau] on an earlier body;
 *        "load" IDENT expr "," expr "," expr [ "," expr "," expr "," expr ] in a 3-D model */
static void load_line(Parser *ps, Tok *t)
{
	(void)t;
	Model *m = ps->m;
	Tok *bt = rd_next(ps);
	if (bt->kind != TK_IDENT)
		fatal_at(bt->loc, "expected a body name but found %s", rd_describe(bt));
	Name *n = rd_lookup(ps, bt->s, bt->len);
	if (!n && rd_later_body(ps, bt))
		fatal_at(bt->loc, "body '%.*s' is defined later, at line %d; a load follows its body",
		         bt->len, bt->s, rd_later_body(ps, bt));
	if (!n)
		rd_unknown(ps, bt, "body", N_BODY);
	if (n->kind != N_BODY)
		fatal_at(bt->loc, "'%s' is not a body", n->name);
	Body *b = &m->bodies[n->index];
	Node *v[6] = {0};
	int k = 0;
	Loc at;
	if (ps->dim == 3) {
		load3(ps, b, bt);
		return;
	}
	for (;;) {
		v[k] = rd_expr_at(ps, k ? NULL : &at, 1);
		k++;
		if (!rd_is_punct(rd_peek(ps), ','))
			break;
		if (k == 3)
			fatal_at(rd_peek(ps)->loc, "load takes 'fx, fy' or 'fx, fy, tau', not more");
		rd_next(ps);
	}
	if (k < 2)
		fatal_at(rd_peek(ps)->loc, "load takes 'fx, fy' or 'fx, fy, tau' but found %s",
		         rd_describe(rd_peek(ps)));
	if (k == 3 && !b->phi)
		fatal_at(bt->loc, "a torque on body '%s', which has no phi", b->name);
	b->load_loc = at;
	b->fx = sum(b->fx, v[0]);
	b->fy = sum(b->fy, v[1]);
	if (k == 3)
		b->tau = sum(b->tau, v[2]);
	rd_expect_eol(ps);
}

/* Is the constraint's name followed by the word velocity that starts the velocity form (a word
 * velocity followed by an operator, a comma or the line's end is a name in an expression)? */
static int velocity_form(Parser *ps)
{
	if (!rd_is_word(rd_peek(ps), "velocity"))
		return 0;
	const Tok *after = &ps->toks[ps->pos + 1];
	if (after->kind == TK_NL || after->kind == TK_EOF)
		return 0;
	if (after->kind != TK_PUNCT)
		return 1;
	return rd_is_punct(after, '(') || rd_is_punct(after, '-');
}

/* constraint = "constraint" IDENT expr NEWLINE   Phi(q, p) = 0; IDENT names its multiplier
 *            | "constraint" IDENT "velocity" expr NEWLINE   A(q, p) qd = 0 (read_velocity.c) */
static void constraint_line(Parser *ps, Tok *t)
{
	(void)t;
	Model *m = ps->m;
	Tok *ct = rd_next(ps);
	if (velocity_form(ps)) {
		rd_velocity_constraint(ps, ct);
		return;
	}
	rd_check_constraint_name(ps, ct);
	m->cons = rd_grow(m->cons, m->ncons, &ps->capc, 8, sizeof *m->cons);
	Constraint *c = &m->cons[m->ncons];
	c->name = arena_strndup(ct->s, (size_t)ct->len);
	c->phi = rd_expr_at(ps, &c->loc, 1);
	Str what = {0};
	str_printf(&what, "constraint '%s'", c->name);
	rd_restrict_to(ps, c->phi, c->loc, 1u << SYM_QD | 1u << SYM_U, what.buf,
	            "a holonomic constraint is a function of coordinates and parameters");
	m->ncons++;
	rd_expect_eol(ps);
}

/* The words of the language, its one list.  A statement word starts a line and names the
 * function that reads it (and is what a misspelt first word is compared with, in this order); a
 * field word starts a line inside a body and may still be a name; an event line word starts a
 * line inside an event (and is a statement word otherwise); the other words are reserved
 * inside lines.  None but the fields may be a name. */
typedef enum { W_STATEMENT, W_FIELD, W_EVENT_LINE, W_RESERVED } WordKind;

typedef struct {
	const char *word;
	WordKind kind;
	void (*read)(Parser *ps, Tok *kw);
} Word;

static const Word words[] = {
	{"model", W_STATEMENT, model_line},
	{"coordinates", W_STATEMENT, declarations},
	{"parameters", W_STATEMENT, declarations},
	{"inputs", W_STATEMENT, declarations},
	{"let", W_STATEMENT, let_line},
	{"body", W_STATEMENT, body_line},
	{"gravity", W_STATEMENT, gravity_line},
	{"force", W_STATEMENT, force_line},
	{"potential", W_STATEMENT, potential_line},
	{"load", W_STATEMENT, load_line},
	{"point", W_STATEMENT, point_line},
	{"constraint", W_STATEMENT, constraint_line},
	{"ground", W_STATEMENT, rd_ground_line},
	{"rolling", W_STATEMENT, rd_rolling_line},
	{"velocities", W_STATEMENT, rd_velocities_line},
	{"event", W_STATEMENT, rd_event_line},
	{"impact", W_EVENT_LINE, rd_impact_line},
	{"set", W_EVENT_LINE, rd_set_line},
	{"x", W_FIELD, field_line},
	{"y", W_FIELD, field_line},
	{"phi", W_FIELD, field_line},
	{"z", W_FIELD, field_line},
	{"pos", W_FIELD, field_line},
	{"R", W_FIELD, field_line},
	{"mass", W_RESERVED, NULL},
	{"inertia", W_RESERVED, NULL},
	{"dot", W_RESERVED, NULL},
	{"pi", W_RESERVED, NULL},
};

static const Word *find_word(const char *s, int len)
{
	for (size_t i = 0; i < sizeof words / sizeof *words; i++)
		if ((size_t)len == strlen(words[i].word) && !memcmp(s, words[i].word, (size_t)len))
			return &words[i];
	return NULL;
}

static int is_keyword(const char *s, int len)
{
	const Word *w = find_word(s, len);
	return w && w->kind != W_FIELD;
}

static NORETURN void unknown_keyword(const Tok *t)
{
	const char *best = NULL;
	int bd = 3;
	for (size_t i = 0; i < sizeof words / sizeof *words; i++) {
		if (words[i].kind != W_STATEMENT && words[i].kind != W_EVENT_LINE)
			continue;
		int d = rd_edit_distance(t->s, t->len, words[i].word, (int)strlen(words[i].word));
		if (d < bd) {
			bd = d;
			best = words[i].word;
		}
	}
	if (best)
		fatal_at(t->loc, "unknown keyword '%.*s'; did you mean '%s'?", rd_clip(t->len, SHOW_TOKEN),
		         t->s, best);
	fatal_at(t->loc, "unknown keyword '%.*s'", rd_clip(t->len, SHOW_TOKEN), t->s);
}

/* statement = model | declarations | let | body | point | field | gravity | force | potential
 *           | load | constraint | ground | rolling | velocities | event | impact | set
 * Everything a line builds is in the error context of its line. */
static void statement(Parser *ps)
{
	Tok *t = rd_next(ps);
	if (t->kind != TK_IDENT)
		fatal_at(t->loc, "expected a keyword but found %s", rd_describe(t));
	const Word *w = find_word(t->s, t->len);
	Loc prev = ctx_enter(t->loc);
	if (w && w->kind == W_FIELD && (rd_is_punct(rd_peek(ps), '=') || cur_body(ps) ||
	                                ps->cur_point >= 0)) {
		w->read(ps, t);
	} else if (w && w->kind == W_EVENT_LINE && ps->cur_event >= 0) {
		w->read(ps, t);
	} else {
		finish_body(ps);
		if (w && w->kind == W_EVENT_LINE)
			fatal_at(t->loc, "'%s' outside an event: it follows an 'event' line", w->word);
		if (!w || w->kind == W_RESERVED)
			unknown_keyword(t);
		if (w->kind == W_FIELD)
			fatal_at(rd_peek(ps)->loc, "expected '=' but found %s", rd_describe(rd_peek(ps)));
		w->read(ps, t);
	}
	ctx_leave(prev);
}

/* Is the model 3-D: does a line give a body or point z, pos or R ("z =" and so on at the start
 * of a line)?  Known before the first statement, so that every planar-only form is an error
 * where it stands. */
static int is_spatial(const Parser *ps)
{
	for (int i = 0; i + 1 < ps->ntok; i++) {
		const Tok *t = &ps->toks[i];
		if ((i == 0 || ps->toks[i - 1].kind == TK_NL) && rd_is_punct(&ps->toks[i + 1], '=') &&
		    (rd_is_word(t, "z") || rd_is_word(t, "pos") || rd_is_word(t, "R")))
			return 1;
	}
	return 0;
}

/* The generalized forces grow with the coordinates, which may be declared on several lines. */
static void grow_forces(Parser *ps)
{
	Model *m = ps->m;
	if (!m->force || ps->capf < m->nq) {
		Node **f = arena_alloc(sizeof *f * (size_t)(m->nq + 16));
		Loc *fl = arena_alloc(sizeof *fl * (size_t)(m->nq + 16));
		if (m->force) {
			memcpy(f, m->force, sizeof *f * (size_t)ps->capf);
			memcpy(fl, m->force_loc, sizeof *fl * (size_t)ps->capf);
		}
		m->force = f;
		m->force_loc = fl;
		ps->capf = m->nq + 16;
	}
}

/* A coordinate that moves no body leaves M singular; a parameter never read is likely a typo. */
static void warn_unused(const Model *m)
{
	int ns = ex_nsyms();
	unsigned char *moved = arena_alloc((size_t)ns), *used = arena_alloc((size_t)ns);
	Node **r = arena_alloc(sizeof *r * (size_t)(30 * m->nbodies + m->nq + 7 + 3 * m->npoints +
	                                            m->ncons + m->nevents * (6 + m->nq) + m->nvcons + m->nq));
	int n = 0;
	for (int b = 0; b < m->nbodies; b++) {
		const Body *bd = &m->bodies[b];
		r[n++] = bd->x;
		r[n++] = bd->y;
		if (bd->inertia)
			r[n++] = bd->phi;
		if (bd->z)
			r[n++] = bd->z;
		for (int c = 0; c < 9 && bd->I3[0]; c++)
			r[n++] = bd->R[c];
	}
	ex_mark_symbols(r, n, moved);
	for (int b = 0; b < m->nbodies; b++) {
		const Body *bd = &m->bodies[b];
		Node *more[5] = {bd->mass, bd->inertia, bd->fx, bd->fy, bd->tau};
		for (int k = 0; k < 5; k++)
			r[n++] = more[k];
		Node *more3[13] = {bd->fz, bd->tq[0], bd->tq[1], bd->tq[2], bd->I3[0], bd->I3[1],
		                   bd->I3[2], bd->I3[3], bd->I3[4], bd->I3[5]};
		for (int k = 0; k < 13; k++)
			if (more3[k])
				r[n++] = more3[k];
	}
	r[n++] = m->gx;
	r[n++] = m->gy;
	if (m->gz)
		r[n++] = m->gz;
	r[n++] = m->potential;
	for (int i = 0; i < m->nq; i++)
		r[n++] = m->force[i];
	for (int i = 0; i < m->npoints; i++) {
		r[n++] = m->points[i].x;
		r[n++] = m->points[i].y;
		if (m->points[i].z)
			r[n++] = m->points[i].z;
	}
	for (int i = 0; i < m->ncons; i++)
		r[n++] = m->cons[i].phi;
	for (int i = 0; i < m->nvcons; i++)
		r[n++] = m->vcons[i].expr;
	for (int i = 0; m->qd_init && i < m->nq; i++)
		if (m->qd_init[i])
			r[n++] = m->qd_init[i];
	r[n++] = m->ground[0];
	r[n++] = m->ground[1];
	if (m->ground[2])
		r[n++] = m->ground[2];
	for (int i = 0; i < m->nevents; i++) {
		const Event *ev = &m->events[i];
		Node *own[6] = {ev->guard, ev->cond, ev->nx, ev->ny, ev->rest, ev->nz};
		for (int k = 0; k < 6; k++)
			if (own[k])
				r[n++] = own[k];
		for (int k = 0; ev->set && k < m->nq; k++)
			if (ev->set[k])
				r[n++] = ev->set[k];
	}
	ex_mark_symbols(r, n, used);
	for (int i = 0; i < m->nq; i++)
		if (!moved[m->q[i].sym])
			warn_at(m->q[i].loc, "coordinate '%s' moves no body, so the mass matrix is singular",
			        ex_sym_info(m->q[i].sym)->name);
	for (int i = 0; i < m->np; i++)
		if (!used[m->p[i].sym])
			warn_at(m->p[i].loc, "parameter '%s' is never used", ex_sym_info(m->p[i].sym)->name);
	for (int i = 0; i < m->nu; i++)
		if (!used[m->u[i].sym])
			warn_at(m->u[i].loc, "input '%s' is never used", ex_sym_info(m->u[i].sym)->name);
}

Model *read_model_text(const char *path, const char *text, size_t len, Bake *bake, int nbake)
{
	Model *m = arena_alloc(sizeof *m);
	m->bake = bake;
	m->nbake = nbake;
	m->src = (Source){escape_path(path), text, len};
	Loc whole = {&m->src, 1, 1};
	ctx_enter(whole);
	if (len > MAX_FILE)
		fatal_at(whole, "file larger than %u bytes", MAX_FILE);
	Parser ps = {0};
	read_reset();
	ps.m = m;
	ps.is_keyword = is_keyword;
	ps.cur_body = -1;
	ps.cur_point = -1;
	ps.cur_event = -1;
	m->tsym = -1;
	ps.tsym = &m->tsym;
	rd_tokenize(&ps);
	int any = 0;
	for (int i = 0; i < ps.ntok && !any; i++)
		any = ps.toks[i].kind != TK_NL && ps.toks[i].kind != TK_EOF;
	if (!any)
		fatal_at(whole, "empty model: no 'model' line and no coordinates");
	ps.dim = m->dim = is_spatial(&ps) ? 3 : 2;
	grow_forces(&ps);
	while (rd_peek(&ps)->kind != TK_EOF) {
		if (rd_peek(&ps)->kind == TK_NL) {
			rd_next(&ps);
			continue;
		}
		statement(&ps);
		grow_forces(&ps);
	}
	finish_body(&ps);
	Loc first = {&m->src, 1, 1};
	if (!m->name)
		fatal_at(first, "missing 'model NAME' line");
	if (!m->nq)
		fatal_at(first, "no coordinates: add a 'coordinates' line");
	if (!m->nbodies)
		fatal_at(first, "no bodies: add a 'body' line");
	rd_finish_events(m);
	rd_finish_velocity(&ps);
	m->qd = arena_alloc(sizeof(int) * (size_t)m->nq);
	for (int i = 0; i < m->nq; i++)
		m->qd[i] = ex_sym_info(m->q[i].sym)->vel;
	if (!m->gx) {
		m->gx = ex_int(0);
		m->gy = ex_int(0);
		if (m->dim == 3)
			m->gz = ex_int(0);
	}
	if (!m->potential)
		m->potential = ex_int(0);
	for (int i = 0; i < m->nq; i++)
		if (!m->force[i])
			m->force[i] = ex_int(0);
	warn_unused(m);
	read_parse_done();
	/* The phases after work on the whole model: until they enter a context of their own, their
	 * errors point at its model line. */
	ctx_enter(m->name_loc);
	return m;
}

const Bake *read_unused_bake(const Model *m)
{
	for (int i = 0; i < m->nbake; i++)
		if (!m->bake[i].used)
			return &m->bake[i];
	return NULL;
}

/* A path as messages show it: bytes that are not printable ASCII (a newline, ESC) as \ooo, and
 * the backslash doubled, so that a name cannot write to the terminal. */
static const char *escape_path(const char *path)
{
	Str s = {0};
	str_puts(&s, "");
	for (const unsigned char *c = (const unsigned char *)path; *c; c++) {
		if (*c == '\\')
			str_puts(&s, "\\\\");
		else if (*c < 32 || *c >= 127)
			str_printf(&s, "\\%03o", *c);
		else
			str_putc(&s, (char)*c);
	}
	return s.buf;
}

/* The file in chunks of READ_CHUNK bytes, refused as soon as it passes MAX_FILE: /dev/zero
 * meets the size limit, not the memory limit.  Every failure says why (strerror). */
static char *read_text(const char *path, size_t *len)
{
	FILE *f = fopen(path, "rb");
	if (!f)
		fatal_at((Loc){0}, "cannot read '%s': %s", escape_path(path), strerror(errno));
	size_t cap = READ_CHUNK, n = 0;
	char *text = arena_alloc(cap + 1);
	for (;;) {
		if (n == cap) {
			size_t ncap = cap * 2 > MAX_FILE + 1 ? MAX_FILE + 1 : cap * 2;
			char *t = arena_alloc(ncap + 1);
			memcpy(t, text, n);
			text = t;
			cap = ncap;
		}
		size_t want = cap - n < READ_CHUNK ? cap - n : READ_CHUNK;
		size_t got = fread(text + n, 1, want, f);
		n += got;
		if (n > MAX_FILE) {
			fclose(f);
			Source *src = arena_alloc(sizeof *src);
			*src = (Source){escape_path(path), "", 0};
			fatal_at((Loc){src, 1, 1}, "file larger than %u bytes", MAX_FILE);
		}
		if (got < want)
			break;
	}
	int err = ferror(f) ? errno : 0;
	fclose(f);
	if (err)
		fatal_at((Loc){0}, "cannot read '%s': %s", escape_path(path), strerror(err));
	text[n] = 0;
	*len = n;
	return text;
}

Model *read_model(const char *path, Bake *bake, int nbake)
{
	size_t len;
	char *text = read_text(path, &len);
	return read_model_text(path, text, len, bake, nbake);
}

Node *read_expression(const char *what, const char *text, const char *const *names,
                      const int *syms, int n, int *tsym)
{
	Model *m = arena_alloc(sizeof *m);
	m->src = (Source){escape_path(what), text, strlen(text)};
	m->tsym = -1;
	Loc whole = {&m->src, 1, 1};
	Loc prev = ctx_enter(whole);
	Parser ps = {0};
	read_reset();
	ps.m = m;
	ps.text = "the expression";
	ps.is_keyword = is_keyword;
	ps.cur_body = -1;
	ps.tsym = tsym;
	rd_tokenize(&ps);
	if (rd_peek(&ps)->kind == TK_NL || rd_peek(&ps)->kind == TK_EOF)
		fatal_at(whole, "the expression is empty");
	for (int i = 0; i < n; i++) {
		Tok t = {TK_IDENT, names[i], (int)strlen(names[i]), whole};
		Name *nm = rd_declare(&ps, &t, N_PARAM, "symbol");
		nm->index = syms[i];
	}
	Node *e = rd_expr_at(&ps, NULL, 0);
	Tok *end = rd_peek(&ps);
	if (end->kind != TK_NL && end->kind != TK_EOF)
		fatal_at(end->loc, "expected the end of the expression but found %s", rd_describe(end));
	rd_next(&ps);
	if (rd_peek(&ps)->kind != TK_EOF)
		fatal_at(rd_peek(&ps)->loc, "an expression is one line");
	read_reset();
	ctx_leave(prev);
	return e;
}
