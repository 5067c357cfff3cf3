/*
 * cvode_core.h: what the two CVODE integrators share, cvode.c's and cvode_proj.c's projected
 * one (private to them; SUNDIALS 6 types, so never included where CVODE is not built).
 *
 * Requires: eom.h, the SUNDIALS headers below; cvode_core.c defines the functions.
 * Produces: RtCvodeCore (context, state vector, CVODE memory, dense matrix and solver) and its
 *   life: rt_cvode_core_init (the state from sim->x, sim as user data, the tolerances of
 *   sim->opt, the step limit, the dense linear solver; with sim->opt.work the state has one
 *   element more, W with W' = rt_power under the state's tolerances, copied to sim->nc_work at
 *   every return: its row of the Newton matrix is 0, W driving nothing), rt_cvode_core_stats (CVODE's counters
 *   into RtStats), rt_cvode_core_advance (CVode into sim->x, a return that did not advance
 *   an error: rt_cvode_core_check), rt_cvode_core_reinit,
 *   rt_cvode_core_free (in reverse order of creation); rt_cvode_failed and rt_cvode_oom, the
 *   messages of a failed call (its flag's name and CVODE's own words) in sim->error, returning
 *   -1.  CVODE's messages go to its error handler here, never to stderr.
 * Breaks: nothing.
 */
#ifndef CVODE_CORE_H
#define CVODE_CORE_H

#include "eom.h"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

/* The first member of each integrator's state (sim->integ), so that rt_cvode_failed finds the
 * message CVODE gave with its flag. */
typedef struct {
	SUNContext ctx;
	N_Vector y;         /* x, then with sim->opt.work W (sim->nc_work): nw is 1, else 0 */
	int nw;
	CVRhsFn f;          /* the integrator's right-hand side of x */
	SUNMatrix A;
	SUNLinearSolver ls;
	void *mem;
	char said[200];     /* CVODE's latest message, kept from stderr by its error handler */
} RtCvodeCore;

/* lmm: CV_BDF or CV_ADAMS; f gets and returns the first sim->n elements of the state (a
 * projection leaves the rest as it is).  0, or -1 with sim->error set; c is freed by rt_cvode_core_free
 * either way. */
int rt_cvode_core_init(RtSim *sim, RtCvodeCore *c, int lmm, CVRhsFn f);
void rt_cvode_core_stats(const RtCvodeCore *c, RtStats *s);
void rt_cvode_core_free(RtCvodeCore *c);
/* After a successful CVode(..., tout, ...) that returned t: -1 with sim->error set when CVODE's
 * own time stayed behind t (SUNDIALS 6 returns success when its step size has fallen to 0 and
 * it cannot interpolate at tout), else 0. */
int rt_cvode_core_check(RtSim *sim, RtCvodeCore *c, double t);
/* CVode to tout (CV_NORMAL) into sim->x, sim->t: its flag (CV_SUCCESS, CV_ROOT_RETURN, ...),
 * or -1 with sim->error and, where CVODE can say, the state where it stopped. */
int rt_cvode_core_advance(RtSim *sim, RtCvodeCore *c, double tout);
/* CVodeReInit at sim->t, sim->x.  0, or -1 with sim->error. */
int rt_cvode_core_reinit(RtSim *sim, RtCvodeCore *c);
int rt_cvode_failed(RtSim *sim, const char *call, int flag);
int rt_cvode_oom(RtSim *sim, const char *call);

/* The CPU time limit (opt.cpu_deadline) is looked at every this many right-hand sides. */
#define CVODE_CPU_EVERY 64

#endif
