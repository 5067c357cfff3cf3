/*
 * float_check.c: the float code of one model against its double code at random states.
 *
 * Built with -DMODEL=name and the double headers forced in; the float objects are compiled with
 * their functions renamed to f_NAME_... .  M and F of both methods must agree to 1e-5 relative
 * to the largest entry; the worst error is printed.
 *
 * usage: float_check [POINTS]
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

#define CAT3(a, b, c) a##b##c
#define XCAT3(a, b, c) CAT3(a, b, c)
#define NQ XCAT3(MODEL_UPPER, _, NQ)
#define NP XCAT3(MODEL_UPPER, _, NP)
#define NU XCAT3(MODEL_UPPER, _, NU)

typedef void (*MassD)(const double *, const double *, double *);
typedef void (*ForcesD)(const double *, const double *, const double *, const double *, double *);
typedef void (*MassF)(const float *, const float *, float *);
typedef void (*ForcesF)(const float *, const float *, const float *, const float *, float *);

void XCAT3(f_, MODEL, _lagrange_mass)(const float *q, const float *p, float *M);
void XCAT3(f_, MODEL, _lagrange_forces)(const float *q, const float *qd, const float *p,
                                        const float *u, float *F);
void XCAT3(f_, MODEL, _tmt_mass)(const float *q, const float *p, float *M);
void XCAT3(f_, MODEL, _tmt_forces)(const float *q, const float *qd, const float *p,
                                   const float *u, float *F);

#include "random.h"

static double worst_of(const double *d, const float *f, int n)
{
	double scale = 1e-300, err = 0;
	for (int i = 0; i < n; i++)
		scale = fmax(scale, fabs(d[i]));
	for (int i = 0; i < n; i++)
		err = fmax(err, fabs(d[i] - (double)f[i]) / scale);
	return err;
}

int main(int argc, char **argv)
{
	int points = argc > 1 ? atoi(argv[1]) : 1000;
	MassD md[2] = {XCAT3(MODEL, _lagrange, _mass), XCAT3(MODEL, _tmt, _mass)};
	ForcesD fd[2] = {XCAT3(MODEL, _lagrange, _forces), XCAT3(MODEL, _tmt, _forces)};
	MassF mf[2] = {XCAT3(f_, MODEL, _lagrange_mass), XCAT3(f_, MODEL, _tmt_mass)};
	ForcesF ff[2] = {XCAT3(f_, MODEL, _lagrange_forces), XCAT3(f_, MODEL, _tmt_forces)};
	double worst = 0;
	for (int k = 0; k < points; k++) {
		double q[NQ], qd[NQ], p[NP + 1], u[NU + 1], M[NQ * NQ], F[NQ];
		float qf[NQ], qdf[NQ], pf[NP + 1], uf[NU + 1], Mf[NQ * NQ], Ff[NQ];
		/* states and parameters exact in float, so that only the evaluation differs */
		for (int i = 0; i < NQ; i++) {
			qf[i] = (float)uniform(-1.5, 1.5);
			qdf[i] = (float)uniform(-2, 2);
			q[i] = qf[i];
			qd[i] = qdf[i];
		}
		for (int i = 0; i < NP; i++)
			p[i] = pf[i] = (float)uniform(0.5, 2);
		for (int i = 0; i < NU; i++)
			u[i] = uf[i] = (float)uniform(-1, 1);
		for (int m = 0; m < 2; m++) {
			md[m](q, p, M);
			fd[m](q, qd, p, u, F);
			mf[m](qf, pf, Mf);
			ff[m](qf, qdf, pf, uf, Ff);
			worst = fmax(worst, fmax(worst_of(M, Mf, NQ * NQ), worst_of(F, Ff, NQ)));
		}
	}
	printf("%s: float against double at %d states, worst relative error %.2g (bound 1e-5)\n",
	       MODEL_STR, points, worst);
	return !(worst <= 1e-5);
}
