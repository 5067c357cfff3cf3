# Preparing walking: a model with events and a ground is drawn on its ground, each figure at its origin's world position: the biped's own descriptor, with its heel strike and its ground (the slope gamma set to 0.1 rad: the normal (sin 0.1, cos 0.1)), three frames whose origin steps 0.4 down the slope; in the strip and the animation the ground's slope is -tan 0.1 through each figure's origin (a square at y = -0.4 k sin 0.1), every figure the first one moved with its origin (in the animation by 0.4 k cos 0.1 in x too), and the strip says "grey: the ground"
# needs: gnuplot apt-get install gnuplot-nox
# setup: sed -n '/^#!awk/,/^#!c/p' $CASE | sed '$d' >$W/check.awk && sed -n '/^#!c/,$p' $CASE | sed 1d >$W/walk.c
# setup: $CC $CFLAGS -Iruntime -Iruntime/eomsim -Igen -Igenerated $W/walk.c runtime/eomsim/plot.c runtime/eomsim/gnuplot.c gen/outset.c $B/libeomrt.a $RT_LIBS -lm -o $W/walk
# run: $W/walk $W
# no-stderr: error
# then: awk -f $W/check.awk $W/walk.gp && grep -q '; grey: the ground"$' $W/walk.gp && [ "$(head -c 4 $W/s.png | tail -c 3)" = PNG ] && [ "$(head -c 6 $W/a.gif)" = GIF89a ]

The pictures' scripts: blocks 0 ground, 1 lines, 2 centres, 3 the origin; in the strip one plot of
three figures, in the animation three plots of one.
#!awk
function near(a, b) { return a - b < 1e-6 && b - a < 1e-6 }
function fail(what) { print what; bad = 1 }
/^# ---- the strip/ { sec = "s" }
/^# ---- the animation/ { sec = "a" }
/^plot / { blk = 0; on = 1; next }
!on { next }
/^e$/ { if (++blk == 4) on = 0; next }
/^$/ || /NaN/ { next }
blk == 0 { k = ng[sec]++; gx[sec, k] = $1; gy[sec, k] = $2 }
blk == 2 { k = nd[sec]++; dx[sec, k] = $1; dy[sec, k] = $2 }
blk == 3 { k = ns[sec]++; sx[sec, k] = $1; sy[sec, k] = $2 }
END {
	s = sin(0.1); c = cos(0.1)
	for (i = 0; i < 2; i++) {
		p = i ? "a" : "s"
		if (ng[p] != 6 || nd[p] != 9 || ns[p] != 3) fail(p ": " ng[p] " ground, " nd[p] " centres, " ns[p] " squares")
		for (f = 0; f < 3; f++) {
			k = 2 * f
			slope = (gy[p, k + 1] - gy[p, k]) / (gx[p, k + 1] - gx[p, k])
			if (!near(slope, -s / c)) fail(p ": the ground's slope " slope)
			if (!near(gy[p, k] + (sx[p, f] - gx[p, k]) * slope, sy[p, f])) fail(p ": the ground misses the origin in figure " f)
			if (!near(sy[p, f], -0.4 * f * s)) fail(p ": the origin of figure " f " at y = " sy[p, f])
			if (p == "a" && !near(sx[p, f] - sx[p, 0], 0.4 * f * c)) fail("a: the origin of frame " f " at x = " sx[p, f])
			for (b = 0; b < 3; b++)
				if (!near(dx[p, 3 * f + b] - sx[p, f], dx[p, b] - sx[p, 0]) || !near(dy[p, 3 * f + b] - sy[p, f], dy[p, b] - sy[p, 0]))
					fail(p ": body " b " of figure " f " not with its origin")
		}
	}
	exit bad
}
#!c
#include "plot.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

int main(int argc, char **argv)
{
	char path[3][1024];
	if (argc != 2)
		return 2;
	snprintf(path[0], sizeof path[0], "%s/walk.gp", argv[1]);
	snprintf(path[1], sizeof path[1], "%s/s.png", argv[1]);
	snprintf(path[2], sizeof path[2], "%s/a.gif", argv[1]);
	/* the shipped biped: three bodies, the toe and its centres as points, the heel strike */
	const RtModel *m = rt_find_model("biped");
	if (!m || m->nbodies != 3 || m->npoints != 4 || m->np != 5 || m->nevents < 1 || !m->ground ||
	    !m->methods[RT_LAGRANGE].events) {
		fprintf(stderr, "walk: the biped has no events, ground or toe\n");
		return 1;
	}
	double p[5], normal[2];
	memcpy(p, m->p_defaults, sizeof p);
	int gamma = -1;
	for (int i = 0; i < m->np; i++)
		if (!strcmp(m->p_names[i], "gamma"))
			gamma = i;
	if (gamma < 0)
		return 1;
	p[gamma] = 0.1;
	m->ground(p, normal);
	if (fabs(normal[0] - sin(0.1)) > 1e-15 || fabs(normal[1] - cos(0.1)) > 1e-15) {
		fprintf(stderr, "walk: the biped's ground at gamma = 0.1 has the normal (%g, %g)\n",
		        normal[0], normal[1]);
		return 1;
	}
	/* per frame (plot.h's PlotFrames): the named point (the toe), then the centres of mass */
	double qd0[2] = {0, 0}, t[3] = {0, 0.5, 1}, xy[3 * 8], origin[3 * 2], buf[8];
	int methods[1] = {RT_LAGRANGE};
	FILE *script = fopen(path[0], "w");
	if (!script)
		return 1;
	PlotRun pr;
	memset(&pr, 0, sizeof pr);
	pr.model = m;
	pr.methods = methods;
	pr.nmethods = 1;
	pr.p = p;
	pr.u = m->u_defaults;
	pr.q0 = m->q_init;
	pr.qd0 = qd0;
	pr.t_end = 1;
	pr.snapshots = 3;
	pr.script = script;
	for (int f = 0; f < 3; f++) {
		m->points(m->q_init, p, buf);
		memcpy(xy + 8 * f, buf, 2 * sizeof *buf);
		m->positions(m->q_init, p, xy + 8 * f + 2);
		origin[2 * f] = 0.4 * f * cos(0.1);
		origin[2 * f + 1] = -0.4 * f * sin(0.1);
	}
	PlotFrames fr = {3, 3, t, xy, xy, origin, origin, 0.5};
	int bad = plot_strip(&pr, &fr, path[1], "s.png") || plot_animate(&pr, &fr, path[2], "a.gif");
	return fclose(script) || bad;
}
