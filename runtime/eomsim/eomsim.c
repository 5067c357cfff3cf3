/*
 * eomsim.c: simulate a model, of this build or of any model file, with one or both of its
 * derivations.
 *
 * Requires: eom.h (the runtime), load.h (a model file generated, compiled and loaded through
 *   the cache), gen/outset.h (output sets), csv.h (the CSV), linreport.h (--linearize in words
 *   and JSON), gaitcmd.h (--gait, --sweep), plot.h and gnuplot for the pictures, options.h
 *   (the option table that parse looks options up in and usage prints, as eomsim(1) does).
 * Produces: the run's table on stdout (nothing but errors under --quiet); on request the CSV of
 *   every method, the plot, the strip, the animation and their scripts (plot.c), all written as
 *   one output set: temporaries beside their targets, moved into place together once
 *   everything succeeded (after a failed integration, the CSVs alone, saying they are
 *   incomplete).  A model with events walks through them (walk.c; --steps N stops after N,
 *   --step-time MAX makes a longer step a fall): its CSV gets the columns event, origin_x,
 *   origin_y (and origin_z for a 3-D model) and two rows at every event, its summary the steps, their mean period and the last
 *   one's length; other models' output is unchanged.  With --linearize, no simulation: linear.c's A, B, eigenvalues,
 *   controllability and LQR gain on stdout (--independent, --states: x's coordinates), --json
 *   FILE through the output set; with --sweep the eigenvalues along a parameter and their
 *   stable intervals (linreport.c), --csv and --plot too (an LQR that cannot stabilise, or
 *   coordinates that cannot be x's, is an error naming the option).  With --gait
 *   or --sweep, no simulation either: gaitcmd.c's command, the gait or the sweep in words, and
 *   through the output set its JSON (--json), the sweep's tables (--csv) and diagram (--plot),
 *   all or none; every search within --gait-budget and --gait-evals, its map's step within
 *   --step-time.  An output path "-" (or /dev/stdout, /dev/fd/1, /proc/self/fd/1) is standard
 *   output: that file goes there alone (through a copy of descriptor 1) and the run's text to
 *   stderr (descriptor 1 becomes a copy of 2); a device or FIFO is written through
 *   (outset.h).  Bad options exit with status 2, failures with 1, every error on one line
 *   "eomsim: error: ...".
 * Breaks: while its files are written, SIGINT, SIGTERM and SIGHUP remove the temporaries
 *   before they end the process (outset.c).
 *
 * main is setup (options, buffers, simulations, output files), run (every output time), report
 * (summary, pictures, commit) and cleanup, which frees everything setup made, in reverse order,
 * on every exit after the options are read, die's included.
 */
#include "eom.h"
#include "home.h"
#include "load.h"
#include "number.h"
#include "input.h"
#include "options.h"
#include "outset.h"
#include "csv.h"
#include "gaitcmd.h"
#include "linreport.h"
#include "plot.h"

#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* A growing string, for every list of names (sizes from the model, never a fixed buffer). */
typedef struct {
	char *s;
	size_t len, cap;
} Str;

/* One method's CSV: an entry of the output set, or of the scratch set when only the plot
 * needs the data. */
typedef struct {
	Outset *set;
	int ix;
	FILE *f;
} Csv;

/* --steps N without --t-end: the run ends when N steps of the longest time a step may take
 * (--step-time) could be over, but at most after this many output intervals of --every. */
#define STEPS_MAX_OUTPUTS 1e6

typedef struct {
	/* the options */
	const RtModel *model;
	int methods[RT_NMETHODS], nmethods;
	double t_end, every;
	double *q0, *qd0, *p, *u;
	int qd0_model;      /* qd0 is the model's velocities lines (no --qd0): the simulations
	                       solve the rates they leave out (rt_sim_init's qd0 NULL) */
	RtOptions opt;
	double rk4_step;        /* RK4: the step it really takes over a full output interval */
	const char *csv, *plot, *strip, *animate, *plot_script;
	int snapshots;          /* the strip's */
	const char *view;       /* --view's word (NULL: not given, iso) */
	int quiet;
	int linearize;          /* --linearize: A, B, eigenvalues (linear.c) instead of a run */
	const char *json;       /* its --json FILE (and --gait's) */
	int gait;               /* --gait or --sweep: the period-one gait (gait.c) instead of a run */
	const char *event;      /* --event NAME: the gait's event (NULL: the model's first) */
	int sweep_param;        /* --sweep NAME=...: the parameter's index, -1: no sweep */
	double sweep[3];        /* its FROM, TO, STEP */
	/* --gait-budget S, --gait-evals N: each gait search's CPU seconds and map evaluations
	 * (0: gait.c's defaults) */
	double gait_budget;
	long gait_evals;
	double *lqr_q, *lqr_r;  /* --lqr-q, --lqr-r: the diagonals of the weights */
	const char *lqr_q_text, *lqr_r_text;   /* their text, read once A's size is known */
	/* --independent, --states: the coordinates by index; --linearize --sweep */
	RtLinOptions lino;
	int *lin_idx;
	int lin_sweep;
	RtLinear lin;           /* --linearize's, freed by cleanup */
	int have_lin;
	RtLoadOpts load;
	long steps;             /* --steps N: stop after N events (0: at --t-end only) */
	double steps_capped;    /* without --t-end: the time N steps could take, past the end, or 0 */
	int t_end_given;
	int events;             /* the model has events: every method walks through them */
	const char **input_specs;   /* --input NAME=..., in order */
	int ninputs;
	RtInputs *inputs;
	/* made by setup, in this order; cleanup frees them in reverse */
	RtLoaded loaded;        /* a model file's object */
	Str msg;                /* scratch for messages */
	char *scratch;          /* a copy of an option's text while it is split */
	RtSim sims[RT_NMETHODS];
	int nsims;
	char outerr[1024];
	int stdout_fd;          /* standard output for the files named "-" (a copy, >= 3), or 0 */
	Outset *out, *data;     /* the files asked for; the plot's data */
	Csv csvs[RT_NMETHODS];
	int plot_ix, strip_ix, animate_ix, script_ix;  /* entries of out, or -1 */
	PlotRun pictures;
	PlotData plot_data;
	int plot_data_ix;       /* the entry of data */
	PlotFrames frames;
	/* results */
	double e0[RT_NMETHODS], drift[RT_NMETHODS], tmax[RT_NMETHODS];
	int worked;                 /* the force and load lines did work at some output time */
	/* models with events, per method: the events so far, when the first and the latest
	 * fired, the latest's displacement of the origin, and whether --steps is reached */
	long nev[RT_NMETHODS];
	double t_first[RT_NMETHODS], t_last[RT_NMETHODS], step_len[RT_NMETHODS];
	int done[RT_NMETHODS];
	double maxdiff, maxdiff_t, t_done;
	long nout;
} Run;

/* The option lines come from the table that the parser and eomsim(1) read (options.c). */
static void usage(FILE *f)
{
	fputs("usage: eomsim MODEL [options]\n"
	      "  MODEL: a model of this build (--list), or a model file (a path with a '/' or\n"
	      "  ending in .model; '-': standard input), generated, compiled and cached\n", f);
	opt_help(f, sim_options, SO_COUNT, SIM_OPTIONS_LAYOUT);
}

static Run *current;    /* for die */

static void cleanup(Run *r)
{
	plot_frames_free(&r->frames);
	outset_free(r->data);
	outset_free(r->out);
	r->data = r->out = NULL;
	if (r->stdout_fd)
		close(r->stdout_fd);
	r->stdout_fd = 0;
	for (int k = r->nsims - 1; k >= 0; k--)
		rt_sim_free(&r->sims[k]);
	r->nsims = 0;
	rt_inputs_free(r->inputs);
	free(r->input_specs);
	r->inputs = NULL;
	r->input_specs = NULL;
	if (r->have_lin)
		rt_linear_free(&r->lin);
	r->have_lin = 0;
	free(r->lin_idx);
	r->lin_idx = NULL;
	free(r->lqr_r);
	free(r->lqr_q);
	r->lqr_q = r->lqr_r = NULL;
	free(r->scratch);
	free(r->msg.s);
	free(r->u);
	free(r->p);
	free(r->qd0);
	free(r->q0);
	r->scratch = r->msg.s = NULL;
	r->q0 = r->qd0 = r->p = r->u = NULL;
	rt_unload(&r->loaded);
}

