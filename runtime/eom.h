/*
 * eom.h: the runtime's public header.
 *
 * Requires: C99; nothing else (SUNDIALS stays inside cvode.c, cvode_proj.c and cvode_core.c).
 * Produces: the model descriptor (sizes, names, defaults, the generated functions of both
 *   methods and of the energy; generated/eom_models.c lists every model of models/), the
 *   right-hand sides and their linear algebra (rhs.c, constrained.c, dense.c), the integrator
 *   interface RtIntegratorOps with its three peers (rk4.c, cvode.c, cvode_proj.c), the
 *   simulation driver (sim.c), and the linearization
 *   with LAPACK (linear.c: A, B, eigenvalues, controllability, LQR; beside sim.c, on rhs.c),
 *   and the walking of models with events (walk.c: on sim.c and the integrators' root finding,
 *   RtRootOps in rk4.c and cvode.c).  What a program using the library calls (the models,
 *   RtOptions and rt_options_default, rt_sim_init and friends, the linearization) says above
 *   its declaration which arguments may be NULL, who owns what, and where errors go.  No
 *   function of the library prints, starts a process or exits: errors are messages in the
 *   caller's structures, and what is said about them is the program's (runtime/eomsim/).
 *
 * The layers, each calling only those below it (a call through a pointer of RtSim, set by the
 * layer that owns it, is no call upward):
 *   walk.c             models with events: rt_sim_advance_events, resets, the origin, falls
 *                      (its state set up and freed by sim.c's init and free; the integrators'
 *                      root finding, RtRootOps, of rk4.c and cvode.c)
 *   sim.c              models by name; init/advance/free of a simulation through an
 *                      RtIntegratorOps; the right-hand side chosen once (sim->rhs), rt_rhs
 *   rk4.c, cvode.c,    the integrators, peers: each a const RtIntegratorOps that evaluates
 *   cvode_proj.c       sim->rhs; cvode_proj.c, CVODE projected onto phi = 0, Phi_q qd = 0,
 *                      also calls constrained.c's projection (RtIntegratorOps.projects)
 *   cvode_core.c       what the two CVODE integrators share; the one stand-in of a build
 *                      without CVODE
 *   constrained.c      models with constraints: the index-1 right-hand side, the projection
 *   rhs.c              the inputs with the time (sim->ut), xdot = (qd, M^-1 F) by Cholesky of a
 *                      model without constraints, the power
 *   dense.c            Cholesky; the state described for errors
 * A simulation integrates x = (q, qd) of one method, solving M(q) qdd = F(q, qd, u) at every
 * evaluation.
 */
#ifndef EOM_H
#define EOM_H

#include <stddef.h>     /* NULL, which the arguments below may be */

typedef void (*RtMassFn)(const double *q, const double *p, double *M);
typedef void (*RtForcesFn)(const double *q, const double *qd, const double *p, const double *u,
                           double *F);
/* R = M(q) qdd - F: Rq, Rqd (nq*nq) and Ru (nq*nu), row-major; any output may be NULL. */
typedef void (*RtJacobiansFn)(const double *q, const double *qd, const double *qdd,
                              const double *p, const double *u, double *Rq, double *Rqd,
                              double *Ru);
typedef void (*RtEnergyFn)(const double *q, const double *qd, const double *p, double *TV);
typedef void (*RtPositionsFn)(const double *q, const double *p, double *xy);
typedef void (*RtPowerFn)(const double *q, const double *qd, const double *p, const double *u, double *P);
/* A function of q and p (points, their Jacobians, the constraints and theirs). */
typedef void (*RtKinematicsFn)(const double *q, const double *p, double *out);
/* A bias of q, qd and p: a point's (dJ/dt) qd, or the constraints' -(d Phi_q/dt) qd. */
typedef void (*RtBiasFn)(const double *q, const double *qd, const double *p, double *out);

/* An event of the model (`event NAME when EXPR falling|rising [if ...]`, with its `impact` and
 * `set` lines): the guard EXPR(q, p) crossing zero in its direction while enabled holds, and the
 * reset map applied at that instant. */
typedef struct {
	const char *name;
	int direction;          /* -1: falling, +1: rising */
	int point;              /* the impact's point (index into point_names), -1: no impact */
	int release;            /* the origin leaves the ground and moves to the point */
	int nimpulse;           /* the impulse's length: 2 (3 in 3-D: without a normal), 1 (along
	                         * the normal), 0 */
	double (*guard)(const double *q, const double *p);
	/* 1 when the `if` holds (or there is none), 0 when not */
	int (*enabled)(const double *q, const double *qd, const double *p);
	/* The impact, then the relabelling: q_out, qd_out (nq each) and the impulse applied to the
	 * mechanism at the point (world x, y, and z in 3-D; or along the normal: 3 reals are
	 * always room enough).  0, or nonzero when the impact's
	 * KKT system is singular at q, or one of the RtResetCheck codes (q_out, qd_out not written). */
	int (*reset)(const double *q, const double *qd, const double *p, double *q_out,
	             double *qd_out, double *impulse);
} RtEvent;

