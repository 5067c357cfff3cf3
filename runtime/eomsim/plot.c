/*
 * plot.c: eomsim's pictures, drawn by gnuplot through a pipe.
 *
 * Requires: plot.h, gnuplot.h (gnuplot's strings and its pipe), gen/outset.h (escaped names in
 *   messages), rt_cholesky (dense.c), gnuplot on PATH, POSIX 2008 (open_memstream).
 * Produces: three pictures, each a script built in memory, copied to PlotRun.script when asked
 *   and piped to gnuplot, which writes into a temporary of the caller's output set (under
 *   PlotRun.quiet its stderr into a temporary file of $TMPDIR or /tmp, shown only if it fails):
 *   - the plot (PNG): panels of one width on one time axis, angles (rad) and lengths (m) apart,
 *     their velocities (rad/s, m/s) apart, the constraint forces lambda_NAME of a constrained
 *     model, Lagrange thick and solid, TMT thin and dashed on top;
 *     the energy drift (T+V-E0)/|E0| (T+V-E0 in J when E0 is 0); where the model gives the power
 *     of its non-conservative forces (RtModel.power), their work W (RtSim.nc_work, integrated
 *     with the state when the run's RtOptions.work is set: forces of the time and inputs as
 *     applied) and the balance (T+V-E0-W); where it does not, the plot says so.  A run
 *     through events (a walker) has V from the world's frame, V + RtSim.v_offset (continuous
 *     across the events), the impacts' work I = RtSim.impact_work (the sum of T+ - T- over the
 *     events) beside W, and the balance T+V-E0-W-I.
 *   - the strip (PNG): snapshots evenly spaced over the run, sampled by a run of their own;
 *   - the animation (GIF): frames every PLOT_FRAME_DT s, played in real time.
 *   Errors on stderr as "eomsim: error: ...".
 * Breaks: nothing; a model without constraints, named points or events gets the scripts (and the
 *   data) it got before the points were drawn.  PlotFrames sampled without orientations (a
 *   3-D model's snap_R, frame_R NULL) are drawn without axes.
 *
 * The rules, from the model's functions alone (the runtime knows no joints):
 *   - a coordinate is an angle when the positions are 2 pi periodic in it at several
 *     configurations, otherwise a length;
 *   - lambda_NAME is a force (N) when the constraint is 2 pi periodic in every angle (a point's
 *     coordinate or a loop's closure: a length), otherwise a torque (N m: a relation of angles);
 *   - the figure's elements are the model's named points (each a small diamond), then the
 *     centres of mass (each a dot), with the origin; the test configurations are q0 and fixed
 *     offsets of it, each projected onto the constraints of a constrained model (so that a
 *     closed loop is closed in them).  A line joins two elements (or an element and the origin)
 *     when their distance is the same, and not 0, at every test configuration, unless a third
 *     one lies between them on their segment at every configuration, or a centre of mass off
 *     their line is at fixed distances from both (the first such centre, and before any centre
 *     of the two): so a rod is drawn through its points in their order along it (a four-bar from
 *     the origin through crank, B, coupler and C to the rocker; a leg from the foot through its
 *     centre to the hip), a body's points off a line as spokes from its centre, not to each
 *     other (the rimless wheel's hub to its stance foot, the origin, and to its next foot, no
 *     line from foot to foot), three points without a centre as a triangle, a cart is not tied
 *     to the origin.  An element that coincides with an earlier one (or with the origin: the
 *     origin then is the joint, drawn as a square) takes no lines of its own.  An element not
 *     at a fixed distance from the origin that goes round one fixed point of the model's frame
 *     (a rocker on a pivot of the ground) gets that pivot, drawn as a square like the origin,
 *     joined by the same rule.  For a chain of bodies without points,
 *     this is the rule the figures had before points: each body to the one before it.
 *   - a model with events (RtModel.nevents) and a ground (RtModel.ground) is drawn on its ground,
 *     the line through the origin with that normal, and each figure offset by the origin's world
 *     position at its time (RtSim.origin, moved by every step): the animation in the world, the
 *     strip with each snapshot in its slot, x from its own origin and y in the world.  Any other
 *     model: the grey line y = 0, the origin fixed.
 *   - a 3-D model (RtModel.dim 3): the rules above measured in 3-D (no pivots are fitted), then
 *     every figure projected by PlotRun.view (plot_view_names); the ground the grey grid of the
 *     plane through the origin with the model's normal (the world's for the animation, each
 *     snapshot's own frame for the strip), over the figures' extent in round steps; each body
 *     whose R is not the identity at every test configuration drawn with its axes, the
 *     columns of R from its centre, x red, y green, z blue, a fifth of the figure's size.
 *     A planar model's scripts are those it had before 3-D models.
 */
#include "plot.h"
#include "gnuplot.h"
#include "outset.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <limits.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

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
	gp_string(s->f, out);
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

/* With pr->quiet, gnuplot's stderr goes into a temporary file (its name in path, the file open
 * in *kept) and cmd becomes the command that sends it there.  0, or -1 (said). */
static int quiet_command(char *cmd, size_t size, const char *gnuplot, char *path, FILE **kept)
{
	const char *dir = getenv("TMPDIR");
	if (!dir || !*dir || strpbrk(dir, "'\\\"$`\n"))
		dir = "/tmp";
	snprintf(path, PATH_MAX, "%s/eomsim-gnuplot-XXXXXX", dir);
	int fd = mkstemp(path);
	if (fd < 0 || !(*kept = fdopen(fd, "r"))) {
		fprintf(stderr, "eomsim: error: cannot make a temporary file for gnuplot's messages in "
		        "%s: %s\n", dir, strerror(errno));
		if (fd >= 0) {
			close(fd);
			unlink(path);
		}
		return -1;
	}
	if ((size_t)snprintf(cmd, size, "{ %s; } 2>'%s'", gnuplot, path) >= size) {
		fclose(*kept);
		unlink(path);
		fprintf(stderr, "eomsim: error: the temporary folder's name is too long: %s\n", dir);
		return -1;
	}
	return 0;
}

/* Run the script through gnuplot (and copy it to pr->script).  Under pr->quiet gnuplot's
 * warnings are kept and shown only when it fails.  0, or -1 (said). */
