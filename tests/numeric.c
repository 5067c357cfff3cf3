/*
 * numeric.c: the generated code of one model against an independent numeric derivation.
 *
 * Built once per model with -DMODEL=name, -DMODEL_UPPER=NAME and the model's two generated
 * headers forced in with -include; with -DWITH_FLOAT also the float objects of the model (every
 * function renamed f_NAME_..., as for float_check.c).  The reference reads the model with the
 * generator's reader and evaluates its expressions (body coordinates, masses, loads, forces, the
 * potential) in truncated polynomials in three nilpotent generators e1, e2, e3 (ei^2 = 0): exact
 * derivatives up to the third mixed one, with no symbolic differentiation, no canonical form and
 * no CSE.  From those, at random states:
 * - M = J' diag(m, m, I) J and F = Q - dV/dq + J' (f - diag(m) qd'H qd), against both methods'
 *   mass and forces to 1e-10 relative to the largest entry (independent-derivation-MODEL);
 * - R = M qdd - F = sum_i J_i' (m_i a_i - f_i) - Q + dV/dq, a_i the acceleration of body
 *   coordinate i (the e1 e2 part of x_i(q + qd (e1 + e2) + qdd e1 e2)), and its derivative along
 *   one of q_k, qd_k, u_k carried by e3: Rq, Rqd, Ru exactly to rounding, against both methods'
 *   NAME_METHOD_jacobians to 1e-10 and the float Jacobians (WITH_FLOAT) to FLOAT_BOUND, each
 *   relative to its matrix's scale: the largest, over the matrix, of an entry and of the sum of
 *   the magnitudes of the terms that make it (an entry that cancels to zero, as the Coriolis
 *   terms of one pendulum do, is then compared to the size of what cancelled); the reference's
 *   R itself against M qdd - F of the generated code (independent-jacobians-MODEL).
 * A 3-D model has no phi: its bodies' rotational rows come from R itself, evaluated in the same
 * numbers.  Jw, column j, from w~ = R' dR/dq_j; w and the convective angular acceleration from
 * w~ = R' Rdot and d/dt w~ = Rdot' Rdot + R' Rddot (the e1, e2 and e1 e2 parts of R along the
 * motion); then M = sum m Jv'Jv + Jw' I Jw and F = Q - dV/dq + sum Jv' (f - m a_c) +
 * Jw' (R' tau - I alpha_c - w x I w) (the Newton-Euler equations by virtual power), and
 * R = M qdd - F = sum Jv' (m a - f) + Jw' (I alpha + w x I w - R' tau) - Q + dV/dq with the
 * full accelerations, its derivatives along e3 as in the plane.
 * The states are random, floats so that the float code sees the same one; a model whose forces
 * take the time is checked at a random t too.  The worst errors go to stderr.
 *
 * usage: numeric MODEL_FILE [POINTS]
 */
#include "../gen/eomgen.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#define CAT3(a, b, c) a##b##c
#define XCAT3(a, b, c) CAT3(a, b, c)
#define STR(a) #a
#define XSTR(a) STR(a)
#define NQ XCAT3(MODEL_UPPER, _, NQ)
#define NU XCAT3(MODEL_UPPER, _, NU)
#define LAG(f) XCAT3(MODEL, _lagrange_, f)
#define TMT(f) XCAT3(MODEL, _tmt_, f)
/* The time, first, for models whose forces take it. */
#if XCAT3(MODEL_UPPER, _FORCES_, TAKE_T)
#define TIME_ARG(t) (t),
#define TIME_DECL(type) type,
#else
#define TIME_ARG(t)
#define TIME_DECL(type)
#endif

#include "check.h"
#include "random.h"

typedef void (*JacD)(TIME_DECL(double) const double *, const double *, const double *,
                     const double *, const double *, double *, double *, double *);
static const JacD jacs[2] = {LAG(jacobians), TMT(jacobians)};
static const char *const method_name[2] = {"lagrange", "tmt"};

#ifdef WITH_FLOAT
typedef void (*JacF)(TIME_DECL(float) const float *, const float *, const float *, const float *,
                     const float *, float *, float *, float *);
void XCAT3(f_, MODEL, _lagrange_jacobians)(TIME_DECL(float) const float *, const float *,
                                           const float *, const float *, const float *, float *,
                                           float *, float *);
void XCAT3(f_, MODEL, _tmt_jacobians)(TIME_DECL(float) const float *, const float *,
                                      const float *, const float *, const float *, float *,
                                      float *, float *);
