/*
 * gaitcmd.c: eomsim --gait and --sweep: the command, its progress, and the gait's and the
 * sweep's text, CSV, JSON and diagram.
 *
 * Requires: gaitcmd.h; gait.c (rt_gait_solve, rt_gait_sweep) and walkmap.c (rt_walkmap_*) of
 *   the library; json.h and csv.h (the one writer of each format), gnuplot.h (its strings and
 *   its pipe) and gnuplot on PATH for the diagram; POSIX 2008 (isatty, open_memstream).
 * Produces: gaitcmd_run: the map's accuracy set below the 1e-10 asked of the state, the gait
 *   (and with a second method the same gait found again and compared) or the sweep, in words
 *   on out and in the caller's files; with RK4 its own error estimated by the map at half the
 *   step, and a warning on stderr above 1e-8; the sweep's progress on stderr (a counter on a
 *   terminal, else a line per value and stage); errors as "eomsim: error: ..." on stderr.
 *   The writers: the text of a gait, its JSON (a gait's fields written by one function for
 *   --gait and for every point of a sweep; a number that is not finite as null), the sweep's
 *   two CSV tables and its JSON, and the diagram, a gnuplot script with the data inline.
 * Breaks: nothing.
 */
#include "gaitcmd.h"
#include "csv.h"
#include "gnuplot.h"
#include "json.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* ---- the writers ---- */

static void coord_name(char *buf, size_t size, const char *const *names, int nq, int i)
{
	if (names && nq > 0)
		snprintf(buf, size, "%s%s", names[i % nq], i >= nq ? "'" : "");
	else
		snprintf(buf, size, "x%d", i);
}

void gaitcmd_print(FILE *f, const RtGait *g, const char *const *names)
{
	int n = g->n, nq = n % 2 ? 0 : n / 2;
	char nm[96];
	fprintf(f, "period-one gait: %d Newton iterations, %d steps of the map\n", g->iterations,
	        g->map_evals);
	fprintf(f, "fixed point (just after the event):\n");
	for (int i = 0; i < n; i++) {
		coord_name(nm, sizeof nm, nq ? names : NULL, nq, i);
		fprintf(f, "  %-12s % .12f\n", nm, g->x[i]);
	}
	fprintf(f, "period       %.12g s\n", g->period);
	fprintf(f, "step length  %.12g m\n", g->step_length);
	fprintf(f, "eigenvalues of the step map on the section (%d):\n", g->neig);
	for (int i = 0; i < g->neig; i++)
		fprintf(f, "  % .10f %c %.10fi   |lambda| = %.10f\n", g->wr[i], g->wi[i] < 0 ? '-' : '+',
		        fabs(g->wi[i]), hypot(g->wr[i], g->wi[i]));
	fprintf(f, "stable: %s\n", g->stable ? "yes" : "no");
	fprintf(f, "|P(x) - x| = %.3g, last Newton step %.3g, Jacobian error <= %.3g, |DP f|/|f| = "
	        "%.3g\n", g->residual, g->last_step, g->jac_error, g->deflation);
}

/* The fields of a gait into object o, shared by --gait's object and each point of a sweep's:
 * "q", "qd", "period", "step_length", "eigenvalues" (on a line of its own when own_line),
 * "stable" (x: n, its halves q and qd; wr, wi: neig). */
static void json_gait_fields(JsonList *o, int n, const double *x, double period,
                             double step_length, int neig, const double *wr, const double *wi,
                             int stable, int own_line)
{
	FILE *f = o->f;
	int nq = n / 2;
	json_key(o, 0, "q");
	json_numbers(f, x, nq);
	json_key(o, 0, "qd");
	json_numbers(f, x + nq, n - nq);
	json_key(o, 0, "period");
	json_number(f, period);
	json_key(o, 0, "step_length");
	json_number(f, step_length);
	json_key(o, own_line, "eigenvalues");
	JsonList e;
	json_open(&e, f, '[', NULL);
	for (int i = 0; i < neig; i++) {
		double pair[2] = {wr[i], wi[i]};
		json_next(&e, 0);
		json_numbers(f, pair, 2);
	}
	json_close(&e);
	json_key(o, 0, "stable");
	json_bool(f, stable);
}

