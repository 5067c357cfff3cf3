/*
 * options.h: eomsim's options, one table (options.c) from which its parser (eomsim.c), its
 * --help and the OPTIONS section of eomsim(1) (eomsim --man, spliced into eomsim.1.in by the
 * Makefile) are all made.
 *
 * Requires: opttab.h (gen/).  Produces: SimOpt, the options in --help's order, and
 * sim_options, indexed by it.  Breaks: nothing.
 */
#ifndef OPTIONS_H
#define OPTIONS_H

#include "opttab.h"

/* ORDER: sim_options in options.c (designated initializers), the switch in eomsim.c's parse. */
typedef enum {
	SO_METHOD, SO_T_END, SO_EVERY, SO_Q0, SO_QD0, SO_SET, SO_INPUT, SO_INTEGRATOR, SO_RTOL,
	SO_ATOL, SO_LMM, SO_STEP, SO_STEPS, SO_STEP_TIME, SO_CSV, SO_PLOT, SO_STRIP, SO_SNAPSHOTS,
	SO_ANIMATE, SO_VIEW, SO_PLOT_SCRIPT, SO_JACOBIAN, SO_LINEARIZE, SO_INDEPENDENT,
	SO_STATES, SO_JSON, SO_GAIT, SO_EVENT, SO_SWEEP,
	SO_GAIT_BUDGET, SO_GAIT_EVALS, SO_LQR_Q, SO_LQR_R, SO_QUIET, SO_CC, SO_CFLAGS, SO_NO_CACHE,
	SO_LIST, SO_VERSION, SO_HELP, SO_MAN,
	SO_COUNT
} SimOpt;

extern const OptSpec sim_options[SO_COUNT];

/* --help's columns: the text at column 31, after at least one blank. */
#define SIM_OPTIONS_LAYOUT ((OptLayout){29, 1})

#endif
