/*
 * main.c: the eomgen command.
 *
 * Requires: the command line; opttab.h, through which the option table below also makes
 * --help and eomgen(1)'s option list (eomgen --man).  Produces: the options of one run, handed
 * to the pipeline (pipeline.c), which reads the model, derives it both ways, checks and writes the C files;
 * the exit status (0, 1 for the model's errors or differing cells under --check, 2 for usage).
 */
#include "eomgen.h"
#include "home.h"
#include "opttab.h"
#include "outset.h"

#include <errno.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

static const RealType real_double = {"double", ""};
static const RealType real_float = {"float", "f"};

/* The options, one table from which the parser below, --help and the OPTIONS section of
 * eomgen(1) (eomgen --man, spliced into eomgen.1.in by the Makefile) are all made.
 * ORDER: gen_options, the switch in eomgen(). */
typedef enum {
	GO_OUT, GO_CHECK, GO_PRINT, GO_REAL, GO_TEMPLATES, GO_BAKE, GO_INCLUDE, GO_REGISTRY,
	GO_FORM, GO_ACCEL, GO_TIME_LIMIT, GO_MAX_MEMORY, GO_DUMP, GO_DUMP_ALL, GO_VERSION, GO_HELP, GO_MAN,
	GO_COUNT
} GenOpt;

#define FLAG(n, h, m) {.name = n, .help = h, .man = m}
#define VALUE(n, a, h, m) {.name = n, .arg = a, .value = 1, .help = h, .man = m}

