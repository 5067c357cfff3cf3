/*
 * eomgen.h: the generator's one internal header.
 *
 * A model file is read into a Model whose expressions are nodes of one hash-consed DAG.  Two
 * derivations (Lagrange, TMT) build raw DAGs for M and F from the same body coordinates; the
 * canonical form turns every cell into a unique normal form, the cross-check compares those, and
 * the emitter schedules the canonical DAG into flat C through the templates.
 *
 * Requires: C11.  Produces: one section per file of gen/, in the order of the layers, lowest
 * first (util, expr, diff, share, identity, canon, read, the derivations, aba, eom, check,
 * events, jacobian, kinematics, print, cse, lower, common, stage, emit, pipeline); a file uses
 * only the sections above its own.  outset.h and number.h stand alone so the runtime can use
 * them too.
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
size_t arena_used(void);                /* both arenas' bytes */
void *side_alloc(size_t size);          /* zeroed, from the side arena */
void side_free_all(void);               /* everything side_alloc gave, at once */
extern size_t util_max_memory;          /* bytes both arenas may hold before a clear error */
/* A module's malloc'ed table going from old to size bytes, counted against util_max_memory
 * (an error past it, before the table grows). */
void util_tables(size_t old, size_t size);
/* A zeroed table probed at random (on huge pages past 2 MiB), NULL when the system has none; its
 * bytes again to give it back. */
void *util_table_get(size_t bytes);
void util_table_put(void *p, size_t bytes);
void util_time_limit(unsigned seconds); /* end with an error after this long; 0: no limit */
void util_poll(void);                   /* raise the time-limit error once it is due */

/* The scratch arena: temporaries that may be live when an error jumps back.  Released in LIFO
 * order to a mark; the pipeline frees all of it after an error. */
size_t scratch_mark(void);
void *scratch_alloc(size_t size);                       /* zeroed */
void *scratch_alloc_raw(size_t size);   /* not zeroed: for what is written whole before read */
void *scratch_grow(void *p, size_t old, size_t size);   /* in place when p is the newest */
void scratch_release(size_t mark);
void scratch_free_all(void);

NORETURN void fatal_at(Loc loc, const char *fmt, ...) PRINTF(2, 3);
void warn_at(Loc loc, const char *fmt, ...) PRINTF(2, 3);
NORETURN void fatal(const char *fmt, ...) PRINTF(1, 2);   /* at the current context */
NORETURN void fatal_usage(const char *fmt, ...) PRINTF(1, 2); /* "eomgen: ...", exit status 2 */
int util_error_status(void);    /* of the last error: 1 for the model, 2 for usage */
void util_flush_warnings(void);
FILE *util_deferred(void);      /* the stream held back until the end: warnings, -d output */

/* The model text a phase works on: errors raised deep inside the engine (coefficient overflow,
 * limits) point at it.  ctx_enter returns the context it replaces, for ctx_leave. */
Loc ctx_enter(Loc at);
void ctx_leave(Loc prev);

/* An error jumps here after its message: the pipeline sets it, and so do tests that call the
 * engine directly.  The jumper then frees the engine (engine_free). */
extern jmp_buf *util_on_error;
extern int util_quiet;      /* no diagnostics at all (fuzzing) */

typedef struct {
	char *buf;
	size_t len, cap;
} Str;

/* 64-bit keys to non-NULL pointers.  Storage is malloc'ed and emptied by map_clear (a module's
 * memo, reset by the pipeline), or, with in_scratch set, taken from the scratch arena (a
 * phase's temporary table, gone with its scratch mark). */
typedef struct {
	uint64_t key;
	void *val;          /* NULL: an empty slot */
} MapSlot;

typedef struct {
	MapSlot *slot;      /* a key beside its value: one cache line per probe */
	uint32_t cap, count;
	int in_scratch;
} Map;

void *map_get(const Map *m, uint64_t key);
void map_put(Map *m, uint64_t key, void *val);
void map_clear(Map *m);

void str_reserve(Str *s, size_t extra);     /* room for extra more bytes, at once */
void str_putc(Str *s, char c);
void str_putn(Str *s, const char *t, size_t n);     /* n bytes, NUL bytes too */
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
double rat_to_double(Rat a);

/* Sums and products come in two kinds of node.  Those the constructors (ex_add, ex_mulv, ...)
 * make are flattened, folded and have their arguments ordered by id, so the constructors are
 * commutative.  Those ex_raw makes keep the order and nesting their caller gives: the canonical
 * form encodes its own normal form with them (terms in its term order, factored sums), and
 * canonical nodes are compared only with canonical nodes.  So one sum can exist as two nodes,
 * one of each kind; pointer equality decides equality within each kind. */
typedef enum {
	EX_NUM,   /* rational constant */
	EX_SYM,   /* a symbol of the model */
	EX_ADD,   /* n-ary sum */
	EX_MUL,   /* n-ary product */
	EX_POW,   /* args[0] ^ args[1] */
	EX_FN,    /* fn(args[0]), or fn(args[0], args[1]) for the functions of two arguments */
} ExKind;

/* ORDER FnKind: fn_info (expr.c), chain (diff.c), to_poly_uncached (canon.c), ex_fn's constant
 * folding (expr.c), the reader's function names (read_expr.c) and the printer (cse.c) follow this
 * order or switch on it.  The functions of two arguments (nargs 2 in fn_info) are EX_FN nodes
 * with two arguments, made by ex_fn2; sign has no C function (cname NULL): cse.c prints it as a
 * branch-free comparison. */
