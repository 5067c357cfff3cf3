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

/* Every model of the build: the point and constraint Jacobians and biases at random states
 * (2 or 3 rows a point, by the model's dimension). */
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
			                       rt_model_dim(m) * m->npoints, 1, q, qd, &b));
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

static RtOptions tight(void)
{
	RtOptions o = {RT_CVODE, 1e-12, 1e-14, 0, 0};
	return o;
}

static void start(RtSim *s, const RtModel *m, int method, const RtOptions *o, const double *q0,
                  const double *qd0)
{
	static const double zero[16];
	int r = rt_sim_init(s, m, method, m->p_defaults, m->nu ? m->u_defaults : zero, q0, qd0, o);
	EXPECT(r == 0, "%s: init: %s", m->name, s->error);
	if (r) {
		fprintf(stderr, "  cannot go on\n");
		exit(1);
	}
}

static void advance(RtSim *s, double t)
{
	int r = rt_sim_advance(s, t);
	EXPECT(r == 0, "%s: advance to %g: %s", s->model->name, t, s->error);
	if (r)
		exit(1);
}

/* The free rod (x, y, theta) pinned at its top against the hinged rod; lambda against the pin
 * force by hand: the centre moves on a circle of radius l/2, theta'' = -3 g sin(theta) / (2 l)
 * (the rod's moment of inertia about the pin, m l^2 / 3), and the pin pushes with
 * m a_centre - m g: lambda_x = m l/2 (cos th th'' - sin th th'^2),
 * lambda_y = m l/2 (sin th th'' + cos th th'^2) + m g. */
static void test_rod(void)
{
	const RtModel *h = model("rod_hinged"), *pm = model("rod_pinned");
	double m = pm->p_defaults[0], l = pm->p_defaults[1], g = pm->p_defaults[2];
	EXPECT(pm->nconstraints == 2 && !strcmp(pm->constraint_names[0], "px"), "rod_pinned's set");
	for (int method = 0; method < RT_NMETHODS; method++) {
		RtOptions o = tight();
		double th0 = 1.0, q0[3] = {l / 2 * sin(th0), -l / 2 * cos(th0), th0}, z[3] = {0};
		RtSim a, b;
		start(&a, h, method, &o, &th0, z);
		start(&b, pm, method, &o, q0, z);
		EXPECT(!b.warning[0], "a consistent state is not moved: %s", b.warning);
		double dth = 0, dl = 0;
		for (int k = 1; k <= 1000; k++) {
			double t = k * 0.01;
			advance(&a, t);
			advance(&b, t);
			dth = fmax(dth, fabs(a.x[0] - b.x[2]));
			double th = b.x[2], w = b.x[5], acc = -3 * g * sin(th) / (2 * l);
			double lx = m * l / 2 * (cos(th) * acc - sin(th) * w * w);
			double ly = m * l / 2 * (sin(th) * acc + cos(th) * w * w) + m * g;
			dl = fmax(dl, fmax(fabs(b.lambda[0] - lx), fabs(b.lambda[1] - ly)));
		}
		EXPECT(dth < 1e-8, "%s: theta differs by %.3g", h->methods[method].name, dth);
		EXPECT(dl < 1e-8, "%s: lambda differs from the pin force by %.3g",
		       h->methods[method].name, dl);
		fprintf(stderr, "  rod (%s), 10 s: |theta - hinged| %.2g, |lambda - pin force| %.2g\n",
		        h->methods[method].name, dth, dl);
		rt_sim_free(&a);
		rt_sim_free(&b);
	}
}

/* The rocker angle from the crank angle by Freudenstein's relation
 * (cos th1 - K1) cos th3 + sin th1 sin th3 = K3 - K2 cos th1, on the branch nearest near. */
