/*
 * check.c: the cross-check of the two derivations, cell by cell.
 *
 * Requires: the raw and the canonical Eoms of both methods.  Produces: a verdict per cell and
 * the number of cells that differ (check_eoms), and the table a user reads (check_print), with
 * a line per holonomic constraint (its generated bias against its Hessian, phi at the initial
 * coordinates) and per event (event.c: its extended mass matrix by both methods).
 * Canonical forms decide equality exactly for trig polynomials; where a form holds atoms (sqrt,
 * exp, ...), unequal forms may still be equal expressions, and the raw cells are then compared
 * at random points.  In the structured form (canon_set_structured) the cells are not
 * expanded: identity.c compares them by exact arithmetic modulo a prime at random points, which
 * proves them different, or equal but for a chance it bounds; cells outside its class are compared
 * in floating point as above.  Breaks nothing.
 */
#include "eomgen.h"

#include <math.h>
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
		switch (ex_sym_info(s)->cls) {    /* ORDER SymClass */
		case SYM_Q: vals[s] = uniform(-1.5, 1.5); break;
		case SYM_QD: vals[s] = uniform(-2, 2); break;
		case SYM_P: vals[s] = uniform(0.5, 2); break;
		case SYM_U: vals[s] = uniform(-1, 1); break;
		case SYM_QDD: vals[s] = uniform(-2, 2); break;
		case SYM_PI: vals[s] = EX_PI; break;
		case SYM_T: vals[s] = uniform(0, 10); break;
		}
	}
}

/* Number of points where both are finite and agree, or -1 at the first disagreement. */
int check_numeric_agree(Node *a, Node *b)
{
	return check_numeric_agree_at(a, b, POINTS);
}

