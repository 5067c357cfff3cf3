/*
 * unit.c: the expression engine on its own.
 *
 * Each test prints "ok NAME" or "not ok NAME" (with the reason on stderr); tests/run.sh counts
 * them.  Numeric properties are checked at random points: derivatives against central
 * differences, canonical forms against the expressions they came from.
 */
#include "../gen/eomgen.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "check.h"

/* ---- parsing expressions through a model ---- */

static Model *model;

/* Expressions in a, b, c (coordinates) and k, w (parameters); body i's x is expression i. */
static Node **parse(const char **exprs, int n)
{
	Str s = {0};
	str_puts(&s, "model t\ncoordinates a b c\nparameters k w\n");
	for (int i = 0; i < n; i++)
		str_printf(&s, "body e%d mass 1\n  x = %s\n  y = 0\n", i, exprs[i]);
	engine_init();
	model = read_model_text("unit", s.buf, s.len, NULL, 0);
	Node **out = arena_alloc(sizeof *out * (size_t)n);
	for (int i = 0; i < n; i++)
		out[i] = model->bodies[i].x;
	return out;
}

static Node *parse1(const char *e)
{
	return parse(&e, 1)[0];
}

#include "random.h"

/* A random point, with parameters and coordinates positive so that log and sqrt are defined. */
static void point(double *v)
{
	for (int s = 0; s < ex_nsyms(); s++)
		v[s] = uniform(0.3, 1.7);
}

static double value(Node *e, double *v)
{
	Eval ev;
	eval_begin(&ev, v);
	double r = eval(&ev, e);
	eval_end(&ev);
	return r;
}

static int close_to(double x, double y, double tol)
{
	return fabs(x - y) <= tol * fmax(1.0, fmax(fabs(x), fabs(y)));
}

/* ---- tests ---- */

static void test_rationals(void)
{
	Rat r;
	/* model numbers, exact (gen/number.c; tests/number_test.c has the grammar's cases) */
	static const struct { const char *text; int64_t num, den; } decimals[] = {
		{"0.05", 1, 20}, {"1e-3", 1, 1000}, {"2.50", 5, 2}, {"9.81", 981, 100}, {"1.5E+2", 150, 1},
	};
	for (size_t i = 0; i < sizeof decimals / sizeof *decimals; i++) {
		Number n;
		const char *t = decimals[i].text;
		EXPECT(number_parse(t, strlen(t), 0, &n, NULL) == NUMBER_OK && n.exact &&
		       n.num == decimals[i].num && n.den == decimals[i].den, "%s", t);
	}
	Number big;
	EXPECT(number_parse("123456789012345678901234", 24, 0, &big, NULL) == NUMBER_OK && !big.exact,
	       "24 digits do not fit a rational");
	EXPECT(number_parse("1e-30", 5, 0, &big, NULL) == NUMBER_OK && !big.exact,
	       "1e-30 does not fit a rational");
	Rat a = rat(1, 3), b = rat(1, 6);
	EXPECT(rat_is(rat_mul(rat_add(a, b), rat(2, 1)), 1), "(1/3 + 1/6)*2 == 1");
	EXPECT(rat_cmp(rat_sub(b, a), rat(-1, 6)) == 0, "1/6 - 1/3 == -1/6");
	r = rat_add(rat(INT64_MAX, 2), rat(INT64_MAX - 2, 2));
	EXPECT(r.num == INT64_MAX - 1 && r.den == 1,
	       "a sum whose intermediate overflows but whose value fits is exact");
	r = rat_pow(rat(-2, 3), -3);
	EXPECT(r.num == -27 && r.den == 8, "(-2/3)^-3 == -27/8, got %lld/%lld", (long long)r.num,
	       (long long)r.den);
}

static void test_hash_consing(void)
{
	Node **e = parse((const char *[]){"a + b", "b + a", "a*(b + c)", "(c + b)*a", "a + a", "2*a",
	                                  "a*a*a", "a^3", "-(-a)", "a"},
	                 10);
	EXPECT(e[0] == e[1], "a + b and b + a are one node");
	EXPECT(e[2] == e[3], "a*(b + c) and (c + b)*a are one node");
	EXPECT(e[4] == e[5], "a + a is 2*a");
	EXPECT(e[6] == e[7], "a*a*a is a^3");
	EXPECT(e[8] == e[9], "-(-a) is a");
	EXPECT(ex_add(e[0], ex_neg(e[0]))->kind == EX_NUM, "x - x folds to 0");
}

