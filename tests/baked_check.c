/*
 * baked_check.c: biped with l and m baked in against the full biped at random states.
 *
 * The baked functions (renamed baked_biped_...) take p = (M, g, gamma); the full ones take
 * p = (l, m, M, g, gamma) with l = 1, m = 5.  Prints the operation counts' effect: none here,
 * the counts are in the files; this checks the values.
 */
#include "biped_lagrange.h"

#include <math.h>
#include <stdio.h>

void baked_biped_lagrange_mass(const double *q, const double *p, double *M);
void baked_biped_lagrange_forces(const double *q, const double *qd, const double *p,
                                 const double *u, double *F);

int main(void)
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
		biped_lagrange_mass(q, full, M1);
		biped_lagrange_forces(q, qd, full, u, F1);
		baked_biped_lagrange_mass(q, baked, M2);
		baked_biped_lagrange_forces(q, qd, baked, u, F2);
		for (int i = 0; i < 4; i++)
			worst = fmax(worst, fabs(M1[i] - M2[i]) / fmax(1, fabs(M1[i])));
		for (int i = 0; i < 2; i++)
			worst = fmax(worst, fabs(F1[i] - F2[i]) / fmax(1, fabs(F1[i])));
	}
	printf("baked l=1, m=5 against the full biped: worst relative difference %.2g\n", worst);
	return !(worst < 1e-13);
}
