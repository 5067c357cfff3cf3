/*
 * closed_form.c: generated code against equations derived by hand.
 *
 * - biped_seed: every printed cell of the seed assignment's M, F (Lagrange, part a) and
 *   M-bar, Q-bar (TMT, part b), whose sign convention is gravity along +y;
 * - elastic: the elastic pendulum, whose x = r sin(theta) mixes two coordinates, so the
 *   convective term holds the cross term -2 m r rdot thetadot.
 * Both generated methods are compared with every hand formula at random states; each of the
 * two is one case of check.h (a reason on stderr for each differing cell).
 */
#include "biped_seed_lagrange.h"
#include "biped_seed_tmt.h"
#include "elastic_lagrange.h"
#include "elastic_tmt.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>

#include "check.h"
#include "random.h"

static int checks;

static void expect_close(const char *what, double got, double want)
{
	checks++;
	EXPECT(fabs(got - want) <= 1e-12 * fmax(1.0, fabs(want)), "%s: generated %.17g, by hand %.17g",
	       what, got, want);
}

static void expect_cells(const char *what, const char *const *cells, const double *got,
                         const double *want, int n)
{
	char name[96];
	for (int i = 0; i < n; i++) {
		snprintf(name, sizeof name, "%s %s", what, cells[i]);
		expect_close(name, got[i], want[i]);
	}
}

static void biped(void)
{
	typedef void (*MassFn)(const double *, const double *, double *);
	typedef void (*ForceFn)(const double *, const double *, const double *, const double *,
	                        double *);
	MassFn mass[2] = {biped_seed_lagrange_mass, biped_seed_tmt_mass};
	ForceFn forces[2] = {biped_seed_lagrange_forces, biped_seed_tmt_forces};
	for (int k = 0; k < 200; k++) {
		double q[2] = {uniform(-1.5, 1.5), uniform(-1.5, 1.5)};
		double qd[2] = {uniform(-3, 3), uniform(-3, 3)};
		double p[5] = {uniform(0.5, 2), uniform(0.5, 8), uniform(1, 12), uniform(1, 10),
		               uniform(-0.2, 0.2)};
		double u[2] = {uniform(-5, 5), uniform(-5, 5)};
		double l = p[0], m = p[1], Mh = p[2], g = p[3], gam = p[4];
		double al = q[0], be = q[1], ald = qd[0], bed = qd[1], Qa = u[0], Qb = u[1];
		double I = m * l * l / 12;
		/* part a, printed M and F */
		double M11 = I + Mh * l * l + (5 * l * l * m) / 4;
		double M12 = (l * l * m * cos(al + be)) / 2;
		double M22 = (m * l * l) / 4 + I;
		double F1 = (m * sin(al + be) * bed * bed * l * l) / 2 -
		            (g * sin(al + gam) * (2 * Mh + 3 * m) * l) / 2 + Qa;
		double F2 = (m * sin(al + be) * ald * ald * l * l) / 2 + (g * m * sin(be - gam) * l) / 2 + Qb;
		/* part b, printed Q-bar (M-bar is printed equal to M) */
		double Qb1 = Qa - Mh * g * l * sin(al + gam) - (3 * g * l * m * sin(al + gam)) / 2 +
		             (bed * bed * l * l * m * sin(al + be)) / 2;
		double Qb2 = (m * sin(al + be) * ald * ald * l * l) / 2 + (g * m * sin(be - gam) * l) / 2 + Qb;
		static const char *const cells[8] = {"M[0][0]", "M[0][1]", "M[1][0]", "M[1][1]",
		                                     "F[0] (part a)", "F[1] (part a)",
		                                     "F[0] (part b)", "F[1] (part b)"};
		double want[8] = {M11, M12, M12, M22, F1, F2, Qb1, Qb2};
		for (int method = 0; method < 2; method++) {
			double got[8];
			mass[method](q, p, got);
			forces[method](q, qd, p, u, got + 4);
			got[6] = got[4];
			got[7] = got[5];
			expect_cells(method ? "biped tmt" : "biped lagrange", cells, got, want, 8);
		}
	}
}

static void elastic(void)
{
	typedef void (*MassFn)(const double *, const double *, double *);
	typedef void (*ForceFn)(const double *, const double *, const double *, const double *,
	                        double *);
	MassFn mass[2] = {elastic_lagrange_mass, elastic_tmt_mass};
	ForceFn forces[2] = {elastic_lagrange_forces, elastic_tmt_forces};
	for (int k = 0; k < 200; k++) {
		double q[2] = {uniform(0.5, 2), uniform(-1.5, 1.5)};
		double qd[2] = {uniform(-3, 3), uniform(-3, 3)};
		double p[5] = {uniform(0.5, 3), uniform(1, 50), uniform(0.5, 1.5), uniform(1, 10),
		               uniform(0, 1)};
		double m = p[0], kk = p[1], L0 = p[2], g = p[3], c = p[4];
		double r = q[0], th = q[1], rd = qd[0], thd = qd[1];
		double Fr = m * r * thd * thd + m * g * cos(th) - kk * (r - L0) - c * rd;
		double Fth = -2 * m * r * rd * thd - m * g * r * sin(th);
		static const char *const cells[6] = {"M[0][0]", "M[0][1]", "M[1][0]", "M[1][1]", "F[r]",
		                                     "F[theta]"};
		double want[6] = {m, 0, 0, m * r * r, Fr, Fth};
		for (int method = 0; method < 2; method++) {
			double got[6];
			mass[method](q, p, got);
			forces[method](q, qd, p, NULL, got + 4);
			expect_cells(method ? "elastic tmt" : "elastic lagrange", cells, got, want, 6);
		}
	}
}

int main(int argc, char **argv)
{
	(void)argv;
	if (argc > 1) {
		fprintf(stderr, "usage: closed_form\n");
		return 2;
	}
	run("seed-biped-cells", biped);
	run("elastic-pendulum-closed-form", elastic);
	fprintf(stderr, "  closed_form: %d comparisons, %d failed\n", checks, failures);
	return failures != 0;
}