static const char *const exprs[] = {
	"sin(a*b) + cos(a)^3",
	"a^3/b - 2*b/a^2",
	"sqrt(a^2 + b^2)*c",
	"exp(a)*log(b) + tan(c)",
	"b^a",
	"sin(a + 2*b - k)*cos(a - b)^2*w",
	"(a + b)^5 - (a - k)^3/(1 + a^2)",
	"k*sin(a)*sin(b)*sin(c) + w*cos(a/2)^4",
	"sin(sin(a)*b) + a^(1/3)",
	"cos(a + pi/3)*sin(2*pi - b) + sin(a)^2*cos(c + pi)",
};
#define NEXPR ((int)(sizeof exprs / sizeof *exprs))

/* d, said to be d e / d var, against e's central differences at 20 random points. */
static void expect_derivative(Node *e, int var, Node *d, const char *text, const char *how)
{
	double v[64];
	for (int t = 0; t < 20; t++) {
		point(v);
		double h = 1e-5, x0 = v[var];
		v[var] = x0 + h;
		double fp = value(e, v);
		v[var] = x0 - h;
		double fm = value(e, v);
		v[var] = x0;
		double fd = (fp - fm) / (2 * h), an = value(d, v);
		EXPECT(close_to(an, fd, 1e-6), "%s d/d%s of '%s': %.12g, differences %.12g", how,
		       ex_sym_info(var)->name, text, an, fd);
	}
}

static void test_diff_vs_finite_differences(void)
{
	Node **e = parse((const char **)exprs, NEXPR);
	int vars[3] = {model->q[0].sym, model->q[1].sym, model->p[0].sym};
	for (int i = 0; i < NEXPR; i++)
		for (int k = 0; k < 3; k++)
			expect_derivative(e[i], vars[k], diff(e[i], vars[k]), exprs[i], "forward");
}

/* The reverse mode's gradient against central differences, every expression at once by the
 * symbols a, b and k: every function's partials (two-argument ones included) and sums and
 * products met by several paths. */
static void test_gradient_vs_finite_differences(void)
{
	enum { N = NEXPR + 2 };
	const char *all[N];
	for (int i = 0; i < NEXPR; i++)
		all[i] = exprs[i];
	all[NEXPR] = "atan2(a, b*k) + max(a, k*b) - min(b, 2*a)*abs(a - 2*b)";
	all[NEXPR + 1] = "(a*b + sin(a*b))*(a*b - k)^2 + (a*b)^a";
	Node **e = parse(all, N);
	int vars[3] = {model->q[0].sym, model->q[1].sym, model->p[0].sym};
	for (int i = 0; i < N; i++) {
		Node *g[3];
		diff_gradient(e[i], vars, 3, g);
		for (int k = 0; k < 3; k++)
			expect_derivative(e[i], vars[k], g[k], all[i], "reverse-mode");
	}
}

/* abs, sign, min, max, atan2: exact constant folding where the value is rational, and
 * derivatives and canonical forms against finite differences and values. */
