/*
 * linear_check.c: eomsim --linearize and the runtime's linear.c against closed forms.
 *
 * usage: linear_check CARTPOLE_JSON PENDULUM_JSON, the files of
 *   eomsim cartpole --linearize --q0 0,3.141592653589793 --method lagrange --json FILE and
 *   eomsim pendulum --linearize --q0 0 --method tmt --json FILE.
 * Cases (check.h): the upright cart-pole's A and B against the hand linearization below, to
 * 1e-10 of the largest entry, one eigenvalue in the right half-plane, equilibrium; the hanging
 * pendulum's eigenvalues +-i sqrt(g/L); an LQR gain (rt_lqr) holding the cart-pole upright from
 * a 0.2 rad offset in a nonlinear RK4 simulation of the generated M and F with u = -K (x - x*);
 * two pendulums with the torque on one (a descriptor by hand): the other's mode +-i sqrt(g/L2)
 * found not stabilisable by name and no LQR gain, the closed loop not called stable on a
 * rounding error; the slider-crank at rest against its hand reduction to one coordinate (and
 * with another coordinate independent), the four-bar's estimate; CVODE with
 * the analytic Jacobian against difference quotients.
 */
#include "eom.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"

#define PI 3.14159265358979323846

static const char *cart_json, *pend_json;

/* The n numbers after "key": in the text (brackets and commas skipped). */
static int json_numbers(const char *text, const char *key, double *out, int n)
{
	char pat[64];
	snprintf(pat, sizeof pat, "\"%s\":", key);
	const char *p = strstr(text, pat);
	if (!p)
		return -1;
	p += strlen(pat);
	for (int i = 0; i < n; i++) {
		while (*p == ' ' || *p == '[' || *p == ',' || *p == '\n' || *p == ']')
			p++;
		char *end;
		out[i] = strtod(p, &end);
		if (end == p)
			return -1;
		p = end;
	}
	return 0;
}

static char *slurp(const char *path)
{
	FILE *f = fopen(path, "r");
	if (!f)
		return NULL;
	char *buf = calloc(1, 1 << 16);
	if (buf)
		(void)fread(buf, 1, (1 << 16) - 1, f);
	fclose(f);
	return buf;
}

/* The cart-pole of models/cartpole.model upright (theta = pi + phi), by hand: with a = l/2,
 * J = mp a^2 + mp l^2/12, T = (mc+mp)/2 sd^2 + mp a cos(theta) sd thd + J/2 thd^2,
 * V = -mp g a cos(theta), cos = -1 and sin = -phi give
 *   [mc+mp, -mp a; -mp a, J] [sdd; phidd] = [push - b sd; mp g a phi - c phid]. */
static void cartpole_closed_form(double *A, double *B)
{
	double mc = 1, mp = 0.2, l = 0.6, g = 9.81, b = 0.1, c = 0.01, a = l / 2;
	double J = mp * a * a + mp * l * l / 12;
	double m11 = mc + mp, m12 = -mp * a, m22 = J, det = m11 * m22 - m12 * m12;
	double i11 = m22 / det, i12 = -m12 / det, i22 = m11 / det;   /* M^-1 */
	memset(A, 0, sizeof(double) * 16);
	A[0 * 4 + 2] = A[1 * 4 + 3] = 1;
	/* rows 2, 3: M^-1 [[0, 0, -b, 0], [0, mp g a, 0, -c]] */
	A[2 * 4 + 1] = i12 * mp * g * a;
	A[3 * 4 + 1] = i22 * mp * g * a;
	A[2 * 4 + 2] = -i11 * b;
	A[3 * 4 + 2] = -i12 * b;
	A[2 * 4 + 3] = -i12 * c;
	A[3 * 4 + 3] = -i22 * c;
	B[0] = B[1] = 0;
	B[2] = i11;
	B[3] = i12;
}

