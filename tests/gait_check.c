/*
 * gait_check.c: the gait search of runtime/gait.c on step maps whose answers are known in
 * closed form, independent of the program.
 *
 * Requires: runtime/gait.h, libeomrt.a (gait.o only: no model, no integrator), LAPACK,
 *   pthreads; the program's writers of the JSON, the CSV and the diagram
 *   (runtime/eomsim/gaitcmd.c, json.c, csv.c, gnuplot.c, compiled in); gnuplot for the PNG
 *   case (skipped in the count when missing: the case still checks the CSV).  argv[1]: a
 *   scratch folder for the JSON and the diagram.
 * Produces: the cases of tests/check.h:
 *   - the rimless wheel (spoke half-angle a, slope gamma, a point mass at the hub, massless
 *     spokes).  Between impacts the stance spoke at angle theta from the vertical is an
 *     inverted pendulum, theta'' = (g/l) sin theta, so theta'^2/2 + (g/l) cos theta is kept;
 *     a step starts at theta = gamma - a and ends when the next spoke touches, at theta =
 *     gamma + a, where theta'^2 = w^2 + 2 (g/l) (cos(gamma - a) - cos(gamma + a)) = w^2 + 4
 *     (g/l) sin a sin gamma.  The impact conserves the angular momentum about the new contact
 *     point: l w+ = l cos(2a) w- (the hub's velocity, normal to the old spoke, has the
 *     component cos 2a normal to the new one).  So w+_{n+1} = cos 2a sqrt(w+_n^2 + 4 (g/l)
 *     sin a sin gamma); its fixed point w* = cot 2a sqrt(4 (g/l) sin a sin gamma), and its
 *     derivative there cos 2a (w* / w-*) = cos^2 2a.  Wrapped as the map of x = (theta, w) from
 *     anywhere on the orbit, P(theta, w) = (gamma - a, cos 2a sqrt(w^2 + 2 (g/l) (cos theta -
 *     cos(gamma + a)))), with the flow f = (w, (g/l) sin theta): DP f = 0, and the section's
 *     one eigenvalue is cos^2 2a;
 *   - an affine map x* + A (x - x*), A = S diag(0, [[0.3, -0.6], [0.6, 0.3]], 1.5) S^-1 with
 *     the flow direction S e1: section eigenvalues 1.5 and 0.3 +/- 0.6i, unstable;
 *   - the logistic map y -> r y (1 - y) wrapped the same way: y* = 1 - 1/r, eigenvalue 2 - r,
 *     and past r = 3 the period-two orbit ((r + 1) +/- sqrt((r - 3)(r + 1))) / 2r, which the
 *     sweep's brute force must find;
 *   - the simplest walker (Garcia et al. 1998) by its own equations: the printed gait of
 *     tests/published_gait.txt, and the eigenvalues against the exact ones of the variational
 *     equations with the saltation at the heel strike (computed here, at two RK4 steps);
 *   - starts 20 % off, maps that fail (at the start, during the search), a map without a
 *     fixed point, the JSON read back exactly, the sweep's progress told to its callback (every
 *     stage of every value once, the brute forces counted 1 to N, the end last), and the sweep
 *     on threads against the same sweep on one.
 */
#include "check.h"
#include "gait.h"
#include "gaitcmd.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *scratch = ".";

/* ---- the rimless wheel ---- */

typedef struct {
	double a, gamma, gl, l;
	int fail_after;         /* > 0: every evaluation past this many fails (a fall) */
	int evals;
} Wheel;

static double wheel_w2(const Wheel *w, double theta, double omega, double phi)
{
	return omega * omega + 2 * w->gl * (cos(theta) - cos(phi));
}

static int wheel_step(RtGaitMap *m, const double *x, double *px, double *out)
{
	Wheel *w = m->ctx;
	double end = w->gamma + w->a;
	w->evals++;
	if (w->fail_after > 0 && w->evals > w->fail_after) {
		snprintf(m->error, sizeof m->error, "the wheel fell (evaluation %d)", w->evals);
		return -1;
	}
	/* it must pass the vertical (theta = 0) with w > 0, and reach the next spoke */
	if (!(x[1] > 0) || (x[0] < 0 && !(wheel_w2(w, x[0], x[1], 0) > 0)) || !(x[0] < end)) {
		snprintf(m->error, sizeof m->error, "the wheel rocks back");
		return -1;
	}
	double wm = sqrt(wheel_w2(w, x[0], x[1], end));
	px[0] = w->gamma - w->a;
	px[1] = cos(2 * w->a) * wm;
	/* the period: the integral of dphi / w(phi) from theta to the end, Simpson */
	int N = 400;
	double h = (end - x[0]) / N, s = 0;
	for (int i = 0; i <= N; i++) {
		double c = i == 0 || i == N ? 1 : i % 2 ? 4 : 2;
		s += c / sqrt(wheel_w2(w, x[0], x[1], x[0] + i * h));
	}
	out[0] = s * h / 3;
	double len = 2 * w->l * sin(w->a);
	out[1] = len * cos(w->gamma);
	out[2] = -len * sin(w->gamma);
	return 0;
}

static int wheel_flow(RtGaitMap *m, const double *x, double *f)
{
	Wheel *w = m->ctx;
	f[0] = x[1];
	f[1] = w->gl * sin(x[0]);
	return 0;
}

static void wheel_param(RtGaitMap *m, double v)
{
	((Wheel *)m->ctx)->gamma = v;
}