static double freudenstein(const double *p, double th1, double near)
{
	double a = p[0], b = p[1], c = p[2], d = p[3];
	double K1 = d / a, K2 = d / c, K3 = (a * a - b * b + c * c + d * d) / (2 * a * c);
	double P = cos(th1) - K1, Q = sin(th1), C = K3 - K2 * cos(th1);
	double psi = atan2(Q, P), w = acos(C / hypot(P, Q)), best = 0, bd = INFINITY;
	for (int s = -1; s <= 1; s += 2)
		for (int k = -3; k <= 3; k++) {
			double v = psi + s * w + 2 * 3.14159265358979323846 * k;
			if (fabs(v - near) < bd)
				bd = fabs(v - near), best = v;
		}
	return best;
}

static double residuals(const RtModel *m, const double *x, double *vel)
{
	double phi[8], G[64], v = 0, r = 0;
	m->constraints(x, m->p_defaults, phi);
	m->constraint_jacobian(x, m->p_defaults, G);
	for (int a = 0; a < m->nconstraints; a++) {
		double s = 0;
		for (int i = 0; i < m->nq; i++)
			s += G[a * m->nq + i] * x[m->nq + i];
		r = fmax(r, fabs(phi[a]));
		v = fmax(v, fabs(s));
	}
	*vel = v;
	return r;
}

/* The free four-bar over 10 s: on both constraints, energy kept, the rocker where Freudenstein
 * puts it. */
static void test_fourbar(void)
{
	const RtModel *m = model("fourbar");
	for (int method = 0; method < RT_NMETHODS; method++) {
		RtOptions o = tight();
		double qd0[3] = {2.0, 0, 0};
		RtSim s;
		start(&s, m, method, &o, m->q_init, qd0);
		EXPECT(s.warning[0] != 0, "the velocities off the constraints are projected");
		double v, r = residuals(m, s.x, &v), tv[2], e0, drift = 0, dfr = 0;
		EXPECT(r < 1e-12 && v < 1e-12, "initial state on the constraints: %.3g %.3g", r, v);
		m->energy(s.x, s.x + 3, m->p_defaults, tv);
		e0 = tv[0] + tv[1];
		double rmax = r, vmax = v;
		for (int k = 1; k <= 1000; k++) {
			advance(&s, k * 0.01);
			rmax = fmax(rmax, residuals(m, s.x, &v));
			vmax = fmax(vmax, v);
			m->energy(s.x, s.x + 3, m->p_defaults, tv);
			drift = fmax(drift, fabs(tv[0] + tv[1] - e0));
			dfr = fmax(dfr, fabs(freudenstein(m->p_defaults, s.x[0], s.x[2]) - s.x[2]));
		}
		EXPECT(rmax < 1e-9 && vmax < 1e-9, "|phi| %.3g, |Phi_q qd| %.3g", rmax, vmax);
		EXPECT(drift < 1e-8, "energy drift %.3g", drift);
		EXPECT(dfr < 1e-8, "rocker against Freudenstein %.3g", dfr);
		fprintf(stderr, "  four-bar (%s), 10 s, crank turning: |phi| %.2g, |Phi_q qd| %.2g, "
		        "energy drift %.2g (E0 %.4g), rocker vs Freudenstein %.2g; %ld steps\n",
		        m->methods[method].name, rmax, vmax, drift, e0, dfr, s.stats.steps);
		rt_sim_free(&s);
	}
}

/* The biped with a free, pinned foot against the two-coordinate biped; the ground's force
 * against the total mass times the centre of mass's acceleration minus gravity, that
 * acceleration from the two-coordinate biped's own accelerations and its point functions
 * (a = J qdd + (dJ/dt) qd per centre of mass). */
