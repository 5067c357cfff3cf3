/*
 * linear.c: the linearization of a model at a state, its eigenvalues, its controllability and
 * an LQR gain, with LAPACK.
 *
 * Requires: eom.h, rhs.c (rt_cholesky, rt_cholesky_solve), a method with generated Jacobians
 *   (a model without constraints) or a model's constraint functions (phi, Phi_q, gamma);
 *   LAPACK (dgeev, dgesvd, zgesvd, dgees, dgesv, dgeqp3; Debian's liblapack-dev), declared
 *   here as the Fortran routines they are (column-major, every argument by pointer, complex
 *   numbers as pairs of doubles, the hidden lengths of the character arguments last).
 * Produces: rt_linearize_with (and rt_linearize, its defaults): A, B of xdot = f(x, u).
 *   Without constraints x = (q, qd), from M qdd = F: A = [[0, I], [-M^-1 R_q, -M^-1 R_qd]],
 *   B = [[0], [-M^-1 R_u]], R = M qdd - F.  With holonomic constraints x = (q_ind, qd_ind), the
 *   independent coordinates named or those QR with column pivoting of Phi_q (dgeqp3) leaves;
 *   the reduced dynamics (q_dep by Newton on phi = 0, qd_dep = -Phi_dep^-1 Phi_ind qd_ind, qdd
 *   from the index-1 KKT solve by dgesv) differentiated by Ridders' extrapolation of central
 *   differences, with its error estimate; a state off the constraints projected first (a
 *   note).  With velocity constraints A(q) qd = 0 x = (q_ind, u_ind), the independent speeds
 *   those QR with column pivoting of [Phi_q; A] leaves (or named), the dependent rates from
 *   [Phi_q; A] qd = 0, the KKT solve on the stacked constraints, and q_ind's rates
 *   differentiated with the accelerations.  Then the states kept (named, or all less the
 *   cyclic coordinates off an equilibrium: those no kept state's row depends on), its eigenvalues, whether the state is an equilibrium (and steady in the
 *   states kept), the rank of [B, AB, ..., A^(n-1) B], stabilisability (the PBH
 *   test, rank [A - lambda I, B] = n by zgesvd, at every eigenvalue that is not stable, stable
 *   meaning a real part below -RT_STABILITY_TOL |A|_1, and the mode that fails named by the
 *   state); rt_lqr (refused when (A, B) is not stabilisable; K = R^-1 B' P, P
 *   the stabilising solution of A'P + PA - P B R^-1 B' P + Q = 0 by the Schur method: the
 *   Hamiltonian's real Schur form ordered by dgees with its stable eigenvalues first, P =
 *   U21 U11^-1, its relative residual checked: rt_lqr_warning above RT_RICCATI_TOL, refused at 1 or
 *   more), the closed loop's eigenvalues (stable by the same tolerance, on |A - B K|_1);
 *   rt_linear_state_name.
 * Breaks: independent coordinates whose complement leaves Phi_q singular, a state named that is
 *   dependent (or whose speed is), singular constraints (on positions or velocities): errors naming them (L->error, L->error_opt), never a NaN.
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

/* Newton on phi = 0 for the dependent coordinates: at most this many steps. */
#define RT_LIN_NEWTON 50
/* Ridders' tableau: rows, the factor by which each row's step shrinks, the first step
 * (relative to 1 + |x_k|) and the largest number of degrees of freedom. */
#define RT_LIN_NTAB 10
#define RT_LIN_CON 1.4
#define RT_LIN_H0 0.05
#define RT_LIN_STACK 512
/* Phi_q has full row rank, and its dependent columns are invertible, when the ratio of the
 * smallest to the largest pivot (singular value) is above this. */
#define RT_LIN_RANK_TOL 1e-10
/* A state this close (largest component) to the constraints is on them. */
#define RT_LIN_ON 1e-10
/* A coordinate is cyclic when its column of A is at most this times |A|_1 (plus the
 * difference quotients' error). */
#define RT_LIN_CYCLIC_TOL 1e-9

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
void dgeqp3_(const int *m, const int *n, double *a, const int *lda, int *jpvt, double *tau,
             double *work, const int *lwork, int *info);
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
	int n = L->n;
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
			                         m->q_names[L->state_q[i]], i < L->nxq ? "" : "_dot");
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

/* ---- the full linearization, before states are left out: x = (q_ind, qd_ind) ---- */

/* What the difference quotients of a constrained model need: the model at p and u, the base
 * state (consistent), the independent and dependent coordinates and the buffers. */
typedef struct {
	const RtModel *m;
	const RtMethod *me;
	const double *p;
	double *u;              /* nu + 1: a copy, perturbed for B */
	int nq, nc, ni;
	const int *ind, *dep;
	/* the velocity constraints (nv rows) and the independent speeds: ns of them, sind, the
	 * dependent ones sdep (nc + nv); without velocity constraints ns = ni, sind = ind and
	 * sdep = dep.  f's values: nout = ni (the independent accelerations) without, ni + ns (the
	 * independent coordinates' rates, then the independent speeds' accelerations) with. */
	int nv, ns, nout;
	const int *sind, *sdep;
	double *q0, *qd0;       /* the consistent base state */
	double *q, *qd, *M, *G, *phi, *K, *rhs, *Gd, *y;
	int *ipiv;
} Red;

/* Solve the nc x nc Gd (row-major, copied) against the nc values of y in place (dgesv).  0, or
 * -1 when it is singular. */
static int dep_solve_n(Red *R, int nc, const double *Gd, double *y)
{
	int one = 1, info;
	for (int i = 0; i < nc; i++)
		for (int j = 0; j < nc; j++)
			R->K[i + j * nc] = Gd[i * nc + j];
	dgesv_(&nc, &one, R->K, &nc, R->ipiv, y, &nc, &info);
	return info ? -1 : 0;
}

static int dep_solve(Red *R, const double *Gd, double *y)
{
	return dep_solve_n(R, R->nc, Gd, y);
}

/* The stacked [Phi_q; A] at R->q into R->G (nc + nv rows of nq; Phi_q alone without velocity
 * constraints, as the Newton left it). */
static void stacked(Red *R)
{
	if (R->nc)
		R->m->constraint_jacobian(R->q, R->p, R->G);
	if (R->nv)
		R->m->velocity_jacobian(R->q, R->p, R->G + R->nc * R->nq);
}

