/*
 * plot.c: eomsim's pictures, drawn by gnuplot through a pipe.
 *
 * Requires: plot.h, gen/outset.h (escaped names in messages), gnuplot on PATH, POSIX 2008
 *   (popen, open_memstream).
 * Produces: three pictures, each a script built in memory, copied to PlotRun.script when asked
 *   and piped to gnuplot, which writes into a temporary of the caller's output set:
 *   - the plot (PNG): panels of one width on one time axis, angles (rad) and lengths (m) apart,
 *     their velocities (rad/s, m/s) apart, Lagrange thick and solid, TMT thin and dashed on top;
 *     the energy drift (T+V-E0)/|E0| (T+V-E0 in J when E0 is 0); where the model gives the power
 *     of its non-conservative forces (RtModel.power), their work W by the trapezoidal rule over
 *     the output times and the balance (T+V-E0-W); where it does not, the plot says so.
 *   - the strip (PNG): snapshots evenly spaced over the run, sampled by a run of their own;
 *   - the animation (GIF): frames every PLOT_FRAME_DT s, played in real time.
 *   Errors on stderr as "eomsim: error: ...".
 *
 * The rules, from the model's functions alone (the runtime knows no joints):
 *   - a coordinate is an angle when the positions are 2 pi periodic in it at several
 *     configurations, otherwise a length;
 *   - the figures draw every centre of mass as a dot, and a line from a body to the one before
 *     it (from the world origin, for the first) when their distance is the same at every one of
 *     several configurations: a rigid link or a hinge, so a chain of rods is drawn through its
 *     joints where the model has bodies at them, and a cart is not tied to the origin.
 */
#include "plot.h"
#include "outset.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#define TWO_PI 6.283185307179586
#define NCONFIG 5

int plot_have_gnuplot(const char *what)
{
	if (system("command -v gnuplot >/dev/null 2>&1") == 0)
		return 1;
	fprintf(stderr, "eomsim: no %s: gnuplot is not installed (apt-get install gnuplot-nox)\n",
	        what);
	return 0;
}

/* A gnuplot string of path ('' for a quote; paths with control characters were refused with
 * the options). */
static void gp_path(FILE *g, const char *path)
{
	fputc('\'', g);
	for (const char *c = path; *c; c++) {
		if (*c == '\'')
			fputc('\'', g);
		fputc(*c, g);
	}
	fputc('\'', g);
}

/* A script being written: in memory until gnuplot gets it. */
typedef struct {
	FILE *f;
	char *text;
	size_t len;
} Script;

static FILE *script_open(Script *s, const char *out, const char *terminal)
{
	s->text = NULL;
	s->len = 0;
	s->f = open_memstream(&s->text, &s->len);
	if (!s->f) {
		fprintf(stderr, "eomsim: error: out of memory\n");
		return NULL;
	}
	fprintf(s->f, "set terminal %s\nset output ", terminal);
	gp_path(s->f, out);
	fputs("\nset termoption noenhanced\n", s->f);
	return s->f;
}

/* gnuplot, for a script that writes a GIF: the GIF terminal says "N frames in animation
 * sequence" on stderr, which is not an error; everything else of its stderr passes, and the
 * status is gnuplot's. */
static const char gnuplot_gif[] =
	"{ gnuplot 2>&1 >/dev/null; echo \"eomsim-gnuplot-status $?\"; } | awk '"
	"/^eomsim-gnuplot-status / { s = $2; next } "
	"!/^[0-9]+ frames in animation sequence$/ { print > \"/dev/stderr\" } END { exit s }'";