static void test_biped(void)
{
	const RtModel *b2 = model("biped"), *bf = model("biped_foot");
	const double *p = b2->p_defaults;
	double m = p[1], M = p[2], g = p[3], mass[3] = {m, M, m}, total = 2 * m + M;
	for (int method = 0; method < RT_NMETHODS; method++) {
		RtOptions o = tight();
		double q2[2] = {0.05, -0.1}, v2[2] = {0.2, -0.3};
		double q4[4] = {0, 0, 0.05, -0.1}, v4[4] = {0, 0, 0.2, -0.3};
		RtSim a, b;
		start(&a, b2, method, &o, q2, v2);
		start(&b, bf, method, &o, q4, v4);
		double dq = 0, dl = 0, lmax = 0;
		for (int k = 0; k <= 100; k++) {
			if (k) {
				advance(&a, k * 0.01);
				advance(&b, k * 0.01);
			}
			for (int i = 0; i < 4; i++)
				dq = fmax(dq, fabs(a.x[i] - b.x[i < 2 ? 2 + i : 4 + i]));
			/* the bodies' centres of mass come after the named points (the toe) */
			double xdot[4], J[32], bias[16], acc[2] = {0, 0};
			int off = b2->npoints - b2->nbodies;
			EXPECT(b2->npoints <= 8, "biped: %d points", b2->npoints);
			EXPECT(rt_rhs(&a, a.t, a.x, xdot) == 0, "biped rhs");
			b2->point_jacobians(a.x, p, J);
			b2->point_bias(a.x, a.x + 2, p, bias);
			for (int i = 0; i < 3; i++)
				for (int c = 0; c < 2; c++) {
					int r = 2 * (off + i) + c;
					acc[c] += mass[i] * (J[r * 2] * xdot[2] + J[r * 2 + 1] * xdot[3] + bias[r]);
				}
			double want[2] = {acc[0], acc[1] + total * g};
			for (int c = 0; c < 2; c++) {
				dl = fmax(dl, fabs(b.lambda[c] - want[c]));
				lmax = fmax(lmax, fabs(want[c]));
			}
		}
		EXPECT(dq < 1e-8, "%s: the pinned biped differs by %.3g", b2->methods[method].name, dq);
		EXPECT(dl < 1e-7, "%s: ground force differs by %.3g", b2->methods[method].name, dl);
		fprintf(stderr, "  biped with a pinned foot (%s), 1 s: |q - biped| %.2g, |lambda - "
		        "(m a - m g)| %.2g (|force| up to %.4g)\n", b2->methods[method].name, dq, dl,
		        lmax);
		rt_sim_free(&a);
		rt_sim_free(&b);
	}
}

/* Lagrange and TMT: the same constrained trajectories and forces. */
static void test_methods(void)
{
	static const char *const names[] = {"fourbar", "slider_crank", "biped_foot", "rod_pinned"};
	for (int k = 0; k < 4; k++) {
		const RtModel *m = model(names[k]);
		RtOptions o = tight();
		RtSim a, b;
		start(&a, m, RT_LAGRANGE, &o, m->q_init, m->q_init);
		start(&b, m, RT_TMT, &o, m->q_init, m->q_init);
		double d = 0, r = 0, v;
		for (int i = 1; i <= 100; i++) {
			advance(&a, i * 0.02);
			advance(&b, i * 0.02);
			for (int j = 0; j < 2 * m->nq; j++)
				d = fmax(d, fabs(a.x[j] - b.x[j]));
			for (int j = 0; j < m->nconstraints; j++)
				d = fmax(d, fabs(a.lambda[j] - b.lambda[j]) / (1 + fabs(a.lambda[j])));
			r = fmax(r, residuals(m, a.x, &v));
			r = fmax(r, v);
		}
		EXPECT(d < 1e-9 && r < 1e-9, "%s: methods differ by %.3g, residual %.3g", m->name, d, r);
		fprintf(stderr, "  %s, 2 s: |lagrange - tmt| %.2g, largest residual %.2g\n", m->name,
		        d, r);
		rt_sim_free(&a);
		rt_sim_free(&b);
	}
}

/* A state where Phi_q loses rank is refused by name; an inconsistent one is projected and
 * said; RK4 is projected at its outputs. */
