/*
 * gaitcmd.h: eomsim --gait and --sweep (gaitcmd.c): the command, and the gait's and the sweep's
 * text, CSV tables, JSON and diagram.
 *
 * Requires: gait.h (the library's gaits, sweeps and walking maps), stdio.
 * Produces: gaitcmd_run, the command with everything parsed by the caller, and the writers it
 *   uses, each on a FILE of the caller's (or, for the diagram, a PNG written by gnuplot).
 * Breaks: nothing.
 */
#ifndef GAITCMD_H
#define GAITCMD_H

#include "gait.h"

#include <stddef.h>
#include <stdio.h>

/* The result in words: q and qd by name (names: n/2 of them, or NULL for x0, x1, ...), the
 * period, the step length, the eigenvalues and the stability. */
void gaitcmd_print(FILE *f, const RtGait *g, const char *const *names);
/* {"model", "event", "q", "qd", "period", "step_length", "eigenvalues", "stable"}, numbers
 * with %.17g (null where not finite); q and qd are the halves of x. */
void gaitcmd_json(FILE *f, const RtGait *g, const char *model, const char *event);

/* The continued gait: value, found, x..., period, step_length, |lambda| max, stable (names as
 * gaitcmd_print's, a velocity NAME_d). */
void gaitcmd_sweep_table(FILE *f, const RtSweep *s, const char *param, const char *const *names);
/* The diagram's points: value, step, period, x0 after the step. */
void gaitcmd_sweep_brute(FILE *f, const RtSweep *s, const char *param);
/* The whole sweep as one JSON object: {"model", "event", "parameter", "points": [{"value",
 * "found": true, "q", "qd", "period", "step_length", "eigenvalues", "stable"} or {"value",
 * "found": false, "reason"}, ...], "diagram": {"steps", "recorded", "values": [{"value",
 * "fell": STEP or null, ["reason", "stopped",] "period": [...], "x0": [...]}, ...]}} (reason
 * and stopped where it fell: why, and whether the budget stopped it); the gait's fields named as
 * gaitcmd_json's, numbers with %.17g, null for a number that is not finite (never NaN). */
void gaitcmd_sweep_json(FILE *f, const RtSweep *s, const char *model, const char *event,
                        const char *param);
/* The diagram as a PNG by gnuplot (the data inline in the script): the brute force's step
 * periods over the values, the continued gait on top (stable solid, unstable dashed).  0, or
 * -1 with the reason in err. */
int gaitcmd_sweep_png(const RtSweep *s, const char *param, const char *title, const char *png,
                      char *err, size_t errsize);

/* What eomsim --gait [--event NAME] [--sweep NAME=FROM:TO:STEP] [--json FILE] does, with
 * everything parsed by the caller.  The event by name (NULL: the first); the sweep over
 * parameter sweep_param (-1: no sweep) with sweep options so (NULL: defaults; their newton
 * options, the budget among them, are --gait's too; their progress callback is the
 * command's).  The gait from (q0, qd0) in words on out; json (NULL: none) gets the JSON of the
 * gait or of the whole sweep; a sweep writes its continued gait's table into table, its
 * diagram's points into brute and its PNG into png (each NULL: none; the caller has checked
 * gnuplot), its progress on stderr as progress says: 0 none, 1 a line for every value's gait
 * and every value's brute force when each is done, 2 a counter redrawn in place, -1 2 when
 * stderr is a terminal, else 1.  A gait (not a sweep) is found again by method other (-1:
 * none) from the same start, and the two are compared in words: the state, the period and
 * the eigenvalues.  0, or 1 with "eomsim: error: ..." on stderr (and then the files are
 * incomplete: the caller drops them). */
typedef struct {
	const char *event;
	int sweep_param;
	const RtSweepOptions *so;
	FILE *json, *table, *brute;
	const char *png;
	int other;
	int progress;
} GaitCommand;

int gaitcmd_run(FILE *out, const RtModel *m, int method, const double *p, const double *u,
                const double *q0, const double *qd0, const RtOptions *opt, const GaitCommand *c);

#endif