/* A reset's codes for what only a run can check (event.c's event_check_code makes them): a
 * restitution outside [0, 1] of parameters only, or of the coordinates (its value in
 * impulse[0]); a relabelling whose Jacobian is singular at q (its determinant scaled to the sizes
 * of q and of the new values in impulse[0], when impulse is not NULL). */
enum { RT_RESET_RESTITUTION = -2, RT_RESET_RESTITUTION_Q = -3, RT_RESET_SINGULAR_SET = -4 };

/* The forces and the power take u with one element more than the inputs: u[nu] is the time t
 * (the registry's entries pass it on to the models whose forces take t), so every model is
 * called alike. */
enum { RT_LAGRANGE, RT_TMT, RT_NMETHODS };

typedef struct {
	const char *name;
	RtMassFn mass;
	RtForcesFn forces;
	RtJacobiansFn jacobians;    /* NULL: none (CVODE then takes difference quotients) */
	/* qdd = M^-1 F in one call (M and F in one pass, an unrolled L D L' solve); work: nq*nq
	 * reals.  0, or the 1-based index of the first pivot that is not positive.  NULL: mass,
	 * forces and Cholesky. */
	int (*accel)(const double *q, const double *qd, const double *p, const double *u,
	             double *qdd, double *work);
	const RtEvent *events;      /* RtModel.nevents of them, in the model's order; NULL: none */
} RtMethod;

typedef struct {
	const char *name;
	int nq, np, nu;
	const char *const *q_names, *const *p_names, *const *u_names;
	const double *q_init, *p_defaults, *u_defaults;
	RtMethod methods[RT_NMETHODS];
	RtEnergyFn energy;
	int nbodies;
	const char *const *body_names;
	RtPositionsFn positions;    /* the bodies' centres of mass: x, y (z) of each (dim) */
	RtPowerFn power; /* qd . Q of the force lines and loads, NULL when unknown */
	/* The points: the named points, then every body's centre of mass (by the body's name). */
	int npoints;
	const char *const *point_names;
	RtKinematicsFn points;          /* x, y (z) of each: dim*npoints */
	RtKinematicsFn point_jacobians; /* dim*npoints rows of nq */
	RtBiasFn point_bias;            /* (dJ/dt) qd: dim*npoints */
	/* Holonomic constraints phi(q, p) = 0: M qdd = F + Phi_q' lambda, Phi_q qdd = gamma.
	 * nconstraints 0 (and the functions NULL, in a descriptor written by hand): none. */
	int nconstraints;
	const char *const *constraint_names;
	RtKinematicsFn constraints;         /* phi: nconstraints */
	RtKinematicsFn constraint_jacobian; /* Phi_q: nconstraints rows of nq */
	RtBiasFn constraint_bias;           /* gamma = -(d Phi_q/dt) qd: nconstraints */
	/* Events (each method's RtMethod.events), and the ground: the line (the plane, in 3-D)
	 * through the origin with this normal of dim components (pointing to the mechanism's side;
	 * `ground NX, NY`, default 0, 1; `ground NX, NY, NZ`, default 0, 0, 1). */
	int nevents;
	void (*ground)(const double *p, double *normal);
	/* Velocity constraints A(q) qd = 0 (`constraint NAME velocity`, a `rolling`'s NAME_1 and
	 * NAME_2): M qdd = F + Phi_q' lambda + A' mu, A qdd = -(dA/dt) qd; the multipliers are
	 * sim->lambda after the holonomic ones.  nvelocity 0 (the functions NULL): none. */
	int nvelocity;
	const char *const *velocity_names;
	RtKinematicsFn velocity_jacobian;   /* A: nvelocity rows of nq */
	RtBiasFn velocity_bias;             /* -(dA/dt) qd: nvelocity */
	/* The initial rates of the model's `velocities` lines, of p (nq values; 0 where
	 * velocity_given[i] is 0: a rate left out, solved from the constraints).  NULL: none. */
	void (*velocities)(const double *p, double *qd);
	const int *velocity_given;
	/* The dimension (rt_model_dim): 3 for a 3-D model, whose positions, points, their
	 * Jacobians and biases and the ground's normal have x, y, z; 2 for a planar one, x, y (0
	 * in a descriptor written by hand before there were 3-D models: planar too). */
	int dim;
	/* A 3-D model's orientations: R[9*i + 3*r + c], row r, column c of body i's rotation,
	 * world from body (its columns the body's axes in the world; the identity for a point
	 * mass without R).  NULL for a planar model. */
	RtKinematicsFn orientations;
} RtModel;

