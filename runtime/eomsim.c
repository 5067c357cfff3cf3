/*
 * eomsim.c: simulate a model of models/ with one or both of its derivations.
 *
 * Integrates x = (q, qd) to every output time, compares the Lagrange and TMT trajectories there,
 * tracks the energy T+V, and writes a CSV and a gnuplot picture on request.
 */
#include "eom.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

typedef struct {
	const RtModel *model;
	int methods[RT_NMETHODS], nmethods;
	double t_end, every;
	double *q0, *qd0, *p, *u;
	RtOptions opt;
	const char *csv, *plot, *strip;
	int quiet;
} Run;

#define STRIP_FRAMES 8

static void usage(FILE *f)
{
	fputs("usage: eomsim MODEL [options]\n"
	      "  --method lagrange|tmt|both   derivation to integrate (default both)\n"
	      "  --t-end T                    final time (default 1)\n"
	      "  --every H                    output interval (default 0.01)\n"
	      "  --q0 v,v,...  --qd0 v,v,...  initial state (default: the model's, else 0)\n"
	      "  --set name=value[,...]       parameters and inputs by name\n"
	      "  --integrator cvode|rk4       (default cvode when built with SUNDIALS)\n"
	      "  --rtol R --atol A            CVODE tolerances (default 1e-10, 1e-12)\n"
	      "  --lmm adams|bdf              CVODE multistep method (default adams)\n"
	      "  --step H                     RK4 step (default min(every, 1e-3))\n"
	      "  --csv FILE                   write t,q,qd,T,V rows (with both: FILE and FILE_tmt)\n"
	      "  --plot FILE.png              draw q, qd and T+V of every method with gnuplot\n"
	      "  --strip FILE.png             a strip of stick figures through the bodies' centres\n"
	      "  --quiet                      only the summary\n"
	      "  --list                       the models of this build\n", f);
}

static void die(const char *fmt, const char *a, const char *b)
{
	fputs("eomsim: ", stderr);
	fprintf(stderr, fmt, a, b);
	fputc('\n', stderr);
	exit(2);
}

static double number(const char *opt, const char *s)
{
	char *end;
	errno = 0;
	double v = strtod(s, &end);
	if (end == s || *end || errno == ERANGE || !isfinite(v))
		die("%s: '%s' is not a finite number", opt, s);
	return v;
}

/* Comma-separated values of exactly n numbers. */
static void numbers(const char *opt, const char *s, double *out, int n,
                    const char *const *names)
{
	char *copy = strdup(s);
	int k = 0;
	for (char *tok = strtok(copy, ","); tok; tok = strtok(NULL, ","), k++)
		if (k < n)
			out[k] = number(opt, tok);
	if (k != n) {
		char want[256] = "";
		for (int i = 0; i < n; i++) {
			strncat(want, names[i], sizeof want - strlen(want) - 2);
			if (i + 1 < n)
				strncat(want, ",", sizeof want - strlen(want) - 1);
		}
		die("%s: expected one value for each of %s", opt, want);
	}
	free(copy);
}

static void set_values(Run *r, const char *s)
{
	const RtModel *m = r->model;
	char *copy = strdup(s);
	for (char *tok = strtok(copy, ","); tok; tok = strtok(NULL, ",")) {
		char *eq = strchr(tok, '=');
		if (!eq)
			die("--set: expected name=value, not '%s'%s", tok, "");
		*eq = 0;
		int found = 0;
		for (int i = 0; i < m->np && !found; i++)
			if (!strcmp(m->p_names[i], tok)) {
				r->p[i] = number("--set", eq + 1);
				found = 1;
			}
		for (int i = 0; i < m->nu && !found; i++)
			if (!strcmp(m->u_names[i], tok)) {
				r->u[i] = number("--set", eq + 1);
				found = 1;
			}
		if (!found) {
			char known[512] = "";
			for (int i = 0; i < m->np + m->nu; i++) {
				strncat(known, " ", sizeof known - strlen(known) - 1);
				strncat(known, i < m->np ? m->p_names[i] : m->u_names[i - m->np],
				        sizeof known - strlen(known) - 1);
			}
			die("--set: no parameter or input '%s'; the model has:%s", tok, known);
		}
	}
	free(copy);
}