static const JacF jacf[2] = {XCAT3(f_, MODEL, _lagrange_jacobians),
                             XCAT3(f_, MODEL, _tmt_jacobians)};
/* The float Jacobians against the reference, relative to each matrix's scale (below).  The
 * inputs are floats, so only the arithmetic rounds: an entry is a sum of products of a few
 * dozen roundings of FLT_EPSILON / 2 each, amplified where terms of the sum cancel (the terms'
 * size over the scale, up to about 10 in these models).  Measured over every model and test
 * model, both methods, 100 states: at most 2.5e-6 (21 FLT_EPSILON, slider's Rq), typically
 * 1e-7; the bound, 1e-5, leaves a factor 4. */
#define FLOAT_BOUND (84 * FLT_EPSILON)
#endif

/* sum of c[s] times the product of the generators in the bit set s (E1, E2, E3) */
enum { E1 = 1, E2 = 2, E3 = 4, NTD = 8 };
typedef struct {
	double c[NTD];
} TD;

static TD td(double a)
{
	TD r = {{0}};
	r.c[0] = a;
	return r;
}

static TD tadd(TD x, TD y)
{
	for (int s = 0; s < NTD; s++)
		x.c[s] += y.c[s];
	return x;
}

static TD tmul(TD x, TD y)
{
	TD r = {{0}};
	for (int s = 0; s < NTD; s++)
		for (int t = 0; t < NTD; t++)
			if (!(s & t))
				r.c[s | t] += x.c[s] * y.c[t];
	return r;
}

/* f(x) given f and its first three derivatives at x.c[0]: Taylor's series in the nilpotent
 * part n of x ends at n^3. */
static TD tapply(TD x, double f0, double f1, double f2, double f3)
{
	TD n = x, r = td(f0);
	n.c[0] = 0;
	TD n2 = tmul(n, n), n3 = tmul(n2, n);
	for (int s = 1; s < NTD; s++)
		r.c[s] = f1 * n.c[s] + f2 / 2 * n2.c[s] + f3 / 6 * n3.c[s];
	return r;
}

static TD tpow(TD x, double n)
{
	double a = x.c[0];
	return tapply(x, pow(a, n), n * pow(a, n - 1), n * (n - 1) * pow(a, n - 2),
	              n * (n - 1) * (n - 2) * pow(a, n - 3));
}

static TD texp(TD x)
{
	double e = exp(x.c[0]);
	return tapply(x, e, e, e, e);
}

static TD tlog(TD x)
{
	double a = x.c[0];
	return tapply(x, log(a), 1 / a, -1 / (a * a), 2 / (a * a * a));
}

static TD *val;
static unsigned *seen;
static unsigned stamp;
static TD *symval;

static TD heval(Node *e)
{
	if (seen[e->id] == stamp)
		return val[e->id];
	TD r = td(0);
	switch (e->kind) {
	case EX_NUM:
		r = td(rat_to_double(e->num));
		break;
	case EX_SYM:
		r = symval[e->op];
		break;
	case EX_ADD:
		for (int i = 0; i < e->nargs; i++)
			r = tadd(r, heval(e->args[i]));
		break;
	case EX_MUL:
		r = td(1);
		for (int i = 0; i < e->nargs; i++)
			r = tmul(r, heval(e->args[i]));
		break;
	case EX_POW: {
		TD b = heval(e->args[0]);
		Node *x = e->args[1];
		if (x->kind == EX_NUM)
			r = tpow(b, rat_to_double(x->num));
		else
			r = texp(tmul(heval(x), tlog(b)));
		break;
	}
	case EX_FN: {
		TD x = heval(e->args[0]);
		if (e->nargs == 2) {
			TD y = heval(e->args[1]);
			switch ((FnKind)e->op) {
			case FN_MIN: r = x.c[0] <= y.c[0] ? x : y; break;
			case FN_MAX: r = x.c[0] >= y.c[0] ? x : y; break;
			case FN_ATAN2: {
				/* atan2(x, y) = atan(x/y) + a constant where y != 0 */
				TD z = tmul(x, tpow(y, -1));
				double a = z.c[0], w = 1 / (1 + a * a);
				r = tapply(z, atan2(x.c[0], y.c[0]), w, -2 * a * w * w,
				           (6 * a * a - 2) * w * w * w);
				break;
			}
			default: abort();
			}
			break;
		}
		double a = x.c[0], s = sin(a), c = cos(a), t = tan(a), t1 = 1 + t * t;
		double sg = a > 0 ? 1 : a < 0 ? -1 : 0;
		switch ((FnKind)e->op) {
		case FN_SIN: r = tapply(x, s, c, -s, -c); break;
		case FN_COS: r = tapply(x, c, -s, -c, s); break;
		case FN_TAN: r = tapply(x, t, t1, 2 * t * t1, (2 + 6 * t * t) * t1); break;
		case FN_EXP: r = texp(x); break;
		case FN_LOG: r = tlog(x); break;
		case FN_SQRT: r = tpow(x, 0.5); break;
		case FN_ABS: r = tapply(x, fabs(a), sg, 0, 0); break;
		case FN_SIGN: r = tapply(x, sg, 0, 0, 0); break;
		case FN_MIN:
		case FN_MAX:
		case FN_ATAN2:
		case FN_COUNT: abort();
		}
		break;
	}
	}
	seen[e->id] = stamp;
	val[e->id] = r;
	return r;
}