static int script_run(const PlotRun *pr, Script *s, const char *what, const char *target)
{
	char esc[1024], kept_path[PATH_MAX], cmd[PATH_MAX + sizeof gnuplot_gif + 16];
	const char *gnuplot = strcmp(what, "animation") ? "gnuplot" : gnuplot_gif;
	FILE *kept = NULL;
	int bad = fclose(s->f) != 0;
	if (!bad && pr->quiet && quiet_command(cmd, sizeof cmd, gnuplot, kept_path, &kept))
		bad = 1;
	int ran = bad ? 0 : gp_run(kept ? cmd : gnuplot, s->text, s->len);
	if (ran == -1)
		fprintf(stderr, "eomsim: error: cannot run gnuplot: %s\n", strerror(errno));
	if (ran == -2) {
		/* what gnuplot said, then that it failed */
		char line[1024];
		while (kept && fgets(line, sizeof line, kept))
			fputs(line, stderr);
		fprintf(stderr, "eomsim: error: gnuplot failed on %s\n",
		        outset_escape(esc, sizeof esc, target));
	}
	bad = bad || ran != 0;
	if (kept) {
		fclose(kept);
		unlink(kept_path);
	}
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
	int nb = m->nbodies, periodic = 1, dim = rt_model_dim(m);
	double *q = alloc_doubles((size_t)m->nq), *a = alloc_doubles((size_t)dim * (size_t)nb),
	       *b = alloc_doubles((size_t)dim * (size_t)nb);
	if (!q || !a || !b)
		periodic = 0;
	for (int c = 0; c < NCONFIG && periodic; c++) {
		config(m, q0, c, q);
		m->positions(q, p, a);
		q[i] += TWO_PI;
		m->positions(q, p, b);
		for (int k = 0; k < dim * nb; k++)
			if (!(fabs(a[k] - b[k]) <= 1e-9 * (1 + fabs(a[k]))))
				periodic = 0;
	}
	free(q);
	free(a);
	free(b);
	return periodic;
}

/* ---- the figure: the elements (named points, centres of mass) and the lines between them ---- */

#define TOL 1e-9        /* lengths equal at every configuration, m */
#define PIVOT_TOL 1e-7  /* a fitted pivot is the origin, another pivot or an element */

/* The named points of the model: RtModel.points gives them first, then the centres of mass. */
static int named_points(const RtModel *m)
{
	return m->points && m->npoints > m->nbodies ? m->npoints - m->nbodies : 0;
}

/* x, y (z) of every element at q: the named points (through buf, dim * npoints), then the
 * centres of mass. */
static void elements_at(const RtModel *m, const double *q, const double *p, double *xy,
                        double *buf)
{
	int nn = named_points(m), dim = rt_model_dim(m);
	if (nn) {
		m->points(q, p, buf);
		memcpy(xy, buf, (size_t)dim * (size_t)nn * sizeof *xy);
	}
	m->positions(q, p, xy + dim * nn);
}

/* q onto phi(q) = 0 by Gauss-Newton with minimum-norm steps, q -= Phi_q' (Phi_q Phi_q')^-1 phi;
 * work: nc * (nq + nc + 2).  0, or -1 when it does not converge or Phi_q Phi_q' is singular
 * (the configuration is then not used). */
static int project(const RtModel *m, const double *p, double *q, double *work)
{
	int nq = m->nq, nc = m->nconstraints;
	double *phi = work, *J = phi + nc, *A = J + (size_t)nc * (size_t)nq, *y = A + nc * nc;
	for (int it = 0; it < 50; it++) {
		double norm = 0;
		m->constraints(q, p, phi);
		for (int i = 0; i < nc; i++)
			norm = fmax(norm, fabs(phi[i]));
		if (!isfinite(norm))
			return -1;
		if (norm <= 1e-13)
			return 0;
		m->constraint_jacobian(q, p, J);
		for (int i = 0; i < nc; i++)
			for (int j = 0; j < nc; j++) {
				double a = 0;
				for (int k = 0; k < nq; k++)
					a += J[i * nq + k] * J[j * nq + k];
				A[i * nc + j] = a;
			}
		if (rt_cholesky(nc, A))
			return -1;
		memcpy(y, phi, (size_t)nc * sizeof *y);
		rt_cholesky_solve(nc, A, y);
		for (int k = 0; k < nq; k++)
			for (int i = 0; i < nc; i++)
				q[k] -= J[i * nq + k] * y[i];
	}
	return -1;
}

/* The nodes' positions at the test configurations: the elements 0 .. n-1, the origin n, the
 * pivots n+1 ... */
typedef struct {
	int nconf, nnode, dim;
	double *pos;    /* nconf x nnode x dim */
} Configs;

static const double *at(const Configs *C, int c, int node)
{
	return C->pos + (size_t)C->dim * ((size_t)c * (size_t)C->nnode + (size_t)node);
}

static double dist(const Configs *C, int c, int a, int b)
{
	const double *u = at(C, c, a), *v = at(C, c, b);
	double d = hypot(u[0] - v[0], u[1] - v[1]);
	return C->dim == 3 ? hypot(d, u[2] - v[2]) : d;
}

/* a and b at one distance, not 0, at every configuration */
static int rigid(const Configs *C, int a, int b)
{
	double d0 = dist(C, 0, a, b);
	if (!(d0 > TOL))
		return 0;
	for (int c = 1; c < C->nconf; c++)
		if (!(fabs(dist(C, c, a, b) - d0) <= TOL * (1 + d0)))
			return 0;
	return 1;
}

static int coincide(const Configs *C, int a, int b)
{
	for (int c = 0; c < C->nconf; c++)
		if (!(dist(C, c, a, b) <= TOL))
			return 0;
	return 1;
}

/* b strictly inside the segment from a to e at every configuration */
static int between(const Configs *C, int a, int b, int e)
{
	for (int c = 0; c < C->nconf; c++) {
		double ab = dist(C, c, a, b), be = dist(C, c, b, e), ae = dist(C, c, a, e);
		if (!(ab > TOL && be > TOL && fabs(ab + be - ae) <= TOL * (1 + ae)))
			return 0;
	}
	return 1;
}

/* Whether a centre of mass c (an element from first to n - 1, not a or e) holds a and e as
 * spokes: at fixed distances from both, off the line through them (on it, between takes it),
 * and before every centre of a and e (of centres at fixed distances from each other the first
 * is the hub).  a and e are then two points of one body, each joined to its centre, not to each
 * other. */
static int spokes(const Configs *C, const int *active, int first, int n, int a, int e)
{
	for (int c = first; c < n; c++) {
		if (c == a || c == e || !active[c] || (a >= first && a < n && a < c) ||
		    (e >= first && e < n && e < c) || !rigid(C, a, c) || !rigid(C, c, e))
			continue;
		const double *u = at(C, 0, a), *v = at(C, 0, e), *w = at(C, 0, c);
		double ae = dist(C, 0, a, e);
		double cross = (v[0] - u[0]) * (w[1] - u[1]) - (v[1] - u[1]) * (w[0] - u[0]);
		if (C->dim == 3) {      /* the length of the cross product */
			double cx = (v[1] - u[1]) * (w[2] - u[2]) - (v[2] - u[2]) * (w[1] - u[1]),
			       cy = (v[2] - u[2]) * (w[0] - u[0]) - (v[0] - u[0]) * (w[2] - u[2]);
			cross = hypot(hypot(cx, cy), cross);
		}
		if (fabs(cross) > TOL * ae * (1 + ae))
			return 1;
	}
	return 0;
}

/* Whether element e goes round one point (centre) at every configuration: the circle through
 * the first three, the others on it. */
