/*
 * gait.c: period-one gaits of a step-to-step map, their stability, and their continuation
 * and bifurcation diagram over a parameter.
 *
 * Requires: gait.h (an RtGaitMap: nothing of a model, nothing of SUNDIALS), LAPACK (dgeev,
 *   dgesv) declared as the Fortran routines they are, POSIX threads and sysconf.
 * Produces:
 *   - rt_gait_solve: Newton's method on r(x) = P(x) - x, our own rather than KINSOL: the map
 *     is a handful of states, each evaluation a whole step of integration, and what matters is
 *     what happens when a trial point falls (the map fails): the line search halves the step
 *     and tries again, which KINSOL's line search cannot be told.  The Newton direction solves
 *     (DP - I) dx = -r by dgesv; the step is halved until |r|_inf decreases by (1 - 1e-4 lambda)
 *     (Armijo); converged when the full Newton step is at most tol (1e-10) in the max norm,
 *     then taken.  Every search has a budget (RtGaitOptions: map evaluations and the thread's
 *     CPU time, each evaluation at most a tenth of it through RtGaitMap.cpu_deadline); spent,
 *     the search stops with the reason.
 *   - DP by the fourth-order central difference (8 (P(x+h) - P(x-h)) - (P(x+2h) - P(x-2h))) /
 *     12h, first at h_j = eps^(1/5) max(1, |x_j|) with eps the map's accuracy (where h^4 and
 *     eps/h balance for derivatives of order one), then at h/4, h/16, ... while successive
 *     quotients come closer: a step map's derivatives off the section can be large (the
 *     simplest walker's in theta are of order 1e3 in the second), so the step is chosen from
 *     the quotients themselves.  The error estimate is the closest pair's difference.
 *   - the section's eigenvalues: starting later on the same orbit reaches the same next event,
 *     so DP f = 0 for the vector field f at x; with V orthonormal, first column f/|f| (a
 *     Householder reflection), V' DP V has a zero first column and the section's n - 1
 *     eigenvalues are those of its lower-right block (dgeev).
 *   - rt_gait_sweep: the continuation (serial: each solution the next start), then the brute
 *     force on every value, independent of the others, spread over threads taking the values
 *     in turn under one mutex; each thread's map is a clone with memory of its own.  The
 *     results do not depend on the number of threads.  Each value's brute force has the CPU
 *     time of one search; its progress goes to the caller's callback (RtSweepOptions.progress),
 *     each brute force's under the mutex.
 *   Nothing is printed: every error is a message in the caller's structure (the results in
 *   words, CSV, JSON and the diagram are eomsim's, runtime/eomsim/gaitcmd.c).
 * Breaks: nothing; a map's set_param is left at the sweep's last value.
 */
#include "gait.h"

#include <float.h>
#include <math.h>
#include <pthread.h>
#include <stdio.h>         /* snprintf */
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

void dgeev_(const char *jobvl, const char *jobvr, const int *n, double *a, const int *lda,
            double *wr, double *wi, double *vl, const int *ldvl, double *vr, const int *ldvr,
            double *work, const int *lwork, int *info, size_t ljobvl, size_t ljobvr);
void dgesv_(const int *n, const int *nrhs, double *a, const int *lda, int *ipiv, double *b,
            const int *ldb, int *info);

void rt_gait_defaults(RtGaitOptions *o)
{
	o->tol = 1e-10;
	o->max_iter = 50;
	o->max_halvings = 12;
	o->max_evals = 100000;
	o->cpu_time = 60;
}

/* What one search (or one value's brute force) may spend: map evaluations and the thread's
 * CPU time (0: no limit), and what it has spent. */
typedef struct {
	long evals, max_evals;
	double start, cpu_time;
} Budget;

static Budget budget_of(long max_evals, double cpu_time)
{
	Budget b = {0, max_evals, rt_thread_cpu(), cpu_time};
	return b;
}

static double norm_inf(int n, const double *v)
{
	double m = 0;
	for (int i = 0; i < n; i++)
		m = fmax(m, fabs(v[i]));
	return m;
}

static int all_finite(int n, const double *v)
{
	for (int i = 0; i < n; i++)
		if (!isfinite(v[i]))
			return 0;
	return 1;
}