#if defined(__GNUC__)
__attribute__((format(printf, 2, 3), noreturn))
#endif
static void fail_with(int status, const char *fmt, ...);

/* "eomsim: error: MESSAGE", everything freed, exit status 2 (a usage error). */
#if defined(__GNUC__)
__attribute__((format(printf, 1, 2), noreturn))
#endif
static void die(const char *fmt, ...)
{
	va_list ap;
	fputs("eomsim: error: ", stderr);
	va_start(ap, fmt);
	vfprintf(stderr, fmt, ap);
	va_end(ap);
	fputc('\n', stderr);
	if (current)
		cleanup(current);
	exit(2);
}

static void fail_with(int status, const char *fmt, ...)
{
	va_list ap;
	fputs("eomsim: error: ", stderr);
	va_start(ap, fmt);
	vfprintf(stderr, fmt, ap);
	va_end(ap);
	fputc('\n', stderr);
	if (current)
		cleanup(current);
	exit(status);
}

static void str_add(Str *b, const char *text)
{
	size_t n = strlen(text);
	if (b->len + n + 1 > b->cap) {
		size_t cap = b->cap ? b->cap : 64;
		while (cap < b->len + n + 1)
			cap *= 2;
		char *s = realloc(b->s, cap);
		if (!s)
			fail_with(1, "out of memory");
		b->s = s;
		b->cap = cap;
	}
	memcpy(b->s + b->len, text, n + 1);
	b->len += n;
}

/* b = prefix, then names[0..n) each followed by suffix, separated by sep. */
static const char *names_list(Str *b, const char *prefix, const char *const *names, int n,
                              const char *suffix, const char *sep)
{
	b->len = 0;
	str_add(b, prefix);
	for (int i = 0; i < n; i++) {
		if (i)
			str_add(b, sep);
		str_add(b, names[i]);
		str_add(b, suffix);
	}
	return b->s;
}

static char *copy_of(Run *r, const char *s)
{
	free(r->scratch);
	r->scratch = strdup(s);
	if (!r->scratch)
		fail_with(1, "out of memory");
	return r->scratch;
}

/* One parser of numbers for the model and every option (gen/number.c): a sign, digits, a
 * fraction, an exponent, nothing else ("inf", "0x10", "1e" are refused with the reason). */
static double number(const char *opt, const char *s)
{
	Number n;
	const char *why = NULL;
	if (number_parse(s, strlen(s), NUMBER_SIGN, &n, &why) != NUMBER_OK)
		die("%s: '%s' is not a finite number (%s)", opt, s, why);
	if (!isfinite(n.value))
		die("%s: '%s' is not a finite number (out of the range of a double)", opt, s);
	/* a nonzero mantissa that rounds to 0: below the smallest double, a typo more likely than 0 */
	for (const char *c = s; n.value == 0 && *c && *c != 'e' && *c != 'E'; c++)
		if (*c >= '1' && *c <= '9')
			die("%s: '%s' is below the smallest double (it would be taken as 0)", opt, s);
	return n.value;
}

/* The next comma-separated field of *s, empty ones included ("1,,2" has three): NULL after
 * the last.  Unlike strtok, no empty field disappears. */
static char *field(char **s)
{
	char *f = *s;
	if (!f)
		return NULL;
	char *c = strchr(f, ',');
	*s = c ? c + 1 : NULL;
	if (c)
		*c = 0;
	return f;
}

/* A field that is empty is refused by position. */
static const char *filled(const char *opt, const char *tok, int k)
{
	if (!*tok)
		die("%s: value %d is empty", opt, k + 1);
	return tok;
}

/* Comma-separated values of exactly n numbers, one for each name (with suffix). */
static void numbers(Run *r, const char *opt, const char *s, double *out, int n,
                    const char *const *names, const char *suffix)
{
	int k = 0;
	char *rest = copy_of(r, s);
	for (char *tok = field(&rest); tok; tok = field(&rest), k++)
		if (k < n)
			out[k] = number(opt, filled(opt, tok, k));
	if (k != n)
		die("%s: expected one value for each of %s", opt,
		    names_list(&r->msg, "", names, n, suffix, ","));
}

/* Exactly n positive weights, comma-separated, in an array of their own. */
static double *weights(Run *r, const char *opt, const char *s, int n, const char *what)
{
	double *w = calloc((size_t)n + 1, sizeof *w);
	if (!w)
		fail_with(1, "out of memory");
	if (!r->lqr_q)
		r->lqr_q = w;   /* owned by r from here, for cleanup */
	else
		r->lqr_r = w;
	int k = 0;
	char *rest = copy_of(r, s);
	for (char *tok = field(&rest); tok; tok = field(&rest), k++)
		if (k < n && !((w[k] = number(opt, filled(opt, tok, k))) > 0))
			die("%s: weights must be positive, not '%s'", opt, tok);
	if (k != n)
		die("%s: expected %d values, one for each of %s", opt, n, what);
	return w;
}

static void set_values(Run *r, const char *s)
{
	const RtModel *m = r->model;
	char *rest = copy_of(r, s);
	int k = 0;
	for (char *tok = field(&rest); tok; tok = field(&rest), k++) {
		filled("--set", tok, k);
		char *eq = strchr(tok, '=');
		if (!eq)
			die("--set: expected name=value, not '%s'", tok);
		*eq = 0;
		int found = 0;
		for (int i = 0; i < m->np && !found; i++)
			if (!strcmp(m->p_names[i], tok)) {
				r->p[i] = number("--set", eq + 1);
				found = 1;
			}
		for (int i = 0; i < m->nu && !found; i++)
			if (!strcmp(m->u_names[i], tok)) {
				r->u[i] = number("--set", eq + 1);
				found = 1;
			}
		if (!found) {
			names_list(&r->msg, "", m->p_names, m->np, "", " ");
			Str inputs = {0};
			names_list(&inputs, m->np && m->nu ? " " : "", m->u_names, m->nu, "", " ");
			str_add(&r->msg, inputs.s);
			free(inputs.s);
			die("--set: no parameter or input '%s'; the model has:%s%s", tok,
			    m->np + m->nu ? " " : "", r->msg.s);
		}
	}
}

/* A path for an output option: not empty, and for gnuplot without control characters (a
 * gnuplot string cannot hold them). */
static void check_path(const char *opt, const char *path, int for_gnuplot)
{
	if (!*path)
		die("%s: the file name is empty", opt);
	for (const char *c = path; for_gnuplot && *c; c++)
		if ((unsigned char)*c < 0x20) {
			char esc[1024];
			die("%s: '%s' has a control character, which gnuplot cannot take", opt,
			    outset_escape(esc, sizeof esc, path));
		}
}

static void add_input_spec(Run *r, const char *spec, int argc)
{
	if (!r->input_specs && !(r->input_specs = calloc((size_t)argc, sizeof *r->input_specs)))
		fail_with(1, "out of memory");
	r->input_specs[r->ninputs++] = spec;
}

/* The inputs of --input, read once; an error in an expression was printed by the reader. */
static void make_inputs(Run *r)
{
	if (!(r->inputs = rt_inputs_new(r->model, r->p)))
		fail_with(1, "out of memory");
	char err[1024];
	for (int i = 0; i < r->ninputs; i++)
		if (rt_inputs_add(r->inputs, r->input_specs[i], r->t_end, err, sizeof err)) {
			if (err[0])
				die("%s", err);
			cleanup(r);
			exit(2);
		}
	r->opt.input = rt_inputs_eval;
	r->opt.input_ctx = r->inputs;
}

/* --view's projection (NULL: iso); the word was checked by view_option. */
static PlotView view_of(const char *word)
{
	for (int v = 0; word && v < PLOT_NVIEWS; v++)
		if (!strcmp(word, plot_view_names[v]))
			return (PlotView)v;
	return PLOT_VIEW_ISO;
}