/* The multipliers of a model: nconstraints + nvelocity (sim->lambda's length), and the name of
 * the i-th (a holonomic constraint's, then a velocity constraint's). */
int rt_nmultipliers(const RtModel *m);
const char *rt_multiplier_name(const RtModel *m, int i);

/* ---- using the library (README: "Using the runtime library") ----
 *
 * A program finds a model, starts a simulation of it and advances it to the times it wants:
 *   const RtModel *m = rt_find_model("pendulum");
 *   RtSim sim;
 *   if (rt_sim_init(&sim, m, RT_LAGRANGE, NULL, NULL, NULL, NULL, NULL) == 0)
 *       rt_sim_advance(&sim, 1.0);      (then sim.t, sim.x; on -1 the reason in sim.error)
 *   rt_sim_free(&sim);
 * and links with `pkg-config --cflags --libs eomrt`.  Every RtModel is the library's, constant
 * and static: never freed, never written.  The arrays a caller gives are read as they are
 * (no copies unless said), and none is written.  A function declared here that fails says why
 * in a buffer of the structure it was given (RtSim.error, RtLinear.error) and prints nothing. */

/* m's dimension: 3 for a 3-D model, else 2 (RtModel.dim 2, or 0). */
int rt_model_dim(const RtModel *m);

/* Every built-in model (the models/ of the build), in the order of models/, then NULL. */
extern const RtModel *const rt_models[];

/* The built-in model of this name (RtModel.name, as `eomsim --list` prints it), or NULL when
 * there is none. */
const RtModel *rt_find_model(const char *name);

/* ---- linear algebra ---- */

/* Factor the symmetric n*n matrix A (row-major) as L L' in place (lower triangle).  Returns 0,
 * or the 1-based index of the first pivot that is not positive. */
int rt_cholesky(int n, double *A);
/* Solve L L' x = b in place, L from rt_cholesky. */
void rt_cholesky_solve(int n, const double *L, double *b);

/* ---- simulation ---- */

/* Every integrator, in the order of rt_integrators[] (sim.c).  ORDER: rt_integrators */
typedef enum { RT_CVODE, RT_RK4, RT_NINTEGRATORS } RtIntegrator;

/* The most RK4 steps of one simulation: the steps are counted exactly (below 2^31, so in any
 * long) and a run that needs more is refused before it starts. */
#define RT_RK4_MAX_STEPS 1000000000L

/* How a simulation integrates.  rt_options_default() gives eomsim's defaults; change the fields
 * wanted from there.  A zeroed RtOptions is not usable as it stands: it asks for CVODE with
 * rtol = atol = 0 (which CVODE refuses at the first advance) or, for RK4, a step of 0 (refused
 * by rt_sim_init). */
typedef struct {
	RtIntegrator integrator; /* default: RT_CVODE when rt_have_cvode(), else RT_RK4 */
	double rtol, atol;      /* CVODE; default 1e-10, 1e-12 */
	double step;            /* RK4: the largest step; an output interval is cut into equal ones
	                         * (default 1e-3) */
	int lmm_bdf;            /* CVODE: BDF instead of Adams-Moulton (default 0: Adams; a
	                         * constrained model always takes BDF) */
	/* Inputs computed at every evaluation, before the forces (eomsim --input): u[0..nu) from t
	 * and x = (q, qd); 0, or -1 when they cannot be.  NULL: u as given. */
	int (*input)(void *ctx, double t, const double *x, double *u);
	void *input_ctx;
	int jac_fd;             /* CVODE: difference quotients even when the model has Jacobians
	                         * (default 0) */
	/* Models with events: the longest time from the start or the last event to the next one;
	 * a step that takes longer is a fall (rt_sim_advance_events).  0: RT_STEP_TIME. */
	double step_time;
	/* Integrate RtSim.nc_work alongside the state: CVODE's quadrature under the state's
	 * tolerances, RK4's own stages.  0: not integrated (it stays 0). */
	int work;
	/* The calling thread's CPU time (rt_thread_cpu) past which the integration stops with an
	 * error (CVODE's right-hand side and root passes, RK4's steps check it); 0: no limit.
	 * The step maps of --gait and --sweep set it, so that no evaluation runs for ever. */
	double cpu_deadline;
} RtOptions;