typedef enum {
	FN_SIN, FN_COS, FN_TAN, FN_EXP, FN_LOG, FN_SQRT,
	FN_ABS, FN_SIGN, FN_MIN, FN_MAX, FN_ATAN2,
	FN_COUNT
} FnKind;

typedef struct {
	const char *name;           /* in the model language */
	const char *cname;          /* in <math.h> (plus "f" for float); NULL: printed by cse.c */
	int nargs;                  /* 1 or 2 */
	double (*eval)(double);     /* nargs 1 */
	double (*eval2)(double, double);    /* nargs 2 */
} FnInfo;
extern const FnInfo fn_info[FN_COUNT];

/* ORDER SymClass: sym_classes (expr.c), random_point (check.c), array_of (cse.c).  SYM_QDD: the
 * accelerations, symbols of the Jacobians only (jacobian.c makes them after the derivations).
 * SYM_T, the time, exists only in models that use it (the reader makes it at its first use). */
typedef enum { SYM_Q, SYM_QD, SYM_P, SYM_U, SYM_QDD, SYM_PI, SYM_T } SymClass;
enum { SYM_NCLASSES = SYM_T + 1 };

typedef struct {
	const char *what;           /* "coordinate", for messages */
	const char *array;          /* the generated code's array ("q"), NULL for pi */
} SymClassInfo;
extern const SymClassInfo sym_classes[SYM_NCLASSES];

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
	uint64_t syms;      /* a bit per symbol it contains (ex_sym_bit): no bit, no symbol */
};

typedef struct {
	const char *name;
	SymClass cls;
	int index;          /* index within its class (q[index], p[index], ...) */
	int vel;            /* SYM_Q: the symbol of its velocity */
	Node *node;
} Symbol;

void ex_init(void);          /* an empty node table and the symbol pi */
void ex_reset(void);         /* forget the table, before the arena is freed */
int ex_symbol(const char *name, SymClass cls, int index);
Symbol *ex_sym_info(int sym);
int ex_nsyms(void);
uint32_t ex_count(void);
/* The bit of Node.syms that stands for symbol sym: coordinates and velocities by index in
 * bits 0-23 and 24-47, other symbols in 48-63, so that a node without the bit cannot contain
 * the symbol, and one without any of EX_SYMS_Q contains no coordinate. */
uint64_t ex_sym_bit(int sym);
#define EX_SYMS_Q ((uint64_t)0xffffff)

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
Node *ex_fn2(FnKind fn, Node *a, Node *b);     /* min, max, atan2(y, x) */
double ex_sign(double x);                     /* -1, 0 or 1 (0 for NaN) */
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
#define EX_MAX_EXPONENT 1000    /* of an integer power, as written and as simplified */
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
	size_t mark;        /* the scratch arena's mark, released by eval_end */
} Eval;

void eval_begin(Eval *ev, const double *vals);
double eval(Eval *ev, Node *e);
void eval_end(Eval *ev);
/* 1, and e's value in *v, when e has no symbol but pi (a constant that may not fold to a
 * rational: sqrt(2), log(10)); 0 when it depends on anything else. */
int ex_constant(Node *e, double *v);

/* ---- diff.c: differentiation on the DAG ---- */

Node *diff(Node *e, int sym);
Node *diff_time(Node *e);       /* sum_k de/dq_k * qd_k, velocities held fixed */
void diff_gradient(Node *e, const int *syms, int n, Node **out);   /* de/dsyms[j], reverse mode */
/* out[j] = sum_r seeds[r] droots[r]/dsyms[j], the seeds held constant: one reverse sweep */
void diff_vjp(Node *const *roots, Node *const *seeds, int nroots, const int *syms, int n,
              Node **out);
void diff_reset(void);

/* ---- share.c: sums that share their common terms ---- */

/* out[i]: e[i] with the parts its sum has in common with the others' nested into it (ex_raw) */
void share_sums(Node *const *e, int n, Node **out);
Node *share_time(Node *e);      /* diff_time that keeps share_sums' nesting */
void share_reset(void);

/* ---- identity.c: equality by exact arithmetic modulo a prime at random points ---- */

#define IDENT_POINTS 3
/* verdict[i]: 1 when a[i] and b[i] agree at every point (equal but with the returned chance
 * at most, over all n), 0 when they differ (certain), -1 when either is outside the class
 * (functions other than sin and cos, negative powers of sums, non-integer powers). */
double ident_compare(Node **a, Node **b, int n, signed char *verdict);
/* e's values at two fixed random points, of the same class; 0 for a node outside it. */
int ident_fp(Node *e, uint64_t v[2]);
void ident_fp_reset(void);      /* forget them (canon_reset) */

/* ---- canon.c: canonical form of trig polynomials ---- */

