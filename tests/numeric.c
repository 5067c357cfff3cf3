/*
 * numeric.c: the generated code of one model against an independent numeric derivation.
 *
 * Built once per model with -DMODEL=name and the model's two generated headers forced in with
 * -include.  The reference reads the model with the generator's reader, then evaluates the body
 * coordinates in hyper-dual arithmetic: exact first and second derivatives with no symbolic
 * differentiation and no canonical form.  From those, M = J' diag(m, m, I) J and
 * F = Q - dV/dq + J' (f - diag(m) * qd'H qd) at random states, compared with both generated
 * functions to 1e-10 relative to the largest entry.  One case of check.h,
 * independent-derivation-MODEL; the worst error goes to stderr.
 *
 * usage: numeric MODEL_FILE [POINTS]
 */
#include "../gen/eomgen.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define CAT3(a, b, c) a##b##c
#define XCAT3(a, b, c) CAT3(a, b, c)
#define STR(a) #a
#define XSTR(a) STR(a)
#define LAG_MASS XCAT3(MODEL, _lagrange, _mass)
#define LAG_FORCES XCAT3(MODEL, _lagrange, _forces)
#define TMT_MASS XCAT3(MODEL, _tmt, _mass)
#define TMT_FORCES XCAT3(MODEL, _tmt, _forces)
/* The time, first, for models whose forces take it. */
#if XCAT3(MODEL_UPPER, _FORCES_, TAKE_T)
#define TIME_ARG(t) (t),
#else
#define TIME_ARG(t)
#endif

/* a + b e1 + c e2 + d e1 e2, with e1^2 = e2^2 = 0 */
typedef struct {
	double a, b, c, d;
} HD;

static HD hd(double a)
{
	return (HD){a, 0, 0, 0};
}

static HD hadd(HD x, HD y)
{
	return (HD){x.a + y.a, x.b + y.b, x.c + y.c, x.d + y.d};
}

static HD hmul(HD x, HD y)
{
	return (HD){x.a * y.a, x.a * y.b + x.b * y.a, x.a * y.c + x.c * y.a,
	            x.a * y.d + x.b * y.c + x.c * y.b + x.d * y.a};
}

/* f(x) given f, f', f'' at x.a */
static HD happly(HD x, double f0, double f1, double f2)
{
	return (HD){f0, f1 * x.b, f1 * x.c, f1 * x.d + f2 * x.b * x.c};
}

static HD hpow(HD x, double n)
{
	return happly(x, pow(x.a, n), n * pow(x.a, n - 1), n * (n - 1) * pow(x.a, n - 2));
}

static HD hexp(HD x)
{
	double e = exp(x.a);
	return happly(x, e, e, e);
}

static HD hlog(HD x)
{
	return happly(x, log(x.a), 1 / x.a, -1 / (x.a * x.a));
}

static HD *val;
static unsigned *seen;
static unsigned stamp;
static HD *symval;

