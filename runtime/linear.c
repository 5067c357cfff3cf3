/*
 * linear.c: the linearization of a model at a state, its eigenvalues, its controllability and
 * an LQR gain, with LAPACK.
 *
 * Requires: eom.h, rhs.c (rt_cholesky, rt_cholesky_solve), a method with generated Jacobians;
 *   LAPACK (dgeev, dgesvd, dgees, dgesv; Debian's liblapack-dev), declared here as the Fortran
 *   routines they are (column-major, every argument by pointer, the hidden lengths of the
 *   character arguments last).
 * Produces: rt_linearize (A, B of xdot = f(x, u), x = (q, qd), from M qdd = F: A = [[0, I],
 *   [-M^-1 R_q, -M^-1 R_qd]], B = [[0], [-M^-1 R_u]], R = M qdd - F), its eigenvalues, whether
 *   the state is an equilibrium, the rank of [B, AB, ..., A^(n-1) B]; rt_lqr (K = R^-1 B' P, P
 *   the stabilising solution of A'P + PA - P B R^-1 B' P + Q = 0 by the Schur method: the
 *   Hamiltonian's real Schur form ordered by dgees with its stable eigenvalues first, P =
 *   U21 U11^-1), the closed loop's eigenvalues; the text and the JSON of both.
 * Every matrix of the interface is row-major; the conversions to LAPACK's order are here.
 */
#include "eom.h"

#include <float.h>
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void dgeev_(const char *jobvl, const char *jobvr, const int *n, double *a, const int *lda,
            double *wr, double *wi, double *vl, const int *ldvl, double *vr, const int *ldvr,
            double *work, const int *lwork, int *info, size_t ljobvl, size_t ljobvr);
void dgesvd_(const char *jobu, const char *jobvt, const int *m, const int *n, double *a,
             const int *lda, double *s, double *u, const int *ldu, double *vt, const int *ldvt,
             double *work, const int *lwork, int *info, size_t ljobu, size_t ljobvt);
void dgees_(const char *jobvs, const char *sort, int (*select)(const double *, const double *),
            const int *n, double *a, const int *lda, int *sdim, double *wr, double *wi,
            double *vs, const int *ldvs, double *work, const int *lwork, int *bwork, int *info,
            size_t ljobvs, size_t lsort);
void dgesv_(const int *n, const int *nrhs, double *a, const int *lda, int *ipiv, double *b,
            const int *ldb, int *info);

/* Eigenvalues of the n*n row-major A (the same as of its transpose, which LAPACK sees). */
static int eigenvalues(int n, const double *A, double *wr, double *wi)
{
	double *a = malloc(sizeof *a * (size_t)(n * n + 8 * n + 1));
	if (!a)
		return -1;
	memcpy(a, A, sizeof *a * (size_t)(n * n));
	int lwork = 8 * n, info, one = 1;
	double dummy;
	dgeev_("N", "N", &n, a, &n, wr, wi, &dummy, &one, &dummy, &one, a + n * n, &lwork, &info, 1,
	       1);
	free(a);
	return info;
}

