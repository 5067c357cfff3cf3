/*
 * input.c: eomsim's --input NAME=EXPR and --input NAME=FILE.csv.
 *
 * Requires: input.h; the generator's engine (libeomgen.a): its expression reader, its DAG and
 *   its evaluator, so an input is written exactly as a model's force line is (without dot()).
 * Produces: inputs evaluated from t, q, qd and p at every right-hand side (rhs.c calls the hook
 *   before the forces), each replacing one input of the model.  A table is a regular file or a
 *   pipe of at most RT_INPUT_TABLE_MAX bytes, read whole (lines of any length), of t,value rows:
 *   a first line with a field that is not a number is a header, blank lines are skipped, every
 *   other line is two finite decimal numbers (a NUL byte, nan, inf, a third field: an error at
 *   FILE:LINE); times strictly increasing, interpolated linearly; it must cover [0, t_end] or it
 *   is refused before the run; past its last row (which only CVODE's internal steps beyond t_end
 *   reach) it holds its last value, before its first row its first.
 * Breaks: the generator's engine is process-wide: one RtInputs at a time.
 */
#include "input.h"
#include "eomgen.h"

#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <setjmp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#define SHOW_FIELD 40       /* characters of a field quoted in a message */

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

/* What a file that is not a table's is, or NULL for a regular file or a pipe (a FIFO). */
static const char *not_table(const struct stat *st)
{
	mode_t m = st->st_mode;
	return S_ISREG(m) || S_ISFIFO(m) ? NULL
	       : S_ISDIR(m) ? "a folder"
	       : S_ISCHR(m) ? "a character device"
	       : S_ISBLK(m) ? "a block device"
	       : S_ISSOCK(m) ? "a socket" : "not a file";
}

/* The table's file: a regular file or a pipe, nothing whose reading might never end (/dev/zero)
 * or whose opening might wait (a terminal).  The path is looked at before it is opened, so that
 * no device is opened at all (a FIFO's opening waits for its writer, as it should), and what was
 * opened is checked again (fstat), so that a file swapped in between is refused too. */
static int open_table(const char *name, const char *path, char *err, size_t errlen)
{
	struct stat st;
	int fd = -1;
	if (stat(path, &st) || (!not_table(&st) && ((fd = open(path, O_RDONLY | O_NOCTTY)) < 0 ||
	                                            fstat(fd, &st)))) {
		snprintf(err, errlen, "--input %s: cannot read '%s': %s", name, path, strerror(errno));
		if (fd >= 0)
			close(fd);
		return -1;
	}
	const char *kind = not_table(&st);
	if (kind) {
		snprintf(err, errlen, "--input %s: '%s' is %s: a table is read from a regular file or "
		         "a pipe", name, path, kind);
		if (fd >= 0)
			close(fd);
		return -1;
	}
	if (S_ISREG(st.st_mode) && st.st_size > RT_INPUT_TABLE_MAX) {
		snprintf(err, errlen, "--input %s: '%s' has %lld bytes, more than a table's limit of "
		         "%d MiB", name, path, (long long)st.st_size, RT_INPUT_TABLE_MAX >> 20);
		close(fd);
		return -1;
	}
	return fd;
}

/* The whole file in *buf (NUL-terminated, for strtod's sake at a field's end), at most
 * RT_INPUT_TABLE_MAX bytes: lines of any length, and no reading without end. */
static int slurp(int fd, const char *name, const char *path, char **buf, size_t *len, char *err,
                 size_t errlen)
{
	size_t cap = 65536, n = 0;
	char *b = malloc(cap);
	for (;;) {
		if (!b) {
			snprintf(err, errlen, "out of memory");
			return -1;
		}
		if (n + 1 == cap) {
			cap *= 2;
			char *nb = realloc(b, cap);
			if (!nb)
				free(b);
			b = nb;
			continue;
		}
		ssize_t got = read(fd, b + n, cap - 1 - n);
		if (got < 0 && errno == EINTR)
			continue;
		if (got < 0) {
			snprintf(err, errlen, "--input %s: cannot read '%s': %s", name, path, strerror(errno));
			free(b);
			return -1;
		}
		if (got == 0)
			break;
		n += (size_t)got;
		if (n > RT_INPUT_TABLE_MAX) {
			snprintf(err, errlen, "--input %s: '%s' has more than a table's limit of %d MiB",
			         name, path, RT_INPUT_TABLE_MAX >> 20);
			free(b);
			return -1;
		}
	}
	b[n] = 0;
	*buf = b;
	*len = n;
	return 0;
}

typedef enum { F_NUMBER, F_NOT_FINITE, F_NOT_DECIMAL, F_TEXT } FieldKind;

/* One field of a row, *b .. *e, made to exclude its blanks.  A number is what strtod reads
 * whole (nan, inf and hexadecimal included, so that a first row of them is data, not a
 * header); a value is one of those that is decimal (number.h, as --set reads) and finite. */
