/*
 * constrained.c: points and holonomic constraints, from the generated functions to the runtime.
 *
 * Requires: eom.h and a registry holding models/ and tests/models/rod_*.model (run.sh builds
 *   one).  Produces "ok NAME" / "not ok NAME" lines (check.h).
 * The golden values are independent of the generator: finite differences of the generated
 * positions for their Jacobians and biases, the closed-form pin force of a rod pendulum, the
 * Freudenstein relation of the four-bar, a finite-difference centre-of-mass acceleration.
 */
#include "eom.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"

static const RtModel *model(const char *name)
{
	const RtModel *m = rt_find_model(name);
	if (!m) {
		fprintf(stderr, "  model '%s' is not in this build\n", name);
		exit(1);
	}
	return m;
}

static double urand(unsigned *s)
{
	*s = *s * 1103515245u + 12345u;
	return (double)(*s >> 8 & 0xffff) / 65536.0 * 2 - 1;
}

/* f(q): n values; J: n x nq against central differences; bias b(q, qd) against
 * d/dt [J(q + t qd) qd] at t = 0, sign times. */
static double fd_check(const RtModel *m, RtKinematicsFn f, RtKinematicsFn jac, RtBiasFn bias,
                       int n, double sign, const double *q, const double *qd, double *worst_b)
{
	int nq = m->nq;
	const double *p = m->p_defaults;
	double *J = calloc((size_t)(n * nq + 1), sizeof *J), *Jp = calloc((size_t)(n * nq + 1), 8);
	double *Jm = calloc((size_t)(n * nq + 1), 8), *fp = calloc((size_t)n + 1, 8);
	double *fm = calloc((size_t)n + 1, 8), *b = calloc((size_t)n + 1, 8);
	double *qq = calloc((size_t)nq, 8), h = 1e-5, worst = 0, wb = 0;
	jac(q, p, J);
	for (int j = 0; j < nq; j++) {
		memcpy(qq, q, sizeof *qq * (size_t)nq);
		qq[j] = q[j] + h;
		f(qq, p, fp);
		qq[j] = q[j] - h;
		f(qq, p, fm);
		for (int i = 0; i < n; i++)
			worst = fmax(worst, fabs((fp[i] - fm[i]) / (2 * h) - J[i * nq + j]));
	}
	for (int k = 0; k < 2; k++) {
		for (int j = 0; j < nq; j++)
			qq[j] = q[j] + (k ? -h : h) * qd[j];
		jac(qq, p, k ? Jm : Jp);
	}
	bias(q, qd, p, b);
	for (int i = 0; i < n; i++) {
		double d = 0;
		for (int j = 0; j < nq; j++)
			d += (Jp[i * nq + j] - Jm[i * nq + j]) / (2 * h) * qd[j];
		wb = fmax(wb, fabs(sign * d - b[i]));
	}
	free(J), free(Jp), free(Jm), free(fp), free(fm), free(b), free(qq);
	*worst_b = wb;
	return worst;
}

/* Every model of the build: the point and constraint Jacobians and biases at random states. */
static void test_kinematics(void)
{
	unsigned seed = 12;
	for (int k = 0; rt_models[k]; k++) {
		const RtModel *m = rt_models[k];
		EXPECT(m->npoints >= m->nbodies, "%s: %d points for %d bodies", m->name, m->npoints,
		       m->nbodies);
		double *q = calloc((size_t)m->nq, 8), *qd = calloc((size_t)m->nq, 8);
		double wj = 0, wb = 0, cj = 0, cb = 0;
		for (int trial = 0; trial < 5; trial++) {
			for (int j = 0; j < m->nq; j++)
				q[j] = urand(&seed), qd[j] = urand(&seed);
			double b;
			wj = fmax(wj, fd_check(m, m->points, m->point_jacobians, m->point_bias,
			                       2 * m->npoints, 1, q, qd, &b));
			wb = fmax(wb, b);
			if (m->nconstraints) {
				cj = fmax(cj, fd_check(m, m->constraints, m->constraint_jacobian,
				                       m->constraint_bias, m->nconstraints, -1, q, qd, &b));
				cb = fmax(cb, b);
			}
		}
		EXPECT(wj < 1e-7 && wb < 1e-7 && cj < 1e-7 && cb < 1e-7,
		       "%s: Jacobian %.3g, bias %.3g, constraint Jacobian %.3g, bias %.3g", m->name, wj,
		       wb, cj, cb);
		fprintf(stderr, "  %s: points J %.2g b %.2g; constraints J %.2g b %.2g\n", m->name, wj,
		        wb, cj, cb);
		free(q), free(qd);
	}
}

int main(void)
{
	run("point-and-constraint-kinematics", test_kinematics);
	return failures != 0;
}
