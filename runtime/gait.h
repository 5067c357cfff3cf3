/*
 * gait.h: periodic gaits of a step-to-step map (gait.c) and the map of a walking model
 * (walkmap.c).
 *
 * Requires: C99, eom.h (for the walking model's map only).
 * Produces:
 *   - RtGaitMap, an abstract step-to-step (Poincare) map P: R^n -> R^n with the step's period
 *     and displacement, and the vector field f(x) of the flow it follows;
 *   - rt_gait_solve: the period-one fixed point x = P(x) by Newton's method with a backtracking
 *     line search on |P(x) - x|, the map's Jacobian by fourth-order central differences whose
 *     truncation error is estimated, the eigenvalues of the map restricted to the section
 *     (LAPACK dgeev on V' DP V without its first row and column, V orthonormal with first
 *     column f/|f|); every search within a budget of map evaluations and CPU time
 *     (RtGaitOptions), stopped with the reason when it is spent;
 *   - rt_gait_sweep: the gait continued over a parameter, and a brute-force bifurcation
 *     diagram with the parameter's values spread over threads, its progress told to a
 *     callback of the caller's (RtSweepOptions.progress);
 *   - rt_walkmap_* (walkmap.c): the map of a model with events, one step from just after an
 *     event to just after the next firing of the same event.
 * Every error is a message in the caller's structure; nothing is printed, no process started
 * (the gait's and the sweep's text, CSV, JSON and diagram, and the command eomsim --gait /
 * --sweep, are the program's: runtime/eomsim/gaitcmd.h).
 */
#ifndef GAIT_H
#define GAIT_H

#include "eom.h"

/* The state's dimension n of a map is at most this (the Jacobians are n*n on the stack of no
 * one: every buffer is allocated, the bound only refuses nonsense). */
#define RT_GAIT_MAX_N 256

typedef struct RtGaitMap RtGaitMap;

struct RtGaitMap {
	int n;
	/* One step from x: px = P(x) (n), out[0] the step's period, out[1], out[2], out[3] the
	 * origin's displacement, x, y, z (z 0 for a planar model).  0, or -1 with the reason in m->error (a fall, no event, a failed
	 * integration), or -2 with m->error when it gave up at cpu_deadline. */
	int (*step)(RtGaitMap *m, const double *x, double *px, double *out);
	/* The vector field at x (n).  0, or -1 with m->error. */
	int (*flow)(RtGaitMap *m, const double *x, double *f);
	/* The swept parameter set to value (NULL: the map has none). */
	void (*set_param)(RtGaitMap *m, double value);
	/* dst a copy of src with memory of its own (a thread's), or -1 with dst->error; release
	 * frees it.  NULL: a plain struct copy will do (ctx shared and read only). */
	int (*clone)(const RtGaitMap *src, RtGaitMap *dst);
	void (*release)(RtGaitMap *m);
	/* The absolute accuracy of P's values (the integrator's tolerances; about 1e-16 |x| for a
	 * closed form): it sets the difference quotients' step. */
	double accuracy;
	/* Set by gait.c before every step: the thread's CPU time (rt_thread_cpu, eom.h) at which
	 * step gives up (0: no limit; a map that cannot stop early may ignore it). */
	double cpu_deadline;
	void *ctx;
	char error[512];
};

typedef struct {
	double tol;             /* the state's convergence: the last Newton step, max norm (1e-10) */
	int max_iter;           /* Newton iterations (50) */
	int max_halvings;       /* line-search halvings per iteration (12) */
	/* The search's budget: map evaluations (100000) and the thread's CPU time in seconds
	 * (60), each evaluation at most a tenth of that (0: no limit).  Spent, the search stops
	 * with the reason. */
	long max_evals;
	double cpu_time;
} RtGaitOptions;

void rt_gait_defaults(RtGaitOptions *o);

typedef struct {
	int n;
	double *x;              /* the fixed point, n */
	double period, disp[3], step_length;  /* step_length = |disp|; disp[2] 0 when planar */
	int neig;               /* n - 1 */
	double *wr, *wi;        /* the section's eigenvalues, by decreasing modulus */
	int stable;             /* every |eigenvalue| < 1 */
	int iterations, map_evals;
	double cpu;             /* the search's CPU time, s (the thread's) */
	double residual;        /* |P(x) - x|, max norm, at the fixed point */
	double last_step;       /* the last Newton step, max norm */
	double jac_error;       /* the difference quotients' estimated error, largest entry */
	double deflation;       /* |DP f| / |f|: zero in exact arithmetic */
	double *jac;            /* DP at the fixed point, n*n row-major */
	void *mem;
	char error[640];
} RtGait;

/* The fixed point of map from x0, its eigenvalues and stability.  0, or -1 with g->error
 * (the map failing at the start or during the search, no decrease along the Newton direction,
 * a singular DP - I, iterations exhausted, the budget of o spent: "the search stopped ...").
 * o NULL: rt_gait_defaults.  rt_gait_free either way. */
