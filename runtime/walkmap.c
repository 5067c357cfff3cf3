/*
 * walkmap.c: the step-to-step map of a model with events, and the command eomsim --gait and
 * --sweep run.
 *
 * Requires: gait.h, eom.h; sim.c (rt_sim_init, rt_sim_free), rhs.c (rt_rhs) and walk.c
 *   (rt_sim_advance_events, the integration that stops at events and applies their resets).
 * Produces: rt_walkmap_init/free, an RtGaitMap on one event of the model: P(x) integrates from
 *   x = (q, qd) at t = 0 until that event fires (other events fire and pass), and returns the
 *   state after its reset, the time, and the origin's displacement (sim.origin after minus
 *   before); f(x) = (qd, qdd) by rt_rhs.  Every evaluation is a simulation of its own (its
 *   CVODE memory made and freed in the call), so a clone only copies p and u: the sweep's
 *   threads share nothing.  rt_gait_command: the gait, or the sweep, in words and files (the
 *   JSON of either, the sweep's CSV tables and PNG).
 * Breaks: nothing.  A step longer than RtWalkMap.t_max (30 s, or the options' step_time:
 *   --step-time), or any error of the integration (a fall), is the map failing with the
 *   simulation's message; an integration stopped at the map's cpu_deadline (passed to the
 *   integrator as RtOptions.cpu_deadline) is the map giving up (-2).
 */
#include "gait.h"

#include <math.h>
#include <stdio.h>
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
	double o0 = sim.origin[0], o1 = sim.origin[1];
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

/* ---- the command ---- */

/* RK4's own error at the gait x found with it: |P(x) - x| for the map at half the step
 * (Newton made it 0 at the step itself), or -1 if that map fails: (I - DP) times the move of
 * the gait from step h to h/2, of the order of the gait's distance to the true flow's. */
static double rk4_error(const double *x, const RtModel *m, int method, int ev, const double *p,
                        const double *u, const RtOptions *opt)
{
	RtOptions half = *opt;
	half.step = opt->step / 2;
	RtGaitMap map;
	memset(&map, 0, sizeof map);
	int n = 2 * m->nq;
	double px[2 * RT_GAIT_MAX_N], out[3], d = -1;
	if (n <= 2 * RT_GAIT_MAX_N && !rt_walkmap_init(&map, NULL, m, method, ev, p, u, &half) &&
	    !map.step(&map, x, px, out)) {
		d = 0;
		for (int i = 0; i < n && d >= 0; i++) {
			double e = fabs(px[i] - x[i]);
			d = e > d ? e : e <= d ? d : -1;      /* NaN: not known */
		}
	}
	rt_walkmap_free(&map);
	return d;
}

/* rk4_error's estimate err (-1: not known) of the gait, or of the sweep's gaits at most, in
 * words on out, and a warning on stderr above 1e-8. */
static void rk4_report(FILE *out, int sweep, double step, double err)
{
	if (err >= 0)
		fprintf(out, "RK4 at step %g: the map at half the step moves the %s by %.3g%s\n", step,
		        sweep ? "gaits" : "gait", err, sweep ? " at most" : "");
	else
		fprintf(out, "RK4 at step %g: the map at half the step fails %s, so its error is not "
		        "known\n", step, sweep ? "at a gait" : "here");
	if (err > 1e-8)
		fprintf(stderr, "eomsim: warning: %s with RK4 at step %g finds the %s of the "
		        "discretized flow: at half the step the map moves %s by %.3g (use a smaller "
		        "--step, or CVODE)\n", sweep ? "--sweep" : "--gait", step,
		        sweep ? "gaits" : "gait", sweep ? "them" : "it", err);
}

static int gait_error(const char *fmt, const char *a, const char *b)
{
	fprintf(stderr, "eomsim: error: ");
	fprintf(stderr, fmt, a, b);
	fputc('\n', stderr);
	return 1;
}

static const char *const method_names[RT_NMETHODS] = {"lagrange", "tmt"};

