/*
 * linreport.c: the linearization and the LQR gain in words and as JSON, for eomsim
 * --linearize.
 *
 * Requires: linreport.h, json.h (the JSON), an RtLinear filled by rt_linearize (and rt_lqr).
 * Produces: the text (matrices row by row with %.17g, -0 written as 0; eigenvalues as re or
 *   re +- im i; K also as a C array to paste into a controller) and the JSON object.
 * Breaks: nothing.
 */
#include "linreport.h"
#include "json.h"

#include <math.h>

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
	int n = L->n, nu = L->nu, nq = n / 2;
	fprintf(f, "linearization of %s (%s), state x = (", m->name, m->methods[method].name);
	for (int i = 0; i < n; i++)
		fprintf(f, "%s%s%s", i ? ", " : "", m->q_names[i % nq], i < nq ? "" : "_dot");
	fputs("), inputs (", f);
	for (int i = 0; i < nu; i++)
		fprintf(f, "%s%s", i ? ", " : "", m->u_names[i]);
	fputs(")\n", f);
	fprintf(f, "equilibrium: %s (largest |xdot| %.3g, tolerance %g)\n",
	        L->equilibrium ? "true" : "false", L->xdot_max, RT_EQUILIBRIUM_TOL);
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
                    const double *qd, const double *u)
{
	int n = L->n, nu = L->nu;
	JsonList o, e;
	json_open(&o, f, '{', " ");
	json_key(&o, 0, "model");
	json_string(f, m->name);
	json_key(&o, 0, "method");
	json_string(f, m->methods[method].name);
	json_key(&o, 0, "q");
	json_numbers(f, q, n / 2);
	json_key(&o, 0, "qd");
	json_numbers(f, qd, n / 2);
	json_key(&o, 0, "u");
	json_numbers(f, u, nu);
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
	json_close(&o);
	fputc('\n', f);
}