/* Run the script through gnuplot (and copy it to pr->script).  0, or -1 (said). */
static int script_run(const PlotRun *pr, Script *s, const char *what, const char *target)
{
	char esc[1024];
	int bad = fclose(s->f) != 0;
	FILE *g = bad ? NULL : popen(strcmp(what, "animation") ? "gnuplot" : gnuplot_gif, "w");
	if (!bad && !g)
		fprintf(stderr, "eomsim: error: cannot run gnuplot: %s\n", strerror(errno));
	if (g) {
		fwrite(s->text, 1, s->len, g);
		if (pclose(g) != 0) {
			fprintf(stderr, "eomsim: error: gnuplot failed on %s\n",
			        outset_escape(esc, sizeof esc, target));
			bad = 1;
		}
	} else
		bad = 1;
	if (pr->script) {
		fprintf(pr->script, "# ---- the %s: %s\n", what, outset_escape(esc, sizeof esc, target));
		fwrite(s->text, 1, s->len, pr->script);
	}
	free(s->text);
	s->text = NULL;
	return bad ? -1 : 0;
}

/* Configurations to test the rules at: q0 and fixed offsets of up to 1.5 from it. */
static void config(const RtModel *m, const double *q0, int c, double *q)
{
	unsigned long seed = 12345u + 7919u * (unsigned long)c;
	for (int i = 0; i < m->nq; i++) {
		seed = (seed * 1103515245u + 12345u) & 0x7fffffffu;
		q[i] = q0[i] + (c ? 3.0 * ((double)seed / 2147483648.0 - 0.5) : 0);
	}
}

static double *alloc_doubles(size_t n)
{
	double *v = calloc(n + 1, sizeof *v);
	if (!v)
		fprintf(stderr, "eomsim: error: out of memory\n");
	return v;
}

int plot_is_angle(const RtModel *m, const double *p, const double *q0, int i)
{
	int nb = m->nbodies, periodic = 1;
	double *q = alloc_doubles((size_t)m->nq), *a = alloc_doubles(2 * (size_t)nb),
	       *b = alloc_doubles(2 * (size_t)nb);
	if (!q || !a || !b)
		periodic = 0;
	for (int c = 0; c < NCONFIG && periodic; c++) {
		config(m, q0, c, q);
		m->positions(q, p, a);
		q[i] += TWO_PI;
		m->positions(q, p, b);
		for (int k = 0; k < 2 * nb; k++)
			if (!(fabs(a[k] - b[k]) <= 1e-9 * (1 + fabs(a[k]))))
				periodic = 0;
	}
	free(q);
	free(a);
	free(b);
	return periodic;
}

/* linked[b]: whether body b is at a fixed distance from body b - 1 (from the origin for b = 0)
 * at every test configuration, and not at distance 0.  -1 when out of memory. */
static int find_links(const PlotRun *pr, int *linked)
{
	const RtModel *m = pr->model;
	int nb = m->nbodies;
	double *q = alloc_doubles((size_t)m->nq), *xy = alloc_doubles(2 * (size_t)nb),
	       *d0 = alloc_doubles((size_t)nb);
	if (!q || !xy || !d0) {
		free(q);
		free(xy);
		free(d0);
		return -1;
	}
	for (int b = 0; b < nb; b++)
		linked[b] = 1;
	for (int c = 0; c < NCONFIG; c++) {
		config(m, pr->q0, c, q);
		m->positions(q, pr->p, xy);
		for (int b = 0; b < nb; b++) {
			double px = b ? xy[2 * b - 2] : 0, py = b ? xy[2 * b - 1] : 0;
			double d = hypot(xy[2 * b] - px, xy[2 * b + 1] - py);
			if (c == 0)
				d0[b] = d;
			if (!(d0[b] > 0) || !(fabs(d - d0[b]) <= 1e-9 * (1 + d0[b])))
				linked[b] = 0;
		}
	}
	free(q);
	free(xy);
	free(d0);
	return 0;
}

/* ---- the plot ---- */

void plot_data_start(PlotData *d, FILE *f)
{
	memset(d, 0, sizeof *d);
	d->f = f;
}

