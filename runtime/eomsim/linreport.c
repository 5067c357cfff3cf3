/*
 * linreport.c: the linearization and the LQR gain in words and as JSON, for eomsim
 * --linearize, and --linearize --sweep.
 *
 * Requires: linreport.h, json.h (the JSON), gnuplot.h (the sweep's picture), gait.h
 *   (rt_sweep_count), an RtLinear filled by rt_linearize_with (and rt_lqr), rt_sim_init (the
 *   velocities lines' consistent rates).
 * Produces: the text (matrices row by row with %.17g, -0 written as 0; eigenvalues as re or
 *   re +- im i; the independent coordinates and speeds of a constrained model; K also as a C
 *   array to paste into a controller) and the JSON object; the rates a model's velocities
 *   lines start from (linreport_model_rates); the sweep of a parameter (linreport_sweep: the
 *   eigenvalues sorted at every value, with those rates re-evaluated at each when they are
 *   the model's, the stable intervals' ends by bisection) and its text, CSV, picture and JSON
 *   key.
 * Breaks: nothing.
 */
#include "linreport.h"
#include "json.h"
#include "gnuplot.h"
#include "gait.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static void row(FILE *f, const double *v, int n, const char *open, const char *sep,
                const char *close)
{
	fputs(open, f);
	for (int j = 0; j < n; j++)
		fprintf(f, "%s%.17g", j ? sep : "", v[j] + 0.0);   /* + 0.0: no "-0" */
	fputs(close, f);
}

static void eig_text(FILE *f, const double *wr, const double *wi, int n)
{
	for (int i = 0; i < n; i++) {
		if (wi[i] == 0)
			fprintf(f, "  %.17g\n", wr[i] + 0.0);
		else
			fprintf(f, "  %.17g %c %.17gi\n", wr[i] + 0.0, wi[i] < 0 ? '-' : '+', fabs(wi[i]));
	}
}

void linreport_print(FILE *f, const RtModel *m, int method, const RtLinear *L)
{
	int n = L->n, nu = L->nu;
	char name[128];
	fprintf(f, "linearization of %s (%s), state x = (", m->name, m->methods[method].name);
	for (int i = 0; i < n; i++)
		fprintf(f, "%s%s", i ? ", " : "", rt_linear_state_name(L, m, i, name, sizeof name));
	fputs("), inputs (", f);
	for (int i = 0; i < nu; i++)
		fprintf(f, "%s%s", i ? ", " : "", m->u_names[i]);
	fputs(")\n", f);
	if (m->nconstraints || m->nvelocity) {
		fputs("independent coordinates: ", f);
		for (int i = 0; i < L->nind; i++)
			fprintf(f, "%s%s", i ? ", " : "", m->q_names[L->independent[i]]);
		fprintf(f, " (of %d, under %d constraints); A and B by Ridders' extrapolation of "
		        "central differences, estimated error %.2g of their largest entry\n", m->nq,
		        m->nconstraints, L->fd_error);
	}
	if (m->nvelocity) {
		fputs("independent speeds: the rates of ", f);
		for (int i = 0; i < L->nspeeds; i++)
			fprintf(f, "%s%s", i ? ", " : "", m->q_names[L->speeds[i]]);
		fprintf(f, " (under %d constraints on positions and %d on velocities; x's coordinates' "
		        "rates follow from them and the coordinates)\n", m->nconstraints, m->nvelocity);
	}
	fprintf(f, "equilibrium: %s (largest |xdot| %.3g, tolerance %g)\n",
	        L->equilibrium ? "true" : "false", L->xdot_max, RT_EQUILIBRIUM_TOL);
	if (L->n < L->full_n)
		fprintf(f, "steady in the states kept: %s (largest of their |xdot| %.3g)\n",
		        L->steady ? "true" : "false", L->kept_xdot_max);
	fprintf(f, "A (%d x %d):\n", n, n);
	for (int i = 0; i < n; i++)
		row(f, L->A + i * n, n, "  ", "  ", "\n");
	fprintf(f, "B (%d x %d):\n", n, nu);
	for (int i = 0; i < n && nu; i++)
		row(f, L->B + i * nu, nu, "  ", "  ", "\n");
	fputs("eigenvalues of A:\n", f);
	eig_text(f, L->wr, L->wi, n);
	if (nu)
		fprintf(f, "controllability: rank %d of %d (singular values of [B, AB, ..., A^%d B] "
		        "above %.3g)\n", L->ctrb_rank, n, n - 1, L->ctrb_tol);
	else
		fputs("controllability: no inputs\n", f);
	if (nu && L->stabilisable)
		fprintf(f, "stabilisable: yes (rank [A - lambda I, B] = %d at every eigenvalue with real "
		        "part not below -%g |A|_1 = %.3g)\n", n, RT_STABILITY_TOL,
		        -RT_STABILITY_TOL * L->stab_scale);
	else if (nu)
		fprintf(f, "stabilisable: no: %s\n", L->stab_why);
	if (!L->have_lqr)
		return;
	fprintf(f, "LQR gain K (%d x %d), u = -K x:\n", nu, n);
	for (int k = 0; k < nu; k++)
		row(f, L->K + k * n, n, "  ", "  ", "\n");
	fprintf(f, "Riccati residual: %.1e (relative)\n", L->riccati_residual);
	fprintf(f, "closed-loop eigenvalues of A - B K (%s):\n", L->cl_stable ? "all stable" :
	        "NOT all stable");
	eig_text(f, L->cl_wr, L->cl_wi, n);
	fprintf(f, "static const double %s_K[%d][%d] = {\n", m->name, nu, n);
	for (int k = 0; k < nu; k++)
		row(f, L->K + k * n, n, "\t{", ", ", k + 1 < nu ? "},\n" : "}\n");
	fputs("};\n", f);
}

