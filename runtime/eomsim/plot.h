/*
 * plot.h: eomsim's pictures, drawn by gnuplot (plot.c).
 *
 * Requires: eom.h.
 * Produces: the plot of a run (coordinates, velocities, the constraint forces of a constrained
 *   model, energy drift and, where the model gives the power of its non-conservative forces,
 *   their work; for a walker the energy from the world's frame and the impacts' work), the
 *   strip of snapshots and the animated GIF of the mechanism drawn through its points (on the
 *   ground, offset by the origin's world position, for a model with events; a 3-D model
 *   projected, on its ground drawn as a grid, each body's axes as a triad), and
 *   the check that gnuplot is there and wrote something.  Paths reach gnuplot quoted as
 *   gnuplot strings; a path with a control character must have been refused before.
 */
#ifndef PLOT_H
#define PLOT_H

#include "eom.h"

#include <stdio.h>

#define PLOT_SNAPSHOTS 8            /* the strip's default */
#define PLOT_MAX_SNAPSHOTS 64
#define PLOT_FRAME_DT 0.04          /* the animation's frame interval, s: 25 frames a second */
#define PLOT_MAX_FRAMES 750         /* longer runs take a longer interval, still in real time */

/* How a 3-D model is projected (--view): the isometric view from (1, 1, 1), x to the lower left,
 * y to the lower right, z up; or onto a plane of two world axes, seen from the third (xz from
 * -y, yz from +x, xy from +z).  ORDER: plot_view_names */
typedef enum { PLOT_VIEW_ISO, PLOT_VIEW_XZ, PLOT_VIEW_YZ, PLOT_VIEW_XY, PLOT_NVIEWS } PlotView;

/* "iso", "xz", "yz", "xy", in PlotView's order. */
extern const char *const plot_view_names[PLOT_NVIEWS];

/* What the pictures are of: the run as eomsim set it up. */
typedef struct {
	const RtModel *model;
	const int *methods;             /* the methods integrated; the strip draws methods[0] */
	int nmethods;
	const double *p, *u, *q0, *qd0;
	RtOptions opt;
	double t_end;
	int snapshots;                  /* the strip's */
	FILE *script;                   /* every gnuplot script is copied here, or NULL */
	int quiet;                      /* gnuplot's stderr kept, and shown only if it fails */
	PlotView view;                  /* a 3-D model's projection (a planar one's is its plane) */
} PlotRun;

/* The plot's data: one row per output time, written by plot_data_row into f (a temporary of
 * the caller's): t, then for each method q, qd, (T+V-E0)/scale, W/scale, (T+V-E0-W)/scale and
 * lambda (RtModel.nconstraints of them, none for a model without constraints).  A run through
 * the model's events (every method's RtMethod.events) has V from the world's frame, V +
 * RtSim.v_offset, and after the balance (T+V-E0-W-I)/scale one more column, I/scale: I, the
 * impacts' work, is RtSim.impact_work (the sum of T+ - T- over the events so far). */
typedef struct {
	FILE *f;
	double e0[RT_NMETHODS], scale;  /* scale: |E0|, or 1 when E0 is 0 (absolute drift) */
	double w[RT_NMETHODS];          /* W at the latest row (RtSim.nc_work), J */
	double impacts[RT_NMETHODS];    /* I at the latest row, J */
	long events[RT_NMETHODS];       /* the events up to the latest row */
	long rows;
} PlotData;

/* The sampled states the strip and the animation draw, per time: x, y (z) of the named points
 * then of the centres of mass (dim * (npoints - nbodies) + dim * nbodies, in the model's frame),
 * and the origin's world position (dim; RtSim.origin, moved by a walker's steps); for a 3-D
 * model every body's orientation (9 * nbodies, RtModel.orientations' layout; NULL planar). */
typedef struct {
	int nsnap, nframes;
	double *snap_t, *snap_xy, *frame_xy;
	double *snap_origin, *frame_origin;
	double frame_dt;
	int dim;                        /* rt_model_dim of the model sampled */
	double *snap_R, *frame_R;
} PlotFrames;

/* Whether gnuplot can be run; says on stderr which picture (what) is not drawn when not. */
int plot_have_gnuplot(const char *what);

/* Whether coordinate i is an angle: positions are 2 pi periodic in it at several
 * configurations (otherwise a length). */
int plot_is_angle(const RtModel *m, const double *p, const double *q0, int i);

/* Start the data in f; one row at t from sims[k] (the state of methods[k]). */
void plot_data_start(PlotData *d, FILE *f);
void plot_data_row(PlotData *d, const PlotRun *pr, double t, const RtSim *sims);

/* The plot from the data file (a temporary) into the PNG out; target names it in errors.
 * 0, or -1 (said). */
int plot_draw(const PlotRun *pr, const PlotData *d, const char *data, const char *out,
              const char *target);

/* The strip's snapshot k of n over [0, t_end]: evenly spaced, the first at 0, the last at
 * t_end.  The animation's frames: their interval and count for t_end. */
double plot_snapshot_time(int k, int n, double t_end);
double plot_frame_dt(double t_end, int *nframes);

/* Sample the run again, with methods[0] and the same options, at the snapshot times (when
 * snapshots) and at the animation's frames (when frames).  0, or -1 with the reason on stderr;
 * plot_frames_free in both cases. */
int plot_sample(const PlotRun *pr, PlotFrames *fr, int snapshots, int frames);
void plot_frames_free(PlotFrames *fr);

/* The strip into the PNG out, the animation into the GIF out.  0, or -1 (said). */
int plot_strip(const PlotRun *pr, const PlotFrames *fr, const char *out, const char *target);
int plot_animate(const PlotRun *pr, const PlotFrames *fr, const char *out, const char *target);

/* Whether gnuplot wrote something into tmp, the temporary of target; says why not. */
int plot_wrote(const char *tmp, const char *target);

#endif