/* each thread its own wheel */
static int wheel_clone(const RtGaitMap *src, RtGaitMap *dst)
{
	*dst = *src;
	Wheel *w = malloc(sizeof *w);
	if (!w) {
		snprintf(dst->error, sizeof dst->error, "out of memory");
		return -1;
	}
	*w = *(const Wheel *)src->ctx;
	dst->ctx = w;
	return 0;
}

static void wheel_release(RtGaitMap *m)
{
	free(m->ctx);
	m->ctx = NULL;
}

static RtGaitMap wheel_map(Wheel *w)
{
	RtGaitMap m;
	memset(&m, 0, sizeof m);
	m.n = 2;
	m.step = wheel_step;
	m.flow = wheel_flow;
	m.set_param = wheel_param;
	m.clone = wheel_clone;
	m.release = wheel_release;
	m.accuracy = 1e-15;
	m.ctx = w;
	return m;
}

static Wheel wheel(double gamma)
{
	Wheel w = {0.3, gamma, 9.81, 1.0, 0, 0};
	return w;
}

static double wheel_omega(const Wheel *w)
{
	return sqrt(4 * w->gl * sin(w->a) * sin(w->gamma)) / tan(2 * w->a);
}

static void rimless_wheel(void)
{
	Wheel w = wheel(0.1);
	RtGaitMap m = wheel_map(&w);
	double ws = wheel_omega(&w), lam = cos(2 * w.a) * cos(2 * w.a);
	double x0[2] = {w.gamma - w.a, 0.9 * ws};
	RtGait g;
	int rc = rt_gait_solve(&g, &m, x0, NULL);
	EXPECT(rc == 0, "no gait: %s", g.error);
	if (rc == 0) {
		EXPECT(fabs(g.x[0] - (w.gamma - w.a)) <= 1e-12, "theta* %.17g", g.x[0]);
		EXPECT(fabs(g.x[1] - ws) <= 1e-10, "omega* %.17g, closed form %.17g", g.x[1], ws);
		EXPECT(g.neig == 1 && fabs(g.wr[0] - lam) <= 1e-10 && g.wi[0] == 0,
		       "eigenvalue %.17g, closed form cos^2 2a = %.17g", g.wr[0], lam);
		EXPECT(g.stable, "stable");
		EXPECT(fabs(g.step_length - 2 * sin(w.a)) <= 1e-14, "step length %.17g",
		       g.step_length);
		EXPECT(g.deflation <= 1e-8, "|DP f|/|f| = %g", g.deflation);
		EXPECT(g.period > 0 && g.period < 1, "period %g", g.period);
		fprintf(stderr, "  rimless wheel: omega* %.3g off, eigenvalue %.3g off, %d iterations, "
		        "|DP f|/|f| %.2g\n", fabs(g.x[1] - ws), fabs(g.wr[0] - lam), g.iterations,
		        g.deflation);
	}
	rt_gait_free(&g);
}

/* 20 % off in both states */
static void rough_start(void)
{
	Wheel w = wheel(0.1);
	RtGaitMap m = wheel_map(&w);
	double ws = wheel_omega(&w);
	double starts[2][2] = {{1.2 * (w.gamma - w.a), 1.2 * ws}, {0.8 * (w.gamma - w.a), 0.8 * ws}};
	for (int k = 0; k < 2; k++) {
		RtGait g;
		int rc = rt_gait_solve(&g, &m, starts[k], NULL);
		EXPECT(rc == 0, "start %d: %s", k, g.error);
		if (rc == 0)
			EXPECT(fabs(g.x[1] - ws) <= 1e-10 && fabs(g.x[0] - (w.gamma - w.a)) <= 1e-10,
			       "start %d: (%.17g, %.17g)", k, g.x[0], g.x[1]);
		rt_gait_free(&g);
	}
}

/* ---- the affine map ---- */

typedef struct {
	double A[16], xs[4], f[4];
} Affine;

static int affine_step(RtGaitMap *m, const double *x, double *px, double *out)
{
	Affine *a = m->ctx;
	for (int i = 0; i < 4; i++) {
		px[i] = a->xs[i];
		for (int k = 0; k < 4; k++)
			px[i] += a->A[i * 4 + k] * (x[k] - a->xs[k]);
	}
	out[0] = 0.75;
	out[1] = 0.3;
	out[2] = -0.4;
	return 0;
}

static int affine_flow(RtGaitMap *m, const double *x, double *f)
{
	(void)x;
	memcpy(f, ((Affine *)m->ctx)->f, sizeof(double) * 4);
	return 0;
}

/* A = S L S^-1, S = D U (D diagonal, U unit lower triangular): S^-1 = U^-1 D^-1 */
static void affine_build(Affine *a)
{
	static const double U[16] = {1, 0, 0, 0, 0.4, 1, 0, 0, -0.7, 0.2, 1, 0, 0.5, -1.1, 0.3, 1};
	static const double D[4] = {-1, 1.5, 0.8, 2};
	static const double L[16] = {0, 0, 0, 0, 0, 0.3, -0.6, 0, 0, 0.6, 0.3, 0, 0, 0, 0, 1.5};
	double S[16], Ui[16], Si[16], T[16];
	for (int i = 0; i < 16; i++)
		S[i] = D[i / 4] * U[i];
	/* U^-1 column by column, by forward substitution */
	for (int c = 0; c < 4; c++)
		for (int i = 0; i < 4; i++) {
			double s = i == c;
			for (int k = 0; k < i; k++)
				s -= U[i * 4 + k] * Ui[k * 4 + c];
			Ui[i * 4 + c] = s;
		}
	for (int i = 0; i < 16; i++)
		Si[i] = Ui[i] / D[i % 4];
	for (int i = 0; i < 4; i++)
		for (int k = 0; k < 4; k++) {
			T[i * 4 + k] = 0;
			for (int l = 0; l < 4; l++)
				T[i * 4 + k] += S[i * 4 + l] * L[l * 4 + k];
		}
	for (int i = 0; i < 4; i++)
		for (int k = 0; k < 4; k++) {
			a->A[i * 4 + k] = 0;
			for (int l = 0; l < 4; l++)
				a->A[i * 4 + k] += T[i * 4 + l] * Si[l * 4 + k];
		}
	for (int i = 0; i < 4; i++)
		a->f[i] = 3 * S[i * 4];         /* S e1, scaled: f's length does not matter */
	static const double xs[4] = {0.3, -0.2, 1.1, 0.5};
	memcpy(a->xs, xs, sizeof xs);
}