void gaitcmd_json(FILE *f, const RtGait *g, const char *model, const char *event)
{
	JsonList o;
	json_open(&o, f, '{', " ");
	json_key(&o, 0, "model");
	json_string(f, model);
	json_key(&o, 0, "event");
	json_string(f, event);
	json_gait_fields(&o, g->n, g->x, g->period, g->step_length, g->neig, g->wr, g->wi, g->stable,
	                 1);
	json_close(&o);
	fputc('\n', f);
}

void gaitcmd_sweep_table(FILE *f, const RtSweep *s, const char *param, const char *const *names)
{
	int n = s->n, nq = n % 2 ? 0 : n / 2;
	char nm[96];
	CsvRow r;
	csv_begin(&r, f);
	csv_text(&r, param);
	csv_text(&r, "found");
	for (int i = 0; i < n; i++) {
		coord_name(nm, sizeof nm, nq ? names : NULL, nq, i);
		if (nq && i >= nq)
			snprintf(nm + strlen(nm) - 1, sizeof nm - strlen(nm) + 1, "_d");
		csv_text(&r, nm);
	}
	csv_text(&r, "period");
	csv_text(&r, "step_length");
	csv_text(&r, "max_abs_eigenvalue");
	csv_text(&r, "stable");
	csv_end(&r);
	for (int k = 0; k < s->count; k++) {
		csv_begin(&r, f);
		csv_number(&r, s->value[k]);
		csv_int(&r, s->found[k]);
		if (!s->found[k]) {
			for (int i = 0; i < n + 4; i++)
				csv_empty(&r);
			csv_end(&r);
			continue;
		}
		for (int i = 0; i < n; i++)
			csv_number(&r, s->x[k * n + i]);
		double mx = 0;
		for (int i = 0; i < n - 1; i++)
			mx = fmax(mx, hypot(s->wr[k * n + i], s->wi[k * n + i]));
		csv_number(&r, s->period[k]);
		csv_number(&r, s->step_length[k]);
		csv_number(&r, mx);
		csv_int(&r, s->stable[k]);
		csv_end(&r);
	}
}

void gaitcmd_sweep_brute(FILE *f, const RtSweep *s, const char *param)
{
	CsvRow r;
	csv_begin(&r, f);
	csv_text(&r, param);
	csv_text(&r, "step");
	csv_text(&r, "period");
	csv_text(&r, "x0");
	csv_end(&r);
	for (int k = 0; k < s->count; k++)
		for (int c = 0; c < s->nbrute[k]; c++) {
			csv_begin(&r, f);
			csv_number(&r, s->value[k]);
			csv_int(&r, c + 1);
			csv_number(&r, s->brute[k * s->keep + c]);
			csv_number(&r, s->brute_x[k * s->keep + c]);
			csv_end(&r);
		}
}