/* eomsim's defaults: CVODE if this build has it (else RK4), rtol 1e-10, atol 1e-12, Adams, the
 * model's analytic Jacobian, an RK4 step of 1e-3, no input hook, step_time 0 (RT_STEP_TIME).
 * What rt_sim_init takes for a NULL opt. */
RtOptions rt_options_default(void);

/* The integrator's counts since rt_sim_init (sim->stats, brought up to date by every advance). */
typedef struct {
	long steps, rhs_evals, jac_evals, lin_rhs_evals, err_test_fails, nonlin_iters,
		nonlin_fails;
	double last_step;
	int order;
	int analytic_jac;       /* CVODE: the Jacobian was the model's (no rhs for difference quotients) */
	/* Models with events (walk.c): the events that fired, the roots found and integrated past
	 * (a guard's zero where its condition did not hold), the evaluations of the root
	 * functions (every guard and every body's height above the ground) */
	long events, roots_passed, root_evals;
} RtStats;

typedef struct RtSim RtSim;
typedef struct RtRootOps RtRootOps;

/* An integrator: what sim.c knows of it.  A new one (IDA, root finding) is a file with one of
 * these and a line in rt_integrators[] (and in rt_constrained_integrators[], sim.c). */
typedef struct {
	const char *name;       /* "CVODE", "RK4" */
	/* Start at sim->t from sim->x (already checked finite, its right-hand side evaluated);
	 * state of its own in sim->integ.  0, or -1 with sim->error. */
	int (*init)(RtSim *sim);
	/* Integrate to exactly tout > sim->t, updating sim->x and sim->t.  0, or -1
	 * with sim->error naming the state. */
	int (*advance)(RtSim *sim, double tout);
	/* Fill sim->stats with the counts so far. */
	void (*stats)(RtSim *sim);
	/* Release sim->integ (may be half built by a failed init) and set it to NULL. */
	void (*free)(RtSim *sim);
	/* 1: every advance leaves a constrained model's state on phi = 0, Phi_q qd = 0 (the
	 * integrator projects it itself); 0: sim.c projects it after every advance. */
	int projects;
	/* Its root finding (walk.c's events and restarts); NULL: it finds no roots. */
	const RtRootOps *roots;
} RtIntegratorOps;

/* One simulation: filled by rt_sim_init, released by rt_sim_free; not to be copied.  A caller
 * reads t, x, error, stats (and warning, lambda, origin, v_offset, impact_work where they apply)
 * and writes t, x and origin only before rt_sim_restart; every other field is the runtime's. */
struct RtSim {
	const RtModel *model;
	const RtMethod *method;
	const double *p, *u;    /* the arrays given to rt_sim_init (or the model's), kept */
	int n;                  /* 2 * nq */
	double t;               /* the time of x: 0 after rt_sim_init, tout after an advance */
	double *x;              /* the state at t, n reals: q (nq), then qd (nq); the simulation's own
	                         * until rt_sim_free */
	double *work;           /* the right-hand side's M (nq*nq) and F (nq) */
	double *ut;             /* the u the generated functions get: nu inputs, then t */
	RtOptions opt;
	RtStats stats;
	const RtIntegratorOps *ops;
	void *integ;            /* the integrator's own state */
	/* The right-hand side the integrators evaluate, chosen by rt_sim_init for the model:
	 * rt_unconstrained_rhs, or rt_constrained_rhs for a model with constraints. */
	int (*rhs)(RtSim *sim, double t, const double *x, double *xdot);
	char error[512];        /* what went wrong (after a -1), with the time and the state */
	/* Constrained models (nconstraints > 0): lambda at sim->t after init and every advance,
	 * the buffers of constrained.c, and what init changed in the given state ("" if nothing). */
	double *lambda;
	void *cons;
	char warning[256];
	/* Models with events: the origin's world position, x, y (and z for a 3-D model; 0 for a
	 * planar one), moved by every release; walk.c's state. */
	double origin[3];
	void *walk;
	void (*walk_free)(RtSim *sim);  /* set by walk.c with sim->walk; rt_sim_free calls it */
	/* Models with events: what the resets did to the energy since rt_sim_init (walk.c, at each
	 * event, from q-, qd- before the reset to q+, qd+ after).  v_offset sums V(q-) - V(q+): a
	 * reset moves no body (the impact changes velocities, the relabelling and the origin's move
	 * name the same configuration anew), so V + v_offset is the potential from the world's
	 * frame, continuous across events.  impact_work sums T(q+, qd+) - T(q-, qd-): the kinetic
	 * energy the impacts gave (negative: taken). */
	double v_offset, impact_work;
	/* With opt.work: W, the work of the non-conservative forces from rt_sim_init to sim->t,
	 * the integral of RtModel.power at the inputs and the time as the right-hand side applies
	 * them (the input hook included); the impacts' work is impact_work's, not W's. */
	double nc_work;
};