static void test_errors(void)
{
	const RtModel *m = model("fourbar");
	RtOptions o = tight();
	RtSim s;
	double zero[3] = {0, 0, 0};
	int r = rt_sim_init(&s, m, RT_LAGRANGE, m->p_defaults, m->u_defaults, zero, zero, &o);
	EXPECT(r != 0 && strstr(s.error, "'loop_x', 'loop_y' are redundant or singular") &&
	       strstr(s.error, "th1 = 0"), "singular set: %s", s.error);
	rt_sim_free(&s);
	double q0[3] = {1.0, 0.6, 1.5};
	start(&s, m, RT_LAGRANGE, &o, q0, zero);
	double v, res = residuals(m, s.x, &v);
	EXPECT(strstr(s.warning, "projected") && res < 1e-12 && fabs(s.x[0] - 1.0) < 0.05,
	       "projected start: %s, residual %.3g", s.warning, res);
	rt_sim_free(&s);
	RtOptions rk = {RT_RK4, 0, 0, 1e-3, 0};
	double qd0[3] = {2, 0, 0};
	start(&s, m, RT_LAGRANGE, &rk, m->q_init, qd0);
	double worst = 0;
	for (int k = 1; k <= 100; k++) {
		advance(&s, k * 0.01);
		worst = fmax(worst, fmax(residuals(m, s.x, &v), v));
	}
	EXPECT(worst < 1e-12, "RK4 off the constraints by %.3g", worst);
	rt_sim_free(&s);
}

/* The four-bar's projection from a start off both constraints: the loop closed to rounding
 * (recomputed by the linkage's geometry, not the generated phi), and the velocity the closest
 * to the given one in the kinetic energy's metric: its change is M-orthogonal to the null
 * space w of Phi_q (w = the cross product of Phi_q's rows, by hand), so that T drops by exactly
 * the change's own kinetic energy (Pythagoras in that metric). */
static void test_projection(void)
{
	const RtModel *m = model("fourbar");
	RtOptions o = tight();
	const double *p = m->p_defaults;
	double a = p[0], b = p[1], c = p[2], d = p[3];
	double q0[3] = {1.001, 0.5794429379200263 - 0.002, 1.5722232082426175 + 0.003};
	double qd0[3] = {1.0, 0.5, -0.3};
	RtSim s;
	start(&s, m, RT_LAGRANGE, &o, q0, qd0);
	const double *q = s.x, *qd = s.x + 3;
	double px = a * cos(q[0]) + b * cos(q[1]) - d - c * cos(q[2]);
	double py = a * sin(q[0]) + b * sin(q[1]) - c * sin(q[2]);
	double gx[3] = {-a * sin(q[0]), -b * sin(q[1]), c * sin(q[2])};
	double gy[3] = {a * cos(q[0]), b * cos(q[1]), -c * cos(q[2])};
	double w[3] = {gx[1] * gy[2] - gx[2] * gy[1], gx[2] * gy[0] - gx[0] * gy[2],
	               gx[0] * gy[1] - gx[1] * gy[0]};
	double vx = 0, vy = 0, M[9], dv[3], Mdv[3] = {0, 0, 0}, wMdv = 0, dT = 0;
	for (int i = 0; i < 3; i++) {
		vx += gx[i] * qd[i];
		vy += gy[i] * qd[i];
		dv[i] = qd0[i] - qd[i];
	}
	m->methods[RT_LAGRANGE].mass(q, p, M);
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 3; j++)
			Mdv[i] += M[i * 3 + j] * dv[j];
	double tv0[2], tv[2], qd0_at_q[3];
	for (int i = 0; i < 3; i++) {
		wMdv += w[i] * Mdv[i];
		dT += 0.5 * dv[i] * Mdv[i];
		qd0_at_q[i] = qd0[i];
	}
	m->energy(q, qd0_at_q, p, tv0);
	m->energy(q, qd, p, tv);
	double nw = sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
	double nm = sqrt(Mdv[0] * Mdv[0] + Mdv[1] * Mdv[1] + Mdv[2] * Mdv[2]);
	EXPECT(fabs(px) < 4e-16 && fabs(py) < 4e-16 && fabs(vx) < 1e-15 && fabs(vy) < 1e-15,
	       "off the loop: phi %.3g %.3g, Phi_q qd %.3g %.3g", px, py, vx, vy);
	EXPECT(dT > 1e-4 && fabs(wMdv) < 1e-14 * nw * nm &&
	       fabs(tv0[0] - tv[0] - dT) < 1e-14 * tv0[0],
	       "velocity change not M-orthogonal: w'M dv %.3g (|w| %.3g, |M dv| %.3g), T %.17g -> "
	       "%.17g, its own %.3g", wMdv, nw, nm, tv0[0], tv[0], dT);
	fprintf(stderr, "  four-bar projected: |phi| %.2g %.2g, |Phi_q qd| %.2g %.2g, w'M dv %.2g, "
	        "T drop - dv's T %.2g\n", fabs(px), fabs(py), fabs(vx), fabs(vy), wMdv,
	        tv0[0] - tv[0] - dT);
	rt_sim_free(&s);
}