static void test_cartpole(void)
{
	char *t = slurp(cart_json);
	EXPECT(t, "cannot read %s", cart_json);
	if (!t)
		return;
	double A[16], B[4], ev[8], Ah[16], Bh[4];
	EXPECT(!json_numbers(t, "A", A, 16) && !json_numbers(t, "B", B, 4) &&
	       !json_numbers(t, "eigenvalues", ev, 8), "fields missing in %s", cart_json);
	cartpole_closed_form(Ah, Bh);
	double scale = 0, err = 0;
	for (int i = 0; i < 16; i++)
		scale = fmax(scale, fabs(Ah[i]));
	for (int i = 0; i < 16; i++)
		err = fmax(err, fabs(A[i] - Ah[i]) / scale);
	for (int i = 0; i < 4; i++)
		err = fmax(err, fabs(B[i] - Bh[i]) / scale);
	fprintf(stderr, "  cart-pole upright: A and B against the hand linearization: %.2g\n", err);
	EXPECT(err <= 1e-10, "A, B differ by %.3g of the largest entry", err);
	int unstable = 0;
	for (int i = 0; i < 4; i++)
		unstable += ev[2 * i] > 1e-9;
	EXPECT(unstable == 1, "%d eigenvalues with positive real part, want 1", unstable);
	EXPECT(strstr(t, "\"equilibrium\": true") != NULL, "not an equilibrium");
	EXPECT(strstr(t, "\"model\": \"cartpole\", \"method\": \"lagrange\"") != NULL, "header");
	free(t);
}

static void test_pendulum(void)
{
	char *t = slurp(pend_json);
	EXPECT(t, "cannot read %s", pend_json);
	if (!t)
		return;
	double ev[4];
	EXPECT(!json_numbers(t, "eigenvalues", ev, 4), "no eigenvalues in %s", pend_json);
	double w = sqrt(9.81 / 1.0);    /* g and L of models/pendulum.model */
	double im = fmax(ev[1], ev[3]), im2 = fmin(ev[1], ev[3]);
	fprintf(stderr, "  pendulum at rest: eigenvalues %.17g%+.17gi, %.17g%+.17gi (want +-%.17gi)\n",
	        ev[0], ev[1], ev[2], ev[3], w);
	EXPECT(fabs(ev[0]) <= 1e-12 && fabs(ev[2]) <= 1e-12, "real parts %g %g", ev[0], ev[2]);
	EXPECT(fabs(im - w) <= 1e-10 * w && fabs(im2 + w) <= 1e-10 * w, "imaginary parts %.17g %.17g",
	       im, im2);
	EXPECT(strstr(t, "\"equilibrium\": true") != NULL, "not an equilibrium");
	free(t);
}

static void rhs(const RtModel *m, const RtMethod *me, const double *u, const double *x,
                double *dx)
{
	double M[4], F[2];
	me->mass(x, m->p_defaults, M);
	me->forces(x, x + 2, m->p_defaults, u, F);
	double det = M[0] * M[3] - M[1] * M[2];
	dx[0] = x[2];
	dx[1] = x[3];
	dx[2] = (M[3] * F[0] - M[1] * F[1]) / det;
	dx[3] = (M[0] * F[1] - M[2] * F[0]) / det;
}