/* P(x), checked finite, within budget b: 0, -1 with map->error (the map fails there), or -2
 * with map->error (the budget is spent: the search stops).  The evaluation may take a tenth
 * of the CPU time budget at most (map->cpu_deadline), and no more than is left. */
static int map_step(RtGaitMap *map, const double *x, double *px, double *out, Budget *b)
{
	double o[4] = {0, 0, 0, 0};
	map->error[0] = 0;
	map->cpu_deadline = 0;
	if (b->max_evals > 0 && b->evals >= b->max_evals) {
		snprintf(map->error, sizeof map->error, "the budget of %ld map evaluations is spent "
		         "(--gait-evals)", b->max_evals);
		return -2;
	}
	if (b->cpu_time > 0) {
		double now = rt_thread_cpu(), end = b->start + b->cpu_time;
		if (now >= end) {
			snprintf(map->error, sizeof map->error, "the CPU time budget of %g s is spent "
			         "after %ld map evaluations (--gait-budget)", b->cpu_time, b->evals);
			return -2;
		}
		map->cpu_deadline = fmin(end, now + b->cpu_time / 10);
	}
	b->evals++;
	int r = map->step(map, x, px, o);
	if (r == -2) {
		char said[400];
		snprintf(said, sizeof said, "%.399s", map->error);
		if (b->cpu_time > 0 && rt_thread_cpu() >= b->start + b->cpu_time)
			snprintf(map->error, sizeof map->error, "the CPU time budget of %g s is spent "
			         "after %ld map evaluations (--gait-budget); the last: %.380s",
			         b->cpu_time, b->evals, said);
		else
			snprintf(map->error, sizeof map->error, "one map evaluation took more than %g s "
			         "of CPU time, a tenth of the budget (--gait-budget): %.380s",
			         b->cpu_time / 10, said);
		return -2;
	}
	if (r)
		return -1;
	if (!all_finite(map->n, px) || !all_finite(4, o)) {
		snprintf(map->error, sizeof map->error, "the map's value is not finite");
		return -1;
	}
	if (out)
		memcpy(out, o, sizeof o);
	return 0;
}

/* The most steps of the Jacobian's quotients (each 4 times the next): from eps^(1/5) down to
 * eps^(1/5) / 4^13, about 1e-10 at eps = 1e-11. */
#define RT_GAIT_JAC_LEVELS 14

/* Column j of the fourth-order quotient at step h into col (n); 0, or map_step's -1 with
 * why or -2 with map->error. */
static int quotient(RtGaitMap *map, const double *x, int j, double h, double *col, double *w,
                    Budget *b, char *why, size_t whysize)
{
	int n = map->n;
	double *xt = w, *pt[4] = {w + n, w + 2 * n, w + 3 * n, w + 4 * n};
	double d[4] = {h, -h, 2 * h, -2 * h};
	for (int k = 0; k < 4; k++) {
		memcpy(xt, x, sizeof *xt * (size_t)n);
		xt[j] += d[k];
		int r = map_step(map, xt, pt[k], NULL, b);
		if (r) {
			snprintf(why, whysize, "%s", map->error);
			return r;
		}
	}
	for (int i = 0; i < n; i++)
		col[i] = (8 * (pt[0][i] - pt[1][i]) - (pt[2][i] - pt[3][i])) / (12 * h);
	return 0;
}