/* The input hook of RtOptions reaches a constrained model's forces: the slider-crank driven by
 * a torque the hook computes follows the one given the same torque as its input, exactly (the
 * same arithmetic), with either integrator; and the simulation takes the constrained
 * right-hand side and, for CVODE, the integrator that projects itself. */
static int torque(void *ctx, double t, const double *x, double *u)
{
	(void)t;
	(void)x;
	u[0] = *(const double *)ctx;
	return 0;
}

static void test_input_hook(void)
{
	const RtModel *m = model("slider_crank");
	EXPECT(rt_cvode_proj_ops.projects && !rt_cvode_ops.projects && !rt_rk4_ops.projects,
	       "projects: cvode_proj %d, cvode %d, rk4 %d", rt_cvode_proj_ops.projects,
	       rt_cvode_ops.projects, rt_rk4_ops.projects);
	double tau = 0.7, given[1] = {0.7}, none[1] = {0};
	for (int i = 0; i < 2; i++) {
		RtOptions o = tight();
		if (i) {
			o.integrator = RT_RK4;
			o.step = 1e-3;
		} else if (!rt_have_cvode())
			continue;
		RtSim a, b;
		int ra = rt_sim_init(&a, m, RT_LAGRANGE, m->p_defaults, given, NULL, NULL, &o);
		o.input = torque;
		o.input_ctx = &tau;
		int rb = rt_sim_init(&b, m, RT_LAGRANGE, m->p_defaults, none, NULL, NULL, &o);
		EXPECT(!ra && !rb, "init: %s %s", a.error, b.error);
		EXPECT(b.rhs == rt_constrained_rhs && b.ops == (i ? &rt_rk4_ops : &rt_cvode_proj_ops),
		       "%s: not the constrained right-hand side and integrator", o.integrator ? "RK4"
		       : "CVODE");
		double d = 0, moved = 0;
		for (int k = 1; k <= 100 && !ra && !rb; k++) {
			advance(&a, k * 0.01);
			advance(&b, k * 0.01);
			for (int j = 0; j < a.n; j++)
				d = fmax(d, fabs(a.x[j] - b.x[j]));
			d = fmax(d, fabs(a.lambda[0] - b.lambda[0]));
			moved = fmax(moved, fabs(a.x[0] - m->q_init[0]));
		}
		EXPECT(d == 0 && moved > 0.01, "%s: the hook's torque differs from the given one by "
		       "%.3g (the crank moved %.3g)", i ? "RK4" : "CVODE", d, moved);
		rt_sim_free(&a);
		rt_sim_free(&b);
	}
}

int main(void)
{
	run("point-and-constraint-kinematics", test_kinematics);
	run("rod-pinned-as-hinged-and-pin-force", test_rod);
	run("fourbar-on-constraints-energy-freudenstein", test_fourbar);
	run("biped-free-foot-as-biped-and-ground-force", test_biped);
	run("constrained-methods-agree", test_methods);
	run("constrained-errors-projection-rk4", test_errors);
	run("constrained-projection-rounding-kinetic-metric", test_projection);
	run("constrained-input-hook", test_input_hook);
	return failures != 0;
}