static void test_functions_of_two_kinds(void)
{
	parse1("a + b + c + k + w");
	Node *qa = ex_sym(model->q[0].sym), *qb = ex_sym(model->q[1].sym);
	Node *c = ex_sym(model->q[2].sym), *k = ex_sym(model->p[0].sym);
	EXPECT(ex_fn(FN_ABS, ex_num(rat(-3, 2))) == ex_num(rat(3, 2)), "|-3/2| = 3/2 exactly");
	EXPECT(ex_fn(FN_SIGN, ex_num(rat(-2, 3))) == ex_int(-1) && ex_fn(FN_SIGN, ex_int(0)) ==
	       ex_int(0), "sign of constants");
	EXPECT(ex_fn2(FN_MIN, ex_num(rat(1, 3)), ex_num(rat(1, 2))) == ex_num(rat(1, 3)) &&
	       ex_fn2(FN_MAX, ex_num(rat(1, 3)), ex_num(rat(1, 2))) == ex_num(rat(1, 2)),
	       "min and max of rationals, exactly");
	EXPECT(ex_fn2(FN_ATAN2, ex_int(1), ex_int(2))->kind == EX_FN, "atan2(1, 2) is not folded");
	EXPECT(ex_fn2(FN_MIN, qa, qb) == ex_fn2(FN_MIN, qb, qa) && ex_fn2(FN_MAX, qa, qa) == qa,
	       "min and max are commutative, min(x, x) = x");
	EXPECT(ex_fn2(FN_ATAN2, qa, qb) != ex_fn2(FN_ATAN2, qb, qa), "atan2 is not commutative");
	Node *e[5] = {
		ex_mul(k, ex_fn(FN_ABS, ex_sub(qa, ex_mul(ex_int(2), qb)))),
		ex_fn2(FN_MIN, ex_mul(qa, qb), ex_fn(FN_SIN, c)),
		ex_fn2(FN_MAX, ex_fn(FN_COS, qa), ex_mul(k, qb)),
		ex_fn2(FN_ATAN2, ex_sub(qa, ex_num(rat(1, 1))), ex_sub(qb, ex_num(rat(1, 2)))),
		ex_mul(ex_fn(FN_SIGN, ex_sub(qa, qb)), ex_powi(qa, 2)),
	};
	int vars[3] = {model->q[0].sym, model->q[1].sym, model->q[2].sym};
	double v[64];
	for (int i = 0; i < 5; i++)
		for (int j = 0; j < 3; j++) {
			Node *d = diff(e[i], vars[j]), *cd = canon(d), *ce = canon(e[i]);
			for (int t = 0; t < 20; t++) {
				point(v);
				double h = 1e-6, x0 = v[vars[j]];
				v[vars[j]] = x0 + h;
				double fp = value(e[i], v);
				v[vars[j]] = x0 - h;
				double fm = value(e[i], v);
				v[vars[j]] = x0;
				double fd = (fp - fm) / (2 * h);
				/* a kink within h of the point is no test of the derivative */
				if (fabs(fp - value(e[i], v) - (value(e[i], v) - fm)) > 1e-6)
					continue;
				EXPECT(close_to(value(d, v), fd, 1e-6) && close_to(value(cd, v), fd, 1e-6),
				       "function %d, d/d%s: %.12g, canonical %.12g, differences %.12g", i,
				       ex_sym_info(vars[j])->name, value(d, v), value(cd, v), fd);
				EXPECT(close_to(value(ce, v), value(e[i], v), 1e-12),
				       "function %d: the canonical form keeps its value", i);
			}
		}
}

static void test_diff_time(void)
{
	Node *e = parse1("a^2*sin(b) + k*c");
	Node *dt = diff_time(e);
	double v[64];
	for (int t = 0; t < 20; t++) {
		point(v);
		double want = 0;
		for (int j = 0; j < 3; j++)
			want += value(diff(e, model->q[j].sym), v) * v[model->qd[j]];
		EXPECT(close_to(value(dt, v), want, 1e-12), "diff_time is sum_k de/dq_k qd_k");
	}
}

static void test_canon_preserves_value(void)
{
	Node **e = parse((const char **)exprs, NEXPR);
	double v[64];
	for (int i = 0; i < NEXPR; i++) {
		Node *c = canon(e[i]);
		EXPECT(canon(c) == c, "canonical form of '%s' is a fixed point", exprs[i]);
		for (int t = 0; t < 50; t++) {
			point(v);
			double x = value(e[i], v), y = value(c, v);
			EXPECT(close_to(x, y, 1e-11), "canon('%s') = %.15g, the expression %.15g", exprs[i], y,
			       x);
		}
	}
}