static int circle(const Configs *C, int e, double *centre)
{
	if (C->nconf < 4)
		return 0;
	const double *a = at(C, 0, e), *b = at(C, 1, e), *c = at(C, 2, e);
	double bx = b[0] - a[0], by = b[1] - a[1], cx = c[0] - a[0], cy = c[1] - a[1];
	double d = 2 * (bx * cy - by * cx), b2 = bx * bx + by * by, c2 = cx * cx + cy * cy;
	if (!(fabs(d) > 1e-6 * sqrt(b2 * c2)))
		return 0;       /* on a line, or standing still */
	double ux = (cy * b2 - by * c2) / d, uy = (bx * c2 - cx * b2) / d, r = hypot(ux, uy);
	/* a pivot on an axis is on it, not 1e-14 off */
	centre[0] = fabs(a[0] + ux) <= 1e-12 * (1 + r) ? 0 : a[0] + ux;
	centre[1] = fabs(a[1] + uy) <= 1e-12 * (1 + r) ? 0 : a[1] + uy;
	for (int k = 3; k < C->nconf; k++) {
		const double *v = at(C, k, e);
		if (!(fabs(hypot(v[0] - centre[0], v[1] - centre[1]) - r) <= 10 * TOL * (1 + r)))
			return 0;
	}
	return r > TOL;
}

/* What the strip and the animation draw of the model, from its functions (the rules above). */
typedef struct {
	int nnamed, n;          /* named points; elements: the named points, then the centres */
	int npivot;
	double *pivot;          /* x, y of each, in the model's frame */
	int nline;
	int *line;              /* from (a node: element, origin n, pivot n+1+k), to (an element) */
	int origin_joint;       /* the origin drawn as a square */
	int spoked;             /* a line between two points of a body left to its centre's spokes */
	int walking;            /* events and a ground: drawn on the ground, offset by the origin */
	double tangent[2];      /* the ground's direction (walking) */
	/* 3-D (dim 3): drawn projected (PlotRun.view); the ground's unit normal and two unit
	 * vectors along the ground (the grid's directions), and per body whether its axes are
	 * drawn (its R is not the identity at every test configuration: a point mass without R
	 * has none) */
	int dim;
	double normal[3], along_u[3], along_v[3];
	int *triad, ntriad;
} Figure;

static void figure_free(Figure *fig)
{
	free(fig->pivot);
	free(fig->line);
	free(fig->triad);
	memset(fig, 0, sizeof *fig);
}

/* a x b into out */
static void cross3(const double *a, const double *b, double *out)
{
	out[0] = a[1] * b[2] - a[2] * b[1];
	out[1] = a[2] * b[0] - a[0] * b[2];
	out[2] = a[0] * b[1] - a[1] * b[0];
}

static void unit3(double *v)
{
	double len = hypot(hypot(v[0], v[1]), v[2]);
	for (int c = 0; c < 3; c++)
		v[c] /= len;
}

/* A 3-D figure's ground and triads (q: nq reals of room).  0, or 1: out of memory. */
static int spatial_of(const PlotRun *pr, Figure *fig, double *q)
{
	const RtModel *m = pr->model;
	int nb = m->nbodies;
	fig->normal[0] = fig->normal[1] = 0;
	fig->normal[2] = 1;
	if (m->ground)
		m->ground(pr->p, fig->normal);
	double len = hypot(hypot(fig->normal[0], fig->normal[1]), fig->normal[2]);
	if (!(len > 0) || !isfinite(len)) {
		fig->normal[0] = fig->normal[1] = 0;
		fig->normal[2] = 1;
	} else
		unit3(fig->normal);
	/* u across the world axis least along the normal, v = n x u */
	double axis[3] = {0, 0, 0};
	int k = 0;
	for (int c = 1; c < 3; c++)
		if (fabs(fig->normal[c]) < fabs(fig->normal[k]))
			k = c;
	axis[k] = 1;
	cross3(axis, fig->normal, fig->along_u);
	unit3(fig->along_u);
	cross3(fig->normal, fig->along_u, fig->along_v);
	fig->triad = calloc((size_t)nb + 1, sizeof *fig->triad);
	double *R = alloc_doubles(9 * (size_t)nb);
	if (!fig->triad || !R) {
		free(R);
		return 1;
	}
	for (int c = 0; c < NCONFIG && m->orientations; c++) {
		config(m, pr->q0, c, q);
		m->orientations(q, pr->p, R);
		for (int b = 0; b < nb; b++)
			for (int e = 0; e < 9; e++)
				if (!(fabs(R[9 * b + e] - (e % 4 == 0)) <= 1e-12))
					fig->triad[b] = 1;
	}
	for (int b = 0; b < nb; b++)
		fig->ntriad += fig->triad[b];
	free(R);
	return 0;
}

/* Configurations on the constraints; all NCONFIG of them unprojected when fewer than 4 could
 * be projected (a model whose constraints the test offsets cannot reach). */
static void configs_of(const PlotRun *pr, Configs *C, double *q, double *buf, double *work)
{
	const RtModel *m = pr->model;
	int project_them = m->nconstraints > 0 && m->constraints && m->constraint_jacobian;
	for (int pass = project_them ? 0 : 1; pass < 2; pass++) {
		C->nconf = 0;
		for (int c = 0; c < NCONFIG; c++) {
			config(m, pr->q0, c, q);
			if (pass == 0 && project(m, pr->p, q, work))
				continue;
			elements_at(m, q, pr->p,
			            C->pos + (size_t)C->dim * (size_t)C->nconf * (size_t)C->nnode, buf);
			C->nconf++;
		}
		if (C->nconf >= 4)
			break;
	}
}

/* A pivot of the ground for element e when it goes round one that is not the origin, another
 * pivot or an element; its node in C for every configuration. */
static void add_pivot(Figure *fig, Configs *C, int *active, int e)
{
	int n = fig->n, origin = n;
	double c[2];
	if (rigid(C, origin, e) || !circle(C, e, c) || hypot(c[0], c[1]) <= PIVOT_TOL)
		return;
	for (int k = 0; k < fig->npivot; k++)
		if (hypot(c[0] - fig->pivot[2 * k], c[1] - fig->pivot[2 * k + 1]) <= PIVOT_TOL)
			return;
	for (int a = 0; a < n; a++) {
		int still = active[a];
		for (int k = 0; k < C->nconf && still; k++) {
			const double *v = at(C, k, a);
			still = hypot(v[0] - c[0], v[1] - c[1]) <= PIVOT_TOL;
		}
		if (still)
			return;
	}
	int node = n + 1 + fig->npivot;
	fig->pivot[2 * fig->npivot] = c[0];
	fig->pivot[2 * fig->npivot + 1] = c[1];
	fig->npivot++;
	for (int k = 0; k < C->nconf; k++)
		memcpy(C->pos + 2 * ((size_t)k * (size_t)C->nnode + (size_t)node), c, sizeof c);
	active[node] = 1;
}