void canon_reset(void);
void canon_set_product(int on); /* after canon_reset: sin, cos of single angles as variables */
Node *canon(Node *e);           /* a node for e's canonical form: equal forms, equal pointers */
void canon_forget(void);        /* drop the memoised polynomials (the forms stay one per value) */
void canon_keep(Node *const *e, int n);  /* but these nodes' forms: copied, memoised past it */
int canon_has_atoms(Node *e);   /* does e (canonical) contain functions outside the class? */
/* The forms themselves, for what derives from them before their nodes are needed: in the side
 * arena, valid until canon_forget or canon_reset.  Differentiated term by term, no raw
 * derivative to expand: canon_form_gradient is d/dv of sum_t w[t] e[t], t < n, for every symbol
 * v with slot[v] >= 0 (slot: one entry per symbol), into out[slot[v]] (nslot of them), each w[t]
 * one term without trig (a symbol, a number); canon_form_along is sum_k w[k] de/dv over the
 * symbols v with slot[v] = k, k < nslot (Lagrange's (d2T/dqd dq) qd: the slots the
 * coordinates, w their velocities); canon_form_lin is sum c[i] e[i].  The derivatives return 0
 * (NULL) in the product and structured forms, and where a term holds an atom (a function
 * outside the class, 1/P) that depends on a symbol with a slot: there the caller differentiates
 * the nodes (diff) instead.  canon_gradient is canon_form_gradient from nodes to nodes. */
typedef struct CanonForm CanonForm;
CanonForm *canon_form(Node *e);
Node *canon_form_node(CanonForm *f);
int canon_form_gradient(CanonForm *const *e, Node *const *w, int n, const int *slot, int nslot,
                        CanonForm **out);
CanonForm *canon_form_along(CanonForm *e, const int *slot, Node *const *w, int nslot);
CanonForm *canon_form_lin(CanonForm *const *e, const Rat *c, int n);
int canon_gradient(Node *const *e, Node *const *w, int n, const int *slot, int nslot, Node **out);
size_t canon_terms(Node *e);
/* The structured form, after canon_reset: canon leaves every expression as the derivation made
 * it (products of rotations stay products), and the cells are compared by identity.c instead of
 * by their forms.  For models whose expanded forms grow exponentially (pipeline.c decides). */
void canon_set_structured(int on);
int canon_structured(void);
/* A cell of M or F as emitted: its canonical form, or in the structured form the cell tidied
 * (the signs of trig arguments and of sums out, shared symbols and their sines and cosines
 * factored out of sums, one node per value by fingerprints); canon is the identity there, for
 * everything the derivations build on.  canon_scope starts a new scope of tidy's values: each
 * derivation's cells in their own (eom_canon), so that the cross-check compares two. */
Node *canon_cell(Node *e);
void canon_scope(void);
/* The canonical form also in the structured form: for small expressions whose identities the
 * structured form would otherwise carry (the angular velocity of one elementary rotation). */
Node *canon_exact(Node *e);

/* One term of a canonical form: c * v[0]^e[0] * ... * trig, trig a sin or cos node (its argument
 * a sum of rational multiples of symbols and a constant) or NULL. */
typedef struct {
	Rat c;
	int nf;
	Node **v;           /* symbols and atoms, in the form's order */
	int64_t *e;         /* nonzero exponents */
	Node *trig;
} CanonTerm;

int canon_expand(Node *e, CanonTerm **terms);  /* the terms in canonical order, in the arena */

/* ---- read.c: the model file ---- */

#include "number.h"    /* the model's numbers, also those of --bake */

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
	Loc load_loc;                   /* the first expression of its last load line */
	/* 3-D models only (Model.dim 3): x, y, z the centre of mass in the world; R world from
	 * body, row-major (R[0] NULL: no orientation, a point mass); I3 the inertia about the
	 * centre of mass in body axes, Ixx, Iyy, Izz, Ixy, Iyz, Izx (the tensor's entries; I3[0]
	 * NULL: a point mass); fz the load's third component, tq its torque in world axes (tq[0]
	 * NULL: none) */
	Node *z;
	Node *R[9];
	Node *I3[6];
	Node *fz;
	Node *tq[3];
} Body;

/* A named point without mass (point NAME, then x and y lines). */
typedef struct {
	const char *name;
	Loc loc;
	Node *x, *y;
	Node *z;                        /* 3-D models only */
} Point;

/* A holonomic constraint phi(q, p) = 0; its name names its multiplier lambda_NAME. */
typedef struct {
	const char *name;
	Loc loc;                        /* its expression */
	Node *phi;
} Constraint;

/* A velocity constraint A(q) qd = 0 (constraint NAME velocity EXPR, EXPR checked linear and
 * homogeneous in the velocities where it is read); its name names its multiplier lambda_NAME.
 * A rolling's two no-slip rows are two of them, NAME_1 and NAME_2. */
typedef struct {
	const char *name;
	Loc loc;                        /* its expression (a rolling's: its name) */
	Node *expr;                     /* A(q) qd */
} VConstraint;

/* A thin disk rolling on the ground (rolling NAME BODY radius R [axis AX, AY, AZ]): the body
 * index, its radius and its axis in body axes (default 0, 1, 0).  The reader turns it, once the
 * ground is known, into a holonomic constraint NAME (the contact point's height) and two velocity
 * constraints NAME_1, NAME_2 (no slip along the disk's forward direction and across it). */
typedef struct {
	const char *name;
	Loc loc;
	int body;
	Node *radius;
	Node *axis[3];
} Rolling;

/* An event (event NAME when GUARD falling|rising [if COND > 0 | < 0], then its impact and set
 * lines).  The reader fills the first part; event.c derives the rest (canonical, shared by both
 * methods unless said otherwise). */