void gaitcmd_sweep_json(FILE *f, const RtSweep *s, const char *model, const char *event,
                        const char *param)
{
	int n = s->n;
	JsonList o, pts, d, vals;
	json_open(&o, f, '{', " ");
	json_key(&o, 0, "model");
	json_string(f, model);
	json_key(&o, 0, "event");
	json_string(f, event);
	json_key(&o, 0, "parameter");
	json_string(f, param);
	json_key(&o, 1, "points");
	json_open(&pts, f, '[', "  ");
	for (int k = 0; k < s->count; k++) {
		JsonList pt;
		json_next(&pts, 1);
		json_open(&pt, f, '{', NULL);
		json_key(&pt, 0, "value");
		json_number(f, s->value[k]);
		json_key(&pt, 0, "found");
		json_bool(f, s->found[k]);
		if (s->found[k])
			json_gait_fields(&pt, n, s->x + k * n, s->period[k], s->step_length[k], n - 1,
			                 s->wr + k * n, s->wi + k * n, s->stable[k], 0);
		else {
			json_key(&pt, 0, "reason");
			json_string(f, s->why[k]);
		}
		json_close(&pt);
	}
	json_close(&pts);
	json_key(&o, 1, "diagram");
	json_open(&d, f, '{', NULL);
	json_key(&d, 0, "steps");
	json_int(f, s->steps);
	json_key(&d, 0, "recorded");
	json_int(f, s->keep);
	json_key(&d, 0, "values");
	json_open(&vals, f, '[', "  ");
	for (int k = 0; k < s->count; k++) {
		JsonList v;
		json_next(&vals, 1);
		json_open(&v, f, '{', NULL);
		json_key(&v, 0, "value");
		json_number(f, s->value[k]);
		json_key(&v, 0, "fell");
		if (s->fell[k]) {
			json_int(f, s->fell[k]);
			json_key(&v, 0, "reason");
			json_string(f, s->brute_why[k]);
			json_key(&v, 0, "stopped");
			json_bool(f, s->stopped[k]);
		} else
			fputs("null", f);
		json_key(&v, 0, "period");
		json_numbers(f, s->brute + k * s->keep, s->nbrute[k]);
		json_key(&v, 0, "x0");
		json_numbers(f, s->brute_x + k * s->keep, s->nbrute[k]);
		json_close(&v);
	}
	json_close(&vals);
	json_close(&d);
	json_close(&o);
	fputc('\n', f);
}

/* The continued gait's periods where stable (want 1) or not (0), a blank line at each gap. */
static int gait_block(FILE *g, const RtSweep *s, int want, const char *name)
{
	int rows = 0, prev = 0;
	fprintf(g, "$%s << EOD\n", name);
	for (int k = 0; k < s->count; k++) {
		int in = s->found[k] && s->stable[k] == want;
		if (in) {
			fprintf(g, "%.17g %.17g\n", s->value[k], s->period[k]);
			rows++;
		} else if (prev)
			fputc('\n', g);
		prev = in;
	}
	fputs("EOD\n", g);
	return rows;
}

/* The diagram's gnuplot script into g. */
static void sweep_script(FILE *g, const RtSweep *s, const char *param, const char *title,
                         const char *png)
{
	fputs("set terminal pngcairo size 1000,650 font ',10'\nset output ", g);
	gp_string(g, png);
	fputs("\nset termoption noenhanced\nset title ", g);
	gp_string(g, title);
	fputs("\nset xlabel ", g);
	gp_string(g, param);
	fputs("\nset ylabel 'step period (s)'\nset key below\nset grid\n", g);
	int nb = 0;
	fputs("$brute << EOD\n", g);
	for (int k = 0; k < s->count; k++)
		for (int c = 0; c < s->nbrute[k]; c++, nb++)
			fprintf(g, "%.17g %.17g\n", s->value[k], s->brute[k * s->keep + c]);
	fputs("EOD\n", g);
	int ns = gait_block(g, s, 1, "stable"), nu = gait_block(g, s, 0, "unstable");
	const char *sep = "plot ";
	if (nb) {
		fprintf(g, "%s$brute using 1:2 with points pt 7 ps 0.35 lc rgb '#1f4e99' title "
		        "'the last %d of %d steps'", sep, s->keep, s->steps);
		sep = ", ";
	}
	if (ns) {
		fprintf(g, "%s$stable using 1:2 with lines lw 2 lc rgb '#c0392b' title "
		        "'period-one gait, stable'", sep);
		sep = ", ";
	}
	if (nu) {
		fprintf(g, "%s$unstable using 1:2 with lines lw 1.5 dt 2 lc rgb '#c0392b' title "
		        "'period-one gait, unstable'", sep);
		sep = ", ";
	}
	if (!nb && !ns && !nu)
		fputs("set label 1 'no gait and no step at any value' at graph 0.5, 0.5 center\n"
		      "set xrange [0:1]\nset yrange [0:1]\nplot NaN notitle", g);
	fputc('\n', g);
}

int gaitcmd_sweep_png(const RtSweep *s, const char *param, const char *title, const char *png,
                      char *err, size_t errsize)
{
	char *text = NULL;
	size_t len = 0;
	FILE *g = open_memstream(&text, &len);
	if (!g) {
		snprintf(err, errsize, "out of memory");
		return -1;
	}
	sweep_script(g, s, param, title, png);
	return gp_run_stream(g, &text, &len, "the bifurcation diagram", err, errsize);
}