/* rows arrays of cols numbers each, row-major, as an array of arrays. */
static void json_matrix(FILE *f, const double *a, int rows, int cols)
{
	JsonList l;
	json_open(&l, f, '[', NULL);
	for (int i = 0; i < rows; i++) {
		json_next(&l, 0);
		json_numbers(f, a + i * cols, cols);
	}
	json_close(&l);
}

void linreport_json(FILE *f, const RtModel *m, int method, const RtLinear *L, const double *q,
                    const double *qd, const double *u, const LinSweep *sw)
{
	int n = L->n, nu = L->nu;
	JsonList o, e;
	json_open(&o, f, '{', " ");
	json_key(&o, 0, "model");
	json_string(f, m->name);
	json_key(&o, 0, "method");
	json_string(f, m->methods[method].name);
	json_key(&o, 0, "q");
	json_numbers(f, q, m->nq);
	json_key(&o, 0, "qd");
	json_numbers(f, qd, m->nq);
	json_key(&o, 0, "u");
	json_numbers(f, u, nu);
	json_key(&o, 0, "states");
	json_open(&e, f, '[', NULL);
	for (int i = 0; i < n; i++) {
		char name[128];
		json_next(&e, 0);
		json_string(f, rt_linear_state_name(L, m, i, name, sizeof name));
	}
	json_close(&e);
	json_key(&o, 1, "A");
	json_matrix(f, L->A, n, n);
	json_key(&o, 1, "B");
	json_matrix(f, L->B, n, nu);
	json_key(&o, 1, "eigenvalues");
	json_open(&e, f, '[', NULL);
	for (int i = 0; i < n; i++) {
		double pair[2] = {L->wr[i], L->wi[i]};
		json_next(&e, 0);
		json_numbers(f, pair, 2);
	}
	json_close(&e);
	json_key(&o, 1, "equilibrium");
	json_bool(f, L->equilibrium);
	if (sw) {
		JsonList w, v, x;
		json_key(&o, 1, "sweep");
		json_open(&w, f, '{', "  ");
		json_key(&w, 0, "parameter");
		json_string(f, m->p_names[sw->param]);
		json_key(&w, 1, "values");
		json_numbers(f, sw->values, sw->count);
		json_key(&w, 1, "eigenvalues");
		json_open(&v, f, '[', "    ");
		for (int k = 0; k < sw->count; k++) {
			json_next(&v, 1);
			json_open(&x, f, '[', NULL);
			for (int i = 0; i < sw->n; i++) {
				double pair[2] = {sw->wr[k * sw->n + i], sw->wi[k * sw->n + i]};
				json_next(&x, 0);
				json_numbers(f, pair, 2);
			}
			json_close(&x);
		}
		json_close(&v);
		json_key(&w, 1, "stable_intervals");
		json_open(&v, f, '[', NULL);
		for (int k = 0; k < sw->nintervals; k++) {
			json_next(&v, 0);
			json_numbers(f, sw->intervals + 2 * k, 2);
		}
		json_close(&v);
		json_close(&w);
	}
	json_close(&o);
	fputc('\n', f);
}