int rt_linearize(RtLinear *L, const RtModel *m, int method, const double *p, const double *u,
                 const double *q, const double *qd)
{
	memset(L, 0, sizeof *L);
	const RtMethod *me = &m->methods[method];
	int nq = m->nq, n = 2 * nq, nu = m->nu;
	L->n = n;
	L->nu = nu;
	if (!me->jacobians) {
		snprintf(L->error, sizeof L->error, "model '%s' has no Jacobians (regenerate it)",
		         m->name);
		return -1;
	}
	size_t need = (size_t)(n * n + n * nu + 4 * n + nu * n + 2 * n) + (size_t)(3 * nq * nq +
	              nq * nu + 2 * nq) + 1;
	double *w = calloc(need, sizeof *w);
	if (!w) {
		snprintf(L->error, sizeof L->error, "out of memory");
		return -1;
	}
	L->mem = w;
	L->A = w, w += n * n;
	L->B = w, w += n * nu;
	L->wr = w, w += n;
	L->wi = w, w += n;
	L->xdot = w, w += 2 * n;
	L->K = w, w += nu * n;
	L->cl_wr = w, w += n;
	L->cl_wi = w, w += n;
	double *M = w, *Rq = M + nq * nq, *Rqd = Rq + nq * nq, *Ru = Rqd + nq * nq;
	double *qdd = Ru + nq * nu, *col = qdd + nq;
	me->mass(q, p, M);
	me->forces(q, qd, p, u, qdd);
	int bad = rt_cholesky(nq, M);
	if (bad) {
		snprintf(L->error, sizeof L->error, "the mass matrix is not positive definite (pivot "
		         "%d, %s) at the state of the linearization", bad, m->q_names[bad - 1]);
		return -1;
	}
	rt_cholesky_solve(nq, M, qdd);
	me->jacobians(q, qd, qdd, p, u, Rq, Rqd, Ru);
	for (int i = 0; i < nq; i++) {
		L->A[i * n + nq + i] = 1;
		L->xdot[i] = qd[i];
		L->xdot[nq + i] = qdd[i];
	}
	for (int k = 0; k < n + nu; k++) {
		for (int i = 0; i < nq; i++)
			col[i] = k < nq ? Rq[i * nq + k] : k < n ? Rqd[i * nq + k - nq] : Ru[i * nu + k - n];
		rt_cholesky_solve(nq, M, col);
		for (int i = 0; i < nq; i++) {
			if (k < n)
				L->A[(nq + i) * n + k] = -col[i];
			else
				L->B[(nq + i) * nu + k - n] = -col[i];
		}
	}
	for (int i = 0; i < n * n + n * nu; i++)
		if (!isfinite(L->A[i])) {
			snprintf(L->error, sizeof L->error, "the linearization is not finite at this state");
			return -1;
		}
	L->xdot_max = 0;
	for (int i = 0; i < n; i++)
		L->xdot_max = fmax(L->xdot_max, fabs(L->xdot[i]));
	L->equilibrium = L->xdot_max <= RT_EQUILIBRIUM_TOL;
	if (eigenvalues(n, L->A, L->wr, L->wi)) {
		snprintf(L->error, sizeof L->error, "LAPACK dgeev failed on A");
		return -1;
	}
	/* controllability: the singular values of [B, AB, ..., A^(n-1) B], n x n*nu */
	L->ctrb_rank = 0;
	if (nu) {
		int cols = n * nu, mn = n < cols ? n : cols, lwork = 5 * (n + cols) + 64, info;
		double *C = calloc((size_t)(n * cols + mn + lwork), sizeof *C);
		if (!C) {
			snprintf(L->error, sizeof L->error, "out of memory");
			return -1;
		}
		double *s = C + n * cols, *work = s + mn, dummy;
		/* column-major: block j (columns j*nu..) is A^j B */
		for (int i = 0; i < n; i++)
			for (int c = 0; c < nu; c++)
				C[c * n + i] = L->B[i * nu + c];
		for (int j = 1; j < n; j++)
			for (int c = 0; c < nu; c++)
				for (int i = 0; i < n; i++) {
					double v = 0;
					for (int k = 0; k < n; k++)
						v += L->A[i * n + k] * C[((j - 1) * nu + c) * n + k];
					C[(j * nu + c) * n + i] = v;
				}
		int one = 1;
		dgesvd_("N", "N", &n, &cols, C, &n, s, &dummy, &one, &dummy, &one, work, &lwork, &info,
		        1, 1);
		if (info) {
			free(C);
			snprintf(L->error, sizeof L->error, "LAPACK dgesvd failed on the controllability "
			         "matrix");
			return -1;
		}
		L->ctrb_tol = (double)(n > cols ? n : cols) * s[0] * DBL_EPSILON;
		for (int i = 0; i < mn; i++)
			L->ctrb_rank += s[i] > L->ctrb_tol;
		free(C);
	}
	return 0;
}

static int stable(const double *wr, const double *wi)
{
	(void)wi;
	return *wr < 0;
}

