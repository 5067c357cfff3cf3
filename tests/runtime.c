/*
 * runtime.c: the runtime along trajectories.
 *
 * Energy conservation, CVODE against RK4, Lagrange against TMT, the small-angle pendulum against
 * its closed form, the biped against an independently derived model (the seed's hand equations)
 * integrated independently, the work of the non-conservative forces against the energy, and the
 * error paths.  Prints "ok NAME" / "not ok NAME".
 */
#include "eom.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"

static void skip(const char *name, const char *why)
{
	printf("skipped %s (%s)\n", name, why);
}

static const RtModel *model(const char *name)
{
	const RtModel *m = rt_find_model(name);
	if (!m) {
		fprintf(stderr, "  model '%s' is not in this build\n", name);
		exit(1);
	}
	return m;
}

static RtOptions cvode_opts(double rtol)
{
	RtOptions o = {RT_CVODE, rtol, rtol * 1e-2, 0, 0};
	return o;
}

static RtOptions rk4_opts(double h)
{
	RtOptions o = {RT_RK4, 0, 0, h, 0};
	return o;
}

/* Integrate to t_end with outputs every `every`; the largest relative energy change. */
static double simulate(const RtModel *m, int method, const RtOptions *o, const double *q0,
                       const double *qd0, double t_end, double every, double *x_end)
{
	RtSim s;
	double *u = calloc((size_t)(m->nu + m->nq) + 1, sizeof *u);    /* zero inputs and speeds */
	int r = rt_sim_init(&s, m, method, m->p_defaults, u, q0 ? q0 : m->q_init,
	                    qd0 ? qd0 : u, o);
	EXPECT(r == 0, "init: %s", s.error);
	double tv[2], e0, drift = 0, tmax = 0;
	m->energy(s.x, s.x + m->nq, m->p_defaults, tv);
	e0 = tv[0] + tv[1];
	for (double t = every; !r && t <= t_end + 1e-12; t += every) {
		r = rt_sim_advance(&s, fmin(t, t_end));
		EXPECT(r == 0, "advance: %s", s.error);
		m->energy(s.x, s.x + m->nq, m->p_defaults, tv);
		drift = fmax(drift, fabs(tv[0] + tv[1] - e0));
		tmax = fmax(tmax, tv[0]);
	}
	if (x_end)
		memcpy(x_end, s.x, sizeof(double) * (size_t)s.n);
	rt_sim_free(&s);
	free(u);
	return drift / fmax(fabs(e0), tmax);
}

static void test_energy(void)
{
	static const char *const names[] = {"biped", "chain4", "pendulum"};
	RtOptions o = cvode_opts(1e-10);
	for (int i = 0; i < 3; i++)
		for (int k = 0; k < RT_NMETHODS; k++) {
			double d = simulate(model(names[i]), k, &o, NULL, NULL, 2, 0.01, NULL);
			fprintf(stderr, "  %s (%s): energy drift %.3g over 2 s at rtol 1e-10\n", names[i],
			        k ? "tmt" : "lagrange", d);
			EXPECT(d < 1e-7, "%s (%s): energy drift %.3g at rtol 1e-10", names[i],
			       k ? "tmt" : "lagrange", d);
		}
	/* RK4 conserves it too, to its own order */
	RtOptions r = rk4_opts(1e-3);
	double d = simulate(model("chain4"), RT_LAGRANGE, &r, NULL, NULL, 1, 0.01, NULL);
	EXPECT(d < 1e-6, "chain4 RK4 h = 1e-3: energy drift %.3g", d);
}

static void test_cvode_vs_rk4(void)
{
	const RtModel *m = model("chain4");
	RtOptions c = cvode_opts(1e-11), r = rk4_opts(2e-4);
	double xc[16], xr[16];
	simulate(m, RT_LAGRANGE, &c, NULL, NULL, 1, 0.05, xc);
	simulate(m, RT_LAGRANGE, &r, NULL, NULL, 1, 0.05, xr);
	double err = 0;
	for (int i = 0; i < 2 * m->nq; i++)
		err = fmax(err, fabs(xc[i] - xr[i]));
	fprintf(stderr, "  chain4 at t = 1: CVODE (rtol 1e-11) and RK4 (h = 2e-4) differ by %.3g\n",
	        err);
	EXPECT(err < 1e-8, "chain4 at t = 1: CVODE and RK4 differ by %.3g", err);
}

