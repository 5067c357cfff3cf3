/*
 * event_check.c: the generated reset maps of both methods against closed forms derived here.
 *
 * Requires: the generated files of models/biped.model, models/rimless.model and
 * tests/models/bounce.model (both methods), built with this file; check.h.  Produces one case
 * per check (tests/run.sh's `cases`):
 * - the compass gait's heel strike: the angular momentum of the whole walker about the impact
 *   point and that of the trailing leg about the hip are conserved (Goswami et al. 1997).  The
 *   bodies' positions and velocities are written out here from the model's geometry; the two
 *   momenta after the strike are linear in the new velocities, whose 2x2 system is solved here
 *   and compared with the generated reset to 1e-12; the impulse is the change of the walker's
 *   linear momentum;
 * - the rimless wheel: theta_dot+ = cos(2 alpha0) theta_dot- for a point-mass hub, and
 *   (m l^2 cos(2 alpha0) + I)/(m l^2 + I) with an inertia I (the hub's angular momentum about
 *   the new foot), theta+ = theta - 2 alpha0;
 * - a ball bouncing on a tilted ground with restitution e: the normal velocity times -e, the
 *   tangential one kept, the impulse m (1 + e) |v_n| along the unit normal (the model gives a
 *   normal of length 2); a relabelling without impact; the guards and conditions.
 */
#include "biped_lagrange.h"
#include "biped_tmt.h"
#include "bounce_lagrange.h"
#include "bounce_tmt.h"
#include "rimless_lagrange.h"
#include "rimless_tmt.h"
#include "check.h"

#include <math.h>

typedef int (*ResetFn)(const double *, const double *, const double *, double *, double *,
                       double *);

/* ---- the compass gait ---- */

enum { L, MLEG, MHIP, G, GAMMA };
static const double bp[5] = {1.0, 5.0, 10.0, 9.81, 0.05};

/* The three bodies (stance leg, hip, swing leg) of the biped with its stance foot at the
 * origin: centres of mass r, velocities v, angular velocities w (0 for the hip). */
typedef struct {
	double r[3][2], v[3][2], w[3];
} Bodies;

static Bodies bodies(const double *q, const double *qd)
{
	double l = bp[L], gm = bp[GAMMA], a = q[0] + gm, b = q[1] - gm;
	Bodies s;
	s.r[0][0] = l / 2 * sin(a), s.r[0][1] = l / 2 * cos(a);
	s.v[0][0] = l / 2 * cos(a) * qd[0], s.v[0][1] = -l / 2 * sin(a) * qd[0];
	s.r[1][0] = l * sin(a), s.r[1][1] = l * cos(a);
	s.v[1][0] = l * cos(a) * qd[0], s.v[1][1] = -l * sin(a) * qd[0];
	s.r[2][0] = s.r[1][0] + l / 2 * sin(b), s.r[2][1] = s.r[1][1] - l / 2 * cos(b);
	s.v[2][0] = s.v[1][0] + l / 2 * cos(b) * qd[1];
	s.v[2][1] = s.v[1][1] + l / 2 * sin(b) * qd[1];
	/* the stance leg turns clockwise as alpha grows, the swing leg anticlockwise with beta */
	s.w[0] = -qd[0], s.w[1] = 0, s.w[2] = qd[1];
	return s;
}

static double cross(const double *r, const double *o, const double *v)
{
	return (r[0] - o[0]) * v[1] - (r[1] - o[1]) * v[0];
}

static const double mass[3] = {5.0, 10.0, 5.0};

/* The angular momentum about o of bodies from..to (inclusive). */
static double momentum(const Bodies *s, const double *o, int from, int to)
{
	double I = bp[MLEG] * bp[L] * bp[L] / 12, h = 0;
	for (int i = from; i <= to; i++)
		h += mass[i] * cross(s->r[i], o, s->v[i]) + (i == 1 ? 0 : I * s->w[i]);
	return h;
}

/* The two conserved momenta after the strike, for new velocities qdn at new coordinates qn
 * (the new stance foot at the origin): of the whole walker about the origin (the impact
 * point) and of the trailing leg, now the swing leg, about the hip. */
static void after(const double *qn, const double *qdn, double *h)
{
	Bodies s = bodies(qn, qdn);
	double o[2] = {0, 0};
	h[0] = momentum(&s, o, 0, 2);
	h[1] = momentum(&s, s.r[1], 2, 2);
}

