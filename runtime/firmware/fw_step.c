/*
 * fw_step.c: the biped on a microcontroller: one fixed-step RK4 step of its generated dynamics.
 *
 * Plain C99 for firmware: no SUNDIALS, no stdio, no heap, no static data; the real type is the
 * generated code's (BIPED_REAL: float for a single-precision FPU, or double), and M qdd = F is
 * solved by an L D L' factorisation, which needs no square root.  The same source is built for
 * a Cortex-M4 and, on the host, checked against CVODE.
 *
 * Requires: generated/biped_lagrange.{h,c} (any --real); nothing of the runtime library.
 * Produces: fw_step.
 */
#include "fw_step.h"

#include "biped_lagrange.h"

#define NQ BIPED_NQ
#define NX (2 * NQ)

/* xdot = (qd, M^-1 F); -1 when M is not positive definite. */
static int accel(const fw_real *x, const fw_real *p, const fw_real *u, fw_real *xdot)
{
	fw_real M[NQ * NQ], F[NQ], D[NQ];
	biped_lagrange_mass(x, p, M);
	biped_lagrange_forces(x, x + NQ, p, u, F);
	for (int j = 0; j < NQ; j++) {
		fw_real d = M[j * NQ + j];
		for (int k = 0; k < j; k++)
			d -= M[j * NQ + k] * M[j * NQ + k] * D[k];
		if (!(d > 0))
			return -1;
		D[j] = d;
		for (int i = j + 1; i < NQ; i++) {
			fw_real s = M[i * NQ + j];
			for (int k = 0; k < j; k++)
				s -= M[i * NQ + k] * M[j * NQ + k] * D[k];
			M[i * NQ + j] = s / d;
		}
	}
	for (int i = 0; i < NQ; i++)
		for (int k = 0; k < i; k++)
			F[i] -= M[i * NQ + k] * F[k];
	for (int i = NQ - 1; i >= 0; i--) {
		F[i] /= D[i];
		for (int k = i + 1; k < NQ; k++)
			F[i] -= M[k * NQ + i] * F[k];
	}
	for (int i = 0; i < NQ; i++) {
		xdot[i] = x[NQ + i];
		xdot[NQ + i] = F[i];
	}
	return 0;
}

int fw_step(fw_real *x, fw_real h, const fw_real *p, const fw_real *u)
{
	fw_real k1[NX], k2[NX], k3[NX], k4[NX], y[NX];
	fw_real half = h / 2;
	if (accel(x, p, u, k1))
		return -1;
	for (int i = 0; i < NX; i++)
		y[i] = x[i] + half * k1[i];
	if (accel(y, p, u, k2))
		return -1;
	for (int i = 0; i < NX; i++)
		y[i] = x[i] + half * k2[i];
	if (accel(y, p, u, k3))
		return -1;
	for (int i = 0; i < NX; i++)
		y[i] = x[i] + h * k3[i];
	if (accel(y, p, u, k4))
		return -1;
	for (int i = 0; i < NX; i++)
		x[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
	return 0;
}
