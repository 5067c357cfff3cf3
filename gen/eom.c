/*
 * eom.c: operations on a derivation's result, M qdd = F, whatever the method.
 *
 * Requires: an Eom from lagrange_derive or tmt_derive.  Produces: its size, a copy, its
 * canonical form, a dump of its cells.  Breaks: eom_canon replaces the cells in place (copy
 * first to keep the raw ones).
 */
#include "eomgen.h"

#include <string.h>

void eom_measure(Eom *e)
{
	int n = e->n;
	size_t top = scratch_mark();
	Node **all = scratch_alloc(sizeof(Node *) * (size_t)(n * n + n));
	memcpy(all, e->M, sizeof(Node *) * (size_t)(n * n));
	memcpy(all + n * n, e->F, sizeof(Node *) * (size_t)n);
	e->raw_size = ex_size(all, n * n + n);
	scratch_release(top);
}

Eom eom_copy(const Eom *e)
{
	Eom c = *e;
	size_t n = (size_t)e->n;
	c.M = arena_alloc(sizeof(Node *) * n * n);
	c.F = arena_alloc(sizeof(Node *) * n);
	memcpy(c.M, e->M, sizeof(Node *) * n * n);
	memcpy(c.F, e->F, sizeof(Node *) * n);
	return c;
}

void eom_canon(Eom *e)
{
	canon_scope();
	for (int i = 0; i < e->n * e->n; i++)
		e->M[i] = canon_cell(e->M[i]);
	for (int i = 0; i < e->n; i++)
		e->F[i] = canon_cell(e->F[i]);
}

void eom_dump(FILE *f, const Model *m, const Eom *e)
{
	int n = e->n;
	for (int i = 0; i < n * n; i++) {
		fprintf(f, "M[%s,%s] = ", ex_sym_info(m->q[i / n].sym)->name,
		        ex_sym_info(m->q[i % n].sym)->name);
		ex_print(f, e->M[i]);
		fputc('\n', f);
	}
	for (int i = 0; i < n; i++) {
		fprintf(f, "F[%s] = ", ex_sym_info(m->q[i].sym)->name);
		ex_print(f, e->F[i]);
		fputc('\n', f);
	}
}