void plot_data_row(PlotData *d, const PlotRun *pr, double t, const RtSim *sims)
{
	const RtModel *m = pr->model;
	int nq = m->nq;
	if (!d->f)
		return;
	if (d->rows == 0) {
		/* the scale: |E0| of the first method, unless E0 is 0 next to T0 and V0 */
		double tv[2];
		m->energy(sims[0].x, sims[0].x + nq, pr->p, tv);
		double e0 = tv[0] + tv[1];
		d->scale = fabs(e0) > 1e-12 * (fabs(tv[0]) + fabs(tv[1])) ? fabs(e0) : 1;
	}
	fprintf(d->f, "%.17g", t);
	for (int k = 0; k < pr->nmethods; k++) {
		const double *x = sims[k].x;
		double tv[2], pw = 0;
		m->energy(x, x + nq, pr->p, tv);
		if (m->power)
			m->power(x, x + nq, pr->p, pr->u, &pw);
		if (d->rows == 0)
			d->e0[k] = tv[0] + tv[1];
		else
			d->w[k] += (t - d->t_prev) * (pw + d->power[k]) / 2;
		d->power[k] = pw;
		for (int i = 0; i < 2 * nq; i++)
			fprintf(d->f, " %.17g", x[i]);
		double de = tv[0] + tv[1] - d->e0[k];
		fprintf(d->f, " %.17g %.17g %.17g", de / d->scale, d->w[k] / d->scale,
		        (de - d->w[k]) / d->scale);
	}
	fputc('\n', d->f);
	d->t_prev = t;
	d->rows++;
}

/* ORDER: the colours of the coordinates, a light one (Lagrange) and a dark one (TMT) */
static const char *const light[] = {"#7fa7d8", "#f0a35e", "#7cc47c", "#e07a7a",
                                    "#b19cd9", "#c49c94", "#f2a7d8", "#b0b0b0"};
static const char *const dark[] = {"#1f4e8c", "#b35806", "#1b7a1b", "#a01c1c",
                                   "#5e3c99", "#7f4f3a", "#a8327d", "#404040"};
#define NCOLOURS 8

enum { P_ANGLE, P_LENGTH, P_ANGLE_RATE, P_LENGTH_RATE, P_ENERGY, P_BALANCE, P_NKINDS };

/* A method's line style: Lagrange thick and solid, TMT thin and dashed on top of it. */
static void style(FILE *g, int method, const char *colour_light, const char *colour_dark)
{
	if (method == RT_LAGRANGE)
		fprintf(g, " with lines lw 4 lc rgb '%s'", colour_light);
	else
		fprintf(g, " with lines lw 1.5 dt (6,4) lc rgb '%s'", colour_dark);
}