static const OptSpec gen_options[GO_COUNT] = {
	[GO_OUT] = VALUE("-o", "DIR",
		"write the generated files into DIR (default: generated)",
		"Write the files into \\fIDIR\\fR (default \\fBgenerated\\fR), created when missing.  The files "
		"change all together or not at all; a file of \\fIDIR\\fR that is a FIFO or a device (or a "
		"link of the user's or root's to one) is written through, never replaced."),
	[GO_CHECK] = FLAG("--check",
		"compare the two derivations cell by cell, write nothing;\n"
		"exit 0 when all cells agree, 1 when any differ",
		"Compare the two derivations and print the table; write nothing.  Exit 0 when every "
		"cell agrees, 1 when any differs."),
	[GO_PRINT] = VALUE("--print", "text|latex",
		"print M and F cell by cell in readable form, write nothing",
		"Print every cell of M and F from the canonical form, write nothing: \\fBtext\\fR "
		"expands each into terms with the model's names, grouped by their sine or cosine, "
		"velocities as \\fINAME\\fR_dot, and reads back as the model language (with "
		"dot(\\fINAME\\fR) for \\fINAME\\fR_dot), then the ground and the events; "
		"\\fBlatex\\fR prints the same as two bmatrix blocks (amsmath), velocities as "
		"\\edot{\\ealpha} and Greek names as Greek letters.  When the two derivations "
		"differ, a warning says in how many cells, and the Lagrange form is printed."),
	[GO_REAL] = VALUE("--real", "double|float",
		"the real type of the generated code (default: double)",
		"The real type of the generated code (default double)."),
	[GO_TEMPLATES] = VALUE("--templates", "DIR",
		"read the file templates from DIR (default: the install's\n"
		"share/eomgen/templates beside bin/, else the source tree's)",
		"Read the file templates from \\fIDIR\\fR.  Without it, eomgen uses "
		"\\fIBIN\\fB/../share/eomgen/templates\\fR beside its own program (so a moved install "
		"works), else the source tree's \\fBtemplates\\fR."),
	[GO_BAKE] = VALUE("--bake", "NAME=VALUE[,NAME=VALUE...]",
		"fold these parameters into constants",
		"Fold these parameters into constants: exact decimal numbers, with an optional sign, "
		"that fit a 64-bit rational."),
	[GO_INCLUDE] = VALUE("--include", "FILE",
		"add #include \"FILE\" to the generated headers (repeatable)",
		"Add \\fB#include \"\\fIFILE\\fB\"\\fR to the generated headers (repeatable); "
		"\\fIFILE\\fR is printable, without quotes or backslashes."),
	[GO_REGISTRY] = {.name = "--registry", .arg = "MODEL...",
		.help = "write DIR/eom_models.c, the runtime's table of these models",
		.man = "Write \\fIDIR\\fB/eom_models.c\\fR, the runtime's table of the models given (each "
		       "in a file named after its model line).  Refused, naming both models and the "
		       "name, when a name that one model's generated files define (a function, table, "
		       "macro or file) is also one of another's."},
	[GO_FORM] = VALUE("--form", "auto|canonical|structured",
		"how the cells are simplified and proven equal (default: auto)",
		"How the cells are simplified and the two derivations proven equal.  \\fBcanonical\\fR "
		"expands every cell into the canonical form (a unique sum of terms; sin and cos of "
		"single angles, sin^2 + cos^2 = 1 and the orthogonality of the rotations applied) and "
		"compares the forms.  \\fBstructured\\fR keeps the cells as derived (products of "
		"rotations stay products, shared through the DAG) and compares them by exact arithmetic "
		"modulo the prime 2^61-1 at random points, which proves a difference and bounds the "
		"chance of a wrong agreement (printed by \\fB--check\\fR); cells with functions other "
		"than sin and cos are compared in floating point.  \\fBauto\\fR (the default) takes "
		"the structured form for a 3-D model with a body whose orientation composes more than "
		"four rotations that move with the coordinates (each doubles the expanded terms below "
		"it: past four the structured cells are the shorter, the bicycle's 2206 operations "
		"against 8301), and the canonical form otherwise."),
	[GO_ACCEL] = VALUE("--accel", "auto|solve|recursion",
		"how the TMT file's accel solves M qdd = F (default: auto)",
		"How the TMT file's \\fBaccel\\fR solves M qdd = F (the Lagrange file's always takes "
		"the solve).  \\fBsolve\\fR: M and F by dynamics, then an unrolled L D L' factorisation "
		"over M's nonzero pattern.  \\fBrecursion\\fR: the articulated-body recursion "
		"(Featherstone's algorithm, emitted flat) over the model's tree of bodies, planar or "
		"3-D, found from their coordinates: each body's parent the one whose coordinates are "
		"the largest part of its own, the rest its joint's (none to the body's freedoms), and "
		"the parent's velocity carried over rigidly (absolute angles allowed in the plane); its "
		"operations grow as the number of bodies, where the solve's grow as the cube of the "
		"coordinates.  Refused, with the reason, for a model that is not such a tree (a closed "
		"loop's coordinates, a coordinate two branches share).  \\fBauto\\fR (the default) "
		"takes the recursion where it serves the model and costs fewer operations (a planar "
		"chain of 10 links or more, a spatial chain of 10 rods), for models of 4 coordinates "
		"or more.  The recursion's result is checked against M and F at random points before "
		"it is written; \\fB--check\\fR says when it is taken."),
	[GO_TIME_LIMIT] = VALUE("--time-limit", "S",
		"stop with an error after S seconds (default 60; 0: none)",
		"Stop with an error after \\fIS\\fR seconds (default 60; 0: none)."),
	[GO_MAX_MEMORY] = VALUE("--max-memory", "MIB",
		"stop with an error past MIB MiB of expressions (default 3072)",
		"Stop with an error past \\fIMIB\\fR MiB of expressions (default 3072)."),
	[GO_DUMP] = FLAG("-d",
		"print the DAG's size and the CPU time after each phase",
		"Print the size of the expression DAG and the CPU time so far after each phase (on "
		"stderr)."),
	[GO_DUMP_ALL] = FLAG("-dd",
		"and every cell of M and F in canonical form",
		"As -d, and every cell of M and F in canonical form."),
	[GO_VERSION] = FLAG("--version",
		"the version",
		"Print the version and exit."),
	[GO_HELP] = {.name = "--help", .alias = "-h",
		.help = "this text",
		.man = "Print the options and exit."},
	[GO_MAN] = FLAG("--man",
		"the options in troff, as in eomgen(1)",
		"Print this section of the manual page, OPTIONS, in troff and exit: the build makes "
		"the page from it, so that the page and --help list the same options."),
};

static NORETURN void usage(int status)
{
	FILE *f = status ? stderr : stdout;
	fputs("usage: eomgen [options] MODEL   (MODEL '-': the model on standard input)\n", f);
	opt_help(f, gen_options, GO_COUNT, (OptLayout){19, 2});
	exit(status);
}

/* The index of v among an option's names, in the order of its enum (PrintStyle, ORDER Form,
 * ORDER Accel), or the error that names them all. */
static int choice(const char *opt, const char *v, const char *const *names)
{
	int n = 0;
	for (; names[n]; n++)
		if (v && !strcmp(v, names[n]))
			return n;
	fprintf(stderr, "eomgen: %s takes ", opt);
	for (int k = 0; k < n; k++)
		fprintf(stderr, "%s%s", names[k], k == n - 1 ? "" : k == n - 2 ? " or " : ", ");
	fprintf(stderr, ", not '%s'\n", v ? v : "");
	usage(2);
}

/* An option's value, or the error that it has none. */
static const char *need(const char *opt, const char *v)
{
	if (!v) {
		fprintf(stderr, "eomgen: %s needs a value\n", opt);
		usage(2);
	}
	return v;
}

/* "l=1,m=-0.5": exact decimal values as number_parse reads them, with an optional sign; a
 * malformed list is a usage error. */