/* Pairs of equal trig polynomials written differently must reach the same form. */
static void test_canon_identities(void)
{
	static const char *const pairs[][2] = {
		{"sin(a)^2 + cos(a)^2", "1"},
		{"sin(a + b)", "sin(a)*cos(b) + cos(a)*sin(b)"},
		{"cos(2*a)", "cos(a)^2 - sin(a)^2"},
		{"sin(a)*cos(a)", "sin(2*a)/2"},
		{"sin(-a)", "-sin(a)"},
		{"cos(b - a)", "cos(a - b)"},
		{"cos(a + pi)", "-cos(a)"},
		{"sin(a + pi/2)", "cos(a)"},
		{"cos(a - 5*pi/2)", "sin(a)"},
		{"sin(a/2)^2", "(1 - cos(a))/2"},
		{"(a + b)^2", "a^2 + 2*a*b + b^2"},
		{"sin(a + b + k)", "sin(a)*cos(b + k) + cos(a)*sin(b + k)"},
		{"k*a/a", "k"},
		{"cos(a)^3", "(3*cos(a) + cos(3*a))/4"},
		{"0.5*k", "k/2"},
		{"sin(a - b)*cos(a + b)", "(sin(2*a) - sin(2*b))/2"},
	};
	int n = (int)(sizeof pairs / sizeof *pairs);
	const char **flat = malloc(sizeof *flat * (size_t)(2 * n));
	for (int i = 0; i < n; i++) {
		flat[2 * i] = pairs[i][0];
		flat[2 * i + 1] = pairs[i][1];
	}
	Node **e = parse(flat, 2 * n);
	for (int i = 0; i < n; i++)
		EXPECT(canon(e[2 * i]) == canon(e[2 * i + 1]), "'%s' and '%s' have one canonical form",
		       pairs[i][0], pairs[i][1]);
	/* and unequal ones must not */
	EXPECT(canon(e[2]) != canon(e[4]), "cos(2a) and sin(a)cos(a) differ");
	free(flat);
}

/* A random trig polynomial in the model's symbols: a few terms k * monomial * sin or cos of a
 * small integer combination of a, b, c and k, written as text so the reader builds it. */
static void random_poly(Str *s)
{
	static const char *const vars[] = {"a", "b", "c", "k", "w", "dot(a)"};
	int terms = 1 + (int)uniform(0, 3);
	for (int t = 0; t < terms; t++) {
		str_printf(s, "%s%d", t ? " + " : "", (int)uniform(-3, 4));
		int nf = (int)uniform(0, 3);
		for (int f = 0; f < nf; f++)
			str_printf(s, "*%s^%d", vars[(int)uniform(0, 5)], 1 + (int)uniform(0, 2));
		if (uniform(0, 1) < 0.7)
			str_printf(s, "*%s(%d*a + %d*b + %d*k + %d*pi/2)", uniform(0, 1) < 0.5 ? "sin" : "cos",
			           (int)uniform(-2, 3), (int)uniform(-2, 3), (int)uniform(-1, 2),
			           (int)uniform(-3, 4));
	}
}

/* Equal trig polynomials reached by different routes must be one node: distributivity,
 * the binomial square, and the angle sum of two random linear arguments. */
static void test_canon_unique_random(void)
{
	for (int round = 0; round < 60; round++) {
		Str A = {0}, B = {0}, C = {0};
		random_poly(&A);
		random_poly(&B);
		random_poly(&C);
		int i = (int)uniform(-2, 3), j = (int)uniform(-2, 3);
		Str e[8] = {{0}};
		str_printf(&e[0], "(%s)*((%s) + (%s))", A.buf, B.buf, C.buf);
		str_printf(&e[1], "(%s)*(%s) + (%s)*(%s)", A.buf, B.buf, A.buf, C.buf);
		str_printf(&e[2], "((%s) + (%s))^2", A.buf, B.buf);
		str_printf(&e[3], "(%s)^2 + 2*(%s)*(%s) + (%s)^2", A.buf, A.buf, B.buf, B.buf);
		str_printf(&e[4], "sin(%d*a + b - %d*c)*(%s)", i, j, C.buf);
		str_printf(&e[5], "(sin(%d*a)*cos(b - %d*c) + cos(%d*a)*sin(b - %d*c))*(%s)", i, j, i, j,
		           C.buf);
		str_printf(&e[6], "cos(%d*a - b)^2*(%s) - (%s)", i, A.buf, A.buf);
		str_printf(&e[7], "-sin(b - %d*a)^2*(%s)", i, A.buf);
		/* each pair goes into the loads of two bodies (dot() is allowed there), read together */
		for (int k = 0; k < 8; k += 2) {
			Str pair = {0};
			str_printf(&pair, "model t\ncoordinates a b c\nparameters k w\nbody e mass 1\n"
			           "  x = a\n  y = b\nbody f mass 1\n  x = b\n  y = a\n"
			           "load e %s, 0\nload f %s, 0\n", e[k].buf, e[k + 1].buf);
			engine_init();
			util_quiet = 1;
			Model *mp = read_model_text("unit", pair.buf, pair.len, NULL, 0);
			util_quiet = 0;
			EXPECT(canon(mp->bodies[0].fx) == canon(mp->bodies[1].fx),
			       "one canonical form for\n    %s\n    %s", e[k].buf, e[k + 1].buf);
		}
	}
}