/* Start a simulation of model m by method (RT_LAGRANGE or RT_TMT; both give the same motion)
 * at t = 0 from (q0, qd0).
 *   sim     filled in (any previous content is overwritten, not freed); must not be NULL.
 *   m       a model, from rt_find_model or rt_models[]; NULL is an error (sim->error).
 *   p       the parameters, m->np reals in the order of m->p_names.  NULL: m->p_defaults.
 *   u       the inputs, m->nu reals in the order of m->u_names, held for the whole run (or
 *           replaced at every evaluation by opt->input).  NULL: m->u_defaults.
 *           p and u are not copied: the simulation keeps the pointers (sim->p, sim->u) and
 *           reads them at every evaluation, so the arrays must outlive it.
 *   q0      the initial positions, m->nq reals (m->q_names).  NULL: m->q_init.
 *   qd0     the initial velocities, m->nq reals.  NULL: the model's `velocities` lines
 *           (m->velocities; the rates they leave out solved from the constraints, the others
 *           held), or zero (at rest) for a model without.
 *           q0 and qd0 are copied into sim->x; for a model with constraints the state is
 *           first projected onto them (sim->warning says how far it moved).
 *   opt     copied into sim->opt.  NULL: rt_options_default().
 * Returns 0, or -1 with the reason in sim->error (a state that is not finite, a mass matrix that
 * is not positive definite, constraints that cannot be met, an option refused, no memory).
 * Either way rt_sim_free(sim) must be called once. */
int rt_sim_init(RtSim *sim, const RtModel *m, int method, const double *p, const double *u,
                const double *q0, const double *qd0, const RtOptions *opt);
/* Integrate to exactly tout > sim->t: sim->t = tout, sim->x the state there, sim->stats
 * updated.  A model's events are integrated past, not fired (rt_sim_advance_events fires them).
 * Returns 0, or -1 with sim->error (the integrator failed, the state is not finite, a constraint
 * cannot be met), after which the simulation can only be freed. */
int rt_sim_advance(RtSim *sim, double tout);
/* Release what rt_sim_init allocated (sim->x among it); sim itself is the caller's.  Safe after a
 * failed rt_sim_init. */
void rt_sim_free(RtSim *sim);

/* The simulation's right-hand side at (t, x): sim->rhs, xdot = (qd, qdd) with qdd from
 * M qdd = F for a model without constraints, M qdd = F + Phi_q' lambda, Phi_q qdd = gamma
 * (sim->lambda the multipliers at x) for one with.  0, or 1 for a non-finite value
 * (recoverable: the step can be retried smaller), or -1 when M is not positive definite, the
 * constraints are singular or the inputs cannot be evaluated (message in sim->error). */
int rt_rhs(RtSim *sim, double t, const double *x, double *xdot);

/* ---- rhs.c ---- */

/* sim->ut at (t, x): the inputs as given (sim->u) or computed by opt.input, then t at index
 * nu; what every right-hand side and the power pass to the generated functions.  0, or -1
 * with sim->error (the input hook failed). */
int rt_inputs_at(RtSim *sim, double t, const double *x);

/* As rt_rhs, for a model without constraints: xdot = (qd, M^-1 F), with sim->work for M and F
 * (the generated accel where the method has it). */
int rt_unconstrained_rhs(RtSim *sim, double t, const double *x, double *xdot);

/* *P = RtModel.power at (t, x), with the inputs evaluated as rt_rhs evaluates them (0 for a
 * model without power).  0, 1 for a non-finite value, or -1 when the inputs cannot be
 * evaluated (message in sim->error). */
int rt_power(RtSim *sim, double t, const double *x, double *P);

/* sim->error = msg, the method, the time and every coordinate and velocity by name. */
void rt_describe_state(RtSim *sim, double t, const double *x, const char *msg);

/* ---- linear.c: linearization, controllability, LQR (LAPACK) ---- */