/* LQR from the linearization, then the nonlinear cart-pole by RK4 with u = -K (x - x*). */
static void test_lqr(void)
{
	const RtModel *m = rt_find_model("cartpole");
	EXPECT(m && m->nq == 2 && m->nu == 1, "no cartpole");
	if (!m)
		return;
	double q[2] = {0, PI}, qd[2] = {0, 0}, u[1] = {0};
	double Qd[4] = {10, 10, 1, 1}, Rd[1] = {1};
	RtLinear L;
	int st = rt_linearize(&L, m, RT_TMT, m->p_defaults, u, q, qd);
	EXPECT(!st, "rt_linearize: %s", L.error);
	st = st ? st : rt_lqr(&L, Qd, Rd);
	EXPECT(!st, "rt_lqr: %s", L.error);
	EXPECT(st || L.cl_stable, "closed loop not stable");
	EXPECT(st || L.riccati_residual < 1e-12, "Riccati residual %g", L.riccati_residual);
	EXPECT(st || !rt_lqr_warning(&L, (char[160]){0}, 160), "the gain called inaccurate");
	EXPECT(st || L.ctrb_rank == 4, "controllability rank %d", L.ctrb_rank);
	EXPECT(st || L.stabilisable, "not stabilisable: %s", L.stab_why);
	if (st) {
		rt_linear_free(&L);
		return;
	}
	/* the Riccati residual is small (above): K solves it when P does; and here the nonlinear
	 * loop stays up */
	double x[4] = {0, PI + 0.2, 0, 0}, xs[4] = {0, PI, 0, 0}, h = 1e-3, worst = 0;
	for (int step = 0; step < 10000; step++) {
		double k[4][4], y[4];
		for (int s = 0; s < 4; s++) {
			for (int i = 0; i < 4; i++)
				y[i] = x[i] + (s == 0 ? 0 : (s == 3 ? h : h / 2) * k[s - 1][i]);
			double uu = 0;
			for (int i = 0; i < 4; i++)
				uu -= L.K[i] * (y[i] - xs[i]);
			rhs(m, &m->methods[RT_TMT], &uu, y, k[s]);
		}
		for (int i = 0; i < 4; i++)
			x[i] += h / 6 * (k[0][i] + 2 * k[1][i] + 2 * k[2][i] + k[3][i]);
		worst = fmax(worst, fabs(x[1] - PI));
	}
	fprintf(stderr, "  LQR cart-pole from 0.2 rad: largest |theta - pi| %.3g, after 10 s %.3g, "
	        "s = %.3g\n", worst, fabs(x[1] - PI), x[0]);
	EXPECT(worst < 0.5 && fabs(x[1] - PI) < 1e-3 && fabs(x[0]) < 1e-2,
	       "not held upright: |theta - pi| = %g at 10 s, largest %g", fabs(x[1] - PI), worst);
	rt_linear_free(&L);
}

/* Two hanging pendulums, the torque tau on the first only, a descriptor written by hand:
 * M = diag(m1 L1^2, m2 L2^2), F = (tau - m1 g L1 sin th1, -m2 g L2 sin th2), p = (m1, L1, m2,
 * L2, g); R = M qdd - F gives R_q = diag(m1 g L1 cos th1, m2 g L2 cos th2), R_u = (-1, 0). */
static void pend2_mass(const double *q, const double *p, double *M)
{
	(void)q;
	M[0] = p[0] * p[1] * p[1];
	M[1] = M[2] = 0;
	M[3] = p[2] * p[3] * p[3];
}

static void pend2_forces(const double *q, const double *qd, const double *p, const double *u,
                         double *F)
{
	(void)qd;
	F[0] = u[0] - p[0] * p[4] * p[1] * sin(q[0]);
	F[1] = -p[2] * p[4] * p[3] * sin(q[1]);
}

static void pend2_jacobians(const double *q, const double *qd, const double *qdd,
                            const double *p, const double *u, double *Rq, double *Rqd,
                            double *Ru)
{
	(void)qd, (void)qdd, (void)u;
	if (Rq) {
		Rq[0] = p[0] * p[4] * p[1] * cos(q[0]);
		Rq[1] = Rq[2] = 0;
		Rq[3] = p[2] * p[4] * p[3] * cos(q[1]);
	}
	if (Rqd)
		memset(Rqd, 0, sizeof(double) * 4);
	if (Ru)
		Ru[0] = -1, Ru[1] = 0;
}

static const char *const pend2_q[] = {"th1", "th2"}, *const pend2_u[] = {"tau"};

static RtModel pend2_model(void)
{
	RtModel m = {.name = "pendulums", .nq = 2, .np = 5, .nu = 1, .q_names = pend2_q,
	             .u_names = pend2_u};
	for (int k = 0; k < RT_NMETHODS; k++)
		m.methods[k] = (RtMethod){.name = k ? "tmt" : "lagrange", .mass = pend2_mass,
		                          .forces = pend2_forces, .jacobians = pend2_jacobians};
	return m;
}

/* The second pendulum's mode +-i sqrt(g/L2) cannot be moved: rt_linearize says so by name,
 * rt_lqr refuses; with the test bypassed, A - B K is not called stable (its real part at that
 * mode is a rounding error).  Equal lengths (a double eigenvalue) and L2 = 0.3. */