/* identity.c: equal pairs agree modulo p, unequal ones are told apart, and expressions outside
 * its class are said to be so.  The equal pairs are the canonical form's identities and more
 * that its expansion would need many terms for: the orthogonality of a product of three
 * rotations, half angles, negative powers of parameters. */
static void test_identity(void)
{
	static const char *const same[][2] = {
		{"sin(a)^2 + cos(a)^2", "1"},
		{"sin(a + b)", "sin(a)*cos(b) + cos(a)*sin(b)"},
		{"cos(2*a)", "cos(a)^2 - sin(a)^2"},
		{"sin(a)*cos(a)", "sin(2*a)/2"},
		{"cos(b - a)", "cos(a - b)"},
		{"cos(a + pi)", "-cos(a)"},
		{"sin(a + pi/2)", "cos(a)"},
		{"cos(a - 5*pi/2)", "sin(a)"},
		{"sin(a/2)^2", "(1 - cos(a))/2"},
		{"sin(a/3)*(3 - 4*sin(a/3)^2)", "sin(a)"},
		{"sin(a + b/2 + k)", "sin(a)*cos(b/2 + k) + cos(a)*sin(b/2 + k)"},
		{"k*a/a", "k"},
		{"(a + k)^3/k^2", "a^3/k^2 + 3*a^2/k + 3*a + k"},
		{"cos(a)^3", "(3*cos(a) + cos(3*a))/4"},
		{"0.5*k", "k/2"},
		{"sin(a + pi/3)*cos(b) - cos(a + pi/3)*sin(b)", "sin(a - b + pi/3)"},
		/* column 1 of R = rotz(a) roty(b) rotx(c), dotted with itself and with column 2 */
		{"(cos(a)*cos(b))^2 + (sin(a)*cos(b))^2 + sin(b)^2", "1"},
		{"cos(a)*cos(b)*(cos(a)*sin(b)*sin(c) - sin(a)*cos(c)) + "
		 "sin(a)*cos(b)*(sin(a)*sin(b)*sin(c) + cos(a)*cos(c)) - sin(b)*cos(b)*sin(c)", "0"},
	};
	static const char *const other[][2] = {
		{"sin(a)^2", "cos(a)^2"},
		{"a", "sin(a)"},
		{"(a + b)^2", "a^2 + b^2"},
		{"sin(a/2)", "sin(a)/2"},
		{"cos(a + pi/3)", "cos(a)/2"},
		{"k*a", "w*a"},
		{"sin(a)*cos(b)", "sin(b)*cos(a)"},
		{"1/k", "1/w"},
	};
	static const char *const outside[] = {"sqrt(a)", "exp(a)", "1/(a + k)", "sin(a^2)", "a^(1/2)"};
	int ns = (int)(sizeof same / sizeof *same), no = (int)(sizeof other / sizeof *other);
	int nx = (int)(sizeof outside / sizeof *outside), n = 2 * (ns + no) + nx;
	const char **flat = malloc(sizeof *flat * (size_t)n);
	for (int i = 0; i < ns; i++) {
		flat[2 * i] = same[i][0];
		flat[2 * i + 1] = same[i][1];
	}
	for (int i = 0; i < no; i++) {
		flat[2 * (ns + i)] = other[i][0];
		flat[2 * (ns + i) + 1] = other[i][1];
	}
	for (int i = 0; i < nx; i++)
		flat[2 * (ns + no) + i] = outside[i];
	Node **e = parse(flat, n);
	int np = ns + no;
	Node **a = malloc(sizeof *a * (size_t)(np + nx)), **b = malloc(sizeof *b * (size_t)(np + nx));
	for (int i = 0; i < np; i++) {
		a[i] = e[2 * i];
		b[i] = e[2 * i + 1];
	}
	for (int i = 0; i < nx; i++)
		a[np + i] = b[np + i] = e[2 * np + i];
	signed char *v = malloc((size_t)(np + nx));
	double chance = ident_compare(a, b, np + nx, v);
	for (int i = 0; i < ns; i++)
		EXPECT(v[i] == 1, "'%s' and '%s' agree modulo p (verdict %d)", same[i][0], same[i][1], v[i]);
	for (int i = 0; i < no; i++)
		EXPECT(v[ns + i] == 0, "'%s' and '%s' differ modulo p (verdict %d)", other[i][0],
		       other[i][1], v[ns + i]);
	for (int i = 0; i < nx; i++)
		EXPECT(v[np + i] == -1, "'%s' is outside the class (verdict %d)", outside[i], v[np + i]);
	EXPECT(chance > 0 && chance < 1e-30, "the chance of a wrong agreement is small (%g)", chance);
	free(v);
	free(a);
	free(b);
	free(flat);
}

