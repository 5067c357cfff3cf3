/*
 * event.c: the derivations of the events (guards, conditions, impacts and relabellings).
 *
 * Requires: a Model with its events read, and the canonical Eoms of both methods; lower.c
 * (lower_ldlt_factor) for the generated solve.  Produces,
 * per event, in canonical form: the guard (a warning at it when it has no coordinate: constant
 * during a run, it never crosses zero) and the condition; the relabelling S(q) (the
 * coordinates a set line does not name keep their value) and Sd = S_q(q) qd, its Jacobian times
 * the velocities (diff_time), which is how the velocities follow it, with Js, S_q among the
 * coordinates the set lines name (S_q is invertible iff Js is: a relabelling constant and
 * singular is refused at its line, one that is not constant is checked by the reset, as is a
 * restitution that is not constant: event_check_code; singular means a determinant scaled by
 * the sizes of q and S(q), sensitivity_det, below 1e-12); for an impact, the rows G
 * of the constrained velocities and b = -(1 + e) G qd_e, and Me, the mass matrix the impact is
 * solved with:
 *   - without release, each method's own M (already cross-checked);
 *   - with release, in the coordinates q_e = (x0, y0, q) extended by a free translation of the
 *     whole model (x0, y0 added to every body's x and y; in 3-D (x0, y0, z0, q), z0 added to
 *     z): the extended model is derived by
 *     lagrange_derive and tmt_derive themselves, so Me is the Hessian of the kinetic energy in
 *     the extended velocities by one and T_e' diag(m, m, I) T_e by the other, and the two are
 *     compared cell by cell as check.c compares M.
 *   G = J (2 x nq, the point's Jacobian; 3 x nq in 3-D) or n' J with a normal, and with release
 *   [I2 J] or n' [I2 J] ([I3 J] in 3-D).  Since qd_e before the impact is (0, 0, qd), G qd_e is the point's velocity.
 * The generated reset (event_solve_code) solves Me (qd_e+ - qd_e-) = G' L, G qd_e+ = -e G qd_e-
 * by the Schur complement: W = Me^-1 G' by an unrolled L D L' (lower.c's, factored once for all
 * columns of a 2- or 3-component impact), (G W) L = b by hand (Cramer's rule for 3).
 * With release, Me is singular whenever the masses have fewer than nq + 2 degrees of freedom (a
 * point-mass rimless wheel: its hub has two), while the impact is still well posed (the KKT
 * matrix is regular); so there Me + rho G'G is factored instead, rho = tr Me / tr G'G > 0, which
 * is exact for any rho: with Lt = L + rho b, (Me + rho G'G) dqd = G' Lt and G dqd = b are the
 * same equations.
 * Breaks: the events' guard and condition are replaced by their canonical forms; with release,
 * two symbols (the translation's coordinates and velocities) are made, once per engine.
 */
#include "eomgen.h"

#include <math.h>
#include <string.h>

/* The symbol of the translation's coordinate k (0: x0, 1: y0, 2: z0), made on the first call with its
 * velocity.  It never reaches generated code: Me does not depend on it. */
static int origin_symbol(const Model *m, int k)
{
	static const char *const names[3] = {"origin_x", "origin_y", "origin_z"};
	for (int s = 0; s < ex_nsyms(); s++) {
		Symbol *y = ex_sym_info(s);
		if (y->cls == SYM_Q && !strcmp(y->name, names[k]))
			return s;
	}
	int s = ex_symbol(names[k], SYM_Q, m->nq + k);
	Str vn = {0};
	str_printf(&vn, "%s_dot", names[k]);
	ex_sym_info(s)->vel = ex_symbol(vn.buf, SYM_QD, m->nq + k);
	return s;
}

/* The model translated by (x0, y0), with nothing but its masses: coordinates (x0, y0, q), no
 * gravity, forces, loads or potential, since only the mass matrix is wanted. */