/* rt_gait_jacobian within budget b: 0, -1 with map->error, or -2 (the budget spent). */
static int jacobian(RtGaitMap *map, const double *x, double *J, double *err, Budget *b)
{
	int n = map->n;
	double *w = malloc(sizeof *w * (size_t)(7 * n));
	if (!w) {
		snprintf(map->error, sizeof map->error, "out of memory");
		return -1;
	}
	double *prev = w + 5 * n, *cur = w + 6 * n;
	double eps = fmax(map->accuracy, DBL_EPSILON);
	*err = 0;
	for (int j = 0; j < n; j++) {
		/* h0 balances h^4 against eps/h for derivatives of order one; the map's own can be
		 * far larger off the section, so the step shrinks by 4 while successive quotients
		 * come closer, and the closest pair's finer one is kept (its difference the error
		 * estimate); a trial point that falls shrinks it too.  Quotients that move apart
		 * again end the search only where rounding explains it (d within 1e4 eps / h):
		 * farther out, the map is not smooth at that scale (an event grazing near the
		 * point changes which crossing ends the step), and the step goes on shrinking
		 * until the quotients agree, down to RT_GAIT_JAC_LEVELS steps. */
		double h = pow(eps, 0.2) * fmax(1, fabs(x[j])), best = INFINITY;
		int have_prev = 0, kept = 0;
		char why[512] = "";
		for (int k = 0; k < RT_GAIT_JAC_LEVELS; k++, h /= 4) {
			int r = quotient(map, x, j, h, cur, w, b, why, sizeof why);
			if (r == -2) {
				free(w);
				return -2;
			}
			if (r) {
				have_prev = 0;
				continue;
			}
			if (have_prev) {
				double d = 0;
				for (int i = 0; i < n; i++)
					d = fmax(d, fabs(cur[i] - prev[i]));
				if (d < best) {
					best = d;
					kept = 1;
					for (int i = 0; i < n; i++)
						J[i * n + j] = cur[i];
				} else if (kept && d <= 1e4 * eps / h)
					break;  /* rounding has taken over */
				if (d <= 1e3 * eps / h)
					break;  /* as close as the map's accuracy allows */
			}
			memcpy(prev, cur, sizeof *cur * (size_t)n);
			have_prev = 1;
		}
		if (!kept) {
			snprintf(map->error, sizeof map->error,
			         "the map fails near the point (difference quotients in x%d): %.400s", j,
			         why[0] ? why : "no two quotients");
			free(w);
			return -1;
		}
		*err = fmax(*err, best);
	}
	free(w);
	return 0;
}

int rt_gait_jacobian(RtGaitMap *map, const double *x, double *J, double *err, int *evals)
{
	Budget b = budget_of(0, 0);
	int r = jacobian(map, x, J, err, &b);
	*evals += (int)b.evals;
	return r ? -1 : 0;
}

/* Eigenvalues by decreasing modulus (a complex pair: positive imaginary part first). */
static void sort_eigen(int n, double *wr, double *wi)
{
	for (int i = 1; i < n; i++)
		for (int j = i; j > 0; j--) {
			double a = hypot(wr[j - 1], wi[j - 1]), b = hypot(wr[j], wi[j]);
			int swap = b > a * (1 + 1e-12) ||
			           (fabs(a - b) <= 1e-12 * a && wr[j] == wr[j - 1] && wi[j] > wi[j - 1]);
			if (!swap)
				break;
			double t = wr[j];
			wr[j] = wr[j - 1], wr[j - 1] = t;
			t = wi[j];
			wi[j] = wi[j - 1], wi[j - 1] = t;
		}
}

int rt_gait_section_eigenvalues(int n, const double *J, const double *f, double *wr, double *wi,
                                double *deflation)
{
	double fn = 0;
	for (int i = 0; i < n; i++)
		fn = hypot(fn, f[i]);
	if (!(fn > 0) || !isfinite(fn) || n < 1)
		return -1;
	int m = n - 1;
	double *w = malloc(sizeof *w * (size_t)(3 * n * n + n + 10 * n + 2));
	if (!w)
		return -1;
	double *u = w, *V = u + n, *T = V + n * n, *a = T + n * n, *work = a + n * n;
	for (int i = 0; i < n; i++)
		u[i] = f[i] / fn;
	/* |J u|: DP f = 0 up to the difference quotients' error */
	*deflation = 0;
	for (int i = 0; i < n; i++) {
		double s = 0;
		for (int k = 0; k < n; k++)
			s += J[i * n + k] * u[k];
		*deflation = fmax(*deflation, fabs(s));
	}
	/* V = I - 2 v v' / v'v with v = e1 -/+ u: symmetric, orthogonal, V e1 = +/- u */
	double sgn = u[0] > 0 ? 1 : -1, vv = 2 + 2 * fabs(u[0]);
	for (int i = 0; i < n; i++)
		for (int k = 0; k < n; k++) {
			double vi = (i == 0) + sgn * u[i], vk = (k == 0) + sgn * u[k];
			V[i * n + k] = (i == k) - 2 * vi * vk / vv;
		}
	/* T = J V, then B = V T (V' = V); a = B's lower-right block, column-major */
	for (int i = 0; i < n; i++)
		for (int k = 0; k < n; k++) {
			double s = 0;
			for (int l = 0; l < n; l++)
				s += J[i * n + l] * V[l * n + k];
			T[i * n + k] = s;
		}
	for (int i = 1; i < n; i++)
		for (int k = 1; k < n; k++) {
			double s = 0;
			for (int l = 0; l < n; l++)
				s += V[i * n + l] * T[l * n + k];
			a[(k - 1) * m + (i - 1)] = s;
		}
	int info = 0;
	if (m > 0) {
		int lwork = 8 * n, one = 1;
		double dummy;
		dgeev_("N", "N", &m, a, &m, wr, wi, &dummy, &one, &dummy, &one, work, &lwork, &info, 1,
		       1);
		sort_eigen(m, wr, wi);
	}
	free(w);
	return info ? -1 : 0;
}