/* The state is an equilibrium when every |xdot_i| (qd and qdd) is at most this. */
#define RT_EQUILIBRIUM_TOL 1e-9
/* Stability and stabilisability, relative: an eigenvalue of a matrix X is stable only when its
 * real part is below -RT_STABILITY_TOL * |X|_1 (the largest column sum), so that a mode without
 * damping, whose real part LAPACK returns as a rounding error of either sign (up to about
 * sqrt(DBL_EPSILON) |X| for a double eigenvalue), is never taken for a stable one; and
 * [A - lambda I, B] has full rank when its smallest singular value is above RT_STABILITY_TOL
 * times its largest. */
#define RT_STABILITY_TOL 1e-7
/* Above this relative residual of the Riccati equation, |A'P + PA - P B R^-1 B' P + Q|_1 /
 * (|A'P|_1 + |PA|_1 + |P B R^-1 B' P|_1 + |Q|_1), an LQR gain is called inaccurate
 * (rt_lqr_warning; MATLAB's lqr warns so too); a well-scaled problem leaves about 1e-15, and a
 * residual of 1 or more is refused. */
#define RT_RICCATI_TOL 1e-8

/* What rt_linearize_with is told (indices into the model's q_names); every field 0 or NULL:
 * the defaults. */
typedef struct {
	/* A constrained model's independent coordinates, nq - nconstraints of them; NULL: the
	 * columns of Phi_q that QR with column pivoting (dgeqp3) takes last.  The rest (dependent)
	 * must have an invertible Phi_q at the state. */
	const int *independent;
	int nindependent;
	/* The coordinates kept in x, each with its speed, in this order (each one independent);
	 * NULL: every independent coordinate and speed, less, at a state that is not an
	 * equilibrium, the cyclic coordinates (their columns of A zero: the equations do not depend
	 * on them), whose speeds stay. */
	const int *states;
	int nstates;
	/* Without states: the coordinates kept (every independent speed stays), instead of those
	 * the search for cyclic ones keeps; what a sweep passes on from its first value, so that x
	 * is the same at every value.  NULL: searched. */
	const int *keep_q;
	int nkeep_q;
	/* A model with velocity constraints: its independent speeds, nq - nconstraints -
	 * nvelocity of them (what a sweep passes on from its first value); NULL: the columns of
	 * [Phi_q; A] that QR with column pivoting leaves, the dependent coordinates' rates taken
	 * first, the rates of the states named and then those of the velocities lines last. */
	const int *independent_speeds;
	int nindependent_speeds;
} RtLinOptions;

typedef struct {
	/* x = (q[state_q[0]], ..., q[state_q[nxq-1]], qd[state_q[nxq]], ..., qd[state_q[n-1]]):
	 * n = 2 nq for a model without constraints and options; for a constrained one the
	 * independent coordinates and speeds (on the constraint manifold: the dependent ones
	 * follow), less those left out */
	int n, nu;
	int nxq, *state_q;
	int full_n;             /* nind + nspeeds: x before states were left out */
	int nind, *independent; /* the independent coordinates (all of them without constraints) */
	int nspeeds, *speeds;   /* the independent speeds (the rates of these coordinates): the
	                         * independent coordinates' without velocity constraints */
	double *q, *qd;         /* the state linearized about (nq each): on the constraints */
	double fd_error;        /* constrained: the difference quotients' error estimate (Ridders),
	                         * relative to the largest entry of A and B; 0: analytic */
	int steady;             /* every kept state's rate at most RT_EQUILIBRIUM_TOL */
	double kept_xdot_max;
	char note[512];         /* what was done: the state projected, coordinates left out ("") */
	const char *error_opt;  /* with error: the option it is about ("--independent", "--states")
	                         * or NULL */
	void *imem;
	double *A, *B;          /* n*n and n*nu, row-major: xdot ~ A dx + B du */
	double *wr, *wi;        /* the eigenvalues of A (dgeev) */
	double *xdot;           /* f(x, u) at the point */
	double xdot_max;
	int equilibrium;
	int ctrb_rank;          /* of [B, AB, ..., A^(n-1) B]: singular values above ctrb_tol */
	double ctrb_tol;        /* max(n, n nu) * largest singular value * DBL_EPSILON */
	/* With inputs: every eigenvalue of A that is not stable (RT_STABILITY_TOL) passes the PBH
	 * test, rank [A - lambda I, B] = n (zgesvd).  When one fails, stab_why names it, its rank
	 * and the combination of the state (by name) that moves as exp(lambda t) whatever u. */
	int stabilisable;
	double stab_scale;      /* |A|_1: stable means a real part below -RT_STABILITY_TOL * this */
	char stab_why[640];
	int have_lqr, cl_stable; /* cl_stable: every eigenvalue of A - B K stable (RT_STABILITY_TOL) */
	double riccati_residual; /* have_lqr: the relative residual of P (RT_RICCATI_TOL) */
	double *K;              /* nu*n, row-major: u = -K x (rt_lqr) */
	double *cl_wr, *cl_wi;  /* eigenvalues of A - B K */
	void *mem;
	char error[1024];
} RtLinear;