static Model extended(const Model *m)
{
	Model e = *m;
	int d = m->dim, n = m->nq + d;
	e.nq = n;
	e.q = arena_alloc(sizeof *e.q * (size_t)n);
	e.qd = arena_alloc(sizeof *e.qd * (size_t)n);
	Node *o[3];
	for (int k = 0; k < d; k++) {
		int s = origin_symbol(m, k);
		e.q[k] = (Decl){.sym = s, .loc = m->name_loc};
		e.qd[k] = ex_sym_info(s)->vel;
		o[k] = ex_sym(s);
	}
	memcpy(e.q + d, m->q, sizeof *e.q * (size_t)m->nq);
	memcpy(e.qd + d, m->qd, sizeof *e.qd * (size_t)m->nq);
	e.bodies = arena_alloc(sizeof *e.bodies * (size_t)m->nbodies);
	for (int b = 0; b < m->nbodies; b++) {
		Body bd = m->bodies[b];
		bd.x = ex_add(bd.x, o[0]);
		bd.y = ex_add(bd.y, o[1]);
		bd.fx = bd.fy = bd.tau = NULL;
		if (d == 3) {
			bd.z = ex_add(bd.z, o[2]);
			bd.fz = bd.tq[0] = bd.tq[1] = bd.tq[2] = NULL;
		}
		e.bodies[b] = bd;
	}
	e.gx = e.gy = e.potential = ex_int(0);
	if (d == 3)
		e.gz = e.gx;
	e.force = arena_alloc(sizeof *e.force * (size_t)n);
	e.force_loc = arena_alloc(sizeof *e.force_loc * (size_t)n);
	for (int j = 0; j < n; j++) {
		e.force[j] = ex_int(0);
		e.force_loc[j] = (Loc){0};
	}
	e.potential_loc = (Loc){0};
	return e;
}

/* The position of point i (named points, then bodies): x, y and in 3-D z. */
static void point_xy(const Model *m, int i, Node **p)
{
	if (i < m->npoints) {
		p[0] = m->points[i].x;
		p[1] = m->points[i].y;
		p[2] = m->points[i].z;
	} else {
		p[0] = m->bodies[i - m->npoints].x;
		p[1] = m->bodies[i - m->npoints].y;
		p[2] = m->bodies[i - m->npoints].z;
	}
}

static void impact(Model *m, Event *ev, const Eom *lag, const Eom *tmt)
{
	int dim = m->dim, n = m->nq, off = ev->release ? dim : 0, ne = n + off;
	Node *x[3];
	point_xy(m, ev->point, x);
	ev->ne = ne;
	ev->nimp = ev->nx ? 1 : dim;
	/* the rows of x, y (and z), then combined along the normal */
	Node **rows = arena_alloc(sizeof *rows * (size_t)(dim * ne));
	for (int c = 0; c < dim; c++) {
		for (int k = 0; k < off; k++)
			rows[c * ne + k] = ex_int(c == k);
		for (int j = 0; j < n; j++)
			rows[c * ne + off + j] = diff(x[c], m->q[j].sym);
	}
	Node *v[3] = {diff_time(x[0]), diff_time(x[1]), NULL};
	if (dim == 3)
		v[2] = diff_time(x[2]);
	Node *scale = ex_neg(ex_add(ex_int(1), ev->rest));
	ev->G = arena_alloc(sizeof *ev->G * (size_t)(ev->nimp * ne));
	ev->b = arena_alloc(sizeof *ev->b * (size_t)ev->nimp);
	if (ev->nx && dim == 3) {
		Node *nv[3] = {ev->nx, ev->ny, ev->nz};
		for (int j = 0; j < ne; j++)
			ev->G[j] = canon(ex_addv((Node *[]){ex_mul(nv[0], rows[j]),
			                                    ex_mul(nv[1], rows[ne + j]),
			                                    ex_mul(nv[2], rows[2 * ne + j])}, 3));
		ev->b[0] = canon(ex_mul(scale, ex_addv((Node *[]){ex_mul(nv[0], v[0]),
		                                                 ex_mul(nv[1], v[1]),
		                                                 ex_mul(nv[2], v[2])}, 3)));
		for (int c = 0; c < 3; c++)
			ev->nrm[c] = canon(nv[c]);
	} else if (ev->nx) {
		for (int j = 0; j < ne; j++)
			ev->G[j] = canon(ex_add(ex_mul(ev->nx, rows[j]), ex_mul(ev->ny, rows[ne + j])));
		ev->b[0] = canon(ex_mul(scale, ex_add(ex_mul(ev->nx, v[0]), ex_mul(ev->ny, v[1]))));
		ev->nrm[0] = canon(ev->nx);
		ev->nrm[1] = canon(ev->ny);
	} else {
		for (int j = 0; j < dim * ne; j++)
			ev->G[j] = canon(rows[j]);
		for (int c = 0; c < dim; c++)
			ev->b[c] = canon(ex_mul(scale, v[c]));
	}
	if (!ev->release) {
		ev->Me[0] = lag->M;
		ev->Me[1] = tmt->M;
		return;
	}
	Model e = extended(m);
	Eom d[2];
	lagrange_derive(&e, &d[0]);
	tmt_derive(&e, &d[1]);
	ev->cells = ne * ne;
	for (int k = 0; k < 2; k++) {
		ev->Me[k] = arena_alloc(sizeof **ev->Me * (size_t)(ne * ne));
		for (int c = 0; c < ne * ne; c++)
			ev->Me[k][c] = canon(d[k].M[c]);
	}
	CellCheck *k = arena_alloc(sizeof *k * (size_t)(ne * ne));
	Check r = {0};
	ev->differ += check_cells(ev->Me[0], ev->Me[1], d[0].M, d[1].M, ne * ne, k, &r);
	ev->numeric += r.numeric;
}