/* The figure of pr's model.  0, or -1 (said). */
static int figure_of(const PlotRun *pr, Figure *fig)
{
	const RtModel *m = pr->model;
	int nq = m->nq, nc = m->nconstraints;
	memset(fig, 0, sizeof *fig);
	fig->nnamed = named_points(m);
	int n = fig->n = fig->nnamed + m->nbodies, nnode = 2 * n + 1, origin = n;
	int dim = fig->dim = rt_model_dim(m);
	Configs C = {0, nnode, dim, alloc_doubles(NCONFIG * (size_t)dim * (size_t)nnode)};
	double *q = alloc_doubles((size_t)nq), *buf = alloc_doubles((size_t)dim * (size_t)m->npoints),
	       *work = alloc_doubles((size_t)nc * (size_t)(nq + nc + 2));
	int *active = calloc((size_t)nnode + 1, sizeof *active);
	fig->pivot = alloc_doubles(2 * (size_t)n);
	fig->line = calloc(2 * (size_t)n * (size_t)nnode + 1, sizeof *fig->line);
	int bad = !C.pos || !q || !buf || !work || !active || !fig->pivot || !fig->line;
	if (!bad) {
		configs_of(pr, &C, q, buf, work);
		active[origin] = 1;
		for (int e = 0; e < n; e++) {
			active[e] = 1;
			for (int a = 0; a < e && active[e]; a++)
				if (active[a] && coincide(&C, a, e))
					active[e] = 0;
			if (active[e] && active[origin] && coincide(&C, origin, e))
				active[origin] = 0, fig->origin_joint = 1;
		}
		for (int e = 0; e < n && dim == 2; e++)
			if (active[e])
				add_pivot(fig, &C, active, e);
		int nodes = n + 1 + fig->npivot;
		for (int e = 0; e < n; e++) {
			/* from: the origin, the elements before e, the pivots; in that order */
			for (int i = -1; i < nodes && active[e]; i++) {
				int a = i < 0 ? origin : i;
				if (a == origin && i >= 0)
					continue;
				if (a == e || (a < n && a > e) || !active[a] || !rigid(&C, a, e))
					continue;
				int implied = 0;
				for (int b = 0; b < nodes && !implied; b++)
					implied = b != a && b != e && active[b] && between(&C, a, b, e);
				if (implied || spokes(&C, active, fig->nnamed, n, a, e)) {
					fig->spoked |= !implied;
					continue;
				}
				fig->line[2 * fig->nline] = a;
				fig->line[2 * fig->nline + 1] = e;
				fig->nline++;
				if (a == origin)
					fig->origin_joint = 1;
			}
		}
		fig->walking = m->nevents > 0 && m->ground != NULL;
		if (dim == 3)
			bad = spatial_of(pr, fig, q);
		else if (fig->walking) {
			double normal[2];
			m->ground(pr->p, normal);
			fig->tangent[0] = normal[1];
			fig->tangent[1] = -normal[0];
		}
	}
	free(C.pos);
	free(q);
	free(buf);
	free(work);
	free(active);
	if (bad) {
		figure_free(fig);
		fprintf(stderr, "eomsim: error: out of memory\n");
		return -1;
	}
	return 0;
}

/* A node's position in the model's frame: an element of xy, the origin, a pivot. */
static const double *node_at(const Figure *fig, const double *xy, int node)
{
	static const double zero[2] = {0, 0};
	return node < fig->n ? xy + 2 * node : node == fig->n ? zero : fig->pivot + 2 * (node - fig->n - 1);
}

/* ---- the plot ---- */

void plot_data_start(PlotData *d, FILE *f)
{
	memset(d, 0, sizeof *d);
	d->f = f;
}

/* Whether the run goes through the model's events (rt_sim_advance_events does, for every method
 * that has them): its energy is then the walker's, from the world's frame. */
static int run_has_events(const PlotRun *pr)
{
	const RtModel *m = pr->model;
	for (int k = 0; k < pr->nmethods; k++)
		if (!m->methods[pr->methods[k]].events)
			return 0;
	return m->nevents > 0;
}

void plot_data_row(PlotData *d, const PlotRun *pr, double t, const RtSim *sims)
{
	const RtModel *m = pr->model;
	int nq = m->nq, events = run_has_events(pr);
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
		double tv[2];
		m->energy(x, x + nq, pr->p, tv);
		if (d->rows == 0)
			d->e0[k] = tv[0] + tv[1];
		d->w[k] = sims[k].nc_work;
		for (int i = 0; i < 2 * nq; i++)
			fprintf(d->f, " %.17g", x[i]);
		/* a walker's V from the world's frame, and the balance net of the impacts' work */
		double de = tv[0] + tv[1] - d->e0[k], bal;
		if (events)
			de += sims[k].v_offset;
		bal = de - d->w[k];
		if (events)
			bal -= sims[k].impact_work;
		fprintf(d->f, " %.17g %.17g %.17g", de / d->scale, d->w[k] / d->scale, bal / d->scale);
		if (events)
			fprintf(d->f, " %.17g", sims[k].impact_work / d->scale);
		d->impacts[k] = sims[k].impact_work;
		d->events[k] = sims[k].stats.events;
		for (int j = 0; j < m->nconstraints; j++)
			fprintf(d->f, " %.17g", sims[k].lambda ? sims[k].lambda[j] : NAN);
	}
	fputc('\n', d->f);
	d->rows++;
}

/* ORDER: the colours of the coordinates, a light one (Lagrange) and a dark one (TMT) */
static const char *const light[] = {"#7fa7d8", "#f0a35e", "#7cc47c", "#e07a7a",
                                    "#b19cd9", "#c49c94", "#f2a7d8", "#b0b0b0"};
static const char *const dark[] = {"#1f4e8c", "#b35806", "#1b7a1b", "#a01c1c",
                                   "#5e3c99", "#7f4f3a", "#a8327d", "#404040"};
#define NCOLOURS 8

enum { P_ANGLE, P_LENGTH, P_ANGLE_RATE, P_LENGTH_RATE, P_LAMBDA, P_ENERGY, P_BALANCE, P_NKINDS };

/* Whether constraint j is a length (lambda_j a force, N): phi_j is 2 pi periodic in every angle
 * coordinate at every test configuration.  Otherwise a relation of angles (N m).  -1: out of
 * memory. */