int plot_draw(const PlotRun *pr, const PlotData *d, const char *data, const char *out,
              const char *target)
{
	const RtModel *m = pr->model;
	int nq = m->nq, width = 2 * nq + 3;
	int *angle = calloc((size_t)nq + 1, sizeof *angle);
	if (!angle) {
		fprintf(stderr, "eomsim: error: out of memory\n");
		return -1;
	}
	int nangle = 0;
	for (int i = 0; i < nq; i++)
		nangle += angle[i] = plot_is_angle(m, pr->p, pr->q0, i);
	int have[P_NKINDS] = {nangle > 0, nangle < nq, nangle > 0, nangle < nq, 1, m->power != NULL};
	static const char *const ylabel[P_NKINDS] = {
		"angles (rad)", "lengths (m)", "angular velocities (rad/s)", "velocities (m/s)", "", ""};
	int npanels = 0;
	for (int k = 0; k < P_NKINDS; k++)
		npanels += have[k];
	int W = 1100, top = 70, bottom = 55, gap = 14, ph = 210;
	int H = top + bottom + npanels * ph + (npanels - 1) * gap;
	char term[64];
	snprintf(term, sizeof term, "pngcairo size %d,%d font ',10'", W, H);
	Script s;
	FILE *g = script_open(&s, out, term);
	if (!g) {
		free(angle);
		return -1;
	}
	char e0[64];
	if (d->scale == 1 && fabs(d->e0[0]) != 1)
		snprintf(e0, sizeof e0, "E0 = %.6g J: absolute drift", d->e0[0]);
	else
		snprintf(e0, sizeof e0, "E0 = %.6g J", d->e0[0]);
	fputs("set grid\nset key outside right top Left reverse samplen 3\n", g);
	fprintf(g, "set xrange [0:%.17g]\n", pr->t_end);
	fprintf(g, "set lmargin at screen %.4f\nset rmargin at screen %.4f\n", 110.0 / W, 800.0 / W);
	fprintf(g, "set multiplot title \"%s: %s; %s\\n%s\"\n", m->name,
	        pr->nmethods == 2 ? "Lagrange thick and solid, TMT thin and dashed on top" :
	        pr->methods[0] == RT_LAGRANGE ? "Lagrange" : "TMT", e0,
	        m->power ? "W: the work of damping, forces and inputs, by the trapezoidal rule "
	                   "over the output times" :
	        "the work of damping, forces and inputs is not shown: this build does not know "
	        "their power (RtModel.power is NULL)");
	int panel = 0;
	for (int kind = 0; kind < P_NKINDS; kind++) {
		if (!have[kind])
			continue;
		double y1 = (double)(H - top - panel * (ph + gap)), y0 = y1 - ph;
		fprintf(g, "set tmargin at screen %.4f\nset bmargin at screen %.4f\n", y1 / H, y0 / H);
		int last = panel == npanels - 1;
		fprintf(g, "set format x %s\nset xlabel %s\n", last ? "'% g'" : "''",
		        last ? "'t (s)'" : "''");
		fputs("unset title\n", g);
		if (kind == P_ENERGY) {
			fprintf(g, "set ylabel '%s'\n", d->scale == 1 ? "T+V-E0 (J)" : "(T+V-E0)/|E0|");
		} else if (kind == P_BALANCE)
			fprintf(g, "set ylabel '%s'\n",
			        d->scale == 1 ? "T+V-E0-W (J)" : "(T+V-E0-W)/|E0|");
		else
			fprintf(g, "set ylabel '%s'\n", ylabel[kind]);
		fputs("plot ", g);
		int first = 1;
		for (int k = 0; k < pr->nmethods; k++) {
			int meth = pr->methods[k], base = 2 + k * width;
			const char *mn = m->methods[meth].name;
			if (kind >= P_ENERGY) {
				int col = base + 2 * nq + (kind == P_ENERGY ? 0 : 2);
				fputs(first ? "" : ", ", g);
				gp_path(g, data);
				fprintf(g, " using 1:%d", col);
				style(g, meth, meth == RT_LAGRANGE ? light[0] : dark[0], dark[0]);
				fprintf(g, " title '%s %s'", kind == P_ENERGY ? "T+V-E0" : "T+V-E0-W", mn);
				first = 0;
				if (kind == P_ENERGY && m->power && k == 0) {
					fputs(", ", g);
					gp_path(g, data);
					fprintf(g, " using 1:%d with lines lw 2 lc rgb '%s' title 'W %s "
					        "(work of damping, forces, inputs)'", col + 1, light[2], mn);
				}
				continue;
			}
			for (int i = 0; i < nq; i++) {
				if (angle[i] != (kind == P_ANGLE || kind == P_ANGLE_RATE))
					continue;
				int rate = kind == P_ANGLE_RATE || kind == P_LENGTH_RATE;
				fputs(first ? "" : ", ", g);
				gp_path(g, data);
				fprintf(g, " using 1:%d", base + i + (rate ? nq : 0));
				style(g, meth, light[i % NCOLOURS], dark[i % NCOLOURS]);
				fprintf(g, " title '%s%s %s'", m->q_names[i], rate ? "_dot" : "", mn);
				first = 0;
			}
		}
		fputc('\n', g);
		panel++;
	}
	fputs("unset multiplot\n", g);
	free(angle);
	return script_run(pr, &s, "plot", target);
}

/* ---- the strip and the animation ---- */