int linreport_model_rates(const RtModel *m, int method, const double *p, const double *u,
                          const double *q, double *qd, char *err, size_t errsize)
{
	if (!m->velocities)
		return 0;
	m->velocities(p, qd);
	if (!m->nconstraints && !m->nvelocity)
		return 0;
	RtSim sim;
	int bad = rt_sim_init(&sim, m, method, p, u, q, NULL, NULL);
	if (bad)
		snprintf(err, errsize, "the initial rates of the velocities lines: %s", sim.error);
	else
		memcpy(qd, sim.x + m->nq, sizeof *qd * (size_t)m->nq);
	rt_sim_free(&sim);
	return bad ? -1 : 0;
}

/* ---- --linearize --sweep ---- */

static int by_eigenvalue(const void *a, const void *b)
{
	const double *x = a, *y = b;
	if (x[0] != y[0])
		return x[0] < y[0] ? -1 : 1;
	return (x[1] > y[1]) - (x[1] < y[1]);
}

/* The largest real part of A's eigenvalues with p[param] = v, sorted pairs into pairs (2 n);
 * 0, or -1 with s->error. */
static int at_value(LinSweep *s, const RtModel *m, int method, double *p, const double *u,
                    const double *q, const double *qd, const RtLinOptions *o, double v,
                    double *maxre, double *pairs)
{
	RtLinear L;
	double keep = p[s->param];
	p[s->param] = v;
	double rates[RT_SWEEP_NQ];
	int bad = 0;
	memset(&L, 0, sizeof L);
	if (s->qd_model) {
		memcpy(rates, qd, sizeof *rates * (size_t)m->nq);
		bad = linreport_model_rates(m, method, p, u, q, rates, L.error, sizeof L.error);
		qd = rates;
	}
	if (!bad)
		bad = rt_linearize_with(&L, m, method, p, u, q, qd, o);
	p[s->param] = keep;
	if (!bad && s->n && L.n != s->n) {
		snprintf(L.error, sizeof L.error, "x has %d states here, %d at the first value", L.n,
		         s->n);
		bad = 1;
	}
	if (bad) {
		snprintf(s->error, sizeof s->error, "%s=%.17g: %s", m->p_names[s->param], v, L.error);
		rt_linear_free(&L);
		return -1;
	}
	*maxre = -HUGE_VAL;
	for (int i = 0; i < L.n; i++) {
		pairs[2 * i] = L.wr[i] + 0.0;
		pairs[2 * i + 1] = L.wi[i] + 0.0;
		*maxre = fmax(*maxre, L.wr[i]);
	}
	qsort(pairs, (size_t)L.n, 2 * sizeof *pairs, by_eigenvalue);
	rt_linear_free(&L);
	return 0;
}

