/*
 * harness.c: ns per call of one model's generated functions and, with -DPEER, of SymPy's peer
 * (tests/bench/sympy_peer.py) for the same model.
 *
 * Built with -DMODEL=name -DMODEL_UPPER=NAME, the model's Lagrange header forced in, and linked
 * with its file (and peer.c): each function lives in its own file, so nothing is hoisted out of
 * the timing loops.  Prints one line: dynamics, mass+forces, accel, the peer's mass+forces and
 * the peer's accel (its mass and forcing, then a plain loop L D L' solve) in ns of thread CPU time
 * per call over 8 states, the best of 7 rounds in which the functions take turns ("-" without a
 * peer), the largest relative difference between the peer's M, F and ours (rounding), and the
 * peer's dynamics (M and F through one cse).  Where the functions' code falls in memory changes
 * their times by up to a half (the same object linked at another address); make bench links
 * the harness twice, the peer's object before and after ours, and keeps each function's best.
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <time.h>

#define CAT3(a, b, c) a##b##c
#define XCAT3(a, b, c) CAT3(a, b, c)
#define NQ XCAT3(MODEL_UPPER, _, NQ)
#define NP XCAT3(MODEL_UPPER, _, NP)
#define NU XCAT3(MODEL_UPPER, _, NU)
#define WORK XCAT3(MODEL_UPPER, _, ACCEL_WORK)
#define MASS XCAT3(MODEL, _lagrange, _mass)
#define FORCES XCAT3(MODEL, _lagrange, _forces)
#define DYNAMICS XCAT3(MODEL, _lagrange, _dynamics)
#define ACCEL XCAT3(MODEL, _lagrange, _accel)
#define STATES 8

void peer_mass(const double *q, const double *p, double *M);
void peer_forces(const double *q, const double *qd, const double *p, const double *u, double *F);
void peer_dynamics(const double *q, const double *qd, const double *p, const double *u,
		   double *M, double *F);

static double q[STATES][NQ], qd[STATES][NQ], p[NP + 1], u[NU + 1];
static double M[NQ * NQ], F[NQ], qdd[NQ], work[WORK];
static volatile double sink;

static double now(void)
{
	struct timespec t;
	clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
	return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* The plain loop L D L' solve of M qdd = F that the peer's accel is timed with. */
static int loop_solve(double *A, double *b)
{
	double D[NQ];
	for (int j = 0; j < NQ; j++) {
		double d = A[j * NQ + j];
		for (int k = 0; k < j; k++)
			d -= A[j * NQ + k] * A[j * NQ + k] * D[k];
		if (!(d > 0))
			return j + 1;
		D[j] = d;
		for (int i = j + 1; i < NQ; i++) {
			double s = A[i * NQ + j];
			for (int k = 0; k < j; k++)
				s -= A[i * NQ + k] * A[j * NQ + k] * D[k];
			A[i * NQ + j] = s / d;
		}
	}
	for (int i = 0; i < NQ; i++)
		for (int k = 0; k < i; k++)
			b[i] -= A[i * NQ + k] * b[k];
	for (int i = NQ - 1; i >= 0; i--) {
		b[i] /= D[i];
		for (int k = i + 1; k < NQ; k++)
			b[i] -= A[k * NQ + i] * b[k];
	}
	return 0;
}

static void run(int what, int s)
{
	switch (what) {
	case 0: DYNAMICS(q[s], qd[s], p, u, M, F); break;
	case 1: MASS(q[s], p, M); FORCES(q[s], qd[s], p, u, F); break;
	case 2: sink += ACCEL(q[s], qd[s], p, u, qdd, work); break;
#ifdef PEER
	case 3: peer_mass(q[s], p, M); peer_forces(q[s], qd[s], p, u, F); break;
	case 4:
		peer_mass(q[s], p, M);
		peer_forces(q[s], qd[s], p, u, F);
		sink += loop_solve(M, F);
		break;
	case 5: peer_dynamics(q[s], qd[s], p, u, M, F); break;
#endif
	}
	sink += M[NQ * NQ - 1] + F[NQ - 1];
}

/* Calls of one function per run: about 20 ms of it. */
static long calibrate(int what)
{
	long n = 64;
	for (;;) {
		double t0 = now();
		for (long i = 0; i < n; i++)
			run(what, (int)(i % STATES));
		if (now() - t0 > 0.02)
			return n;
		n *= 2;
	}
}

/* The best of 7 rounds, the functions taking turns in each, so that a slow moment of the
 * machine spoils one round of each rather than every run of one. */
static void measure(int nwhat, double *ns)
{
	long calls[6];
	for (int w = 0; w < nwhat; w++) {
		calls[w] = calibrate(w);
		ns[w] = 1e30;
	}
	for (int r = 0; r < 7; r++)
		for (int w = 0; w < nwhat; w++) {
			double t0 = now();
			for (long i = 0; i < calls[w]; i++)
				run(w, (int)(i % STATES));
			double t = (now() - t0) / (double)calls[w] * 1e9;
			ns[w] = t < ns[w] ? t : ns[w];
		}
}

int main(void)
{
	const double p0[NP + 1] = XCAT3(MODEL_UPPER, _, P_DEFAULTS);
	memcpy(p, p0, sizeof p);
	for (int s = 0; s < STATES; s++)
		for (int i = 0; i < NQ; i++) {
			q[s][i] = 0.3 * sin(1.0 + s + 0.7 * i);
			qd[s][i] = 0.5 * cos(2.0 + 0.3 * s + 1.1 * i);
		}
	double diff = 0;
#ifdef PEER
	for (int s = 0; s < STATES; s++) {
		double M2[NQ * NQ], F2[NQ], M3[NQ * NQ], F3[NQ], scale = 1e-300;
		MASS(q[s], p, M);
		FORCES(q[s], qd[s], p, u, F);
		peer_mass(q[s], p, M2);
		peer_forces(q[s], qd[s], p, u, F2);
		peer_dynamics(q[s], qd[s], p, u, M3, F3);
		for (int i = 0; i < NQ * NQ; i++)
			scale = fmax(scale, fabs(M[i]));
		for (int i = 0; i < NQ; i++)
			scale = fmax(scale, fabs(F[i]));
		for (int i = 0; i < NQ * NQ; i++)
			diff = fmax(diff, fmax(fabs(M[i] - M2[i]), fabs(M[i] - M3[i])) / scale);
		for (int i = 0; i < NQ; i++)
			diff = fmax(diff, fmax(fabs(F[i] - F2[i]), fabs(F[i] - F3[i])) / scale);
	}
#endif
	double ns[6];
#ifdef PEER
	measure(6, ns);
	printf("%.0f %.0f %.0f %.0f %.0f %.2g %.0f\n", ns[0], ns[1], ns[2], ns[3], ns[4], diff, ns[5]);
#else
	measure(3, ns);
	printf("%.0f %.0f %.0f - - - -\n", ns[0], ns[1], ns[2]);
	(void)diff;
#endif
	return 0;
}