/* Gd = the columns dep of G (nc x nq). */
static void dep_columns(const Red *R, const double *G, double *Gd)
{
	for (int i = 0; i < R->nc; i++)
		for (int j = 0; j < R->nc; j++)
			Gd[i * R->nc + j] = G[i * R->nq + R->dep[j]];
}

/* R->q, R->qd: the consistent state with the independent coordinates qi and speeds qdi: the
 * dependent coordinates by Newton on phi = 0 from R->q0 (steps -Gd^-1 phi until the correction
 * is rounding), their speeds -Gd^-1 G_ind qdi.  0, or -1 (singular, or no convergence). */
static int red_state(Red *R, const double *qi, const double *qdi)
{
	int nq = R->nq, nc = R->nc;
	memcpy(R->q, R->q0, sizeof *R->q * (size_t)nq);
	for (int k = 0; k < R->ni; k++)
		R->q[R->ind[k]] = qi[k];
	double scale = 1;
	for (int i = 0; i < nq; i++)
		scale = fmax(scale, fabs(R->q[i]));
	int done = !nc;
	for (int it = 0; it < RT_LIN_NEWTON && !done; it++) {
		R->m->constraints(R->q, R->p, R->phi);
		R->m->constraint_jacobian(R->q, R->p, R->G);
		dep_columns(R, R->G, R->Gd);
		if (dep_solve(R, R->Gd, R->phi))
			return -1;
		double big = 0;
		for (int j = 0; j < nc; j++) {
			R->q[R->dep[j]] -= R->phi[j];
			big = fmax(big, fabs(R->phi[j]));
		}
		if (!isfinite(big))
			return -1;
		/* one more step after the correction reached rounding */
		done = big <= 16 * DBL_EPSILON * scale;
		if (done) {
			R->m->constraints(R->q, R->p, R->phi);
			R->m->constraint_jacobian(R->q, R->p, R->G);
			dep_columns(R, R->G, R->Gd);
			if (dep_solve(R, R->Gd, R->phi))
				return -1;
			for (int j = 0; j < nc; j++)
				R->q[R->dep[j]] -= R->phi[j];
		}
	}
	if (!done)
		return -1;
	/* the speeds: [Phi_q; A] qd = 0 for the dependent ones */
	int nk = nc + R->nv;
	stacked(R);
	for (int i = 0; i < nk; i++)
		for (int j = 0; j < nk; j++)
			R->Gd[i * nk + j] = R->G[i * nq + R->sdep[j]];
	memset(R->qd, 0, sizeof *R->qd * (size_t)nq);
	for (int k = 0; k < R->ns; k++)
		R->qd[R->sind[k]] = qdi[k];
	for (int i = 0; i < nk; i++) {
		double s = 0;
		for (int k = 0; k < R->ns; k++)
			s += R->G[i * nq + R->sind[k]] * qdi[k];
		R->y[i] = -s;
	}
	if (dep_solve_n(R, nk, R->Gd, R->y))
		return -1;
	for (int j = 0; j < nk; j++)
		R->qd[R->sdep[j]] = R->y[j];
	return 0;
}

/* f at the consistent state of (qi, qdi) and R->u, into out (R->nout): the index-1 solve
 * [[M, -G'], [G, 0]] (qdd, lambda) = (F, gamma) by dgesv, G = [Phi_q; A] and gamma their
 * biases, qdd restricted to the independent speeds, after the independent coordinates' rates
 * when there are velocity constraints.  0, or -1. */
static int red_qdd(Red *R, const double *qi, const double *qdi, double *out)
{
	if (red_state(R, qi, qdi))
		return -1;
	int nq = R->nq, nc = R->nc + R->nv, n = nq + nc, one = 1, info;
	R->me->mass(R->q, R->p, R->M);
	R->me->forces(R->q, R->qd, R->p, R->u, R->rhs);
	if (R->nc)
		R->m->constraint_bias(R->q, R->qd, R->p, R->rhs + nq);
	if (R->nv)
		R->m->velocity_bias(R->q, R->qd, R->p, R->rhs + nq + R->nc);
	double *K = R->K;
	memset(K, 0, sizeof *K * (size_t)(n * n));
	for (int i = 0; i < nq; i++)
		for (int j = 0; j < nq; j++)
			K[i + j * n] = R->M[i * nq + j];
	for (int a = 0; a < nc; a++)
		for (int j = 0; j < nq; j++) {
			K[nq + a + j * n] = R->G[a * nq + j];
			K[j + (nq + a) * n] = -R->G[a * nq + j];
		}
	dgesv_(&n, &one, K, &n, R->ipiv, R->rhs, &n, &info);
	if (info)
		return -1;
	int off = R->nout - R->ns;
	for (int k = 0; k < off; k++)
		out[k] = R->qd[R->ind[k]];
	for (int k = 0; k < R->ns; k++)
		out[off + k] = R->rhs[R->sind[k]];
	for (int k = 0; k < R->nout; k++)
		if (!isfinite(out[k]))
			return -1;
	return 0;
}

/* f at the base with variable k moved by h: k < ni a coordinate, < ni + ns a speed, else an
 * input. */
static int red_at(Red *R, double *xi, int k, double h, double *out)
{
	int ni = R->ni, n = ni + R->ns;
	double keep = 0;
	if (k < n)
		xi[k] += h;
	else
		keep = R->u[k - n], R->u[k - n] += h;
	int bad = red_qdd(R, xi, xi + ni, out);
	if (k < n)
		xi[k] -= h;
	else
		R->u[k - n] = keep;
	return bad;
}

/* Ridders' extrapolation of central differences (Numerical Recipes' dfridr, for a vector):
 * the derivative of the nout values of f by variable k into d, the tableau's error estimate
 * (largest component) into *err.  h0: the first step, shrunk by RT_LIN_CON each row.  0, or -1
 * when the state cannot be made consistent at any step tried. */