/* A new evaluation: forget every value (the symbols' values changed). */
static void pass(void)
{
	stamp++;
}

/* A coordinate of a body, its mass entry and the load along it (gravity added for x and y). */
typedef struct {
	Node *x, *mass, *load;
	int grav;                  /* 0 none, 1 gx, 2 gy */
} Row;

static const char *model_file;
static int points = 100;
static Model *m;
static Row *rows;
static int nr;

/* ---- 3-D bodies ---- */

/* The e_s part of x and its derivative along e3 (s without E3), as a number of the e3 part only. */
static TD part(TD x, int s)
{
	TD r = td(x.c[s]);
	r.c[E3] = x.c[s | E3];
	return r;
}

/* Skew entries (W32, W13, W21) of A' B, 3 by 3 row-major. */
static void skew_of(const TD *A, const TD *B, TD *w)
{
	static const int ij[3][2] = {{2, 1}, {0, 2}, {1, 0}};
	for (int a = 0; a < 3; a++) {
		w[a] = td(0);
		for (int k = 0; k < 3; k++)
			w[a] = tadd(w[a], tmul(A[3 * k + ij[a][0]], B[3 * k + ij[a][1]]));
	}
}

/* The full product A' B, entry (i, j). */
static TD atb(const TD *A, const TD *B, int i, int j)
{
	TD r = td(0);
	for (int k = 0; k < 3; k++)
		r = tadd(r, tmul(A[3 * k + i], B[3 * k + j]));
	return r;
}

static TD tneg(TD x)
{
	for (int s = 0; s < NTD; s++)
		x.c[s] = -x.c[s];
	return x;
}

/* The inertia tensor of body b, row-major, from its six entries. */
static void inertia_of(const Body *bd, TD *I)
{
	static const int at[9] = {0, 3, 5, 3, 1, 4, 5, 4, 2};
	for (int k = 0; k < 9; k++)
		I[k] = part(heval(bd->I3[at[k]]), 0);
}

/* At the seeds set (e1, e2 along the motion; e3 along a variable or not at all), body b's
 * linear term m a - f - m g (world) and rotational term I alpha + w x I w - R' tau (body axes),
 * each with its e3 part: a and alpha with their e1 e2 parts (those of qdd, 0 when qdd is not
 * seeded, when they are the convective accelerations). */
static void body3_terms(const Body *bd, TD *lin, TD *rot)
{
	Node *pos[3] = {bd->x, bd->y, bd->z}, *f[3] = {bd->fx, bd->fy, bd->fz};
	Node *g[3] = {m->gx, m->gy, m->gz};
	TD ms = part(heval(bd->mass), 0);
	for (int c = 0; c < 3; c++) {
		TD a = part(heval(pos[c]), E1 | E2);
		TD fc = f[c] ? part(heval(f[c]), 0) : td(0);
		fc = tadd(fc, tmul(ms, part(heval(g[c]), 0)));
		lin[c] = tadd(tmul(ms, a), tneg(fc));
	}
	for (int a = 0; a < 3; a++)
		rot[a] = td(0);
	if (!bd->R[0])
		return;
	TD R[9], Rd[9], Rdd[9], w[3], al[3], I[9], Iw[3];
	for (int k = 0; k < 9; k++) {
		TD x = heval(bd->R[k]);
		R[k] = part(x, 0);
		Rd[k] = part(x, E1);
		Rdd[k] = part(x, E1 | E2);
	}
	skew_of(R, Rd, w);
	static const int ij[3][2] = {{2, 1}, {0, 2}, {1, 0}};
	for (int a = 0; a < 3; a++)
		al[a] = tadd(atb(Rd, Rd, ij[a][0], ij[a][1]), atb(R, Rdd, ij[a][0], ij[a][1]));
	if (bd->I3[0])
		inertia_of(bd, I);
	else
		for (int k = 0; k < 9; k++)
			I[k] = td(0);
	for (int a = 0; a < 3; a++) {
		Iw[a] = td(0);
		for (int c = 0; c < 3; c++)
			Iw[a] = tadd(Iw[a], tmul(I[3 * a + c], w[c]));
	}
	for (int a = 0; a < 3; a++) {
		int b1 = (a + 1) % 3, b2 = (a + 2) % 3;
		TD r = tadd(tmul(w[b1], Iw[b2]), tneg(tmul(w[b2], Iw[b1])));
		for (int c = 0; c < 3; c++)
			r = tadd(r, tmul(I[3 * a + c], al[c]));
		for (int k = 0; k < 3 && bd->tq[0]; k++)
			r = tadd(r, tneg(tmul(R[3 * k + a], part(heval(bd->tq[k]), 0))));
		rot[a] = r;
	}
}