static void parse(Run *r, int argc, char **argv)
{
	const char *model = NULL, *q0 = NULL, *qd0 = NULL, *set = NULL, *step = NULL;
	const char *method = "both";
	r->t_end = 1;
	r->every = 0.01;
	r->opt.integrator = rt_have_cvode() ? RT_CVODE : RT_RK4;
	r->opt.rtol = 1e-10;
	r->opt.atol = 1e-12;
	for (int i = 1; i < argc; i++) {
		const char *a = argv[i];
		if (!strcmp(a, "-h") || !strcmp(a, "--help")) {
			usage(stdout);
			exit(0);
		}
		if (!strcmp(a, "--list")) {
			for (int k = 0; rt_models[k]; k++)
				printf("%s\n", rt_models[k]->name);
			exit(0);
		}
		if (!strcmp(a, "--quiet")) {
			r->quiet = 1;
			continue;
		}
		if (a[0] != '-') {
			if (model)
				die("one model at a time ('%s' and '%s')", model, a);
			model = a;
			continue;
		}
		static const char *const valued[] = {"--method", "--t-end", "--every", "--q0", "--qd0",
		                                     "--set", "--integrator", "--rtol", "--atol",
		                                     "--step", "--csv", "--plot", "--strip", "--lmm", NULL};
		int known = 0;
		for (int k = 0; valued[k]; k++)
			known |= !strcmp(a, valued[k]);
		if (!known) {
			usage(stderr);
			die("unknown option '%s'%s", a, "");
		}
		if (i + 1 == argc)
			die("%s needs a value%s", a, "");
		const char *v = argv[++i];
		if (!strcmp(a, "--method"))
			method = v;
		else if (!strcmp(a, "--t-end"))
			r->t_end = number(a, v);
		else if (!strcmp(a, "--every"))
			r->every = number(a, v);
		else if (!strcmp(a, "--q0"))
			q0 = v;
		else if (!strcmp(a, "--qd0"))
			qd0 = v;
		else if (!strcmp(a, "--set"))
			set = v;
		else if (!strcmp(a, "--rtol"))
			r->opt.rtol = number(a, v);
		else if (!strcmp(a, "--atol"))
			r->opt.atol = number(a, v);
		else if (!strcmp(a, "--step"))
			step = v;
		else if (!strcmp(a, "--csv"))
			r->csv = v;
		else if (!strcmp(a, "--plot"))
			r->plot = v;
		else if (!strcmp(a, "--strip"))
			r->strip = v;
		else if (!strcmp(a, "--lmm")) {
			if (strcmp(v, "adams") && strcmp(v, "bdf"))
				die("--lmm takes adams or bdf, not '%s'%s", v, "");
			r->opt.lmm_bdf = !strcmp(v, "bdf");
		} else if (!strcmp(a, "--integrator")) {
			if (!strcmp(v, "rk4"))
				r->opt.integrator = RT_RK4;
			else if (!strcmp(v, "cvode")) {
				if (!rt_have_cvode())
					die("this build has no CVODE (SUNDIALS); use --integrator rk4%s%s", "", "");
				r->opt.integrator = RT_CVODE;
			} else
				die("--integrator takes cvode or rk4, not '%s'%s", v, "");
		}
	}
	if (!model) {
		usage(stderr);
		exit(2);
	}
	r->model = rt_find_model(model);
	if (!r->model) {
		char known[512] = "";
		for (int k = 0; rt_models[k]; k++) {
			strncat(known, " ", sizeof known - strlen(known) - 1);
			strncat(known, rt_models[k]->name, sizeof known - strlen(known) - 1);
		}
		die("no model '%s' in this build; the models are:%s", model, known);
	}
	if (!strcmp(method, "lagrange") || !strcmp(method, "both"))
		r->methods[r->nmethods++] = RT_LAGRANGE;
	if (!strcmp(method, "tmt") || !strcmp(method, "both"))
		r->methods[r->nmethods++] = RT_TMT;
	if (!r->nmethods)
		die("--method takes lagrange, tmt or both, not '%s'%s", method, "");
	if (!(r->t_end > 0))
		die("--t-end must be positive%s%s", "", "");
	if (!(r->every > 0))
		die("--every must be positive%s%s", "", "");
	if (r->t_end / r->every > 1e7)
		die("--every is too small for --t-end: more than 1e7 output times%s%s", "", "");
	if (!(r->opt.rtol > 0) || !(r->opt.atol > 0))
		die("--rtol and --atol must be positive%s%s", "", "");
	r->opt.step = step ? number("--step", step) : fmin(r->every, 1e-3);
	if (!(r->opt.step > 0))
		die("--step must be positive%s%s", "", "");
	const RtModel *m = r->model;
	r->q0 = calloc((size_t)m->nq + 1, sizeof(double));
	r->qd0 = calloc((size_t)m->nq + 1, sizeof(double));
	r->p = calloc((size_t)m->np + 1, sizeof(double));
	r->u = calloc((size_t)m->nu + 1, sizeof(double));
	memcpy(r->q0, m->q_init, sizeof(double) * (size_t)m->nq);
	memcpy(r->p, m->p_defaults, sizeof(double) * (size_t)m->np);
	memcpy(r->u, m->u_defaults, sizeof(double) * (size_t)m->nu);
	if (q0)
		numbers("--q0", q0, r->q0, m->nq, m->q_names);
	if (qd0) {
		const char *names[64];
		char buf[64][80];
		for (int i = 0; i < m->nq && i < 64; i++) {
			snprintf(buf[i], sizeof buf[i], "%s_dot", m->q_names[i]);
			names[i] = buf[i];
		}
		numbers("--qd0", qd0, r->qd0, m->nq, names);
	}
	if (set)
		set_values(r, set);
}