typedef struct {
	const char *name;
	Loc loc;                        /* its name */
	Node *guard;                    /* of q and p */
	Loc guard_loc;
	int direction;                  /* -1 falling, +1 rising */
	Node *cond;                     /* of q, qd and p; NULL: no condition */
	int cond_sign;                  /* the condition is cond > 0 (+1) or cond < 0 (-1) */
	int point;                      /* the impact's point (named points, then bodies), -1: none */
	int release;                    /* the origin leaves the ground: extended coordinates */
	Node *nx, *ny, *nz;             /* the impact's normal (nz in 3-D); NULL: every component
	                                   stops */
	Node *rest;                     /* restitution, 0 when not given */
	Loc impact_loc;
	Node **set;                     /* nq new coordinates from the old; NULL: no set line */
	int set_n;                      /* entries of set: the coordinates declared by its line,
	                                   all of them once the model is read */
	Loc set_loc;
	Loc *set_at;                    /* set_n: the expression of each new value */
	/* event.c */
	int ne;                         /* coordinates of the impact: nq, or nq + 2 with release */
	int nimp;                       /* impulse components: 2 (3 in 3-D), 1 (normal) or 0 (no
	                                   impact) */
	Node **Me[2];                   /* ne*ne, canonical, by Lagrange [0] and TMT [1]; with
	                                   release derived here, else the methods' own M */
	Node **G;                       /* nimp*ne: the constrained velocities' rows */
	Node **b;                       /* nimp: -(1 + rest) G qd_e before the impact */
	Node *nrm[3];                   /* the normal as given (NULL without one; nrm[2] 3-D only) */
	Node **S, **Sd;                 /* nq each: S(q) and S_q(q) qd */
	int nset;                       /* the coordinates a set line names */
	int *set_idx;                   /* nset: their indices, in order */
	Node **Js;                      /* nset*nset, row-major: dS_i/dq_j among them (the rest of
	                                   S_q is the identity, so S_q is invertible iff Js is) */
	int set_check;                  /* Js is not constant: the reset checks it (-4) */
	int rest_check;                 /* the restitution is not constant: the reset checks it,
	                                   -2 when it has no coordinate, else -3 */
	int cells, differ, numeric;     /* Me's cells compared, those that differ, decided at points */
} Event;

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
	int dim;                        /* 2, or 3 when a body or point has z, pos or R */
	Node *gx, *gy, *gz;             /* gz NULL in a planar model */
	Node *potential;                /* extra potential energy */
	Loc potential_loc;              /* its last potential line's expression; line 0: none */
	Node **force;                   /* generalized force of each coordinate */
	Loc *force_loc;                 /* the expression of each one's last force line */
	Bake *bake;                     /* the parameters baked in, nbake of them */
	int nbake;
	int npoints;
	Point *points;                  /* named points, in the order of the file */
	int ncons;
	Constraint *cons;               /* holonomic constraints, in the order of the file, then
	                                   each rolling's contact constraint */
	int tsym;                       /* the symbol of the time t, or -1: the model does not use it */
	int nevents;
	Event *events;                  /* in the order of the file */
	Node *ground[3];                /* the ground's normal, of p; default 0, 1 (0, 0, 1 in 3-D);
	                                   ground[2] NULL in a planar model */
	Loc ground_loc;
	int nvcons;
	VConstraint *vcons;             /* velocity constraints, in the order of the file, then
	                                   each rolling's two no-slip rows */
	int nrolling;
	Rolling *rolling;               /* in the order of the file */
	Node **qd_init;                 /* nq initial rates of the velocities lines, of p (NULL
	                                   entries: left out); NULL: no velocities line */
} Model;

Model *read_model(const char *path, Bake *bake, int nbake);
void read_reset(void);      /* free what a failed read left, and the products of rotations */
void read_parse_done(void); /* the end of a read: free its names, keep the products */
/* The rotation r (9 nodes) as a product a * b the model wrote, or 0 when it was not one. */
int read_rotation_factors(Node *const *r, Node **a, Node **b);
Model *read_model_text(const char *path, const char *text, size_t len, Bake *bake, int nbake);


/* The first --bake entry naming no parameter of m, or NULL.  A usage error, not a model error:
 * the caller prints "eomgen: --bake: model 'M' has no parameter 'N'" and exits with status 2. */
const Bake *read_unused_bake(const Model *m);

/* One expression of the model language outside any model (eomsim's --input): names[i] stands
 * for the symbol syms[i] (made by the caller with ex_symbol); "t" is the time when tsym is not
 * NULL: *tsym is its symbol, made here at its first use when *tsym < 0.  Errors are the model's,
 * with what as the file name.  Needs ex_init. */
Node *read_expression(const char *what, const char *text, const char *const *names,
                      const int *syms, int n, int *tsym);

/* ---- lagrange.c, tmt.c: the two derivations ---- */

typedef struct {
	const char *method;     /* "lagrange" or "tmt" */
	int n;
	Node **M;               /* n*n, row-major, raw (not canonical) */
	Node **F;               /* n */
	size_t raw_size;        /* DAG nodes of the raw M and F (eom_measure) */
	/* lagrange.c, where it took Lagrange's equations on the forms (lagrange_on_forms): T and V
	 * in canonical form, for kin_energy; else NULL */
	Node *T, *V;
	/* jacobian.c, canonical, NULL until jac_derive: R = M qdd - F differentiated, row-major */
	Node **Rq, **Rqd;       /* n*n: dR_i/dq_k, dR_i/dqd_k */
	Node **Ru;              /* n*nu: dR_i/du_k */
	int nu;
	/* for emission only: qdd = M^-1 F and each coordinate's pivot by the articulated-body
	 * recursion (aba.c), which accel then prints instead of the L D L' solve; NULL: the solve */
	Node **accel, **pivot;
} Eom;