/* With e1 along q_j (and e3 as set): body b's columns Jv (world) and Jw (body axes), each with
 * its e3 part. */
static void body3_columns(const Body *bd, TD *jv, TD *jw)
{
	Node *pos[3] = {bd->x, bd->y, bd->z};
	for (int c = 0; c < 3; c++)
		jv[c] = part(heval(pos[c]), E1);
	for (int a = 0; a < 3; a++)
		jw[a] = td(0);
	if (!bd->R[0])
		return;
	TD R[9], dR[9];
	for (int k = 0; k < 9; k++) {
		TD x = heval(bd->R[k]);
		R[k] = part(x, 0);
		dR[k] = part(x, E1);
	}
	skew_of(R, dR, jw);
}


/* Every symbol's value (no derivative parts) at the state. */
static void set_state(const double *q, const double *qd, const double *p, const double *u,
                      double t)
{
	for (int s = 0; s < ex_nsyms(); s++) {
		Symbol *sy = ex_sym_info(s);
		double v = sy->cls == SYM_Q ? q[sy->index] : sy->cls == SYM_QD ? qd[sy->index]
		         : sy->cls == SYM_P ? p[sy->index] : sy->cls == SYM_U ? u[sy->index]
		         : sy->cls == SYM_T ? t : sy->cls == SYM_PI ? EX_PI : 0;
		symval[s] = td(v);
	}
}

static void random_state(double *q, double *qd, double *qdd, double *p, double *u, double *t)
{
	/* floats, so that the float code sees the same state */
	for (int i = 0; i < m->nq; i++) {
		q[i] = (float)uniform(-1.5, 1.5);
		qd[i] = (float)uniform(-2, 2);
		qdd[i] = (float)uniform(-2, 2);
	}
	for (int i = 0; i < m->np; i++)
		p[i] = (float)uniform(0.5, 2);
	for (int i = 0; i < m->nu; i++)
		u[i] = (float)uniform(-1, 1);
	*t = (float)uniform(0, 10);
}

