/*
 * main.c: the eomgen command.
 *
 * Reads one model, derives its equations of motion by Lagrange's equations and by the TMT method,
 * brings every cell of both to canonical form, checks that they agree, and writes the C files.
 */
#include "eomgen.h"

#include <pthread.h>
#include <stdlib.h>
#include <string.h>

#ifndef EOMGEN_TEMPLATES
#define EOMGEN_TEMPLATES "templates"
#endif

static const RealType real_double = {"double", ""};
static const RealType real_float = {"float", "f"};

static NORETURN void usage(int status)
{
	FILE *f = status ? stderr : stdout;
	fputs("usage: eomgen [options] MODEL\n"
	      "  -o DIR             write the generated files into DIR (default: generated)\n"
	      "  --check            compare the two derivations cell by cell, write nothing;\n"
	      "                     exit 0 when all cells agree, 1 when any differ\n"
	      "  --real double|float  the real type of the generated code (default: double)\n"
	      "  --templates DIR    read the file templates from DIR\n"
	      "  --bake NAME=VALUE[,NAME=VALUE...]  fold these parameters into constants\n"
	      "  --include FILE     add #include \"FILE\" to the generated headers (repeatable)\n"
	      "  --registry MODEL...  write DIR/eom_models.c, the runtime's table of these models\n"
	      "  --time-limit S     stop with an error after S seconds (default 60; 0: none)\n"
	      "  --max-memory MIB   stop with an error past MIB MiB of expressions (default 3072)\n"
	      "  -d                 print the size of the DAG after each phase\n"
	      "  -dd                and every cell of M and F in canonical form\n"
	      "  -h, --help         this text\n", f);
	exit(status);
}