/* The gait g of one method found again by the other from x0, and the two compared on out:
 * the largest difference in the state, the period's, and the eigenvalues' (each of g's to the
 * nearest of the other's).  0, or 1 when the other finds none. */
static int compare_methods(FILE *out, const RtGait *g, const RtModel *m, int method, int other,
                           int ev, const double *p, const double *u, const RtOptions *o,
                           const double *x0, const RtGaitOptions *go)
{
	RtGaitMap map;
	RtGait h;
	memset(&h, 0, sizeof h);
	if (rt_walkmap_init(&map, NULL, m, other, ev, p, u, o))
		return gait_error("--gait (%s): %s", method_names[other], map.error);
	int rc = 0;
	if (rt_gait_solve(&h, &map, x0, go)) {
		rc = gait_error("--gait (%s): %s", method_names[other], h.error);
	} else if (out) {
		double dx = 0, de = 0;
		for (int i = 0; i < g->n; i++)
			dx = fmax(dx, fabs(g->x[i] - h.x[i]));
		for (int i = 0; i < g->neig; i++) {
			double near = INFINITY;
			for (int k = 0; k < h.neig; k++)
				near = fmin(near, hypot(g->wr[i] - h.wr[k], g->wi[i] - h.wi[k]));
			de = fmax(de, near);
		}
		fprintf(out, "%s-%s difference at the gait: state %.3g, period %.3g, eigenvalues "
		        "%.3g\n", method == RT_LAGRANGE ? "Lagrange" : "TMT",
		        other == RT_LAGRANGE ? "Lagrange" : "TMT", dx, fabs(g->period - h.period), de);
	}
	rt_gait_free(&h);
	rt_walkmap_free(&map);
	return rc;
}