static void independent_derivation(void)
{
	int n = m->nq;
	double *q = calloc((size_t)n, sizeof *q), *qd = calloc((size_t)n, sizeof *qd);
	double *qdd = calloc((size_t)n, sizeof *qdd);
	double *p = calloc((size_t)m->np + 1, sizeof *p), *u = calloc((size_t)m->nu + 1, sizeof *u);
	double *Mr = calloc((size_t)(n * n), sizeof *Mr), *Fr = calloc((size_t)n, sizeof *Fr);
	double *Ml = calloc((size_t)(n * n), sizeof *Ml), *Fl = calloc((size_t)n, sizeof *Fl);
	double *Mt = calloc((size_t)(n * n), sizeof *Mt), *Ft = calloc((size_t)n, sizeof *Ft);
	double *J = calloc((size_t)(nr * n), sizeof *J), *g = calloc((size_t)nr, sizeof *g);
	double worst = 0, t;
	int nb = m->nbodies;
	TD *jv = calloc((size_t)(3 * nb * n + 1), sizeof *jv), *jw = calloc((size_t)(3 * nb * n + 1),
	                                                                    sizeof *jw);
	TD *lin = calloc((size_t)(3 * nb + 1), sizeof *lin), *rot = calloc((size_t)(3 * nb + 1),
	                                                                   sizeof *rot);
	for (int k = 0; k < points; k++) {
		random_state(q, qd, qdd, p, u, &t);
		set_state(q, qd, p, u, t);
		if (m->dim == 3) {
			/* columns with e1 along q_j; the convective terms with e1, e2 along qd */
			for (int j = 0; j < n; j++) {
				symval[m->q[j].sym].c[E1] = 1;
				pass();
				for (int b = 0; b < nb; b++)
					body3_columns(&m->bodies[b], &jv[(b * n + j) * 3], &jw[(b * n + j) * 3]);
				Fr[j] = heval(m->force[j]).c[0] - heval(m->potential).c[E1];
				symval[m->q[j].sym].c[E1] = 0;
			}
			for (int j = 0; j < n; j++)
				symval[m->q[j].sym].c[E1] = symval[m->q[j].sym].c[E2] = qd[j];
			pass();
			for (int b = 0; b < nb; b++)
				body3_terms(&m->bodies[b], &lin[3 * b], &rot[3 * b]);
			for (int j = 0; j < n; j++)
				symval[m->q[j].sym].c[E1] = symval[m->q[j].sym].c[E2] = 0;
			pass();
			for (int j = 0; j < n; j++) {
				for (int l = 0; l < n; l++) {
					double s = 0;
					for (int b = 0; b < nb; b++) {
						const Body *bd = &m->bodies[b];
						const TD *a = &jv[(b * n + j) * 3], *c = &jv[(b * n + l) * 3];
						double ms = heval(bd->mass).c[0];
						for (int r = 0; r < 3; r++)
							s += ms * a[r].c[0] * c[r].c[0];
						if (!bd->I3[0])
							continue;
						TD I[9];
						inertia_of(bd, I);
						const TD *wa = &jw[(b * n + j) * 3], *wc = &jw[(b * n + l) * 3];
						for (int r = 0; r < 3; r++)
							for (int cc = 0; cc < 3; cc++)
								s += wa[r].c[0] * I[3 * r + cc].c[0] * wc[cc].c[0];
					}
					Mr[j * n + l] = s;
				}
				for (int b = 0; b < nb; b++)
					for (int r = 0; r < 3; r++)
						Fr[j] -= jv[(b * n + j) * 3 + r].c[0] * lin[3 * b + r].c[0] +
						         jw[(b * n + j) * 3 + r].c[0] * rot[3 * b + r].c[0];
			}
		} else {
		/* Jacobian columns: seed e1 along q_j. */
		for (int j = 0; j < n; j++) {
			symval[m->q[j].sym].c[E1] = 1;
			pass();
			for (int i = 0; i < nr; i++)
				J[i * n + j] = heval(rows[i].x).c[E1];
			Fr[j] = heval(m->force[j]).c[0] - heval(m->potential).c[E1];
			symval[m->q[j].sym].c[E1] = 0;
		}
		/* qd' H qd: seed both e1 and e2 along qd. */
		for (int j = 0; j < n; j++)
			symval[m->q[j].sym].c[E1] = symval[m->q[j].sym].c[E2] = qd[j];
		pass();
		for (int i = 0; i < nr; i++)
			g[i] = heval(rows[i].x).c[E1 | E2];
		for (int j = 0; j < n; j++)
			symval[m->q[j].sym].c[E1] = symval[m->q[j].sym].c[E2] = 0;
		pass();
		double gx = heval(m->gx).c[0], gy = heval(m->gy).c[0];
		for (int j = 0; j < n; j++) {
			for (int l = 0; l < n; l++) {
				double s = 0;
				for (int i = 0; i < nr; i++)
					s += heval(rows[i].mass).c[0] * J[i * n + j] * J[i * n + l];
				Mr[j * n + l] = s;
			}
			for (int i = 0; i < nr; i++) {
				double mass = heval(rows[i].mass).c[0];
				double f = rows[i].load ? heval(rows[i].load).c[0] : 0;
				f += rows[i].grav == 1 ? mass * gx : rows[i].grav == 2 ? mass * gy : 0;
				Fr[j] += J[i * n + j] * (f - mass * g[i]);
			}
		}
		}
		LAG(mass)(q, p, Ml);
		LAG(forces)(TIME_ARG(t) q, qd, p, u, Fl);
		TMT(mass)(q, p, Mt);
		TMT(forces)(TIME_ARG(t) q, qd, p, u, Ft);
		double scale = 1e-300, err = 0;
		for (int i = 0; i < n * n; i++)
			scale = fmax(scale, fabs(Mr[i]));
		for (int i = 0; i < n * n; i++)
			err = fmax(err, fmax(fabs(Ml[i] - Mr[i]), fabs(Mt[i] - Mr[i])) / scale);
		double fscale = 1e-300, ferr = 0;
		for (int i = 0; i < n; i++)
			fscale = fmax(fscale, fabs(Fr[i]));
		for (int i = 0; i < n; i++)
			ferr = fmax(ferr, fmax(fabs(Fl[i] - Fr[i]), fabs(Ft[i] - Fr[i])) / fscale);
		err = fmax(err, ferr);
		worst = fmax(worst, err);
		EXPECT(err <= 1e-10, "%s at point %d: relative error %.3g", m->name, k, err);
		for (int i = 0; i < n && !(err <= 1e-10); i++)
			fprintf(stderr, "    F[%d]: reference %.17g lagrange %.17g tmt %.17g\n", i, Fr[i],
			        Fl[i], Ft[i]);
		if (!(err <= 1e-10))
			break;
	}
	fprintf(stderr, "  %s: %d random states, largest relative error %.2g (bound 1e-10)\n",
	        m->name, points, worst);
	void *owned[] = {q, qd, qdd, p, u, Mr, Fr, Ml, Fl, Mt, Ft, J, g, jv, jw, lin, rot};
	for (size_t i = 0; i < sizeof owned / sizeof *owned; i++)
		free(owned[i]);
}