int check_numeric_agree_at(Node *a, Node *b, int points)
{
	int n = ex_nsyms(), ok = 0;
	size_t top = scratch_mark();
	double *vals = scratch_alloc(sizeof *vals * (size_t)n);
	Eval ev;
	eval_begin(&ev, vals);
	for (int k = 0; k < points; k++) {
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
	scratch_release(top);
	return ok;
}

/* The printed bound: never 0, as the bound underflows for small degrees. */
double check_chance(double c)
{
	return c > 1e-300 ? c : 1e-300;
}

static void cell_name(Str *s, const Model *m, int i, int j)
{
	if (j < 0)
		str_printf(s, "F[%s]", ex_sym_info(m->q[i].sym)->name);
	else
		str_printf(s, "M[%s,%s]", ex_sym_info(m->q[i].sym)->name, ex_sym_info(m->q[j].sym)->name);
}

/* Cell c of an Eom: M row-major, then F. */
static Node *cell(const Eom *e, int c)
{
	return c < e->n * e->n ? e->M[c] : e->F[c - e->n * e->n];
}

static void numeric_verdict(CellCheck *k, Node *ra, Node *rb, Check *r)
{
	k->points = check_numeric_agree(ra, rb);
	k->verdict = k->points > 0 ? CELL_NUMERIC : k->points < 0 ? CELL_NUMERIC_DIFFER
	                                                          : CELL_UNDECIDED;
	r->numeric++;
}

int check_cells(Node **ca, Node **cb, Node **ra, Node **rb, int n, CellCheck *out, Check *r)
{
	int differ = 0;
	if (canon_structured()) {
		size_t top = scratch_mark();
		signed char *v = scratch_alloc((size_t)(n ? n : 1));
		double chance = ident_compare(ca, cb, n, v);
		int exact = 0;
		for (int c = 0; c < n; c++) {
			if (v[c] > 0) {
				out[c].verdict = CELL_EXACT;
				exact++;
			} else if (v[c] == 0) {
				out[c].verdict = CELL_DIFFER;
			} else {
				numeric_verdict(&out[c], ra[c], rb[c], r);
			}
		}
		if (exact) {
			r->exact += exact;
			r->chance += chance;
		}
		scratch_release(top);
	} else {
		for (int c = 0; c < n; c++) {
			if (ca[c] == cb[c])
				out[c].verdict = CELL_EQUAL;
			else if (!canon_has_atoms(ca[c]) && !canon_has_atoms(cb[c]))
				out[c].verdict = CELL_DIFFER;
			else
				numeric_verdict(&out[c], ra[c], rb[c], r);
		}
	}
	for (int c = 0; c < n; c++)
		differ += out[c].verdict != CELL_EQUAL && out[c].verdict != CELL_NUMERIC &&
		          out[c].verdict != CELL_EXACT;
	return differ;
}

Check check_eoms(const Eom *a, const Eom *b, const Eom *ca, const Eom *cb)
{
	int n = a->n, nc = n * n + n;
	Check r = {nc, 0, 0, arena_alloc(sizeof(CellCheck) * (size_t)nc), 0, 0, 0};
	Node **x[4];
	const Eom *e[4] = {ca, cb, a, b};
	for (int k = 0; k < 4; k++) {
		x[k] = arena_alloc(sizeof(Node *) * (size_t)nc);
		for (int c = 0; c < nc; c++)
			x[k][c] = cell(e[k], c);
	}
	r.differ = check_cells(x[0], x[1], x[2], x[3], nc, r.cells, &r);
	return r;
}

/* Each constraint's bias -(d Phi_q/dt) qd as generated (the time derivative taken twice)
 * against the same from its Hessian, -sum_jk d2 phi/dq_j dq_k qd_j qd_k; and phi at the
 * model's initial coordinates and default parameters, which the runtime projects onto phi = 0.
 * The number of biases that differ. */
static int check_constraints(FILE *out, const Model *m)
{
	int bad = 0, ns = ex_nsyms();
	if (!m->ncons)
		return 0;
	fputc('\n', out);
	size_t top = scratch_mark();
	double *vals = scratch_alloc(sizeof *vals * (size_t)ns);
	for (int i = 0; i < m->nq; i++)
		vals[m->q[i].sym] = m->q[i].has_init ? m->q[i].init : 0;
	for (int i = 0; i < m->np; i++)
		vals[m->p[i].sym] = m->p[i].has_init ? m->p[i].init : 0;
	vals[0] = EX_PI;
	for (int c = 0; c < m->ncons; c++) {
		Node *phi = m->cons[c].phi, *h = ex_int(0);
		for (int j = 0; j < m->nq; j++)
			for (int k = 0; k < m->nq; k++)
				h = ex_add(h, ex_mul(diff(diff(phi, m->q[j].sym), m->q[k].sym),
				                     ex_mul(ex_sym(m->qd[j]), ex_sym(m->qd[k]))));
		Node *g1 = ex_neg(diff_time(diff_time(phi))), *g2 = ex_neg(h);
		Node *c1 = canon(g1), *c2 = canon(g2);
		CellCheck k;
		Check r = {0};
		check_cells(&c1, &c2, &g1, &g2, 1, &k, &r);
		const char *verdict = k.verdict == CELL_EQUAL ? "equal (canonical form)"
		                      : k.verdict == CELL_EXACT ? "equal (exact modular arithmetic)"
		                      : k.verdict == CELL_DIFFER ? "DIFFER"
		                      : k.verdict == CELL_NUMERIC_DIFFER ? "DIFFER numerically"
		                      : "equal numerically";
		bad += verdict[0] == 'D';
		Eval ev;
		eval_begin(&ev, vals);
		double v = eval(&ev, phi);
		eval_end(&ev);
		fprintf(out, "constraint %s: bias %s; phi at the initial coordinates %.3g\n",
		        m->cons[c].name, verdict, v);
	}
	scratch_release(top);
	return bad;
}

void check_print(FILE *out, const Model *m, const Eom *a, const Eom *b, const Eom *ca,
                 const Check *r)
{
	int n = m->nq;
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
	for (int c = 0; c < r->ncells; c++) {
		int i = c < n * n ? c / n : c - n * n, j = c < n * n ? c % n : -1;
		Node *ra = cell(a, c), *rb = cell(b, c), *xa = cell(ca, c);
		Str name = {0};
		cell_name(&name, m, i, j);
		const CellCheck *k = &r->cells[c];
		char buf[128];
		const char *verdict = buf;
		switch (k->verdict) {
		case CELL_EQUAL: verdict = "equal (canonical form)"; break;
		case CELL_DIFFER: verdict = "DIFFER"; break;
		case CELL_NUMERIC:
			snprintf(buf, sizeof buf, "equal numerically at %d points (outside the "
			         "trig-polynomial class)", k->points);
			break;
		case CELL_NUMERIC_DIFFER: verdict = "DIFFER numerically"; break;
		case CELL_UNDECIDED: verdict = "UNDECIDED (no finite point)"; break;
		case CELL_EXACT: verdict = "equal (exact modular arithmetic)"; break;
		}
		if (canon_structured())
			fprintf(out, "%-*s  %9zu  %9zu  %6s  %s\n", width, name.buf, ex_size(&ra, 1),
			        ex_size(&rb, 1), "-", verdict);
		else
			fprintf(out, "%-*s  %9zu  %9zu  %6zu  %s\n", width, name.buf, ex_size(&ra, 1),
			        ex_size(&rb, 1), canon_terms(xa), verdict);
	}
	int cbad = check_constraints(out, m);
	if (cbad)
		fprintf(out, "\n%d constraint biases differ\n", cbad);
	if (r->differ - r->events_differ)
		fprintf(out, "\n%d of %d cells differ\n", r->differ - r->events_differ, r->ncells);
	else if (r->numeric)
		fprintf(out, "\nall %d cells agree (%d decided numerically)\n", r->ncells, r->numeric);
	else if (r->exact)
		fprintf(out, "\nall %d cells agree by exact arithmetic modulo 2^61-1 at %d random points "
		        "(the structured form; the chance that a differing cell agrees at all of them is "
		        "below %.1e)\n", r->ncells, IDENT_POINTS, check_chance(r->chance));
	else
		fprintf(out, "\nall %d cells agree symbolically\n", r->ncells);
}