void lagrange_derive(const Model *m, Eom *out);
void lagrange_energy(const Model *m, Node **kinetic, Node **potential);
/* 3-D bodies (with R): w, the angular velocity in body axes from w~ = R' dR/dt, w = (W32, W13,
 * W21), each entry canonical (orthogonality and sin^2 + cos^2 = 1 applied); the inertia tensor,
 * row-major; the load's torque in body axes, R' tau. */
void lagrange_omega(const Body *b, Node **w);
void lagrange_inertia(const Body *b, Node **I);
void lagrange_torque_body(const Body *b, Node **tb);
void tmt_derive(const Model *m, Eom *out);

/* ---- aba.c: accelerations of a tree of bodies by the articulated-body recursion ---- */

typedef struct {
	int n;
	Node **qdd;             /* n: M^-1 F, raw */
	Node **pivot;           /* n: the pivot of each coordinate's joint, positive where M is */
} Aba;

/* 1 and out filled when m's bodies, planar or 3-D, form a tree with joints of no more
 * coordinates than a body has freedoms (aba.c says how it is found); 0 otherwise. */
int aba_derive(const Model *m, Aba *out);

/* ---- eom.c: operations on either derivation's result ---- */

void eom_measure(Eom *e);   /* raw_size: the DAG nodes of all its cells */
Eom eom_copy(const Eom *e); /* the same cells in new arrays */
void eom_canon(Eom *e);     /* replace every cell by its canonical form */
void eom_dump(FILE *f, const Model *m, const Eom *e);   /* "M[a,b] = ..." per cell */

/* ---- check.c: cross-check ---- */

/* ORDER CellVerdict: check_print (check.c) */
typedef enum {
	CELL_EQUAL,             /* one canonical form */
	CELL_NUMERIC,           /* forms with atoms, equal at every random point */
	CELL_DIFFER,            /* different trig polynomials */
	CELL_NUMERIC_DIFFER,    /* forms with atoms, different at a random point */
	CELL_UNDECIDED,         /* forms with atoms, no point where both are finite */
	CELL_EXACT,             /* the structured form: equal modulo p at every point (identity.c) */
} CellVerdict;

typedef struct {
	CellVerdict verdict;
	int points;             /* CELL_NUMERIC: the points compared */
} CellCheck;

typedef struct {
	int ncells;             /* n*n + n: M row-major, then F */
	int differ;             /* cells not shown equal */
	int numeric;            /* cells decided (or not) at random points */
	CellCheck *cells;
	int events_differ;      /* of differ: the events' cells (event.c) */
	int exact;              /* cells decided by identity.c */
	double chance;          /* of these, the bound on the chance that one is wrongly equal */
} Check;

/* The verdicts of n pairs of cells: the canonical forms ca, cb by their pointers (or, in the
 * structured form, by identity.c), the raw ra, rb at random points where the forms hold atoms.
 * Adds to r's counts (numeric, exact, chance); returns the number not shown equal. */
int check_cells(Node **ca, Node **cb, Node **ra, Node **rb, int n, CellCheck *out, Check *r);
double check_chance(double c);  /* a chance as printed: at least 1e-300 */

/* Points (of a fixed set) where both are finite and agree within 1e-9, or -1 at the first where
 * they do not. */
int check_numeric_agree(Node *a, Node *b);
int check_numeric_agree_at(Node *a, Node *b, int points);      /* at that many points */
Check check_eoms(const Eom *a, const Eom *b, const Eom *ca, const Eom *cb);
void check_print(FILE *out, const Model *m, const Eom *a, const Eom *b, const Eom *ca,
                 const Check *r);

/* ---- event.c: the events' derivations ---- */

/* Every event's Me (both methods), G, b, S and Sd; lag and tmt are the canonical Eoms. */
void event_derive(Model *m, const Eom *lag, const Eom *tmt);
/* The event cells (Me) that differ between the methods, over all events. */
int event_differ(const Model *m);
void event_check_print(FILE *out, const Model *m);

/* ---- jacobian.c: dR/dq, dR/dqd, dR/du of R = M(q) qdd - F(q, qd, u) ---- */

/* The Jacobians of a canonical Eom, each cell in canonical form; the accelerations are symbols of
 * class SYM_QDD, made on the first call. */
void jac_derive(const Model *m, Eom *e);
/* e's Jacobians as from's, where their M and F are the same nodes cell by cell (functions of
 * those alone, they are the same); returns 0, and changes nothing, where a cell differs. */
int jac_share(const Eom *from, Eom *e);

typedef struct {
	int ncells;             /* 2 n*n + n*nu */
	int differ;             /* cells whose canonical forms differ and do not agree numerically */
	int numeric;            /* cells with atoms, compared at random points */
	int exact;              /* cells decided by identity.c (the structured form) */
	double chance;
} JacCheck;

JacCheck jac_check(const Eom *a, const Eom *b);
/* One summary line: "jacobians: all N cells agree ..." or "jacobians: K of N cells differ". */
void jac_check_print(FILE *out, const Eom *a, const Eom *b, const JacCheck *r);