static HD heval(Node *e)
{
	if (seen[e->id] == stamp)
		return val[e->id];
	HD r = hd(0);
	switch (e->kind) {
	case EX_NUM:
		r = hd(rat_to_double(e->num));
		break;
	case EX_SYM:
		r = symval[e->op];
		break;
	case EX_ADD:
		for (int i = 0; i < e->nargs; i++)
			r = hadd(r, heval(e->args[i]));
		break;
	case EX_MUL:
		r = hd(1);
		for (int i = 0; i < e->nargs; i++)
			r = hmul(r, heval(e->args[i]));
		break;
	case EX_POW: {
		HD b = heval(e->args[0]);
		Node *x = e->args[1];
		if (x->kind == EX_NUM)
			r = hpow(b, rat_to_double(x->num));
		else
			r = hexp(hmul(heval(x), hlog(b)));
		break;
	}
	case EX_FN: {
		HD x = heval(e->args[0]);
		if (e->nargs == 2) {
			HD y = heval(e->args[1]);
			switch ((FnKind)e->op) {
			case FN_MIN: r = x.a <= y.a ? x : y; break;
			case FN_MAX: r = x.a >= y.a ? x : y; break;
			case FN_ATAN2: {
				/* atan2(x, y) = atan(x/y) + a constant where y != 0 */
				HD z = hmul(x, hpow(y, -1));
				double w = 1 / (1 + z.a * z.a);
				r = happly(z, atan2(x.a, y.a), w, -2 * z.a * w * w);
				break;
			}
			default: abort();
			}
			break;
		}
		double s = sin(x.a), c = cos(x.a), t = tan(x.a);
		switch ((FnKind)e->op) {
		case FN_SIN: r = happly(x, s, c, -s); break;
		case FN_COS: r = happly(x, c, -s, -c); break;
		case FN_TAN: r = happly(x, t, 1 + t * t, 2 * t * (1 + t * t)); break;
		case FN_EXP: r = hexp(x); break;
		case FN_LOG: r = hlog(x); break;
		case FN_SQRT: r = hpow(x, 0.5); break;
		case FN_ABS: r = happly(x, fabs(x.a), x.a > 0 ? 1 : -1, 0); break;
		case FN_SIGN: r = happly(x, x.a > 0 ? 1 : x.a < 0 ? -1 : 0, 0, 0); break;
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

static HD at(Node *e)
{
	stamp++;
	return heval(e);
}

#include "check.h"
#include "random.h"

typedef struct {
	Node *x, *mass, *f0, *f1;  /* coordinate, its mass entry, applied force (f0 + gravity part) */
	int grav;                  /* 0 none, 1 gx, 2 gy */
} Row;

static const char *model_file;
static int points = 100;

static void independent_derivation(void)
{
	Model *m = read_model(model_file, NULL, 0);
	int n = m->nq, ns = ex_nsyms();
	EXPECT(n == XCAT3(MODEL_UPPER, _, NQ), "the model has %d coordinates, the generated code %d",
	       n, XCAT3(MODEL_UPPER, _, NQ));
	if (n != XCAT3(MODEL_UPPER, _, NQ))
		return;
	Row *rows = calloc((size_t)(3 * m->nbodies), sizeof *rows);
	int nr = 0;
	for (int b = 0; b < m->nbodies; b++) {
		Body *bd = &m->bodies[b];
		rows[nr++] = (Row){bd->x, bd->mass, bd->fx, NULL, 1};
		rows[nr++] = (Row){bd->y, bd->mass, bd->fy, NULL, 2};
		if (bd->phi)
			rows[nr++] = (Row){bd->phi, bd->inertia, bd->tau, NULL, 0};
	}
	val = malloc(sizeof *val * (ex_count() + 1));
	seen = calloc(ex_count() + 1, sizeof *seen);
	symval = calloc((size_t)ns, sizeof *symval);
	double *q = calloc((size_t)n, sizeof *q), *qd = calloc((size_t)n, sizeof *qd);
	double *p = calloc((size_t)m->np + 1, sizeof *p), *u = calloc((size_t)m->nu + 1, sizeof *u);
	double *Mr = calloc((size_t)(n * n), sizeof *Mr), *Fr = calloc((size_t)n, sizeof *Fr);
	double *Ml = calloc((size_t)(n * n), sizeof *Ml), *Fl = calloc((size_t)n, sizeof *Fl);
	double *Mt = calloc((size_t)(n * n), sizeof *Mt), *Ft = calloc((size_t)n, sizeof *Ft);
	double *J = calloc((size_t)(nr * n), sizeof *J), *g = calloc((size_t)nr, sizeof *g);
	double worst = 0;
	for (int k = 0; k < points; k++) {
		for (int i = 0; i < n; i++) {
			q[i] = uniform(-1.5, 1.5);
			qd[i] = uniform(-2, 2);
		}
		for (int i = 0; i < m->np; i++)
			p[i] = uniform(0.5, 2);
		for (int i = 0; i < m->nu; i++)
			u[i] = uniform(-1, 1);
		double t = uniform(0, 10);
		for (int s = 0; s < ns; s++) {
			Symbol *sy = ex_sym_info(s);
			double v = sy->cls == SYM_Q ? q[sy->index] : sy->cls == SYM_QD ? qd[sy->index]
			         : sy->cls == SYM_P ? p[sy->index] : sy->cls == SYM_U ? u[sy->index]
			         : sy->cls == SYM_T ? t : EX_PI;
			symval[s] = hd(v);
		}
		/* Jacobian columns: seed e1 along q_j. */
		for (int j = 0; j < n; j++) {
			symval[m->q[j].sym].b = 1;
			for (int i = 0; i < nr; i++)
				J[i * n + j] = at(rows[i].x).b;
			Fr[j] = at(m->force[j]).a - at(m->potential).b;
			symval[m->q[j].sym].b = 0;
		}
		/* qd' H qd: seed both e1 and e2 along qd. */
		for (int j = 0; j < n; j++) {
			symval[m->q[j].sym].b = qd[j];
			symval[m->q[j].sym].c = qd[j];
		}
		for (int i = 0; i < nr; i++)
			g[i] = at(rows[i].x).d;
		for (int j = 0; j < n; j++)
			symval[m->q[j].sym].b = symval[m->q[j].sym].c = 0;
		double gx = at(m->gx).a, gy = at(m->gy).a;
		for (int j = 0; j < n; j++) {
			for (int l = 0; l < n; l++) {
				double s = 0;
				for (int i = 0; i < nr; i++)
					if (rows[i].mass)
						s += at(rows[i].mass).a * J[i * n + j] * J[i * n + l];
				Mr[j * n + l] = s;
			}
			for (int i = 0; i < nr; i++) {
				double mass = rows[i].mass ? at(rows[i].mass).a : 0;
				double f = rows[i].f0 ? at(rows[i].f0).a : 0;
				f += rows[i].grav == 1 ? mass * gx : rows[i].grav == 2 ? mass * gy : 0;
				Fr[j] += J[i * n + j] * (f - mass * g[i]);
			}
		}
		LAG_MASS(q, p, Ml);
		LAG_FORCES(TIME_ARG(t) q, qd, p, u, Fl);
		TMT_MASS(q, p, Mt);
		TMT_FORCES(TIME_ARG(t) q, qd, p, u, Ft);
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
	void *owned[] = {rows, val, seen, symval, q, qd, p, u, Mr, Fr, Ml, Fl, Mt, Ft, J, g};
	for (size_t i = 0; i < sizeof owned / sizeof *owned; i++)
		free(owned[i]);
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
	run("independent-derivation-" XSTR(MODEL), independent_derivation);
	engine_free();
	return failures != 0;
}