int linreport_sweep(LinSweep *s, const RtModel *m, int method, double *p, const double *u,
                    const double *q, const double *qd, const RtLinOptions *o, int param,
                    double from, double to, double step, int qd_model)
{
	memset(s, 0, sizeof *s);
	s->param = param;
	s->qd_model = qd_model && m->velocities;
	if (s->qd_model && m->nq > RT_SWEEP_NQ) {
		snprintf(s->error, sizeof s->error, "model '%s' has more than %d coordinates",
		         m->name, RT_SWEEP_NQ);
		return -1;
	}
	long count = rt_sweep_count(from, to, step);
	if (count < 1) {
		snprintf(s->error, sizeof s->error, "no values to sweep");
		return -1;
	}
	/* the first value fixes the independent coordinates and the coordinates kept */
	RtLinear L0;
	double keep = p[param];
	p[param] = from;
	double rates[RT_SWEEP_NQ];
	int bad = 0;
	memset(&L0, 0, sizeof L0);
	if (s->qd_model) {
		memcpy(rates, qd, sizeof *rates * (size_t)m->nq);
		bad = linreport_model_rates(m, method, p, u, q, rates, L0.error, sizeof L0.error);
	}
	if (!bad)
		bad = rt_linearize_with(&L0, m, method, p, u, q, s->qd_model ? rates : qd, o);
	p[param] = keep;
	if (bad) {
		snprintf(s->error, sizeof s->error, "%s=%.17g: %s", m->p_names[param], from, L0.error);
		rt_linear_free(&L0);
		return -1;
	}
	int n = L0.n, nq = m->nq;
	RtLinOptions fixed = o ? *o : (RtLinOptions){0};
	int *idx = calloc((size_t)(2 * nq) + 1, sizeof *idx);
	size_t need = (size_t)count * (size_t)(1 + 2 * n + 2) + (size_t)(2 * n);
	double *w = calloc(need, sizeof *w);
	s->mem = w;
	if (!idx || !w) {
		free(idx);
		rt_linear_free(&L0);
		snprintf(s->error, sizeof s->error, "out of memory");
		return -1;
	}
	if (m->nconstraints) {
		memcpy(idx, L0.independent, sizeof *idx * (size_t)L0.nind);
		fixed.independent = idx;
		fixed.nindependent = L0.nind;
	}
	int *sidx = NULL;
	if (m->nvelocity) {
		sidx = calloc((size_t)L0.nspeeds + 1, sizeof *sidx);
		if (!sidx) {
			free(idx);
			rt_linear_free(&L0);
			snprintf(s->error, sizeof s->error, "out of memory");
			return -1;
		}
		memcpy(sidx, L0.speeds, sizeof *sidx * (size_t)L0.nspeeds);
		fixed.independent_speeds = sidx;
		fixed.nindependent_speeds = L0.nspeeds;
	}
	if (!fixed.states) {
		memcpy(idx + nq, L0.state_q, sizeof *idx * (size_t)L0.nxq);
		fixed.keep_q = idx + nq;
		fixed.nkeep_q = L0.nxq;
	}
	rt_linear_free(&L0);
	s->n = n;
	s->count = (int)count;
	s->values = w, w += count;
	s->wr = w, w += count * n;
	s->wi = w, w += count * n;
	s->intervals = w, w += 2 * count;
	double *pairs = w, *maxre = calloc((size_t)count, sizeof *maxre);
	if (!maxre) {
		free(idx);
		free(sidx);
		snprintf(s->error, sizeof s->error, "out of memory");
		return -1;
	}
	int status = 0;
	for (long k = 0; k < count && !status; k++) {
		double v = k == count - 1 && fabs(from + (double)k * step - to) < 1e-9 * step ? to :
		           from + (double)k * step;
		s->values[k] = v;
		status = at_value(s, m, method, p, u, q, qd, &fixed, v, &maxre[k], pairs);
		for (int i = 0; i < n && !status; i++) {
			s->wr[k * n + i] = pairs[2 * i];
			s->wi[k * n + i] = pairs[2 * i + 1];
		}
	}
	/* the stable intervals: every change between neighbours bisected */
	double start = 0;
	int open = 0;
	for (long k = 0; k < count && !status; k++) {
		int st = maxre[k] < 0;
		if (k == 0 || st == open) {
			if (k == 0 && st)
				start = s->values[0];
			open = k == 0 ? st : open;
			continue;
		}
		double a = s->values[k - 1], b = s->values[k], mr;
		while (b - a > LINREPORT_BISECT_TOL && !status) {
			double c = 0.5 * (a + b);
			if (c <= a || c >= b)
				break;
			status = at_value(s, m, method, p, u, q, qd, &fixed, c, &mr, pairs);
			if ((mr < 0) == open)
				a = c;
			else
				b = c;
		}
		double end = 0.5 * (a + b);
		if (open) {
			s->intervals[2 * s->nintervals] = start;
			s->intervals[2 * s->nintervals++ + 1] = end;
		} else
			start = end;
		open = st;
	}
	if (!status && open) {
		s->intervals[2 * s->nintervals] = start;
		s->intervals[2 * s->nintervals++ + 1] = s->values[count - 1];
	}
	free(maxre);
	free(idx);
	free(sidx);
	return status;
}

