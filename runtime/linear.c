/*
 * linear.c: the linearization of a model at a state, its eigenvalues, its controllability and
 * an LQR gain, with LAPACK.
 *
 * Requires: eom.h, rhs.c (rt_cholesky, rt_cholesky_solve), a method with generated Jacobians
 *   and a model without constraints (one with them is refused: A and B of its unconnected
 *   bodies would be wrong); LAPACK (dgeev, dgesvd, zgesvd, dgees, dgesv; Debian's
 *   liblapack-dev), declared here as the Fortran routines they are (column-major, every
 *   argument by pointer, complex numbers as pairs of doubles, the hidden lengths of the
 *   character arguments last).
 * Produces: rt_linearize (A, B of xdot = f(x, u), x = (q, qd), from M qdd = F: A = [[0, I],
 *   [-M^-1 R_q, -M^-1 R_qd]], B = [[0], [-M^-1 R_u]], R = M qdd - F), its eigenvalues, whether
 *   the state is an equilibrium, the rank of [B, AB, ..., A^(n-1) B], stabilisability (the PBH
 *   test, rank [A - lambda I, B] = n by zgesvd, at every eigenvalue that is not stable, stable
 *   meaning a real part below -RT_STABILITY_TOL |A|_1, and the mode that fails named by the
 *   state); rt_lqr (refused when (A, B) is not stabilisable; K = R^-1 B' P, P
 *   the stabilising solution of A'P + PA - P B R^-1 B' P + Q = 0 by the Schur method: the
 *   Hamiltonian's real Schur form ordered by dgees with its stable eigenvalues first, P =
 *   U21 U11^-1), the closed loop's eigenvalues (stable by the same tolerance, on |A - B K|_1).
 * Every matrix of the interface is row-major; the conversions to LAPACK's order are here.
 * Nothing is printed (the text and the JSON of both are eomsim's: runtime/eomsim/linreport.c).
 */
#include "eom.h"

#include <float.h>
#include <math.h>
#include <stddef.h>
#include <stdio.h>         /* snprintf */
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
void zgesvd_(const char *jobu, const char *jobvt, const int *m, const int *n, double *a,
             const int *lda, double *s, double *u, const int *ldu, double *vt, const int *ldvt,
             double *work, const int *lwork, double *rwork, int *info, size_t ljobu,
             size_t ljobvt);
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

/* |X|_1 of the n*n row-major X: its largest column sum, the scale of its eigenvalues. */
static double norm1(int n, const double *X)
{
	double best = 0;
	for (int j = 0; j < n; j++) {
		double s = 0;
		for (int i = 0; i < n; i++)
			s += fabs(X[i * n + j]);
		best = fmax(best, s);
	}
	return best;
}

/* Stable: a real part below -RT_STABILITY_TOL * scale, not merely below 0. */
static int stable_at(double re, double scale)
{
	return re < -RT_STABILITY_TOL * scale;
}

/* One term of a combination of the state with a complex coefficient, its negligible part left
 * out: "th2" (first, 1), " - 0.319i th2_dot", " + (0.5-0.2i) x". */
static int term_text(char *b, size_t size, int first, double re, double im, const char *name,
                     const char *suffix)
{
	double big = fmax(fabs(re), fabs(im));
	const char *sep = first ? "" : " + ";
	if (fabs(re) <= 1e-9 * big || fabs(im) <= 1e-9 * big) {
		double v = fabs(im) <= 1e-9 * big ? re : im;
		const char *i = fabs(im) <= 1e-9 * big ? "" : "i";
		if (v < 0)
			sep = first ? "-" : " - ";
		if (fabs(v) == 1 && !*i)
			return snprintf(b, size, "%s%s%s", sep, name, suffix);
		return snprintf(b, size, "%s%.3g%s %s%s", sep, fabs(v), i, name, suffix);
	}
	return snprintf(b, size, "%s(%.3g%+.3gi) %s%s", sep, re, im, name, suffix);
}

/* "-1.7e-16 +- 3.13209i" (a pair) or "0", after prefix. */
static int eig_name(char *b, size_t size, const char *prefix, double re, double im)
{
	if (im)
		return snprintf(b, size, "%s%.6g +- %.6gi", prefix, re + 0.0, im);
	return snprintf(b, size, "%s%.6g", prefix, re + 0.0);
}

/* The PBH test of one eigenvalue lambda = re + i im of A: the singular values of the complex
 * n x (n + nu) matrix [A - lambda I, B] (zgesvd).  Returns its rank (singular values above
 * RT_STABILITY_TOL times the largest), -1 when LAPACK fails; z (2n: re, im) gets the left
 * singular vector of the smallest, u with u^H [A - lambda I, B] = 0 when the rank is short. */
static int pbh_rank(const RtLinear *L, double re, double im, double *z)
{
	int n = L->n, nu = L->nu, cols = n + nu, lwork = 4 * (2 * n + cols) + 64, info, one = 1;
	double *a = calloc((size_t)(2 * n * cols + 2 * n * n + n + 2 * lwork + 5 * n), sizeof *a);
	if (!a)
		return -1;
	double *u = a + 2 * n * cols, *s = u + 2 * n * n, *work = s + n, *rwork = work + 2 * lwork;
	double dummy[2];
	/* column-major complex: entry (i, j) at 2 (i + j n) */
	for (int i = 0; i < n; i++) {
		for (int j = 0; j < n; j++)
			a[2 * (i + j * n)] = L->A[i * n + j];
		a[2 * (i + i * n)] -= re;
		a[2 * (i + i * n) + 1] = -im;
		for (int c = 0; c < nu; c++)
			a[2 * (i + (n + c) * n)] = L->B[i * nu + c];
	}
	zgesvd_("A", "N", &n, &cols, a, &n, s, u, &n, dummy, &one, work, &lwork, rwork, &info, 1,
	        1);
	int rank = -1;
	if (!info) {
		rank = 0;
		for (int i = 0; i < n; i++)
			rank += s[i] > RT_STABILITY_TOL * s[0];
		memcpy(z, u + 2 * n * (n - 1), sizeof *z * (size_t)(2 * n));
	}
	free(a);
	return rank;
}

