/*
 * jacobian.c: the Jacobians of the residual R = M(q) qdd - F(q, qd, u) of one derivation.
 *
 * Requires: a canonical Eom (M, F) and its Model; diff.c and canon.c.  Produces: e->Rq
 *   (dR_i/dq_k, with the accelerations as symbols of class SYM_QDD: qdd enters through
 *   d(M qdd)/dq), e->Rqd (-dF_i/dqd_k) and e->Ru (-dF_i/du_k), row-major, each cell in canonical
 *   form, so that both derivations' Jacobians compare by pointer like M and F (the planar
 *   canonical forms differentiated term by term, canon_gradient; in the structured form as
 *   derived, by one reverse sweep per row for large models); jac_share, the Jacobians of an
 *   Eom whose cells are another's; and their cross-check (jac_check), cells outside the
 *   trig-polynomial class compared at random points as check.c does.  Breaks: nothing; the
 *   accelerations' symbols are made once per engine.
 */
#include "eomgen.h"

#include <string.h>

/* The symbol of qdd[k], made on the first call after the model's own. */
static int qdd_symbol(const Model *m, int k)
{
	for (int s = 0; s < ex_nsyms(); s++) {
		Symbol *y = ex_sym_info(s);
		if (y->cls == SYM_QDD && y->index == k)
			return s;
	}
	Str name = {0};
	str_printf(&name, "%s_ddot", ex_sym_info(m->q[k].sym)->name);
	return ex_symbol(name.buf, SYM_QDD, k);
}

/* The structured form's Jacobians of a model of more than JAC_FORWARD_MAX_Q coordinates: each
 * row's gradient over q, qd and u by one reverse sweep (diff_gradient) of R_i = sum_j M_ij qdd_j
 * - F_i.  Column by column, the forward derivatives of a long chain's shared DAG rebuild it once
 * per coordinate: on a chain of 10 rods on universal joints (20 coordinates) they made 870 000
 * nodes, the sweeps 500 000 for fewer operations (dR/dq of the TMT file 436 000 against
 * 465 000, of the Lagrange file 533 000 against 601 000), and the generation took a fifth
 * less.  Smaller models keep the forward derivatives, whose code is the shorter there: 8 rods,
 * dR/dq of the TMT file 213 000 operations against 234 000; 3 rods 8 700 against 16 400; the
 * bicycle (9 coordinates) 6 000 against 9 700. */
#define JAC_FORWARD_MAX_Q 16

static void jac_rows(const Model *m, Eom *e, Node **qdd, Node **terms)
{
	int n = e->n, nu = m->nu, ns = 2 * n + nu;
	int *syms = arena_alloc(sizeof *syms * (size_t)ns);
	Node **g = arena_alloc(sizeof *g * (size_t)ns);
	for (int k = 0; k < n; k++) {
		syms[k] = m->q[k].sym;
		syms[n + k] = m->qd[k];
	}
	for (int k = 0; k < nu; k++)
		syms[2 * n + k] = m->u[k].sym;
	for (int i = 0; i < n; i++) {
		for (int j = 0; j < n; j++)
			terms[j] = ex_mul(e->M[i * n + j], qdd[j]);
		terms[n] = ex_neg(e->F[i]);
		diff_gradient(ex_addv(terms, n + 1), syms, ns, g);
		for (int k = 0; k < n; k++) {
			e->Rq[i * n + k] = g[k];
			e->Rqd[i * n + k] = g[n + k];
		}
		for (int k = 0; k < nu; k++)
			e->Ru[i * nu + k] = g[2 * n + k];
		util_poll();
	}
}

/* The canonical form's Jacobians from the cells' forms, differentiated term by term
 * (canon_gradient): row i of dR/dq from M's row i (times qdd) and F_i, of dR/dqd and dR/du from
 * F_i.  The derivatives of the cells' nodes, expanded again, made the same forms at four times
 * the cost (a 100-link chain: a quarter of its generation).  Returns 0 where a cell holds an
 * atom that depends on a coordinate, a velocity or an input (see canon_gradient). */
static int jac_by_terms(const Model *m, Eom *e, Node **qdd)
{
	int n = e->n, nu = m->nu, ns = ex_nsyms();
	int *by_q = arena_alloc(sizeof *by_q * (size_t)ns), *by_v = arena_alloc(sizeof *by_v * (size_t)ns);
	for (int s = 0; s < ns; s++)
		by_q[s] = by_v[s] = -1;
	for (int k = 0; k < n; k++) {
		by_q[m->q[k].sym] = k;
		by_v[m->qd[k]] = k;
	}
	for (int k = 0; k < nu; k++)
		by_v[m->u[k].sym] = n + k;
	Node **cells = arena_alloc(sizeof *cells * (size_t)(n + 1));
	Node **w = arena_alloc(sizeof *w * (size_t)(n + 1));
	Node **g = arena_alloc(sizeof *g * (size_t)(n + nu + 1));
	for (int i = 0; i < n; i++) {
		memcpy(cells, e->M + i * n, sizeof *cells * (size_t)n);
		memcpy(w, qdd, sizeof *w * (size_t)n);
		cells[n] = e->F[i];
		w[n] = ex_int(-1);
		if (!canon_gradient(cells, w, n + 1, by_q, n, e->Rq + i * n) ||
		    !canon_gradient(cells + n, w + n, 1, by_v, n + nu, g))
			return 0;
		memcpy(e->Rqd + i * n, g, sizeof *g * (size_t)n);
		memcpy(e->Ru + i * nu, g + n, sizeof *g * (size_t)nu);
		util_poll();
	}
	return 1;
}