/* ---- the progress of a sweep, on stderr ---- */

typedef struct {
	int mode;               /* 1: a line per value and stage, 2: a counter */
	const char *name;       /* the parameter's */
} Progress;

static void progress(const RtSweepProgress *e, void *ctx)
{
	const Progress *p = ctx;
	const RtSweep *s = e->s;
	int k = e->k;
	switch (e->stage) {
	case RT_SWEEP_GAIT_START:
		if (p->mode == 2)
			fprintf(stderr, "\rsweep: gait %d/%d", k + 1, s->count);
		break;
	case RT_SWEEP_GAIT_DONE:
		if (p->mode == 1 && s->found[k])
			fprintf(stderr, "sweep: gait at %s = %.10g (%d/%d): found, %s, %d map evaluations, "
			        "%.3g s\n", p->name, s->value[k], k + 1, s->count,
			        s->stable[k] ? "stable" : "unstable", e->gait->map_evals, e->gait->cpu);
		else if (p->mode == 1)
			fprintf(stderr, "sweep: gait at %s = %.10g (%d/%d): lost after %d map evaluations, "
			        "%.3g s: %s\n", p->name, s->value[k], k + 1, s->count, e->gait->map_evals,
			        e->gait->cpu, s->why[k]);
		break;
	case RT_SWEEP_BRUTE_DONE:
		if (p->mode == 2)
			fprintf(stderr, "\rsweep: brute force %d/%d", e->done, s->count);
		else if (!s->fell[k])
			fprintf(stderr, "sweep: brute force at %s = %.10g (%d/%d): %d steps\n", p->name,
			        s->value[k], e->done, s->count, s->steps);
		else
			fprintf(stderr, "sweep: brute force at %s = %.10g (%d/%d): %s at step %d: %s\n",
			        p->name, s->value[k], e->done, s->count,
			        s->stopped[k] ? "stopped" : "fell", s->fell[k], s->brute_why[k]);
		break;
	case RT_SWEEP_END:
		if (p->mode == 2)
			fputc('\n', stderr);
		break;
	}
	fflush(stderr);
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
	double px[2 * RT_GAIT_MAX_N], out[4], d = -1;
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
int gaitcmd_run(FILE *out, const RtModel *m, int method, const double *p, const double *u,
                const double *q0, const double *qd0, const RtOptions *opt, const GaitCommand *c)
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
	Progress pr = {c->progress >= 0 ? c->progress : isatty(STDERR_FILENO) ? 2 : 1,
	               c->sweep_param >= 0 ? m->p_names[c->sweep_param] : "the parameter"};
	so.progress = pr.mode ? progress : NULL;
	so.progress_ctx = &pr;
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
				gaitcmd_print(out, &g, m->q_names);
				if (rk4)
					rk4_report(out, 0, o.step, rk4_err);
			}
			if (c->json)
				gaitcmd_json(c->json, &g, m->name, evs[ev].name);
			if (c->other >= 0 && c->other != method)
				rc = compare_methods(out, &g, m, method, c->other, ev, p, u, &o, x0,
				                     &so.newton);
		}
		rt_gait_free(&g);
	} else {
		const char *pn = pr.name;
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
				gaitcmd_sweep_json(c->json, &s, m->name, evs[ev].name, pn);
			if (c->table)
				gaitcmd_sweep_table(c->table, &s, pn, m->q_names);
			if (c->brute)
				gaitcmd_sweep_brute(c->brute, &s, pn);
			char err[256], title[256];
			snprintf(title, sizeof title, "%s: the last %d of %d steps' periods over %s",
			         m->name, s.keep, s.steps, pn);
			if (c->png && gaitcmd_sweep_png(&s, pn, title, c->png, err, sizeof err))
				rc = gait_error("--sweep: %s%s", err, "");
		}
		rt_sweep_free(&s);
	}
	free(x0);
	rt_walkmap_free(&map);
	return rc;
}
