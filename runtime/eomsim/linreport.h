/*
 * linreport.h: what eomsim --linearize says (linreport.c): the linearization and the LQR gain
 * of linear.c in words and as JSON.
 *
 * Requires: eom.h (RtLinear, RtModel), stdio.
 * Produces: linreport_print, linreport_json, and --linearize --sweep: linreport_sweep (the
 *   eigenvalues along a parameter, the stable intervals by bisection), its text, CSV, picture.
 * Breaks: nothing.
 */
#ifndef LINREPORT_H
#define LINREPORT_H

#include "eom.h"

#include <stddef.h>
#include <stdio.h>

/* The state's and the inputs' names, the equilibrium, A, B, the eigenvalues, the
 * controllability and the stabilisability, and with an LQR gain (L->have_lqr) K, the closed
 * loop's eigenvalues and K as a C array; every number of a matrix with %.17g. */
void linreport_print(FILE *f, const RtModel *m, int method, const RtLinear *L);
/* The eigenvalues of A along a parameter (linreport_sweep). */
typedef struct {
	int param;              /* the parameter's index */
	int count, n;           /* values, eigenvalues at each */
	double *values;         /* count */
	double *wr, *wi;        /* count * n: value k's eigenvalues, by real part then imaginary */
	int nintervals;
	double *intervals;      /* 2 * nintervals: [from, to] where every real part is negative */
	int qd_model;           /* the rates from the velocities lines at every value */
	char error[1200];
	void *mem;
} LinSweep;

/* The most coordinates a sweep that takes its rates from the velocities lines handles. */
#define RT_SWEEP_NQ 256

/* The bisection's tolerance on the parameter at each end of a stable interval. */
#define LINREPORT_BISECT_TOL 1e-10

/* The sweep of p[param] from `from` to `to` by `step` (rt_sweep_count values; p restored):
 * rt_linearize_with at each value with o, the independent coordinates and the coordinates
 * kept fixed at those of the first value; then every change of stability between two values
 * located by bisection to LINREPORT_BISECT_TOL.  0, or -1 with s->error (which value failed,
 * and why).  linreport_sweep_free either way. */
int linreport_sweep(LinSweep *s, const RtModel *m, int method, double *p, const double *u,
                    const double *q, const double *qd, const RtLinOptions *o, int param,
                    double from, double to, double step, int qd_model);
/* qd (m->nq) from the model's velocities lines at p, the rates left out solved from the
 * constraints at q with the given ones held (what a simulation starts from: rt_sim_init with
 * qd0 NULL); what --linearize takes without --qd0, and a sweep (qd_model) at every value, so
 * that a parameter of those lines (the bicycle's speed v) sets the steady motion.  0, or -1
 * with err. */
int linreport_model_rates(const RtModel *m, int method, const double *p, const double *u,
                          const double *q, double *qd, char *err, size_t errsize);
void linreport_sweep_free(LinSweep *s);
/* The sweep in words (its size and the stable intervals). */
void linreport_sweep_print(FILE *f, const RtModel *m, const LinSweep *s);
/* The CSV: NAME, re1, im1, ... and a row per value. */
void linreport_sweep_csv(FILE *f, const RtModel *m, const LinSweep *s);
/* The picture: the real parts and the imaginary parts against the parameter, by gnuplot, into
 * png.  0, or -1 with err. */
int linreport_sweep_png(const RtModel *m, const LinSweep *s, const char *png, char *err,
                        size_t errsize);
/* {"model", "method", "q", "qd", "u", "states", "A", "B", "eigenvalues", "equilibrium"}: one
 * object, through json.c (q, qd: m->nq reals, u: L->nu); with a sweep (sw not NULL) also
 * "sweep": {"parameter", "values", "eigenvalues" (per value, [re, im] pairs),
 * "stable_intervals" ([from, to] pairs)}. */
void linreport_json(FILE *f, const RtModel *m, int method, const RtLinear *L, const double *q,
                    const double *qd, const double *u, const LinSweep *sw);

#endif
