/*
 * walk.c: events, impacts and steps: the integration of a model with events, stopping at each.
 *
 * Requires: eom.h; the integrator's root finding (RtIntegratorOps.roots: cvode.c's, rk4.c's); the
 *   model's events (RtMethod.events, RtModel.nevents), its ground, its bodies' positions and
 *   its points.
 * Produces: rt_sim_advance_events, rt_sim_restart; the walk's state is made by the first of
 *   them (sim->walk, freed by rt_sim_free through sim->walk_free, so that sim.c, below, knows
 *   nothing of it).  The root functions are the events' guards, then every body's height
 *   above the ground (its centre of mass dotted with the ground's normal: positions are
 *   relative to the origin, which is on the ground), falling: a body reaching the ground is a
 *   fall (in 3-D the ground is the plane through the origin, its normal of three
 *   components).  A guard's zero where its condition does not hold is integrated past.  At an
 *   event: the reset (the impact and the relabelling) into buffers of its own, the origin moved
 *   to the impact's point (at the state before the reset; x, y and in 3-D z) when the event
 *   releases it, the integrator restarted at the new state; what the reset did to V and T summed in
 *   sim->v_offset and sim->impact_work.  A step (the time from the start or the last event)
 *   longer than opt.step_time is a fall too.
 *   At an event, a restitution of the coordinates outside [0, 1] or a relabelling that is not
 *   invertible stops the run, naming the event, with the time and state (one of parameters is
 *   refused before the run, by sim.c).
 * Breaks: nothing of the model; a constrained model with events is refused (not supported).
 */
#include "eom.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
	const RtRootOps *ops;
	RtRoots roots;
	int *direction;         /* the guards' directions, then -1 for every body */
	int dim;                /* rt_model_dim: 2, or 3 (x, y, z) */
	double normal[3];       /* the ground's (dim of them) */
	double *xy;             /* the bodies' positions (dim * nbodies), the points' (dim * npoints) */
	double *pts;
	double *x_before, *q_out, *qd_out;
	double impulse[3];
	double t_last;          /* the start, or the latest event */
	int last;               /* the latest event, -1 before the first (or after a restart) */
	/* per body: 1 + the first event whose impact's point is its centre of mass (RtModel's points: the named
	 * ones, then the bodies'), a ball that bounces: its reaching the ground
	 * is that event, not a fall */
	int *impacts;
	long quick;             /* events in a row each within RT_ZENO_DT of the one before */
} Walk;

/* The height above the ground of body b: its position dotted with the normal. */
static double height(const Walk *w, int b)
{
	const double *r = w->xy + w->dim * b;
	double h = r[0] * w->normal[0] + r[1] * w->normal[1];
	return w->dim == 3 ? h + r[2] * w->normal[2] : h;
}

/* The root of body b's fall: its height, or for a body that is an impact's point (which sits
 * on the ground, to rounding, just after its impact) its height plus more than rounding, so
 * that it falls only when it goes through the ground because its impact did not happen. */
static double fall_root(const Walk *w, int b)
{
	double h = height(w, b);
	if (!w->impacts[b])
		return h;
	const double *r = w->xy + w->dim * b;
	return h + 1e-9 * (1 + fabs(r[0]) + fabs(r[1]) + (w->dim == 3 ? fabs(r[2]) : 0));
}

static int walk_g(RtSim *sim, double t, const double *x, double *out)
{
	const RtModel *m = sim->model;
	const RtEvent *ev = sim->method->events;
	Walk *w = sim->walk;
	(void)t;
	for (int i = 0; i < m->nevents; i++)
		out[i] = ev[i].guard(x, sim->p);
	m->positions(x, sim->p, w->xy);
	for (int b = 0; b < m->nbodies; b++)
		out[m->nevents + b] = fall_root(w, b);
	return 0;
}

/* The rate of event i's guard along the motion at x: a central difference along qd (the
 * guard is of q alone), in the q_out buffer. */