int rt_gait_solve(RtGait *g, RtGaitMap *map, const double *x0, const RtGaitOptions *o);
void rt_gait_free(RtGait *g);

/* The map's Jacobian at x by fourth-order central differences, J n*n row-major, at a step
 * shrunk until successive quotients agree (through a discontinuity nearby, such as an event
 * grazing close to x, down to where they do); *err the estimated error (the difference of the
 * two closest successive quotients).  0, or -1 with map->error. */
int rt_gait_jacobian(RtGaitMap *map, const double *x, double *J, double *err, int *evals);

/* The section's eigenvalues of J (n*n) given the flow direction f: the eigenvalues of the
 * lower-right (n-1)*(n-1) block of V' J V (wr, wi: n - 1, sorted by decreasing modulus);
 * *deflation = |J f| / |f|.  0, or -1 (f zero, LAPACK failing). */
int rt_gait_section_eigenvalues(int n, const double *J, const double *f, double *wr, double *wi,
                                double *deflation);

/* ---- the sweep ---- */

typedef struct RtSweep RtSweep;

/* Where a sweep is, told to RtSweepOptions.progress. */
typedef enum {
	RT_SWEEP_GAIT_START,    /* value k's search begins */
	RT_SWEEP_GAIT_DONE,     /* value k's search ended: s->found[k] (else s->why[k]), gait the
	                         * search (its map_evals, cpu) */
	RT_SWEEP_BRUTE_DONE,    /* value k's brute force ended (s->nbrute[k], s->fell[k],
	                         * s->stopped[k], s->brute_why[k]), done of them so far */
	RT_SWEEP_END            /* every brute force ended (done of them), after the threads */
} RtSweepStage;

typedef struct {
	RtSweepStage stage;
	const RtSweep *s;       /* its count, steps and the entries of value k (and below k) */
	int k;                  /* the value's index (END: s->count) */
	int done;               /* the values this stage has done (GAIT_DONE, BRUTE_DONE: k's
	                         * included) */
	const RtGait *gait;     /* GAIT_DONE only, else NULL */
} RtSweepProgress;

typedef struct {
	double from, to, step;  /* the values from, from + step, ... up to to (inclusive) */
	int steps, keep;        /* the brute force: steps from the gait, the last keep recorded */
	double kick;            /* the brute force starts from the gait moved by kick (1e-3) in x */
	int threads;            /* 0: every core online */
	/* Told where the sweep is (NULL: nothing), with progress_ctx: the stages GAIT_START,
	 * GAIT_DONE and END on the caller's thread, BRUTE_DONE on any of the sweep's threads, one at
	 * a time (under the sweep's lock: keep it short). */
	void (*progress)(const RtSweepProgress *e, void *ctx);
	void *progress_ctx;
	/* each value's search within newton's budget, each value's brute force within its CPU
	 * time */
	RtGaitOptions newton;
} RtSweepOptions;

void rt_sweep_defaults(RtSweepOptions *o);

struct RtSweep {
	int count, n, steps, keep, threads;
	double *value;          /* count */
	/* the continued gait at each value: found (1), and where not, why */
	int *found;
	double *x, *period, *step_length;   /* count*n, count, count */
	double *wr, *wi;        /* count rows of n, the first n - 1 of each used */
	int *stable;
	char (*why)[320];
	/* the brute force: nbrute[k] recorded step periods brute[k*keep ...], and the first state
	 * coordinate after each of them brute_x[k*keep ...]; fell[k]: the step that failed (0:
	 * none), brute_why[k] why, stopped[k] 1 when the budget stopped it (not a fall) */
	int *nbrute, *fell, *stopped;
	double *brute, *brute_x;
	char (*brute_why)[320];
	void *mem;
	char error[512];
};

/* The number of values of from:to:step (to included within step/1e9), or -1 when step is not
 * positive, from > to, or there are more than 1e6. */
long rt_sweep_count(double from, double to, double step);

/* The gait continued along the values (each solution the next one's start, x0 the first's;
 * where it is lost, the last found is the start), then the brute force on every value, on
 * threads.  0, or -1 with s->error (options, memory, threads); rt_sweep_free either way. */
int rt_gait_sweep(RtSweep *s, RtGaitMap *map, const double *x0, const RtSweepOptions *o);
void rt_sweep_free(RtSweep *s);

/* ---- walkmap.c: the step map of a model with events ---- */

typedef struct {
	const RtModel *model;
	int method, event;      /* the event's index in the model's order */
	double *p, *u;          /* copies of the model's parameters and inputs */
	RtOptions opt;
	double t_max;           /* a step longer than this is a fall ("no EVENT within T s") */
	int sweep_param;        /* the parameter set_param changes, -1: none */
} RtWalkMap;

/* map on the model's event (index) with its own copies of p and u.  0, or -1 with
 * map->error. */
int rt_walkmap_init(RtGaitMap *map, RtWalkMap *proto, const RtModel *m, int method, int event,
                    const double *p, const double *u, const RtOptions *opt);
void rt_walkmap_free(RtGaitMap *map);

#endif