static RtGaitMap affine_map(Affine *a)
{
	RtGaitMap m;
	memset(&m, 0, sizeof m);
	m.n = 4;
	m.step = affine_step;
	m.flow = affine_flow;
	m.accuracy = 1e-15;
	m.ctx = a;
	return m;
}

static void affine(void)
{
	Affine a;
	affine_build(&a);
	RtGaitMap m = affine_map(&a);
	double x0[4];
	for (int i = 0; i < 4; i++)
		x0[i] = 1.2 * a.xs[i];
	RtGait g;
	int rc = rt_gait_solve(&g, &m, x0, NULL);
	EXPECT(rc == 0, "no gait: %s", g.error);
	if (rc == 0) {
		for (int i = 0; i < 4; i++)
			EXPECT(fabs(g.x[i] - a.xs[i]) <= 1e-12, "x%d %.17g", i, g.x[i]);
		EXPECT(g.neig == 3, "%d eigenvalues", g.neig);
		EXPECT(fabs(g.wr[0] - 1.5) <= 1e-10 && fabs(g.wi[0]) <= 1e-10, "first %.17g%+.17gi",
		       g.wr[0], g.wi[0]);
		EXPECT(fabs(g.wr[1] - 0.3) <= 1e-10 && fabs(g.wi[1] - 0.6) <= 1e-10,
		       "second %.17g%+.17gi", g.wr[1], g.wi[1]);
		EXPECT(fabs(g.wr[2] - 0.3) <= 1e-10 && fabs(g.wi[2] + 0.6) <= 1e-10,
		       "third %.17g%+.17gi", g.wr[2], g.wi[2]);
		EXPECT(!g.stable, "an eigenvalue 1.5 is not stable");
		EXPECT(fabs(g.period - 0.75) == 0 && fabs(g.step_length - 0.5) <= 1e-15,
		       "period %g, step length %.17g", g.period, g.step_length);
		EXPECT(g.deflation <= 1e-10, "|DP f|/|f| = %g", g.deflation);
	}
	/* the JSON, read back exactly */
	char path[1024];
	snprintf(path, sizeof path, "%s/affine.json", scratch);
	FILE *f = fopen(path, "w+");
	EXPECT(f != NULL, "cannot write %s", path);
	if (f && rc == 0) {
		gaitcmd_json(f, &g, "affine", "step");
		rewind(f);
		char buf[4096];
		size_t len = fread(buf, 1, sizeof buf - 1, f);
		buf[len] = 0;
		const char *head = "{\"model\": \"affine\", \"event\": \"step\", \"q\": [";
		EXPECT(!strncmp(buf, head, strlen(head)), "the JSON begins: %.60s", buf);
		char *p = buf + strlen(head), *end;
		for (int i = 0; i < 2; i++, p = end + 2)
			EXPECT((end = p, strtod(p, &end) == g.x[i]), "q[%d] does not read back", i);
		p = strstr(buf, "\"qd\": [");
		EXPECT(p && strtod(p + 7, &end) == g.x[2], "qd[0] does not read back");
		p = strstr(buf, "\"eigenvalues\": [[");
		EXPECT(p && strtod(p + 17, &end) == g.wr[0], "the first eigenvalue does not read back");
		EXPECT(strstr(buf, "\"period\": 0.75, \"step_length\": ") != NULL, "period: %s", buf);
		EXPECT(strstr(buf, "\"stable\": false}\n") != NULL, "stable: %s", buf);
	}
	if (f)
		fclose(f);
	rt_gait_free(&g);
}

/* ---- maps that fail, and one without a fixed point ---- */

static int parabola_step(RtGaitMap *m, const double *x, double *px, double *out)
{
	(void)m;
	px[0] = 0;
	px[1] = x[1] * x[1] + 1;        /* y = y^2 + 1 has no real root */
	out[0] = 1;
	out[1] = out[2] = 0;
	return 0;
}

static int unit_flow(RtGaitMap *m, const double *x, double *f)
{
	(void)m, (void)x;
	f[0] = 1;
	f[1] = 0;
	return 0;
}

static int finite_state(const RtGait *g)
{
	for (int i = 0; i < g->n; i++)
		if (!isfinite(g->x[i]))
			return 0;
	return 1;
}