static void test_methods_agree(void)
{
	static const char *const names[] = {"biped", "chain4", "cartpole"};
	RtOptions o = cvode_opts(1e-10);
	for (int i = 0; i < 3; i++) {
		const RtModel *m = model(names[i]);
		RtSim s[2];
		double u[8] = {0.3, 0.3, 0.3, 0.3};
		for (int k = 0; k < 2; k++)
			EXPECT(rt_sim_init(&s[k], m, k, m->p_defaults, u, m->q_init, u, &o) == 0, "init");
		double worst = 0;
		for (int step = 1; step <= 100; step++) {
			for (int k = 0; k < 2; k++)
				EXPECT(rt_sim_advance(&s[k], 0.02 * step) == 0, "%s", s[k].error);
			for (int j = 0; j < s[0].n; j++)
				worst = fmax(worst, fabs(s[0].x[j] - s[1].x[j]));
		}
		fprintf(stderr, "  %s: Lagrange and TMT trajectories differ by at most %.3g\n", names[i],
		        worst);
		EXPECT(worst < 1e-9, "%s: Lagrange and TMT trajectories differ by %.3g", names[i], worst);
		rt_sim_free(&s[0]);
		rt_sim_free(&s[1]);
	}
}

/* theta'' = -(g/L) sin(theta); at amplitude a the frequency is w (1 - a^2/16 + ...), so with
 * a = 1e-3 the closed form a cos(w t) holds to about 1e-7 of a over a few periods. */
static void test_pendulum_closed_form(void)
{
	const RtModel *m = model("pendulum");
	double a = 1e-3, q0[1] = {a}, qd0[1] = {0};
	double g = m->p_defaults[2], L = m->p_defaults[1];
	double w = sqrt(g / L);
	RtOptions o = cvode_opts(1e-11);
	RtSim s;
	double u[1] = {0};
	EXPECT(rt_sim_init(&s, m, RT_LAGRANGE, m->p_defaults, u, q0, qd0, &o) == 0, "%s", s.error);
	double worst = 0;
	for (int k = 1; k <= 300; k++) {
		double t = 0.01 * k;
		EXPECT(rt_sim_advance(&s, t) == 0, "%s", s.error);
		worst = fmax(worst, fabs(s.x[0] - a * cos(w * t)) / a);
	}
	fprintf(stderr, "  pendulum: largest error %.3g of the amplitude against a cos(wt)\n", worst);
	EXPECT(worst < 2e-6, "pendulum: largest error %.3g of the amplitude against a cos(wt)", worst);
	rt_sim_free(&s);
}

/* The seed's hand-derived biped (part a), with gravity along -y as in the model, integrated by
 * an RK4 of its own at a small step. */
static void seed_biped_rhs(const double *p, const double *x, double *dx)
{
	double l = p[0], m = p[1], Mh = p[2], g = p[3], gam = p[4];
	double al = x[0], be = x[1], ald = x[2], bed = x[3];
	double I = m * l * l / 12;
	double M11 = I + Mh * l * l + 5 * l * l * m / 4, M12 = l * l * m * cos(al + be) / 2,
	       M22 = m * l * l / 4 + I;
	double F1 = m * sin(al + be) * bed * bed * l * l / 2 + g * sin(al + gam) * (2 * Mh + 3 * m) * l / 2;
	double F2 = m * sin(al + be) * ald * ald * l * l / 2 - g * m * sin(be - gam) * l / 2;
	double det = M11 * M22 - M12 * M12;
	dx[0] = ald;
	dx[1] = bed;
	dx[2] = (M22 * F1 - M12 * F2) / det;
	dx[3] = (M11 * F2 - M12 * F1) / det;
}