static int parse_bake(const char *arg, Bake **bake, int n)
{
	char *s = arena_strndup(arg, strlen(arg));
	for (char *tok = s, *next; tok; tok = next) {   /* every field, empty ones too */
		next = strchr(tok, ',');
		if (next)
			*next++ = 0;
		char *eq = strchr(tok, '=');
		const char *v = eq ? eq + 1 : "";
		const char *why = "no '=' between a name and a number";
		Number num;
		if (eq && eq == tok)
			why = "no name before '='";
		else if (eq && number_parse(v, strlen(v), NUMBER_SIGN, &num, &why) == NUMBER_OK)
			why = num.exact ? NULL : "the number does not fit an exact 64-bit rational";
		if (why) {
			fprintf(stderr, "eomgen: --bake takes NAME=NUMBER[,NAME=NUMBER...], not '%s' (%s)\n",
			        tok, why);
			exit(2);
		}
		*eq = 0;
		Bake *nb = arena_alloc(sizeof *nb * (size_t)(n + 1));
		if (n)
			memcpy(nb, *bake, sizeof *nb * (size_t)n);
		nb[n] = (Bake){tok, v, rat(num.num, num.den), 0};
		*bake = nb;
		n++;
	}
	return n;
}

/* A header name for #include "...": printable, without quotes or backslashes. */
static void add_include(Str *s, const char *file)
{
	for (const char *c = file; *c; c++)
		if (*c < 32 || *c > 126 || *c == '"' || *c == '\\') {
			fprintf(stderr, "eomgen: --include: '%s' is not a plain header name\n", file);
			exit(2);
		}
	if (!*file) {
		fprintf(stderr, "eomgen: --include needs a header name\n");
		exit(2);
	}
	str_printf(s, "#include \"%s\"\n", file);
}

/* The -o folder, checked before any work: created when missing (with its parents), refused
 * with the reason when it cannot be one. */
static int prepare_outdir(const char *dir)
{
	char shown[512];
	struct stat st;
	if (!*dir) {
		fprintf(stderr, "eomgen: error: -o needs a folder name, not an empty one\n");
		return 0;
	}
	if (stat(dir, &st) == 0) {
		if (S_ISDIR(st.st_mode))
			return 1;
		errno = ENOTDIR;
	} else if (errno == ENOENT) {
		char *p = arena_strndup(dir, strlen(dir));
		for (char *c = p + 1;; c++) {
			if (*c && *c != '/')
				continue;
			char keep = *c;
			*c = 0;
			if (mkdir(p, 0777) != 0 && errno != EEXIST)
				break;
			*c = keep;
			if (!keep)
				return 1;
		}
	}
	fprintf(stderr, "eomgen: error: cannot use '%s' as the output folder: %s\n",
	        outset_escape(shown, sizeof shown, dir), strerror(errno));
	return 0;
}

typedef struct {
	int argc;
	char **argv;
	int status;
} Args;

static int eomgen(int argc, char **argv);

static void *thread_main(void *p)
{
	Args *a = p;
	a->status = eomgen(a->argc, a->argv);
	return NULL;
}

/* The phases recurse over expressions whose depth the reader bounds (EX_MAX_DEPTH), and a
 * derivative is deeper than its expression: they run on a stack sized for that, not the
 * default 8 MiB. */
int main(int argc, char **argv)
{
	Args a = {argc, argv, 0};
	pthread_attr_t attr;
	pthread_t th;
	if (pthread_attr_init(&attr) || pthread_attr_setstacksize(&attr, (size_t)1 << 30) ||
	    pthread_create(&th, &attr, thread_main, &a) || pthread_join(th, NULL))
		return eomgen(argc, argv);
	return a.status;
}

/* Standard input, whole, in the arena: the model '-'. */
static char *read_stdin(size_t *len)
{
	size_t cap = 65536, n = 0, got;
	char *text = arena_alloc(cap + 1);
	while ((got = fread(text + n, 1, cap - n, stdin)) > 0) {
		n += got;
		if (n == cap) {
			char *t = arena_alloc(2 * cap + 1);
			memcpy(t, text, n);
			text = t;
			cap *= 2;
		}
	}
	if (ferror(stdin)) {
		fprintf(stderr, "eomgen: error: cannot read the model from standard input: %s\n",
		        strerror(errno));
		exit(1);
	}
	text[n] = 0;
	*len = n;
	return text;
}