/* --view: one of plot_view_names, for a 3-D model's --strip or --animate. */
static void view_option(Run *r)
{
	int known = 0;
	for (int v = 0; v < PLOT_NVIEWS; v++)
		known |= !strcmp(r->view, plot_view_names[v]);
	if (!known)
		die("--view takes iso, xz, yz or xy, not '%s'", r->view);
	if (!r->strip && !r->animate)
		die("--view goes with --strip or --animate");
	if (rt_model_dim(r->model) != 3)
		die("--view: model %s is planar: its pictures are drawn in its own plane",
		    r->model->name);
}

/* --sweep NAME=FROM:TO:STEP: the parameter by name and the three numbers, into r. */
static void sweep_spec(Run *r, const char *sweep)
{
	const RtModel *m = r->model;
	const char *eq = strchr(sweep, '=');
	if (!eq || eq == sweep)
		die("--sweep takes NAME=FROM:TO:STEP, not '%s'", sweep);
	size_t len = (size_t)(eq - sweep);
	for (int k = 0; k < m->np; k++)
		if (strlen(m->p_names[k]) == len && !strncmp(m->p_names[k], sweep, len))
			r->sweep_param = k;
	if (r->sweep_param < 0)
		die("--sweep: model %s has no parameter '%.*s'", m->name, (int)len, sweep);
	const char *v = eq + 1;
	for (int k = 0; k < 3; k++) {
		const char *end = strchr(v, ':');
		size_t n = end && k < 2 ? (size_t)(end - v) : strlen(v);
		if ((k < 2 && !end) || n >= 64)
			die("--sweep takes NAME=FROM:TO:STEP, not '%s'", sweep);
		char one[64];
		memcpy(one, v, n);
		one[n] = 0;
		r->sweep[k] = number("--sweep", one);
		v += n + 1;
	}
	if (rt_sweep_count(r->sweep[0], r->sweep[1], r->sweep[2]) < 0)
		die("--sweep %s: FROM must not exceed TO, STEP must be positive, at most 1e6 values",
		    sweep);
}

/* --gait, --event, --sweep NAME=FROM:TO:STEP: what goes with them, the event and the sweep's
 * parameter by name. */
static void gait_options(Run *r, const char *sweep, int steps)
{
	const RtModel *m = r->model;
	if (r->linearize)
		die("--linearize and --gait (or --sweep) are two analyses: one at a time");
	if (steps)
		die("--gait and --sweep take no --steps (a gait is one step)");
	if (r->strip || r->animate || r->plot_script || r->ninputs)
		die("--gait and --sweep take no --strip, --animate, --plot-script or --input");
	if (!r->events)
		die("--gait: model %s has no events (no `event` lines): it has no step to repeat",
		    m->name);
	if (r->event) {
		int k = 0;
		while (k < m->nevents && strcmp(m->methods[r->methods[0]].events[k].name, r->event))
			k++;
		if (k == m->nevents)
			die("--event: model %s has no event '%s'", m->name, r->event);
	}
	if (!sweep) {
		if (r->csv || r->plot)
			die("--csv and --plot go with --sweep (the continued gait and its diagram)");
		return;
	}
	sweep_spec(r, sweep);
}

/* --independent NAMES, --states NAMES: coordinates by name, each once, into r->lino. */
static int coordinate_list(Run *r, const char *opt, const char *text, int *out)
{
	const RtModel *m = r->model;
	int k = 0;
	char *rest = copy_of(r, text);
	for (char *tok = field(&rest); tok; tok = field(&rest)) {
		filled(opt, tok, k);
		int i = 0;
		while (i < m->nq && strcmp(m->q_names[i], tok))
			i++;
		if (i == m->nq)
			die("%s: model %s has no coordinate '%s'; its coordinates are %s", opt, m->name,
			    tok, names_list(&r->msg, "", m->q_names, m->nq, "", ", "));
		for (int j = 0; j < k; j++)
			if (out[j] == i)
				die("%s: '%s' is named twice", opt, tok);
		if (k == m->nq)
			die("%s: more names than coordinates", opt);
		out[k++] = i;
	}
	if (!k)
		die("%s takes coordinates by name, comma-separated", opt);
	return k;
}

static void lin_names(Run *r, const char *independent, const char *states)
{
	int nq = r->model->nq;
	if (!(r->lin_idx = calloc((size_t)(2 * nq) + 1, sizeof *r->lin_idx)))
		fail_with(1, "out of memory");
	if (independent) {
		r->lino.independent = r->lin_idx;
		r->lino.nindependent = coordinate_list(r, "--independent", independent, r->lin_idx);
	}
	if (states) {
		r->lino.states = r->lin_idx + nq;
		r->lino.nstates = coordinate_list(r, "--states", states, r->lin_idx + nq);
	}
}