void rt_gait_free(RtGait *g)
{
	free(g->mem);
	g->mem = NULL;
	g->x = g->wr = g->wi = g->jac = NULL;
}

/* dx = -(J - I)^-1 r.  0, or -1 when J - I is singular. */
static int newton_direction(int n, const double *J, const double *r, double *dx, double *a,
                            int *ipiv)
{
	for (int i = 0; i < n; i++) {
		for (int k = 0; k < n; k++)
			a[k * n + i] = J[i * n + k] - (i == k);
		dx[i] = -r[i];
	}
	int one = 1, info = 0;
	dgesv_(&n, &one, a, &n, ipiv, dx, &n, &info);
	return info || !all_finite(n, dx) ? -1 : 0;
}

int rt_gait_solve(RtGait *g, RtGaitMap *map, const double *x0, const RtGaitOptions *o)
{
	memset(g, 0, sizeof *g);
	RtGaitOptions def;
	if (!o) {
		rt_gait_defaults(&def);
		o = &def;
	}
	int n = map->n;
	g->n = n;
	g->neig = n - 1;
	if (n < 2 || n > RT_GAIT_MAX_N) {
		snprintf(g->error, sizeof g->error, "a step map of %d states (2 to %d)", n,
		         RT_GAIT_MAX_N);
		return -1;
	}
	size_t need = (size_t)(n + 2 * n + n * n) + (size_t)(6 * n + 2 * n * n);
	double *w = calloc(need, sizeof *w);
	int *ipiv = calloc((size_t)n, sizeof *ipiv);
	if (!w || !ipiv) {
		free(w);
		free(ipiv);
		snprintf(g->error, sizeof g->error, "out of memory");
		return -1;
	}
	g->mem = w;
	g->x = w, w += n;
	g->wr = w, w += n;
	g->wi = w, w += n;
	g->jac = w, w += n * n;
	double *px = w, *r = w + n, *dx = w + 2 * n, *xt = w + 3 * n, *pt = w + 4 * n,
	       *f = w + 5 * n, *a = w + 6 * n;
	double out[4], out_t[4];
	int rc = -1, r0;
	Budget b = budget_of(o->max_evals, o->cpu_time);
	memcpy(g->x, x0, sizeof *g->x * (size_t)n);
	if (!all_finite(n, g->x)) {
		snprintf(g->error, sizeof g->error, "the starting state is not finite");
		goto done;
	}
	if ((r0 = map_step(map, g->x, px, out, &b))) {
		snprintf(g->error, sizeof g->error, r0 == -2 ? "the search stopped at the start: %.500s"
		         : "no fixed point: the map fails at the start: %.500s", map->error);
		goto done;
	}
	for (int i = 0; i < n; i++)
		r[i] = px[i] - g->x[i];
	double rn = norm_inf(n, r);
	int converged = 0;
	while (!converged) {
		if (g->iterations == o->max_iter) {
			snprintf(g->error, sizeof g->error,
			         "no fixed point: iterations exhausted (%d), the last Newton step %.3g, "
			         "|P(x) - x| = %.3g (tolerance %.3g; the map's accuracy %.3g may be too "
			         "coarse)", o->max_iter, g->last_step, rn, o->tol, map->accuracy);
			goto done;
		}
		g->iterations++;
		if ((r0 = jacobian(map, g->x, g->jac, &g->jac_error, &b))) {
			snprintf(g->error, sizeof g->error, r0 == -2 ? "the search stopped (iteration %d): "
			         "%.500s" : "the map fails during the search (iteration %d): %.500s",
			         g->iterations, map->error);
			goto done;
		}
		if (newton_direction(n, g->jac, r, dx, a, ipiv)) {
			snprintf(g->error, sizeof g->error,
			         "no fixed point: DP - I is singular at iteration %d (the map has an "
			         "eigenvalue 1 there)", g->iterations);
			goto done;
		}
		double step = norm_inf(n, dx), lambda = 1;
		int accepted = 0, failed = 0;
		char why[512] = "";
		for (int h = 0; h <= o->max_halvings && !accepted; h++, lambda /= 2) {
			for (int i = 0; i < n; i++)
				xt[i] = g->x[i] + lambda * dx[i];
			if ((r0 = map_step(map, xt, pt, out_t, &b)) == -2) {
				snprintf(g->error, sizeof g->error, "the search stopped (iteration %d): %.500s",
				         g->iterations, map->error);
				goto done;
			}
			if (r0) {
				failed++;
				snprintf(why, sizeof why, "%s", map->error);
				continue;
			}
			double rt = 0;
			for (int i = 0; i < n; i++)
				rt = fmax(rt, fabs(pt[i] - xt[i]));
			/* below the tolerance the residual is the map's noise: the step is taken */
			if (rt <= (1 - 1e-4 * lambda) * rn || (lambda == 1 && step <= o->tol)) {
				accepted = 1;
				memcpy(g->x, xt, sizeof *xt * (size_t)n);
				for (int i = 0; i < n; i++)
					r[i] = pt[i] - xt[i];
				memcpy(px, pt, sizeof *pt * (size_t)n);
				memcpy(out, out_t, sizeof out);
				rn = rt;
				g->last_step = lambda * step;
				converged = lambda == 1 && step <= o->tol;
				break;
			}
		}
		if (!accepted) {
			if (failed > o->max_halvings)
				snprintf(g->error, sizeof g->error,
				         "the map fails during the search (iteration %d) at every point "
				         "along the Newton direction: %.450s", g->iterations, why);
			else
				snprintf(g->error, sizeof g->error,
				         "no fixed point found from this start: |P(x) - x| = %.3g does not "
				         "decrease along the Newton direction (iteration %d)", rn,
				         g->iterations);
			goto done;
		}
	}
	g->residual = rn;
	g->period = out[0];
	g->disp[0] = out[1];
	g->disp[1] = out[2];
	g->disp[2] = out[3];
	g->step_length = hypot(hypot(out[1], out[2]), out[3]);
	if ((r0 = jacobian(map, g->x, g->jac, &g->jac_error, &b))) {
		snprintf(g->error, sizeof g->error, r0 == -2 ? "the search stopped at the fixed point: "
		         "%.500s" : "the map fails near the fixed point: %.500s", map->error);
		goto done;
	}
	map->error[0] = 0;
	if (map->flow(map, g->x, f) || !all_finite(n, f)) {
		snprintf(g->error, sizeof g->error, "the vector field at the fixed point: %.500s",
		         map->error[0] ? map->error : "not finite");
		goto done;
	}
	if (rt_gait_section_eigenvalues(n, g->jac, f, g->wr, g->wi, &g->deflation)) {
		snprintf(g->error, sizeof g->error,
		         "no eigenvalues: the vector field is zero at the fixed point, or LAPACK "
		         "dgeev failed");
		goto done;
	}
	g->stable = 1;
	for (int i = 0; i < g->neig; i++)
		if (!(hypot(g->wr[i], g->wi[i]) < 1))
			g->stable = 0;
	rc = 0;
done:
	g->map_evals = (int)b.evals;
	g->cpu = rt_thread_cpu() - b.start;
	free(ipiv);
	return rc;
}