void linreport_sweep_free(LinSweep *s)
{
	free(s->mem);
	s->mem = NULL;
}

void linreport_sweep_print(FILE *f, const RtModel *m, const LinSweep *s)
{
	const char *name = m->p_names[s->param];
	fprintf(f, "sweep of %s from %.17g to %.17g: %d values, %d eigenvalues each\n", name,
	        s->values[0], s->values[s->count - 1], s->count, s->n);
	if (!s->nintervals)
		fputs("stable intervals (every eigenvalue with a negative real part): none\n", f);
	else
		fputs("stable intervals (every eigenvalue with a negative real part; inner ends by "
		      "bisection to 1e-10):\n", f);
	for (int k = 0; k < s->nintervals; k++)
		fprintf(f, "  %.17g <= %s <= %.17g\n", s->intervals[2 * k], name,
		        s->intervals[2 * k + 1]);
}

void linreport_sweep_csv(FILE *f, const RtModel *m, const LinSweep *s)
{
	fputs(m->p_names[s->param], f);
	for (int i = 0; i < s->n; i++)
		fprintf(f, ",re%d,im%d", i + 1, i + 1);
	fputc('\n', f);
	for (int k = 0; k < s->count; k++) {
		fprintf(f, "%.17g", s->values[k]);
		for (int i = 0; i < s->n; i++)
			fprintf(f, ",%.17g,%.17g", s->wr[k * s->n + i], s->wi[k * s->n + i]);
		fputc('\n', f);
	}
}

int linreport_sweep_png(const RtModel *m, const LinSweep *s, const char *png, char *err,
                        size_t errsize)
{
	char *text = NULL;
	size_t len = 0;
	FILE *g = open_memstream(&text, &len);
	if (!g) {
		snprintf(err, errsize, "out of memory");
		return -1;
	}
	fputs("set terminal pngcairo size 900,800 font ',10'\nset output ", g);
	gp_string(g, png);
	fputs("\nset termoption noenhanced\nset grid\nset key off\n$eig << EOD\n", g);
	for (int k = 0; k < s->count; k++) {
		fprintf(g, "%.17g", s->values[k]);
		for (int i = 0; i < s->n; i++)
			fprintf(g, " %.17g %.17g", s->wr[k * s->n + i], s->wi[k * s->n + i]);
		fputc('\n', g);
	}
	fputs("EOD\nset multiplot layout 2,1 title ", g);
	char title[256];
	snprintf(title, sizeof title, "%s: eigenvalues of A against %s", m->name,
	         m->p_names[s->param]);
	gp_string(g, title);
	fputs("\nset xlabel ", g);
	gp_string(g, m->p_names[s->param]);
	fputs("\nset ylabel 'real part (1/s)'\n", g);
	for (int k = 0; k < s->nintervals; k++)
		fprintf(g, "set object %d rect from %.17g, graph 0 to %.17g, graph 1 behind fc rgb "
		        "'#e6f2e6' fs solid noborder\n", k + 1, s->intervals[2 * k],
		        s->intervals[2 * k + 1]);
	fprintf(g, "plot for [i=1:%d] $eig using 1:(column(2*i)) with points pt 7 ps 0.4 lc rgb "
	        "'#1f4e99', 0 with lines lc rgb '#000000'\n", s->n);
	fputs("unset object\nset ylabel 'imaginary part (1/s)'\n", g);
	fprintf(g, "plot for [i=1:%d] $eig using 1:(column(2*i+1)) with points pt 7 ps 0.4 lc rgb "
	        "'#c0392b'\nunset multiplot\n", s->n);
	return gp_run_stream(g, &text, &len, "the eigenvalue plot", err, errsize);
}
