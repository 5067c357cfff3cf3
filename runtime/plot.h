/*
 * plot.h: eomsim's pictures, drawn by gnuplot (plot.c).
 *
 * Requires: eom.h.
 * Produces: the plot of a run, the strip of stick figures, and the check that gnuplot is there
 *   and wrote something.  Paths reach gnuplot quoted as gnuplot strings; a path with a control
 *   character must have been refused before (gnuplot strings cannot hold one).
 */
#ifndef PLOT_H
#define PLOT_H

#include "eom.h"

#define PLOT_STRIP_FRAMES 8

/* Whether gnuplot can be run; says on stderr which picture (what) is not drawn when not. */
int plot_have_gnuplot(const char *what);

/* q, qd and T+V of every method from the CSV files csvs[k] (columns t, q, qd, T, V) into the
 * PNG out; target names the picture in errors.  0, or -1 (said). */
int plot_draw(const RtModel *m, const int *methods, int nmethods, const char *out,
              const char *const *csvs, const char *target);

/* Stick figures of method's run into the PNG out: xy holds nframes frames of 2 * nbodies
 * values, taken at times.  0, or -1 (said). */
int plot_strip(const RtModel *m, int method, const char *out, const double *xy,
               const double *times, int nframes, const char *target);

/* Whether gnuplot wrote something into tmp, the temporary of target; says why not. */
int plot_wrote(const char *tmp, const char *target);

#endif