double plot_snapshot_time(int k, int n, double t_end)
{
	return k >= n - 1 ? t_end : t_end * (double)k / (double)(n - 1);
}

double plot_frame_dt(double t_end, int *nframes)
{
	double dt = PLOT_FRAME_DT;
	if (t_end / dt + 1 > PLOT_MAX_FRAMES)
		dt = ceil(t_end / (PLOT_MAX_FRAMES - 1) * 100) / 100;    /* whole hundredths */
	*nframes = (int)floor(t_end / dt + 1e-9) + 1;
	return dt;
}

void plot_frames_free(PlotFrames *fr)
{
	free(fr->snap_t);
	free(fr->snap_xy);
	free(fr->frame_xy);
	memset(fr, 0, sizeof *fr);
}

int plot_sample(const PlotRun *pr, PlotFrames *fr, int snapshots, int frames)
{
	const RtModel *m = pr->model;
	size_t per = 2 * (size_t)m->nbodies;
	memset(fr, 0, sizeof *fr);
	fr->nsnap = snapshots ? pr->snapshots : 0;
	fr->frame_dt = frames ? plot_frame_dt(pr->t_end, &fr->nframes) : 0;
	if (!(fr->snap_t = alloc_doubles((size_t)fr->nsnap)) ||
	    !(fr->snap_xy = alloc_doubles(per * (size_t)fr->nsnap)) ||
	    !(fr->frame_xy = alloc_doubles(per * (size_t)fr->nframes)))
		return -1;
	for (int k = 0; k < fr->nsnap; k++)
		fr->snap_t[k] = plot_snapshot_time(k, fr->nsnap, pr->t_end);
	RtSim sim;
	memset(&sim, 0, sizeof sim);
	int bad = rt_sim_init(&sim, m, pr->methods[0], pr->p, pr->u, pr->q0, pr->qd0, &pr->opt);
	/* both lists in time order, each time reached once */
	for (int i = 0, j = 0; !bad && (i < fr->nsnap || j < fr->nframes);) {
		double ts = i < fr->nsnap ? fr->snap_t[i] : INFINITY;
		double tf = j < fr->nframes ? (double)j * fr->frame_dt : INFINITY;
		double t = fmin(ts, tf);
		if (t > sim.t && (bad = rt_sim_advance(&sim, t)) != 0)
			break;
		if (ts <= t + 1e-12 * pr->t_end)
			m->positions(sim.x, pr->p, fr->snap_xy + per * (size_t)i++);
		if (tf <= t + 1e-12 * pr->t_end)
			m->positions(sim.x, pr->p, fr->frame_xy + per * (size_t)j++);
	}
	if (bad)
		fprintf(stderr, "eomsim: error: sampling the pictures: %s\n", sim.error);
	rt_sim_free(&sim);
	return bad ? -1 : 0;
}

/* The box every figure fits: x relative to nothing, over the times given, with the origin
 * when it is a joint and the line y = 0. */
typedef struct {
	double xlo, xhi, ylo, yhi;
} Box;

static Box figure_box(const RtModel *m, const double *xy, int n, const int *linked)
{
	Box b = {INFINITY, -INFINITY, 0, 0};
	if (linked[0])
		b.xlo = b.xhi = 0;
	for (int k = 0; k < n * m->nbodies; k++) {
		b.xlo = fmin(b.xlo, xy[2 * k]);
		b.xhi = fmax(b.xhi, xy[2 * k]);
		b.ylo = fmin(b.ylo, xy[2 * k + 1]);
		b.yhi = fmax(b.yhi, xy[2 * k + 1]);
	}
	double size = fmax(fmax(b.xhi - b.xlo, b.yhi - b.ylo), 1e-3), pad = 0.08 * size;
	b.xlo -= pad;
	b.xhi += pad;
	b.ylo -= pad;
	b.yhi += pad;
	return b;
}

/* One figure's data, shifted by dx: the ground from x0 to x1, the links, the dots, the
 * origin when it is a joint; four blocks for "plot '-' ..., '-' ..., '-' ..., '-' ...". */
