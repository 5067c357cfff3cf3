/*
 * fw_step.c: a model on a microcontroller: one fixed-step RK4 step of its generated dynamics.
 *
 * Plain C99 for firmware: no SUNDIALS, no stdio, no heap, no static data.  The model is any
 * generated method file, through its accel (M and F in one pass, then an unrolled L D L' solve,
 * which needs no square root): FW_ACCEL, FW_NQ and FW_WORK name its function, its NQ and its
 * ACCEL_WORK; by default the biped's Lagrange file that fw_step.h includes.  The real type is
 * fw_real, the generated code's (float for a single-precision FPU, or double).  The same source
 * is built for a Cortex-M4 and, on the host, checked against CVODE.
 */
#include "fw_step.h"

#ifndef FW_ACCEL
#define FW_ACCEL biped_lagrange_accel
#define FW_NQ BIPED_NQ
#define FW_WORK BIPED_ACCEL_WORK
#endif

#define NQ FW_NQ
#define NX (2 * NQ)

/* xdot = (qd, M^-1 F); nonzero when M is not positive definite. */
static int deriv(const fw_real *x, const fw_real *p, const fw_real *u, fw_real *xdot)
{
	fw_real work[FW_WORK];
	for (int i = 0; i < NQ; i++)
		xdot[i] = x[NQ + i];
	return FW_ACCEL(x, x + NQ, p, u, xdot + NQ, work);
}

int fw_step(fw_real *x, fw_real h, const fw_real *p, const fw_real *u)
{
	fw_real k1[NX], k2[NX], k3[NX], k4[NX], y[NX];
	fw_real half = h / 2;
	if (deriv(x, p, u, k1))
		return -1;
	for (int i = 0; i < NX; i++)
		y[i] = x[i] + half * k1[i];
	if (deriv(y, p, u, k2))
		return -1;
	for (int i = 0; i < NX; i++)
		y[i] = x[i] + half * k2[i];
	if (deriv(y, p, u, k3))
		return -1;
	for (int i = 0; i < NX; i++)
		y[i] = x[i] + h * k3[i];
	if (deriv(y, p, u, k4))
		return -1;
	for (int i = 0; i < NX; i++)
		x[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
	return 0;
}
