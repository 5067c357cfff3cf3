/*
 * eomgen.h: the generator's one internal header.
 *
 * A model file is read into a Model whose expressions are nodes of one hash-consed DAG.  Two
 * derivations (Lagrange, TMT) build raw DAGs for M and F from the same body coordinates; the
 * canonical form turns every cell into a unique normal form, the cross-check compares those, and
 * the emitter schedules the canonical DAG into flat C through the templates.
 */
#ifndef EOMGEN_H
#define EOMGEN_H

#include <setjmp.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#define EX_PI 3.14159265358979323846

#define NORETURN __attribute__((noreturn))
#define PRINTF(a, b) __attribute__((format(printf, a, b)))

/* ---- util.c: arena, diagnostics, growing strings ---- */

typedef struct {
	const char *file;   /* path as given by the user */
	const char *text;   /* whole file, NUL-terminated */
	size_t len;
} Source;

typedef struct {
	const Source *src;
	int line, col;      /* 1-based; line 0 means "the whole file" */
} Loc;

void *arena_alloc(size_t size);
char *arena_strndup(const char *s, size_t n);
void arena_free_all(void);
size_t arena_used(void);
extern size_t util_max_memory;          /* bytes the arena may hold before a clear error */
void util_time_limit(unsigned seconds); /* end with an error after this long; 0: no limit */

NORETURN void fatal_at(Loc loc, const char *fmt, ...) PRINTF(2, 3);
void warn_at(Loc loc, const char *fmt, ...) PRINTF(2, 3);
NORETURN void fatal(const char *fmt, ...) PRINTF(1, 2);
void util_flush_warnings(void);

/* The location blamed by errors raised deep inside the engine (coefficient overflow). */
extern Loc util_blame;

/* When set, an error jumps here (after its message) instead of ending the program: the fuzzing
 * harness and the tests take errors this way.  The caller then frees the arena. */
extern jmp_buf *util_on_error;
extern int util_quiet;      /* no diagnostics at all (fuzzing) */

typedef struct {
	char *buf;
	size_t len, cap;
} Str;

/* 64-bit keys to non-NULL pointers; malloc'ed, emptied by map_clear. */
typedef struct {
	uint64_t *key;
	void **val;
	uint32_t cap, count;
} Map;

void *map_get(const Map *m, uint64_t key);
void map_put(Map *m, uint64_t key, void *val);
void map_clear(Map *m);

void str_putc(Str *s, char c);
void str_puts(Str *s, const char *t);
void str_printf(Str *s, const char *fmt, ...) PRINTF(2, 3);
void str_real(Str *s, double v, int single);

/* ---- expr.c: exact rationals and the hash-consed expression DAG ---- */

typedef struct {
	int64_t num, den;   /* den > 0, gcd(num, den) == 1 */
} Rat;

Rat rat(int64_t num, int64_t den);
Rat rat_add(Rat a, Rat b);
Rat rat_sub(Rat a, Rat b);
Rat rat_mul(Rat a, Rat b);
Rat rat_div(Rat a, Rat b);
Rat rat_neg(Rat a);
Rat rat_pow(Rat a, int64_t n);
int rat_cmp(Rat a, Rat b);
int rat_is(Rat a, int64_t n);
int rat_from_decimal(const char *s, size_t len, Rat *out);
double rat_to_double(Rat a);

typedef enum {
	EX_NUM,   /* rational constant */
	EX_SYM,   /* a symbol of the model */
	EX_ADD,   /* n-ary sum, arguments ordered by id */
	EX_MUL,   /* n-ary product, arguments ordered by id */
	EX_POW,   /* args[0] ^ args[1] */
	EX_FN,    /* fn(args[0]) */
} ExKind;

/* ORDER FnKind fn_names */
typedef enum { FN_SIN, FN_COS, FN_TAN, FN_EXP, FN_LOG, FN_SQRT, FN_COUNT } FnKind;
extern const char *const fn_names[FN_COUNT];

/* ORDER SymClass */
typedef enum { SYM_Q, SYM_QD, SYM_P, SYM_U, SYM_PI } SymClass;

typedef struct Node Node;
struct Node {
	ExKind kind;
	int op;             /* EX_SYM: symbol index; EX_FN: FnKind */
	uint32_t id;        /* creation order: the canonical argument order */
	uint32_t hash;
	uint32_t depth;     /* longest path to a leaf */
	int nargs;
	Rat num;            /* EX_NUM */
	Node **args;
};

typedef struct {
	const char *name;
	SymClass cls;
	int index;          /* index within its class (q[index], p[index], ...) */
	int vel;            /* SYM_Q: the symbol of its velocity */
	Node *node;
} Symbol;

void ex_init(void);
void engine_free(void);
int ex_symbol(const char *name, SymClass cls, int index);
Symbol *ex_sym_info(int sym);
int ex_nsyms(void);
uint32_t ex_count(void);

Node *ex_num(Rat r);
Node *ex_int(int64_t n);
Node *ex_sym(int sym);
Node *ex_add(Node *a, Node *b);
Node *ex_sub(Node *a, Node *b);
Node *ex_mul(Node *a, Node *b);
Node *ex_div(Node *a, Node *b);
Node *ex_neg(Node *a);
Node *ex_pow(Node *a, Node *b);
Node *ex_powi(Node *a, int64_t n);
Node *ex_fn(FnKind fn, Node *a);
Node *ex_addv(Node **args, int n);
Node *ex_raw(ExKind kind, int op, Node **args, int n);
Node *ex_mulv(Node **args, int n);

int ex_is_zero(const Node *e);
int ex_is_num(const Node *e, int64_t n);
int ex_depends_on_class(Node *e, SymClass cls);
void ex_mark_symbols(Node **roots, int n, unsigned char *mark);

