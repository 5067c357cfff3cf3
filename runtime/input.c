/*
 * input.c: eomsim's --input NAME=EXPR and --input NAME=FILE.csv.
 *
 * Requires: input.h; the generator's engine (libeomgen.a): its expression reader, its DAG and
 *   its evaluator, so an input is written exactly as a model's force line is (without dot()).
 * Produces: inputs evaluated from t, q, qd and p at every right-hand side (rhs.c calls the hook
 *   before the forces), each replacing one input of the model.  A table is t,value rows (a first
 *   line that is not two numbers is a header), times strictly increasing, interpolated
 *   linearly; it must cover [0, t_end] or it is refused before the run; past its last row (which
 *   only CVODE's internal steps beyond t_end reach) it holds its last value, before its first
 *   row its first.
 * Breaks: the generator's engine is process-wide: one RtInputs at a time.
 */
#include "input.h"
#include "eomgen.h"

#include <errno.h>
#include <setjmp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
	int u;              /* the input it sets */
	Node *e;            /* an expression, or NULL for a table */
	double *t, *v;      /* the table's rows */
	int n;
} Input;

struct RtInputs {
	const RtModel *m;
	const double *p;
	Input *in;
	int n;
	int *sym;           /* symbols: q, then qd, then p */
	const char **names;
	int nsyms, tsym;
	double *vals;       /* by symbol */
	Eval ev;
	int ev_on;
};

RtInputs *rt_inputs_new(const RtModel *m, const double *p)
{
	RtInputs *r = calloc(1, sizeof *r);
	if (!r)
		return NULL;
	r->m = m;
	r->p = p;
	r->tsym = -1;
	return r;
}

void rt_inputs_free(RtInputs *r)
{
	if (!r)
		return;
	if (r->nsyms) {
		if (r->ev_on)
			eval_end(&r->ev);
		engine_free();
	}
	for (int i = 0; i < r->n; i++) {
		free(r->in[i].t);
		free(r->in[i].v);
	}
	free(r->in);
	free(r->sym);
	free(r->names);
	free(r->vals);
	free(r);
}

/* The engine and the model's names as symbols, at the first expression. */
static int start_engine(RtInputs *r)
{
	const RtModel *m = r->m;
	int n = 2 * m->nq + m->np;
	r->sym = calloc((size_t)n + 1, sizeof *r->sym);
	r->names = calloc((size_t)n + 1, sizeof *r->names);
	if (!r->sym || !r->names)
		return -1;
	engine_init();
	for (int i = 0; i < m->nq; i++) {
		Str dot = {0};
		str_printf(&dot, "%s_dot", m->q_names[i]);
		r->names[i] = m->q_names[i];
		r->sym[i] = ex_symbol(m->q_names[i], SYM_Q, i);
		r->names[m->nq + i] = dot.buf;
		r->sym[m->nq + i] = ex_symbol(dot.buf, SYM_QD, i);
	}
	for (int i = 0; i < m->np; i++) {
		r->names[2 * m->nq + i] = m->p_names[i];
		r->sym[2 * m->nq + i] = ex_symbol(m->p_names[i], SYM_P, i);
	}
	r->nsyms = n;
	return 0;
}

static Node *expression(RtInputs *r, const char *name, const char *text)
{
	if (!r->nsyms && start_engine(r))
		return NULL;
	jmp_buf jb;
	jmp_buf *saved = util_on_error;
	util_on_error = &jb;
	Node *e = NULL;
	Str what = {0};
	str_printf(&what, "--input %s", name);
	if (!setjmp(jb))
		e = read_expression(what.buf, text, r->names, r->sym, r->nsyms, &r->tsym);
	util_on_error = saved;
	return e;
}

static int is_csv(const char *s)
{
	size_t n = strlen(s);
	return n > 4 && !strcmp(s + n - 4, ".csv");
}

/* One number of a row, from s to the comma or the end of the line. */
static int field(const char **s, double *v)
{
	const char *b = *s;
	while (*b == ' ' || *b == '\t')
		b++;
	const char *e = b;
	while (*e && *e != ',' && *e != '\n' && *e != '\r')
		e++;
	const char *end = e;
	while (end > b && (end[-1] == ' ' || end[-1] == '\t'))
		end--;
	Number num;
	if (end == b || number_parse(b, (size_t)(end - b), NUMBER_SIGN, &num, NULL) != NUMBER_OK ||
	    !(num.value - num.value == 0))
		return -1;
	*v = num.value;
	*s = e;
	return 0;
}