static void compass_gait(ResetFn reset, const char *name)
{
	double worst = 0, worst_imp = 0;
	for (int k = 0; k < 6; k++) {
		double a = 0.12 + 0.05 * k;
		double q[2] = {a, a}, qd[2] = {-0.8 - 0.1 * k, 0.4 - 0.3 * k};
		double qn[2], qdn[2], imp[2];
		int st = reset(q, qd, bp, qn, qdn, imp);
		EXPECT(st == 0, "%s: reset returned %d", name, st);
		EXPECT(fabs(qn[0] + a) < 1e-15 && fabs(qn[1] + a) < 1e-15, "%s: q+ = %g, %g", name,
		       qn[0], qn[1]);
		/* before: about the toe, and the stance leg (the trailing one) about the hip */
		Bodies s = bodies(q, qd);
		double l = bp[L], toe[2] = {s.r[1][0] + l * sin(q[1] - bp[GAMMA]),
		                            s.r[1][1] - l * cos(q[1] - bp[GAMMA])};
		double h0[2] = {momentum(&s, toe, 0, 2), momentum(&s, s.r[1], 0, 0)};
		/* after: linear in the new velocities; the 2x2 system by Cramer's rule */
		double c0[2], c1[2], e0[2] = {1, 0}, e1[2] = {0, 1};
		after(qn, e0, c0);
		after(qn, e1, c1);
		double det = c0[0] * c1[1] - c1[0] * c0[1];
		double want[2] = {(h0[0] * c1[1] - c1[0] * h0[1]) / det,
		                  (c0[0] * h0[1] - h0[0] * c0[1]) / det};
		for (int i = 0; i < 2; i++) {
			double d = fabs(qdn[i] - want[i]);
			worst = d > worst ? d : worst;
			EXPECT(d < 1e-12, "%s: qd+[%d] = %.17g, the momenta say %.17g", name, i, qdn[i],
			       want[i]);
		}
		/* the impulse at the toe is the change of linear momentum (the world's velocities:
		 * after the strike the new stance foot, the toe, is at rest) */
		Bodies sn = bodies(qn, qdn);
		for (int c = 0; c < 2; c++) {
			double dp = 0;
			for (int i = 0; i < 3; i++)
				dp += mass[i] * (sn.v[i][c] - s.v[i][c]);
			double d = fabs(imp[c] - dp);
			worst_imp = d > worst_imp ? d : worst_imp;
			EXPECT(d < 1e-12, "%s: impulse[%d] = %.17g, the momentum says %.17g", name, c,
			       imp[c], dp);
		}
	}
	fprintf(stderr, "  %s heel strike: worst |qd+ - closed form| %.3g, impulse %.3g\n", name,
	        worst, worst_imp);
}

static void biped_lagrange(void)
{
	compass_gait(biped_lagrange_event_heelstrike, "lagrange");
}

static void biped_tmt(void)
{
	compass_gait(biped_tmt_event_heelstrike, "tmt");
}

/* The guard is the toe's height over l; the condition, the toe ahead of the stance foot along
 * the slope by more than l/50 (sin(alpha) + sin(beta) > 1/50, by hand), holds at a heel strike
 * (beta = alpha = 0.2: 2 sin(0.2) = 0.397) and not at the scuff (beta = -alpha, the toe at the
 * stance foot, whatever the sign of alpha), nor for a step of 2 sin(0.005) = 0.01 l; in place
 * (q_out = q) gives the same as separate buffers. */
static void biped_guard(void)
{
	double q[2] = {0.2, -0.3}, qd[2] = {0.5, 0.7}, p[5];
	for (int i = 0; i < 5; i++)
		p[i] = bp[i];
	double g = biped_lagrange_event_heelstrike_guard(q, p);
	EXPECT(fabs(g - (cos(0.2) - cos(0.3))) < 1e-15, "guard %.17g", g);
	static const double cases[][3] = {{0.2, 0.2, 1}, {0.2, -0.2, 0}, {-0.2, 0.2, 0},
	                                  {0.005, 0.005, 0}, {-0.2, -0.2, 0}, {0.3, 0.1, 1}};
	for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
		q[0] = cases[k][0];
		q[1] = cases[k][1];
		EXPECT(biped_tmt_event_heelstrike_enabled(q, qd, p) == (int)cases[k][2] &&
		       biped_lagrange_event_heelstrike_enabled(q, qd, p) == (int)cases[k][2],
		       "enabled at alpha = %g, beta = %g", q[0], q[1]);
	}
	double a[2] = {0.25, 0.25}, ad[2] = {-1, 0.3}, qn[2], qdn[2], imp[2], i2[2];
	biped_lagrange_event_heelstrike(a, ad, p, qn, qdn, imp);
	biped_lagrange_event_heelstrike(a, ad, p, a, ad, i2);
	EXPECT(a[0] == qn[0] && a[1] == qn[1] && ad[0] == qdn[0] && ad[1] == qdn[1],
	       "in place differs from separate buffers");
}

/* ---- the rimless wheel: p = m I l g gamma alpha0 ---- */

static void rimless_case(ResetFn reset, const char *name, double I)
{
	double worst = 0;
	for (int k = 3; k <= 8; k++) {
		double a0 = 3.14159265358979323846 / k, p[6] = {1.3, I, 0.9, 9.81, 0.08, a0};
		double q[1] = {a0}, qd[1] = {1.1 + 0.1 * k}, qn[1], qdn[1], imp[2];
		int st = reset(q, qd, p, qn, qdn, imp);
		EXPECT(st == 0, "%s: reset returned %d", name, st);
		double ml2 = p[0] * p[2] * p[2];
		double want = qd[0] * (ml2 * cos(2 * a0) + I) / (ml2 + I);
		double d = fabs(qdn[0] - want);
		worst = d > worst ? d : worst;
		EXPECT(d < 1e-12, "%s k=%d: theta_dot+ = %.17g, closed form %.17g", name, k, qdn[0], want);
		EXPECT(fabs(qn[0] + a0) < 1e-15, "%s k=%d: theta+ = %.17g, want %.17g", name, k, qn[0], -a0);
		double g = rimless_lagrange_event_step_guard(q, p);
		EXPECT(fabs(g) < 1e-15, "%s k=%d: guard at theta = alpha0 is %g", name, k, g);
	}
	fprintf(stderr, "  %s rimless wheel (I = %g): worst |theta_dot+ - closed form| %.3g\n", name, I,
	        worst);
}