static void failures_are_errors(void)
{
	RtGait g;
	/* no energy to pass the vertical: the map fails at once */
	Wheel w = wheel(0.1);
	RtGaitMap m = wheel_map(&w);
	double slow[2] = {w.gamma - w.a, 0.01};
	int rc = rt_gait_solve(&g, &m, slow, NULL);
	EXPECT(rc == -1 && strstr(g.error, "the map fails at the start: the wheel rocks back"),
	       "rc %d: %s", rc, g.error);
	rt_gait_free(&g);

	/* falls after the first Jacobian: during the search */
	w.fail_after = 12;
	double x0[2] = {w.gamma - w.a, 0.8 * wheel_omega(&w)};
	rc = rt_gait_solve(&g, &m, x0, NULL);
	EXPECT(rc == -1 && strstr(g.error, "the map fails during the search") &&
	       strstr(g.error, "the wheel fell"), "rc %d: %s", rc, g.error);
	EXPECT(finite_state(&g), "the state is not finite after a failure");
	rt_gait_free(&g);

	/* no fixed point at all */
	RtGaitMap p;
	memset(&p, 0, sizeof p);
	p.n = 2;
	p.step = parabola_step;
	p.flow = unit_flow;
	p.accuracy = 1e-15;
	double y0[2] = {0, 0.3};
	rc = rt_gait_solve(&g, &p, y0, NULL);
	EXPECT(rc == -1 && !strncmp(g.error, "no fixed point", 14), "rc %d: %s", rc, g.error);
	EXPECT(finite_state(&g), "the state is not finite after a failure");
	fprintf(stderr, "  no fixed point: %s\n", g.error);
	rt_gait_free(&g);

	/* iterations exhausted */
	RtGaitOptions o;
	rt_gait_defaults(&o);
	o.max_iter = 1;
	w.fail_after = 0;
	rc = rt_gait_solve(&g, &m, x0, &o);
	EXPECT(rc == -1 && strstr(g.error, "iterations exhausted (1)"), "rc %d: %s", rc, g.error);
	rt_gait_free(&g);

	/* a zero vector field: no eigenvalues, said */
	double J[4] = {0, 0, 0, 0.5}, f0[2] = {0, 0}, wr[1], wi[1], d;
	EXPECT(rt_gait_section_eigenvalues(2, J, f0, wr, wi, &d) == -1, "a zero field accepted");
}

/* ---- the logistic map ---- */

static int logistic_step(RtGaitMap *m, const double *x, double *px, double *out)
{
	double r = *(double *)m->ctx;
	if (!(x[1] > 0 && x[1] < 1)) {
		snprintf(m->error, sizeof m->error, "left [0, 1]");
		return -1;
	}
	px[0] = 0;
	px[1] = r * x[1] * (1 - x[1]);
	out[0] = px[1];
	out[1] = 1;
	out[2] = 0;
	return 0;
}

static void logistic_param(RtGaitMap *m, double v)
{
	*(double *)m->ctx = v;
}

static int logistic_clone(const RtGaitMap *src, RtGaitMap *dst)
{
	*dst = *src;
	double *r = malloc(sizeof *r);
	if (!r)
		return -1;
	*r = *(double *)src->ctx;
	dst->ctx = r;
	return 0;
}

/* What a sweep told its progress callback: per value, the stages seen (bits), and the order. */
typedef struct {
	int seen[64], starts, gaits, brutes, max_done, ends, after_end, bad_done, no_gait;
} Told;

static void count_progress(const RtSweepProgress *e, void *ctx)
{
	Told *t = ctx;
	if (t->ends)
		t->after_end++;
	int k = e->k;
	switch (e->stage) {
	case RT_SWEEP_GAIT_START:
		t->starts++;
		t->seen[k & 63] |= 1;
		t->bad_done += e->done != k;
		break;
	case RT_SWEEP_GAIT_DONE:
		t->gaits++;
		t->seen[k & 63] |= 2;
		t->bad_done += e->done != k + 1;
		t->no_gait += !e->gait;
		break;
	case RT_SWEEP_BRUTE_DONE:
		t->brutes++;
		t->seen[k & 63] |= 4;
		t->bad_done += e->done != t->brutes;   /* told one at a time, in the order counted */
		t->max_done = e->done > t->max_done ? e->done : t->max_done;
		break;
	case RT_SWEEP_END:
		t->ends++;
		t->bad_done += e->done != e->s->count;
		break;
	}
}