/* The symbol of variable k of x = (q, qd, u). */
static int x_sym(int k)
{
	int n = m->nq;
	return k < n ? m->q[k].sym : k < 2 * n ? m->qd[k - n] : m->u[k - 2 * n].sym;
}

/* R = M qdd - F at the state set by set_state, and its derivatives along x = (q, qd, u) into
 * D: Rq, Rqd (n x n) and Ru (n x nu), row-major, one after the other.  R's value goes to r;
 * into A, in D's layout, the sum of the magnitudes of the terms that make each entry: the scale
 * of its rounding, which an entry that cancels to zero does not show. */
static void ref_jacobians(const double *qd, const double *qdd, double *r, double *D, double *A)
{
	int n = m->nq, nx = 2 * n + m->nu;
	/* the body coordinates' terms: m_i a_i - f_i and its derivative; J_ij, dJ_ij */
	double *w = calloc((size_t)nr, sizeof *w), *dw = calloc((size_t)nr, sizeof *dw);
	double *R = calloc((size_t)n, sizeof *R), *dR = calloc((size_t)n, sizeof *dR);
	double *aR = calloc((size_t)n, sizeof *aR);
	TD *lin = calloc((size_t)(3 * m->nbodies + 1), sizeof *lin);
	TD *rot = calloc((size_t)(3 * m->nbodies + 1), sizeof *rot);
	for (int k = 0; k < nx; k++) {
		symval[x_sym(k)].c[E3] = 1;
		/* q(s) = q + qd s + qdd s^2 / 2 with s = e1 + e2: the e1 e2 part of x_i is its
		 * acceleration; along qd_k, the seed qd itself moves with e3. */
		for (int j = 0; j < n; j++) {
			TD *v = &symval[m->q[j].sym];
			v->c[E1] = v->c[E2] = qd[j];
			v->c[E1 | E2] = qdd[j];
			v->c[E1 | E3] = v->c[E2 | E3] = k == n + j;
		}
		pass();
		TD gx = heval(m->gx), gy = heval(m->gy);
		for (int b = 0; b < m->nbodies && m->dim == 3; b++)
			body3_terms(&m->bodies[b], &lin[3 * b], &rot[3 * b]);
		for (int i = 0; i < nr; i++) {
			TD x = heval(rows[i].x), ms = heval(rows[i].mass);
			TD f = rows[i].load ? heval(rows[i].load) : td(0);
			TD gr = rows[i].grav == 1 ? gx : rows[i].grav == 2 ? gy : td(0);
			double a = x.c[E1 | E2], da = x.c[E1 | E2 | E3];
			double fv = f.c[0] + ms.c[0] * gr.c[0];
			double df = f.c[E3] + ms.c[E3] * gr.c[0] + ms.c[0] * gr.c[E3];
			w[i] = ms.c[0] * a - fv;
			dw[i] = ms.c[E3] * a + ms.c[0] * da - df;
		}
		for (int j = 0; j < n; j++) {
			TD Q = heval(m->force[j]);
			R[j] = -Q.c[0];
			dR[j] = -Q.c[E3];
			aR[j] = fabs(Q.c[E3]);
		}
		for (int j = 0; j < n; j++) {
			TD *v = &symval[m->q[j].sym];
			v->c[E1] = v->c[E2] = v->c[E1 | E2] = v->c[E1 | E3] = v->c[E2 | E3] = 0;
		}
		/* J_ij and dV/dq_j with e1 along q_j */
		for (int j = 0; j < n; j++) {
			symval[m->q[j].sym].c[E1] = 1;
			pass();
			TD V = heval(m->potential);
			R[j] += V.c[E1];
			dR[j] += V.c[E1 | E3];
			aR[j] += fabs(V.c[E1 | E3]);
			for (int i = 0; i < nr; i++) {
				TD x = heval(rows[i].x);
				R[j] += x.c[E1] * w[i];
				dR[j] += x.c[E1 | E3] * w[i] + x.c[E1] * dw[i];
				aR[j] += fabs(x.c[E1 | E3] * w[i]) + fabs(x.c[E1] * dw[i]);
			}
			for (int b = 0; b < m->nbodies && m->dim == 3; b++) {
				TD jv[3], jw[3];
				body3_columns(&m->bodies[b], jv, jw);
				for (int r = 0; r < 3; r++) {
					TD a = tmul(jv[r], lin[3 * b + r]), c = tmul(jw[r], rot[3 * b + r]);
					R[j] += a.c[0] + c.c[0];
					dR[j] += a.c[E3] + c.c[E3];
					aR[j] += fabs(jv[r].c[E3] * lin[3 * b + r].c[0]) +
					         fabs(jv[r].c[0] * lin[3 * b + r].c[E3]) +
					         fabs(jw[r].c[E3] * rot[3 * b + r].c[0]) +
					         fabs(jw[r].c[0] * rot[3 * b + r].c[E3]);
				}
			}
			symval[m->q[j].sym].c[E1] = 0;
		}
		symval[x_sym(k)].c[E3] = 0;
		for (int j = 0; j < n; j++) {
			int at = k < n ? j * n + k : k < 2 * n ? n * n + j * n + k - n
			       : 2 * n * n + j * m->nu + k - 2 * n;
			D[at] = dR[j];
			A[at] = aR[j];
		}
		if (k == 0)
			memcpy(r, R, sizeof *r * (size_t)n);
	}
	free(w), free(dw), free(R), free(dR), free(aR), free(lin), free(rot);
}

