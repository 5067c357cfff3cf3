/*
 * input.h: eomsim's --input, inputs computed at every evaluation of the right-hand side.
 *
 * Requires: eom.h, and the generator's engine (libeomgen.a) for the expressions.
 * Produces: a set of inputs, each either an expression of t, the coordinates, their velocities
 *   (alpha, alpha_dot) and the parameters, read by the generator's own expression reader, or a
 *   table of t,value rows interpolated linearly; rt_inputs_eval is RtOptions' input hook.
 */
#ifndef INPUT_H
#define INPUT_H

#include "eom.h"

#include <stddef.h>

typedef struct RtInputs RtInputs;

/* The largest table file, in bytes: a table is read whole before its rows are. */
#define RT_INPUT_TABLE_MAX (64 << 20)

/* For model m, whose parameters are p (read at every evaluation, so --set may come later). */
RtInputs *rt_inputs_new(const RtModel *m, const double *p);
/* "NAME=EXPR" or "NAME=FILE.csv": 0, or -1 with the message in err (for an error in the
 * expression, the reader has printed it already, with the expression and a caret, and err is
 * empty).  A table must cover [0, t_end]. */
int rt_inputs_add(RtInputs *in, const char *spec, double t_end, char *err, size_t errlen);
/* The hook: u[i] of every input from t and x = (q, qd).  0, or -1 with the message in err. */
int rt_inputs_eval(void *inputs, double t, const double *x, double *u);
void rt_inputs_free(RtInputs *in);

#endif