/* L->stabilisable and L->stab_why: every eigenvalue of A that is not stable through the PBH
 * test, each pair and each repeated value once.  -1 when LAPACK fails. */
static int stabilisability(RtLinear *L, const RtModel *m)
{
	int n = L->n, nq = n / 2;
	double *z = malloc(sizeof *z * (size_t)(2 * n));
	if (!z)
		return -1;
	L->stab_scale = norm1(n, L->A);
	L->stabilisable = 1;
	L->stab_why[0] = 0;
	size_t len = 0, size = sizeof L->stab_why;
	int others = 0, lost = 0;
	for (int k = 0; k < n; k++) {
		double re = L->wr[k], im = L->wi[k];
		if (im < 0 || stable_at(re, L->stab_scale))
			continue;
		int seen = 0;
		for (int j = 0; j < k; j++)
			seen |= L->wi[j] >= 0 && hypot(L->wr[j] - re, L->wi[j] - im) <=
			        RT_STABILITY_TOL * fmax(L->stab_scale, 1);
		if (seen)
			continue;
		int rank = pbh_rank(L, re, im, z);
		if (rank < 0) {
			free(z);
			return -1;
		}
		if (rank == n)
			continue;
		if (L->stabilisable == 0) {
			/* the other modes: their eigenvalues, while there is room (and room to count the
			 * rest) */
			if (len + 80 < size)
				len += (size_t)eig_name(L->stab_why + len, size - len, others++ ? ", " :
				                        "; nor can the eigenvalues ", re, im);
			else
				lost++;
			continue;
		}
		L->stabilisable = 0;
		/* the combination z^H x, scaled so that its largest coefficient is 1 */
		int big = 0;
		for (int i = 1; i < n; i++)
			if (hypot(z[2 * i], z[2 * i + 1]) > hypot(z[2 * big], z[2 * big + 1]))
				big = i;
		double br = z[2 * big], bi = -z[2 * big + 1], bb = br * br + bi * bi;
		len += (size_t)eig_name(L->stab_why, size, "the eigenvalue ", re, im);
		len += (size_t)snprintf(L->stab_why + len, size - len, " of A (real part not below "
		                        "-%g |A|_1 = %.3g) cannot be moved by the inputs: rank [A - "
		                        "lambda I, B] = %d of %d; the combination ", RT_STABILITY_TOL,
		                        -RT_STABILITY_TOL * L->stab_scale, rank, n);
		int terms = 0;
		for (int i = 0; i < n && len < size; i++) {
			double cr = z[2 * i], ci = -z[2 * i + 1];   /* conj(z_i) / conj(z_big) */
			double tr = (cr * br + ci * bi) / bb, ti = (ci * br - cr * bi) / bb;
			if (hypot(tr, ti) <= 1e-6)
				continue;
			len += (size_t)term_text(L->stab_why + len, size - len, !terms++, tr, ti,
			                         m->q_names[i % nq], i < nq ? "" : "_dot");
		}
		if (len < size)
			len += (size_t)snprintf(L->stab_why + len, size - len, " moves as exp(lambda t) "
			                        "whatever the inputs");
	}
	if (lost && len < size)
		snprintf(L->stab_why + len, size - len, " and %d more", lost);
	free(z);
	return 0;
}

int rt_linearize(RtLinear *L, const RtModel *m, int method, const double *p, const double *u,
                 const double *q, const double *qd)
{
	memset(L, 0, sizeof *L);
	const RtMethod *me = &m->methods[method];
	int nq = m->nq, n = 2 * nq, nu = m->nu;
	L->n = n;
	L->nu = nu;
	if (m->nconstraints > 0) {
		size_t len = (size_t)snprintf(L->error, sizeof L->error, "model '%s' has constraints (",
		                              m->name);
		for (int i = 0; i < m->nconstraints && len < sizeof L->error; i++)
			len += (size_t)snprintf(L->error + len, sizeof L->error - len, "%s%s", i ? ", " : "",
			                        m->constraint_names[i]);
		if (len < sizeof L->error)
			snprintf(L->error + len, sizeof L->error - len, "); the linearization of constrained "
			         "models is not supported yet (that of its unconnected bodies would be wrong)");
		return -1;
	}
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
		if (stabilisability(L, m)) {
			snprintf(L->error, sizeof L->error, "LAPACK zgesvd failed on [A - lambda I, B]");
			return -1;
		}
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
	if (!L->stabilisable) {
		snprintf(L->error, sizeof L->error, "(A, B) is not stabilisable, no LQR gain: %s",
		         L->stab_why);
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
				double scale = norm1(n, Acl);
				L->cl_stable = 1;
				for (int i = 0; i < n; i++)
					L->cl_stable &= stable_at(L->cl_wr[i], scale);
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
