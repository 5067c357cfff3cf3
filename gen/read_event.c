/*
 * read_event.c: the model's ground and events: the `ground`, `event`, `impact` and `set`
 * statements, each read by the function under its grammar rule (read.c's table `words`
 * dispatches them), and the events completed once the file is read.
 *
 * Requires: read.h (the parser, its tokens and expressions).  Produces: Model.ground and
 * Model.events (guard, direction, condition, impact point and options, relabelling), with
 * FILE:LINE:COL errors (a restitution that is a constant outside [0, 1] among them, rational or
 * not).  Breaks: nothing.
 */
#include "read.h"

#include <float.h>
#include <math.h>
#include <string.h>

/* ground = "ground" expr "," expr NEWLINE       the normal (nx, ny) of the ground line through
 * the origin, of parameters only; at most once, (0, 1) when absent */
void rd_ground_line(Parser *ps, Tok *t)
{
	Model *m = ps->m;
	if (m->ground[0])
		fatal_at(t->loc, "ground given twice (the first is at line %d)", m->ground_loc.line);
	Loc at[3];
	int nc = ps->dim == 3 ? 3 : 2;
	const char *form = nc == 3 ? "'nx, ny, nz'" : "'nx, ny'";
	for (int k = 0; k < nc; k++) {
		if (k) {
			Tok *c = rd_peek(ps);
			if (!rd_is_punct(c, ','))
				fatal_at(c->loc, "ground takes its normal %s but found %s", form, rd_describe(c));
			rd_next(ps);
		}
		m->ground[k] = rd_expr_at(ps, &at[k], 0);
		rd_restrict_to(ps, m->ground[k], at[k], CONSTANT_IN_MOTION, "the ground's normal",
		            "the ground is fixed: its normal may use parameters only");
	}
	if (rd_is_punct(rd_peek(ps), ','))
		fatal_at(rd_peek(ps)->loc, "ground takes its normal %s, not more", form);
	if (ex_is_zero(canon(m->ground[0])) && ex_is_zero(canon(m->ground[1])) &&
	    (nc == 2 || ex_is_zero(canon(m->ground[2]))))
		fatal_at(at[0], "the ground's normal is zero");
	m->ground_loc = at[0];
	rd_expect_eol(ps);
}

/* event = "event" IDENT "when" expr ("falling" | "rising") [ "if" expr (">" | "<") "0" ] NEWLINE
 *         { impact | set }
 * The guard is a function of coordinates and parameters, the condition of velocities too
 * (dot() allowed); dot() is read in every expression of an event, so that a velocity where
 * none may be is refused by name. */
void rd_event_line(Parser *ps, Tok *t)
{
	(void)t;
	Model *m = ps->m;
	Tok *et = rd_next(ps);
	if (et->kind != TK_IDENT)
		fatal_at(et->loc, "expected an event name but found %s", rd_describe(et));
	for (int i = 0; i < m->nevents; i++)
		if (strlen(m->events[i].name) == (size_t)et->len &&
		    !memcmp(m->events[i].name, et->s, (size_t)et->len))
			fatal_at(et->loc, "event '%s' is already declared at line %d", m->events[i].name,
			         m->events[i].loc.line);
	rd_check_identifier(ps, et, "event");
	m->events = rd_grow(m->events, m->nevents, &ps->cape, 4, sizeof *m->events);
	Event *ev = &m->events[m->nevents];
	memset(ev, 0, sizeof *ev);
	ev->name = arena_strndup(et->s, (size_t)et->len);
	ev->loc = et->loc;
	ev->point = -1;
	Tok *w = rd_next(ps);
	if (!rd_is_word(w, "when"))
		fatal_at(w->loc, "expected 'when' after the event's name but found %s", rd_describe(w));
	Loc gl;
	ev->guard = rd_expr_at(ps, &gl, 1);    /* dot() read, to be refused by name */
	ev->guard_loc = gl;
	Str what = {0};
	str_printf(&what, "the guard of event '%s'", ev->name);
	rd_restrict_to(ps, ev->guard, gl, 1u << SYM_QD | 1u << SYM_U, what.buf,
	            "a guard is a function of coordinates and parameters");
	Tok *d = rd_next(ps);
	if (rd_is_word(d, "falling"))
		ev->direction = -1;
	else if (rd_is_word(d, "rising"))
		ev->direction = 1;
	else
		fatal_at(d->loc, "expected 'falling' or 'rising' after the guard but found %s",
		         rd_describe(d));
	if (rd_is_word(rd_peek(ps), "if")) {
		rd_next(ps);
		Loc cl;
		ev->cond = rd_expr_at(ps, &cl, 1);
		Str cw = {0};
		str_printf(&cw, "the condition of event '%s'", ev->name);
		rd_restrict_to(ps, ev->cond, cl, 1u << SYM_U, cw.buf,
		            "a condition is a function of coordinates, velocities and parameters");
		Tok *op = rd_next(ps);
		if (!rd_is_punct(op, '>') && !rd_is_punct(op, '<'))
			fatal_at(op->loc, "expected '> 0' or '< 0' after the condition but found %s",
			         rd_describe(op));
		ev->cond_sign = op->s[0] == '>' ? 1 : -1;
		Tok *z = rd_next(ps);
		if (z->kind != TK_NUM || !ex_is_zero(rd_number(z)))
			fatal_at(z->loc, "a condition compares with 0 ('EXPR > 0' or 'EXPR < 0'), not with "
			         "%s", rd_describe(z));
	}
	rd_expect_eol(ps);
	ps->cur_event = m->nevents++;
}