static void sweep_logistic(void)
{
	double r = 2.6;
	RtGaitMap m;
	memset(&m, 0, sizeof m);
	m.n = 2;
	m.step = logistic_step;
	m.flow = unit_flow;
	m.set_param = logistic_param;
	m.clone = logistic_clone;
	m.release = wheel_release;
	m.accuracy = 1e-15;
	m.ctx = &r;
	RtSweepOptions o;
	rt_sweep_defaults(&o);
	o.from = 2.6;
	o.to = 3.4;
	o.step = 0.05;
	o.steps = 2000;
	o.keep = 16;
	o.threads = 3;
	Told told;
	memset(&told, 0, sizeof told);
	o.progress = count_progress;
	o.progress_ctx = &told;
	double x0[2] = {0, 0.5};
	RtSweep s;
	int rc = rt_gait_sweep(&s, &m, x0, &o);
	EXPECT(rc == 0, "sweep: %s", s.error);
	EXPECT(s.count == 17, "%d values", s.count);
	int all = 1;
	for (int k = 0; k < 17; k++)
		all &= told.seen[k] == 7;
	EXPECT(all && told.starts == 17 && told.gaits == 17 && told.brutes == 17 &&
	       told.max_done == 17 && told.ends == 1 && !told.after_end && !told.bad_done &&
	       !told.no_gait, "progress: %d starts, %d gaits, %d brute forces (at most %d done), "
	       "%d ends, %d after the end, %d wrong counts, %d without the search",
	       told.starts, told.gaits, told.brutes, told.max_done, told.ends, told.after_end,
	       told.bad_done, told.no_gait);
	for (int k = 0; rc == 0 && k < s.count; k++) {
		double v = s.value[k], ys = 1 - 1 / v;
		EXPECT(s.found[k], "r = %g: lost: %s", v, s.why[k]);
		EXPECT(fabs(s.x[k * 2 + 1] - ys) <= 1e-10, "r = %g: y* %.17g", v, s.x[k * 2 + 1]);
		EXPECT(fabs(s.wr[k * 2] - (2 - v)) <= 1e-9, "r = %g: eigenvalue %.17g", v, s.wr[k * 2]);
		EXPECT(fabs(v - 3) < 1e-9 || s.stable[k] == (v < 3), "r = %g: stable %d", v,
		       s.stable[k]);
		EXPECT(s.nbrute[k] == 16 && !s.fell[k], "r = %g: %d recorded", v, s.nbrute[k]);
		/* the attractor: y* below 3; the period-two orbit above (away from 3, where the
		 * approach is slow) */
		double lo = ys, hi = ys;
		if (v > 3.1) {
			double d = sqrt((v - 3) * (v + 1));
			lo = (v + 1 - d) / (2 * v);
			hi = (v + 1 + d) / (2 * v);
		}
		for (int c = 0; c < s.nbrute[k] && (v < 2.95 || v > 3.1); c++) {
			double y = s.brute[k * s.keep + c];
			EXPECT(fmin(fabs(y - lo), fabs(y - hi)) <= 1e-8, "r = %g: brute force %.17g", v, y);
		}
	}
	if (rc == 0) {
		char path[1024], err[256];
		snprintf(path, sizeof path, "%s/logistic.csv", scratch);
		FILE *f = fopen(path, "w");
		EXPECT(f != NULL, "cannot write %s", path);
		if (f) {
			gaitcmd_sweep_brute(f, &s, "r");
			gaitcmd_sweep_table(f, &s, "r", NULL);
			fclose(f);
		}
		if (system("command -v gnuplot >/dev/null 2>&1") == 0) {
			snprintf(path, sizeof path, "%s/logistic.png", scratch);
			EXPECT(gaitcmd_sweep_png(&s, "r", "logistic map", path, err, sizeof err) == 0, "%s",
			       err);
			f = fopen(path, "rb");
			unsigned char sig[8] = {0};
			EXPECT(f && fread(sig, 1, 8, f) == 8 && sig[1] == 'P' && sig[2] == 'N',
			       "no PNG in %s", path);
			if (f)
				fclose(f);
		} else
			fprintf(stderr, "  gnuplot not installed: the diagram is not drawn\n");
	}
	rt_sweep_free(&s);
}

/* the same sweep on one thread and on four: the same numbers, bit for bit */
static void sweep_parallel(void)
{
	RtSweep s[2];
	int rc[2];
	for (int t = 0; t < 2; t++) {
		Wheel w = wheel(0.06);
		RtGaitMap m = wheel_map(&w);
		RtSweepOptions o;
		rt_sweep_defaults(&o);
		o.from = 0.06;
		o.to = 0.14;
		o.step = 0.01;
		o.steps = 40;
		o.keep = 8;
		o.threads = t ? 4 : 1;
		double x0[2] = {w.gamma - w.a, wheel_omega(&w)};
		rc[t] = rt_gait_sweep(&s[t], &m, x0, &o);
		EXPECT(rc[t] == 0, "sweep on %d threads: %s", o.threads, s[t].error);
	}
	if (rc[0] == 0 && rc[1] == 0) {
		int cnt = s[0].count, n = s[0].n, keep = s[0].keep;
		EXPECT(cnt == 9 && s[1].count == 9, "%d values", cnt);
		EXPECT(s[0].threads == 1 && s[1].threads == 4, "threads %d, %d", s[0].threads,
		       s[1].threads);
		EXPECT(!memcmp(s[0].brute, s[1].brute, sizeof(double) * (size_t)(cnt * keep)) &&
		       !memcmp(s[0].brute_x, s[1].brute_x, sizeof(double) * (size_t)(cnt * keep)) &&
		       !memcmp(s[0].nbrute, s[1].nbrute, sizeof(int) * (size_t)cnt) &&
		       !memcmp(s[0].x, s[1].x, sizeof(double) * (size_t)(cnt * n)),
		       "the threads change the numbers");
		for (int k = 0; k < cnt; k++) {
			Wheel w = wheel(s[0].value[k]);
			double ws = wheel_omega(&w), lam = cos(2 * w.a) * cos(2 * w.a);
			EXPECT(s[0].found[k] && fabs(s[0].x[k * n + 1] - ws) <= 1e-10 &&
			       fabs(s[0].wr[k * n] - lam) <= 1e-10, "gamma = %g: %.17g, %.17g (%s)",
			       s[0].value[k], s[0].x[k * n + 1], s[0].wr[k * n], s[0].why[k]);
			/* the brute force has converged to the stable gait: its period */
			EXPECT(fabs(s[0].brute[k * keep + keep - 1] - s[0].period[k]) <= 1e-8,
			       "gamma = %g: brute force %.17g, gait %.17g", s[0].value[k],
			       s[0].brute[k * keep + keep - 1], s[0].period[k]);
		}
	}
	for (int t = 0; t < 2; t++)
		rt_sweep_free(&s[t]);
	/* bad options are errors */
	RtSweep b;
	Wheel w = wheel(0.1);
	RtGaitMap m = wheel_map(&w);
	RtSweepOptions o;
	rt_sweep_defaults(&o);
	o.from = 0.2;
	o.to = 0.1;
	o.step = 0.01;
	double x0[2] = {0, 1};
	EXPECT(rt_gait_sweep(&b, &m, x0, &o) == -1 && strstr(b.error, "FROM <= TO"), "%s",
	       b.error);
	rt_sweep_free(&b);
	EXPECT(rt_sweep_count(0, 1, 0.1) == 11 && rt_sweep_count(0, 1, 0) == -1 &&
	       rt_sweep_count(0, 0, 1) == 1, "rt_sweep_count");
}