static int table(Input *in, const char *name, const char *path, double t_end, char *err,
                 size_t errlen)
{
	FILE *f = fopen(path, "r");
	if (!f) {
		snprintf(err, errlen, "--input %s: cannot read '%s': %s", name, path, strerror(errno));
		return -1;
	}
	char line[4096];
	int cap = 0, lineno = 0;
	while (fgets(line, sizeof line, f)) {
		lineno++;
		const char *s = line;
		double t, v;
		int ok = !field(&s, &t) && *s == ',' && (s++, !field(&s, &v)) &&
		         (*s == 0 || *s == '\n' || *s == '\r');
		if (!ok) {
			int blank = strspn(line, " \t\r\n") == strlen(line);
			if (blank || (lineno == 1 && !in->n))
				continue;
			snprintf(err, errlen, "--input %s: %s:%d: expected a row 't,value' of two numbers",
			         name, path, lineno);
			fclose(f);
			return -1;
		}
		if (in->n && !(t > in->t[in->n - 1])) {
			snprintf(err, errlen, "--input %s: %s:%d: the times must increase (%g after %g)",
			         name, path, lineno, t, in->t[in->n - 1]);
			fclose(f);
			return -1;
		}
		if (in->n == cap) {
			cap = cap ? 2 * cap : 64;
			double *nt = realloc(in->t, sizeof *nt * (size_t)cap);
			if (nt)
				in->t = nt;
			double *nv = realloc(in->v, sizeof *nv * (size_t)cap);
			if (nv)
				in->v = nv;
			if (!nt || !nv) {
				snprintf(err, errlen, "out of memory");
				fclose(f);
				return -1;
			}
		}
		in->t[in->n] = t;
		in->v[in->n++] = v;
	}
	fclose(f);
	if (in->n < 2 || in->t[0] > 0 || in->t[in->n - 1] < t_end) {
		snprintf(err, errlen, "--input %s: the table %s must cover the run, t from 0 to %g, "
		         "in two rows or more (it has %d, from t = %g to %g)", name, path, t_end, in->n,
		         in->n ? in->t[0] : 0.0, in->n ? in->t[in->n - 1] : 0.0);
		return -1;
	}
	return 0;
}

int rt_inputs_add(RtInputs *r, const char *spec, double t_end, char *err, size_t errlen)
{
	const RtModel *m = r->m;
	err[0] = 0;
	const char *eq = strchr(spec, '=');
	if (!eq || eq == spec) {
		snprintf(err, errlen, "--input: expected NAME=EXPR or NAME=FILE.csv, not '%s'", spec);
		return -1;
	}
	int len = (int)(eq - spec), u = -1;
	for (int i = 0; i < m->nu && u < 0; i++)
		if ((int)strlen(m->u_names[i]) == len && !memcmp(m->u_names[i], spec, (size_t)len))
			u = i;
	if (u < 0) {
		snprintf(err, errlen, "--input: model '%s' has no input '%.*s'", m->name, len, spec);
		return -1;
	}
	for (int i = 0; i < r->n; i++)
		if (r->in[i].u == u) {
			snprintf(err, errlen, "--input: '%.*s' is given twice", len, spec);
			return -1;
		}
	Input *ni = realloc(r->in, sizeof *ni * (size_t)(r->n + 1));
	if (!ni) {
		snprintf(err, errlen, "out of memory");
		return -1;
	}
	r->in = ni;
	Input *in = &r->in[r->n++];
	memset(in, 0, sizeof *in);
	in->u = u;
	char name[64];
	snprintf(name, sizeof name, "%.*s", len, spec);
	if (is_csv(eq + 1))
		return table(in, name, eq + 1, t_end, err, errlen);
	in->e = expression(r, name, eq + 1);
	return in->e ? 0 : -1;
}

static double interpolate(const Input *in, double t)
{
	if (t <= in->t[0])
		return in->v[0];
	if (t >= in->t[in->n - 1])
		return in->v[in->n - 1];
	int lo = 0, hi = in->n - 1;
	while (hi - lo > 1) {
		int mid = (lo + hi) / 2;
		if (in->t[mid] <= t)
			lo = mid;
		else
			hi = mid;
	}
	double w = (t - in->t[lo]) / (in->t[hi] - in->t[lo]);
	return in->v[lo] + w * (in->v[hi] - in->v[lo]);
}

int rt_inputs_eval(void *inputs, double t, const double *x, double *u)
{
	RtInputs *r = inputs;
	const RtModel *m = r->m;
	if (r->nsyms) {
		if (!r->vals) {
			r->vals = calloc((size_t)ex_nsyms(), sizeof *r->vals);
			if (!r->vals)
				return -1;
			eval_begin(&r->ev, r->vals);
			r->ev_on = 1;
		}
		for (int i = 0; i < 2 * m->nq; i++)
			r->vals[r->sym[i]] = x[i];
		for (int i = 0; i < m->np; i++)
			r->vals[r->sym[2 * m->nq + i]] = r->p[i];
		if (r->tsym >= 0)
			r->vals[r->tsym] = t;
		r->ev.cur++;
	}
	for (int i = 0; i < r->n; i++)
		u[r->in[i].u] = r->in[i].e ? eval(&r->ev, r->in[i].e) : interpolate(&r->in[i], t);
	return 0;
}