int rt_lqr(RtLinear *L, const double *Qd, const double *Rd)
{
	int n = L->n, nu = L->nu, h = 2 * n;
	if (!nu) {
		snprintf(L->error, sizeof L->error, "the model has no inputs: no LQR gain");
		return -1;
	}
	int lwork = 8 * h + 64;
	double *H = calloc((size_t)(2 * h * h + h * 2 + lwork + 2 * n * n), sizeof *H);
	int *iw = calloc((size_t)(h + n + 1), sizeof *iw);
	if (!H || !iw) {
		free(H);
		free(iw);
		snprintf(L->error, sizeof L->error, "out of memory");
		return -1;
	}
	double *U = H + h * h, *wr = U + h * h, *wi = wr + h, *work = wi + h, *U11 = work + lwork,
	       *U21 = U11 + n * n;
	/* H = [[A, -B R^-1 B'], [-Q, -A']], column-major: H[i + j*h] */
	for (int i = 0; i < n; i++)
		for (int j = 0; j < n; j++) {
			double s = 0;
			for (int k = 0; k < nu; k++)
				s += L->B[i * nu + k] * L->B[j * nu + k] / Rd[k];
			H[i + j * h] = L->A[i * n + j];
			H[i + (n + j) * h] = -s;
			H[n + i + j * h] = i == j ? -Qd[i] : 0;
			H[n + i + (n + j) * h] = -L->A[j * n + i];
		}
	int sdim = 0, info;
	dgees_("V", "S", stable, &h, H, &h, &sdim, wr, wi, U, &h, work, &lwork, iw, &info, 1, 1);
	int status = -1;
	if (info)
		snprintf(L->error, sizeof L->error, "LAPACK dgees failed on the Hamiltonian (info %d)",
		         info);
	else if (sdim != n)
		snprintf(L->error, sizeof L->error, "the Hamiltonian has %d stable eigenvalues, not %d: "
		         "(A, B) is not stabilisable with these weights", sdim, n);
	else {
		/* P = U21 U11^-1: U11' P = U21' (P symmetric), column-major */
		for (int i = 0; i < n; i++)
			for (int j = 0; j < n; j++) {
				U11[j + i * n] = U[i + j * h];      /* U11' */
				U21[j + i * n] = U[n + i + j * h];  /* U21' */
			}
		dgesv_(&n, &n, U11, &n, iw, U21, &n, &info);
		if (info)
			snprintf(L->error, sizeof L->error, "U11 of the Riccati equation is singular");
		else {
			/* U21 now holds P' = P (column-major P[i + j*n]); K = R^-1 B' P */
			for (int k = 0; k < nu; k++)
				for (int j = 0; j < n; j++) {
					double s = 0;
					for (int i = 0; i < n; i++)
						s += L->B[i * nu + k] * U21[i + j * n];
					L->K[k * n + j] = s / Rd[k];
				}
			/* the closed loop A - B K */
			double *Acl = U11;
			for (int i = 0; i < n; i++)
				for (int j = 0; j < n; j++) {
					double s = L->A[i * n + j];
					for (int k = 0; k < nu; k++)
						s -= L->B[i * nu + k] * L->K[k * n + j];
					Acl[i * n + j] = s;
				}
			if (eigenvalues(n, Acl, L->cl_wr, L->cl_wi))
				snprintf(L->error, sizeof L->error, "LAPACK dgeev failed on A - B K");
			else {
				L->cl_stable = 1;
				for (int i = 0; i < n; i++)
					L->cl_stable &= L->cl_wr[i] < 0;
				L->have_lqr = 1;
				status = 0;
			}
		}
	}
	free(iw);
	free(H);
	return status;
}

void rt_linear_free(RtLinear *L)
{
	free(L->mem);
	L->mem = NULL;
}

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

void rt_linear_print(FILE *f, const RtModel *m, int method, const RtLinear *L)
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

void rt_linear_json(FILE *f, const RtModel *m, int method, const RtLinear *L, const double *q,
                    const double *qd, const double *u)
{
	int n = L->n, nu = L->nu;
	fprintf(f, "{\"model\": \"%s\", \"method\": \"%s\", ", m->name, m->methods[method].name);
	row(f, q, n / 2, "\"q\": [", ", ", "], ");
	row(f, qd, n / 2, "\"qd\": [", ", ", "], ");
	row(f, u, nu, "\"u\": [", ", ", "],\n");
	fputs(" \"A\": [", f);
	for (int i = 0; i < n; i++)
		row(f, L->A + i * n, n, i ? ", [" : "[", ", ", "]");
	fputs("],\n \"B\": [", f);
	for (int i = 0; i < n; i++)
		row(f, L->B + i * nu, nu, i ? ", [" : "[", ", ", "]");
	fputs("],\n \"eigenvalues\": [", f);
	for (int i = 0; i < n; i++)
		fprintf(f, "%s[%.17g, %.17g]", i ? ", " : "", L->wr[i] + 0.0, L->wi[i] + 0.0);
	fprintf(f, "],\n \"equilibrium\": %s}\n", L->equilibrium ? "true" : "false");
}