/* The largest error of got against ref (cnt values) relative to the largest entry of mag, the
 * magnitudes of the terms summed into ref (a matrix that vanishes is compared absolutely).  NaN
 * stays NaN. */
static double rel_err(const double *ref, const double *mag, const double *got, int cnt)
{
	double scale = 0, err = 0;
	for (int i = 0; i < cnt; i++)
		scale = fmax(scale, fmax(fabs(ref[i]), mag[i]));
	if (scale == 0)
		scale = 1;
	for (int i = 0; i < cnt; i++) {
		double e = fabs(got[i] - ref[i]) / scale;
		err = isnan(e) || e > err ? e : err;
	}
	return err;
}

static void independent_jacobians(void)
{
	int n = NQ, nu = NU;
	double q[NQ], qd[NQ], qdd[NQ], u[NU + 1], t, r[NQ], Ml[NQ * NQ], Fl[NQ];
	double *p = calloc((size_t)m->np + 1, sizeof *p);
	/* the reference, then each method's: Rq, Rqd, Ru one after the other */
	double ref[2 * NQ * NQ + NQ * NU + 1], mag[2 * NQ * NQ + NQ * NU + 1];
	double got[2 * NQ * NQ + NQ * NU + 1];
	int off[4] = {0, n * n, 2 * n * n, 2 * n * n + n * nu};
	double worst[2][3] = {{0}}, rworst = 0;
#ifdef WITH_FLOAT
	double fworst[2][3] = {{0}};
#endif
	static const char *const mat[3] = {"Rq", "Rqd", "Ru"};
	for (int pt = 0; pt < points; pt++) {
		random_state(q, qd, qdd, p, u, &t);
		set_state(q, qd, p, u, t);
		ref_jacobians(qd, qdd, r, ref, mag);
		/* the reference's R against M qdd - F from the generated mass and forces (already
		 * checked against the first case's reference): the acceleration form is right */
		LAG(mass)(q, p, Ml);
		LAG(forces)(TIME_ARG(t) q, qd, p, u, Fl);
		for (int i = 0; i < n; i++) {
			double s = -Fl[i];
			for (int j = 0; j < n; j++)
				s += Ml[i * n + j] * qdd[j];
			Fl[i] = s;
		}
		rworst = fmax(rworst, rel_err(r, r, Fl, n));
		for (int me = 0; me < 2; me++) {
			jacs[me](TIME_ARG(t) q, qd, qdd, p, u, got, got + off[1], got + off[2]);
			for (int a = 0; a < 3; a++) {
				double e = rel_err(ref + off[a], mag + off[a], got + off[a],
				                   off[a + 1] - off[a]);
				EXPECT(e <= 1e-10, "%s %s at state %d: relative error %.3g", method_name[me],
				       mat[a], pt, e);
				worst[me][a] = isnan(e) || e > worst[me][a] ? e : worst[me][a];
			}
#ifdef WITH_FLOAT
			float qf[NQ], qdf[NQ], qddf[NQ], pf[XCAT3(MODEL_UPPER, _, NP) + 1], uf[NU + 1];
			float gf[2 * NQ * NQ + NQ * NU + 1];
			for (int i = 0; i < n; i++)
				qf[i] = (float)q[i], qdf[i] = (float)qd[i], qddf[i] = (float)qdd[i];
			for (int i = 0; i < m->np; i++)
				pf[i] = (float)p[i];
			for (int i = 0; i < nu; i++)
				uf[i] = (float)u[i];
			jacf[me](TIME_ARG((float)t) qf, qdf, qddf, pf, uf, gf, gf + off[1], gf + off[2]);
			for (int i = 0; i < off[3]; i++)
				got[i] = gf[i];
			for (int a = 0; a < 3; a++) {
				double e = rel_err(ref + off[a], mag + off[a], got + off[a],
				                   off[a + 1] - off[a]);
				fworst[me][a] = isnan(e) || e > fworst[me][a] ? e : fworst[me][a];
			}
#endif
		}
	}
	EXPECT(rworst <= 1e-10, "the reference's R against M qdd - F: %.3g", rworst);
	for (int me = 0; me < 2; me++)
		fprintf(stderr, "  %s %s: Jacobians against the reference at %d states: Rq %.2g, "
		        "Rqd %.2g, Ru %.2g (bound 1e-10; R itself %.2g)\n", m->name, method_name[me],
		        points, worst[me][0], worst[me][1], worst[me][2], rworst);
#ifdef WITH_FLOAT
	for (int me = 0; me < 2; me++) {
		fprintf(stderr, "  %s %s: float Jacobians against the reference: Rq %.2g, Rqd %.2g, "
		        "Ru %.2g (bound %.2g)\n", m->name, method_name[me], fworst[me][0],
		        fworst[me][1], fworst[me][2], (double)FLOAT_BOUND);
		for (int a = 0; a < 3; a++)
			EXPECT(fworst[me][a] <= FLOAT_BOUND, "float %s %s: relative error %.3g",
			       method_name[me], mat[a], fworst[me][a]);
	}
#endif
	free(p);
}