static void figure_data(FILE *g, const RtModel *m, const double *xy, double dx, double x0,
                        double x1, const int *linked, int ground, int links, int dots,
                        int origin)
{
	int nb = m->nbodies;
	if (ground)
		fprintf(g, "%.9g 0\n%.9g 0\n\n", x0, x1);
	if (links)
		for (int b = 0; b < nb; b++)
			if (linked[b])
				fprintf(g, "%.9g %.9g\n%.9g %.9g\n\n", dx + (b ? xy[2 * b - 2] : 0),
				        b ? xy[2 * b - 1] : 0, dx + xy[2 * b], xy[2 * b + 1]);
	if (dots)
		for (int b = 0; b < nb; b++)
			fprintf(g, "%.9g %.9g\n", dx + xy[2 * b], xy[2 * b + 1]);
	if (origin && linked[0])
		fprintf(g, "%.9g 0\n", dx);
}

static const char figure_plot[] =
	"plot '-' with lines lw 3 lc rgb '#a0a0a0' notitle, "
	"'-' with lines lw 3 lc rgb '#2b4f81' notitle, "
	"'-' with points pt 7 ps 1.4 lc rgb '#c0392b' notitle, "
	"'-' with points pt 5 ps 1.1 lc rgb 'black' notitle\n";

/* The four blocks of n figures, figure f shifted by dx[f], its ground from centre[f] - half to
 * centre[f] + half (a block with nothing to draw holds one NaN point). */
static void figures(FILE *g, const RtModel *m, const double *xy, const double *dx,
                    const double *centre, double half, int n, const int *linked)
{
	size_t per = 2 * (size_t)m->nbodies;
	for (int part = 0; part < 4; part++) {
		long before = ftell(g);
		for (int f = 0; f < n; f++)
			figure_data(g, m, xy + per * (size_t)f, dx[f], centre[f] - half, centre[f] + half,
			            linked, part == 0, part == 1, part == 2, part == 3);
		if (ftell(g) == before)
			fputs("NaN NaN\n", g);
		fputs("e\n", g);
	}
}

/* A linked[] for the model, or NULL (said). */
static int *links_of(const PlotRun *pr)
{
	int *linked = calloc((size_t)pr->model->nbodies + 1, sizeof *linked);
	if (!linked || find_links(pr, linked)) {
		free(linked);
		fprintf(stderr, "eomsim: error: out of memory\n");
		return NULL;
	}
	return linked;
}

static const char rule[] = "dots: centres of mass; lines: between bodies at fixed distances "
                           "(a square: the origin as a joint); grey: y = 0";