static void rimless(void)
{
	rimless_case(rimless_lagrange_event_step, "lagrange", 0);
	rimless_case(rimless_tmt_event_step, "tmt", 0);
	rimless_case(rimless_lagrange_event_step, "lagrange", 0.4);
	rimless_case(rimless_tmt_event_step, "tmt", 0.4);
}

/* ---- the bounce: p = m g a e; the normal (sin a, cos a) given with length 2 ---- */

static void bounce_case(ResetFn reset, const char *name)
{
	double p[4] = {2, 9.81, 0.3, 0.5}, n[2] = {sin(0.3), cos(0.3)}, t[2] = {n[1], -n[0]};
	double q[2] = {0.4, -0.4 * n[0] / n[1]}, qd[2] = {1.5, -2.5}, qn[2], qdn[2], imp[1];
	int st = reset(q, qd, p, qn, qdn, imp);
	EXPECT(st == 0, "%s: reset returned %d", name, st);
	double vn = qd[0] * n[0] + qd[1] * n[1], vt = qd[0] * t[0] + qd[1] * t[1];
	double vn1 = qdn[0] * n[0] + qdn[1] * n[1], vt1 = qdn[0] * t[0] + qdn[1] * t[1];
	EXPECT(fabs(vn1 + 0.5 * vn) < 1e-14, "%s: v_n+ = %.17g, want %.17g", name, vn1, -0.5 * vn);
	EXPECT(fabs(vt1 - vt) < 1e-14, "%s: v_t+ = %.17g, want %.17g", name, vt1, vt);
	/* by hand: m (1 + e) |v_n| = 2 * 1.5 * |v_n| */
	EXPECT(fabs(imp[0] - 3.0 * fabs(vn)) < 1e-14, "%s: impulse %.17g, want %.17g", name, imp[0],
	       3.0 * fabs(vn));
	EXPECT(qn[0] == q[0] && qn[1] == q[1], "%s: the bounce moved the ball", name);
}

static void bounce(void)
{
	bounce_case(bounce_lagrange_event_bounce, "lagrange");
	bounce_case(bounce_tmt_event_bounce, "tmt");
	double p[4] = {2, 9.81, 0.3, 0.5}, q[2] = {1, 0.5}, qd[2] = {0.3, -0.2}, qn[2], qdn[2];
	EXPECT(bounce_lagrange_event_wrap(q, qd, p, qn, qdn, NULL) == 0, "wrap failed");
	EXPECT(qn[0] == -1 && qn[1] == 0.5 && qdn[0] == 0.3 && qdn[1] == -0.2,
	       "wrap: q+ = %g, %g, qd+ = %g, %g", qn[0], qn[1], qdn[0], qdn[1]);
	EXPECT(bounce_tmt_event_wrap_enabled(q, qd, p) == 1, "wrap enabled at py > 0");
	q[1] = -0.1;
	EXPECT(bounce_tmt_event_wrap_enabled(q, qd, p) == 0, "wrap enabled at py < 0");
	EXPECT(bounce_tmt_event_bounce_enabled(q, qd, p) == 1, "bounce has no condition");
	double g = bounce_lagrange_event_bounce_guard(q, p);
	EXPECT(fabs(g - (sin(0.3) - 0.1 * cos(0.3))) < 1e-15, "bounce guard %.17g", g);
}

/* A reset whose mass matrix is not positive definite returns nonzero and writes no NaN. */
static void singular(void)
{
	double p[4] = {0, 9.81, 0.3, 0.5}, q[2] = {0, 0}, qd[2] = {1, -1};
	double qn[2] = {7, 7}, qdn[2] = {7, 7}, imp[1];
	EXPECT(bounce_lagrange_event_bounce(q, qd, p, qn, qdn, imp) != 0, "m = 0 accepted");
	EXPECT(qn[0] == 7 && qdn[0] == 7, "outputs written on failure");
	double rp[6] = {0, 0, 1, 9.81, 0.08, 0.5}, rq[1] = {0.5}, rqd[1] = {1}, rn[1], rdn[1], ri[2];
	EXPECT(rimless_tmt_event_step(rq, rqd, rp, rn, rdn, ri) != 0, "massless wheel accepted");
}

int main(void)
{
	run("event-compass-gait-lagrange", biped_lagrange);
	run("event-compass-gait-tmt", biped_tmt);
	run("event-compass-gait-guard", biped_guard);
	run("event-rimless-wheel", rimless);
	run("event-bounce-restitution", bounce);
	run("event-singular-impact", singular);
	return failures != 0;
}