/* The CSV of method k: FILE for the first, FILE with _tmt before its extension for the second. */
static char *csv_name(const char *file, int k, const char *method)
{
	size_t n = strlen(file) + strlen(method) + 8;
	char *s = malloc(n);
	const char *dot = strrchr(file, '.');
	const char *slash = strrchr(file, '/');
	if (k == 0 || !dot || (slash && dot < slash)) {
		if (k == 0)
			snprintf(s, n, "%s", file);
		else
			snprintf(s, n, "%s_%s", file, method);
	} else {
		snprintf(s, n, "%.*s_%s%s", (int)(dot - file), file, method, dot);
	}
	return s;
}

typedef struct {
	char *path, *tmp;
	FILE *f;
} Csv;

static void csv_open(Csv *c, const char *path, const RtModel *m)
{
	c->path = strdup(path);
	c->tmp = malloc(strlen(path) + 16);
	sprintf(c->tmp, "%s.part", path);
	c->f = fopen(c->tmp, "w");
	if (!c->f) {
		fprintf(stderr, "eomsim: cannot write '%s': %s\n", c->tmp, strerror(errno));
		exit(1);
	}
	fputs("t", c->f);
	for (int i = 0; i < m->nq; i++)
		fprintf(c->f, ",%s", m->q_names[i]);
	for (int i = 0; i < m->nq; i++)
		fprintf(c->f, ",%s_dot", m->q_names[i]);
	fputs(",T,V\n", c->f);
}

static void csv_row(Csv *c, double t, const double *x, int n, const double *tv)
{
	fprintf(c->f, "%.17g", t);
	for (int i = 0; i < n; i++)
		fprintf(c->f, ",%.17g", x[i]);
	fprintf(c->f, ",%.17g,%.17g\n", tv[0], tv[1]);
}

/* Complete: rename into place.  Incomplete: keep what there is under the final name and say so. */
static int csv_close(Csv *c, int complete, double t)
{
	int bad = ferror(c->f) | (fclose(c->f) != 0);
	if (bad || rename(c->tmp, c->path) != 0) {
		fprintf(stderr, "eomsim: cannot write '%s': %s\n", c->path, strerror(errno));
		free(c->path);
		free(c->tmp);
		return -1;
	}
	if (!complete)
		fprintf(stderr, "eomsim: %s is incomplete: it holds the trajectory up to t = %.17g\n",
		        c->path, t);
	free(c->path);
	free(c->tmp);
	return 0;
}

/* A pipe to gnuplot, or NULL with *status 0 when gnuplot is not installed (which is said, with
 * how to get it) and -1 when it cannot be run. */