static void parse(Run *r, int argc, char **argv)
{
	const char *model = NULL, *q0 = NULL, *qd0 = NULL, *set = NULL, *step = NULL;
	const char *method = "both", *lqr_q = NULL, *lqr_r = NULL, *steps = NULL, *step_time = NULL;
	const char *sweep = NULL, *independent = NULL, *states = NULL;
	int t_end_given = 0;
	r->t_end = 1;
	r->every = 0.01;
	r->snapshots = PLOT_SNAPSHOTS;
	r->opt.integrator = rt_have_cvode() ? RT_CVODE : RT_RK4;
	r->opt.rtol = 1e-10;
	r->opt.atol = 1e-12;
	for (int i = 1; i < argc; i++) {
		const char *a = argv[i];
		if (a[0] != '-' || !a[1]) {
			if (model)
				die("one model at a time ('%s' and '%s')", model, a);
			model = a;
			continue;
		}
		int o = opt_find(sim_options, SO_COUNT, a);
		if (o < 0) {
			usage(stderr);
			die("unknown option '%s'", a);
		}
		const char *v = NULL;
		if (sim_options[o].value) {
			if (i + 1 == argc)
				die("%s needs a value", a);
			v = argv[++i];
		}
		switch ((SimOpt)o) {
		case SO_HELP:
			usage(stdout);
			exit(0);
		case SO_MAN:
			opt_man(stdout, sim_options, SO_COUNT);
			exit(0);
		case SO_LIST:
			for (int k = 0; rt_models[k]; k++)
				printf("%s\n", rt_models[k]->name);
			exit(0);
		case SO_VERSION:
			printf("eomsim %s\n", home_version);
			exit(0);
		case SO_LINEARIZE:
			r->linearize = 1;
			break;
		case SO_GAIT:
			r->gait = 1;
			break;
		case SO_INDEPENDENT:
			independent = v;
			break;
		case SO_STATES:
			states = v;
			break;
		case SO_QUIET:
			r->quiet = r->load.quiet = 1;
			break;
		case SO_NO_CACHE:
			r->load.no_cache = 1;
			break;
		case SO_METHOD:
			method = v;
			break;
		case SO_T_END:
			r->t_end = number(a, v);
			t_end_given = 1;
			break;
		case SO_STEPS:
			steps = v;
			break;
		case SO_STEP_TIME:
			step_time = v;
			break;
		case SO_EVERY:
			r->every = number(a, v);
			break;
		case SO_Q0:
			q0 = v;
			break;
		case SO_QD0:
			qd0 = v;
			break;
		case SO_SET:
			set = v;
			break;
		case SO_INPUT:
			add_input_spec(r, v, argc);
			break;
		case SO_RTOL:
			r->opt.rtol = number(a, v);
			break;
		case SO_ATOL:
			r->opt.atol = number(a, v);
			break;
		case SO_STEP:
			step = v;
			break;
		case SO_CC:
			r->load.cc = v;
			break;
		case SO_CFLAGS:
			r->load.cflags = v;
			break;
		case SO_CSV:
			check_path(a, r->csv = v, 1);
			break;
		case SO_PLOT:
			check_path(a, r->plot = v, 1);
			break;
		case SO_STRIP:
			check_path(a, r->strip = v, 1);
			break;
		case SO_ANIMATE:
			check_path(a, r->animate = v, 1);
			break;
		case SO_PLOT_SCRIPT:
			check_path(a, r->plot_script = v, 0);
			break;
		case SO_VIEW:
			r->view = v;
			break;
		case SO_SNAPSHOTS: {
			double n = number(a, v);
			if (!(n >= 2 && n <= PLOT_MAX_SNAPSHOTS && n == floor(n)))
				die("--snapshots takes a whole number from 2 to %d, not '%s'",
				    PLOT_MAX_SNAPSHOTS, v);
			r->snapshots = (int)n;
			break;
		}
		case SO_JSON:
			check_path(a, r->json = v, 0);
			break;
		case SO_EVENT:
			r->event = v;
			break;
		case SO_GAIT_BUDGET:
			r->gait_budget = number(a, v);
			if (!(r->gait_budget > 0) || !isfinite(r->gait_budget))
				die("--gait-budget takes a positive number of CPU seconds, not '%s'", v);
			break;
		case SO_GAIT_EVALS: {
			double n = number(a, v);
			if (!(n >= 1 && n <= 1e9 && n == floor(n)))
				die("--gait-evals takes a whole number from 1 to 1e9, not '%s'", v);
			r->gait_evals = (long)n;
			break;
		}
		case SO_SWEEP:
			sweep = v;
			break;
		case SO_LQR_Q:
			lqr_q = v;
			break;
		case SO_LQR_R:
			lqr_r = v;
			break;
		case SO_JACOBIAN:
			if (strcmp(v, "analytic") && strcmp(v, "fd"))
				die("--jacobian takes analytic or fd, not '%s'", v);
			r->opt.jac_fd = !strcmp(v, "fd");
			break;
		case SO_LMM:
			if (strcmp(v, "adams") && strcmp(v, "bdf"))
				die("--lmm takes adams or bdf, not '%s'", v);
			r->opt.lmm_bdf = !strcmp(v, "bdf");
			break;
		case SO_INTEGRATOR:
			if (!strcmp(v, "rk4"))
				r->opt.integrator = RT_RK4;
			else if (!strcmp(v, "cvode")) {
				if (!rt_have_cvode())
					die("this build has no CVODE (SUNDIALS); use --integrator rk4");
				r->opt.integrator = RT_CVODE;
			} else
				die("--integrator takes cvode or rk4, not '%s'", v);
			break;
		case SO_COUNT:
			break;
		}
	}
	if (!model) {
		usage(stderr);
		exit(2);
	}
	if (rt_model_is_file(model)) {
		char err[1024];
		if (rt_load(model, &r->load, &r->loaded, err, sizeof err)) {
			if (err[0])
				fail_with(1, "%s", err);
			cleanup(r);
			exit(1);
		}
		r->model = r->loaded.model;
	} else
		r->model = rt_find_model(model);
	if (!r->model) {
		r->msg.len = 0;
		for (int k = 0; rt_models[k]; k++) {
			str_add(&r->msg, " ");
			str_add(&r->msg, rt_models[k]->name);
		}
		die("no model '%s' in this build; the models are:%s%s%s", model, r->msg.s ? r->msg.s : "",
		    access(model, F_OK) == 0 ? "; for the file of that name, give its path: ./" : "",
		    access(model, F_OK) == 0 ? model : "");
	}
	if (!strcmp(method, "lagrange") || !strcmp(method, "both"))
		r->methods[r->nmethods++] = RT_LAGRANGE;
	if (!strcmp(method, "tmt") || !strcmp(method, "both"))
		r->methods[r->nmethods++] = RT_TMT;
	if (!r->nmethods)
		die("--method takes lagrange, tmt or both, not '%s'", method);
	const RtModel *mm = r->model;
	r->events = mm->nevents > 0;
	for (int k = 0; k < r->nmethods; k++)
		r->events &= mm->methods[r->methods[k]].events != NULL;
	if (step_time) {
		r->opt.step_time = number("--step-time", step_time);
		if (!(r->opt.step_time > 0))
			die("--step-time must be positive, not '%s'", step_time);
	}
	if (steps) {
		double n = number("--steps", steps);
		if (!(n >= 1 && n <= 1e9 && n == floor(n)))
			die("--steps takes a whole number from 1 to 1e9, not '%s'", steps);
		r->steps = (long)n;
		/* no --t-end: time enough for every step at its longest, but at most 1e6 outputs (a
		 * warning says so once the options are known good) */
		if (!t_end_given) {
			double longest = n * (r->opt.step_time > 0 ? r->opt.step_time : RT_STEP_TIME);
			r->t_end = fmin(longest, STEPS_MAX_OUTPUTS * r->every);
			r->steps_capped = longest > r->t_end ? longest : 0;
		}
	}
	r->t_end_given = t_end_given;
	if ((steps || step_time) && r->linearize)
		die("--linearize takes no --steps or --step-time");
	if ((steps || step_time) && !r->events)
		die("%s: model %s has no events (no `event` lines): it does not take steps",
		    steps ? "--steps" : "--step-time", mm->name);
	if (!(r->t_end > 0))
		die("--t-end must be positive");
	if (!(r->every > 0))
		die("--every must be positive");
	if (r->t_end / r->every > 1e7)
		die("--every is too small for --t-end: more than 1e7 output times");
	if (!(r->opt.rtol > 0) || !(r->opt.atol > 0))
		die("--rtol and --atol must be positive");
	r->opt.step = step ? number("--step", step) : fmin(r->every, 1e-3);
	if (!(r->opt.step > 0))
		die("--step must be positive");
	if (r->opt.integrator == RT_RK4) {
		/* every output interval is cut into equal steps of at most --step */
		double per = rt_rk4_steps(fmin(r->every, r->t_end), r->opt.step);
		double total = per * ceil(r->t_end / r->every - 1e-9);
		r->rk4_step = fmin(r->every, r->t_end) / per;
		if (!(total <= (double)RT_RK4_MAX_STEPS))
			die("--step %g to --t-end %g takes %.3g RK4 steps, more than the limit of %ld "
			    "(RT_RK4_MAX_STEPS)", r->rk4_step, r->t_end, total, RT_RK4_MAX_STEPS);
	}
	/* the plot's energy panel: W integrated with the state */
	r->opt.work = r->plot != NULL;
	const RtModel *m = r->model;
	r->q0 = calloc((size_t)m->nq + 1, sizeof(double));
	r->qd0 = calloc((size_t)m->nq + 1, sizeof(double));
	r->p = calloc((size_t)m->np + 1, sizeof(double));
	r->u = calloc((size_t)m->nu + 1, sizeof(double));
	if (!r->q0 || !r->qd0 || !r->p || !r->u)
		fail_with(1, "out of memory");
	memcpy(r->q0, m->q_init, sizeof(double) * (size_t)m->nq);
	memcpy(r->p, m->p_defaults, sizeof(double) * (size_t)m->np);
	memcpy(r->u, m->u_defaults, sizeof(double) * (size_t)m->nu);
	if (q0)
		numbers(r, "--q0", q0, r->q0, m->nq, m->q_names, "");
	if (qd0)
		numbers(r, "--qd0", qd0, r->qd0, m->nq, m->q_names, "_dot");
	if (set)
		set_values(r, set);
	if (!qd0 && m->velocities) {
		m->velocities(r->p, r->qd0);
		r->qd0_model = 1;
	}
	if (r->ninputs)
		make_inputs(r);
	r->sweep_param = -1;
	if (sweep && r->linearize && !r->gait) {
		r->lin_sweep = 1;
		sweep_spec(r, sweep);
	} else if (sweep)
		r->gait = 1;
	if ((independent || states) && !r->linearize)
		die("--independent and --states go with --linearize");
	if (independent || states)
		lin_names(r, independent, states);
	if (r->gait)
		gait_options(r, sweep, steps != NULL);
	else if (r->event)
		die("--event goes with --gait or --sweep");
	else if (r->gait_budget > 0 || r->gait_evals > 0)
		die("--gait-budget and --gait-evals go with --gait or --sweep");
	if (r->json && !r->linearize && !r->gait)
		die("--json goes with --linearize, --gait or --sweep");
	if (r->view)
		view_option(r);
	if ((lqr_q || lqr_r) && !r->linearize)
		die("--lqr-q and --lqr-r go with --linearize");
	if (r->linearize && !r->lin_sweep && (r->csv || r->plot || r->strip))
		die("--linearize writes no --csv, --plot or --strip (with --sweep: --csv and --plot)");
	if (r->lin_sweep && (r->strip || r->animate || r->plot_script || lqr_q))
		die("--linearize --sweep takes no --strip, --animate, --plot-script, --lqr-q or --lqr-r");
	if (!lqr_q != !lqr_r)
		die("--lqr-q and --lqr-r go together");
	if (lqr_q && !m->nu)
		die("--lqr-q and --lqr-r: model '%s' has no inputs (no `inputs` line), so there is no "
		    "LQR gain to compute", m->name);
	if (lqr_q && !m->nconstraints && !states) {
		/* the state's size is known now unless cyclic coordinates are left out */
		int n = 2 * m->nq, k = 1;
		for (const char *c = lqr_q; *c; c++)
			k += *c == ',';
		if (k != n)
			die("--lqr-q: expected %d values, one for each of the state (q then qd)", n);
	}
	r->lqr_q_text = lqr_q;
	r->lqr_r_text = lqr_r;
	if (r->steps_capped > 0 && !r->quiet)
		fprintf(stderr, "eomsim: warning: --steps %ld without --t-end: the run ends at t = %g "
		        "(%.0f output times of --every %g), before the %g s that %ld steps of at most %g s "
		        "could take; --t-end sets the end\n", r->steps, r->t_end, STEPS_MAX_OUTPUTS,
		        r->every, r->steps_capped, r->steps,
		        r->opt.step_time > 0 ? r->opt.step_time : RT_STEP_TIME);
}