/* Limits that end in an error instead of exhausting memory or the stack. */
#define EX_MAX_NODES 40000000u
#define EX_MAX_DEPTH 1000       /* of a model's expressions, through lets and body fields */
#define CANON_MAX_TERMS 2000000
size_t ex_size(Node **roots, int n);
void ex_print(FILE *f, const Node *e);

/* Evaluate at the point vals[sym index]; cache must hold ex_count() doubles and stamp must
 * hold as many ints; a new stamp value per point invalidates the cache. */
typedef struct {
	const double *vals;
	double *cache;
	uint32_t *stamp;
	uint32_t cur;
	uint32_t cap;
} Eval;

void eval_begin(Eval *ev, const double *vals);
double eval(Eval *ev, Node *e);
void eval_end(Eval *ev);

/* ---- diff.c: differentiation on the DAG ---- */

Node *diff(Node *e, int sym);
Node *diff_time(Node *e);       /* sum_k de/dq_k * qd_k, velocities held fixed */
void diff_reset(void);

/* ---- canon.c: canonical form of trig polynomials ---- */

void canon_reset(void);
Node *canon(Node *e);           /* a node for e's canonical form: equal forms, equal pointers */
int canon_has_atoms(Node *e);   /* does e (canonical) contain functions outside the class? */
size_t canon_terms(Node *e);

/* ---- read.c: the model file ---- */

typedef struct {
	int sym;
	Loc loc;
	double init;
	int has_init;
} Decl;

typedef struct {
	const char *name;
	Loc loc;
	Node *mass, *inertia;           /* inertia NULL: point mass */
	Node *x, *y, *phi;              /* phi NULL iff inertia NULL */
	Node *fx, *fy, *tau;            /* loads (summed); NULL when none */
} Body;

/* A parameter folded into a constant (--bake name=value). */
typedef struct {
	const char *name;
	const char *text;       /* the value as given */
	Rat value;
	int used;
} Bake;

typedef struct {
	Source src;
	const char *name;
	Loc name_loc;
	int nq, np, nu;
	Decl *q, *p, *u;
	int *qd;                        /* symbol of the velocity of each coordinate */
	int nbodies;
	Body *bodies;
	Node *gx, *gy;
	Node *potential;                /* extra potential energy */
	Node **force;                   /* generalized force of each coordinate */
	Bake *bake;                     /* the parameters baked in, nbake of them */
	int nbake;
} Model;

Model *read_model(const char *path, Bake *bake, int nbake);
void read_reset(void);      /* free what a failed read left */
Model *read_model_text(const char *path, const char *text, size_t len, Bake *bake, int nbake);

/* ---- lagrange.c, tmt.c: the two derivations ---- */

typedef struct {
	const char *method;     /* "lagrange" or "tmt" */
	int n;
	Node **M;               /* n*n, row-major, raw (not canonical) */
	Node **F;               /* n */
	size_t raw_size;        /* DAG nodes of the raw M and F */
} Eom;

void lagrange_derive(const Model *m, Eom *out);
void lagrange_energy(const Model *m, Node **kinetic, Node **potential);
void tmt_derive(const Model *m, Eom *out);
void eom_canon(Eom *e);     /* replace every cell by its canonical form */
void eom_measure(Eom *e);   /* raw_size: the DAG nodes of all its cells */

/* ---- check.c: cross-check ---- */

int check_eoms(FILE *out, const Model *m, const Eom *a, const Eom *b,
               const Eom *ca, const Eom *cb);

/* ---- cse.c: scheduling of shared subexpressions ---- */

typedef struct {
	int adds, muls, divs, calls;
} OpCount;

typedef struct {
	const char *real;       /* "double" or "float" */
	const char *suffix;     /* "" or "f" for constants and libm names */
} RealType;

/* Flat C statements computing out[i] = roots[i]; the body of a generated function. */
void cse_emit(Str *code, Node **roots, int n, const char *outname, const RealType *rt,
              OpCount *ops);
/* The same for roots going to several arrays, after nodes scheduled first (see cse.c). */
void cse_emit_parts(Str *code, Node **pre, int npre, Node **roots, const int *counts,
                    const char *const *names, int nparts, const RealType *rt, OpCount *ops);

/* ---- lower.c: rewrites for emission only (after the cross-check) ---- */

typedef struct {
	Node **roots;       /* the function's roots, sin and cos lowered; not canonical */
	Node **pre;         /* sin and cos to schedule first, in pairs of one argument */
	int npre;
	int calls;          /* sin and cos calls left */
} Lowered;

void lower_trig(Node **roots, int n, Lowered *out);
/* The unrolled L D L' solve of M qdd = F in place: M (work) holds M, qdd holds F on entry. */
void lower_ldlt(Str *code, int n, const RealType *rt, OpCount *ops);

/* ---- emit.c: files through templates ---- */

typedef struct {
	const char *outdir;
	const char *tmpldir;
	const RealType *rt;
	int verbose;
	const char *includes;   /* extra #include lines for the headers */
} EmitOpts;

void emit_model(const Model *m, const Eom *lag, const Eom *tmt, Node *T, Node *V,
                const EmitOpts *o);
void emit_registry(const char *const *names, int n, const EmitOpts *o);

/* ---- util.c: file output ---- */

typedef struct {
	char *final_path;
	char *tmp_path;
} PendingFile;

void out_stage(PendingFile *pf, const char *dir, const char *name, const Str *content);
void out_commit(PendingFile *pf, int n);
void out_discard(PendingFile *pf, int n);
char *read_file(const char *path, size_t *len);

#endif