/* ---- the sweep ---- */

void rt_sweep_defaults(RtSweepOptions *o)
{
	memset(o, 0, sizeof *o);
	o->steps = 300;
	o->keep = 32;
	o->kick = 1e-3;
	rt_gait_defaults(&o->newton);
}

long rt_sweep_count(double from, double to, double step)
{
	if (!isfinite(from) || !isfinite(to) || !(step > 0) || !isfinite(step) || from > to)
		return -1;
	double k = floor((to - from) / step + 1e-9);
	if (!(k < 1e6))
		return -1;
	return (long)k + 1;
}

void rt_sweep_free(RtSweep *s)
{
	free(s->mem);
	s->mem = NULL;
}

typedef struct {
	RtSweep *s;
	const RtGaitMap *master;
	const RtSweepOptions *o;
	const double *start;    /* count*n */
	pthread_mutex_t lock;
	int next, done;
	int failed;
	char error[512];
} SweepJob;

/* The brute force at value k, on this thread's map, within the CPU time of one search (its
 * evaluations are its steps). */
static void brute_one(SweepJob *j, RtGaitMap *m, int k, double *x, double *px)
{
	RtSweep *s = j->s;
	int n = s->n, steps = j->o->steps, keep = s->keep;
	Budget b = budget_of(0, j->o->newton.cpu_time);
	double out[4];
	if (m->set_param)
		m->set_param(m, s->value[k]);
	for (int i = 0; i < n; i++)
		x[i] = j->start[k * n + i] + j->o->kick;
	s->nbrute[k] = 0;
	s->fell[k] = 0;
	for (int st = 1; st <= steps; st++) {
		int r = map_step(m, x, px, out, &b);
		if (r) {
			s->fell[k] = st;
			s->stopped[k] = r == -2;
			snprintf(s->brute_why[k], sizeof s->brute_why[k], "%.300s", m->error);
			return;
		}
		if (st > steps - keep) {
			int c = s->nbrute[k]++;
			s->brute[k * keep + c] = out[0];
			s->brute_x[k * keep + c] = px[0];
		}
		memcpy(x, px, sizeof *x * (size_t)n);
	}
}