/* ---- kinematics.c: what the model file's functions compute, before emission ---- */

/* Every cell canonical but body_R.  Points: the named points in the order of the file, then every body's
 * centre of mass (npoints = m->npoints + m->nbodies).  In a 3-D model (dim 3) each position
 * has three components, x, y, z, where the planar one has two: "2" below is dim. */
typedef struct {
	int dim;                        /* the model's: 2 or 3 */
	Node *T, *V;                    /* kinetic and potential energy */
	Node **body_xy;                 /* 2 nbodies: x, y of each body's centre of mass */
	Node **body_R;                  /* 3-D: 9 nbodies, each body's R row-major (identity for
	                                   a body without one) as the model writes it, not
	                                   canonical (the product is shorter than its expansion);
	                                   NULL in a planar model */
	Node *power;                    /* P = sum_j qd_j Q_j, the loads' virtual power included */
	int npoints;
	Node **point_xy;                /* 2 npoints: x, y of each point */
	Node **point_J;                 /* 2 npoints * nq, row-major: d xy / dq */
	Node **point_bias;              /* 2 npoints: (d/dt J) qd */
	Node **phi;                     /* ncons: the constraints */
	Node **Phi_q;                   /* ncons * nq, row-major: d phi / dq */
	Node **gamma;                   /* ncons: -(d/dt Phi_q) qd */
	Node *ground[3];                /* the ground's normal (dim components) */
	Node **A;                       /* nvcons * nq, row-major: d (A qd)_i / d qd */
	Node **A_bias;                  /* nvcons: -(d/dt A) qd */
} Kinematics;

void kin_energy(const Model *m, const Eom *lag, Kinematics *k);    /* T and V */
void kin_derive(const Model *m, Kinematics *k);    /* the rest */

/* ---- print.c: the equations in readable form ---- */

typedef enum { PRINT_TEXT, PRINT_LATEX } PrintStyle;

/* M and F cell by cell from the canonical form: "M[a,b] = ..." lines, or LaTeX bmatrix blocks. */
void print_eom(FILE *f, const Model *m, const Eom *e, PrintStyle style);

/* ---- cse.c: scheduling of shared subexpressions ---- */

typedef struct {
	int adds, muls, divs, calls;
} OpCount;

typedef struct {
	const char *real;       /* "double" or "float" */
	const char *suffix;     /* "" or "f" for constants and libm names */
} RealType;

/* Limits of one generated function, each ending in an error that names it.
 * CSE_MAX_NESTING: brackets per line.  clang refuses more than 256, and deep lines cost both
 * compilers stack; 32 leaves room, and the shipped models stay far below it, so it only changes
 * the output of deep expressions (a Horner chain of 130 powers: a temporary every 8 levels).
 * CSE_MAX_BYTES: C per function body.  Compile time grows faster than the size: at 250 KB,
 * gcc -O2 takes 10 s and clang -O2 19 s for one long sum of power products, 1 MB takes them 47 s
 * and 132 s, and 105 KB of ordinary statements (a 30-link chain) takes gcc 8 s.  A function that
 * may be split (CseSplit) is: past CSE_PIECE_BYTES its statements go on in a static function of
 * their own, so no function of the output is much larger, and only one statement over
 * CSE_MAX_BYTES is refused (the 20 MB of a product of 10 sums of powers); the others are refused
 * whole past CSE_MAX_BYTES.  Small pieces compile fastest at no cost at run time: a 50-link
 * chain's method file takes gcc -O2 113 s of CPU in pieces of 256 KB, 51 s in 64 KB, 37 s in
 * 32 KB, 24 s in 8 KB and 20 s in 4 KB, with dynamics and accel as fast (accel faster).  A
 * small function's pieces cost at run time where the cells are written as soon as they are
 * complete (cse_set_compact): the spatial chain's dynamics 71 -> 66 ns at 2 rods and 749 -> 722
 * ns in the 4-rod Lagrange file in pieces of 32 KB (the 4-rod TMT file's 325 -> 503 ns), the
 * 5-rod files compiling as fast; so a function of at most CSE_COMPACT_NODES nodes in that
 * schedule has pieces of CSE_COMPACT_PIECE_BYTES.
 * CSE_ZERO_LINES: an output array with more zero cells than this writes them by one loop. */
#define CSE_MAX_NESTING 32
#define CSE_MAX_BYTES 1048576
#define CSE_PIECE_BYTES 4096
#define CSE_COMPACT_PIECE_BYTES 32768
#define CSE_COMPACT_NODES 8192
#define CSE_ZERO_LINES 3

/* How a generated function is split into pieces: its C name (the pieces are static
 * NAME_part0, NAME_part1, ... defined into pieces), its parameter list as C text and its
 * parameters' names as the arguments of a call ("q, qd, p, u, M"). */
typedef struct {
	const char *name;
	const char *params;
	const char *args;
	Str *pieces;
} CseSplit;

/* Flat C statements computing out[i] = roots[i]; the body of the generated function fname
 * (named in the size limit's error).  cse_emit names it by its output array. */
/* From here on, each output as soon as its value is complete, and functions of at most
 * CSE_COMPACT_NODES nodes in pieces of CSE_COMPACT_PIECE_BYTES (on: 3-D models). */
