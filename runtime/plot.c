/*
 * plot.c: eomsim's pictures, drawn by gnuplot through a pipe.
 *
 * Requires: plot.h, gen/outset.h (escaped names in messages), gnuplot on PATH.
 * Produces: the plot (q, qd, T+V of every method) and the strip (stick figures), each a PNG
 *   written by gnuplot into a temporary of the caller's output set; errors on stderr as
 *   "eomsim: error: ...".
 */
#include "plot.h"
#include "outset.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

int plot_have_gnuplot(const char *what)
{
	if (system("command -v gnuplot >/dev/null 2>&1") == 0)
		return 1;
	fprintf(stderr, "eomsim: no %s: gnuplot is not installed (apt-get install gnuplot-nox)\n",
	        what);
	return 0;
}

/* A pipe to gnuplot (whose presence setup checked), or NULL when it cannot be run (said). */
static FILE *open_gnuplot(void)
{
	FILE *g = popen("gnuplot", "w");
	if (!g)
		fprintf(stderr, "eomsim: error: cannot run gnuplot: %s\n", strerror(errno));
	return g;
}

/* A picture's temporary, for gnuplot, quoted for a gnuplot string ('' for a quote; paths with
 * control characters were refused with the options). */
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

int plot_draw(const RtModel *m, const int *methods, int nmethods, const char *out,
              const char *const *csvs, const char *target)
{
	FILE *g = open_gnuplot();
	if (!g)
		return -1;
	fputs("set terminal png size 1000,1000\nset output ", g);
	gp_path(g, out);
	fputc('\n', g);
	fprintf(g, "set datafile separator ','\nset key outside right\nset grid\nset termoption noenhanced\n");
	fprintf(g, "set multiplot layout 3,1 title '%s: %s'\n", m->name,
	        nmethods == 2 ? "Lagrange (lines) and TMT (points)" : m->methods[methods[0]].name);
	for (int panel = 0; panel < 3; panel++) {
		fprintf(g, "set xlabel 't'\nset ylabel '%s'\nplot ",
		        panel == 0 ? "q" : panel == 1 ? "qdot" : "T + V");
		int first = 1;
		for (int k = 0; k < nmethods; k++) {
			const char *style = k == 0 ? "with lines lw 2" : "with points pt 7 ps 0.4";
			const char *mn = m->methods[methods[k]].name;
			if (panel == 2) {
				fputs(first ? "" : ", ", g);
				gp_path(g, csvs[k]);
				fprintf(g, " using 1:($%d+$%d) %s title 'T+V %s'", 2 * m->nq + 2, 2 * m->nq + 3,
				        style, mn);
				first = 0;
				continue;
			}
			for (int i = 0; i < m->nq; i++) {
				fputs(first ? "" : ", ", g);
				gp_path(g, csvs[k]);
				fprintf(g, " using 1:%d %s title '%s%s %s'", 2 + i + panel * m->nq, style,
				        m->q_names[i], panel ? "_dot" : "", mn);
				first = 0;
			}
		}
		fputc('\n', g);
	}
	fputs("unset multiplot\n", g);
	if (pclose(g) != 0) {
		char esc[1024];
		fprintf(stderr, "eomsim: error: gnuplot failed on %s\n",
		        outset_escape(esc, sizeof esc, target));
		return -1;
	}
	return 0;
}

/* Stick figures: a polyline from the origin through the bodies' centres of mass, one frame per
 * snapshot, side by side. */
int plot_strip(const RtModel *m, int method, const char *out, const double *xy,
               const double *times, int nframes, const char *target)
{
	int nb = m->nbodies;
	double lo = 0, hi = 0, ylo = 0, yhi = 0;
	for (int k = 0; k < nframes * nb; k++) {
		lo = fmin(lo, xy[2 * k]);
		hi = fmax(hi, xy[2 * k]);
		ylo = fmin(ylo, xy[2 * k + 1]);
		yhi = fmax(yhi, xy[2 * k + 1]);
	}
	double gap = (hi - lo) * 1.3 + 0.1 * (yhi - ylo) + 1e-9;
	FILE *g = open_gnuplot();
	if (!g)
		return -1;
	fputs("set terminal png size 1200,360\nset output ", g);
	gp_path(g, out);
	fputs("\nset termoption noenhanced\n", g);
	fprintf(g, "set size ratio -1\nunset key\nunset ytics\nunset xtics\n");
	fprintf(g, "set title '%s (%s): origin and centres of mass, %d snapshots'\n", m->name,
	        m->methods[method].name, nframes);
	for (int f = 0; f < nframes; f++)
		fprintf(g, "set label %d 't = %.3g' at %.17g,%.17g center\n", f + 1, times[f],
		        f * gap, ylo - 0.14 * (yhi - ylo + 1e-9));
	fprintf(g, "set yrange [%.17g:%.17g]\n", ylo - 0.25 * (yhi - ylo + 1e-9),
	        yhi + 0.1 * (yhi - ylo + 1e-9));
	fprintf(g, "plot '-' with linespoints lw 2 pt 7 ps 1.2\n");
	for (int f = 0; f < nframes; f++) {
		fprintf(g, "%.17g 0\n", f * gap);
		for (int b = 0; b < nb; b++)
			fprintf(g, "%.17g %.17g\n", f * gap + xy[2 * (f * nb + b)], xy[2 * (f * nb + b) + 1]);
		fputs("\n", g);
	}
	fputs("e\n", g);
	if (pclose(g) != 0) {
		char esc[1024];
		fprintf(stderr, "eomsim: error: gnuplot failed on %s\n",
		        outset_escape(esc, sizeof esc, target));
		return -1;
	}
	return 0;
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
