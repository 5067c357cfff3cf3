/*
 * walkmap.c: the step-to-step map of a model with events.
 *
 * Requires: gait.h, eom.h; sim.c (rt_sim_init, rt_sim_free), rhs.c (rt_rhs) and walk.c
 *   (rt_sim_advance_events, the integration that stops at events and applies their resets).
 * Produces: rt_walkmap_init/free, an RtGaitMap on one event of the model: P(x) integrates from
 *   x = (q, qd) at t = 0 until that event fires (other events fire and pass), and returns the
 *   state after its reset, the time, and the origin's displacement (sim.origin after minus
 *   before: x, y, z); f(x) = (qd, qdd) by rt_rhs.  Every evaluation is a simulation of its own (its
 *   CVODE memory made and freed in the call), so a clone only copies p and u: the sweep's
 *   threads share nothing.  Nothing is printed (the command eomsim --gait and --sweep run is
 *   the program's: runtime/eomsim/gaitcmd.c).
 * Breaks: nothing.  A step longer than RtWalkMap.t_max (30 s, or the options' step_time:
 *   --step-time), or any error of the integration (a fall), is the map failing with the
 *   simulation's message; an integration stopped at the map's cpu_deadline (passed to the
 *   integrator as RtOptions.cpu_deadline) is the map giving up (-2).
 */
#include "gait.h"

#include <math.h>
#include <stdio.h>         /* snprintf */
#include <stdlib.h>
#include <string.h>

#define WALK_T_MAX 30.0         /* s: a step that takes longer is not a step */
#define WALK_MAX_OTHER 10000    /* other events within one step before it is refused */

static int walk_step(RtGaitMap *map, const double *x, double *px, double *out)
{
	RtWalkMap *w = map->ctx;
	const RtModel *m = w->model;
	int nq = m->nq, rc = -1, others = 0;
	RtSim sim;
	RtOptions o = w->opt;
	o.cpu_deadline = map->cpu_deadline;
	if (rt_sim_init(&sim, m, w->method, w->p, w->u, x, x + nq, &o)) {
		snprintf(map->error, sizeof map->error, "%.500s", sim.error);
		rt_sim_free(&sim);
		return -1;
	}
	double o0 = sim.origin[0], o1 = sim.origin[1], o2 = sim.origin[2];
	const char *ev = m->methods[w->method].events[w->event].name;
	for (;;) {
		RtHit hit;
		int r = rt_sim_advance_events(&sim, w->t_max, &hit);
		if (r < 0) {
			snprintf(map->error, sizeof map->error, "%.500s", sim.error);
			if (o.cpu_deadline > 0 && rt_thread_cpu() >= o.cpu_deadline) {
				rc = -2;    /* stopped, not fallen */
				snprintf(map->error, sizeof map->error, "its integration stopped %.6g s into "
				         "the step", sim.t);
			}
			break;
		}
		if (r == 0) {
			snprintf(map->error, sizeof map->error,
			         "no %.100s event within %g s of the step's start (the step time "
			         "limit, --step-time)", ev, w->t_max);
			break;
		}
		if (hit.event == w->event) {
			memcpy(px, sim.x, sizeof *px * (size_t)(2 * nq));
			out[0] = sim.t;
			out[1] = sim.origin[0] - o0;
			out[2] = sim.origin[1] - o1;
			out[3] = sim.origin[2] - o2;
			rc = 0;
			break;
		}
		if (++others > WALK_MAX_OTHER) {
			snprintf(map->error, sizeof map->error,
			         "%d other events and no %.100s within one step", WALK_MAX_OTHER, ev);
			break;
		}
	}
	rt_sim_free(&sim);
	return rc;
}

static int walk_flow(RtGaitMap *map, const double *x, double *f)
{
	RtWalkMap *w = map->ctx;
	const RtModel *m = w->model;
	RtSim sim;
	int r = rt_sim_init(&sim, m, w->method, w->p, w->u, x, x + m->nq, &w->opt);
	if (!r && (r = rt_rhs(&sim, 0, x, f)) > 0)
		rt_describe_state(&sim, 0, x, "the accelerations are not finite");
	if (r)
		snprintf(map->error, sizeof map->error, "%.500s", sim.error);
	rt_sim_free(&sim);
	return r ? -1 : 0;
}

static void walk_param(RtGaitMap *map, double v)
{
	RtWalkMap *w = map->ctx;
	if (w->sweep_param >= 0)
		w->p[w->sweep_param] = v;
}

/* The copies: the struct, p (np) and u (nu, one more for the time), in one allocation. */
static RtWalkMap *walk_copy(const RtWalkMap *src, const RtModel *m, const double *p,
                            const double *u)
{
	size_t np = (size_t)m->np, nu = (size_t)m->nu + 1;
	RtWalkMap *w = calloc(1, sizeof *w + sizeof(double) * (np + nu + 2));
	if (!w)
		return NULL;
	if (src)
		*w = *src;
	w->p = (double *)(void *)(w + 1);
	w->u = w->p + np + 1;
	if (p && np)
		memcpy(w->p, p, sizeof(double) * np);
	if (u && m->nu)
		memcpy(w->u, u, sizeof(double) * (size_t)m->nu);
	return w;
}

static void walk_release(RtGaitMap *map)
{
	free(map->ctx);
	map->ctx = NULL;
}

static int walk_clone(const RtGaitMap *src, RtGaitMap *dst)
{
	const RtWalkMap *w = src->ctx;
	*dst = *src;
	dst->ctx = walk_copy(w, w->model, w->p, w->u);
	if (!dst->ctx) {
		snprintf(dst->error, sizeof dst->error, "out of memory");
		return -1;
	}
	return 0;
}

int rt_walkmap_init(RtGaitMap *map, RtWalkMap *proto, const RtModel *m, int method, int event,
                    const double *p, const double *u, const RtOptions *opt)
{
	memset(map, 0, sizeof *map);
	if (event < 0 || event >= m->nevents || !m->methods[method].events) {
		snprintf(map->error, sizeof map->error, "model '%s' has no event %d", m->name, event);
		return -1;
	}
	RtWalkMap *w = walk_copy(NULL, m, p, u);
	if (!w) {
		snprintf(map->error, sizeof map->error, "out of memory");
		return -1;
	}
	w->model = m;
	w->method = method;
	w->event = event;
	w->opt = *opt;
	w->t_max = proto && proto->t_max > 0 ? proto->t_max
	           : opt->step_time > 0        ? opt->step_time
	                                       : WALK_T_MAX;
	w->opt.step_time = w->t_max;     /* walk.c's limit per step is the map's */
	w->sweep_param = proto ? proto->sweep_param : -1;
	map->n = 2 * m->nq;
	map->step = walk_step;
	map->flow = walk_flow;
	map->set_param = w->sweep_param >= 0 ? walk_param : NULL;
	map->clone = walk_clone;
	map->release = walk_release;
	/* the integrator's local tolerances, with a margin for the global error */
	map->accuracy = 10 * fmax(opt->rtol, opt->atol);
	map->ctx = w;
	return 0;
}

void rt_walkmap_free(RtGaitMap *map)
{
	walk_release(map);
}