static double guard_rate(RtSim *sim, int i, const double *x)
{
	const RtModel *m = sim->model;
	Walk *w = sim->walk;
	int nq = m->nq;
	double v = 0, qmax = 0;
	for (int j = 0; j < nq; j++) {
		v = fmax(v, fabs(x[nq + j]));
		qmax = fmax(qmax, fabs(x[j]));
	}
	/* each coordinate moves by about 1e-6 of its scale: a time step h that rounds to nothing,
	 * or is not finite (qd subnormal), leaves no motion to see */
	double h = 1e-6 * (1 + qmax) / v, g[2];
	if (!(v > 0) || !isfinite(h))
		return 0;
	for (int k = 0; k < 2; k++) {
		for (int j = 0; j < nq; j++)
			w->q_out[j] = x[j] + (k ? -h : h) * x[nq + j];
		g[k] = sim->method->events[i].guard(w->q_out, sim->p);
	}
	return (g[0] - g[1]) / (2 * h);
}

/* Whether a root of function i stops the integration: a body's fall always; an event when its
 * condition holds and its guard really moves in its direction there (at the rest of a bouncing
 * ball, rounding makes roots of a guard that does not move). */
static int walk_stops(RtSim *sim, int i, double t, const double *x)
{
	const RtModel *m = sim->model;
	const RtEvent *ev = sim->method->events;
	(void)t;
	if (i >= m->nevents)
		return 1;
	if (ev[i].enabled && !ev[i].enabled(x, x + m->nq, sim->p))
		return 0;
	return guard_rate(sim, i, x) * ev[i].direction > 0;
}

static void walk_free(RtSim *sim);

static int walk_setup(RtSim *sim)
{
	const RtModel *m = sim->model;
	if (rt_nmultipliers(m)) {
		snprintf(sim->error, sizeof sim->error,
		         "model %s has events and constraints: events are not supported with "
		         "constraints", m->name);
		return -1;
	}
	Walk *w = calloc(1, sizeof *w);
	if (!w) {
		snprintf(sim->error, sizeof sim->error, "out of memory");
		return -1;
	}
	sim->walk = w;
	sim->walk_free = walk_free;
	int nr = m->nevents + m->nbodies, nq = m->nq, dim = w->dim = rt_model_dim(m);
	w->direction = calloc((size_t)nr + 1, sizeof *w->direction);
	w->xy = calloc((size_t)dim * ((size_t)m->nbodies + (size_t)m->npoints) + 4 * (size_t)nq + 1,
	               sizeof *w->xy);
	w->impacts = calloc((size_t)m->nbodies + 1, sizeof *w->impacts);
	if (!w->direction || !w->xy || !w->impacts) {
		snprintf(sim->error, sizeof sim->error, "out of memory");
		return -1;
	}
	w->pts = w->xy + dim * m->nbodies;
	w->x_before = w->pts + dim * m->npoints;
	w->q_out = w->x_before + 2 * nq;
	w->qd_out = w->q_out + nq;
	for (int i = 0; i < m->nevents; i++)
		w->direction[i] = sim->method->events[i].direction;
	for (int b = 0; b < m->nbodies; b++)
		w->direction[m->nevents + b] = -1;
	for (int i = 0; i < m->nevents; i++) {
		int b = sim->method->events[i].point - (m->npoints - m->nbodies);
		if (b >= 0 && b < m->nbodies && !w->impacts[b])
			w->impacts[b] = i + 1;
	}
	w->normal[0] = 0;
	w->normal[1] = dim == 3 ? 0 : 1;
	w->normal[2] = dim == 3 ? 1 : 0;
	if (m->ground)
		m->ground(sim->p, w->normal);
	double len = hypot(hypot(w->normal[0], w->normal[1]), w->normal[2]);
	if (!(len > 0) || !isfinite(len)) {
		snprintf(sim->error, sizeof sim->error,
		         "the ground's normal of model %s has no direction at these parameters (zero, "
		         "or not finite)", m->name);
		return -1;
	}
	for (int c = 0; c < dim; c++)
		w->normal[c] /= len;
	w->roots = (RtRoots){nr, w->direction, walk_g, walk_stops};
	w->t_last = sim->t;
	w->last = -1;
	if (!(w->ops = sim->ops->roots)) {
		snprintf(sim->error, sizeof sim->error, "the integrator %s cannot find events",
		         sim->ops->name);
		return -1;
	}
	return w->ops->init(sim, &w->roots);
}