static int ridders(Red *R, double *xi, int k, double h0, double *d, double *err, double *work)
{
	int ni = R->nout, nt = RT_LIN_NTAB;
	double *a = work, *fp = a + nt * nt * ni, *fm = fp + ni;
	double c2 = RT_LIN_CON * RT_LIN_CON;
	/* a first step at which both sides are consistent */
	int tries = 0;
	while (red_at(R, xi, k, h0, fp) || red_at(R, xi, k, -h0, fm)) {
		if (++tries == 20)
			return -1;
		h0 /= 4;
	}
#define TAB(i, j) (a + ((i) * nt + (j)) * ni)
	for (int c = 0; c < ni; c++)
		TAB(0, 0)[c] = (fp[c] - fm[c]) / (2 * h0);
	*err = HUGE_VAL;
	double h = h0;
	memcpy(d, TAB(0, 0), sizeof *d * (size_t)ni);
	for (int i = 1; i < nt; i++) {
		h /= RT_LIN_CON;
		if (red_at(R, xi, k, h, fp) || red_at(R, xi, k, -h, fm))
			return -1;
		for (int c = 0; c < ni; c++)
			TAB(0, i)[c] = (fp[c] - fm[c]) / (2 * h);
		double fac = c2;
		for (int j = 1; j <= i; j++) {
			double errt = 0;
			for (int c = 0; c < ni; c++) {
				TAB(j, i)[c] = (TAB(j - 1, i)[c] * fac - TAB(j - 1, i - 1)[c]) / (fac - 1);
				errt = fmax(errt, fmax(fabs(TAB(j, i)[c] - TAB(j - 1, i)[c]),
				                       fabs(TAB(j, i)[c] - TAB(j - 1, i - 1)[c])));
			}
			fac *= c2;
			if (errt <= *err) {
				*err = errt;
				memcpy(d, TAB(j, i), sizeof *d * (size_t)ni);
			}
		}
		double last = 0;
		for (int c = 0; c < ni; c++)
			last = fmax(last, fabs(TAB(i, i)[c] - TAB(i - 1, i - 1)[c]));
		if (last >= 2 * *err)
			break;
	}
#undef TAB
	return 0;
}

/* "th1, th3": the names of the coordinates idx[0..n), into b. */
static void names_of(char *b, size_t size, const RtModel *m, const int *idx, int n)
{
	size_t len = 0;
	b[0] = 0;
	for (int i = 0; i < n && len < size; i++)
		len += (size_t)snprintf(b + len, size - len, "%s%s", i ? ", " : "", m->q_names[idx[i]]);
}

const char *rt_linear_state_name(const RtLinear *L, const RtModel *m, int i, char *b,
                                 size_t size)
{
	snprintf(b, size, "%s%s", m->q_names[L->state_q[i]], i < L->nxq ? "" : "_dot");
	return b;
}

/* The full A (2nq x 2nq), B and xdot of a model without constraints, from its Jacobians:
 * A = [[0, I], [-M^-1 R_q, -M^-1 R_qd]], B = [[0], [-M^-1 R_u]]. */
static int analytic(RtLinear *L, const RtModel *m, const RtMethod *me, const double *p,
                    const double *u, const double *q, const double *qd, double *Af, double *Bf,
                    double *xf)
{
	int nq = m->nq, n = 2 * nq, nu = m->nu;
	double *w = calloc((size_t)(3 * nq * nq + nq * nu + 2 * nq) + 1, sizeof *w);
	if (!w) {
		snprintf(L->error, sizeof L->error, "out of memory");
		return -1;
	}
	double *M = w, *Rq = M + nq * nq, *Rqd = Rq + nq * nq, *Ru = Rqd + nq * nq;
	double *qdd = Ru + nq * nu, *col = qdd + nq;
	me->mass(q, p, M);
	me->forces(q, qd, p, u, qdd);
	int bad = rt_cholesky(nq, M);
	if (bad) {
		snprintf(L->error, sizeof L->error, "the mass matrix is not positive definite (pivot "
		         "%d, %s) at the state of the linearization", bad, m->q_names[bad - 1]);
		free(w);
		return -1;
	}
	rt_cholesky_solve(nq, M, qdd);
	me->jacobians(q, qd, qdd, p, u, Rq, Rqd, Ru);
	for (int i = 0; i < nq; i++) {
		Af[i * n + nq + i] = 1;
		xf[i] = qd[i];
		xf[nq + i] = qdd[i];
	}
	for (int k = 0; k < n + nu; k++) {
		for (int i = 0; i < nq; i++)
			col[i] = k < nq ? Rq[i * nq + k] : k < n ? Rqd[i * nq + k - nq] : Ru[i * nu + k - n];
		rt_cholesky_solve(nq, M, col);
		for (int i = 0; i < nq; i++) {
			if (k < n)
				Af[(nq + i) * n + k] = -col[i];
			else
				Bf[(nq + i) * nu + k - n] = -col[i];
		}
	}
	free(w);
	return 0;
}

/* The condition of Gd (nc x nc, row-major): its smallest singular value over its largest, 0
 * when LAPACK fails. */
static double dep_condition(int nc, const double *Gd)
{
	int lwork = 5 * nc + 64, info, one = 1;
	double *a = malloc(sizeof *a * (size_t)(nc * nc + nc + lwork));
	if (!a)
		return 0;
	memcpy(a, Gd, sizeof *a * (size_t)(nc * nc));
	double *s = a + nc * nc, *work = s + nc, dummy;
	dgesvd_("N", "N", &nc, &nc, a, &nc, s, &dummy, &one, &dummy, &one, work, &lwork, &info, 1,
	        1);
	double r = info || !(s[0] > 0) ? 0 : s[nc - 1] / s[0];
	free(a);
	return r;
}

/* The independent coordinates of a constrained model at q (R->ind, R->dep, both in the model's
 * order): the named ones, or the columns of Phi_q that QR with column pivoting (dgeqp3) does
 * not take as pivots.  0, or -1 with L->error. */