void cse_set_compact(int on);
void cse_function(Str *code, Node **roots, int n, const char *outname, const char *fname,
                  const RealType *rt, OpCount *ops);
void cse_emit(Str *code, Node **roots, int n, const char *outname, const RealType *rt,
              OpCount *ops);
/* The same for roots going to several arrays, after nodes scheduled first; with split (or
 * NULL), the body may call pieces of it instead (see cse.c).  Returns the number of pieces
 * (1: the body is the statements themselves). */
int cse_emit_parts(Str *code, Node **pre, int npre, Node **roots, const int *counts,
                   const char *const *names, int nparts, const char *fname, const RealType *rt,
                   OpCount *ops, const CseSplit *split);
/* Does the C text use name as a whole identifier: an array (name[), or the scalar t? */
int cse_uses(const char *code, const char *name);

/* ---- lower.c: rewrites for emission only (after the cross-check) ---- */

typedef struct {
	Node **roots;       /* the function's roots, sin and cos lowered; not canonical */
	Node **pre;         /* sin and cos to schedule first, in pairs of one argument */
	int npre;
	int calls;          /* sin and cos calls left */
} Lowered;

void lower_trig(Node **roots, int n, Lowered *out);

/* The unrolled L D L' solve of M qdd = F in place: M (work) holds M, qdd holds F on entry.  nz
 * (n * n, or NULL for dense) marks the cells of M that are not identically zero: the solve runs
 * over that pattern in a minimum-degree order and writes qdd in the coordinates' order.  The
 * factor alone is dense, in the coordinates' order. */
void lower_ldlt(Str *code, int n, const unsigned char *nz, const RealType *rt, OpCount *ops);
void lower_ldlt_factor(Str *code, int n, const RealType *rt, OpCount *ops);
/* The solve's text as the body of accel, or, past CSE_PIECE_BYTES, as calls of static pieces
 * name_part0, ... (defined into pieces) that pass the values one computes and a later one uses
 * through a local array; each returns a failed pivot as the solve does. */
void lower_split_solve(Str *code, const char *text, const char *name, const RealType *rt,
                       Str *pieces);

/* ---- common.c: the arguments products and sums share, computed once (emission only) ---- */

/* roots in place (lower.c's): equal values, ex_raw nodes, not canonical. */
void common_args(Node **roots, int n);
void common_reset(void);    /* the pairs' table an error left */

/* ---- event.c, continued: the events' generated reset ---- */

/* The flat reset after PREFIX_event_E_terms: the L D L' solves of Me w = G', the small Schur
 * system, qd+ and the impulse; returns nonzero for a pivot not positive or a singular system. */
void event_solve_code(Str *s, const Event *ev, int nq, const RealType *rt);
/* The reset's first statements: the checks of what only a run can decide (the codes are eom.h's
 * RT_RESET_RESTITUTION, RT_RESET_RESTITUTION_Q and RT_RESET_SINGULAR_SET).  A restitution that is
 * not constant outside [0, 1] returns -2 (of parameters only: the runtime calls the reset before
 * the run to find it) or -3 (it depends on q), its value in impulse[0]; a relabelling whose
 * Jacobian is not constant and singular at q (its determinant scaled by q and S, event.c's
 * sensitivity_det, below 1e-12; 1e-5 in float) returns -4, that determinant in impulse[0] when
 * impulse is not NULL.  Nothing for an event that needs no check. */
void event_check_code(Str *s, const Event *ev, const RealType *rt);
/* A sentence for the reset's comment: the codes event_check_code may return, or "". */
const char *event_check_doc(const Event *ev);

/* ---- stage.c: the files read and written ---- */

/* Files of one output set, staged in memory order and committed all together: either every
 * target is replaced or none is (the error's frame discards the set: out_discard). */
void out_stage(const char *dir, const char *name, const Str *content);
void out_commit(void);
void out_discard(void);
char *read_file(const char *path, size_t *len, const char **why);

/* ---- emit.c: files through templates ---- */

/* Every template the generator reads, one tag each, in this ORDER: the emitter loads each by its
 * tag and eomsim's cache (runtime/eomsim/load.c) hashes them all, in this order, into its key, so that
 * no template is read by the one without being covered by the other.  A new template gets a tag
 * here, before EMIT_TEMPLATES, and its file name in emit_template_names. */
typedef enum {
	EMIT_METHOD_H,          /* a method's header: NAME_lagrange.h, NAME_tmt.h */
	EMIT_METHOD_C,          /* a method's C */
	EMIT_MODEL_H,           /* the model's shared part: NAME_model.h */
	EMIT_MODEL_C,
	EMIT_EVENT_H,           /* with events: a method's event declarations */
	EMIT_EVENT_C,           /* an event's guard, enabled test and reset */
	EMIT_EVENT_TERMS,       /* an event's terms */
	EMIT_EVENT_SET,         /* an event's relabelling */
	EMIT_REGISTRY,          /* eom_models.c */
	EMIT_REGISTRY_MODEL,    /* one model's descriptor in it */
	EMIT_MODEL_SPATIAL_H,   /* a 3-D model's NAME_DIM and orientations, in NAME_model.h */
	EMIT_MODEL_SPATIAL_C,   /* its orientations function */
	EMIT_MODEL_VELOCITY_H,  /* velocity constraints and initial rates, in NAME_model.h */
	EMIT_MODEL_VELOCITY_C,  /* their functions */
	EMIT_TEMPLATES
} EmitTemplate;