int main(int argc, char **argv)
{
	if (argc < 2) {
		fprintf(stderr, "usage: numeric MODEL_FILE [POINTS]\n");
		return 2;
	}
	model_file = argv[1];
	if (argc > 2)
		points = atoi(argv[2]);
	ex_init();
	m = read_model(model_file, NULL, 0);
	if (m->nq != NQ || m->nu != NU) {
		fprintf(stderr, "  %s has %d coordinates and %d inputs, the generated code %d and %d\n",
		        model_file, m->nq, m->nu, NQ, NU);
		engine_free();
		return 1;
	}
	rows = calloc((size_t)(3 * m->nbodies), sizeof *rows);
	for (int b = 0; b < m->nbodies && m->dim == 2; b++) {
		Body *bd = &m->bodies[b];
		Node *mass = bd->mass ? bd->mass : ex_int(0);
		rows[nr++] = (Row){bd->x, mass, bd->fx, 1};
		rows[nr++] = (Row){bd->y, mass, bd->fy, 2};
		if (bd->phi)
			rows[nr++] = (Row){bd->phi, bd->inertia, bd->tau, 0};
	}
	val = malloc(sizeof *val * (ex_count() + 1));
	seen = calloc(ex_count() + 1, sizeof *seen);
	symval = calloc((size_t)ex_nsyms(), sizeof *symval);
	run("independent-derivation-" XSTR(MODEL), independent_derivation);
	run("independent-jacobians-" XSTR(MODEL), independent_jacobians);
	free(rows), free(val), free(seen), free(symval);
	engine_free();
	return failures != 0;
}