static int choose_independent(RtLinear *L, Red *R, const RtLinOptions *o, const double *q,
                              int *ind, int *dep)
{
	const RtModel *m = R->m;
	int nq = R->nq, nc = R->nc, ni = R->ni;
	int *is_dep = calloc((size_t)nq, sizeof *is_dep);
	if (!is_dep) {
		snprintf(L->error, sizeof L->error, "out of memory");
		return -1;
	}
	m->constraint_jacobian(q, R->p, R->G);
	if (o->independent) {
		for (int i = 0; i < nq; i++)
			is_dep[i] = 1;
		for (int k = 0; k < o->nindependent; k++)
			is_dep[o->independent[k]] = 0;
		int given = 0;
		for (int i = 0; i < nq; i++)
			given += !is_dep[i];
		if (given != o->nindependent || given != ni) {
			L->error_opt = "--independent";
			snprintf(L->error, sizeof L->error, "model '%s' has %d degree%s of freedom (%d "
			         "coordinates, %d constraints): name %d different independent "
			         "coordinate%s, not %d", m->name, ni, ni == 1 ? "" : "s", nq, nc, ni,
			         ni == 1 ? "" : "s", o->nindependent);
			free(is_dep);
			return -1;
		}
	} else {
		int lwork = 3 * nq + 64 + 64 * nq, info;
		double *a = malloc(sizeof *a * (size_t)(nc * nq + nq + lwork));
		int *jpvt = calloc((size_t)nq, sizeof *jpvt);
		if (!a || !jpvt) {
			free(a);
			free(jpvt);
			free(is_dep);
			snprintf(L->error, sizeof L->error, "out of memory");
			return -1;
		}
		for (int i = 0; i < nc; i++)
			for (int j = 0; j < nq; j++)
				a[i + j * nc] = R->G[i * nq + j];
		dgeqp3_(&nc, &nq, a, &nc, jpvt, a + nc * nq, a + nc * nq + nq, &lwork, &info);
		double r0 = fabs(a[0]), rl = fabs(a[(nc - 1) + (nc - 1) * nc]);
		for (int k = 0; k < nc; k++)
			is_dep[jpvt[k] - 1] = 1;
		free(a);
		free(jpvt);
		if (info || !(rl > RT_LIN_RANK_TOL * r0)) {
			snprintf(L->error, sizeof L->error, "the constraints of model '%s' are redundant "
			         "or singular at this state: Phi_q has no full row rank (QR with column "
			         "pivoting: |R_%d%d| / |R_11| = %.3g)", m->name, nc, nc, r0 > 0 ? rl / r0 : 0);
			free(is_dep);
			return -1;
		}
	}
	for (int i = 0, a = 0, b = 0; i < nq; i++) {
		if (is_dep[i])
			dep[b++] = i;
		else
			ind[a++] = i;
	}
	free(is_dep);
	return 0;
}

/* The independent speeds of a model with velocity constraints at R->q (R->sind, R->sdep,
 * both in the model's order): those of o->independent_speeds, or the columns of the stacked
 * [Phi_q; A] that QR with column pivoting (dgeqp3) does not take as pivots, the dependent
 * coordinates' rates taken first (they must be dependent), the columns scaled so that the
 * rates of the states named (by 1e-4) and those a velocities line gives (by 1e-2) are taken
 * last: they stay independent where the constraints allow.  The dependent columns must be
 * invertible.  0, or -1 with L->error. */
static int choose_speeds(RtLinear *L, Red *R, const RtLinOptions *o, int *sind, int *sdep)
{
	const RtModel *m = R->m;
	int nq = R->nq, nk = R->nc + R->nv, ns = R->ns;
	int lwork = 3 * nq + 64 + 64 * nq, info;
	double *a = malloc(sizeof *a * (size_t)(nk * nq + nq + lwork + nk * nk) + 1);
	int *jpvt = calloc((size_t)nq + 1, sizeof *jpvt), *is_dep = calloc((size_t)nq + 1,
	                                                                   sizeof *is_dep);
	if (!a || !jpvt || !is_dep) {
		free(a);
		free(jpvt);
		free(is_dep);
		snprintf(L->error, sizeof L->error, "out of memory");
		return -1;
	}
	stacked(R);
	if (o->independent_speeds) {
		for (int i = 0; i < nq; i++)
			is_dep[i] = 1;
		for (int k = 0; k < o->nindependent_speeds; k++)
			is_dep[o->independent_speeds[k]] = 0;
	} else {
		for (int j = 0; j < nq; j++) {
			double scale = 1;
			if (m->velocity_given && m->velocity_given[j])
				scale = 1e-2;
			for (int k = 0; k < o->nstates; k++)
				if (o->states[k] == j)
					scale = 1e-4;
			for (int i = 0; i < nk; i++)
				a[i + j * nk] = R->G[i * nq + j] * scale;
		}
		for (int k = 0; k < R->nc; k++)
			jpvt[R->dep[k]] = 1;
		dgeqp3_(&nk, &nq, a, &nk, jpvt, a + nk * nq, a + nk * nq + nq, &lwork, &info);
		for (int k = 0; k < nk && !info; k++)
			is_dep[jpvt[k] - 1] = 1;
	}
	int given = 0;
	for (int i = 0, x = 0, y = 0; i < nq; i++) {
		if (is_dep[i] && y < nk)
			sdep[y++] = i;
		else if (!is_dep[i] && x < ns)
			sind[x++] = i;
		given += !is_dep[i];
	}
	int status = 0;
	if (given != ns) {
		L->error_opt = "--independent";
		snprintf(L->error, sizeof L->error, "model '%s' has %d independent speeds (%d "
		         "coordinates, %d constraints on positions and %d on velocities), not %d",
		         m->name, ns, nq, R->nc, R->nv, given);
		status = -1;
	} else {
		double *Gd = a + nk * nq + nq + lwork;
		for (int i = 0; i < nk; i++)
			for (int j = 0; j < nk; j++)
				Gd[i * nk + j] = R->G[i * nq + sdep[j]];
		double cond = dep_condition(nk, Gd);
		if (!(cond > RT_LIN_RANK_TOL)) {
			char d[256];
			names_of(d, sizeof d, m, sdep, nk);
			snprintf(L->error, sizeof L->error, "the constraints of model '%s' on positions "
			         "and velocities do not determine the rates of %s at this state ([Phi_q; "
			         "A] restricted to them: smallest singular value / largest = %.3g): they "
			         "are redundant or singular", m->name, d, cond);
			status = -1;
		}
	}
	free(a);
	free(jpvt);
	free(is_dep);
	return status;
}

/* Whether the dependent coordinates are determined by the independent ones at R->q's
 * configuration q: Phi_q restricted to them invertible (condition above RT_LIN_RANK_TOL).
 * 0, or -1 with L->error naming them. */