/* A guard whose canonical form has no coordinate is constant during a run: it never crosses
 * zero, so its event never happens (a warning, not an error: the model still runs). */
static void guard_varies(const Event *ev)
{
	const Node *g = ev->guard;
	if (ex_depends_on_class(ev->guard, SYM_Q))
		return;
	if (g->kind != EX_NUM) {
		warn_at(ev->guard_loc, "the guard of event '%s' does not depend on the coordinates: it "
		        "is constant during a run, so the event never happens", ev->name);
		return;
	}
	Str v = {0};
	str_printf(&v, "%lld", (long long)g->num.num);
	if (g->num.den != 1)
		str_printf(&v, "/%lld", (long long)g->num.den);
	warn_at(ev->guard_loc, "the guard of event '%s' is the constant %s: it never crosses zero, "
	        "so the event never happens", ev->name, v.buf);
}

/* How far a relabelling is from losing a velocity: the determinant of its Jacobian Js made
 * dimensionless, with each row longer than 1 first scaled to length 1.  Entry (i, j) is
 *   A_ij = dS_i/dq_j * w_j / (|S_i(q)| + w_i),   w_j = max(|q_j|, 1),
 * the change of the new value of coordinate i per relative change of the old q_j, against the
 * size of coordinate i after and before (the 1 in w keeps coordinates near 0 from dividing by
 * 0).  A row or column scale that the measure itself recomputes from Js, such as each row's own
 * length, cancels the size of the entries: a 1 x 1 Js would give +-1 unless it is exactly 0.
 * These scales come from q and S instead, so a valid relabelling gives O(1) (x' = -x: 1 / (1 +
 * |x|/w); x' = x + c: 1 / (1 + |x + c|/w); a swap of two coordinates the same) while a fold
 * gives its size (x' = cos(pi x) - 1 at x = 1: dS/dx = -pi sin(pi) = -3.8e-16, A = -1.3e-16).
 * Rows longer than 1 are scaled down to length 1 (never up), so the result is in [-1, 1] by
 * Hadamard's inequality, and a large but nearly dependent pair of rows counts as nearly
 * singular.  Without q (a constant Js, checked once here), A = Js: the w = 1, S = 0 of
 * unit-size coordinates, which makes every row at least as long as at any q with all |q_j| <= 1
 * (there w = 1 and the row scale is 1 / (|S_i| + 1) <= 1), so a Js refused here is refused at
 * each such q.  sensitivity_det takes A (destroyed) and does the rest, then Gaussian
 * elimination with partial pivoting; NaN when A is not finite.  The generated reset does the
 * same from the scaling on (event_check_code). */