static int add_output(Run *r, Outset *set, const char *path);

/* --linearize: the text on stdout, the JSON through the output set; with --sweep the
 * eigenvalues along it, its CSV and picture too. */
static int linearize(Run *r)
{
	const RtModel *m = r->model;
	int meth = r->methods[0];
	RtLinear *L = &r->lin;
	int status = 0;
	r->have_lin = 1;
	char msg[1024];
	if (r->qd0_model && linreport_model_rates(m, meth, r->p, r->u, r->q0, r->qd0, msg,
	                                          sizeof msg)) {
		fprintf(stderr, "eomsim: error: --linearize: %s\n", msg);
		return 1;
	}
	if (rt_linearize_with(L, m, meth, r->p, r->u, r->q0, r->qd0, &r->lino)) {
		fprintf(stderr, "eomsim: error: %s: %s\n", L->error_opt ? L->error_opt : "--linearize",
		        L->error);
		return 1;
	}
	if (L->note[0] && !r->quiet)
		fprintf(stderr, "eomsim: warning: --linearize: %s\n", L->note);
	if (r->lqr_q_text) {
		Str what = {0};
		char name[128];
		str_add(&what, "the state (");
		for (int i = 0; i < L->n; i++) {
			str_add(&what, i ? ", " : "");
			str_add(&what, rt_linear_state_name(L, m, i, name, sizeof name));
		}
		str_add(&what, ")");
		int full = !m->nconstraints && L->n == 2 * m->nq;
		r->lqr_q = weights(r, "--lqr-q", r->lqr_q_text, L->n, full ? "the state (q then qd)" :
		                   what.s);
		free(what.s);
		r->lqr_r = weights(r, "--lqr-r", r->lqr_r_text, m->nu, "the inputs");
		if (rt_lqr(L, r->lqr_q, r->lqr_r)) {
			fprintf(stderr, "eomsim: error: --lqr-q and --lqr-r: %s\n", L->error);
			return 1;
		}
		char why[256];
		if (rt_lqr_warning(L, why, sizeof why))
			fprintf(stderr, "eomsim: warning: --lqr-q and --lqr-r: %s\n", why);
	}
	if (!r->quiet)
		linreport_print(stdout, m, meth, L);
	if (L->have_lqr && !L->cl_stable) {
		fprintf(stderr, "eomsim: error: the closed loop A - B K is not stable\n");
		return 1;
	}
	LinSweep sw = {0};
	if (r->lin_sweep) {
		if (linreport_sweep(&sw, m, meth, r->p, r->u, r->q0, r->qd0, &r->lino, r->sweep_param,
		                    r->sweep[0], r->sweep[1], r->sweep[2], r->qd0_model)) {
			fprintf(stderr, "eomsim: error: --sweep: %s\n", sw.error);
			linreport_sweep_free(&sw);
			return 1;
		}
		if (!r->quiet)
			linreport_sweep_print(stdout, m, &sw);
		if (r->csv) {
			FILE *f = outset_file(r->out, add_output(r, r->out, r->csv));
			if (!f)
				fail_with(1, "%s", r->outerr);
			linreport_sweep_csv(f, m, &sw);
		}
		const char *png;
		char err[256] = "";
		if (r->plot && plot_have_gnuplot("the eigenvalue plot")) {
			if (!(png = outset_temp(r->out, add_output(r, r->out, r->plot))))
				fail_with(1, "%s", r->outerr);
			if (linreport_sweep_png(m, &sw, png, err, sizeof err) || !plot_wrote(png, r->plot)) {
				if (err[0])
					fprintf(stderr, "eomsim: error: --plot: %s\n", err);
				status = 1;
			}
		}
	}
	if (r->json && !status) {
		FILE *f = outset_file(r->out, add_output(r, r->out, r->json));
		if (!f)
			fail_with(1, "%s", r->outerr);
		linreport_json(f, m, meth, L, L->q, L->qd, r->u, r->lin_sweep ? &sw : NULL);
	}
	linreport_sweep_free(&sw);
	if (status)
		outset_abort(r->out);
	else if (outset_commit(r->out)) {
		fprintf(stderr, "eomsim: error: %s\n", r->outerr);
		status = 1;
	}
	return status;
}

/* The CSV of method k: FILE for the first, FILE with _tmt before its extension for the second
 * (an extension is a dot in the last component). */
static const char *csv_name(Str *b, const char *file, int k, const char *method)
{
	const char *dot = strrchr(file, '.');
	const char *slash = strrchr(file, '/');
	b->len = 0;
	if (k == 0) {
		str_add(b, file);
		return b->s;
	}
	if (!dot || (slash && dot < slash) || dot == (slash ? slash + 1 : file))
		dot = file + strlen(file);
	str_add(b, "");
	for (const char *c = file; c < dot; c++) {
		char one[2] = {*c, 0};
		str_add(b, one);
	}
	str_add(b, "_");
	str_add(b, method);
	str_add(b, dot);
	return b->s;
}

static void csv_header(FILE *f, const RtModel *m, int events)
{
	CsvRow w;
	csv_begin(&w, f);
	csv_text(&w, "t");
	for (int i = 0; i < m->nq; i++)
		csv_text(&w, m->q_names[i]);
	for (int i = 0; i < m->nq; i++)
		csv_text2(&w, m->q_names[i], "_dot");
	csv_text(&w, "T");
	csv_text(&w, "V");
	for (int i = 0; i < rt_nmultipliers(m); i++)
		csv_text2(&w, "lambda_", rt_multiplier_name(m, i));
	if (events) {
		csv_text(&w, "event");
		csv_text(&w, "origin_x");
		csv_text(&w, "origin_y");
		if (rt_model_dim(m) == 3)
			csv_text(&w, "origin_z");
	}
	csv_end(&w);
}

/* lambda: the constraint forces, nc of them (none for an unconstrained model).  origin: the
 * origin's world position (dim components), for a model with events (NULL otherwise), with the
 * event's name on the rows just before and just after it (NULL: an ordinary row). */
static void csv_row(FILE *f, double t, const double *x, int n, const double *tv,
                    const double *lambda, int nc, const double *origin, int dim,
                    const char *event)
{
	CsvRow w;
	csv_begin(&w, f);
	csv_number(&w, t);
	for (int i = 0; i < n; i++)
		csv_number(&w, x[i]);
	csv_number(&w, tv[0]);
	csv_number(&w, tv[1]);
	for (int i = 0; i < nc; i++)
		csv_number(&w, lambda[i]);
	if (origin) {
		csv_text(&w, event);
		csv_number(&w, origin[0]);
		csv_number(&w, origin[1]);
		if (dim == 3)
			csv_number(&w, origin[2]);
	}
	csv_end(&w);
}