/* ---- the simplest walker (Garcia, Chatterjee, Ruina, Coleman 1998), its own equations ----
 * x = (theta, phi, theta', phi') with g = l = 1 and massless feet: theta'' = sin(theta - gamma),
 * phi'' = sin(phi) (theta'^2 - cos(theta - gamma)) + sin(theta - gamma); the heel strike at
 * phi - 2 theta = 0 with phi < -0.1 (the scuff mid-step ignored), then theta+ = -theta, phi+ =
 * -2 theta, theta'+ = cos(2 theta) theta', phi'+ = cos(2 theta) (1 - cos(2 theta)) theta'.
 * Integrated here by RK4 at a fixed step, the strike located by bisection on the last step:
 * tests/published_gait.txt has the gait and the eigenvalues of Garcia's code. */

static void walker_rhs(double gam, const double *y, double *d)
{
	d[0] = y[2];
	d[1] = y[3];
	d[2] = sin(y[0] - gam);
	d[3] = sin(y[1]) * (y[2] * y[2] - cos(y[0] - gam)) + sin(y[0] - gam);
}

/* One RK4 step of n <= 20 equations y' = rhs(gam, y). */
static void walker_rk4n(void (*rhs)(double, const double *, double *), int n, double gam,
                        const double *y, double h, double *out)
{
	double k1[20], k2[20], k3[20], k4[20], t[20];
	rhs(gam, y, k1);
	for (int i = 0; i < n; i++)
		t[i] = y[i] + h / 2 * k1[i];
	rhs(gam, t, k2);
	for (int i = 0; i < n; i++)
		t[i] = y[i] + h / 2 * k2[i];
	rhs(gam, t, k3);
	for (int i = 0; i < n; i++)
		t[i] = y[i] + h * k3[i];
	rhs(gam, t, k4);
	for (int i = 0; i < n; i++)
		out[i] = y[i] + h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
}

static void walker_rk4(double gam, const double *y, double h, double *out)
{
	walker_rk4n(walker_rhs, 4, gam, y, h, out);
}

static int walker_step(RtGaitMap *m, const double *x, double *px, double *out)
{
	double gam = *(double *)m->ctx, h = 1e-3, y[4], yn[4];
	memcpy(y, x, sizeof y);
	for (int k = 0; k < 20000; k++) {
		walker_rk4(gam, y, h, yn);
		if (fabs(yn[0]) > 1.5) {
			snprintf(m->error, sizeof m->error, "the walker fell");
			return -1;
		}
		double g0 = y[1] - 2 * y[0], g1 = yn[1] - 2 * yn[0];
		if (yn[1] < -0.1 && (g0 > 0) != (g1 > 0)) {
			double lo = 0, hi = h, ym[4];
			for (int it = 0; it < 80; it++) {
				double mid = (lo + hi) / 2;
				walker_rk4(gam, y, mid, ym);
				if (((ym[1] - 2 * ym[0]) > 0) == (g0 > 0))
					lo = mid;
				else
					hi = mid;
			}
			walker_rk4(gam, y, (lo + hi) / 2, ym);
			double c = cos(2 * ym[0]);
			px[0] = -ym[0];
			px[1] = -2 * ym[0];
			px[2] = c * ym[2];
			px[3] = c * (1 - c) * ym[2];
			out[0] = k * h + (lo + hi) / 2;
			out[1] = 2 * sin(fabs(ym[0]));
			out[2] = 0;
			return 0;
		}
		memcpy(y, yn, sizeof y);
	}
	snprintf(m->error, sizeof m->error, "no heel strike within 20 s");
	return -1;
}

static int walker_flow(RtGaitMap *m, const double *x, double *f)
{
	walker_rhs(*(double *)m->ctx, x, f);
	return 0;
}

/* The exact eigenvalues of the walker's stride map, independently of rt_gait's difference
 * quotients: the variational equations Phi' = A Phi (A = df/dx) along the stride from the
 * section state (theta, theta') at the fixed point, and at the strike the saltation
 * S = I - f g_x / (g_x f) (g = phi - 2 theta, f the flow just before it): the map's Jacobian in
 * (theta, theta') is R (S Phi)[theta, theta' rows] X0, with R the strike's Jacobian (theta+ =
 * -theta, theta'+ = cos(2 theta) theta') and X0 that of the section's chart x0(theta, theta') =
 * (theta, 2 theta, theta', (1 - cos 2 theta) theta').  RK4 at step h on the 20 equations. */
static void walker_var_rhs(double gam, const double *y, double *d)
{
	double s = sin(y[0] - gam), c = cos(y[0] - gam), sp = sin(y[1]), cp = cos(y[1]);
	double a[4][4] = {{0, 0, 1, 0},
	                  {0, 0, 0, 1},
	                  {c, 0, 0, 0},
	                  {sp * s + c, cp * (y[2] * y[2] - c), 2 * y[2] * sp, 0}};
	walker_rhs(gam, y, d);
	for (int i = 0; i < 4; i++)
		for (int j = 0; j < 4; j++) {
			double v = 0;
			for (int k = 0; k < 4; k++)
				v += a[i][k] * y[4 + 4 * k + j];
			d[4 + 4 * i + j] = v;
		}
}

static void walker_var_rk4(double gam, const double *y, double h, double *out)
{
	walker_rk4n(walker_var_rhs, 20, gam, y, h, out);
}

/* The two eigenvalues re[k] + i im[k] of the stride map at (th, thd), at RK4 step h (a complex
 * pair with im[0] > 0, or two real ones, the larger first); 0 when the strike is found, -1 if
 * not. */
