/*
 * check.c: the cross-check of the two derivations, cell by cell.
 *
 * Requires: the raw and the canonical Eoms of both methods.  Produces: a table on out and the
 * number of cells that differ.  Canonical forms decide equality exactly for trig polynomials;
 * where a form holds atoms (sqrt, exp, ...), unequal forms may still be equal expressions, and
 * the raw cells are then compared at random points.
 */
#include "eomgen.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define POINTS 200

static uint64_t rng = 0x9e3779b97f4a7c15ull;

static double uniform(double lo, double hi)
{
	rng ^= rng << 13;
	rng ^= rng >> 7;
	rng ^= rng << 17;
	return lo + (hi - lo) * (double)(rng >> 11) / 9007199254740992.0;
}

/* Random values of every symbol: parameters positive, so that sqrt and log stay defined. */
static void random_point(double *vals, int n)
{
	for (int s = 0; s < n; s++) {
		switch (ex_sym_info(s)->cls) {
		case SYM_Q: vals[s] = uniform(-1.5, 1.5); break;
		case SYM_QD: vals[s] = uniform(-2, 2); break;
		case SYM_P: vals[s] = uniform(0.5, 2); break;
		case SYM_U: vals[s] = uniform(-1, 1); break;
		case SYM_PI: vals[s] = EX_PI; break;
		}
	}
}

/* Number of points where both are finite and agree, or -1 at the first disagreement. */
static int numeric_agree(Node *a, Node *b)
{
	int n = ex_nsyms(), ok = 0;
	double *vals = malloc(sizeof *vals * (size_t)n);
	if (!vals)
		fatal("out of memory");
	Eval ev;
	eval_begin(&ev, vals);
	for (int k = 0; k < POINTS; k++) {
		random_point(vals, n);
		ev.cur++;
		double x = eval(&ev, a), y = eval(&ev, b);
		if (!isfinite(x) || !isfinite(y))
			continue;
		double scale = fmax(1.0, fmax(fabs(x), fabs(y)));
		if (fabs(x - y) > 1e-9 * scale) {
			ok = -1;
			break;
		}
		ok++;
	}
	eval_end(&ev);
	free(vals);
	return ok;
}

static void cell_name(Str *s, const Model *m, int i, int j)
{
	if (j < 0)
		str_printf(s, "F[%s]", ex_sym_info(m->q[i].sym)->name);
	else
		str_printf(s, "M[%s,%s]", ex_sym_info(m->q[i].sym)->name, ex_sym_info(m->q[j].sym)->name);
}

int check_eoms(FILE *out, const Model *m, const Eom *a, const Eom *b, const Eom *ca,
               const Eom *cb)
{
	int n = m->nq, differ = 0, numeric = 0;
	fprintf(out, "model %s: %d coordinates, %d bodies\n", m->name, n, m->nbodies);
	fprintf(out, "raw derivations (DAG nodes of M and F): %s %zu, %s %zu\n\n", a->method,
	        a->raw_size, b->method, b->raw_size);
	int width = 4;
	for (int i = 0; i < n; i++)
		for (int j = -1; j < n; j++) {
			Str s = {0};
			cell_name(&s, m, i, j);
			if ((int)s.len > width)
				width = (int)s.len;
		}
	fprintf(out, "%-*s  %9s  %9s  %6s  %s\n", width, "cell", a->method, b->method, "terms",
	        "agreement");
	for (int c = 0; c < n * n + n; c++) {
		int i = c < n * n ? c / n : c - n * n, j = c < n * n ? c % n : -1;
		Node *ra = c < n * n ? a->M[c] : a->F[i], *rb = c < n * n ? b->M[c] : b->F[i];
		Node *xa = c < n * n ? ca->M[c] : ca->F[i], *xb = c < n * n ? cb->M[c] : cb->F[i];
		Str name = {0};
		cell_name(&name, m, i, j);
		const char *verdict;
		char buf[128];
		if (xa == xb) {
			verdict = "equal (canonical form)";
		} else if (!canon_has_atoms(xa) && !canon_has_atoms(xb)) {
			verdict = "DIFFER";
			differ++;
		} else {
			int k = numeric_agree(ra, rb);
			numeric++;
			if (k > 0) {
				snprintf(buf, sizeof buf, "equal numerically at %d points (outside the "
				         "trig-polynomial class)", k);
				verdict = buf;
			} else {
				verdict = k < 0 ? "DIFFER numerically" : "UNDECIDED (no finite point)";
				differ++;
			}
		}
		fprintf(out, "%-*s  %9zu  %9zu  %6zu  %s\n", width, name.buf, ex_size(&ra, 1),
		        ex_size(&rb, 1), canon_terms(xa), verdict);
	}
	if (differ)
		fprintf(out, "\n%d of %d cells differ\n", differ, n * n + n);
	else if (numeric)
		fprintf(out, "\nall %d cells agree (%d decided numerically)\n", n * n + n, numeric);
	else
		fprintf(out, "\nall %d cells agree symbolically\n", n * n + n);
	return differ;
}