/* An output path that names standard output: "-", /dev/stdout, /dev/fd/1, /proc/self/fd/1. */
static int names_stdout(const char *path)
{
	return path && (!strcmp(path, "-") || !strcmp(path, "/dev/stdout") ||
	                !strcmp(path, "/dev/fd/1") || !strcmp(path, "/proc/self/fd/1"));
}

/* A file on standard output: stdout then carries that file alone, the run's text goes to stderr
 * (descriptor 1 becomes a copy of 2; the file is written through a copy of the old 1).  A CSV
 * that comes with a second table (both methods, a sweep's diagram) is refused there, and onto
 * any target that is not a regular file. */
static void stdout_for_files(Run *r)
{
	const char *paths[] = {r->csv, r->json, r->plot, r->strip, r->animate, r->plot_script};
	int any = 0;
	for (size_t k = 0; k < sizeof paths / sizeof paths[0]; k++)
		any |= names_stdout(paths[k]);
	/* A device, FIFO or socket (or a link to one) is written through and takes one table too:
	 * the second would be a new regular file beside it (--csv /dev/null made /dev/null_tmt). */
	struct stat st;
	if (r->csv && !names_stdout(r->csv) && stat(r->csv, &st) == 0 && !S_ISREG(st.st_mode) &&
	    !S_ISDIR(st.st_mode)) {
		if (r->gait && r->sweep_param >= 0)
			die("--csv %s: a sweep writes two tables (FILE and FILE_bif), and '%s' is not a "
			    "regular file (a device, FIFO or socket takes one; FILE_bif would be a new file "
			    "beside it)", r->csv, r->csv);
		if (!r->gait && r->nmethods == 2)
			die("--csv %s: both methods write a CSV (FILE and FILE_tmt), and '%s' is not a "
			    "regular file (a device, FIFO or socket takes one; FILE_tmt would be a new file "
			    "beside it): add --method lagrange or --method tmt", r->csv, r->csv);
	}
	if (!any)
		return;
	if (names_stdout(r->csv) && r->gait && r->sweep_param >= 0)
		die("--csv %s: a sweep writes two tables (FILE and FILE_bif), standard output takes one",
		    r->csv);
	if (names_stdout(r->csv) && !r->gait && r->nmethods == 2)
		die("--csv %s: both methods write a CSV (FILE and FILE_tmt), standard output takes one: "
		    "add --method lagrange or --method tmt", r->csv);
	fflush(stdout);
	int fd = fcntl(1, F_DUPFD_CLOEXEC, 3);
	if (fd < 0 || dup2(2, 1) < 0)
		fail_with(1, "cannot write the files to standard output: %s", strerror(errno));
	r->stdout_fd = fd;
}

/* An entry of set for path, or exit 1 with the set's reason. */
static int add_output(Run *r, Outset *set, const char *path)
{
	int ix = r->stdout_fd && names_stdout(path)
	         ? outset_add_fd(set, strcmp(path, "-") ? path : "standard output", r->stdout_fd)
	         : outset_add(set, path);
	if (ix < 0)
		fail_with(1, "%s", r->outerr);
	return ix;
}

/* Options, buffers, the simulations and the output files. */
static void setup(Run *r, int argc, char **argv)
{
	parse(r, argc, argv);
	stdout_for_files(r);
	const RtModel *m = r->model;
	for (int k = 0; k < r->nmethods && !r->linearize; k++) {
		r->nsims = k + 1;
		if (rt_sim_init(&r->sims[k], m, r->methods[k], r->p, r->u, r->q0,
		                r->qd0_model ? NULL : r->qd0, &r->opt))
			fail_with(1, "%s", r->sims[k].error);
		if (k == 0 && r->sims[0].warning[0] && !r->quiet)
			fprintf(stderr, "eomsim: warning: %s\n", r->sims[0].warning);
	}
	r->plot_ix = r->strip_ix = r->animate_ix = r->script_ix = -1;
	if (!(r->out = outset_new(r->outerr, sizeof r->outerr)))
		fail_with(1, "%s", r->outerr);
	if (r->gait || r->linearize)
		return;         /* gait() and linearize() name their own files */
	for (int k = 0; k < r->nmethods && r->csv; k++) {
		Csv *c = &r->csvs[k];
		c->set = r->out;
		c->ix = add_output(r, r->out, csv_name(&r->msg, r->csv, k, m->methods[r->methods[k]].name));
		if (!(c->f = outset_file(r->out, c->ix)))
			fail_with(1, "%s", r->outerr);
		csv_header(c->f, m, r->events);
	}
	r->pictures = (PlotRun){m, r->methods, r->nmethods, r->p, r->u, r->q0,
	                        r->qd0_model ? NULL : r->qd0, r->opt,
	                        r->t_end, r->snapshots, NULL, r->quiet, view_of(r->view)};
	if (r->plot && plot_have_gnuplot("plot")) {
		/* the plot's data are temporaries beside its own (in the plot's folder, or in the
		 * temporary folder for a device or standard output), never committed */
		FILE *f;
		const char *tmp;
		r->plot_ix = add_output(r, r->out, r->plot);
		if (!(tmp = outset_temp(r->out, r->plot_ix)) ||
		    !(r->data = outset_new(r->outerr, sizeof r->outerr)))
			fail_with(1, "%s", r->outerr);
		r->msg.len = 0;
		str_add(&r->msg, tmp);
		str_add(&r->msg, ".data");
		r->plot_data_ix = add_output(r, r->data, r->msg.s);
		if (!(f = outset_file(r->data, r->plot_data_ix)))
			fail_with(1, "%s", r->outerr);
		plot_data_start(&r->plot_data, f);
	}
	if (r->strip && plot_have_gnuplot("strip"))
		r->strip_ix = add_output(r, r->out, r->strip);
	if (r->animate && plot_have_gnuplot("animation"))
		r->animate_ix = add_output(r, r->out, r->animate);
	if (r->plot_script) {
		r->script_ix = add_output(r, r->out, r->plot_script);
		if (!(r->pictures.script = outset_file(r->out, r->script_ix)))
			fail_with(1, "%s", r->outerr);
	}
}

static void print_banner(const Run *r)
{
	const RtModel *m = r->model;
	int nm = r->nmethods, n = 2 * m->nq;
	printf("eomsim %s: method %s, ", m->name, nm == 2 ? "both" : m->methods[r->methods[0]].name);
	if (r->opt.integrator == RT_CVODE && rt_nmultipliers(m))
		printf("integrator CVODE (BDF projected onto the constraints, rtol %g, atol %g)",
		       r->opt.rtol, r->opt.atol);
	else if (r->opt.integrator == RT_CVODE)
		printf("integrator CVODE (%s, rtol %g, atol %g)", r->opt.lmm_bdf ? "BDF" : "Adams",
		       r->opt.rtol, r->opt.atol);
	else if (fabs(r->rk4_step - r->opt.step) <= 1e-12 * r->opt.step)
		printf("integrator RK4 (step %g)", r->rk4_step);
	else
		printf("integrator RK4 (step %g: --step %g cut to land on every output time)",
		       r->rk4_step, r->opt.step);
	printf(", t = 0 .. %g every %g", r->t_end, r->every);
	if (r->steps)
		printf(", until %ld events", r->steps);
	putchar('\n');
	printf("%10s", "t");
	for (int i = 0; i < n; i++) {
		const char *suffix = i < m->nq ? "" : "_dot";
		printf(" %*s%s", 13 - (int)strlen(suffix), m->q_names[i % m->nq], suffix);
	}
	printf(" %13s%s\n", "T+V", nm == 2 ? "   |lag - tmt|" : "");
}

/* A row of method j at t from x (the origin and the event's name for a model with events):
 * the energy, its drift (within a step, for a model with events), whether work was done, the
 * CSV.  The energy T+V. */
