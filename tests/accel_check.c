/*
 * accel_check.c: the combined and the one-call functions of one model against its mass and forces.
 *
 * Built with -DMODEL=name -DMODEL_UPPER=NAME and the model's two generated headers forced in
 * (like numeric.c, whose check of mass and forces this one builds on).  At random states, for
 * both methods: dynamics gives the M and F of mass and forces (to 1e-12 relative to the largest
 * entry: the two may lower sin and cos differently); accel gives the qdd of a plain Cholesky
 * solve (with square roots, in loops, written here) of mass and forces, to 1e-9 relative, and
 * M qdd - F is small.  With every parameter 0 (M = 0) accel must return 1, the first pivot, and
 * with NaN parameters it must return nonzero.
 *
 * usage: accel_check [POINTS]; prints ok/not ok lines.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "random.h"

#define CAT3(a, b, c) a##b##c
#define XCAT3(a, b, c) CAT3(a, b, c)
#define NQ XCAT3(MODEL_UPPER, _, NQ)
#define NP XCAT3(MODEL_UPPER, _, NP)
#define NU XCAT3(MODEL_UPPER, _, NU)
#define WORK XCAT3(MODEL_UPPER, _, ACCEL_WORK)
#define STR(x) #x
#define XSTR(x) STR(x)

typedef void (*Mass)(const double *, const double *, double *);
typedef void (*Forces)(const double *, const double *, const double *, const double *, double *);
typedef void (*Dynamics)(const double *, const double *, const double *, const double *, double *,
                         double *);
typedef int (*Accel)(const double *, const double *, const double *, const double *, double *,
                     double *);

/* A x = b by Cholesky, A = R' R; 0 when A is not positive definite. */
static int cholesky_solve(const double *A, const double *b, double *x)
{
	double R[NQ * NQ];
	memset(R, 0, sizeof R);
	for (int j = 0; j < NQ; j++) {
		double d = A[j * NQ + j];
		for (int k = 0; k < j; k++)
			d -= R[k * NQ + j] * R[k * NQ + j];
		if (!(d > 0))
			return 0;
		R[j * NQ + j] = sqrt(d);
		for (int i = j + 1; i < NQ; i++) {
			double s = A[j * NQ + i];
			for (int k = 0; k < j; k++)
				s -= R[k * NQ + j] * R[k * NQ + i];
			R[j * NQ + i] = s / R[j * NQ + j];
		}
	}
	double y[NQ];
	for (int i = 0; i < NQ; i++) {
		double s = b[i];
		for (int k = 0; k < i; k++)
			s -= R[k * NQ + i] * y[k];
		y[i] = s / R[i * NQ + i];
	}
	for (int i = NQ - 1; i >= 0; i--) {
		double s = y[i];
		for (int k = i + 1; k < NQ; k++)
			s -= R[i * NQ + k] * x[k];
		x[i] = s / R[i * NQ + i];
	}
	return 1;
}

static double rel(const double *a, const double *b, int n)
{
	double scale = 1e-300, err = 0;
	for (int i = 0; i < n; i++)
		scale = fmax(scale, fabs(a[i]));
	for (int i = 0; i < n; i++)
		err = fmax(err, fabs(a[i] - b[i]) / scale);
	return err;
}

static int report(int ok, const char *what, const char *method, double worst)
{
	printf("%s %s-%s-%s\n", ok ? "ok" : "not ok", what, XSTR(MODEL), method);
	if (!ok || worst >= 0)
		fprintf(stderr, "  %s %s (%s): worst %.3g\n", XSTR(MODEL), what, method, worst);
	return ok;
}

int main(int argc, char **argv)
{
	int points = argc > 1 ? atoi(argv[1]) : 200;
	static const char *const methods[2] = {"lagrange", "tmt"};
	Mass mass[2] = {XCAT3(MODEL, _lagrange, _mass), XCAT3(MODEL, _tmt, _mass)};
	Forces forces[2] = {XCAT3(MODEL, _lagrange, _forces), XCAT3(MODEL, _tmt, _forces)};
	Dynamics dyn[2] = {XCAT3(MODEL, _lagrange, _dynamics), XCAT3(MODEL, _tmt, _dynamics)};
	Accel accel[2] = {XCAT3(MODEL, _lagrange, _accel), XCAT3(MODEL, _tmt, _accel)};
	const double p0[NP + 1] = XCAT3(MODEL_UPPER, _, P_DEFAULTS);
	int failed = 0;
	if (WORK < NQ * NQ)
		return printf("not ok accel-work-%s\n", XSTR(MODEL)), 1;
	for (int k = 0; k < 2; k++) {
		double wd = 0, wa = 0, wr = 0;
		int status = 0;
		for (int n = 0; n < points; n++) {
			double q[NQ], qd[NQ], p[NP + 1], u[NU + 1];
			double M[NQ * NQ], F[NQ], M2[NQ * NQ], F2[NQ], qdd[NQ], ref[NQ], work[WORK];
			for (int i = 0; i < NQ; i++) {
				q[i] = uniform(-1.5, 1.5);
				qd[i] = uniform(-2, 2);
			}
			for (int i = 0; i < NP; i++)
				p[i] = p0[i] * uniform(0.8, 1.25);
			for (int i = 0; i < NU; i++)
				u[i] = uniform(-1, 1);
			mass[k](q, p, M);
			forces[k](q, qd, p, u, F);
			dyn[k](q, qd, p, u, M2, F2);
			wd = fmax(wd, fmax(rel(M, M2, NQ * NQ), rel(F, F2, NQ)));
			int st = accel[k](q, qd, p, u, qdd, work);
			if (st || !cholesky_solve(M, F, ref)) {
				status = st ? st : -1;
				continue;
			}
			wa = fmax(wa, rel(ref, qdd, NQ));
			double res[NQ], scale = 1e-300;
			for (int i = 0; i < NQ; i++) {
				res[i] = F[i];
				scale = fmax(scale, fabs(F[i]));
				for (int j = 0; j < NQ; j++) {
					res[i] -= M[i * NQ + j] * qdd[j];
					scale = fmax(scale, fabs(M[i * NQ + j] * qdd[j]));
				}
			}
			for (int i = 0; i < NQ; i++)
				wr = fmax(wr, fabs(res[i]) / scale);
		}
		failed += !report(wd < 1e-12, "dynamics-is-mass-and-forces", methods[k], wd);
		failed += !report(status == 0 && wa < 1e-9 && wr < 1e-12, "accel-solves", methods[k],
		                  fmax(wa, wr));

		double q[NQ], qd[NQ], p[NP + 1], u[NU + 1], qdd[NQ], work[WORK];
		for (int i = 0; i < NQ; i++)
			q[i] = qd[i] = 0.25;
		for (int i = 0; i <= NP; i++)
			p[i] = 0;
		for (int i = 0; i <= NU; i++)
			u[i] = 0;
		int zero = accel[k](q, qd, p, u, qdd, work);
		for (int i = 0; i < NP; i++)
			p[i] = nan("");
		int nan_st = accel[k](q, qd, p, u, qdd, work);
		failed += !report(zero == 1 && nan_st != 0, "accel-not-positive-definite", methods[k], -1);
		if (zero != 1 || !nan_st)
			fprintf(stderr, "  M = 0 gives %d (want 1), NaN parameters %d (want nonzero)\n",
			        zero, nan_st);
	}
	return failed != 0;
}