static int walker_exact_eigenvalues(double gam, double th, double thd, double h, double *re,
                                    double *im)
{
	double y[20], yn[20], z[20];
	memset(y, 0, sizeof y);
	y[0] = th, y[1] = 2 * th, y[2] = thd, y[3] = (1 - cos(2 * th)) * thd;
	for (int i = 0; i < 4; i++)
		y[4 + 5 * i] = 1;
	for (long k = 0; k < (long)(20 / h); k++) {
		walker_var_rk4(gam, y, h, yn);
		double g0 = y[1] - 2 * y[0], g1 = yn[1] - 2 * yn[0];
		if (yn[1] < -0.1 && (g0 > 0) != (g1 > 0)) {
			double lo = 0, hi = h;
			for (int it = 0; it < 80; it++) {
				double mid = (lo + hi) / 2;
				walker_var_rk4(gam, y, mid, z);
				if ((z[1] - 2 * z[0] > 0) == (g0 > 0))
					lo = mid;
				else
					hi = mid;
			}
			walker_var_rk4(gam, y, (lo + hi) / 2, z);
			double f[4], gx[4] = {-2, 1, 0, 0}, gf = 0, sp[4][4];
			walker_rhs(gam, z, f);
			for (int i = 0; i < 4; i++)
				gf += gx[i] * f[i];
			for (int i = 0; i < 4; i++)
				for (int j = 0; j < 4; j++) {
					double v = 0;
					for (int l = 0; l < 4; l++)
						v += ((i == l) - f[i] * gx[l] / gf) * z[4 + 4 * l + j];
					sp[i][j] = v;
				}
			double s20 = sin(2 * th), x0[4][2] = {{1, 0}, {2, 0}, {0, 1},
			                                      {2 * s20 * thd, 1 - cos(2 * th)}};
			double mm[2][2];
			int rows[2] = {0, 2};
			for (int a = 0; a < 2; a++)
				for (int b = 0; b < 2; b++) {
					double v = 0;
					for (int l = 0; l < 4; l++)
						v += sp[rows[a]][l] * x0[l][b];
					mm[a][b] = v;
				}
			double c2 = cos(2 * z[0]), s2 = sin(2 * z[0]);
			double r[2][2] = {{-1, 0}, {-2 * s2 * z[2], c2}}, j[2][2];
			for (int a = 0; a < 2; a++)
				for (int b = 0; b < 2; b++)
					j[a][b] = r[a][0] * mm[0][b] + r[a][1] * mm[1][b];
			double tr = j[0][0] + j[1][1], det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
			double disc = tr * tr / 4 - det;
			double sq = sqrt(fabs(disc));
			re[0] = tr / 2 + (disc < 0 ? 0 : sq);
			re[1] = tr / 2 - (disc < 0 ? 0 : sq);
			im[0] = disc < 0 ? sq : 0;
			im[1] = -im[0];
			return 0;
		}
		memcpy(y, yn, sizeof y);
	}
	return -1;
}

/* The walker's stride map at slope *gam, for rt_gait. */
static RtGaitMap walker_map(double *gam)
{
	RtGaitMap m;
	memset(&m, 0, sizeof m);
	m.n = 4;
	m.step = walker_step;
	m.flow = walker_flow;
	m.accuracy = 1e-11;
	m.ctx = gam;
	return m;
}

static void simplest_walker(void)
{
	double gam = 0.009;
	RtGaitMap m = walker_map(&gam);
	/* the published gait and eigenvalues (tests/published_gait.txt) */
	double th = 0.20031090049483, thd = -0.19983247291764;
	double want[4] = {th, 2 * th, thd, thd * (1 - cos(2 * th))};
	double x0[4] = {0.22, 0.44, -0.22, -0.02};     /* about 10 % off */
	RtGait g;
	int rc = rt_gait_solve(&g, &m, x0, NULL);
	EXPECT(rc == 0, "no gait: %s", g.error);
	if (rc == 0) {
		for (int i = 0; i < 4; i++)
			EXPECT(fabs(g.x[i] - want[i]) <= 1e-10, "x%d %.14f, published %.14f", i, g.x[i],
			       want[i]);
		/* the printed pair differs from the converged quotients by about 1.2e-3 (see
		 * tests/published_gait.txt): checked to 2e-3 */
		EXPECT(g.neig == 3 && fabs(g.wr[0] + 0.19120868949940) <= 2e-3 &&
		       fabs(fabs(g.wi[0]) - 0.55633363687106) <= 2e-3 &&
		       fabs(g.wr[1] - g.wr[0]) <= 1e-12 && fabs(g.wi[1] + g.wi[0]) <= 1e-12,
		       "eigenvalues %.14f%+.14fi, %.14f%+.14fi", g.wr[0], g.wi[0], g.wr[1], g.wi[1]);
		EXPECT(hypot(g.wr[2], g.wi[2]) <= 1e-4, "the third eigenvalue %.3g", g.wr[2]);
		/* the exact pair, by the variational equations at two steps (their agreement bounds
		 * the reference's own error), against the difference quotients of rt_gait */
		double r1[2] = {0}, i1[2] = {0}, r2[2] = {0}, i2[2] = {0};
		EXPECT(walker_exact_eigenvalues(gam, g.x[0], g.x[2], 2e-3, r1, i1) == 0 &&
		       walker_exact_eigenvalues(gam, g.x[0], g.x[2], 1e-3, r2, i2) == 0 && i2[0] > 0,
		       "the variational equations found no complex pair");
		double re1 = r1[0], im1 = i1[0], re2 = r2[0], im2 = i2[0];
		EXPECT(fabs(re1 - re2) <= 1e-11 && fabs(im1 - im2) <= 1e-11,
		       "the variational reference moves with its step: %.14f%+.14fi, %.14f%+.14fi",
		       re1, im1, re2, im2);
		EXPECT(fabs(g.wr[0] - re2) <= 1e-7 && fabs(fabs(g.wi[0]) - im2) <= 1e-7,
		       "eigenvalues %.12f%+.12fi, variational equations %.12f%+.12fi", g.wr[0],
		       fabs(g.wi[0]), re2, im2);
		/* the same method written apart (tests/published_gait.txt: RK4 at 2e-3, 1e-3 and
		 * 5e-4 and Richardson's extrapolation agree to 1e-12) */
		EXPECT(fabs(re2 + 0.190099841066) <= 1e-11 && fabs(im2 - 0.557598776682) <= 1e-11,
		       "variational equations %.12f%+.12fi, written apart -0.190099841066+"
		       "0.557598776682i", re2, im2);
		EXPECT(g.stable, "the long-period gait is stable");
		fprintf(stderr, "  simplest walker: theta* %.14f (%.2g off), thetadot* %.14f (%.2g "
		        "off), eigenvalues %.12f +/- %.12fi, %.2g; period %.10f\n", g.x[0],
		        fabs(g.x[0] - want[0]), g.x[2], fabs(g.x[2] - want[2]), g.wr[0], fabs(g.wi[0]),
		        hypot(g.wr[2], g.wi[2]), g.period);
	}
	rt_gait_free(&g);
}