static void test_not_stabilisable(void)
{
	RtModel m = pend2_model();
	double q[2] = {0, 0}, qd[2] = {0, 0}, u[2] = {0, 0}, Qd[4] = {1, 1, 1, 1}, Rd[1] = {1};
	for (int c = 0; c < 2; c++) {
		double p[5] = {1, 1, 1, c ? 0.3 : 1, 9.81}, w = sqrt(p[4] / p[3]);
		RtLinear L;
		int st = rt_linearize(&L, &m, RT_LAGRANGE, p, u, q, qd);
		EXPECT(!st, "rt_linearize: %s", L.error);
		if (st) {
			rt_linear_free(&L);
			continue;
		}
		const char *pm = strstr(L.stab_why, " +- "), *comb = strstr(L.stab_why, "combination");
		double im = pm ? strtod(pm + 4, NULL) : 0;
		fprintf(stderr, "  two pendulums, L2 = %g: %s\n", p[3], L.stab_why);
		EXPECT(!L.stabilisable, "called stabilisable");
		EXPECT(fabs(im - w) <= 1e-5 * w, "eigenvalue +-%.17gi, want +-%.17gi", im, w);
		EXPECT(comb && strstr(comb, "th2") && strstr(comb, "th2_dot") && !strstr(comb, "th1"),
		       "the combination does not name th2 and th2_dot alone: %s", L.stab_why);
		st = rt_lqr(&L, Qd, Rd);
		EXPECT(st && !L.have_lqr && strstr(L.error, "not stabilisable"), "rt_lqr: %d %s", st,
		       L.error);
		L.stabilisable = 1;     /* past the test: the closed loop's own verdict */
		st = rt_lqr(&L, Qd, Rd);
		fprintf(stderr, "  the same LQR without the test: %s\n", st ? L.error :
		        L.cl_stable ? "closed loop called stable" : "closed loop not stable");
		EXPECT(st || !L.cl_stable, "the closed loop is called stable");
		rt_linear_free(&L);
	}
}

/* The slider-crank (two constraints) at its hanging rest state th = -pi/2, sin ph = r/L: the
 * reduction to th by hand, M_eff = mr r^2/3 + (ml + ms) r^2 (the rod's rate is 0 there, its
 * centre and the slider move with r thd), V'' = g r (mr + ml)/2, the friction -c r^2 thd and
 * the torque on th: A = [[0, 1], [-V''/M_eff, -c r^2/M_eff]], B = [0, 1/M_eff], to 1e-8 of the
 * largest entry, by both methods; with s named independent (s = s* + r (th - th*) to first
 * order) the same eigenvalues and B = [0, r/M_eff].  The fourbar's default state (not at rest)
 * is linearized too, in th1, with an error estimate below 1e-8. */
static void test_constrained(void)
{
	const RtModel *m = rt_find_model("slider_crank");
	EXPECT(m && m->nconstraints == 2 && m->nq == 3, "no slider_crank with two constraints");
	if (!m)
		return;
	const double *p = m->p_defaults;
	double r = p[0], Lr = p[1], mr = p[2], ml = p[3], ms = p[4], g = p[5], c = p[6];
	EXPECT(!strcmp(m->p_names[0], "r") && !strcmp(m->p_names[6], "c"), "parameters reordered");
	double ph = asin(r / Lr), q[3] = {-PI / 2, ph, Lr * cos(ph)}, qd[3] = {0}, u[2] = {0};
	double Me = mr * r * r / 3 + (ml + ms) * r * r, K = g * r * (mr + ml) / 2;
	double want_A[4] = {0, 1, -K / Me, -c * r * r / Me}, want_B[2] = {0, 1 / Me};
	for (int meth = 0; meth < RT_NMETHODS; meth++) {
		RtLinear L;
		int st = rt_linearize(&L, m, meth, p, u, q, qd);
		EXPECT(!st, "slider_crank: %s", L.error);
		if (!st) {
			EXPECT(L.n == 2 && L.nxq == 1 && L.state_q[0] == 0 && L.state_q[1] == 0,
			       "x is not (th, th_dot)");
			double worst = 0;
			for (int i = 0; i < 4; i++)
				worst = fmax(worst, fabs(L.A[i] - want_A[i]));
			for (int i = 0; i < 2; i++)
				worst = fmax(worst, fabs(L.B[i] - want_B[i]));
			EXPECT(worst <= 1e-8 * (K / Me), "A, B off the hand reduction by %g", worst);
			EXPECT(L.equilibrium && L.fd_error < 1e-8, "equilibrium %d, error %g",
			       L.equilibrium, L.fd_error);
			fprintf(stderr, "  slider_crank %s: A, B against the hand reduction: %.2g of |A|; "
			       "estimate %.2g\n", m->methods[meth].name, worst / (K / Me), L.fd_error);
		}
		rt_linear_free(&L);
	}
	int ind = 2;
	RtLinOptions o = {.independent = &ind, .nindependent = 1};
	RtLinear L;
	int st = rt_linearize_with(&L, m, RT_LAGRANGE, p, u, q, qd, &o);
	EXPECT(!st, "slider_crank, s independent: %s", L.error);
	if (!st) {
		double tr = L.A[0] + L.A[3], det = L.A[0] * L.A[3] - L.A[1] * L.A[2];
		EXPECT(L.state_q[0] == 2 && fabs(tr - want_A[3]) <= 1e-8 * K / Me &&
		       fabs(det + want_A[2]) <= 1e-8 * K / Me && fabs(L.B[1] - r / Me) <= 1e-8 / Me,
		       "s independent: trace %g det %g B %g", tr, det, L.B[1]);
	}
	rt_linear_free(&L);
	const RtModel *f = rt_find_model("fourbar");
	EXPECT(f != NULL, "no fourbar");
	if (f) {
		st = rt_linearize(&L, f, RT_TMT, f->p_defaults, u, f->q_init, qd);
		EXPECT(!st && L.n == 2 && L.state_q[0] == 0 && L.fd_error < 1e-8 && !L.equilibrium,
		       "fourbar: %d %s", st, L.error);
		rt_linear_free(&L);
	}
}