static double sensitivity_det(double *A, int n)
{
	double d = 1;
	for (int i = 0; i < n; i++) {
		double r = 0;
		for (int j = 0; j < n; j++)
			r += A[n * i + j] * A[n * i + j];
		r = sqrt(r);
		if (r != r)
			return r;
		if (r > 1)
			for (int j = 0; j < n; j++)
				A[n * i + j] /= r;
	}
	for (int k = 0; k < n && d != 0; k++) {
		int piv = k;
		for (int i = k + 1; i < n; i++)
			if (fabs(A[n * i + k]) > fabs(A[n * piv + k]))
				piv = i;
		if (piv != k) {
			d = -d;
			for (int j = 0; j < n; j++) {
				double x = A[n * k + j];
				A[n * k + j] = A[n * piv + j];
				A[n * piv + j] = x;
			}
		}
		d *= A[n * k + k];
		for (int i = k + 1; i < n && d != 0; i++) {
			double f = A[n * i + k] / A[n * k + k];
			for (int j = k; j < n; j++)
				A[n * i + j] -= f * A[n * k + j];
		}
	}
	return d;
}

/* Below this |sensitivity_det| (in double; 1e-5 in float), a relabelling is taken as not
 * invertible. */
#define EVENT_SINGULAR 1e-12

/* The relabelling's Jacobian on the coordinates the set lines name (Js).  The velocities follow
 * S through S_q: where S_q is singular some velocity is lost (a new value of no coordinate makes
 * one zero), so the relabelling is refused at its line when Js is constant and singular, and
 * checked by the reset when the event happens when it is not constant. */
static void relabelling(const Model *m, Event *ev)
{
	int n = m->nq, ns = 0;
	if (!ev->set)
		return;
	ev->set_idx = arena_alloc(sizeof *ev->set_idx * (size_t)n);
	for (int i = 0; i < n; i++)
		if (ev->set[i])
			ev->set_idx[ns++] = i;
	ev->nset = ns;
	ev->Js = arena_alloc(sizeof *ev->Js * (size_t)(ns * ns));
	for (int a = 0; a < ns; a++) {
		int i = ev->set_idx[a];
		int moves = 0;
		for (int j = 0; j < n && !moves; j++)
			moves = !ex_is_zero(canon(diff(ev->set[i], m->q[j].sym)));
		if (!moves) {
			const char *name = ex_sym_info(m->q[i].sym)->name;
			fatal_at(ev->set_at[i], "the new value of '%s' does not depend on the coordinates: "
			         "event '%s''s relabelling is not invertible, and would set the velocity "
			         "'%s_dot' to 0", name, ev->name, name);
		}
		for (int b = 0; b < ns; b++)
			ev->Js[a * ns + b] = canon(diff(ev->set[i], m->q[ev->set_idx[b]].sym));
	}
	size_t top = scratch_mark();
	double *J = scratch_alloc(sizeof *J * (size_t)(ns * ns));
	int constant = 1;
	for (int c = 0; c < ns * ns && constant; c++)
		constant = ex_constant(ev->Js[c], &J[c]);
	double d = constant ? sensitivity_det(J, ns) : 1;
	scratch_release(top);
	ev->set_check = !constant;
	if (!(fabs(d) > EVENT_SINGULAR))
		fatal_at(ev->set_loc, "event '%s''s relabelling is not invertible: its Jacobian on the "
		         "coordinates it sets is singular (determinant %g, scaled to unit-size "
		         "coordinates), so the velocities cannot follow it", ev->name, d);
}