/* The short-period gait, unstable: from the printed state of Garcia's code (theta
 * 0.19393736960624, thetadot -0.20386692731962, "to 1e-10"; eigenvalues printed 4.000, 0.459).
 * Bhounsule's code for the same walker (tests/published_gait.txt) gives 0.193937369810188,
 * -0.203866927442012: checked to 1e-11; Garcia's printed digits are 2e-10 from it.  The
 * eigenvalues against the variational equations at two steps. */
static void simplest_walker_short(void)
{
	double gam = 0.009;
	RtGaitMap m = walker_map(&gam);
	double th = 0.193937369810188, thd = -0.203866927442012;
	double want[4] = {th, 2 * th, thd, thd * (1 - cos(2 * th))};
	double pth = 0.19393736960624, pthd = -0.20386692731962;
	double x0[4] = {pth, 2 * pth, pthd, pthd * (1 - cos(2 * pth))};
	RtGait g;
	int rc = rt_gait_solve(&g, &m, x0, NULL);
	EXPECT(rc == 0, "no gait: %s", g.error);
	if (rc == 0) {
		for (int i = 0; i < 4; i++)
			EXPECT(fabs(g.x[i] - want[i]) <= 1e-11, "x%d %.15f, Bhounsule's code %.15f", i,
			       g.x[i], want[i]);
		EXPECT(fabs(g.x[0] - 0.19393736960624) <= 3e-10 &&
		       fabs(g.x[2] + 0.20386692731962) <= 3e-10, "theta* %.14f, thetadot* %.14f "
		       "against Garcia's printed digits", g.x[0], g.x[2]);
		double r1[2] = {0}, i1[2] = {0}, r2[2] = {0}, i2[2] = {0};
		EXPECT(walker_exact_eigenvalues(gam, g.x[0], g.x[2], 2e-3, r1, i1) == 0 &&
		       walker_exact_eigenvalues(gam, g.x[0], g.x[2], 1e-3, r2, i2) == 0 &&
		       i2[0] == 0, "the variational equations found no real pair");
		EXPECT(fabs(r1[0] - r2[0]) <= 1e-10 && fabs(r1[1] - r2[1]) <= 1e-10,
		       "the variational reference moves with its step: %.14f %.14f, %.14f %.14f",
		       r1[0], r1[1], r2[0], r2[1]);
		EXPECT(g.neig == 3 && fabs(g.wi[0]) + fabs(g.wi[1]) == 0 &&
		       fabs(g.wr[0] - r2[0]) <= 1e-6 && fabs(g.wr[1] - r2[1]) <= 1e-6 &&
		       fabs(g.wr[2]) <= 1e-4, "eigenvalues %.12f %.12f %.3g, variational equations "
		       "%.12f %.12f", g.wr[0], g.wr[1], g.wr[2], r2[0], r2[1]);
		/* the printed 4.000 and 0.459 are 3.9e-3 and 6e-4 off: the error of the code's
		 * difference quotients, as for the long gait's pair */
		EXPECT(fabs(r2[0] - 4.000) <= 5e-3 && fabs(r2[1] - 0.459) <= 1e-3,
		       "variational equations %.6f %.6f, printed 4.000 0.459", r2[0], r2[1]);
		EXPECT(!g.stable, "the short-period gait is unstable");
		fprintf(stderr, "  short-period gait: theta* %.15f, thetadot* %.15f, eigenvalues %.12f, "
		        "%.12f (variational %.12f, %.12f); period %.10f\n", g.x[0], g.x[2], g.wr[0],
		        g.wr[1], r2[0], r2[1], g.period);
	}
	rt_gait_free(&g);
}

int main(int argc, char **argv)
{
	if (argc > 1)
		scratch = argv[1];
	run("gait-rimless-wheel", rimless_wheel);
	run("gait-rough-start", rough_start);
	run("gait-affine-map", affine);
	run("gait-failures-are-errors", failures_are_errors);
	run("gait-simplest-walker-published", simplest_walker);
	run("gait-simplest-walker-short", simplest_walker_short);
	run("gait-sweep-logistic", sweep_logistic);
	run("gait-sweep-parallel", sweep_parallel);
	return failures != 0;
}