static FieldKind field(char **b, char **e, double *v)
{
	while (*b < *e && (**b == ' ' || **b == '\t'))
		(*b)++;
	while (*e > *b && ((*e)[-1] == ' ' || (*e)[-1] == '\t'))
		(*e)--;
	if (*b == *e)
		return F_TEXT;
	Number num;
	if (number_parse(*b, (size_t)(*e - *b), NUMBER_SIGN, &num, NULL) == NUMBER_OK) {
		*v = num.value;
		return isfinite(num.value) ? F_NUMBER : F_NOT_FINITE;
	}
	char c = **e, *stop;
	**e = 0;
	double d = strtod(*b, &stop);
	**e = c;
	if (stop != *e)
		return F_TEXT;
	return isfinite(d) ? F_NOT_DECIMAL : F_NOT_FINITE;
}

/* One line, b .. e without its newline: 1 for a row (t, v), 0 for a blank line or the header
 * (a first line with a field that is not a number), -1 with the message in err. */
static int row(char *b, char *e, int lineno, const char *name, const char *path, double *t,
               double *v, char *err, size_t errlen)
{
	if (e > b && e[-1] == '\r')
		e--;
	if (memchr(b, 0, (size_t)(e - b))) {
		snprintf(err, errlen, "--input %s: %s:%d: a NUL byte: a table is text", name, path, lineno);
		return -1;
	}
	if (strspn(b, " \t\r") >= (size_t)(e - b))
		return 0;
	char *fb[2], *fe[2];
	FieldKind k[2];
	double x[2];
	int fields = 0, text = 0;
	for (char *s = b;; fields++) {
		char *c = memchr(s, ',', (size_t)(e - s)), *fs = s, *fend = c ? c : e;
		double d = 0;
		FieldKind fk = field(&fs, &fend, &d);
		text |= fk == F_TEXT;
		if (fields < 2) {
			fb[fields] = fs;
			fe[fields] = fend;
			k[fields] = fk;
			x[fields] = d;
		}
		if (!c)
			break;
		s = c + 1;
	}
	fields++;
	if (lineno == 1 && text)
		return 0;
	if (fields != 2 || text) {
		snprintf(err, errlen, "--input %s: %s:%d: expected a row 't,value' of two numbers",
		         name, path, lineno);
		return -1;
	}
	for (int i = 0; i < 2; i++)
		if (k[i] != F_NUMBER) {
			int len = (int)(fe[i] - fb[i]);
			snprintf(err, errlen, "--input %s: %s:%d: the %s '%.*s%s' is not %s", name, path,
			         lineno, i ? "value" : "time", len > SHOW_FIELD ? SHOW_FIELD : len, fb[i],
			         len > SHOW_FIELD ? "..." : "",
			         k[i] == F_NOT_FINITE ? "a finite number" : "a decimal number");
			return -1;
		}
	*t = x[0];
	*v = x[1];
	return 1;
}

static int table(Input *in, const char *name, const char *path, double t_end, char *err,
                 size_t errlen)
{
	int fd = open_table(name, path, err, errlen);
	if (fd < 0)
		return -1;
	char *buf;
	size_t len;
	int st = slurp(fd, name, path, &buf, &len, err, errlen);
	close(fd);
	if (st)
		return -1;
	char *b = buf, *end = buf + len;
	if (len >= 3 && !memcmp(b, "\xEF\xBB\xBF", 3))
		b += 3;    /* a UTF-8 byte order mark, as spreadsheets write */
	int cap = 0, lineno = 0;
	for (; b < end; ) {
		char *nl = memchr(b, '\n', (size_t)(end - b));
		char *e = nl ? nl : end;
		double t, v;
		int r = row(b, e, ++lineno, name, path, &t, &v, err, errlen);
		b = nl ? nl + 1 : end;
		if (r < 0)
			goto fail;
		if (!r)
			continue;
		if (in->n && !(t > in->t[in->n - 1])) {
			snprintf(err, errlen, "--input %s: %s:%d: the times must increase (%g after %g)",
			         name, path, lineno, t, in->t[in->n - 1]);
			goto fail;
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
				goto fail;
			}
		}
		in->t[in->n] = t;
		in->v[in->n++] = v;
	}
	free(buf);
	if (in->n < 2 || in->t[0] > 0 || in->t[in->n - 1] < t_end) {
		snprintf(err, errlen, "--input %s: the table %s must cover the run, t from 0 to %g, "
		         "in two rows or more (it has %d, from t = %g to %g)", name, path, t_end, in->n,
		         in->n ? in->t[0] : 0.0, in->n ? in->t[in->n - 1] : 0.0);
		return -1;
	}
	return 0;
fail:
	free(buf);
	return -1;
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