void jac_derive(const Model *m, Eom *e)
{
	int n = e->n, nu = m->nu;
	Node **qdd = arena_alloc(sizeof *qdd * (size_t)(n ? n : 1));
	for (int k = 0; k < n; k++)
		qdd[k] = ex_sym(qdd_symbol(m, k));
	e->nu = nu;
	e->Rq = arena_alloc(sizeof *e->Rq * (size_t)(n * n + 1));
	e->Rqd = arena_alloc(sizeof *e->Rqd * (size_t)(n * n + 1));
	e->Ru = arena_alloc(sizeof *e->Ru * (size_t)(n * nu + 1));
	Node **terms = arena_alloc(sizeof *terms * (size_t)(n + 1));
	if (canon_structured() && n > JAC_FORWARD_MAX_Q) {
		jac_rows(m, e, qdd, terms);
		return;
	}
	if (jac_by_terms(m, e, qdd))
		return;
	for (int i = 0; i < n; i++) {
		for (int k = 0; k < n; k++) {
			int q = m->q[k].sym, qd = m->qd[k];
			int nt = 0;
			for (int j = 0; j < n; j++) {
				Node *dm = diff(e->M[i * n + j], q);
				if (!ex_is_zero(dm))
					terms[nt++] = ex_mul(dm, qdd[j]);
			}
			terms[nt++] = ex_neg(diff(e->F[i], q));
			e->Rq[i * n + k] = canon(ex_addv(terms, nt));
			e->Rqd[i * n + k] = canon(ex_neg(diff(e->F[i], qd)));
			util_poll();
		}
		for (int k = 0; k < nu; k++)
			e->Ru[i * nu + k] = canon(ex_neg(diff(e->F[i], m->u[k].sym)));
	}
}

int jac_share(const Eom *from, Eom *e)
{
	int n = e->n;
	if (from->n != n || !from->Rq)
		return 0;
	for (int c = 0; c < n * n; c++)
		if (from->M[c] != e->M[c])
			return 0;
	for (int i = 0; i < n; i++)
		if (from->F[i] != e->F[i])
			return 0;
	e->nu = from->nu;
	e->Rq = from->Rq;
	e->Rqd = from->Rqd;
	e->Ru = from->Ru;
	return 1;
}

static Node *jac_cell(const Eom *e, int c)
{
	int nn = e->n * e->n;
	return c < nn ? e->Rq[c] : c < 2 * nn ? e->Rqd[c - nn] : e->Ru[c - 2 * nn];
}

JacCheck jac_check(const Eom *a, const Eom *b)
{
	JacCheck r = {2 * a->n * a->n + a->n * a->nu, 0, 0, 0, 0};
	size_t top = scratch_mark();
	Node **x = scratch_alloc(sizeof *x * (size_t)(r.ncells + 1));
	Node **y = scratch_alloc(sizeof *y * (size_t)(r.ncells + 1));
	CellCheck *k = scratch_alloc(sizeof *k * (size_t)(r.ncells + 1));
	for (int c = 0; c < r.ncells; c++) {
		x[c] = jac_cell(a, c);
		y[c] = jac_cell(b, c);
	}
	Check cr = {0};
	r.differ = check_cells(x, y, x, y, r.ncells, k, &cr);
	r.numeric = cr.numeric;
	r.exact = cr.exact;
	r.chance = cr.chance;
	scratch_release(top);
	return r;
}

void jac_check_print(FILE *out, const Eom *a, const Eom *b, const JacCheck *r)
{
	if (r->differ)
		fprintf(out, "jacobians: %d of %d cells of dR/dq, dR/dqd, dR/du differ between %s and "
		        "%s\n", r->differ, r->ncells, a->method, b->method);
	else if (r->numeric)
		fprintf(out, "jacobians: all %d cells of dR/dq, dR/dqd, dR/du agree (%d decided "
		        "numerically)\n", r->ncells, r->numeric);
	else if (r->exact)
		fprintf(out, "jacobians: all %d cells of dR/dq, dR/dqd, dR/du agree by exact arithmetic "
		        "modulo 2^61-1 (the chance of a wrong agreement is below %.1e)\n",
		        r->ncells, check_chance(r->chance));
	else
		fprintf(out, "jacobians: all %d cells of dR/dq, dR/dqd, dR/du agree symbolically\n",
		        r->ncells);
}