/* The point an impact names: a named point, or a body's centre of mass.  Bodies are numbered
 * after every named point once the file is read (as the runtime's point list has them): until
 * then a body's index is kept as -2 - body. */
static int impact_point(Parser *ps, Tok *pt)
{
	if (pt->kind != TK_IDENT)
		fatal_at(pt->loc, "expected a point or body name but found %s", rd_describe(pt));
	Name *n = rd_lookup(ps, pt->s, pt->len);
	if (!n)
		rd_unknown(ps, pt, "point", N_POINT);
	if (n->kind == N_POINT)
		return n->index;
	if (n->kind == N_BODY)
		return -2 - n->index;
	fatal_at(pt->loc, "'%s' is not a point or a body", n->name);
}

/* A restitution that is a constant (after folding and --bake) lies in [0, 1]: above 1 the impact
 * creates energy, below 0 the constrained velocity keeps its sign (the point goes on into the
 * ground).  A rational is compared exactly; any other constant (pi, sqrt(2), log(10)) by its
 * value in double, beyond rounding.  One of parameters or coordinates has its value only at run
 * time: the generated reset checks it (event.c). */
static void restitution_in_range(Node *e, Loc at)
{
	static const char *const why[2] = {
		"below 0 the point's constrained velocity would keep its sign (into the ground)",
		"above 1 the impact would create energy"};
	Node *c = canon(e);
	if (c->kind == EX_NUM) {
		if (c->num.num >= 0 && c->num.num <= c->num.den)
			return;
		Str v = {0};
		if (c->num.den == 1)
			str_printf(&v, "%lld", (long long)c->num.num);
		else
			str_printf(&v, "%lld/%lld", (long long)c->num.num, (long long)c->num.den);
		fatal_at(at, "the restitution is %s, outside [0, 1]: %s", v.buf, why[c->num.num > 0]);
	}
	double v;
	if (!ex_constant(c, &v))
		return;
	if (!isfinite(v))
		fatal_at(at, "the restitution is not a finite number (%g)", v);
	if (v < -4 * DBL_EPSILON || v > 1 + 4 * DBL_EPSILON)
		fatal_at(at, "the restitution is %.15g, outside [0, 1]: %s", v, why[v > 0]);
}

/* impact = "impact" IDENT { "release" | "normal" expr "," expr | "restitution" expr } NEWLINE
 * at most once per event; the normal and the restitution are functions of q and p */
void rd_impact_line(Parser *ps, Tok *t)
{
	Event *ev = &ps->m->events[ps->cur_event];
	if (ev->point != -1)
		fatal_at(t->loc, "event '%s' has a second impact (the first is at line %d)", ev->name,
		         ev->impact_loc.line);
	ev->impact_loc = t->loc;
	ev->point = impact_point(ps, rd_next(ps));
	const char *may = "the normal and the restitution are functions of coordinates and "
	                  "parameters";
	while (rd_peek(ps)->kind == TK_IDENT) {
		Tok *k = rd_next(ps);
		Loc at;
		if (rd_is_word(k, "release")) {
			if (ev->release)
				fatal_at(k->loc, "'release' given twice");
			ev->release = 1;
		} else if (rd_is_word(k, "normal")) {
			if (ev->nx)
				fatal_at(k->loc, "'normal' given twice");
			ev->nx = rd_expr_at(ps, &at, 1);
			rd_restrict_to(ps, ev->nx, at, 1u << SYM_QD | 1u << SYM_U, "the impact's normal", may);
			if (!rd_is_punct(rd_peek(ps), ','))
				fatal_at(rd_peek(ps)->loc, "normal takes two components 'nx, ny' but found %s",
				         rd_describe(rd_peek(ps)));
			rd_next(ps);
			ev->ny = rd_expr_at(ps, &at, 1);
			rd_restrict_to(ps, ev->ny, at, 1u << SYM_QD | 1u << SYM_U, "the impact's normal", may);
			if (ps->dim == 3) {
				if (!rd_is_punct(rd_peek(ps), ','))
					fatal_at(rd_peek(ps)->loc, "normal takes three components 'nx, ny, nz' in a "
					         "3-D model but found %s", rd_describe(rd_peek(ps)));
				rd_next(ps);
				ev->nz = rd_expr_at(ps, &at, 1);
				rd_restrict_to(ps, ev->nz, at, 1u << SYM_QD | 1u << SYM_U, "the impact's normal",
				               may);
			} else if (rd_is_punct(rd_peek(ps), ',')) {
				fatal_at(rd_peek(ps)->loc, "normal takes two components 'nx, ny' in a planar "
				         "model, not more");
			}
			if (ex_is_zero(canon(ev->nx)) && ex_is_zero(canon(ev->ny)) &&
			    (!ev->nz || ex_is_zero(canon(ev->nz))))
				fatal_at(at, "the impact's normal is zero");
		} else if (rd_is_word(k, "restitution")) {
			if (ev->rest)
				fatal_at(k->loc, "'restitution' given twice");
			ev->rest = rd_expr_at(ps, &at, 1);
			rd_restrict_to(ps, ev->rest, at, 1u << SYM_QD | 1u << SYM_U, "the restitution", may);
			restitution_in_range(ev->rest, at);
		} else {
			fatal_at(k->loc, "expected 'release', 'normal' or 'restitution' but found %s",
			         rd_describe(k));
		}
	}
	if (ev->release && (ev->nx || ev->rest))
		fatal_at(t->loc, "a released impact stops its point, which becomes the new origin: it "
		         "takes no 'normal' and no 'restitution'");
	rd_expect_eol(ps);
}