/* Tell o's progress callback, if any, where the sweep is. */
static void tell(const RtSweepOptions *o, RtSweepStage stage, const RtSweep *s, int k, int done,
                 const RtGait *g)
{
	if (!o->progress)
		return;
	RtSweepProgress e = {stage, s, k, done, g};
	o->progress(&e, o->progress_ctx);
}

static void *sweep_worker(void *arg)
{
	SweepJob *j = arg;
	RtGaitMap m = *j->master;
	int n = j->s->n;
	double *x = malloc(sizeof *x * (size_t)(2 * n));
	int cloned = 0;
	if (x && j->master->clone) {
		if (j->master->clone(j->master, &m)) {
			pthread_mutex_lock(&j->lock);
			j->failed = 1;
			snprintf(j->error, sizeof j->error, "%s", m.error);
			pthread_mutex_unlock(&j->lock);
			free(x);
			return NULL;
		}
		cloned = 1;
	}
	for (;;) {
		pthread_mutex_lock(&j->lock);
		int k = j->failed || !x ? j->s->count : j->next++;
		if (!x && !j->failed) {
			j->failed = 1;
			snprintf(j->error, sizeof j->error, "out of memory");
		}
		pthread_mutex_unlock(&j->lock);
		if (k >= j->s->count)
			break;
		brute_one(j, &m, k, x, x + n);
		pthread_mutex_lock(&j->lock);
		j->done++;
		tell(j->o, RT_SWEEP_BRUTE_DONE, j->s, k, j->done, NULL);
		pthread_mutex_unlock(&j->lock);
	}
	if (cloned && m.release)
		m.release(&m);
	free(x);
	return NULL;
}

static int sweep_alloc(RtSweep *s, int count, int n, int keep)
{
	size_t cn = (size_t)count * (size_t)n, ck = (size_t)count * (size_t)keep;
	size_t doubles = (size_t)count + cn + 2 * (size_t)count + 2 * cn + 2 * ck + cn;
	size_t ints = 5 * (size_t)count;
	size_t bytes = doubles * sizeof(double) + ints * sizeof(int) +
	               2 * (size_t)count * sizeof *s->why;
	char *p = calloc(1, bytes);
	if (!p)
		return -1;
	s->mem = p;
	double *d = (double *)(void *)p;
	s->value = d, d += count;
	s->x = d, d += cn;
	s->period = d, d += count;
	s->step_length = d, d += count;
	s->wr = d, d += cn;
	s->wi = d, d += cn;
	s->brute = d, d += ck;
	s->brute_x = d, d += ck;
	d += cn;                /* the brute force's starts (rt_gait_sweep's) */
	int *i = (int *)(void *)d;
	s->found = i, i += count;
	s->stable = i, i += count;
	s->nbrute = i, i += count;
	s->fell = i, i += count;
	s->stopped = i, i += count;
	s->why = (char (*)[320])(void *)i;
	s->brute_why = s->why + count;
	return 0;
}