static Eom eom_of(Node **cells, int n, const char *method)
{
	Eom e = {method, n, arena_alloc(sizeof(Node *) * (size_t)(n * n)),
	         arena_alloc(sizeof(Node *) * (size_t)n), 0};
	for (int i = 0; i < n * n; i++)
		e.M[i] = cells[i];
	for (int i = 0; i < n; i++)
		e.F[i] = cells[n * n + i];
	return e;
}

static void test_check_detects(void)
{
	/* model t has 3 coordinates: 9 cells of M and 3 of F */
	Node **e = parse((const char *[]){"sin(a)^2", "1 - cos(a)^2", "sin(a)", "sqrt(a)^2", "a",
	                                  "sqrt(a)^2 + b"},
	                 6);
	Node *same[12], *other[12], *atoms[12], *atoms_bad[12];
	for (int i = 0; i < 12; i++)
		same[i] = other[i] = atoms[i] = atoms_bad[i] = ex_int(i);
	same[0] = e[0];
	other[0] = e[1];        /* equal: sin^2 = 1 - cos^2 */
	Eom a = eom_of(same, 3, "one"), b = eom_of(other, 3, "two");
	Eom ca = eom_of(same, 3, "one"), cb = eom_of(other, 3, "two");
	eom_canon(&ca);
	eom_canon(&cb);
	EXPECT(check_eoms(&a, &b, &ca, &cb).differ == 0, "equal cells agree");
	other[11] = e[2];       /* F[c] differs */
	b = eom_of(other, 3, "two");
	cb = eom_of(other, 3, "two");
	eom_canon(&cb);
	EXPECT(check_eoms(&a, &b, &ca, &cb).differ == 1, "one differing cell is found");
	atoms[4] = e[3];
	atoms_bad[4] = e[4];    /* sqrt(a)^2 and a: equal, decided numerically */
	a = eom_of(atoms, 3, "one");
	b = eom_of(atoms_bad, 3, "two");
	ca = eom_of(atoms, 3, "one");
	cb = eom_of(atoms_bad, 3, "two");
	eom_canon(&ca);
	eom_canon(&cb);
	EXPECT(ca.M[4] != cb.M[4], "sqrt(a)^2 and a keep different forms");
	EXPECT(check_eoms(&a, &b, &ca, &cb).differ == 0, "the numeric fallback decides them");
	atoms_bad[4] = e[5];    /* sqrt(a)^2 + b is not a */
	b = eom_of(atoms_bad, 3, "two");
	cb = eom_of(atoms_bad, 3, "two");
	eom_canon(&cb);
	EXPECT(check_eoms(&a, &b, &ca, &cb).differ == 1, "the numeric fallback finds a difference");
}

/* The scratch arena: zeroed memory, growth in place for the newest block, copies otherwise, and
 * release back to a mark, across chunk boundaries. */