int rt_gait_command(FILE *out, const RtModel *m, int method, const double *p, const double *u,
                    const double *q0, const double *qd0, const RtOptions *opt,
                    const RtGaitCommand *c)
{
	if (m->nevents < 1 || !m->methods[method].events)
		return gait_error("model '%s' has no events: --gait needs one (event NAME when ...)%s",
		                  m->name, "");
	const RtEvent *evs = m->methods[method].events;
	int ev = 0;
	if (c->event) {
		for (ev = 0; ev < m->nevents && strcmp(evs[ev].name, c->event); ev++)
			;
		if (ev == m->nevents)
			return gait_error("model '%s' has no event '%s'", m->name, c->event);
	}
	if (c->sweep_param >= m->np)
		return gait_error("model '%s': no parameter to sweep%s", m->name, "");

	/* the map's accuracy must be below the 1e-10 asked of the state */
	RtOptions o = *opt;
	o.rtol = fmin(o.rtol > 0 ? o.rtol : 1e-12, 1e-12);
	o.atol = fmin(o.atol > 0 ? o.atol : 1e-14, 1e-14);
	RtWalkMap proto;
	memset(&proto, 0, sizeof proto);
	proto.sweep_param = c->sweep_param;
	RtGaitMap map;
	if (rt_walkmap_init(&map, &proto, m, method, ev, p, u, &o))
		return gait_error("%s%s", map.error, "");
	int n = map.n, nq = m->nq, rc = 0;
	double *x0 = malloc(sizeof *x0 * (size_t)n);
	if (!x0) {
		rt_walkmap_free(&map);
		return gait_error("out of memory%s%s", "", "");
	}
	memcpy(x0, q0, sizeof *x0 * (size_t)nq);
	memcpy(x0 + nq, qd0, sizeof *x0 * (size_t)nq);

	RtSweepOptions so;
	rt_sweep_defaults(&so);
	if (c->so)
		so = *c->so;
	so.name = c->sweep_param >= 0 ? m->p_names[c->sweep_param] : NULL;
	if (c->sweep_param < 0) {
		RtGait g;
		if (rt_gait_solve(&g, &map, x0, &so.newton)) {
			rc = gait_error("--gait: %s%s", g.error, "");
		} else {
			int rk4 = o.integrator == RT_RK4;
			double rk4_err = rk4 ? rk4_error(g.x, m, method, ev, p, u, &o) : 0;
			if (out) {
				fprintf(out, "model %s (%s), event %s\n", m->name, method_names[method],
				        evs[ev].name);
				rt_gait_print(out, &g, m->q_names);
				if (rk4)
					rk4_report(out, 0, o.step, rk4_err);
			}
			if (c->json)
				rt_gait_json(c->json, &g, m->name, evs[ev].name);
			if (c->other >= 0 && c->other != method)
				rc = compare_methods(out, &g, m, method, c->other, ev, p, u, &o, x0,
				                     &so.newton);
		}
		rt_gait_free(&g);
	} else {
		const char *pn = so.name;
		RtSweep s;
		if (rt_gait_sweep(&s, &map, x0, &so)) {
			rc = gait_error("--sweep: %s%s", s.error, "");
		} else {
			if (out)
				fprintf(out, "model %s (%s), event %s, %d values of %s on %d threads\n",
				        m->name, method_names[method], evs[ev].name, s.count, pn, s.threads);
			if (out)
				fprintf(out, "%14s  %-7s %14s %14s %12s\n", pn, "gait", "period", "step length",
				        "max |lambda|");
			int lost = 0;
			for (int k = 0; k < s.count; k++) {
				if (!s.found[k]) {
					if (out)
						fprintf(out, "%14.8g  lost: %s\n", s.value[k], s.why[k]);
					if (!lost && out)
						fprintf(stderr, "eomsim: the gait is lost at %s = %g: %s\n", pn,
						        s.value[k], s.why[k]);
					lost = 1;
					continue;
				}
				double mx = 0;
				for (int i = 0; i < n - 1; i++)
					mx = fmax(mx, hypot(s.wr[k * n + i], s.wi[k * n + i]));
				if (out)
					fprintf(out, "%14.8g  %-7s %14.10f %14.10f %12.8f\n", s.value[k],
					        s.stable[k] ? "stable" : "unstable", s.period[k],
					        s.step_length[k], mx);
				lost = 0;
			}
			int found = 0;
			for (int k = 0; k < s.count; k++)
				found += s.found[k] != 0;
			/* with RK4, its own error at the worst of the gaits found */
			int rk4 = o.integrator == RT_RK4;
			double *pk = rk4 ? malloc(sizeof *pk * (size_t)m->np) : NULL;
			double worst = rk4 && !pk ? -1 : 0;
			for (int k = 0; pk && k < s.count; k++) {
				if (!s.found[k])
					continue;
				memcpy(pk, p, sizeof *pk * (size_t)m->np);
				pk[c->sweep_param] = s.value[k];
				double e = rk4_error(s.x + (size_t)k * (size_t)n, m, method, ev, pk, u, &o);
				worst = e < 0 || worst < 0 ? -1 : fmax(worst, e);
			}
			free(pk);
			if (rk4 && out)
				rk4_report(out, 1, o.step, worst);
			for (int k = 0; k < s.count && out; k++)
				if (s.stopped[k])
					fprintf(out, "brute force at %s = %.8g stopped at step %d: %s\n", pn,
					        s.value[k], s.fell[k], s.brute_why[k]);
			if (!found)
				rc = gait_error("--sweep: the gait was found at none of the values of %s%s",
				                pn, "");
			if (c->json)
				rt_sweep_json(c->json, &s, m->name, evs[ev].name, pn);
			if (c->table)
				rt_sweep_table_csv(c->table, &s, pn, m->q_names);
			if (c->brute)
				rt_sweep_brute_csv(c->brute, &s, pn);
			char err[256], title[256];
			snprintf(title, sizeof title, "%s: the last %d of %d steps' periods over %s",
			         m->name, s.keep, s.steps, pn);
			if (c->png && rt_sweep_png(&s, pn, title, c->png, err, sizeof err))
				rc = gait_error("--sweep: %s%s", err, "");
		}
		rt_sweep_free(&s);
	}
	free(x0);
	rt_walkmap_free(&map);
	return rc;
}