static int constraint_is_length(const RtModel *m, const double *p, const double *q0,
                                const int *angle, int j)
{
	int nq = m->nq, nc = m->nconstraints, length = 1;
	double *q = alloc_doubles((size_t)nq), *a = alloc_doubles((size_t)nc),
	       *b = alloc_doubles((size_t)nc);
	if (!q || !a || !b)
		length = -1;
	for (int c = 0; c < NCONFIG && length == 1 && m->constraints; c++)
		for (int i = 0; i < nq && length == 1; i++) {
			if (!angle[i])
				continue;
			config(m, q0, c, q);
			m->constraints(q, p, a);
			q[i] += TWO_PI;
			m->constraints(q, p, b);
			if (!(fabs(a[j] - b[j]) <= 1e-9 * (1 + fabs(a[j]))))
				length = 0;
		}
	free(q);
	free(a);
	free(b);
	return length;
}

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
	int events = run_has_events(pr);
	int nq = m->nq, nc = m->nconstraints, width = 2 * nq + 3 + events + nc;
	int *angle = calloc((size_t)nq + 1, sizeof *angle),
	    *length = calloc((size_t)nc + 1, sizeof *length);
	if (!angle || !length) {
		free(angle);
		free(length);
		fprintf(stderr, "eomsim: error: out of memory\n");
		return -1;
	}
	int nangle = 0, nlength = 0;
	for (int i = 0; i < nq; i++)
		nangle += angle[i] = plot_is_angle(m, pr->p, pr->q0, i);
	for (int j = 0; j < nc; j++)
		if ((nlength += length[j] = constraint_is_length(m, pr->p, pr->q0, angle, j)) < 0) {
			free(angle);
			free(length);
			fprintf(stderr, "eomsim: error: out of memory\n");
			return -1;
		}
	int have[P_NKINDS] = {nangle > 0, nangle < nq, nangle > 0, nangle < nq, nc > 0, 1,
	                      m->power != NULL};
	static const char *const ylabel[P_NKINDS] = {
		"angles (rad)", "lengths (m)", "angular velocities (rad/s)", "velocities (m/s)",
		"", "", ""};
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
		free(length);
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
	fprintf(g, "set multiplot title \"%s: %s; %s\\n%s", m->name,
	        pr->nmethods == 2 ? "Lagrange thick and solid, TMT thin and dashed on top" :
	        pr->methods[0] == RT_LAGRANGE ? "Lagrange" : "TMT", e0,
	        m->power ? "W: the work of damping, forces and inputs as applied, integrated with "
	                   "the state" :
	        "the work of damping, forces and inputs is not shown: this build does not know "
	        "their power (RtModel.power is NULL)");
	if (events)
		fprintf(g, "\\nwalker: V_world = V + the sum over events of V(q-) - V(q+) (a reset "
		        "moves no body); impacts = the sum of T+ - T-: %.6g J in %ld events (%s)",
		        d->impacts[0], d->events[0], m->methods[pr->methods[0]].name);
	fputs("\"\n", g);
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
		if (kind == P_ENERGY && events)
			fprintf(g, "set ylabel '%s'\n",
			        d->scale == 1 ? "T+V_world-E0 (J)" : "(T+V_world-E0)/|E0|");
		else if (kind == P_ENERGY) {
			fprintf(g, "set ylabel '%s'\n", d->scale == 1 ? "T+V-E0 (J)" : "(T+V-E0)/|E0|");
		} else if (kind == P_BALANCE && events)
			fprintf(g, "set ylabel '%s'\n", d->scale == 1 ? "T+V_world-E0-W-impacts (J)" :
			        "(T+V_world-E0-W-impacts)/|E0|");
		else if (kind == P_BALANCE)
			fprintf(g, "set ylabel '%s'\n",
			        d->scale == 1 ? "T+V-E0-W (J)" : "(T+V-E0-W)/|E0|");
		else if (kind == P_LAMBDA)
			fprintf(g, "set ylabel 'constraint forces (%s)'\n",
			        nlength == nc ? "N" : nlength == 0 ? "N m" : "N, N m");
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
				gp_string(g, data);
				fprintf(g, " using 1:%d", col);
				style(g, meth, meth == RT_LAGRANGE ? light[0] : dark[0], dark[0]);
				fprintf(g, " title '%s %s'", kind == P_ENERGY ? events ? "T+V_world-E0" :
				        "T+V-E0" : events ? "T+V_world-E0-W-impacts" : "T+V-E0-W", mn);
				first = 0;
				if (kind == P_ENERGY && m->power && k == 0) {
					fputs(", ", g);
					gp_string(g, data);
					fprintf(g, " using 1:%d with lines lw 2 lc rgb '%s' title 'W %s'", col + 1,
					        light[2], mn);      /* W and impacts: said in the title */
				}
				if (kind == P_ENERGY && events && k == 0) {
					fputs(", ", g);
					gp_string(g, data);
					fprintf(g, " using 1:%d with lines lw 2 lc rgb '%s' title 'impacts %s'",
					        col + 3, light[3], mn);
				}
				continue;
			}
			for (int j = 0; j < nc && kind == P_LAMBDA; j++) {
				fputs(first ? "" : ", ", g);
				gp_string(g, data);
				fprintf(g, " using 1:%d", base + 2 * nq + 3 + events + j);
				style(g, meth, light[j % NCOLOURS], dark[j % NCOLOURS]);
				fprintf(g, " title 'lambda_%s%s %s'", m->constraint_names[j],
				        nlength == nc || nlength == 0 ? "" : length[j] ? " (N)" : " (N m)", mn);
				first = 0;
			}
			for (int i = 0; i < nq && kind != P_LAMBDA; i++) {
				if (angle[i] != (kind == P_ANGLE || kind == P_ANGLE_RATE))
					continue;
				int rate = kind == P_ANGLE_RATE || kind == P_LENGTH_RATE;
				fputs(first ? "" : ", ", g);
				gp_string(g, data);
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
	free(length);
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
	free(fr->snap_origin);
	free(fr->frame_origin);
	free(fr->snap_R);
	free(fr->frame_R);
	memset(fr, 0, sizeof *fr);
}

/* The pictures' run to t: the one place that integrates it.  It stops at the model's events
 * and goes on past them (rt_sim_advance_events moves sim->origin at every release); an event
 * exactly at t ends it there. */
static int sample_advance(RtSim *sim, double t)
{
	RtHit hit;
	int r;
	while ((r = rt_sim_advance_events(sim, t, &hit)) == 1 && sim->t < t)
		;
	return r < 0 ? -1 : 0;
}

/* The figure's elements, the origin's world position and (3-D) the bodies' orientations at
 * sim's state (R NULL: planar). */
static void sample_at(const RtSim *sim, const PlotRun *pr, double *xy, double *origin,
                      double *R, double *buf)
{
	const RtModel *m = pr->model;
	int dim = rt_model_dim(m);
	elements_at(m, sim->x, pr->p, xy, buf);
	memcpy(origin, sim->origin, (size_t)dim * sizeof *origin);
	if (R && m->orientations)
		m->orientations(sim->x, pr->p, R);
}

int plot_sample(const PlotRun *pr, PlotFrames *fr, int snapshots, int frames)
{
	const RtModel *m = pr->model;
	int dim = rt_model_dim(m);
	size_t per = (size_t)dim * (size_t)(named_points(m) + m->nbodies), nr = 9 * (size_t)m->nbodies;
	memset(fr, 0, sizeof *fr);
	fr->dim = dim;
	fr->nsnap = snapshots ? pr->snapshots : 0;
	fr->frame_dt = frames ? plot_frame_dt(pr->t_end, &fr->nframes) : 0;
	double *buf = NULL;
	if (!(fr->snap_t = alloc_doubles((size_t)fr->nsnap)) ||
	    !(fr->snap_xy = alloc_doubles(per * (size_t)fr->nsnap)) ||
	    !(fr->frame_xy = alloc_doubles(per * (size_t)fr->nframes)) ||
	    !(fr->snap_origin = alloc_doubles((size_t)dim * (size_t)fr->nsnap)) ||
	    !(fr->frame_origin = alloc_doubles((size_t)dim * (size_t)fr->nframes)) ||
	    (dim == 3 && !(fr->snap_R = alloc_doubles(nr * (size_t)fr->nsnap))) ||
	    (dim == 3 && !(fr->frame_R = alloc_doubles(nr * (size_t)fr->nframes))) ||
	    !(buf = alloc_doubles((size_t)dim * (size_t)m->npoints)))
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
		if (t > sim.t && (bad = sample_advance(&sim, t)) != 0)
			break;
		if (ts <= t + 1e-12 * pr->t_end) {
			sample_at(&sim, pr, fr->snap_xy + per * (size_t)i, fr->snap_origin + dim * i,
			          fr->snap_R ? fr->snap_R + nr * (size_t)i : NULL, buf);
			i++;
		}
		if (tf <= t + 1e-12 * pr->t_end) {
			sample_at(&sim, pr, fr->frame_xy + per * (size_t)j, fr->frame_origin + dim * j,
			          fr->frame_R ? fr->frame_R + nr * (size_t)j : NULL, buf);
			j++;
		}
	}
	if (bad)
		fprintf(stderr, "eomsim: error: sampling the pictures: %s\n", sim.error);
	rt_sim_free(&sim);
	free(buf);
	return bad ? -1 : 0;
}

