/*
 * tmt.c: the equations of motion by the TMT method (virtual power).
 *
 * Requires: a Model.  Produces: raw M and F with M qdd = F, where the body coordinates are
 * stacked into x = (x, y, phi per body), T_ij = dx_i/dq_j,
 *   M = T' diag(m, m, I) T,
 *   g_i = sum_jk d2x_i/dq_j dq_k qd_j qd_k     (the full Hessian: cross terms included),
 *   F = Q + T' (f - diag(m) g),
 * f being gravity and the loads, and -dV/dq of the extra potential part of Q.  Breaks nothing:
 * the Model is read only.  Errors deep in the algebra point at the body of the row being built,
 * at the potential, or at the model line for sums over bodies.
 */
#include "eomgen.h"

typedef struct {
	Node *x;        /* the coordinate */
	Node *mass;     /* its entry of diag(m, m, I) */
	Node *f;        /* applied force along it */
	Loc loc;        /* its body, for errors */
} Row;

void tmt_derive(const Model *m, Eom *out)
{
	int n = m->nq, nr = 0;
	Row *rows = arena_alloc(sizeof *rows * (size_t)(3 * m->nbodies));
	for (int b = 0; b < m->nbodies; b++) {
		const Body *bd = &m->bodies[b];
		Node *fx = ex_mul(bd->mass, m->gx), *fy = ex_mul(bd->mass, m->gy);
		if (bd->fx)
			fx = ex_add(fx, bd->fx);
		if (bd->fy)
			fy = ex_add(fy, bd->fy);
		rows[nr++] = (Row){bd->x, bd->mass, fx, bd->loc};
		rows[nr++] = (Row){bd->y, bd->mass, fy, bd->loc};
		if (bd->inertia || bd->tau)
			rows[nr++] = (Row){bd->phi, bd->inertia ? bd->inertia : ex_int(0),
			                   bd->tau ? bd->tau : ex_int(0), bd->loc};
	}
	Node **T = arena_alloc(sizeof *T * (size_t)(nr * n));
	Loc outer = ctx_enter(m->name_loc);
	for (int i = 0; i < nr; i++) {
		ctx_enter(rows[i].loc);
		for (int j = 0; j < n; j++)
			T[i * n + j] = diff(rows[i].x, m->q[j].sym);
	}

	out->method = "tmt";
	out->n = n;
	out->M = arena_alloc(sizeof(Node *) * (size_t)(n * n));
	out->F = arena_alloc(sizeof(Node *) * (size_t)n);
	Node **terms = arena_alloc(sizeof *terms * (size_t)(nr > n * n ? nr : n * n));
	for (int j = 0; j < n; j++)
		for (int k = 0; k < n; k++) {
			int nt = 0;
			for (int i = 0; i < nr; i++)
				if (!ex_is_zero(T[i * n + j]) && !ex_is_zero(T[i * n + k])) {
					ctx_enter(rows[i].loc);
					terms[nt++] = ex_mulv((Node *[]){rows[i].mass, T[i * n + j], T[i * n + k]}, 3);
				}
			ctx_enter(m->name_loc);
			out->M[j * n + k] = ex_addv(terms, nt);
		}

	/* Convective accelerations, d2x_i/dq_j dq_k qd_j qd_k over j <= k, twice off the diagonal. */
	Node **g = arena_alloc(sizeof *g * (size_t)nr);
	Node *two = ex_int(2);
	for (int i = 0; i < nr; i++) {
		int nt = 0;
		ctx_enter(rows[i].loc);
		for (int j = 0; j < n; j++) {
			if (ex_is_zero(T[i * n + j]))
				continue;
			Node *qdj = ex_sym(m->qd[j]);
			for (int k = j; k < n; k++) {
				Node *h = diff(T[i * n + j], m->q[k].sym);
				if (ex_is_zero(h))
					continue;
				Node *qdk = ex_sym(m->qd[k]);
				terms[nt++] = j == k ? ex_mulv((Node *[]){h, qdj, qdj}, 3)
				                     : ex_mulv((Node *[]){two, h, qdj, qdk}, 4);
			}
		}
		g[i] = ex_addv(terms, nt);
	}

	for (int j = 0; j < n; j++) {
		int nt = 0;
		for (int i = 0; i < nr; i++) {
			if (ex_is_zero(T[i * n + j]))
				continue;
			ctx_enter(rows[i].loc);
			Node *fi = ex_sub(rows[i].f, ex_mul(rows[i].mass, g[i]));
			terms[nt++] = ex_mul(T[i * n + j], fi);
		}
		ctx_enter(m->name_loc);
		Node *F = ex_addv(terms, nt);
		F = ex_add(F, m->force[j]);
		ctx_enter(m->potential_loc.src ? m->potential_loc : m->name_loc);
		F = ex_sub(F, diff(m->potential, m->q[j].sym));
		out->F[j] = F;
	}
	eom_measure(out);
	ctx_leave(outer);
}