void event_derive(Model *m, const Eom *lag, const Eom *tmt)
{
	int n = m->nq;
	for (int i = 0; i < m->nevents; i++) {
		Event *ev = &m->events[i];
		Loc prev = ctx_enter(ev->loc);
		ev->guard = canon(ev->guard);
		guard_varies(ev);
		if (ev->cond)
			ev->cond = canon(ev->cond);
		ev->S = arena_alloc(sizeof *ev->S * (size_t)n);
		ev->Sd = arena_alloc(sizeof *ev->Sd * (size_t)n);
		for (int j = 0; j < n; j++) {
			Node *s = ev->set && ev->set[j] ? ev->set[j] : ex_sym(m->q[j].sym);
			ev->S[j] = canon(s);
			ev->Sd[j] = canon(diff_time(s));
		}
		relabelling(m, ev);
		ev->ne = n;
		if (ev->point >= 0) {
			double e;
			if (!ex_constant(canon(ev->rest), &e))
				ev->rest_check = ex_depends_on_class(canon(ev->rest), SYM_Q) ? 3 : 2;
			ctx_enter(ev->impact_loc);
			impact(m, ev, lag, tmt);
		}
		ctx_leave(prev);
		util_poll();
	}
}

int event_differ(const Model *m)
{
	int d = 0;
	for (int i = 0; i < m->nevents; i++)
		d += m->events[i].differ;
	return d;
}

static const char *point_name(const Model *m, int i)
{
	return i < m->npoints ? m->points[i].name : m->bodies[i - m->npoints].name;
}

void event_check_print(FILE *out, const Model *m)
{
	if (!m->nevents)
		return;
	fputc('\n', out);
	for (int i = 0; i < m->nevents; i++) {
		const Event *ev = &m->events[i];
		int shared = 1 + !!ev->cond + 2 * m->nq + ev->nimp * (ev->ne + 1);
		fprintf(out, "event %s: ", ev->name);
		if (ev->point < 0)
			fprintf(out, "no impact");
		else if (!ev->release)
			fprintf(out, "impact of %s with each method's M (checked above)",
			        point_name(m, ev->point));
		else if (ev->differ)
			fprintf(out, "impact of %s, extended M_e (%dx%d): %d of %d cells DIFFER", point_name(m, ev->point),
			        ev->ne, ev->ne, ev->differ, ev->cells);
		else if (ev->numeric)
			fprintf(out, "impact of %s, extended M_e (%dx%d): all %d cells agree (%d decided "
			        "numerically)", point_name(m, ev->point), ev->ne, ev->ne, ev->cells,
			        ev->numeric);
		else
			fprintf(out, "impact of %s, extended M_e (%dx%d): all %d cells agree symbolically",
			        point_name(m, ev->point), ev->ne, ev->ne, ev->cells);
		fprintf(out, "; guard, condition, impact rows and relabelling: %d cells, one "
		        "derivation for both methods\n", shared);
	}
	int d = event_differ(m);
	if (d)
		fprintf(out, "\n%d cells of the events' extended mass matrices differ\n", d);
}

/* ---- the generated reset ---- */

static void real(Str *s, double v, const RealType *rt)
{
	str_real(s, v, rt->suffix[0] == 'f');
}

/* W = M^-1 G' for the k columns of G' (W column-major, as G is row-major): M = L D L' factored
 * once by lower.c's lower_ldlt_factor, as accel does it and with its names (e_ij = (L D)_ij,
 * l_ij, D_i and r_i = 1/D_i; a pivot that is not positive, or NaN, returns its 1-based index),
 * then each column c by L y_c = G_c and x_c = D^-1 y_c - L' x_c.  The same operations in the
 * same order as one whole solve per column, so each column is the same to the last bit, for the
 * factorisation's cost once. */
static void solve_columns(Str *s, int n, int k, const RealType *rt)
{
	const char *r = rt->real;
	OpCount ops = {0};
	lower_ldlt_factor(s, n, rt, &ops);
	for (int c = 0; c < k; c++) {
		for (int i = 0; i < n; i++) {
			str_printf(s, "\tconst %s y%d_%d = G[%d]", r, c, i, c * n + i);
			for (int j = 0; j < i; j++)
				str_printf(s, "%sl%d_%d*y%d_%d", j ? " + " : i > 1 ? " - (" : " - ", i, j, c, j);
			str_puts(s, i > 1 ? ");\n" : ";\n");
		}
		for (int i = n - 1; i >= 0; i--) {
			str_printf(s, "\tconst %s x%d_%d = y%d_%d*r%d", r, c, i, c, i, i);
			for (int j = i + 1; j < n; j++)
				str_printf(s, "%sl%d_%d*x%d_%d", j > i + 1 ? " + " : n - i > 2 ? " - (" : " - ", j,
				           i, c, j);
			str_puts(s, n - i > 2 ? ");\n" : ";\n");
		}
		for (int i = 0; i < n; i++)
			str_printf(s, "\tW[%d] = x%d_%d;\n", c * n + i, c, i);
	}
}