/* ---- a 3-D figure on the screen ---- */

const char *const plot_view_names[PLOT_NVIEWS] = {"iso", "xz", "yz", "xy"};

/* r, in world axes, on the screen of view v (x right, y up; lengths kept in the plane of the
 * screen) */
static void on_screen(PlotView v, const double *r, double *out)
{
	switch (v) {
	case PLOT_VIEW_XZ:
		out[0] = r[0], out[1] = r[2];
		break;
	case PLOT_VIEW_YZ:
		out[0] = r[1], out[1] = r[2];
		break;
	case PLOT_VIEW_XY:
		out[0] = r[0], out[1] = r[1];
		break;
	default:
		out[0] = (r[1] - r[0]) / sqrt(2.0);
		out[1] = (2 * r[2] - r[0] - r[1]) / sqrt(6.0);
	}
}

/* The drawing of n 3-D figures on the screen: their elements and origins projected, the grid of
 * the ground and the bodies' axes, each as segments (x0, y0, x1, y1) from its figure's frame
 * (the projected origin of the model's frame). */
typedef struct {
	double *xy, *origin;    /* per figure: 2 * Figure.n, and 2 */
	int ngrid;
	double *grid;           /* per figure: ngrid segments */
	double *triad;          /* per figure: Figure.ntriad x 3 axes (x, y, z) segments */
} Projected;

static void projected_free(Projected *P)
{
	free(P->xy);
	free(P->origin);
	free(P->grid);
	free(P->triad);
	memset(P, 0, sizeof *P);
}

/* A round grid spacing for a span: 1, 2 or 5 times a power of ten, about 6 cells across. */
static double grid_step(double span)
{
	double raw = span / 6, p10 = pow(10, floor(log10(raw))), f = raw / p10;
	return (f < 1.5 ? 1 : f < 3.5 ? 2 : f < 7.5 ? 5 : 10) * p10;
}

#define PLOT_GRID_MAX 40        /* grid lines in each direction, at most */

/* Project n figures (xyz: 3 * Figure.n each, the model's frame; origin: 3 each, the world; R:
 * 9 * nbodies each).  world: the grid in the world (the animation: one ground under every
 * frame), else in each figure's own frame (the strip).  0, or -1 (said). */
static int projected_of(const PlotRun *pr, const Figure *fig, const double *xyz,
                        const double *origin, const double *R, int n, int world, Projected *P)
{
	int ne = fig->n, nb = pr->model->nbodies;
	memset(P, 0, sizeof *P);
	P->xy = alloc_doubles(2 * (size_t)ne * (size_t)n);
	P->origin = alloc_doubles(2 * (size_t)n);
	P->grid = alloc_doubles(4 * (2 * PLOT_GRID_MAX + 2) * (size_t)n);
	P->triad = alloc_doubles(12 * (size_t)fig->ntriad * (size_t)n);
	if (!P->xy || !P->origin || !P->grid || !P->triad) {
		projected_free(P);
		return -1;
	}
	/* the size of the figures (for the axes' length) and the ground's extent along it */
	double size = 0, lo[2] = {0, 0}, hi[2] = {0, 0};
	for (int f = 0; f < n; f++) {
		const double *e = xyz + 3 * (size_t)ne * (size_t)f, *o = origin + 3 * f;
		on_screen(pr->view, o, P->origin + 2 * f);
		double xlo = 0, xhi = 0, ylo = 0, yhi = 0;
		for (int k = -1; k < ne; k++) {
			double r[3] = {0, 0, 0};
			double *sxy = k < 0 ? NULL : P->xy + 2 * ((size_t)ne * (size_t)f + (size_t)k);
			if (k >= 0)
				memcpy(r, e + 3 * k, sizeof r);
			if (sxy) {
				on_screen(pr->view, r, sxy);
				xlo = fmin(xlo, sxy[0]), xhi = fmax(xhi, sxy[0]);
				ylo = fmin(ylo, sxy[1]), yhi = fmax(yhi, sxy[1]);
			}
			for (int c = 0; world && c < 3; c++)
				r[c] += o[c];
			double u = r[0] * fig->along_u[0] + r[1] * fig->along_u[1] + r[2] * fig->along_u[2],
			       v = r[0] * fig->along_v[0] + r[1] * fig->along_v[1] + r[2] * fig->along_v[2];
			lo[0] = fmin(lo[0], u), hi[0] = fmax(hi[0], u);
			lo[1] = fmin(lo[1], v), hi[1] = fmax(hi[1], v);
		}
		size = fmax(size, fmax(xhi - xlo, yhi - ylo));
	}
	size = fmax(size, 1e-3);
	double span = fmax(fmax(hi[0] - lo[0], hi[1] - lo[1]), size), pad = 0.15 * span;
	double step = grid_step(span + 2 * pad);
	long i0[2], i1[2];
	for (int d = 0; d < 2; d++) {
		i0[d] = (long)floor((lo[d] - pad) / step);
		i1[d] = (long)ceil((hi[d] + pad) / step);
		if (i1[d] - i0[d] > PLOT_GRID_MAX)
			i1[d] = i0[d] + PLOT_GRID_MAX;
	}
	/* the grid's lines in the plane: u = i step for v across, then v = i step */
	double *seg = P->grid;
	for (int d = 0; d < 2; d++)
		for (long i = i0[d]; i <= i1[d]; i++) {
			double a = (double)i * step, ends[2][3];
			for (int end = 0; end < 2; end++) {
				double b = (double)(end ? i1[1 - d] : i0[1 - d]) * step;
				double u = d == 0 ? a : b, v = d == 0 ? b : a;
				for (int c = 0; c < 3; c++)
					ends[end][c] = u * fig->along_u[c] + v * fig->along_v[c];
			}
			on_screen(pr->view, ends[0], seg);
			on_screen(pr->view, ends[1], seg + 2);
			seg += 4;
		}
	P->ngrid = (int)((seg - P->grid) / 4);
	for (int f = n - 1; f >= 0; f--) {
		double *g = P->grid + 4 * (size_t)P->ngrid * (size_t)f;
		memmove(g, P->grid, 4 * (size_t)P->ngrid * sizeof *g);
		for (int k = 0; world && k < 4 * P->ngrid; k++)
			g[k] -= P->origin[2 * f + k % 2];
	}
	/* every body's axes from its centre of mass, a fifth of the figure's size long */
	double len = 0.2 * size;
	for (int f = 0; f < n; f++) {
		double *t = P->triad + 12 * (size_t)fig->ntriad * (size_t)f;
		for (int b = 0; b < nb; b++) {
			if (!fig->triad[b])
				continue;
			const double *c = xyz + 3 * ((size_t)ne * (size_t)f + (size_t)(fig->nnamed + b)),
			             *Rb = R + 9 * ((size_t)nb * (size_t)f + (size_t)b);
			for (int axis = 0; axis < 3; axis++, t += 4) {
				double tip[3];
				for (int r = 0; r < 3; r++)
					tip[r] = c[r] + len * Rb[3 * r + axis];
				on_screen(pr->view, c, t);
				on_screen(pr->view, tip, t + 2);
			}
		}
	}
	return 0;
}