/* set = "set" IDENT "=" expr { "," IDENT "=" expr } NEWLINE      repeatable; IDENT a
 * coordinate, named once per event; every right-hand side is of the coordinates before the
 * event (all are evaluated before any is assigned) */
void rd_set_line(Parser *ps, Tok *t)
{
	Model *m = ps->m;
	Event *ev = &m->events[ps->cur_event];
	if (!ev->set) {
		ev->set = arena_alloc(sizeof *ev->set * (size_t)m->nq);
		ev->set_at = arena_alloc(sizeof *ev->set_at * (size_t)m->nq);
		ev->set_n = m->nq;
		ev->set_loc = t->loc;
	}
	for (;;) {
		Tok *ct = rd_next(ps);
		int i = rd_coordinate(ps, ct);
		if (ev->set[i])
			fatal_at(ct->loc, "event '%s' sets '%s' twice", ev->name, ex_sym_info(m->q[i].sym)->name);
		rd_expect(ps, '=');
		Loc at;
		Node *v = rd_expr_at(ps, &at, 1);
		Str what = {0};
		str_printf(&what, "the new value of '%s'", ex_sym_info(m->q[i].sym)->name);
		rd_restrict_to(ps, v, at, 1u << SYM_QD | 1u << SYM_U, what.buf,
		            "new coordinates are functions of the old coordinates and parameters (the "
		            "velocities follow through the Jacobian)");
		rd_no_sign(ps, v, at, what.buf);
		ev->set[i] = v;
		ev->set_at[i] = at;
		if (!rd_is_punct(rd_peek(ps), ','))
			break;
		rd_next(ps);
	}
	rd_expect_eol(ps);
}

/* The templates' names of an event's functions: NAME_METHOD_event_E and these after it. */
static const char *const event_suffixes[] = {"guard", "enabled", "set", "terms"};

/* Bodies as impact points take their place after the named points; set lines are completed
 * with the coordinates declared after them; an event named after another's function is
 * refused; events and constraints together are refused (an impact would have to switch
 * constraints on and off). */
void rd_finish_events(Model *m)
{
	for (int i = 0; i < m->nevents; i++) {
		Event *ev = &m->events[i];
		if (ev->point <= -2)
			ev->point = m->npoints + (-2 - ev->point);
		if (ev->point >= 0 && !ev->rest)
			ev->rest = ex_int(0);
		/* coordinates declared after the event keep their value */
		if (ev->set && ev->set_n < m->nq) {
			Node **set = arena_alloc(sizeof *set * (size_t)m->nq);
			memcpy(set, ev->set, sizeof *set * (size_t)ev->set_n);
			ev->set = set;
			Loc *at = arena_alloc(sizeof *at * (size_t)m->nq);
			memcpy(at, ev->set_at, sizeof *at * (size_t)ev->set_n);
			ev->set_at = at;
			ev->set_n = m->nq;
		}
	}
	/* event E_guard would be named as E's guard function, and so on */
	for (int i = 0; i < m->nevents; i++)
		for (int j = 0; j < m->nevents; j++) {
			const char *a = m->events[i].name, *b = m->events[j].name;
			size_t la = strlen(a);
			if (i == j || strncmp(a, b, la) || b[la] != '_')
				continue;
			for (size_t k = 0; k < sizeof event_suffixes / sizeof *event_suffixes; k++)
				if (!strcmp(b + la + 1, event_suffixes[k]))
					fatal_at(m->events[j].loc, "event '%s' would have the name of event '%s''s "
					         "%s function (%s_METHOD_event_%s_%s): choose another name", b, a,
					         event_suffixes[k], m->name, a, event_suffixes[k]);
		}
	if (m->nevents && m->ncons)
		fatal_at(m->events[0].loc, "events with constraints are not supported: model '%s' has "
		         "the constraint '%s'", m->name, m->cons[0].name);
	if (!m->ground[0]) {
		m->ground[0] = ex_int(0);
		m->ground[1] = ex_int(m->dim != 3);
		if (m->dim == 3)
			m->ground[2] = ex_int(1);
	}
}