static int eomgen(int argc, char **argv)
{
	char tmplbuf[4096];
	const char *outdir = "generated", *tmpldir = home_templates(tmplbuf, sizeof tmplbuf);
	const RealType *rt = &real_double;
	int check = 0, print = 0, dump = 0, registry = 0, form = FORM_AUTO, nmodels = 0, nbake = 0;
	int accel = ACCEL_AUTO;
	Bake *bake = NULL;
	Str includes = {0};
	unsigned time_limit = 60;
	const char **models = arena_alloc(sizeof *models * (size_t)argc);
	for (int i = 1; i < argc; i++) {
		const char *a = argv[i];
		if (a[0] != '-' || !a[1]) {
			models[nmodels++] = a;
			continue;
		}
		int o = opt_find(gen_options, GO_COUNT, a);
		if (o < 0) {
			fprintf(stderr, "eomgen: unknown option '%s'\n", a);
			usage(2);
		}
		const char *v = gen_options[o].value && i + 1 < argc ? argv[++i] : NULL;
		switch ((GenOpt)o) {
		case GO_HELP:
			usage(0);
		case GO_MAN:
			opt_man(stdout, gen_options, GO_COUNT);
			exit(0);
		case GO_VERSION:
			printf("eomgen %s\n", home_version);
			exit(0);
		case GO_CHECK:
			check = 1;
			break;
		case GO_PRINT:
			print = 1 + choice("--print", v, (const char *[]){"text", "latex", NULL});
			break;
		case GO_FORM:
			form = choice("--form", v, (const char *[]){"auto", "canonical", "structured", NULL});
			break;
		case GO_ACCEL:
			accel = choice("--accel", v, (const char *[]){"auto", "solve", "recursion", NULL});
			break;
		case GO_DUMP:
			dump = 1;
			break;
		case GO_DUMP_ALL:
			dump = 2;
			break;
		case GO_REGISTRY:
			registry = 1;
			break;
		case GO_TIME_LIMIT:
		case GO_MAX_MEMORY: {
			char *end = NULL;
			long n = v ? strtol(v, &end, 10) : -1;
			if (!v || *end || n < 0 || n > 1000000) {
				fprintf(stderr, "eomgen: %s takes a whole number\n", a);
				usage(2);
			}
			if (o == GO_TIME_LIMIT)
				time_limit = (unsigned)n;
			else
				util_max_memory = (size_t)n << 20;
			break;
		}
		case GO_BAKE:
			nbake = parse_bake(need(a, v), &bake, nbake);
			break;
		case GO_INCLUDE:
			add_include(&includes, need(a, v));
			break;
		case GO_OUT:
			outdir = need(a, v);
			break;
		case GO_TEMPLATES:
			tmpldir = need(a, v);
			break;
		case GO_REAL:
			if (!strcmp(need(a, v), "double"))
				rt = &real_double;
			else if (!strcmp(v, "float"))
				rt = &real_float;
			else {
				fprintf(stderr, "eomgen: --real takes double or float, not '%s'\n", v);
				usage(2);
			}
			break;
		case GO_COUNT:
			break;
		}
	}
	if (!check && !print && !prepare_outdir(outdir))
		return 1;
	util_time_limit(time_limit);
	EmitOpts eo = {outdir, tmpldir, rt, dump, includes.buf ? includes.buf : ""};
	if (registry)
		return pipeline_registry(models, nmodels, &eo);
	if (nmodels != 1) {
		if (nmodels)
			fprintf(stderr, "eomgen: one model at a time ('%s' and '%s')\n", models[0],
			        models[1]);
		usage(2);
	}
	PipeOpts po = {.path = models[0], .bake = bake, .nbake = nbake, .dump = dump, .form = form,
	               .accel = accel,
	               .check_only = check || print, .emit = check || print ? NULL : &eo};
	if (!strcmp(models[0], "-")) {
		po.path = "<stdin>";
		po.text = read_stdin(&po.len);
	}
	Pipe p;
	int status = pipeline_run(&po, &p);
	if (status)
		return status;
	if (check) {
		check_print(stdout, p.m, &p.lag, &p.tmt, &p.clag, &p.check);
		event_check_print(stdout, p.m);
		jac_check_print(stdout, &p.clag, &p.ctmt, &p.jcheck);
		if (p.forces_as_derived)
			printf("the TMT file prints its forces as derived, %ld operations against %ld for the "
			       "canonical cells (their canonical forms are the cells compared above): its "
			       "forces, dynamics and accel differ in text from the Lagrange file's\n",
			       p.forces_cost[0], p.forces_cost[1]);
		if (p.accel_by_aba)
			printf("the TMT file's accel is the articulated-body recursion over the model's tree, "
			       "%ld operations against %ld for dynamics and the L D L' solve (it agrees with M "
			       "and F at random points): its accel differs in text from the Lagrange file's\n",
			       p.accel_cost[0], p.accel_cost[1]);
	}
	if (print) {
		if (p.check.differ)
			fprintf(stderr, "eomgen: warning: the two derivations differ in %d cells; the "
			        "Lagrange form is printed (eomgen --check for the table)\n", p.check.differ);
		print_eom(stdout, p.m, &p.clag, (PrintStyle)(print - 1));
	}
	status = check && (p.check.differ || p.jcheck.differ) ? 1 : 0;
	engine_free();
	return status;
}