/* A, B, eigenvalues, equilibrium, controllability and stabilisability of model m by method at
 * (q, qd, u), into L (overwritten; its arrays are L's own until rt_linear_free).  None of the
 * arrays may be NULL (pass m->p_defaults, m->q_init and zeros for the defaults): p has m->np
 * reals, q and qd m->nq, and u m->nu + 1: the inputs, then the time t at which forces that
 * depend on time are taken (the forces' convention above).  A model without constraints: from
 * its generated Jacobians.  One with holonomic constraints: the reduced dynamics on the
 * constraint manifold, x = (q_ind, qd_ind), the dependent coordinates by Newton on phi = 0 and
 * their speeds -Phi_dep^-1 Phi_ind qd_ind, qdd from the index-1 solve [[M, -Phi_q'], [Phi_q, 0]]
 * (qdd, lambda) = (F, gamma), differentiated by Ridders' extrapolation of central differences
 * (L->fd_error); a state off the constraints is projected first (L->note says so).  One with
 * velocity constraints: x = (q_ind, u_ind), u_ind its independent speeds (L->speeds), the other
 * rates from [Phi_q; A] qd = 0, the same solve on the stacked constraints, q_ind's rates
 * differentiated too.  0, or -1
 * with L->error (and L->error_opt when an option is at fault: the independent coordinates
 * named are not nq - nc or leave Phi_q singular, a state named is dependent; a model without
 * Jacobians, M not positive definite, singular constraints, a linearization that is not
 * finite); rt_linear_free either way.  o NULL: the defaults. */
int rt_linearize_with(RtLinear *L, const RtModel *m, int method, const double *p,
                      const double *u, const double *q, const double *qd, const RtLinOptions *o);
/* rt_linearize_with with the defaults. */
int rt_linearize(RtLinear *L, const RtModel *m, int method, const double *p, const double *u,
                 const double *q, const double *qd);
/* State i's name ("th1", or "th1_dot" for a speed) into b, returned. */
const char *rt_linear_state_name(const RtLinear *L, const RtModel *m, int i, char *b,
                                 size_t size);
/* After a successful rt_linearize: K from the continuous algebraic Riccati equation with
 * Q = diag(Qd) (n reals, >= 0) and R = diag(Rd) (nu reals, > 0), neither NULL; L->K, the
 * closed loop's eigenvalues L->cl_wr, L->cl_wi, L->cl_stable and L->riccati_residual filled,
 * L->have_lqr set.  0, or -1 with L->error (no inputs, (A, B) not stabilisable, the Hamiltonian's
 * eigenvalues not split into n stable ones, a residual of 1 or more, LAPACK failed). */
int rt_lqr(RtLinear *L, const double *Qd, const double *Rd);
/* After rt_lqr: NULL, or into b why the gain is inaccurate (its residual above RT_RICCATI_TOL). */
const char *rt_lqr_warning(const RtLinear *L, char *b, size_t size);
/* Release L's arrays (L itself is the caller's). */
void rt_linear_free(RtLinear *L);

/* ---- the integrators: rk4.c, cvode.c, cvode_proj.c (without SUNDIALS: cvode_core.c's
 * stand-in, whose init says CVODE is not in this build) ---- */

/* rt_cvode_proj_ops: CVODE (BDF) on the index-1 form of a constrained model, projected onto
 * phi = 0 and Phi_q qd = 0 after every step (projects = 1); sim.c takes it for constrained
 * models when CVODE is asked for. */
extern const RtIntegratorOps rt_rk4_ops, rt_cvode_ops, rt_cvode_proj_ops;

/* ---- constrained.c: M qdd = F + Phi_q' lambda, Phi_q qdd = gamma ---- */

/* Buffers, and sim->x projected onto the constraints (sim->warning says how far).  0, or -1
 * with sim->error (a singular set of constraints, no consistent state nearby). */
int rt_constrained_init(RtSim *sim);
/* rt_constrained_init, the rates given marks (nq flags; NULL: none) held while the others are
 * solved from the constraints (the model's velocities lines), before the projection. */
int rt_constrained_init_given(RtSim *sim, const int *given);
void rt_constrained_free(RtSim *sim);
/* x = (q, qd) in place: Gauss-Newton to phi(q) = 0 (minimum-norm steps) until the correction
 * is rounding, then qd onto the null space of Phi_q in the metric of M (the velocity the
 * constraints' impulse leaves); the Euclidean lengths of both changes in *dq, *dv (either may
 * be NULL). */