static double output_row(Run *r, int j, double t, const double *x, const double *origin,
                         const char *event)
{
	const RtModel *m = r->model;
	RtSim *s = &r->sims[j];
	double tv[2];
	m->energy(x, x + m->nq, r->p, tv);
	double e = tv[0] + tv[1];
	r->tmax[j] = fmax(r->tmax[j], fabs(tv[0]));
	r->drift[j] = fmax(r->drift[j], fabs(e - r->e0[j]));
	if (m->power && !r->worked) {
		double P = 0;
		rt_power(s, t, x, &P);
		r->worked = P != 0;
	}
	if (r->csvs[j].f)
		csv_row(r->csvs[j].f, t, x, 2 * m->nq, tv, s->lambda, rt_nmultipliers(m),
		        r->events ? origin : NULL, rt_model_dim(m), event);
	return e;
}

static void print_row(const Run *r, double t, const double *x, double e, const char *tail)
{
	printf("%10.4f", t);
	for (int i = 0; i < 2 * r->model->nq; i++)
		printf(" %13.6g", x[i]);
	printf(" %13.8g%s\n", e, tail);
}

/* Method j from its time to t, through every event on the way (two rows each, before and
 * after, the same t; the energy's reference starts again after each).  0, or 1 when the
 * integration failed or the walker fell (said on stderr). */
static int advance_to(Run *r, int j, double t)
{
	RtSim *s = &r->sims[j];
	RtHit hit;
	int e;
	while (!r->done[j] && (e = rt_sim_advance_events(s, t, &hit)) != 0) {
		if (e < 0) {
			fprintf(stderr, "eomsim: error: %s\n", s->error);
			return 1;
		}
		const char *name = s->method->events[hit.event].name;
		double tv[2];
		output_row(r, j, hit.t, hit.x_before, hit.origin_before, name);
		r->model->energy(s->x, s->x + r->model->nq, r->p, tv);
		r->e0[j] = tv[0] + tv[1];
		output_row(r, j, hit.t, s->x, s->origin, name);
		if (r->nev[j]++ == 0)
			r->t_first[j] = hit.t;
		r->t_last[j] = hit.t;
		r->step_len[j] = hypot(hypot(s->origin[0] - hit.origin_before[0],
		                             s->origin[1] - hit.origin_before[1]),
		                       s->origin[2] - hit.origin_before[2]);
		r->t_done = hit.t;
		if (j == 0 && !r->quiet) {
			char tail[160];
			snprintf(tail, sizeof tail, "   %s (step %ld)", name, r->nev[0]);
			print_row(r, hit.t, s->x, r->e0[0], tail);
		}
		if (r->steps && r->nev[j] >= r->steps)
			r->done[j] = 1;
	}
	return 0;
}

/* Every output time; 0, or 1 when an integration failed (said on stderr). */
static int run(Run *r)
{
	const RtModel *m = r->model;
	int nm = r->nmethods, n = 2 * m->nq;
	if (!r->quiet)
		print_banner(r);
	long nout = (long)floor(r->t_end / r->every + 1e-9);
	if ((double)nout * r->every < r->t_end * (1 - 1e-12))
		nout++;
	r->nout = nout;
	long print_every = nout > 10 ? nout / 10 : 1;
	for (long k = 0; k <= nout; k++) {
		double t = k == nout ? r->t_end : (double)k * r->every;
		double e[RT_NMETHODS];
		int ndone = 0;
		for (int j = 0; j < nm; j++) {
			RtSim *s = &r->sims[j];
			if (k > 0 && advance_to(r, j, t))
				return 1;
			if (r->done[j]) {
				ndone++;
				continue;
			}
			if (k == 0) {
				double tv[2];
				m->energy(s->x, s->x + m->nq, r->p, tv);
				r->e0[j] = tv[0] + tv[1];
			}
			e[j] = output_row(r, j, t, s->x, s->origin, NULL);
		}
		if (ndone == nm) {
			/* every method took its --steps: the plot ends just after the last event */
			plot_data_row(&r->plot_data, &r->pictures, r->t_last[0], r->sims);
			break;
		}
		r->t_done = t;
		if (ndone)
			continue;   /* the others go on alone to their last step */
		plot_data_row(&r->plot_data, &r->pictures, t, r->sims);
		double d = 0;
		if (nm == 2)
			for (int i = 0; i < n; i++)
				d = fmax(d, fabs(r->sims[0].x[i] - r->sims[1].x[i]));
		if (d > r->maxdiff) {
			r->maxdiff = d;
			r->maxdiff_t = t;
		}
		if (!r->quiet && (k % print_every == 0 || k == nout)) {
			char tail[64] = "";
			if (nm == 2)
				snprintf(tail, sizeof tail, "   %.3g", d);
			print_row(r, t, r->sims[0].x, e[0], tail);
		}
		r->nout = k;
	}
	return 0;
}

static void print_state(const RtModel *m, const char *label, const double *x)
{
	int pad = 9 - (int)strlen(label);
	printf("final state (%s):%*s", label, pad > 0 ? pad : 0, "");
	for (int i = 0; i < 2 * m->nq; i++)
		printf("%s%s%s = %.10g", i ? ", " : "", m->q_names[i % m->nq], i < m->nq ? "" : "_dot",
		       x[i]);
	putchar('\n');
}

/* A line per constraint: how far each method's final state is off it, |phi| and |Phi_q qd|,
 * then |A qd| for each velocity constraint. */
static void print_constraints(const Run *r)
{
	const RtModel *m = r->model;
	int nc = m->nconstraints;
	double *phi = calloc(2 * (size_t)nc + 1, sizeof *phi);
	if (!phi)
		return;
	for (int a = 0; a < nc; a++) {
		printf("constraint %s at the end:", m->constraint_names[a]);
		for (int j = 0; j < r->nmethods; j++) {
			rt_constrained_residuals(&r->sims[j], phi, phi + nc);
			printf("%s %s |phi| = %.2g, |phi_dot| = %.2g", j ? ";" : "",
			       m->methods[r->methods[j]].name, fabs(phi[a]), fabs(phi[nc + a]));
		}
		putchar('\n');
	}
	free(phi);
	int nv = m->nvelocity;
	double *aqd = calloc((size_t)nv + 1, sizeof *aqd);
	for (int a = 0; a < nv && aqd; a++) {
		printf("constraint %s at the end:", m->velocity_names[a]);
		for (int j = 0; j < r->nmethods; j++) {
			rt_velocity_residuals(&r->sims[j], aqd);
			printf("%s %s |A qd| = %.2g", j ? ";" : "", m->methods[r->methods[j]].name,
			       fabs(aqd[a]));
		}
		putchar('\n');
	}
	free(aqd);
}