static FILE *open_gnuplot(const char *what, int *status)
{
	*status = 0;
	if (system("command -v gnuplot >/dev/null 2>&1") != 0) {
		fprintf(stderr, "eomsim: no %s: gnuplot is not installed (apt-get install gnuplot-nox)\n",
		        what);
		return NULL;
	}
	FILE *g = popen("gnuplot", "w");
	if (!g) {
		fprintf(stderr, "eomsim: cannot run gnuplot: %s\n", strerror(errno));
		*status = -1;
	}
	return g;
}

static int plot(const Run *r, char *const *csvs)
{
	const RtModel *m = r->model;
	int status;
	FILE *g = open_gnuplot("plot", &status);
	if (!g)
		return status;
	fprintf(g, "set terminal png size 1000,1000\nset output '%s'\n", r->plot);
	fprintf(g, "set datafile separator ','\nset key outside right\nset grid\nset termoption noenhanced\n");
	fprintf(g, "set multiplot layout 3,1 title '%s: %s'\n", m->name,
	        r->nmethods == 2 ? "Lagrange (lines) and TMT (points)" : m->methods[r->methods[0]].name);
	for (int panel = 0; panel < 3; panel++) {
		fprintf(g, "set xlabel 't'\nset ylabel '%s'\nplot ",
		        panel == 0 ? "q" : panel == 1 ? "qdot" : "T + V");
		int first = 1;
		for (int k = 0; k < r->nmethods; k++) {
			const char *style = k == 0 ? "with lines lw 2" : "with points pt 7 ps 0.4";
			const char *mn = m->methods[r->methods[k]].name;
			if (panel == 2) {
				fprintf(g, "%s'%s' using 1:($%d+$%d) %s title 'T+V %s'", first ? "" : ", ",
				        csvs[k], 2 * m->nq + 2, 2 * m->nq + 3, style, mn);
				first = 0;
				continue;
			}
			for (int i = 0; i < m->nq; i++) {
				fprintf(g, "%s'%s' using 1:%d %s title '%s%s %s'", first ? "" : ", ", csvs[k],
				        2 + i + panel * m->nq, style, m->q_names[i], panel ? "_dot" : "", mn);
				first = 0;
			}
		}
		fputc('\n', g);
	}
	fputs("unset multiplot\n", g);
	if (pclose(g) != 0) {
		fprintf(stderr, "eomsim: gnuplot failed on %s\n", r->plot);
		return -1;
	}
	return 0;
}

/* Stick figures: a polyline from the origin through the bodies' centres of mass, one frame per
 * snapshot, side by side; xy holds STRIP_FRAMES frames of 2 * nbodies values. */
static int strip(const Run *r, const double *xy, const double *times, int nframes)
{
	const RtModel *m = r->model;
	int nb = m->nbodies;
	double lo = 0, hi = 0, ylo = 0, yhi = 0;
	for (int k = 0; k < nframes * nb; k++) {
		lo = fmin(lo, xy[2 * k]);
		hi = fmax(hi, xy[2 * k]);
		ylo = fmin(ylo, xy[2 * k + 1]);
		yhi = fmax(yhi, xy[2 * k + 1]);
	}
	double gap = (hi - lo) * 1.3 + 0.1 * (yhi - ylo) + 1e-9;
	int status;
	FILE *g = open_gnuplot("strip", &status);
	if (!g)
		return status;
	fprintf(g, "set terminal png size 1200,360\nset output '%s'\nset termoption noenhanced\n",
	        r->strip);
	fprintf(g, "set size ratio -1\nunset key\nunset ytics\nunset xtics\n");
	fprintf(g, "set title '%s (%s): origin and centres of mass, %d snapshots'\n", m->name,
	        m->methods[r->methods[0]].name, nframes);
	for (int f = 0; f < nframes; f++)
		fprintf(g, "set label %d 't = %.3g' at %.17g,%.17g center\n", f + 1, times[f],
		        f * gap, ylo - 0.14 * (yhi - ylo + 1e-9));
	fprintf(g, "set yrange [%.17g:%.17g]\n", ylo - 0.25 * (yhi - ylo + 1e-9),
	        yhi + 0.1 * (yhi - ylo + 1e-9));
	fprintf(g, "plot '-' with linespoints lw 2 pt 7 ps 1.2\n");
	for (int f = 0; f < nframes; f++) {
		fprintf(g, "%.17g 0\n", f * gap);
		for (int b = 0; b < nb; b++)
			fprintf(g, "%.17g %.17g\n", f * gap + xy[2 * (f * nb + b)], xy[2 * (f * nb + b) + 1]);
		fputs("\n", g);
	}
	fputs("e\n", g);
	if (pclose(g) != 0) {
		fprintf(stderr, "eomsim: gnuplot failed on %s\n", r->strip);
		return -1;
	}
	return 0;
}