/* The box every figure fits: over the times given, each figure f at (ox[f], oy[f]) from its
 * model frame (ox NULL: x from each figure's own origin), with the origin when it is a joint,
 * the pivots, and the height of the ground at the origin. */
typedef struct {
	double xlo, xhi, ylo, yhi;
} Box;

static void box_add(Box *b, double x, double y)
{
	b->xlo = fmin(b->xlo, x);
	b->xhi = fmax(b->xhi, x);
	b->ylo = fmin(b->ylo, y);
	b->yhi = fmax(b->yhi, y);
}

static Box figure_box(const Figure *fig, const double *xy, const double *origin, int n,
                      int world_x, const Projected *P)
{
	Box b = {INFINITY, -INFINITY, INFINITY, -INFINITY};
	for (int f = 0; f < n; f++) {
		const double *e = xy + 2 * (size_t)fig->n * (size_t)f, *o = origin + 2 * f;
		double ox = world_x ? o[0] : 0;
		b.ylo = fmin(b.ylo, o[1]);
		b.yhi = fmax(b.yhi, o[1]);
		if (fig->origin_joint)
			box_add(&b, ox, o[1]);
		for (int k = 0; k < fig->npivot; k++)
			box_add(&b, ox + fig->pivot[2 * k], o[1] + fig->pivot[2 * k + 1]);
		for (int k = 0; k < fig->n; k++)
			box_add(&b, ox + e[2 * k], o[1] + e[2 * k + 1]);
		/* 3-D: the grid's and the axes' ends */
		const double *g = P ? P->grid + 4 * (size_t)P->ngrid * (size_t)f : NULL,
		             *t = P ? P->triad + 12 * (size_t)fig->ntriad * (size_t)f : NULL;
		for (int k = 0; P && k < 2 * P->ngrid; k++)
			box_add(&b, ox + g[2 * k], o[1] + g[2 * k + 1]);
		for (int k = 0; P && k < 6 * fig->ntriad; k++)
			box_add(&b, ox + t[2 * k], o[1] + t[2 * k + 1]);
	}
	double size = fmax(fmax(b.xhi - b.xlo, b.yhi - b.ylo), 1e-3), pad = 0.08 * size;
	b.xlo -= pad;
	b.xhi += pad;
	b.ylo -= pad;
	b.yhi += pad;
	return b;
}

/* y + o, leaving y (and its sign of zero) alone when o is 0 */
static double off(double y, double o)
{
	return o != 0 ? y + o : y;
}

/* A segment (x0, y0, x1, y1) from a figure's frame at (fx, fy) */
static void segment_data(FILE *g, const double *s, double fx, double fy)
{
	fprintf(g, "%.9g %.9g\n%.9g %.9g\n\n", fx + s[0], off(s[1], fy), fx + s[2], off(s[3], fy));
}

/* One figure's part, the model's frame at (fx, fy): 0 the ground from x0 to x1 (3-D: its
 * grid, P's figure f), 1 the lines, 2 the centres, 3 the origin when it is a joint and the
 * pivots, 4 the named points, 5, 6, 7 the bodies' x, y, z axes (3-D). */
static void figure_data(FILE *g, const Figure *fig, const double *xy, double fx, double fy,
                        double x0, double x1, int part, const Projected *P, int f)
{
	if (part == 0 && P) {
		for (int k = 0; k < P->ngrid; k++)
			segment_data(g, P->grid + 4 * ((size_t)P->ngrid * (size_t)f + (size_t)k), fx, fy);
	} else if (part >= 5 && P) {
		for (int b = 0; b < fig->ntriad; b++)
			segment_data(g, P->triad + 12 * ((size_t)fig->ntriad * (size_t)f + (size_t)b) +
			             4 * (part - 5), fx, fy);
	} else if (part == 0 && !fig->walking)
		fprintf(g, "%.9g 0\n%.9g 0\n\n", x0, x1);
	else if (part == 0 && fabs(fig->tangent[0]) > 1e-12) {
		double slope = fig->tangent[1] / fig->tangent[0];
		fprintf(g, "%.9g %.9g\n%.9g %.9g\n\n", x0, fy + (x0 - fx) * slope, x1,
		        fy + (x1 - fx) * slope);
	}
	for (int l = 0; part == 1 && l < fig->nline; l++) {
		const double *a = node_at(fig, xy, fig->line[2 * l]), *e = xy + 2 * fig->line[2 * l + 1];
		fprintf(g, "%.9g %.9g\n%.9g %.9g\n\n", fx + a[0], off(a[1], fy), fx + e[0],
		        off(e[1], fy));
	}
	for (int k = fig->nnamed; part == 2 && k < fig->n; k++)
		fprintf(g, "%.9g %.9g\n", fx + xy[2 * k], off(xy[2 * k + 1], fy));
	if (part == 3 && fig->origin_joint)
		fprintf(g, "%.9g %.9g\n", fx, off(0, fy));
	for (int k = 0; part == 3 && k < fig->npivot; k++)
		fprintf(g, "%.9g %.9g\n", fx + fig->pivot[2 * k], off(fig->pivot[2 * k + 1], fy));
	for (int k = 0; part == 4 && k < fig->nnamed; k++)
		fprintf(g, "%.9g %.9g\n", fx + xy[2 * k], off(xy[2 * k + 1], fy));
}

static void figure_plot(FILE *g, const Figure *fig)
{
	fputs(fig->dim == 3 ? "plot '-' with lines lw 1 lc rgb '#b4b4b4' notitle, " :
	      "plot '-' with lines lw 3 lc rgb '#a0a0a0' notitle, ", g);
	fputs("'-' with lines lw 3 lc rgb '#2b4f81' notitle, "
	      "'-' with points pt 7 ps 1.4 lc rgb '#c0392b' notitle, "
	      "'-' with points pt 5 ps 1.1 lc rgb 'black' notitle", g);
	if (fig->nnamed)
		fputs(", '-' with points pt 13 ps 1.2 lc rgb '#1b7a1b' notitle", g);
	if (fig->ntriad)
		fputs(", '-' with lines lw 2 lc rgb '#d62728' notitle, "
		      "'-' with lines lw 2 lc rgb '#2ca02c' notitle, "
		      "'-' with lines lw 2 lc rgb '#1f77b4' notitle", g);
	fputc('\n', g);
}

/* The blocks of n figures, figure f's frame at (fx[f], fy[f]), its ground from centre[f] - half
 * to centre[f] + half (3-D: P's figures first, first + 1, ...; a block with nothing to draw
 * holds one NaN point). */