static int check_dependent(RtLinear *L, Red *R, const double *q)
{
	R->m->constraint_jacobian(q, R->p, R->G);
	dep_columns(R, R->G, R->Gd);
	double cond = dep_condition(R->nc, R->Gd);
	if (cond > RT_LIN_RANK_TOL)
		return 0;
	char d[256], i[256];
	names_of(d, sizeof d, R->m, R->dep, R->nc);
	names_of(i, sizeof i, R->m, R->ind, R->ni);
	L->error_opt = "--independent";
	snprintf(L->error, sizeof L->error, "Phi_q restricted to the dependent coordinates (%s) is "
	         "singular at this state (smallest singular value / largest = %.3g): the "
	         "constraints do not determine them from %s; name other independent coordinates",
	         d, cond, i);
	return -1;
}

/* The full A (2 ni x 2 ni), B and xdot of a constrained model in its independent coordinates
 * and speeds, by Ridders' extrapolation of central differences of the reduced dynamics (every
 * perturbed state made consistent by red_state); L->fd_error the largest error estimate
 * relative to the largest entry.  R->q0 is the consistent base state. */
static int numeric(RtLinear *L, Red *R, double *Af, double *Bf, double *xf)
{
	int ni = R->ni, n = ni + R->ns, nu = R->m->nu, nt = RT_LIN_NTAB, no = R->nout;
	int off = n - no;   /* the first row of A that f gives: ni, or 0 with velocity constraints */
	double *w = calloc((size_t)(n + no + nt * nt * no + 2 * no) + 1, sizeof *w);
	if (!w) {
		snprintf(L->error, sizeof L->error, "out of memory");
		return -1;
	}
	double *xi = w, *d = xi + n, *work = d + no;
	for (int k = 0; k < ni; k++)
		xi[k] = R->q0[R->ind[k]];
	for (int k = 0; k < R->ns; k++)
		xi[ni + k] = R->qd0[R->sind[k]];
	if (red_qdd(R, xi, xi + ni, xf + off)) {
		snprintf(L->error, sizeof L->error, "the index-1 system [[M, -Phi_q'], [Phi_q, 0]] is "
		         "singular at the state of the linearization");
		free(w);
		return -1;
	}
	if (off)
		memcpy(xf, xi + ni, sizeof *xf * (size_t)ni);
	double worst = 0, big = 0;
	for (int i = 0; i < off; i++)
		Af[i * n + ni + i] = 1;
	for (int k = 0; k < n + nu; k++) {
		double x0 = k < n ? xi[k] : R->u[k - n], err;
		if (ridders(R, xi, k, RT_LIN_H0 * fmax(1, fabs(x0)), d, &err, work)) {
			snprintf(L->error, sizeof L->error, "the dependent coordinates cannot be solved "
			         "from the independent ones near the state of the linearization");
			free(w);
			return -1;
		}
		worst = fmax(worst, err);
		for (int i = 0; i < no; i++) {
			if (k < n)
				Af[(off + i) * n + k] = d[i];
			else
				Bf[(off + i) * nu + k - n] = d[i];
			big = fmax(big, fabs(d[i]));
		}
	}
	L->fd_error = big > 0 ? worst / big : worst;
	free(w);
	return 0;
}

/* Whether independent coordinate k (of ind, ni of them), whose column of A is zero at the
 * state, is cyclic: its column must be zero at a second state too, the independent coordinates
 * and speeds moved by a tenth of their size (at least 0.1) in a fixed pattern, with the same
 * independent coordinates and every state kept.  A coordinate whose effect only vanishes to
 * first order at the state (a slider-crank at its dead centre) is then kept.  1: cyclic. */
static int cyclic_elsewhere(const RtLinear *L, const RtModel *m, int method, const double *p,
                            const double *u, const int *ind, int ni, const int *sind, int ns,
                            const int *rows, int k)
{
	int nq = m->nq;
	double *q = calloc((size_t)(2 * nq) + 1, sizeof *q), *qd = q ? q + nq : NULL;
	if (!q)
		return 0;
	memcpy(q, L->q, sizeof *q * (size_t)nq);
	memcpy(qd, L->qd, sizeof *qd * (size_t)nq);
	for (int j = 0; j < ni; j++) {
		double sign = (j % 2) ? -1 : 1, f = 0.1 * (1 + 0.37 * j);
		q[ind[j]] += sign * f * fmax(1, fabs(q[ind[j]]));
		qd[ind[j]] -= sign * f * fmax(1, fabs(qd[ind[j]]));
	}
	RtLinOptions o2 = {.states = ind, .nstates = ni};
	if (m->nconstraints) {
		o2.independent = ind;
		o2.nindependent = ni;
	}
	if (m->nvelocity) {
		o2 = (RtLinOptions){.independent = o2.independent, .nindependent = o2.nindependent,
		                    .independent_speeds = sind, .nindependent_speeds = ns,
		                    .keep_q = ind, .nkeep_q = ni};
	}
	RtLinear L2;
	int cyclic = 0;
	if (!rt_linearize_with(&L2, m, method, p, u, q, qd, &o2) && L2.n == ni + ns) {
		double scale = fmax(norm1(L2.n, L2.A), 1);
		double tol = RT_LIN_CYCLIC_TOL * scale + 100 * L2.fd_error * scale, col = 0;
		for (int i = 0; i < L2.n; i++)
			if (rows[i])
				col = fmax(col, fabs(L2.A[i * L2.n + k]));
		cyclic = col <= tol;
	}
	rt_linear_free(&L2);
	free(q);
	return cyclic;
}

int rt_linearize(RtLinear *L, const RtModel *m, int method, const double *p, const double *u,
                 const double *q, const double *qd)
{
	return rt_linearize_with(L, m, method, p, u, q, qd, NULL);
}

