/*
 * eom.h: the runtime's public header.
 *
 * A model is a descriptor (sizes, names, defaults, the generated functions of both methods and
 * of the energy); generated/eom_models.c lists every model of models/.  A simulation integrates
 * x = (q, qd) of one method, solving M(q) qdd = F(q, qd, u) by Cholesky at every evaluation,
 * with CVODE or a fixed-step RK4.
 */
#ifndef EOM_H
#define EOM_H

typedef void (*RtMassFn)(const double *q, const double *p, double *M);
typedef void (*RtForcesFn)(const double *q, const double *qd, const double *p, const double *u,
                           double *F);
typedef void (*RtEnergyFn)(const double *q, const double *qd, const double *p, double *TV);
typedef void (*RtPositionsFn)(const double *q, const double *p, double *xy);

enum { RT_LAGRANGE, RT_TMT, RT_NMETHODS };

typedef struct {
	const char *name;
	RtMassFn mass;
	RtForcesFn forces;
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
	RtPositionsFn positions;    /* the bodies' centres of mass, x and y of each */
} RtModel;

/* NULL-terminated, in the order of models/. */
extern const RtModel *const rt_models[];

const RtModel *rt_find_model(const char *name);

/* ---- linear algebra ---- */

/* Factor the symmetric n*n matrix A (row-major) as L L' in place (lower triangle).  Returns 0,
 * or the 1-based index of the first pivot that is not positive. */
int rt_cholesky(int n, double *A);
/* Solve L L' x = b in place, L from rt_cholesky. */
void rt_cholesky_solve(int n, const double *L, double *b);

/* ---- simulation ---- */

typedef enum { RT_CVODE, RT_RK4 } RtIntegrator;

typedef struct {
	RtIntegrator integrator;
	double rtol, atol;      /* CVODE */
	double step;            /* RK4: the largest step */
	int lmm_bdf;            /* CVODE: BDF instead of Adams-Moulton */
} RtOptions;

typedef struct {
	long steps, rhs_evals, jac_evals, lin_rhs_evals, err_test_fails, nonlin_iters,
		nonlin_fails;
	double last_step;
	int order;
} RtStats;

typedef struct RtSim RtSim;
struct RtSim {
	const RtModel *model;
	const RtMethod *method;
	const double *p, *u;
	int n;                  /* 2 * nq */
	double t;
	double *x;              /* current state, n */
	double *work;           /* M (nq*nq), F (nq), RK4 stages (5 n) */
	RtOptions opt;
	RtStats stats;
	void *cvode;            /* the CVODE integrator, when used */
	char error[512];        /* what went wrong, with the time and the state */
};

/* 0 on success; otherwise the message is in sim->error. */
int rt_sim_init(RtSim *sim, const RtModel *m, int method, const double *p, const double *u,
                const double *q0, const double *qd0, const RtOptions *opt);
int rt_sim_advance(RtSim *sim, double tout);
void rt_sim_free(RtSim *sim);

/* The right-hand side: xdot = (qd, M^-1 F).  0, or 1 for a non-finite value (recoverable: the
 * step can be retried smaller), or -1 when M is not positive definite (message in sim->error). */
int rt_rhs(RtSim *sim, double t, const double *x, double *xdot);

/* sim->error = msg, the method, the time and every coordinate and velocity by name. */
void rt_describe_state(RtSim *sim, double t, const double *x, const char *msg);

/* Whether this build has CVODE. */
int rt_have_cvode(void);

/* ---- cvode.c (or its stand-in without SUNDIALS) ---- */

int rt_cvode_init(RtSim *sim);
int rt_cvode_advance(RtSim *sim, double tout);
void rt_cvode_free(RtSim *sim);

#endif