static void test_independent_biped(void)
{
	const RtModel *m = model("biped");
	double q0[2] = {0.05, -0.1}, qd0[2] = {0.2, -0.3};
	double x[4] = {q0[0], q0[1], qd0[0], qd0[1]};
	int steps = 40000;
	double h = 2.0 / steps;
	for (int s = 0; s < steps; s++) {
		double k1[4], k2[4], k3[4], k4[4], y[4];
		seed_biped_rhs(m->p_defaults, x, k1);
		for (int i = 0; i < 4; i++)
			y[i] = x[i] + h / 2 * k1[i];
		seed_biped_rhs(m->p_defaults, y, k2);
		for (int i = 0; i < 4; i++)
			y[i] = x[i] + h / 2 * k2[i];
		seed_biped_rhs(m->p_defaults, y, k3);
		for (int i = 0; i < 4; i++)
			y[i] = x[i] + h * k3[i];
		seed_biped_rhs(m->p_defaults, y, k4);
		for (int i = 0; i < 4; i++)
			x[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
	}
	RtOptions o = cvode_opts(1e-10);
	for (int k = 0; k < RT_NMETHODS; k++) {
		double xe[4];
		simulate(m, k, &o, q0, qd0, 2, 0.1, xe);
		double err = 0;
		for (int i = 0; i < 4; i++)
			err = fmax(err, fabs(xe[i] - x[i]));
		fprintf(stderr, "  biped (%s) at t = 2: %.3g from the independent integration\n",
		        k ? "tmt" : "lagrange", err);
		EXPECT(err < 1e-6, "biped (%s) at t = 2: %.3g from the independent integration",
		       k ? "tmt" : "lagrange", err);
	}
}

/* The bodies' centres of mass, against the biped model's own formulas. */
static void test_positions(void)
{
	const RtModel *m = model("biped");
	double q[2] = {0.3, -0.4}, xy[6];
	const double *p = m->p_defaults;
	double l = p[0], g = p[4];
	m->positions(q, p, xy);
	double want[6] = {l / 2 * sin(q[0] + g), l / 2 * cos(q[0] + g), l * sin(q[0] + g),
	                  l * cos(q[0] + g), l * sin(q[0] + g) + l / 2 * sin(q[1] - g),
	                  l * cos(q[0] + g) - l / 2 * cos(q[1] - g)};
	EXPECT(m->nbodies == 3 && !strcmp(m->body_names[2], "swing"), "biped has 3 bodies");
	for (int i = 0; i < 6; i++)
		EXPECT(fabs(xy[i] - want[i]) < 1e-15, "position %d: %.17g, by hand %.17g", i, xy[i],
		       want[i]);
}

static void indefinite_mass(const double *q, const double *p, double *M)
{
	(void)p;
	M[0] = 1;
	M[1] = M[2] = 0;
	M[3] = -1 - q[0] * q[0];
}

static void some_forces(const double *q, const double *qd, const double *p, const double *u,
                        double *F)
{
	(void)qd, (void)p, (void)u;
	F[0] = q[0];
	F[1] = 0;
}

static void no_energy(const double *q, const double *qd, const double *p, double *TV)
{
	(void)q, (void)qd, (void)p;
	TV[0] = TV[1] = 0;
}

static void test_errors(void)
{
	static const char *const qn[] = {"a", "b"};
	static const double zero[2] = {0, 0};
	RtModel bad = {"bad", 2, 0, 0, qn, NULL, NULL, zero, zero, zero,
	               {{"lagrange", indefinite_mass, some_forces}, {"tmt", indefinite_mass, some_forces}},
	               no_energy, 0, NULL, NULL};
	RtSim s;
	RtOptions r = rk4_opts(1e-2);
	double q0[2] = {0.5, 0.25};
	EXPECT(rt_sim_init(&s, &bad, RT_LAGRANGE, zero, zero, q0, zero, &r) != 0,
	       "an indefinite mass matrix is refused");
	EXPECT(strstr(s.error, "not positive definite") && strstr(s.error, "t = 0") &&
	       strstr(s.error, "a = 0.5") && strstr(s.error, "b_dot = 0"),
	       "the message names the state: %s", s.error);
	rt_sim_free(&s);
	const RtModel *m = model("pendulum");
	double nan0[1] = {NAN}, u[1] = {0};
	EXPECT(rt_sim_init(&s, m, RT_LAGRANGE, m->p_defaults, u, nan0, u, &r) != 0 &&
	       strstr(s.error, "not finite"), "a NaN initial state is refused: %s", s.error);
	rt_sim_free(&s);
	if (rt_have_cvode()) {
		RtOptions c = cvode_opts(1e-8);
		EXPECT(rt_sim_init(&s, &bad, RT_TMT, zero, zero, q0, zero, &c) != 0 &&
		       strstr(s.error, "not positive definite"), "CVODE: %s", s.error);
		rt_sim_free(&s);
	}
}

/* RK4 cuts an interval into ceil(span / step) equal steps, counted exactly, and refuses a run
 * that would pass RT_RK4_MAX_STEPS before taking a step (once a long that overflowed). */
static void test_rk4_steps(void)
{
	const RtModel *m = model("pendulum");
	double u[1] = {0};
	RtSim s;
	RtOptions r = rk4_opts(1e-3);
	EXPECT(rt_sim_init(&s, m, RT_LAGRANGE, m->p_defaults, u, m->q_init, u, &r) == 0, "%s",
	       s.error);
	EXPECT(rt_sim_advance(&s, 0.5) == 0 && s.stats.steps == 500 && s.stats.rhs_evals == 2000,
	       "0.5 s at 1e-3: %ld steps", s.stats.steps);
	EXPECT(rt_sim_advance(&s, 0.5035) == 0 && s.stats.steps == 504 &&
	       fabs(s.stats.last_step - 0.000875) < 1e-15 && s.t == 0.5035,
	       "3.5e-3 more: 4 steps of 8.75e-4 (%ld, %.17g)", s.stats.steps, s.stats.last_step);
	rt_sim_free(&s);
	r = rk4_opts(1e-20);
	EXPECT(rt_sim_init(&s, m, RT_LAGRANGE, m->p_defaults, u, m->q_init, u, &r) == 0, "%s",
	       s.error);
	EXPECT(rt_sim_advance(&s, 1) != 0 && strstr(s.error, "RT_RK4_MAX_STEPS") &&
	       s.stats.steps == 0 && s.t == 0, "1e20 steps refused: %s", s.error);
	rt_sim_free(&s);
}

/* The work of the non-conservative forces balances the energy: T + V - E0 = integral of P dt
 * (NAME_power), for the cart-pole pushed by a constant force against its joints' friction.
 * RK4 at 1e-4 and Simpson's rule over outputs every 1e-3, both far below the bound. */
static void test_power_balance(void)
{
	const RtModel *m = model("cartpole");
	double u[2] = {0.3, 0}, qd0[2] = {0.5, -1}, tv[2], P[3];
	RtSim s;
	RtOptions r = rk4_opts(1e-4);
	EXPECT(rt_sim_init(&s, m, RT_TMT, m->p_defaults, u, m->q_init, qd0, &r) == 0, "%s",
	       s.error);
	m->energy(s.x, s.x + m->nq, m->p_defaults, tv);
	double e0 = tv[0] + tv[1], work = 0, worst = 0, tmax = tv[0], wmax = 0;
	m->power(s.x, s.x + m->nq, m->p_defaults, u, &P[0]);
	const double h = 1e-3;
	for (int k = 1; k <= 2000; k++) {
		EXPECT(rt_sim_advance(&s, k * h) == 0, "%s", s.error);
		m->power(s.x, s.x + m->nq, m->p_defaults, u, &P[k % 2 ? 1 : 2]);
		if (k % 2)
			continue;
		work += h / 3 * (P[0] + 4 * P[1] + P[2]);
		P[0] = P[2];
		m->energy(s.x, s.x + m->nq, m->p_defaults, tv);
		tmax = fmax(tmax, tv[0]);
		wmax = fmax(wmax, fabs(work));
		worst = fmax(worst, fabs(tv[0] + tv[1] - e0 - work));
	}
	double rel = worst / fmax(fabs(e0), tmax);
	fprintf(stderr, "  cartpole: |T+V - E0 - W| / max(|E0|, max T) = %.2g over 2 s (work %.3g)\n",
	        rel, wmax);
	EXPECT(wmax > 0.1, "the forces do work (%g)", wmax);
	EXPECT(rel < 1e-8, "the energy balance holds to %.3g", rel);
	rt_sim_free(&s);
}

int main(void)
{
	if (rt_have_cvode()) {
		run("energy-conservation", test_energy);
		run("cvode-vs-rk4", test_cvode_vs_rk4);
		run("lagrange-vs-tmt-trajectories", test_methods_agree);
		run("pendulum-closed-form", test_pendulum_closed_form);
		run("biped-vs-independent-derivation", test_independent_biped);
	} else {
		skip("cvode-runtime", "this build has no CVODE (SUNDIALS=0)");
	}
	run("body-positions", test_positions);
	run("runtime-errors", test_errors);
	run("rk4-step-count", test_rk4_steps);
	run("power-balances-energy", test_power_balance);
	return failures != 0;
}