static void print_state(const RtModel *m, const char *label, const double *x)
{
	printf("final state (%s):%*s", label, (int)(9 - strlen(label)), "");
	for (int i = 0; i < 2 * m->nq; i++)
		printf("%s%s%s = %.10g", i ? ", " : "", m->q_names[i % m->nq], i < m->nq ? "" : "_dot",
		       x[i]);
	putchar('\n');
}

int main(int argc, char **argv)
{
	Run r = {0};
	parse(&r, argc, argv);
	const RtModel *m = r.model;
	int nm = r.nmethods, n = 2 * m->nq;
	RtSim sims[RT_NMETHODS];
	Csv csv[RT_NMETHODS];
	char *csvs[RT_NMETHODS] = {0};
	double e0[RT_NMETHODS], drift[RT_NMETHODS] = {0}, tmax[RT_NMETHODS] = {0};
	for (int k = 0; k < nm; k++) {
		if (rt_sim_init(&sims[k], m, r.methods[k], r.p, r.u, r.q0, r.qd0, &r.opt)) {
			fprintf(stderr, "eomsim: %s\n", sims[k].error);
			return 1;
		}
		if (r.csv || r.plot) {
			char tmpl[4096];
			snprintf(tmpl, sizeof tmpl, "%s", r.csv ? r.csv : r.plot);
			if (!r.csv) {   /* the plot needs data: next to the picture */
				char *dot = strrchr(tmpl, '.');
				if (dot)
					strcpy(dot, ".csv");
			}
			csvs[k] = csv_name(tmpl, k, m->methods[r.methods[k]].name);
			csv_open(&csv[k], csvs[k], m);
		}
	}
	if (!r.quiet) {
		printf("eomsim %s: method %s, ", m->name, nm == 2 ? "both" : m->methods[r.methods[0]].name);
		if (r.opt.integrator == RT_CVODE)
			printf("integrator CVODE (%s, rtol %g, atol %g)", r.opt.lmm_bdf ? "BDF" : "Adams",
			       r.opt.rtol, r.opt.atol);
		else
			printf("integrator RK4 (step %g)", r.opt.step);
		printf(", t = 0 .. %g every %g\n", r.t_end, r.every);
		printf("%10s", "t");
		for (int i = 0; i < n; i++) {
			char h[80];
			snprintf(h, sizeof h, "%s%s", m->q_names[i % m->nq], i < m->nq ? "" : "_dot");
			printf(" %13s", h);
		}
		printf(" %13s%s\n", "T+V", nm == 2 ? "   |lag - tmt|" : "");
	}
	long nout = (long)floor(r.t_end / r.every + 1e-9);
	if ((double)nout * r.every < r.t_end * (1 - 1e-12))
		nout++;
	long print_every = nout > 10 ? nout / 10 : 1;
	int nframes = 0;
	double *frames = r.strip ? calloc((size_t)(STRIP_FRAMES * 2 * m->nbodies), sizeof *frames) : NULL;
	double frame_t[STRIP_FRAMES];
	double maxdiff = 0, maxdiff_t = 0;
	int failed = 0;
	double t_done = 0;
	for (long k = 0; k <= nout && !failed; k++) {
		double t = k == nout ? r.t_end : (double)k * r.every;
		double tv[RT_NMETHODS][2];
		for (int j = 0; j < nm; j++) {
			if (k > 0 && rt_sim_advance(&sims[j], t)) {
				fprintf(stderr, "eomsim: %s\n", sims[j].error);
				failed = 1;
				break;
			}
			m->energy(sims[j].x, sims[j].x + m->nq, r.p, tv[j]);
			double e = tv[j][0] + tv[j][1];
			if (k == 0)
				e0[j] = e;
			tmax[j] = fmax(tmax[j], fabs(tv[j][0]));
			drift[j] = fmax(drift[j], fabs(e - e0[j]));
			if (csvs[j])
				csv_row(&csv[j], t, sims[j].x, n, tv[j]);
		}
		if (failed)
			break;
		t_done = t;
		if (frames && nframes < STRIP_FRAMES &&
		    k == (long)((double)nframes * (double)nout / (STRIP_FRAMES - 1) + 0.5)) {
			m->positions(sims[0].x, r.p, frames + 2 * m->nbodies * nframes);
			frame_t[nframes++] = t;
		}
		double d = 0;
		if (nm == 2)
			for (int i = 0; i < n; i++)
				d = fmax(d, fabs(sims[0].x[i] - sims[1].x[i]));
		if (d > maxdiff) {
			maxdiff = d;
			maxdiff_t = t;
		}
		if (!r.quiet && (k % print_every == 0 || k == nout)) {
			printf("%10.4f", t);
			for (int i = 0; i < n; i++)
				printf(" %13.6g", sims[0].x[i]);
			printf(" %13.8g", tv[0][0] + tv[0][1]);
			if (nm == 2)
				printf("   %.3g", d);
			putchar('\n');
		}
	}
	int status = failed;
	for (int j = 0; j < nm; j++)
		if (csvs[j] && csv_close(&csv[j], !failed, t_done))
			status = 1;
	if (failed) {
		free(frames);
		return 1;
	}
	for (int j = 0; j < nm; j++)
		print_state(m, m->methods[r.methods[j]].name, sims[j].x);
	printf("energy drift (largest |T+V - E0| / max(|E0|, max T)):");
	for (int j = 0; j < nm; j++)
		printf(" %s %.3g", m->methods[r.methods[j]].name,
		       drift[j] / fmax(fmax(fabs(e0[j]), tmax[j]), 1e-300));
	putchar('\n');
	if (nm == 2 && maxdiff > 0)
		printf("Lagrange-TMT difference: largest %.3g over %ld output times (at t = %g)\n", maxdiff,
		       nout + 1, maxdiff_t);
	else if (nm == 2)
		printf("Lagrange-TMT difference: 0 at all %ld output times (identical trajectories)\n",
		       nout + 1);
	for (int j = 0; j < nm; j++) {
		RtStats *s = &sims[j].stats;
		if (r.opt.integrator == RT_CVODE)
			printf("CVODE statistics (%s): %ld steps, %ld rhs evaluations, %ld Jacobian "
			       "evaluations (%ld rhs for them), %ld error test failures, %ld nonlinear "
			       "iterations, %ld convergence failures, last order %d, last step %.3g\n",
			       m->methods[r.methods[j]].name, s->steps, s->rhs_evals, s->jac_evals,
			       s->lin_rhs_evals, s->err_test_fails, s->nonlin_iters, s->nonlin_fails,
			       s->order, s->last_step);
		else
			printf("RK4 statistics (%s): %ld steps, %ld rhs evaluations\n",
			       m->methods[r.methods[j]].name, s->steps, s->rhs_evals);
	}
	for (int j = 0; j < nm; j++)
		if (csvs[j])
			printf("wrote %s (%s)\n", csvs[j], m->methods[r.methods[j]].name);
	if (r.plot && !status) {
		if (plot(&r, csvs))
			status = 1;
		else if (access(r.plot, F_OK) == 0)
			printf("wrote %s\n", r.plot);
	}
	if (r.strip && !status) {
		if (strip(&r, frames, frame_t, nframes))
			status = 1;
		else if (access(r.strip, F_OK) == 0)
			printf("wrote %s\n", r.strip);
	}
	free(frames);
	for (int j = 0; j < nm; j++) {
		rt_sim_free(&sims[j]);
		free(csvs[j]);
	}
	free(r.q0);
	free(r.qd0);
	free(r.p);
	free(r.u);
	return status;
}