/* The walk's state, whole or not at all (a failed setup leaves sim->walk NULL, so that a later
 * call starts again). */
static int walk_init(RtSim *sim)
{
	if (walk_setup(sim) == 0)
		return 0;
	walk_free(sim);
	return -1;
}

static void walk_free(RtSim *sim)
{
	Walk *w = sim->walk;
	if (!w)
		return;
	free(w->direction);
	free(w->xy);
	free(w->impacts);
	free(w);
	sim->walk = NULL;
}

enum { BELOW, REACHED };       /* how a body fell: below the ground already, or reaching it */

/* The ground as the messages name it: the line through the origin with normal (NX, NY), or
 * the plane with (NX, NY, NZ). */
static void ground_text(const Walk *w, char *buf, size_t size)
{
	if (w->dim == 3)
		snprintf(buf, size, "the plane through the origin with normal (%g, %g, %g)",
		         w->normal[0], w->normal[1], w->normal[2]);
	else
		snprintf(buf, size, "the line through the origin with normal (%g, %g)", w->normal[0],
		         w->normal[1]);
}

/* A fall: sim->error says which body and where, with the state. */
static int fell(RtSim *sim, int body, int how)
{
	char msg[480], ground[128];
	Walk *w = sim->walk;
	const char *name = sim->model->body_names[body];
	ground_text(w, ground, sizeof ground);
	if (how == BELOW && w->last >= 0)
		snprintf(msg, sizeof msg, "body %s's centre of mass is below the ground after event "
		         "%s's reset: the reset puts it there (the ground: %s)", name,
		         sim->method->events[w->last].name, ground);
	else if (how == BELOW)
		snprintf(msg, sizeof msg, "body %s's centre of mass is below the ground before the run "
		         "goes on (the ground: %s, the model's %s): start it above the ground, or give "
		         "the model the ground it moves on", name, ground, w->dim == 3 ?
		         "`ground NX, NY, NZ`, 0, 0, 1 without one" : "`ground NX, NY`, 0, 1 without one");
	else if (w->impacts[body])
		snprintf(msg, sizeof msg, "body %s went through the ground where event %s's impact "
		         "should stop it: the impact did not fire there (its guard, condition or "
		         "direction), or the impacts accumulate faster than they can be found (Zeno, "
		         "as a bouncing ball comes to rest)",
		         sim->model->body_names[body], sim->method->events[w->impacts[body] - 1].name);
	else
		snprintf(msg, sizeof msg, "the walker fell: body %s's centre of mass reached the ground",
		         name);
	rt_describe_state(sim, sim->t, sim->x, msg);
	return -1;
}