int plot_strip(const PlotRun *pr, const PlotFrames *fr, const char *out, const char *target)
{
	const RtModel *m = pr->model;
	int n = fr->nsnap, *linked = links_of(pr);
	if (!linked)
		return -1;
	Box b = figure_box(m, fr->snap_xy, n, linked);
	double w = b.xhi - b.xlo, h = b.yhi - b.ylo;
	/* pixels per unit: figures 320 px high, at least 130 px apart (room for the labels), the
	 * strip at most 2400 px wide */
	double s = 320 / h, gap = fmax(w, 130 / s);
	if (n * gap * s > 2400)
		s = 2400 / (n * gap), gap = fmax(w, 130 / s);
	int left = 20, right = 20, top = 60, bottom = 40;
	int pw = (int)ceil(n * gap * s), phh = (int)ceil(h * s);
	int W = left + pw + right, H = top + phh + bottom;
	char term[64];
	snprintf(term, sizeof term, "pngcairo size %d,%d font ',10'", W, H);
	Script sc;
	double *dx = alloc_doubles((size_t)n), *centre = alloc_doubles((size_t)n);
	FILE *g = dx && centre ? script_open(&sc, out, term) : NULL;
	if (!g) {
		free(dx);
		free(centre);
		free(linked);
		return -1;
	}
	fputs("unset key\nunset border\nunset xtics\nunset ytics\n", g);
	fprintf(g, "set lmargin at screen %.5f\nset rmargin at screen %.5f\n", (double)left / W,
	        (double)(left + pw) / W);
	fprintf(g, "set bmargin at screen %.5f\nset tmargin at screen %.5f\n", (double)bottom / H,
	        (double)(bottom + phh) / H);
	fprintf(g, "set xrange [%.9g:%.9g]\nset yrange [%.9g:%.9g]\n", -0.5 * gap,
	        ((double)n - 0.5) * gap, b.ylo, b.ylo + (double)phh / s);
	fprintf(g, "set title \"%s (%s): %d snapshots evenly over t = 0 .. %g s\\n%s\"\n", m->name,
	        m->methods[pr->methods[0]].name, n, pr->t_end, rule);
	for (int f = 0; f < n; f++) {
		centre[f] = (double)f * gap;
		dx[f] = centre[f] - (b.xlo + b.xhi) / 2;
		fprintf(g, "set label %d 't = %.4g s' at first %.9g, screen %.5f center\n", f + 1,
		        fr->snap_t[f], centre[f], (bottom - 18.0) / H);
	}
	fputs(figure_plot, g);
	figures(g, m, fr->snap_xy, dx, centre, 0.45 * gap, n, linked);
	free(dx);
	free(centre);
	free(linked);
	return script_run(pr, &sc, "strip", target);
}

int plot_animate(const PlotRun *pr, const PlotFrames *fr, const char *out, const char *target)
{
	const RtModel *m = pr->model;
	int n = fr->nframes, *linked = links_of(pr);
	if (!linked)
		return -1;
	Box b = figure_box(m, fr->frame_xy, n, linked);
	double w = b.xhi - b.xlo, h = b.yhi - b.ylo;
	double s = fmin(560 / w, 440 / h);  /* pixels per unit: the figure fits 560 x 440 */
	int pw = (int)ceil(w * s), phh = (int)ceil(h * s), left = 20, top = 50, bottom = 20;
	int W = left + (pw < 320 ? 320 : pw) + 20, H = top + phh + bottom;
	char term[96];
	snprintf(term, sizeof term, "gif animate delay %d loop 0 size %d,%d font ',10'",
	         (int)lround(fr->frame_dt * 100), W, H);
	Script sc;
	FILE *g = script_open(&sc, out, term);
	if (!g) {
		free(linked);
		return -1;
	}
	fputs("unset key\nunset border\nunset xtics\nunset ytics\n", g);
	fprintf(g, "set lmargin at screen %.5f\nset rmargin at screen %.5f\n", (double)left / W,
	        (double)(left + pw) / W);
	fprintf(g, "set bmargin at screen %.5f\nset tmargin at screen %.5f\n", (double)bottom / H,
	        (double)(bottom + phh) / H);
	fprintf(g, "set xrange [%.9g:%.9g]\nset yrange [%.9g:%.9g]\n", b.xlo, b.xhi, b.ylo, b.yhi);
	for (int f = 0; f < n; f++) {
		const double *xy = fr->frame_xy + 2 * (size_t)m->nbodies * (size_t)f;
		fprintf(g, "# frame %d\nset title '%s (%s)  t = %.2f s'\n", f + 1, m->name,
		        m->methods[pr->methods[0]].name, (double)f * fr->frame_dt);
		double dx = 0, centre = (b.xlo + b.xhi) / 2;
		fputs(figure_plot, g);
		figures(g, m, xy, &dx, &centre, w / 2, 1, linked);
	}
	free(linked);
	return script_run(pr, &sc, "animation", target);
}

int plot_wrote(const char *tmp, const char *target)
{
	struct stat st;
	char esc[1024];
	if (stat(tmp, &st) == 0 && st.st_size > 0)
		return 1;
	fprintf(stderr, "eomsim: error: gnuplot wrote nothing for '%s'\n",
	        outset_escape(esc, sizeof esc, target));
	return 0;
}