int rt_constrained_project(RtSim *sim, double *x, double *dq, double *dv);
/* As rt_rhs, for a constrained model; sim->lambda gets the multipliers at x. */
int rt_constrained_rhs(RtSim *sim, double t, const double *x, double *xdot);
/* sim->lambda at (sim->t, sim->x).  0, or -1 with sim->error. */
int rt_constrained_lambda(RtSim *sim);
/* phi and Phi_q qd at sim->x, nconstraints each: how far the state is off the
 * constraints. */
void rt_constrained_residuals(const RtSim *sim, double *phi, double *phi_dot);
/* A qd at sim->x, nvelocity values: how far the state is off the velocity constraints. */
void rt_velocity_residuals(const RtSim *sim, double *a_qd);

/* ---- walk.c: events, impacts, steps ---- */

typedef struct {
	int event;              /* the event's index in RtModel's order */
	double t;               /* when it fired */
	double impulse[3];      /* its impulse (the event's nimpulse of them; the rest 0) */
	double origin_before[3];
	const double *x_before; /* the state just before the reset (n reals, walk.c's: valid until
	                         * the next call) */
} RtHit;

/* The default of RtOptions.step_time, s. */
#define RT_STEP_TIME 10.0

/* Integrate toward tout > sim->t, stopping at the first enabled event: its reset applied to
 * sim->x (sim->origin moved by a release, its changes of V and T added to sim->v_offset and
 * sim->impact_work) and the integrator restarted at sim->t.  0: tout
 * reached; 1: an event fired at sim->t <= tout (*hit filled; call again to go on); -1: an error
 * or a fall, with sim->error. */
int rt_sim_advance_events(RtSim *sim, double tout, RtHit *hit);

/* Events closer together than RT_ZENO_DT, RT_ZENO_EVENTS times in a row, end a walk with an
 * error: the accumulation of impacts (Zeno) of a ball coming to rest, or of a guard and its
 * reset that do not separate, which would otherwise take every step the integrator can make. */
#define RT_ZENO_DT 1e-6
#define RT_ZENO_EVENTS 100

/* After sim->t, sim->x (and sim->origin) were changed by hand: the integrator starts again
 * there, and so does the step's time limit.  0, or -1 with sim->error. */
int rt_sim_restart(RtSim *sim);

/* The root functions walk.c gives an integrator: n functions of (t, x), each crossing zero in
 * its direction (-1 falling, +1 rising), every root located to the integrator's accuracy and
 * returned at the side where the crossing has happened (so that a restart there does not find
 * it again). */
typedef struct {
	int n;
	const int *direction;
	/* out: the n values at (t, x).  0, or -1 with sim->error */
	int (*g)(RtSim *sim, double t, const double *x, double *out);
	/* Whether root i found at (t, x) stops the integration; 0: integrate past it. */
	int (*stops)(RtSim *sim, int i, double t, const double *x);
} RtRoots;

/* An integrator's root finding (cvode.c: CVodeRootInit; rk4.c: the crossing of every step
 * located by re-stepping, on the RK4 solution itself): RtIntegratorOps.roots of rt_cvode_ops
 * and rt_rk4_ops. */
struct RtRootOps {
	/* roots stays the caller's and must outlive the simulation.  0, or -1 with sim->error */
	int (*init)(RtSim *sim, const RtRoots *roots);
	/* Toward tout > sim->t, stopping at the first root that stops: 0 at tout; 1 at root
	 * *which, sim->t and sim->x there; -1 with sim->error. */
	int (*advance)(RtSim *sim, double tout, int *which);
	/* Start again at sim->t from sim->x (changed by a reset or by hand). */
	int (*restart)(RtSim *sim);
};

extern const RtRootOps rt_cvode_root_ops, rt_rk4_root_ops;


/* Whether this build has CVODE. */
int rt_have_cvode(void);

/* The calling thread's CPU time in seconds (CLOCK_THREAD_CPUTIME_ID; the process's, clock(),
 * where there is no such clock): the clock of RtOptions.cpu_deadline. */
double rt_thread_cpu(void);

/* 1 when opt.cpu_deadline is set and passed, with sim->error saying so at t; else 0. */
int rt_cpu_spent(RtSim *sim, double t);

/* The number of RK4 steps for span at a largest step h: ceil(span / h), as a double so that it
 * can be compared with RT_RK4_MAX_STEPS before it is converted. */
double rt_rk4_steps(double span, double h);

#endif