static void print_summary(const Run *r)
{
	const RtModel *m = r->model;
	int nm = r->nmethods;
	if (r->quiet)
		return;
	for (int j = 0; j < nm; j++)
		print_state(m, m->methods[r->methods[j]].name, r->sims[j].x);
	printf("energy drift (largest |T+V - E0| / max(|E0|, max T)%s):",
	       r->events ? ", E0 again after every event" : "");
	for (int j = 0; j < nm; j++)
		printf(" %s %.3g", m->methods[r->methods[j]].name,
		       r->drift[j] / fmax(fmax(fabs(r->e0[j]), r->tmax[j]), 1e-300));
	if (r->worked)
		printf(" (expected: the model's damping, forces or inputs do work; --plot draws the "
		       "balance T+V-E0-W)");
	putchar('\n');
	print_constraints(r);
	if (nm == 2 && r->maxdiff > 0)
		printf("Lagrange-TMT difference: largest %.3g over %ld output times (at t = %g)\n",
		       r->maxdiff, r->nout + 1, r->maxdiff_t);
	else if (nm == 2)
		printf("Lagrange-TMT difference: 0 at all %ld output times (identical trajectories)\n",
		       r->nout + 1);
	for (int j = 0; j < nm && r->events; j++) {
		const char *name = m->methods[r->methods[j]].name;
		const RtSim *s = &r->sims[j];
		printf("steps (%s): %ld", name, r->nev[j]);
		if (r->steps && r->nev[j] < r->steps)
			printf(r->t_end_given ? " of the %ld asked (--t-end %g reached)"
			       : " of the %ld asked (t = %g reached: the end without --t-end)", r->steps,
			       r->t_end);
		if (r->nev[j] >= 2)
			printf(", mean step period %.10g s", (r->t_last[j] - r->t_first[j]) /
			       (double)(r->nev[j] - 1));
		if (r->nev[j] >= 1)
			printf(", last step length %.10g (at t = %.10g)", r->step_len[j], r->t_last[j]);
		if (rt_model_dim(r->model) == 3)
			printf(", origin at (%.10g, %.10g, %.10g)\n", s->origin[0], s->origin[1],
			       s->origin[2]);
		else
			printf(", origin at (%.10g, %.10g)\n", s->origin[0], s->origin[1]);
	}
	for (int j = 0; j < nm; j++) {
		const RtStats *s = &r->sims[j].stats;
		char roots[160] = "";
		if (r->events)
			snprintf(roots, sizeof roots, ", %ld events, %ld roots passed, %ld root function "
			         "evaluations", s->events, s->roots_passed, s->root_evals);
		if (r->opt.integrator == RT_CVODE)
		{
			char jac[160];
			if (s->analytic_jac)
				snprintf(jac, sizeof jac, "analytic Jacobian");
			else if (rt_nmultipliers(m))
				snprintf(jac, sizeof jac, "%ld rhs for them: difference quotients, the "
				         "generated code has no second derivatives of the constraints",
				         s->lin_rhs_evals);
			else
				snprintf(jac, sizeof jac, "%ld rhs for them", s->lin_rhs_evals);
			printf("CVODE statistics (%s): %ld steps, %ld rhs evaluations, %ld Jacobian "
			       "evaluations (%s), %ld error test failures, %ld nonlinear "
			       "iterations, %ld convergence failures, last order %d, last step %.3g%s\n",
			       m->methods[r->methods[j]].name, s->steps, s->rhs_evals, s->jac_evals,
			       jac, s->err_test_fails, s->nonlin_iters, s->nonlin_fails,
			       s->order, s->last_step, roots);
		} else
			printf("RK4 statistics (%s): %ld steps, %ld rhs evaluations%s\n",
			       m->methods[r->methods[j]].name, s->steps, s->rhs_evals, roots);
	}
}

/* The summary, the pictures and the commit of every file, or of the CSVs alone after a failed
 * integration.  The exit status. */
static int report(Run *r, int failed)
{
	const RtModel *m = r->model;
	char esc[1024];
	int status = failed;
	for (int j = 0; j < r->nmethods && r->csvs[j].f; j++) {
		Csv *c = &r->csvs[j];
		c->f = NULL;
		if (!outset_temp(c->set, c->ix)) {
			fprintf(stderr, "eomsim: error: %s\n", r->outerr);
			return 1;
		}
	}
	int *pics[] = {&r->plot_ix, &r->strip_ix, &r->animate_ix, &r->script_ix};
	if (failed) {
		for (int k = 0; k < 4; k++)
			if (*pics[k] >= 0)
				outset_drop(r->out, *pics[k]);
		for (int k = 0; k < 4; k++)
			*pics[k] = -1;
	} else {
		print_summary(r);
		const char *tmp, *data;
		/* a walk that took its --steps ends at the last of them: so do the pictures */
		if (r->events && r->t_done > 0 && r->t_done < r->pictures.t_end)
			r->pictures.t_end = r->t_done;
		if (r->plot_ix >= 0) {
			if (!(data = outset_temp(r->data, r->plot_data_ix)) ||
			    !(tmp = outset_temp(r->out, r->plot_ix)) ||
			    plot_draw(&r->pictures, &r->plot_data, data, tmp, r->plot) ||
			    !plot_wrote(tmp, r->plot))
				status = 1;
		}
		if ((r->strip_ix >= 0 || r->animate_ix >= 0) && !status &&
		    plot_sample(&r->pictures, &r->frames, r->strip_ix >= 0, r->animate_ix >= 0))
			status = 1;
		if (r->strip_ix >= 0 && !status) {
			if (!(tmp = outset_temp(r->out, r->strip_ix)) ||
			    plot_strip(&r->pictures, &r->frames, tmp, r->strip) || !plot_wrote(tmp, r->strip))
				status = 1;
		}
		if (r->animate_ix >= 0 && !status) {
			if (!(tmp = outset_temp(r->out, r->animate_ix)) ||
			    plot_animate(&r->pictures, &r->frames, tmp, r->animate) ||
			    !plot_wrote(tmp, r->animate))
				status = 1;
		}
		if (status)
			return status;    /* cleanup removes every temporary: no file changes */
	}
	if (failed)
		outset_nowait(r->out);    /* a FIFO without a reader is not waited for */
	if (outset_commit(r->out)) {
		fprintf(stderr, "eomsim: error: %s\n", r->outerr);
		return 1;
	}
	for (int j = 0; j < r->nmethods && r->csv; j++) {
		const char *target = outset_target(r->out, r->csvs[j].ix);
		if (failed)
			fprintf(stderr, "eomsim: %s is incomplete: it holds the trajectory up to t = %.17g\n",
			        outset_escape(esc, sizeof esc, target), r->t_done);
		else if (!r->quiet)
			printf("wrote %s (%s)\n", target, m->methods[r->methods[j]].name);
	}
	if (r->plot_ix >= 0 && !r->quiet)
		printf("wrote %s\n", r->plot);
	if (r->strip_ix >= 0 && !r->quiet) {
		printf("wrote %s (%d snapshots at t =", r->strip, r->frames.nsnap);
		for (int k = 0; k < r->frames.nsnap; k++)
			printf(" %.6g", r->frames.snap_t[k]);
		printf(")\n");
	}
	if (r->animate_ix >= 0 && !r->quiet)
		printf("wrote %s (%d frames every %g s)\n", r->animate, r->frames.nframes,
		       r->frames.frame_dt);
	if (r->script_ix >= 0 && !r->quiet)
		printf("wrote %s\n", r->plot_script);
	return status;
}

/* --gait, --sweep: gaitcmd.c's command; the JSON, the sweep's tables and its PNG through the
 * output set (the diagram's points in the --csv FILE with _bif before its extension). */
static int gait(Run *r)
{
	const RtModel *m = r->model;
	RtSweepOptions so;
	rt_sweep_defaults(&so);
	if (r->gait_budget > 0)
		so.newton.cpu_time = r->gait_budget;
	if (r->gait_evals > 0)
		so.newton.max_evals = r->gait_evals;
	so.from = r->sweep[0];
	so.to = r->sweep[1];
	so.step = r->sweep[2];
	GaitCommand c = {.event = r->event, .sweep_param = r->sweep_param, .so = &so,
	                 .other = r->nmethods == 2 ? r->methods[1] : -1,
	                 .progress = r->quiet ? 0 : -1};
	if (r->json && !(c.json = outset_file(r->out, add_output(r, r->out, r->json))))
		fail_with(1, "%s", r->outerr);
	if (r->csv) {
		if (!(c.table = outset_file(r->out, add_output(r, r->out, r->csv))))
			fail_with(1, "%s", r->outerr);
		int ix = add_output(r, r->out, csv_name(&r->msg, r->csv, 1, "bif"));
		if (!(c.brute = outset_file(r->out, ix)))
			fail_with(1, "%s", r->outerr);
	}
	if (r->plot && plot_have_gnuplot("the bifurcation diagram") &&
	    !(c.png = outset_temp(r->out, add_output(r, r->out, r->plot))))
		fail_with(1, "%s", r->outerr);
	int status = gaitcmd_run(r->quiet ? NULL : stdout, m, r->methods[0], r->p, r->u, r->q0,
	                         r->qd0, &r->opt, &c);
	if (status) {
		outset_abort(r->out);
		return status;
	}
	if (outset_commit(r->out)) {
		fprintf(stderr, "eomsim: error: %s\n", r->outerr);
		return 1;
	}
	return 0;
}

int main(int argc, char **argv)
{
	static Run r;
	current = &r;
	setup(&r, argc, argv);
	int status = r.linearize ? linearize(&r) : r.gait ? gait(&r) : report(&r, run(&r));
	cleanup(&r);
	return status;
}
