/*
 * baked_check.c: biped with l and m baked in against the full biped at random states.
 *
 * Requires the full biped's generated files ($T/gen) and the baked ones (--bake l=1,m=5)
 * compiled with their functions renamed to baked_biped_... .  The baked functions take
 * p = (M, g, gamma); the full ones take p = (l, m, M, g, gamma) with l = 1, m = 5.  Produces
 * one case of check.h per method: baked-parameters (Lagrange) and baked-parameters-tmt, M and F
 * equal to 1e-13 relative; the worst difference goes to stderr.  The operation counts are
 * checked on the files, not here.
 */
#include "biped_lagrange.h"
#include "biped_tmt.h"

#include <math.h>
#include <stdio.h>

#include "check.h"

void baked_biped_lagrange_mass(const double *q, const double *p, double *M);
void baked_biped_lagrange_forces(const double *q, const double *qd, const double *p,
                                 const double *u, double *F);
void baked_biped_tmt_mass(const double *q, const double *p, double *M);
void baked_biped_tmt_forces(const double *q, const double *qd, const double *p,
                            const double *u, double *F);

/* The larger of a and b, NaN once either is NaN (fmax would drop it). */
static double worse(double a, double b)
{
	return isnan(a) || b <= a ? a : b;
}

typedef void (*MassFn)(const double *, const double *, double *);
typedef void (*ForceFn)(const double *, const double *, const double *, const double *, double *);

static void compare(const char *method, MassFn full_mass, ForceFn full_forces, MassFn baked_mass,
                    ForceFn baked_forces)
{
	double worst = 0;
	unsigned s = 12345;
	for (int k = 0; k < 500; k++) {
		double r[9];
		for (int i = 0; i < 9; i++) {
			s = s * 1103515245u + 12345u;
			r[i] = (double)(s >> 8) / 16777216.0 * 3 - 1.5;
		}
		double q[2] = {r[0], r[1]}, qd[2] = {r[2], r[3]}, u[2] = {r[4], r[5]};
		double full[5] = {1, 5, 2 + r[6], 9 + r[7], r[8] / 10};
		double baked[3] = {full[2], full[3], full[4]};
		double M1[4], M2[4], F1[2], F2[2];
		full_mass(q, full, M1);
		full_forces(q, qd, full, u, F1);
		baked_mass(q, baked, M2);
		baked_forces(q, qd, baked, u, F2);
		for (int i = 0; i < 4; i++)
			worst = worse(worst, fabs(M1[i] - M2[i]) / fmax(1, fabs(M1[i])));
		for (int i = 0; i < 2; i++)
			worst = worse(worst, fabs(F1[i] - F2[i]) / fmax(1, fabs(F1[i])));
	}
	fprintf(stderr, "  baked l=1, m=5 against the full biped (%s): worst relative difference %.2g\n",
	        method, worst);
	EXPECT(worst < 1e-13, "%s: worst relative difference %.2g, bound 1e-13", method, worst);
}

static void lagrange(void)
{
	compare("lagrange", biped_lagrange_mass, biped_lagrange_forces, baked_biped_lagrange_mass,
	        baked_biped_lagrange_forces);
}

static void tmt(void)
{
	compare("tmt", biped_tmt_mass, biped_tmt_forces, baked_biped_tmt_mass, baked_biped_tmt_forces);
}

int main(void)
{
	run("baked-parameters", lagrange);
	run("baked-parameters-tmt", tmt);
	return failures != 0;
}