void event_solve_code(Str *s, const Event *ev, int nq, const RealType *rt)
{
	const char *r = rt->real;
	int ne = ev->ne, k = ev->nimp, off = ne - nq;
	/* With release, M becomes M + rho G'G (lower triangle, all L D L' reads), rho = tr M / tr G'G */
	if (ev->release) {
		str_printf(s, "\tconst %s trM = ", r);
		for (int i = 0; i < ne; i++)
			str_printf(s, "%sM[%d]", i ? " + " : "", i * ne + i);
		str_printf(s, ";\n\tconst %s trG = ", r);
		for (int j = 0; j < k * ne; j++)
			str_printf(s, "%sG[%d]*G[%d]", j ? " + " : "", j, j);
		str_printf(s, ";\n\tif (!(trM > 0 && trG > 0))\n\t\treturn -1;\n\tconst %s rho = trM/trG;\n",
		           r);
		for (int i = 0; i < ne; i++)
			for (int j = 0; j <= i; j++) {
				str_printf(s, "\tM[%d] += rho*(", i * ne + j);
				for (int c = 0; c < k; c++)
					str_printf(s, "%sG[%d]*G[%d]", c ? " + " : "", c * ne + i, c * ne + j);
				str_puts(s, ");\n");
			}
	}
	solve_columns(s, ne, k, rt);
	/* the Schur complement A = G W, symmetric positive definite when G has full rank */
	for (int a = 0; a < k; a++)
		for (int c = 0; c < k; c++) {
			str_printf(s, "\tconst %s A%d_%d = ", r, a, c);
			for (int j = 0; j < ne; j++)
				str_printf(s, "%sG[%d]*W[%d]", j ? " + " : "", a * ne + j, c * ne + j);
			str_puts(s, ";\n");
		}
	str_puts(s, "\tif (!(A0_0 > 0))\n\t\treturn -1;\n");
	if (k == 1) {
		str_printf(s, "\tconst %s Lt0 = b[0]/A0_0;\n", r);
	} else if (k == 3) {
		/* Cramer's rule, the determinant against the product of the diagonal (Hadamard) */
		str_printf(s, "\tconst %s c0 = A1_1*A2_2 - A1_2*A2_1;\n", r);
		str_printf(s, "\tconst %s c1 = A1_2*A2_0 - A1_0*A2_2;\n", r);
		str_printf(s, "\tconst %s c2 = A1_0*A2_1 - A1_1*A2_0;\n", r);
		str_printf(s, "\tconst %s det = A0_0*c0 + A0_1*c1 + A0_2*c2;\n\tif (!(det > ", r);
		real(s, rt->suffix[0] == 'f' ? 1e-6 : 1e-12, rt);
		str_puts(s, "*A0_0*A1_1*A2_2))\n\t\treturn -1;\n");
		str_printf(s, "\tconst %s Lt0 = (c0*b[0] + (A0_2*A2_1 - A0_1*A2_2)*b[1] + "
		           "(A0_1*A1_2 - A0_2*A1_1)*b[2])/det;\n", r);
		str_printf(s, "\tconst %s Lt1 = (c1*b[0] + (A0_0*A2_2 - A0_2*A2_0)*b[1] + "
		           "(A0_2*A1_0 - A0_0*A1_2)*b[2])/det;\n", r);
		str_printf(s, "\tconst %s Lt2 = (c2*b[0] + (A0_1*A2_0 - A0_0*A2_1)*b[1] + "
		           "(A0_0*A1_1 - A0_1*A1_0)*b[2])/det;\n", r);
	} else {
		str_printf(s, "\tconst %s det = A0_0*A1_1 - A0_1*A1_0;\n\tif (!(det > ", r);
		real(s, rt->suffix[0] == 'f' ? 1e-6 : 1e-12, rt);
		str_puts(s, "*A0_0*A1_1))\n\t\treturn -1;\n");
		str_printf(s, "\tconst %s Lt0 = (A1_1*b[0] - A0_1*b[1])/det;\n", r);
		str_printf(s, "\tconst %s Lt1 = (A0_0*b[1] - A1_0*b[0])/det;\n", r);
	}
	for (int i = 0; i < nq; i++) {
		str_printf(s, "\tqdp[%d] = qd[%d]", i, i);
		for (int c = 0; c < k; c++)
			str_printf(s, " + W[%d]*Lt%d", c * ne + off + i, c);
		str_puts(s, ";\n");
	}
	/* the multipliers of M itself: L = Lt - rho b */
	for (int c = 0; c < k; c++) {
		str_printf(s, "\tconst %s L%d = Lt%d", r, c, c);
		if (ev->release)
			str_printf(s, " - rho*b[%d]", c);
		str_puts(s, ";\n");
	}
	if (ev->nx && ev->nz)
		str_printf(s, "\timpulse[0] = L0*sqrt%s(nrm[0]*nrm[0] + nrm[1]*nrm[1] + nrm[2]*nrm[2]);\n",
		           rt->suffix);
	else if (ev->nx)
		str_printf(s, "\timpulse[0] = L0*sqrt%s(nrm[0]*nrm[0] + nrm[1]*nrm[1]);\n", rt->suffix);
	else
		for (int c = 0; c < k; c++)
			str_printf(s, "\timpulse[%d] = L%d;\n", c, c);
}