static void test_scratch(void)
{
	size_t m0 = scratch_mark();
	unsigned char *a = scratch_alloc(100);
	int zero = 1;
	for (int i = 0; i < 100; i++)
		zero &= a[i] == 0;
	EXPECT(zero, "scratch_alloc returns zeroed memory");
	memset(a, 7, 100);
	unsigned char *g = scratch_grow(a, 100, 300);
	EXPECT(g == a, "the newest block grows in place");
	EXPECT(g[99] == 7 && g[100] == 0 && g[299] == 0, "growth keeps the old bytes, zeroes the new");
	memset(g, 7, 300);
	size_t m1 = scratch_mark();
	unsigned char *b = scratch_alloc(3u << 20);    /* a chunk of its own */
	b[0] = 1;
	unsigned char *c = scratch_grow(g, 300, 600);
	EXPECT(c != g && c[0] == 7 && c[299] == 7 && c[599] == 0, "an older block is copied");
	scratch_release(m1);
	EXPECT(scratch_mark() == m1, "release returns to the mark (%zu, want %zu)", scratch_mark(), m1);
	unsigned char *d = scratch_alloc(16);
	EXPECT(d[0] == 0, "memory reused after a release is zeroed again");
	scratch_release(m0);
	EXPECT(scratch_mark() == m0, "release to the first mark");
}

/* The binary operations of the DAG under roots: each node once, a sum or product of n
 * arguments n - 1 of them. */
static int dag_ops(Node **roots, int n)
{
	int ops = 0, cap = 1024, sp = 0, nseen = 0;
	Node **stack = malloc(sizeof *stack * (size_t)cap), **seen = malloc(sizeof *seen * 4096);
	for (int i = 0; i < n; i++)
		stack[sp++] = roots[i];
	while (sp) {
		Node *e = stack[--sp];
		int old = 0;
		for (int k = 0; k < nseen && !old; k++)
			old = seen[k] == e;
		if (old || nseen == 4096)
			continue;
		seen[nseen++] = e;
		if (e->kind == EX_ADD || e->kind == EX_MUL)
			ops += e->nargs - 1;
		for (int k = 0; k < e->nargs && sp < cap; k++)
			stack[sp++] = e->args[k];
	}
	free(stack);
	free(seen);
	return ops;
}

/* common.c: the rewritten roots keep their values, and the arguments two products or sums
 * share are computed once: a b c k, a b c w and a b sin(c) take 8 multiplications as written,
 * 5 with t = a b and u = t c shared (by hand). */
static void test_common_args(void)
{
	static const char *three[] = {"a*b*c*k", "a*b*c*w", "a*b*sin(c)"};
	Node **e = parse(three, 3), *r[3];
	memcpy(r, e, sizeof r);
	int before = dag_ops(r, 3);
	common_args(r, 3);
	int after = dag_ops(r, 3);
	EXPECT(before == 8 && after == 5, "multiplications %d -> %d, want 8 -> 5", before, after);
	double v[64];
	for (int t = 0; t < 20; t++) {
		point(v);
		for (int i = 0; i < 3; i++)
			EXPECT(close_to(value(e[i], v), value(r[i], v), 1e-14), "'%s' keeps its value",
			       three[i]);
	}
	/* the canonical forms of the whole list at once, sums and products nested */
	Node **x = parse((const char **)exprs, NEXPR), *c[NEXPR];
	for (int i = 0; i < NEXPR; i++)
		c[i] = canon(x[i]);
	Node *w[NEXPR];
	memcpy(w, c, sizeof w);
	common_args(w, NEXPR);
	EXPECT(dag_ops(w, NEXPR) <= dag_ops(c, NEXPR), "no more operations than before (%d, %d)",
	       dag_ops(w, NEXPR), dag_ops(c, NEXPR));
	for (int t = 0; t < 20; t++) {
		point(v);
		for (int i = 0; i < NEXPR; i++)
			EXPECT(close_to(value(c[i], v), value(w[i], v), 1e-12), "'%s' keeps its value",
			       exprs[i]);
	}
}

int main(void)
{
	run("scratch-arena", test_scratch);
	run("rationals", test_rationals);
	run("hash-consing", test_hash_consing);
	run("derivatives-vs-finite-differences", test_diff_vs_finite_differences);
	run("diff-time", test_diff_time);
	run("gradient-vs-finite-differences", test_gradient_vs_finite_differences);
	run("functions-of-two-kinds", test_functions_of_two_kinds);
	run("canonical-form-keeps-value", test_canon_preserves_value);
	run("canonical-form-identities", test_canon_identities);
	run("canonical-form-unique-random", test_canon_unique_random);
	run("check-detects-differences", test_check_detects);
	run("identity-modulo-a-prime", test_identity);
	run("common-arguments", test_common_args);
	engine_free();
	return failures != 0;
}