/* CVODE with the model's Jacobian and with difference quotients: the same trajectory, and no
 * right-hand sides spent on the Jacobian. */
static void test_cvode_jacobian(void)
{
	if (!rt_have_cvode()) {
		printf("skipped cvode-analytic-jacobian (no CVODE)\n");
		return;
	}
	const RtModel *m = rt_find_model("chain4");
	double xe[2][8];
	long lin[2];
	int an[2];
	for (int fd = 0; fd < 2; fd++) {
		RtOptions o = {.integrator = RT_CVODE, .rtol = 1e-10, .atol = 1e-12, .lmm_bdf = 1, .jac_fd = fd};
		RtSim s;
		double qd0[8] = {0};
		int r = rt_sim_init(&s, m, RT_LAGRANGE, m->p_defaults, m->u_defaults, m->q_init, qd0, &o);
		EXPECT(!r, "init: %s", s.error);
		r = r ? r : rt_sim_advance(&s, 3.0);
		EXPECT(!r, "advance: %s", s.error);
		memcpy(xe[fd], s.x, sizeof(double) * (size_t)(2 * m->nq));
		lin[fd] = s.stats.lin_rhs_evals;
		an[fd] = s.stats.analytic_jac;
		fprintf(stderr, "  chain4 BDF 3 s, %s: %ld rhs, %ld Jacobians, %ld rhs for them\n",
		        fd ? "difference quotients" : "analytic Jacobian", s.stats.rhs_evals,
		        s.stats.jac_evals, s.stats.lin_rhs_evals);
		rt_sim_free(&s);
	}
	double d = 0;
	for (int i = 0; i < 2 * m->nq; i++)
		d = fmax(d, fabs(xe[0][i] - xe[1][i]));
	EXPECT(an[0] && !an[1], "analytic flags %d %d", an[0], an[1]);
	EXPECT(lin[0] == 0 && lin[1] > 0, "rhs for Jacobians: %ld analytic, %ld fd", lin[0], lin[1]);
	EXPECT(d < 1e-6, "trajectories differ by %g", d);
}

int main(int argc, char **argv)
{
	if (argc < 3) {
		fprintf(stderr, "usage: linear_check CARTPOLE_JSON PENDULUM_JSON\n");
		return 2;
	}
	cart_json = argv[1];
	pend_json = argv[2];
	run("linearize-cartpole-upright", test_cartpole);
	run("linearize-pendulum-at-rest", test_pendulum);
	run("lqr-cartpole-closed-loop", test_lqr);
	run("lqr-not-stabilisable", test_not_stabilisable);
	run("linearize-constrained", test_constrained);
	run("cvode-analytic-jacobian", test_cvode_jacobian);
	return failures != 0;
}