static void figures(FILE *g, const Figure *fig, const double *xy, const double *fx,
                    const double *fy, const double *centre, double half, int n,
                    const Projected *P, int first)
{
	size_t per = 2 * (size_t)fig->n;
	int parts[8], nparts = 0;
	for (int part = 0; part < 8; part++)
		if (part < 4 || (part == 4 && fig->nnamed) || (part > 4 && fig->ntriad))
			parts[nparts++] = part;
	for (int k = 0; k < nparts; k++) {
		int part = parts[k];
		long before = ftell(g);
		for (int f = 0; f < n; f++)
			figure_data(g, fig, xy + per * (size_t)f, fx[f], fy[f], centre[f] - half,
			            centre[f] + half, part, P, first + f);
		if (ftell(g) == before)
			fputs("NaN NaN\n", g);
		fputs("e\n", g);
	}
}

/* The strip's legend of the figure */
static void figure_rule(FILE *g, const Figure *fig)
{
	fputs(fig->nnamed ? "dots: centres of mass, diamonds: points; lines: between them at fixed "
	                    "distances" : "dots: centres of mass; lines: between bodies at fixed "
	                    "distances", g);
	if (fig->spoked)
		fputs(", two points of a body each to its centre, not to each other", g);
	fputs(fig->npivot ? " (squares: the origin and the ground's pivots as joints)" :
	      " (a square: the origin as a joint)", g);
	if (fig->dim == 3)
		fprintf(g, "; grey: the ground's grid (the plane through the origin with normal (%.3g, "
		        "%.3g, %.3g))%s", fig->normal[0], fig->normal[1], fig->normal[2],
		        fig->ntriad ? "; each body's axes x red, y green, z blue" : "");
	else
		fputs(fig->walking ? "; grey: the ground" : "; grey: y = 0", g);
}

int plot_strip(const PlotRun *pr, const PlotFrames *fr, const char *out, const char *target)
{
	const RtModel *m = pr->model;
	int n = fr->nsnap;
	Figure fig;
	Projected P3, *P = NULL;
	if (figure_of(pr, &fig))
		return -1;
	const double *xy = fr->snap_xy, *origin = fr->snap_origin;
	if (fig.dim == 3) {
		if (!fr->snap_R)
			fig.ntriad = 0;         /* frames sampled without the orientations */
		if (projected_of(pr, &fig, xy, origin, fr->snap_R, n, 0, &P3)) {
			figure_free(&fig);
			return -1;
		}
		P = &P3, xy = P3.xy, origin = P3.origin;
	}
	Box b = figure_box(&fig, xy, origin, n, 0, P);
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
	double *dx = alloc_doubles((size_t)n), *dy = alloc_doubles((size_t)n),
	       *centre = alloc_doubles((size_t)n);
	FILE *g = dx && dy && centre ? script_open(&sc, out, term) : NULL;
	if (!g) {
		free(dx);
		free(dy);
		free(centre);
		figure_free(&fig);
		if (P)
			projected_free(P);
		return -1;
	}
	fputs("unset key\nunset border\nunset xtics\nunset ytics\n", g);
	fprintf(g, "set lmargin at screen %.5f\nset rmargin at screen %.5f\n", (double)left / W,
	        (double)(left + pw) / W);
	fprintf(g, "set bmargin at screen %.5f\nset tmargin at screen %.5f\n", (double)bottom / H,
	        (double)(bottom + phh) / H);
	fprintf(g, "set xrange [%.9g:%.9g]\nset yrange [%.9g:%.9g]\n", -0.5 * gap,
	        ((double)n - 0.5) * gap, b.ylo, b.ylo + (double)phh / s);
	fprintf(g, "set title \"%s (%s): %d snapshots evenly over t = 0 .. %g s", m->name,
	        m->methods[pr->methods[0]].name, n, pr->t_end);
	if (fig.dim == 3)
		fprintf(g, ", view %s%s", plot_view_names[pr->view], pr->view == PLOT_VIEW_ISO ?
		        " (x to the lower left, y to the lower right, z up)" : "");
	fputs("\\n", g);
	figure_rule(g, &fig);
	fputs("\"\n", g);
	for (int f = 0; f < n; f++) {
		centre[f] = (double)f * gap;
		dx[f] = centre[f] - (b.xlo + b.xhi) / 2;
		dy[f] = origin[2 * f + 1];
		fprintf(g, "set label %d 't = %.4g s' at first %.9g, screen %.5f center\n", f + 1,
		        fr->snap_t[f], centre[f], (bottom - 18.0) / H);
	}
	figure_plot(g, &fig);
	figures(g, &fig, xy, dx, dy, centre, 0.45 * gap, n, P, 0);
	free(dx);
	free(dy);
	free(centre);
	figure_free(&fig);
	if (P)
		projected_free(P);
	return script_run(pr, &sc, "strip", target);
}

int plot_animate(const PlotRun *pr, const PlotFrames *fr, const char *out, const char *target)
{
	const RtModel *m = pr->model;
	int n = fr->nframes;
	Figure fig;
	Projected P3, *P = NULL;
	if (figure_of(pr, &fig))
		return -1;
	const double *fxy = fr->frame_xy, *forigin = fr->frame_origin;
	if (fig.dim == 3) {
		if (!fr->frame_R)
			fig.ntriad = 0;
		if (projected_of(pr, &fig, fxy, forigin, fr->frame_R, n, 1, &P3)) {
			figure_free(&fig);
			return -1;
		}
		P = &P3, fxy = P3.xy, forigin = P3.origin;
	}
	Box b = figure_box(&fig, fxy, forigin, n, 1, P);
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
		figure_free(&fig);
		if (P)
			projected_free(P);
		return -1;
	}
	fputs("unset key\nunset border\nunset xtics\nunset ytics\n", g);
	fprintf(g, "set lmargin at screen %.5f\nset rmargin at screen %.5f\n", (double)left / W,
	        (double)(left + pw) / W);
	fprintf(g, "set bmargin at screen %.5f\nset tmargin at screen %.5f\n", (double)bottom / H,
	        (double)(bottom + phh) / H);
	fprintf(g, "set xrange [%.9g:%.9g]\nset yrange [%.9g:%.9g]\n", b.xlo, b.xhi, b.ylo, b.yhi);
	for (int f = 0; f < n; f++) {
		const double *xy = fxy + 2 * (size_t)fig.n * (size_t)f, *o = forigin + 2 * f;
		if (fig.dim == 3)
			fprintf(g, "# frame %d\nset title '%s (%s, view %s)  t = %.2f s'\n", f + 1,
			        m->name, m->methods[pr->methods[0]].name, plot_view_names[pr->view],
			        (double)f * fr->frame_dt);
		else
			fprintf(g, "# frame %d\nset title '%s (%s)  t = %.2f s'\n", f + 1, m->name,
			        m->methods[pr->methods[0]].name, (double)f * fr->frame_dt);
		double centre = (b.xlo + b.xhi) / 2;
		figure_plot(g, &fig);
		figures(g, &fig, xy, &o[0], &o[1], &centre, w / 2, 1, P, f);
	}
	figure_free(&fig);
	if (P)
		projected_free(P);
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