int rt_sim_advance_events(RtSim *sim, double tout, RtHit *hit)
{
	const RtModel *m = sim->model;
	if (!m->nevents || !sim->method->events)
		return rt_sim_advance(sim, tout);
	if (!sim->walk && walk_init(sim))
		return -1;
	Walk *w = sim->walk;
	int nq = m->nq, n = sim->n;
	/* below the ground already (at the start, or placed there by hand) */
	m->positions(sim->x, sim->p, w->xy);
	for (int b = 0; b < m->nbodies; b++)
		if (fall_root(w, b) < 0)
			return fell(sim, b, BELOW);
	double step_time = sim->opt.step_time > 0 ? sim->opt.step_time : RT_STEP_TIME;
	double cap = w->t_last + step_time, target = tout < cap ? tout : cap;
	int which = -1;
	int r = target > sim->t ? w->ops->advance(sim, target, &which) : 0;
	sim->ops->stats(sim);
	for (int i = 0; i < n && r >= 0; i++)
		if (!isfinite(sim->x[i])) {
			rt_describe_state(sim, sim->t, sim->x, "the state is not finite");
			r = -1;
		}
	if (r < 0)
		return -1;
	if (r == 0) {
		if (target < tout) {
			char msg[256];
			snprintf(msg, sizeof msg,
			         "the walker fell: no event within %g s of t = %g (the step time limit, "
			         "--step-time)", step_time, w->t_last);
			rt_describe_state(sim, sim->t, sim->x, msg);
			return -1;
		}
		return 0;
	}
	if (which >= m->nevents)
		return fell(sim, which - m->nevents, REACHED);
	const RtEvent *ev = &sim->method->events[which];
	memcpy(w->x_before, sim->x, sizeof(double) * (size_t)n);
	*hit = (RtHit){which, sim->t, {0, 0, 0}, {sim->origin[0], sim->origin[1], sim->origin[2]},
	               w->x_before};
	w->impulse[0] = w->impulse[1] = w->impulse[2] = 0;
	memcpy(w->q_out, sim->x, sizeof(double) * (size_t)nq);    /* no reset: the state stays */
	memcpy(w->qd_out, sim->x + nq, sizeof(double) * (size_t)nq);
	int rr = ev->reset ? ev->reset(sim->x, sim->x + nq, sim->p, w->q_out, w->qd_out, w->impulse)
	                   : 0;
	if (rr) {
		char msg[256];
		if (rr == RT_RESET_RESTITUTION || rr == RT_RESET_RESTITUTION_Q)
			snprintf(msg, sizeof msg, "the restitution of event %s is %.15g here, outside "
			         "[0, 1]", ev->name, w->impulse[0]);
		else if (rr == RT_RESET_SINGULAR_SET)
			snprintf(msg, sizeof msg, "the relabelling of event %s (its set line) is not "
			         "invertible here: its Jacobian's determinant, scaled to the sizes of the "
			         "coordinates and their new values, is %.3g, so the velocities cannot follow "
			         "it", ev->name, w->impulse[0]);
		else
			snprintf(msg, sizeof msg, "the impact of event %s is singular (its KKT system)",
			         ev->name);
		rt_describe_state(sim, sim->t, sim->x, msg);
		return -1;
	}
	for (int c = 0; c < ev->nimpulse && c < 3; c++)
		hit->impulse[c] = w->impulse[c];
	if (ev->release && m->points && ev->point >= 0 && ev->point < m->npoints) {
		m->points(w->x_before, sim->p, w->pts);
		for (int c = 0; c < w->dim; c++)
			sim->origin[c] += w->pts[w->dim * ev->point + c];
	}
	memcpy(sim->x, w->q_out, sizeof(double) * (size_t)nq);
	memcpy(sim->x + nq, w->qd_out, sizeof(double) * (size_t)nq);
	for (int i = 0; i < n; i++)
		if (!isfinite(sim->x[i])) {
			char msg[256];
			snprintf(msg, sizeof msg, "the reset of event %s is not finite", ev->name);
			rt_describe_state(sim, sim->t, sim->x, msg);
			return -1;
		}
	if (m->energy) {
		double before[2], after[2];
		m->energy(w->x_before, w->x_before + nq, sim->p, before);
		m->energy(sim->x, sim->x + nq, sim->p, after);
		sim->v_offset += before[1] - after[1];
		sim->impact_work += after[0] - before[0];
	}
	sim->stats.events++;
	w->quick = sim->t - w->t_last < RT_ZENO_DT ? w->quick + 1 : 0;
	if (w->quick >= RT_ZENO_EVENTS) {
		char msg[256];
		snprintf(msg, sizeof msg, "the events chatter: %d in a row, each within %g s of the "
		         "one before (event %s last; impacts that do not separate, as a bouncing ball "
		         "comes to rest)", RT_ZENO_EVENTS, RT_ZENO_DT, ev->name);
		rt_describe_state(sim, sim->t, sim->x, msg);
		return -1;
	}
	w->t_last = sim->t;
	w->last = which;
	if (w->ops->restart(sim))
		return -1;
	return 1;
}

int rt_sim_restart(RtSim *sim)
{
	Walk *w = sim->walk;
	const RtRootOps *ops = w ? w->ops : sim->ops ? sim->ops->roots : NULL;
	if (!ops) {
		snprintf(sim->error, sizeof sim->error, "the integrator %s cannot be restarted",
		         sim->ops ? sim->ops->name : "(none)");
		return -1;
	}
	if (w) {
		w->t_last = sim->t;
		w->last = -1;
	}
	return ops->restart(sim);
}
