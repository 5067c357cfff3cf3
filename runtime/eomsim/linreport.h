/*
 * linreport.h: what eomsim --linearize says (linreport.c): the linearization and the LQR gain
 * of linear.c in words and as JSON.
 *
 * Requires: eom.h (RtLinear, RtModel), stdio.
 * Produces: linreport_print, linreport_json.
 * Breaks: nothing.
 */
#ifndef LINREPORT_H
#define LINREPORT_H

#include "eom.h"

#include <stdio.h>

/* The state's and the inputs' names, the equilibrium, A, B, the eigenvalues, the
 * controllability and the stabilisability, and with an LQR gain (L->have_lqr) K, the closed
 * loop's eigenvalues and K as a C array; every number of a matrix with %.17g. */
void linreport_print(FILE *f, const RtModel *m, int method, const RtLinear *L);
/* {"model", "method", "q", "qd", "u", "A", "B", "eigenvalues", "equilibrium"}: one object,
 * through json.c (q, qd: n/2 reals, u: L->nu). */
void linreport_json(FILE *f, const RtModel *m, int method, const RtLinear *L, const double *q,
                    const double *qd, const double *u);

#endif