int rt_linearize_with(RtLinear *L, const RtModel *m, int method, const double *p,
                      const double *u, const double *q, const double *qd, const RtLinOptions *o)
{
	static const RtLinOptions none;
	memset(L, 0, sizeof *L);
	if (!o)
		o = &none;
	const RtMethod *me = &m->methods[method];
	int nq = m->nq, nu = m->nu, nc = m->nconstraints;
	int nv = m->nvelocity, constrained = nc + nv > 0;
	if (nv && (!m->velocity_jacobian || !m->velocity_bias)) {
		snprintf(L->error, sizeof L->error, "model '%s' has velocity constraints but not their "
		         "functions (regenerate it)", m->name);
		return -1;
	}
	if (!nc && o->independent) {
		L->error_opt = "--independent";
		snprintf(L->error, sizeof L->error, "model '%s' has no constraints: every coordinate "
		         "is independent", m->name);
		return -1;
	}
	if (nc && (!m->constraints || !m->constraint_jacobian || !m->constraint_bias)) {
		snprintf(L->error, sizeof L->error, "model '%s' has constraints but not their "
		         "functions (regenerate it)", m->name);
		return -1;
	}
	if (!constrained && !me->jacobians) {
		snprintf(L->error, sizeof L->error, "model '%s' has no Jacobians (regenerate it)",
		         m->name);
		return -1;
	}
	if (nc >= nq) {
		snprintf(L->error, sizeof L->error, "model '%s' has %d constraints on %d coordinates: "
		         "no degree of freedom to linearize", m->name, nc, nq);
		return -1;
	}
	int ni = nq - nc, ns = ni - nv, N = ni + ns;
	if (ns < 1) {
		snprintf(L->error, sizeof L->error, "model '%s' has %d constraints on positions and %d "
		         "on velocities of %d coordinates: no free speed to linearize", m->name, nc, nv,
		         nq);
		return -1;
	}
	size_t need = (size_t)(N * N + N * nu + 2 * N + 2 * N + nu * N + 2 * N + 2 * nq) +
	              (size_t)(N * N + N * nu + N) + 1;
	double *w = calloc(need, sizeof *w);
	int *iw = calloc((size_t)(2 * N + 2 * nq) + 1, sizeof *iw);
	L->mem = w;
	L->imem = iw;
	if (!w || !iw) {
		snprintf(L->error, sizeof L->error, "out of memory");
		return -1;
	}
	L->A = w, w += N * N;
	L->B = w, w += N * nu;
	L->wr = w, w += N;
	L->wi = w, w += N;
	L->xdot = w, w += 2 * N;
	L->K = w, w += nu * N;
	L->cl_wr = w, w += N;
	L->cl_wi = w, w += N;
	L->q = w, w += nq;
	L->qd = w, w += nq;
	double *Af = w, *Bf = Af + N * N, *xf = Bf + N * nu;
	L->state_q = iw;
	int *ind = iw + N, *dep = ind + ni, *sind = dep + nc + N, *sdep = sind + ns;
	L->independent = ind;
	L->nind = ni;
	L->speeds = nv ? sind : ind;
	L->nspeeds = ns;
	memcpy(L->q, q, sizeof *q * (size_t)nq);
	memcpy(L->qd, qd, sizeof *qd * (size_t)nq);
	if (!constrained) {
		for (int i = 0; i < nq; i++)
			ind[i] = i;
		if (analytic(L, m, me, p, u, q, qd, Af, Bf, xf))
			return -1;
	} else {
		Red R = {.m = m, .me = me, .p = p, .nq = nq, .nc = nc, .ni = ni, .ind = ind,
		         .dep = dep, .nv = nv, .ns = ns, .nout = nv ? N : ni, .sind = nv ? sind : ind,
		         .sdep = nv ? sdep : dep};
		int nh = nc + nv, nk = nq + nh;
		double *rw = calloc((size_t)(nu + 1 + 4 * nq + nq * nq + nh * nq + nh + nk * nk +
		                             nk + nh * nh + nh) + 1, sizeof *rw);
		int *ipiv = calloc((size_t)nk + 1, sizeof *ipiv);
		if (!rw || !ipiv) {
			free(rw);
			free(ipiv);
			snprintf(L->error, sizeof L->error, "out of memory");
			return -1;
		}
		double *r = rw;
		R.u = r, r += nu + 1;
		R.qd0 = r, r += nq;
		R.q = r, r += nq;
		R.qd = r, r += nq;
		R.rhs = r, r += nk;
		R.M = r, r += nq * nq;
		R.G = r, r += nh * nq;
		R.phi = r, r += nh;
		R.K = r, r += nk * nk;
		R.Gd = r, r += nh * nh;
		R.y = r, r += nh;
		R.ipiv = ipiv;
		R.q0 = L->q;
		memcpy(R.u, u, sizeof *u * (size_t)(nu + 1));
		int bad = 0;
		if (nc)
			bad = choose_independent(L, &R, o, q, ind, dep) ||
			      (o->independent && check_dependent(L, &R, q));
		else
			for (int i = 0; i < nq; i++)
				ind[i] = i;
		if (!bad && nv) {
			memcpy(R.q, q, sizeof *q * (size_t)nq);
			bad = choose_speeds(L, &R, o, sind, sdep);
		}
		double qi[RT_LIN_STACK], *qip = N <= RT_LIN_STACK ? qi : NULL;
		if (!bad && !qip) {
			snprintf(L->error, sizeof L->error, "model '%s' has more than %d degrees of "
			         "freedom", m->name, RT_LIN_STACK / 2);
			bad = 1;
		}
		if (!bad) {
			for (int k = 0; k < ni; k++)
				qi[k] = q[ind[k]];
			for (int k = 0; k < ns; k++)
				qi[ni + k] = qd[R.sind[k]];
			if (red_state(&R, qi, qi + ni) || (nc && check_dependent(L, &R, R.q))) {
				if (!L->error[0]) {
					char d[256];
					names_of(d, sizeof d, m, dep, nc);
					snprintf(L->error, sizeof L->error, "the dependent coordinates (%s) cannot "
					         "be solved from the independent ones at this state (Newton on phi "
					         "= 0 does not converge)", d);
				}
				bad = 1;
			}
		}
		if (!bad) {
			double dq = 0, dv = 0;
			for (int i = 0; i < nq; i++) {
				dq = fmax(dq, fabs(R.q[i] - q[i]));
				dv = fmax(dv, fabs(R.qd[i] - qd[i]));
			}
			memcpy(L->q, R.q, sizeof *q * (size_t)nq);
			memcpy(L->qd, R.qd, sizeof *qd * (size_t)nq);
			memcpy(R.qd0, R.qd, sizeof *qd * (size_t)nq);
			if (dq > RT_LIN_ON || dv > RT_LIN_ON) {
				char d[256];
				names_of(d, sizeof d, m, dep, nc);
				snprintf(L->note, sizeof L->note, "the state was not on the constraints: the "
				         "dependent coordinates (%s) and their rates were solved from the "
				         "independent ones (q moved by up to %.3g, qd by up to %.3g)", d, dq, dv);
			}
			bad = numeric(L, &R, Af, Bf, xf);
		}
		free(rw);
		free(ipiv);
		if (bad)
			return -1;
	}
	for (int i = 0; i < N * N + N * nu; i++)
		if (!isfinite(Af[i])) {
			snprintf(L->error, sizeof L->error, "the linearization is not finite at this state");
			return -1;
		}
	L->xdot_max = 0;
	for (int i = 0; i < N; i++)
		L->xdot_max = fmax(L->xdot_max, fabs(xf[i]));
	L->equilibrium = L->xdot_max <= RT_EQUILIBRIUM_TOL;
	/* the states kept: sel[i] is state i's index in the full x */
	int *sel = dep + nc, nxq = 0, nxs = 0;
	const int *spd = L->speeds;
	int *keepq = calloc((size_t)(2 * N) + 1, sizeof *keepq), *keeps = keepq ? keepq + ni : NULL;
	int *order = calloc((size_t)(N + ni) + 1, sizeof *order), *sorder = order ? order + ni : NULL;
	int *rows = keeps ? keeps + ns : NULL;
	if (!keepq || !order) {
		free(keepq);
		free(order);
		snprintf(L->error, sizeof L->error, "out of memory");
		return -1;
	}
	double scale = fmax(norm1(N, Af), 1), tol = RT_LIN_CYCLIC_TOL * scale +
	               100 * L->fd_error * scale;
	int norder = 0, nsorder = 0;
	if (o->states) {
		for (int s = 0; s < o->nstates; s++) {
			int k = 0, ks = 0;
			while (k < ni && ind[k] != o->states[s])
				k++;
			while (ks < ns && spd[ks] != o->states[s])
				ks++;
			if (k < ni && ks == ns) {
				char i[256];
				names_of(i, sizeof i, m, spd, ns);
				L->error_opt = "--states";
				snprintf(L->error, sizeof L->error, "%s_dot is a dependent speed at this state "
				         "(the independent ones are the rates of %s)", m->q_names[o->states[s]],
				         i);
				free(keepq);
				free(order);
				return -1;
			}
			if (k == ni) {
				char i[256];
				names_of(i, sizeof i, m, ind, ni);
				L->error_opt = "--states";
				snprintf(L->error, sizeof L->error, "%s is a dependent coordinate at this state "
				         "(the independent ones are %s): name it with --independent",
				         m->q_names[o->states[s]], i);
				free(keepq);
				free(order);
				return -1;
			}
			if (!keepq[k])
				order[norder++] = k;
			if (!keeps[ks])
				sorder[nsorder++] = ks;
			keepq[k] = keeps[ks] = 1;
		}
	} else {
		char left[256];
		size_t len = 0;
		left[0] = 0;
		/* the candidates for cyclic: the coordinates whose columns are zero in the rows of
		 * every state that is not a candidate (the speeds' rows always count; a coordinate's
		 * rate may depend on another candidate's value, as the bicycle's x_dot on its yaw),
		 * until no more drop out */
		for (int i = 0; i < N; i++)
			rows[i] = 1;
		for (int k = 0; k < ni; k++)
			rows[k] = !(!L->equilibrium && !o->keep_q);
		for (int changed = 1; changed;) {
			changed = 0;
			for (int k = 0; k < ni; k++) {
				if (rows[k])
					continue;
				double col = 0;
				for (int i = 0; i < N; i++)
					if (rows[i])
						col = fmax(col, fabs(Af[i * N + k]));
				if (col > tol)
					rows[k] = changed = 1;
			}
		}
		for (int k = 0; k < ni; k++) {
			keepq[k] = L->equilibrium || rows[k] ||
			           (!o->keep_q && !cyclic_elsewhere(L, m, method, p, u, ind, ni, spd, ns,
			                                            rows, k));
			if (o->keep_q) {
				keepq[k] = 0;
				for (int j = 0; j < o->nkeep_q; j++)
					keepq[k] |= o->keep_q[j] == ind[k];
			}
			order[norder++] = k;
			if (!keepq[k] && len < sizeof left)
				len += (size_t)snprintf(left + len, sizeof left - len, "%s%s", len ? ", " : "",
				                        m->q_names[ind[k]]);
		}
		if (len) {
			size_t nl = strlen(L->note);
			snprintf(L->note + nl, sizeof L->note - nl, "%snot an equilibrium: the cyclic "
			         "coordinates (the equations do not depend on them) %s are left out of x",
			         nl ? "; " : "", left);
		}
	}
	if (!o->states)
		for (int k = 0; k < ns; k++)
			keeps[k] = 1, sorder[nsorder++] = k;
	for (int s = 0; s < norder; s++)
		if (keepq[order[s]])
			sel[nxq++] = order[s], L->state_q[nxq - 1] = ind[order[s]];
	for (int s = 0; s < nsorder; s++)
		if (keeps[sorder[s]]) {
			sel[nxq + nxs] = ni + sorder[s];
			L->state_q[nxq + nxs++] = spd[sorder[s]];
		}
	free(keepq);
	free(order);
	int n = nxq + nxs;
	L->n = n;
	L->nu = nu;
	L->nxq = nxq;
	L->full_n = N;
	/* the dropped states' coefficients in the kept equations */
	double couple = 0;
	for (int i = 0; i < n; i++) {
		for (int j = 0; j < N; j++) {
			int kept = 0;
			for (int k = 0; k < n; k++)
				kept |= sel[k] == j;
			if (!kept)
				couple = fmax(couple, fabs(Af[sel[i] * N + j]));
		}
		for (int j = 0; j < n; j++)
			L->A[i * n + j] = Af[sel[i] * N + sel[j]];
		for (int c = 0; c < nu; c++)
			L->B[i * nu + c] = Bf[sel[i] * nu + c];
		L->xdot[i] = xf[sel[i]];
		L->kept_xdot_max = fmax(L->kept_xdot_max, fabs(xf[sel[i]]));
	}
	if (o->states && couple > tol) {
		size_t nl = strlen(L->note);
		snprintf(L->note + nl, sizeof L->note - nl, "%sthe states left out enter the kept "
		         "states' equations (a coefficient of %.3g): A is the linearization with them "
		         "held at the state", nl ? "; " : "", couple);
	}
	L->steady = L->kept_xdot_max <= RT_EQUILIBRIUM_TOL;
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

/* The spread of the weights, for the messages below: "Q 1 to 1e+300, R 1". */
static void weights_text(char *b, size_t size, const RtLinear *L, const double *Qd,
                         const double *Rd)
{
	double qlo = INFINITY, qhi = 0, rlo = INFINITY, rhi = 0;
	for (int i = 0; i < L->n; i++) {
		qlo = fmin(qlo, Qd[i]);
		qhi = fmax(qhi, Qd[i]);
	}
	for (int k = 0; k < L->nu; k++) {
		rlo = fmin(rlo, Rd[k]);
		rhi = fmax(rhi, Rd[k]);
	}
	int w = qlo == qhi ? snprintf(b, size, "Q %g", qlo) : snprintf(b, size, "Q %g to %g", qlo, qhi);
	if (w < 0 || (size_t)w >= size)
		return;
	if (rlo == rhi)
		snprintf(b + w, size - (size_t)w, ", R %g", rlo);
	else
		snprintf(b + w, size - (size_t)w, ", R %g to %g", rlo, rhi);
}

/* The Hamiltonian did not give n stable eigenvalues.  With (A, B) stabilisable (checked first)
 * and Q > 0 the Riccati equation has a stabilising solution, so the cause is then the
 * arithmetic; a zero weight may leave an undamped mode unseen ((Q, A) not detectable). */
static void weights_failed(RtLinear *L, const double *Qd, const double *Rd, int sdim)
{
	char w[160];
	weights_text(w, sizeof w, L, Qd, Rd);
	int zero = 0;
	for (int i = 0; i < L->n; i++)
		zero |= Qd[i] == 0;
	if (zero)
		snprintf(L->error, sizeof L->error, "the Hamiltonian has %d stable eigenvalues, not %d: "
		         "a mode that Q does not weigh is on the imaginary axis ((Q, A) is not "
		         "detectable), or the weights (%s) are too far apart for double precision",
		         sdim, L->n, w);
	else
		snprintf(L->error, sizeof L->error, "the Hamiltonian's eigenvalues did not split into %d "
		         "stable ones in double precision (it has %d): (A, B) is stabilisable and "
		         "the weights positive, so the gain exists, but the weights (%s) are too far "
		         "apart from each other or from A and B; scale them closer", L->n, sdim, w);
}

/* A solution with a relative residual of 1 or more (or NaN) is no solution: refused.  Below,
 * the gain is kept and L->riccati_residual says how good it is (rt_lqr_warning). */
static void inaccurate(RtLinear *L, const double *Qd, const double *Rd, double res)
{
	char w[160];
	weights_text(w, sizeof w, L, Qd, Rd);
	snprintf(L->error, sizeof L->error, "the Riccati equation has no solution in double precision "
	         "(relative residual %.1e): the weights (%s) are too far apart from each other or "
	         "from A and B; scale them closer", res, w);
}

const char *rt_lqr_warning(const RtLinear *L, char *b, size_t size)
{
	if (!L->have_lqr || L->riccati_residual <= RT_RICCATI_TOL)
		return NULL;
	snprintf(b, size, "the gain is inaccurate: the Riccati equation's relative residual is %.1e "
	         "(above %g; a well-scaled problem leaves about 1e-15): the weights are far apart "
	         "from each other or from A and B", L->riccati_residual, RT_RICCATI_TOL);
	return b;
}

/* |A'P + PA - P G P + Q|_1 over |A'P|_1 + |PA|_1 + |P G P|_1 + |Q|_1, G = B R^-1 B', P
 * symmetric (column-major as dgesv left it, the same row-major); NaN when out of memory. */
static double riccati_residual(const RtLinear *L, const double *P, const double *Rd,
                               const double *Qd)
{
	int n = L->n, nu = L->nu;
	double *t = calloc((size_t)(4 * n * n), sizeof *t);
	if (!t)
		return NAN;
	double *G = t, *AP = G + n * n, *GP = AP + n * n, *E = GP + n * n;
	for (int i = 0; i < n; i++)
		for (int j = 0; j < n; j++) {
			double g = 0;
			for (int r = 0; r < nu; r++)
				g += L->B[i * nu + r] * L->B[j * nu + r] / Rd[r];
			G[i * n + j] = g;
		}
	for (int i = 0; i < n; i++)
		for (int j = 0; j < n; j++) {
			double a = 0, g = 0;
			for (int k = 0; k < n; k++) {
				a += L->A[k * n + i] * P[k * n + j];        /* (A'P)_ij */
				g += G[i * n + k] * P[k * n + j];           /* (G P)_ij */
			}
			AP[i * n + j] = a;
			GP[i * n + j] = g;
		}
	/* G is no longer needed: P G P into it */
	double *PGP = G;
	for (int i = 0; i < n; i++)
		for (int j = 0; j < n; j++) {
			double s = 0;
			for (int k = 0; k < n; k++)
				s += P[i * n + k] * GP[k * n + j];
			PGP[i * n + j] = s;
		}
	double q = 0, ap_inf = 0;       /* |PA|_1 = |(A'P)'|_1, the largest row sum of A'P */
	for (int i = 0; i < n; i++) {
		double row = 0;
		for (int j = 0; j < n; j++) {
			E[i * n + j] = AP[i * n + j] + AP[j * n + i] - PGP[i * n + j] + (i == j ? Qd[i] : 0);
			row += fabs(AP[i * n + j]);
		}
		ap_inf = fmax(ap_inf, row);
		q = fmax(q, Qd[i]);
	}
	double scale = norm1(n, AP) + ap_inf + norm1(n, PGP) + q, r = norm1(n, E);
	free(t);
	return scale > 0 ? r / scale : r;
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
		weights_failed(L, Qd, Rd, sdim);
	else {
		/* P = U21 U11^-1: U11' P = U21' (P symmetric), column-major */
		for (int i = 0; i < n; i++)
			for (int j = 0; j < n; j++) {
				U11[j + i * n] = U[i + j * h];      /* U11' */
				U21[j + i * n] = U[n + i + j * h];  /* U21' */
			}
		dgesv_(&n, &n, U11, &n, iw, U21, &n, &info);
		double res = info ? 0 : riccati_residual(L, U21, Rd, Qd);
		if (info)
			snprintf(L->error, sizeof L->error, "U11 of the Riccati equation is singular");
		else if (!(res < 1))
			inaccurate(L, Qd, Rd, res);
		else {
			L->riccati_residual = res;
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
	free(L->imem);
	L->mem = NULL;
	L->imem = NULL;
}