/* Statements, each line indented once more (inside a block of the reset). */
static void indented(Str *s, const Str *code)
{
	for (const char *c = code->buf; c && *c; c++) {
		if (c == code->buf || c[-1] == '\n')
			str_putc(s, '\t');
		str_putc(s, *c);
	}
}

void event_check_code(Str *s, const Event *ev, const RealType *rt)
{
	const char *r = rt->real, *f = rt->suffix;
	int single = f[0] == 'f';
	double eps = single ? 4 * 1.1920928955078125e-7 : 4 * 2.220446049250313e-16;
	OpCount ops = {0};
	if (ev->rest_check) {
		Str c = {0};
		Node *rest = canon(ev->rest);
		cse_emit(&c, &rest, 1, "e", rt, &ops);
		str_printf(s, "\t{\n\t\t/* the restitution, of %s: in [0, 1] */\n\t\t%s e[1];\n",
		           ev->rest_check == 2 ? "parameters (checked before a run)" : "coordinates", r);
		indented(s, &c);
		str_puts(s, "\t\tif (!(e[0] >= ");
		str_real(s, -eps, single);
		str_puts(s, " && e[0] <= ");
		str_real(s, 1 + eps, single);
		str_printf(s, ")) {\n\t\t\timpulse[0] = e[0];\n\t\t\treturn %d;\n\t\t}\n\t}\n",
		           -ev->rest_check);
	}
	if (ev->set_check) {
		int n = ev->nset;
		Str c = {0}, iq = {0};
		Node **roots = arena_alloc(sizeof *roots * (size_t)(n * n + n));
		memcpy(roots, ev->Js, sizeof *roots * (size_t)(n * n));
		for (int a = 0; a < n; a++) {
			roots[n * n + a] = ev->S[ev->set_idx[a]];
			str_printf(&iq, "%s%d", a ? ", " : "", ev->set_idx[a]);
		}
		cse_emit(&c, roots, n * n + n, "Js", rt, &ops);
		str_printf(s, "\t{\n\t\t/* the relabelling's Jacobian on the coordinates it sets "
		           "(Js[0..%d], then S of those\n\t\t * coordinates): entry (i, j) scaled by "
		           "w_j / (|S_i| + w_i), w = max(|q|, 1), rows longer\n\t\t * than 1 to length "
		           "1, then its determinant by elimination with partial pivoting (event.c's\n"
		           "\t\t * sensitivity_det); near 0, the velocities cannot follow it */\n"
		           "\t\tstatic const int iq[%d] = {%s};\n\t\t%s Js[%d], w[%d];\n",
		           n * n - 1, n, iq.buf, r, n * n + n, n);
		indented(s, &c);
		str_printf(s,
		           "\t\t%s d = 1;\n"
		           "\t\tfor (int j = 0; j < %d; j++)\n"
		           "\t\t\tw[j] = fabs%s(q[iq[j]]) > 1 ? fabs%s(q[iq[j]]) : 1;\n"
		           "\t\tfor (int i = 0; i < %d; i++) {\n"
		           "\t\t\t%s len = 0;\n"
		           "\t\t\tfor (int j = 0; j < %d; j++) {\n"
		           "\t\t\t\tJs[%d*i + j] *= w[j]/(fabs%s(Js[%d + i]) + w[i]);\n"
		           "\t\t\t\tlen += Js[%d*i + j]*Js[%d*i + j];\n"
		           "\t\t\t}\n"
		           "\t\t\tlen = sqrt%s(len);\n"
		           "\t\t\tif (len != len)\n"
		           "\t\t\t\td = len;\n"
		           "\t\t\telse if (len > 1)\n"
		           "\t\t\t\tfor (int j = 0; j < %d; j++)\n"
		           "\t\t\t\t\tJs[%d*i + j] /= len;\n"
		           "\t\t}\n", r, n, f, f, n, r, n, n, f, n * n, n, n, f, n, n);
		str_printf(s,
		           "\t\tfor (int k = 0; k < %d && d != 0; k++) {\n"
		           "\t\t\tint piv = k;\n"
		           "\t\t\tfor (int i = k + 1; i < %d; i++)\n"
		           "\t\t\t\tif (fabs%s(Js[%d*i + k]) > fabs%s(Js[%d*piv + k]))\n"
		           "\t\t\t\t\tpiv = i;\n"
		           "\t\t\tif (piv != k) {\n"
		           "\t\t\t\td = -d;\n"
		           "\t\t\t\tfor (int j = 0; j < %d; j++) {\n"
		           "\t\t\t\t\tconst %s x = Js[%d*k + j];\n"
		           "\t\t\t\t\tJs[%d*k + j] = Js[%d*piv + j];\n"
		           "\t\t\t\t\tJs[%d*piv + j] = x;\n"
		           "\t\t\t\t}\n"
		           "\t\t\t}\n"
		           "\t\t\td *= Js[%d*k + k];\n"
		           "\t\t\tfor (int i = k + 1; i < %d && d != 0; i++) {\n"
		           "\t\t\t\tconst %s g = Js[%d*i + k]/Js[%d*k + k];\n"
		           "\t\t\t\tfor (int j = k; j < %d; j++)\n"
		           "\t\t\t\t\tJs[%d*i + j] -= g*Js[%d*k + j];\n"
		           "\t\t\t}\n"
		           "\t\t}\n", n, n, f, n, f, n, n, r, n, n, n, n, n, n, r, n, n, n, n, n);
		str_printf(s, "\t\tif (!(fabs%s(d) > ", f);
		str_real(s, single ? 1e-5 : EVENT_SINGULAR, single);
		str_puts(s, ")) {\n\t\t\tif (impulse)\n\t\t\t\timpulse[0] = d;\n\t\t\treturn -4;"
		         "\n\t\t}\n\t}\n");
	}
}

const char *event_check_doc(const Event *ev)
{
	Str s = {0};
	if (ev->rest_check)
		str_printf(&s, "  Returns %d (before anything else) when the restitution, of %s, is "
		           "outside [0, 1], its value in impulse[0].", -ev->rest_check,
		           ev->rest_check == 2 ? "parameters only" : "the coordinates");
	if (ev->set_check)
		str_puts(&s, "  Returns -4 when the relabelling is not invertible at q (the "
		         "determinant of S_q on the coordinates it sets, entry (i, j) scaled by w_j / "
		         "(|S_i| + w_i) with w = max(|q|, 1) and rows longer than 1 to length 1, is "
		         "below 1e-12 in magnitude, 1e-5 in float; that determinant in impulse[0] when "
		         "impulse is not NULL).");
	return s.buf ? s.buf : "";
}