int rt_gait_sweep(RtSweep *s, RtGaitMap *map, const double *x0, const RtSweepOptions *o)
{
	memset(s, 0, sizeof *s);
	RtSweepOptions def;
	if (!o) {
		rt_sweep_defaults(&def);
		o = &def;
	}
	long count = rt_sweep_count(o->from, o->to, o->step);
	if (count < 0) {
		snprintf(s->error, sizeof s->error,
		         "the sweep %g:%g:%g: FROM <= TO and STEP > 0, at most a million values",
		         o->from, o->to, o->step);
		return -1;
	}
	if (o->steps < 1 || o->keep < 1 || o->keep > o->steps) {
		snprintf(s->error, sizeof s->error, "the brute force needs 1 <= keep (%d) <= steps (%d)",
		         o->keep, o->steps);
		return -1;
	}
	if (!map->set_param) {
		snprintf(s->error, sizeof s->error, "the map has no parameter to sweep");
		return -1;
	}
	int n = map->n;
	s->count = (int)count;
	s->n = n;
	s->keep = o->keep;
	s->steps = o->steps;
	if (n < 2 || n > RT_GAIT_MAX_N || sweep_alloc(s, s->count, n, o->keep)) {
		snprintf(s->error, sizeof s->error, n < 2 || n > RT_GAIT_MAX_N ?
		         "a step map of %d states" : "out of memory (%d states)", n);
		return -1;
	}
	double *start = s->brute_x + (size_t)s->count * (size_t)o->keep;

	/* the continuation, in order */
	const double *from = x0;
	for (int k = 0; k < s->count; k++) {
		s->value[k] = o->from + k * o->step;
		map->set_param(map, s->value[k]);
		RtGait g;
		tell(o, RT_SWEEP_GAIT_START, s, k, k, NULL);
		if (rt_gait_solve(&g, map, from, &o->newton) == 0) {
			s->found[k] = 1;
			memcpy(s->x + k * n, g.x, sizeof *g.x * (size_t)n);
			s->period[k] = g.period;
			s->step_length[k] = g.step_length;
			memcpy(s->wr + k * n, g.wr, sizeof *g.wr * (size_t)(n - 1));
			memcpy(s->wi + k * n, g.wi, sizeof *g.wi * (size_t)(n - 1));
			s->stable[k] = g.stable;
			from = s->x + k * n;
		} else
			snprintf(s->why[k], sizeof s->why[k], "%.300s", g.error);
		tell(o, RT_SWEEP_GAIT_DONE, s, k, k + 1, &g);
		rt_gait_free(&g);
		memcpy(start + k * n, from, sizeof *start * (size_t)n);
	}

	/* the brute force, on threads */
	long cores = sysconf(_SC_NPROCESSORS_ONLN);
	int nth = o->threads > 0 ? o->threads : cores > 0 ? (int)(cores < 64 ? cores : 64) : 1;
	if (nth > s->count)
		nth = s->count;
	SweepJob j;
	memset(&j, 0, sizeof j);
	j.s = s;
	j.master = map;
	j.o = o;
	j.start = start;
	if (pthread_mutex_init(&j.lock, NULL)) {
		snprintf(s->error, sizeof s->error, "cannot create a mutex");
		return -1;
	}
	pthread_t th[64];
	int started = 0;
	for (int t = 1; t < nth; t++, started++)
		if (pthread_create(&th[started], NULL, sweep_worker, &j))
			break;
	s->threads = started + 1;
	sweep_worker(&j);       /* this thread is one of them */
	for (int t = 0; t < started; t++)
		pthread_join(th[t], NULL);
	pthread_mutex_destroy(&j.lock);
	tell(o, RT_SWEEP_END, s, s->count, j.done, NULL);
	if (j.failed) {
		snprintf(s->error, sizeof s->error, "the sweep's brute force: %.480s", j.error);
		return -1;
	}
	return 0;
}
