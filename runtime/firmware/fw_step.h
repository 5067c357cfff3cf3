/* fw_step.h: one RK4 step of the biped, for firmware; see fw_step.c.
 * Requires: biped_lagrange.h.  Produces: fw_real, fw_step. */
#ifndef FW_STEP_H
#define FW_STEP_H

#include "biped_lagrange.h"

typedef BIPED_REAL fw_real;

/* Advance x = (q, qd) (2*BIPED_NQ values) by h; 0, or -1 when M is not positive definite. */
int fw_step(fw_real *x, fw_real h, const fw_real *p, const fw_real *u);

#endif