/* The file name of each tag, in the templates' folder (every entry set). */
extern const char *const emit_template_names[EMIT_TEMPLATES];

typedef struct {
	const char *outdir;
	const char *tmpldir;
	const RealType *rt;
	int verbose;
	const char *includes;   /* extra #include lines for the headers */
} EmitOpts;

/* The files of one model, filled in two steps that derive nothing, each from what the pipeline
 * derived before it: emit_methods, from the canonical Eoms and the energy (kin_energy), mass,
 * forces, dynamics, accel and the events of both methods' files, every body checked against
 * the limits before the Jacobians are derived; emit_model, after jac_derive of both Eoms and
 * kin_derive, the Jacobians and the model's own file, and then it writes all six files
 * together.  Printing makes nodes too (lowering, CSE's keys), and their ids order what is
 * printed: the pipeline runs the steps between the derivations in the order emission always
 * made its nodes in, so that the files stay as they were. */
typedef struct EmitFiles EmitFiles;
/* The + - * / and calls of the flat C for roots, lowered and scheduled as the files are (the
 * text is dropped): for choosing the cheaper of two equal forms of one output. */
long emit_cost(Node **roots, int n);
/* From here on, the compact emission: every function's products and sums computing the
 * arguments they share once (common.c) and its cells written as soon as they are complete
 * (cse_set_compact).  On for 3-D models; the planar models' files stay as they were. */
void emit_set_compact(int on);
long emit_solve_cost(Node **M, int n);  /* accel's L D L' solve over M's pattern */
EmitFiles *emit_methods(const Model *m, const Eom *lag, const Eom *tmt, const EmitOpts *o);
void emit_model(EmitFiles *files, const Model *m, const Eom *lag, const Eom *tmt,
                const Kinematics *kin, const EmitOpts *o);
void emit_registry(const char *const *names, int n, const EmitOpts *o);
/* Every name a model's generated files and its registry entry define at file scope (functions,
 * tables, macros, include guards, the files), each once; in the arena.  Of the model's name and
 * its events' names only, so a read Model is enough. */
int emit_symbols(const Model *m, const char ***out);
/* Before emit_registry: models whose names would clash in C (equal, or equal but for case), or
 * any name of emit_symbols (syms[i], nsyms[i] of them) that two models, or one model twice,
 * would define, end in an error naming both files and the name (paths[i] holds names[i]). */
void emit_registry_check(const char *const *names, const char *const *paths,
                         const char *const *const *syms, const int *nsyms, int n);

/* ---- pipeline.c: the engine's lifetime and the phases in order ---- */

typedef struct {
	const char *path;           /* the model file, or the name of text */
	const char *text;           /* when not NULL: the model itself, len bytes */
	size_t len;
	Bake *bake;
	int nbake;
	int dump;                   /* -d: sizes after each phase; 2: and every canonical cell */
	int check_only;             /* stop after the cross-check */
	const EmitOpts *emit;       /* write the files; NULL: write nothing */
	int registry;               /* with emit: and eom_models.c of this one model (eomsim) */
	const RealType *schedule;   /* schedule M and F of both methods in each of these types, */
	int nschedule;              /* in memory (the fuzz harness) */
	int form;                   /* FORM_AUTO, FORM_CANONICAL or FORM_STRUCTURED */
	int accel;                  /* ACCEL_AUTO, ACCEL_SOLVE or ACCEL_RECURSION (eomgen --accel) */
} PipeOpts;

/* ORDER Accel: the values of eomgen --accel (main.c), for the TMT file's accel. */
enum { ACCEL_AUTO, ACCEL_SOLVE, ACCEL_RECURSION };

/* ORDER Form: the values of eomgen --form (main.c).  FORM_AUTO: the structured form for a 3-D
 * model with a body whose orientation composes more than FORM_MAX_ROTATIONS rotations that move
 * with the coordinates (each doubles the expanded terms of everything below it), else the
 * canonical form. */
enum { FORM_AUTO, FORM_CANONICAL, FORM_STRUCTURED };
#define FORM_MAX_ROTATIONS 4

typedef struct {
	Model *m;
	Eom lag, tmt;               /* raw */
	Eom clag, ctmt;             /* canonical */
	Check check;
	JacCheck jcheck;            /* the Jacobians of clag and ctmt, with check_only or emit */
	Kinematics kin;             /* with emit; all NULL without */
	/* the TMT file's forces: as derived (tmt.F) where that costs at most half the operations of
	 * the canonical cells, with the costs (emit_cost) of both; 0 for models it is not asked of */
	int forces_as_derived;
	long forces_cost[2];        /* as derived, canonical */
	/* the TMT file's accel by the articulated-body recursion where the model is a tree it
	 * serves and that costs fewer operations than dynamics and the solve (costs of both) */
	Aba aba;
	int accel_by_aba;
	long accel_cost[2];         /* the recursion, dynamics and the solve */
} Pipe;

void engine_init(void);         /* a fresh engine; the arena is kept */
void engine_free(void);         /* everything the engine holds, the arena too */
/* 0, or the error's status (1 model, 2 usage) after its message, the engine freed.  On 0 the
 * engine stays alive for the caller until engine_free. */
int pipeline_run(const PipeOpts *o, Pipe *p);
int pipeline_registry(const char *const *paths, int n, const EmitOpts *o);

#endif