/* "l=1,m=-0.5": exact decimal values; a malformed list is a usage error. */
static int parse_bake(const char *arg, Bake **bake, int n)
{
	char *s = arena_strndup(arg, strlen(arg));
	for (char *tok = strtok(s, ","); tok; tok = strtok(NULL, ",")) {
		char *eq = strchr(tok, '=');
		const char *v = eq ? eq + 1 : "";
		int neg = *v == '-';
		Rat r;
		if (!eq || eq == tok || !rat_from_decimal(v + neg, strlen(v + neg), &r) || !v[neg] ||
		    strspn(v + neg, "0123456789.eE+-") != strlen(v + neg)) {
			fprintf(stderr, "eomgen: --bake takes NAME=NUMBER[,NAME=NUMBER...], not '%s'\n", tok);
			exit(2);
		}
		*eq = 0;
		Bake *nb = arena_alloc(sizeof *nb * (size_t)(n + 1));
		if (n)
			memcpy(nb, *bake, sizeof *nb * (size_t)n);
		nb[n] = (Bake){tok, v, neg ? rat_neg(r) : r, 0};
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

static Eom copy_eom(const Eom *e)
{
	Eom c = *e;
	size_t n = (size_t)e->n;
	c.M = arena_alloc(sizeof(Node *) * n * n);
	c.F = arena_alloc(sizeof(Node *) * n);
	memcpy(c.M, e->M, sizeof(Node *) * n * n);
	memcpy(c.F, e->F, sizeof(Node *) * n);
	return c;
}

static void dump_cells(const Model *m, const Eom *e)
{
	for (int i = 0; i < e->n * e->n + e->n; i++) {
		int r = i < e->n * e->n ? i / e->n : i - e->n * e->n;
		if (i < e->n * e->n)
			fprintf(stderr, "M[%s,%s] = ", ex_sym_info(m->q[r].sym)->name,
			        ex_sym_info(m->q[i % e->n].sym)->name);
		else
			fprintf(stderr, "F[%s] = ", ex_sym_info(m->q[r].sym)->name);
		ex_print(stderr, i < e->n * e->n ? e->M[i] : e->F[r]);
		fputc('\n', stderr);
	}
}

static void phase(int dump, const char *name)
{
	if (dump)
		fprintf(stderr, "eomgen: after %-9s %10u nodes, %8.1f MiB\n", name, ex_count(),
		        (double)arena_used() / (1 << 20));
}

/* The registry names each model by its model line, which must match its file name, so that the
 * runtime's name for models/foo.model is foo. */
static int write_registry(const char **paths, int n, const char *outdir, const char *tmpldir,
                          const RealType *rt)
{
	const char **names = arena_alloc(sizeof *names * (size_t)(n ? n : 1));
	for (int i = 0; i < n; i++) {
		ex_init();
		Model *m = read_model(paths[i], NULL, 0);
		const char *base = strrchr(paths[i], '/');
		base = base ? base + 1 : paths[i];
		size_t len = strlen(base);
		if (len > 6 && !strcmp(base + len - 6, ".model"))
			len -= 6;
		if (strlen(m->name) != len || strncmp(m->name, base, len))
			fatal_at(m->name_loc, "model '%s' must be in a file named %s.model", m->name,
			         m->name);
		names[i] = m->name;
	}
	emit_registry_check(names, paths, n);
	EmitOpts eo = {outdir, tmpldir, rt, 0, ""};
	emit_registry(names, n, &eo);
	util_flush_warnings();
	engine_free();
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

static int eomgen(int argc, char **argv)
{
	const char *model = NULL, *outdir = "generated", *tmpldir = EOMGEN_TEMPLATES;
	const RealType *rt = &real_double;
	int check = 0, dump = 0, registry = 0, nmodels = 0, nbake = 0;
	Bake *bake = NULL;
	Str includes = {0};
	unsigned time_limit = 60;
	const char **models = arena_alloc(sizeof *models * (size_t)argc);
	for (int i = 1; i < argc; i++) {
		const char *a = argv[i];
		if (!strcmp(a, "-h") || !strcmp(a, "--help"))
			usage(0);
		else if (!strcmp(a, "--check"))
			check = 1;
		else if (!strcmp(a, "-d"))
			dump = 1;
		else if (!strcmp(a, "-dd"))
			dump = 2;
		else if (!strcmp(a, "--registry"))
			registry = 1;
		else if (!strcmp(a, "--time-limit") || !strcmp(a, "--max-memory")) {
			char *end;
			long v = i + 1 < argc ? strtol(argv[i + 1], &end, 10) : -1;
			if (i + 1 == argc || *end || v < 0 || v > 1000000) {
				fprintf(stderr, "eomgen: %s takes a whole number\n", a);
				usage(2);
			}
			i++;
			if (!strcmp(a, "--time-limit"))
				time_limit = (unsigned)v;
			else
				util_max_memory = (size_t)v << 20;
		} else if (!strcmp(a, "--bake") || !strcmp(a, "--include")) {
			if (i + 1 == argc) {
				fprintf(stderr, "eomgen: %s needs a value\n", a);
				usage(2);
			}
			if (!strcmp(a, "--bake"))
				nbake = parse_bake(argv[++i], &bake, nbake);
			else
				add_include(&includes, argv[++i]);
		} else if (!strcmp(a, "-o") || !strcmp(a, "--templates") || !strcmp(a, "--real")) {
			if (i + 1 == argc) {
				fprintf(stderr, "eomgen: %s needs a value\n", a);
				usage(2);
			}
			const char *v = argv[++i];
			if (!strcmp(a, "-o"))
				outdir = v;
			else if (!strcmp(a, "--templates"))
				tmpldir = v;
			else if (!strcmp(v, "double"))
				rt = &real_double;
			else if (!strcmp(v, "float"))
				rt = &real_float;
			else {
				fprintf(stderr, "eomgen: --real takes double or float, not '%s'\n", v);
				usage(2);
			}
		} else if (a[0] == '-' && a[1]) {
			fprintf(stderr, "eomgen: unknown option '%s'\n", a);
			usage(2);
		} else {
			models[nmodels++] = a;
		}
	}
	util_time_limit(time_limit);
	if (registry)
		return write_registry(models, nmodels, outdir, tmpldir, rt);
	if (nmodels != 1) {
		if (nmodels)
			fprintf(stderr, "eomgen: one model at a time ('%s' and '%s')\n", models[0],
			        models[1]);
		usage(2);
	}
	model = models[0];

	ex_init();
	Model *m = read_model(model, bake, nbake);
	phase(dump, "read");
	Eom lag, tmt;
	lagrange_derive(m, &lag);
	phase(dump, "lagrange");
	tmt_derive(m, &tmt);
	phase(dump, "tmt");
	Eom clag = copy_eom(&lag), ctmt = copy_eom(&tmt);
	eom_canon(&clag);
	eom_canon(&ctmt);
	phase(dump, "canon");
	if (dump > 1)
		dump_cells(m, &clag);

	FILE *table = check ? stdout : fopen("/dev/null", "w");
	if (!table)
		fatal("cannot open /dev/null");
	int differ = check_eoms(table, m, &lag, &tmt, &clag, &ctmt);
	if (check) {
		util_flush_warnings();
		engine_free();
		return differ ? 1 : 0;
	}
	fclose(table);
	if (differ)
		warn_at((Loc){&m->src, 0, 0}, "the two derivations differ in %d cells; "
		        "run eomgen --check for the table", differ);
	Node *T, *V;
	lagrange_energy(m, &T, &V);
	EmitOpts eo = {outdir, tmpldir, rt, dump, includes.buf ? includes.buf : ""};
	emit_model(m, &clag, &ctmt, canon(T), canon(V), &eo);
	phase(dump, "emit");
	util_flush_warnings();
	engine_free();
	return 0;
}
