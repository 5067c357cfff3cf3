# The plot's energy of a walker: V from the world's frame, the impacts' work I and the balance T+V-E0-W-I in the plot's data (plot_data_row fed as eomsim feeds it, both methods, CVODE at rtol 1e-12): the rimless wheel on its closed-form gait loses 2 m g l sin(alpha0) sin(gamma) per step, its V offset is m g times its descent, the seed's biped on its gait at gamma = 0.03 loses M_total g L sin(gamma) per step (L the gait's step length), the balance of both and of an elastic bounce stays below 1e-8 over 10 steps or more, the bounce's impacts take nothing, and a model without events has the columns of old
# setup: sed -n '/^#!awk/,/^#!c/p' $CASE | sed '1d;$d' >$W/check.awk && sed -n '/^#!c/,$p' $CASE | sed 1d >$W/we.c
# setup: $CC $CFLAGS -Iruntime -Iruntime/eomsim -Igen -Igenerated $W/we.c runtime/eomsim/plot.c runtime/eomsim/gnuplot.c runtime/eomsim/load.c gen/outset.c $B/libeomrt.a $B/libeomgen.a $RT_LIBS -lm -ldl -pthread -o $W/we
# setup: $EOMSIM models/biped.model --set gamma=0.03 --gait --q0 -0.2,-0.2 --qd0 0.8,-0.6 --json $W/gait.json --quiet
# run: export XDG_CACHE_HOME=$(realpath $W)/cache; w=$(awk 'BEGIN { a = atan2(1, 1) / 2; c = cos(2 * a); s = sin(2 * a); printf "theta=%.17g theta_dot=%.17g", -a, c / s * sqrt(4 * 9.81 * sin(a) * sin(0.1)) }') && $W/we models/rimless.model $W/r.data 12 0.01 $w >$W/r.out && q=$(tr -d '\n ' <$W/gait.json | sed 's/.*"q":\[\([^,]*\),\([^]]*\)\].*/alpha=\1 beta=\2/') && qd=$(tr -d '\n ' <$W/gait.json | sed 's/.*"qd":\[\([^,]*\),\([^]]*\)\].*/alpha_dot=\1 beta_dot=\2/') && $W/we models/biped.model $W/b.data 12 0.01 gamma=0.03 $q $qd >$W/b.out && $W/we tests/models/bounce.model $W/e.data 10 0.01 a=0 e=1 px_dot=1.3 >$W/e.out && $W/we models/pendulum.model $W/p.data 2 0.01 >$W/p.out
#
# Where the numbers come from (none from the program):
# - The rimless wheel (models/rimless.model: a point-mass hub m = 1 on spokes l = 1, 2 alpha0 =
#   pi/4 apart, gamma = 0.1, g = 9.81).  The plastic impact keeps the angular momentum about the
#   new foot: m l^2 theta_dot+ = m l^2 cos(2 alpha0) theta_dot-, so T+ = cos^2(2 alpha0) T-.  On
#   the gait every step starts from the same state (theta = -alpha0, T+ the same), so the swing
#   gains T- - T+ from the potential: the hub goes from the stance foot's +alpha0 to the new
#   foot's -alpha0, one chord L = 2 l sin(alpha0) down the slope, that is L sin(gamma) lower:
#   T- - T+ = m g L sin(gamma) = 2 m g l sin(alpha0) sin(gamma).  With T+ = T- cos^2(2 alpha0)
#   this fixes T+ = (1/2) m l^2 omega*^2, omega* = cot(2 alpha0) sqrt(4 (g/l) sin(alpha0)
#   sin(gamma)) (the run's theta_dot), E0 = T+ + m g l cos(gamma - alpha0) (the hub at
#   theta = -alpha0 is at the height l cos(theta + gamma)).  Each event adds -m g L sin(gamma)
#   to the impacts' work I, and as much to the V offset: V is measured from the stance foot,
#   and the new one is L sin(gamma) below the old, so V(q+) of the hub (from the new foot) is
#   m g L sin(gamma) above V(q-) (from the old); the origin goes L (cos gamma, -sin gamma) down
#   the slope.  All to 1e-8 relative.
# - The seed's biped on its gait at gamma = 0.03 (m = 5, M = 10: M_total = 20, g = 9.81): the
#   state after each event repeats, the whole walker moved one step L down the slope, so T + V
#   of the world drops per step by M_total g L sin(gamma) (the centre of mass goes L sin(gamma)
#   lower, T is the same), which is what the impact takes: I after k events is -k M_total g L
#   sin(gamma).  L = 2 l sin(-alpha+) (l = 1), alpha+ the gait's stance angle just after the
#   event (its JSON's q[0]): at the heel strike both legs make the angle alpha- = -alpha+ with
#   the slope's normal, so the feet are 2 l sin(alpha-) apart.  To 1e-8 relative (the fixed
#   point holds to about 1e-10).
# - The balance (T+V-E0-W-I)/|E0|: 0 exactly (W = 0: no inputs, no damping), below 1e-8 at every
#   output time of the three walks, each of 10 steps or more.
# - The ball (tests/models/bounce.model) on level ground (a = 0; its normal (0, 2), of length 2)
#   with restitution 1: the normal velocity is reversed, the tangential kept, so T+ = T-: I stays
#   0 (to 1e-12 of E0) over more than 10 bounces (a drop of 1 m bounces every 2 sqrt(2/9.81) =
#   0.903 s), and its wraps (px - 2, at px = 1 rising) move no V (V = m g py).
# - The pendulum (no events): t and per method q, qd and three energy columns, 1 + 2 (2 + 3) = 11
#   columns, as before (tests/cli/plot_scripts_unchanged.t reads the same from the script).
# then: awk -v M=1 -v G=9.81 -v GAM=0.1 -v A=0.39269908169872414 -f $W/check.awk $W/r.out $W/r.data
# then: a=$(tr -d '\n ' <$W/gait.json | sed 's/.*"q":\[\([^,]*\),.*/\1/') && awk -v M=20 -v G=9.81 -v GAM=0.03 -v L=$(awk -v a=$a 'BEGIN { printf "%.17g", 2 * sin(-a) }') -f $W/check.awk $W/b.out $W/b.data
# then: awk -v ELASTIC=1 -f $W/check.awk $W/e.out $W/e.data
# then: [ "$(awk '{ print NF }' $W/p.data | sort -u)" = 11 ] && grep -q '^lagrange events 0 origin 0 0 v_offset 0 impacts 0 ' $W/p.out
#
# check.awk: FILE.out (per method: events, origin, V offset, I) then the data (t, per method q,
# qd, dE, W, balance, I: all over |E0|).  With A (the rimless wheel): the closed forms above;
# with L (the biped): I against M g L sin(GAM) per event; with ELASTIC: I 0.  NQ from the data.
#!awk
function abs(x) { return x < 0 ? -x : x }
function fail(what) { print FILENAME ": " what; bad = 1 }
FNR == 1 && NR == 1 { A = A + 0; L = L + 0 }
NR == FNR {
	m = $1; ev[m] = $3; ox[m] = $5; oy[m] = $6; voff[m] = $8; imp[m] = $10; e0 = $12; nm++
	if (ev[m] < 10) fail(m ": " ev[m] " events, not 10")
	next
}
FNR == 1 {
	if (A) { L = 2 * sin(A); w = cos(2 * A) / sin(2 * A) * sqrt(4 * G * sin(A) * sin(GAM)); E0 = 0.5 * M * w * w + M * G * cos(GAM - A) }
	dE = M * G * L * sin(GAM)
	if (A && abs(e0 - E0) > 1e-12 * E0) fail("E0 " e0 ", not " E0)
	for (m in ev) {
		k = ev[m]
		if (!ELASTIC && abs(imp[m] + k * dE) > 1e-8 * k * dE) fail(m ": I " imp[m] " after " k " events, not " -k * dE)
		if (A && abs(voff[m] + k * dE) > 1e-8 * k * dE) fail(m ": V offset " voff[m] ", not " -k * dE)
		if (A && (abs(ox[m] - k * L * cos(GAM)) > 1e-8 * k * L || abs(oy[m] + k * L * sin(GAM)) > 1e-8 * k * L)) fail(m ": origin " ox[m] " " oy[m])
		if (ELASTIC && abs(imp[m]) > 1e-12 * e0) fail(m ": I " imp[m] " in an elastic bounce")
	}
	nq = ((NF - 1) / nm - 4) / 2
}
{
	for (j = 0; j < nm; j++) {
		c = 1 + j * (2 * nq + 4)
		if (abs($(c + 2 * nq + 3)) > 1e-8) fail("t = " $1 ": balance " $(c + 2 * nq + 3))
		if (ELASTIC && abs($(c + 2 * nq + 4)) > 1e-12) fail("t = " $1 ": I " $(c + 2 * nq + 4))
		# I after k events, each -dE (the rows between events)
		if (!ELASTIC) {
			i = -$(c + 2 * nq + 4) * e0 / dE; k = int(i + 0.5)
			if (abs(i - k) > 1e-8 * (k + 1)) fail("t = " $1 ": I " i " dE")
		}
	}
	rows++
}
END { if (rows < 100) fail(rows " rows"); exit bad }
#!c
/* we MODEL DATA T_END EVERY [NAME=VALUE...]: both methods of the model file from its initial
 * state (NAME a parameter, a coordinate, or a coordinate's NAME_dot), through its events, to
 * T_END, the plot's data at every EVERY as eomsim feeds them (plot_data_row after every method
 * reached the time); on stdout per method "NAME events N origin X Y v_offset V impacts I e0 E0". */
#include "load.h"
#include "plot.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int set(const char *const *names, int n, const char *name, size_t len, double *v,
               double value)
{
	for (int i = 0; i < n; i++)
		if (strlen(names[i]) == len && !strncmp(names[i], name, len)) {
			v[i] = value;
			return 1;
		}
	return 0;
}

int main(int argc, char **argv)
{
	if (argc < 5)
		return 2;
	RtLoadOpts lo = {NULL, NULL, 0, 1};
	RtLoaded ld;
	char err[512];
	memset(&ld, 0, sizeof ld);
	if (rt_load(argv[1], &lo, &ld, err, sizeof err)) {
		fprintf(stderr, "we: %s\n", err);
		return 1;
	}
	const RtModel *m = ld.model;
	int nq = m->nq;
	double p[64], q0[32], qd0[32], u[33] = {0};
	if (m->np > 64 || nq > 32 || m->nu > 32)
		return 1;
	memcpy(p, m->p_defaults, sizeof *p * (size_t)m->np);
	memcpy(q0, m->q_init, sizeof *q0 * (size_t)nq);
	memset(qd0, 0, sizeof qd0);
	for (int i = 0; i < m->nu; i++)
		u[i] = m->u_defaults[i];
	for (int a = 5; a < argc; a++) {
		const char *eq = strchr(argv[a], '=');
		size_t len = eq ? (size_t)(eq - argv[a]) : 0;
		double v = eq ? strtod(eq + 1, NULL) : 0;
		if (!eq || !(set(m->p_names, m->np, argv[a], len, p, v) ||
		             set(m->q_names, nq, argv[a], len, q0, v) ||
		             (len > 4 && !strncmp(eq - 4, "_dot", 4) &&
		              set(m->q_names, nq, argv[a], len - 4, qd0, v)))) {
			fprintf(stderr, "we: %s: no such name\n", argv[a]);
			return 2;
		}
	}
	double t_end = atof(argv[3]), every = atof(argv[4]);
	RtOptions opt;
	memset(&opt, 0, sizeof opt);
	if (rt_have_cvode()) {
		opt.integrator = RT_CVODE;
		opt.rtol = 1e-12;
		opt.atol = 1e-12;
	} else {
		opt.integrator = RT_RK4;
		opt.step = 1e-4;
	}
	int methods[2] = {RT_LAGRANGE, RT_TMT};
	RtSim sims[2];
	memset(sims, 0, sizeof sims);
	FILE *f = fopen(argv[2], "w");
	if (!f)
		return 1;
	PlotRun pr = {m, methods, 2, p, u, q0, qd0, opt, t_end, 0, NULL};
	PlotData d;
	plot_data_start(&d, f);
	int bad = 0;
	for (int k = 0; k < 2 && !bad; k++)
		if ((bad = rt_sim_init(&sims[k], m, methods[k], p, u, q0, qd0, &opt)) != 0)
			fprintf(stderr, "we: %s\n", sims[k].error);
	long nout = lround(t_end / every);
	for (long i = 0; i <= nout && !bad; i++) {
		double t = i == nout ? t_end : (double)i * every;
		for (int k = 0; k < 2 && !bad && i > 0; k++) {
			RtHit hit;
			int r;
			while ((r = rt_sim_advance_events(&sims[k], t, &hit)) == 1)
				;
			if (r < 0) {
				fprintf(stderr, "we: %s\n", sims[k].error);
				bad = 1;
			}
		}
		if (!bad)
			plot_data_row(&d, &pr, t, sims);
	}
	for (int k = 0; k < 2 && !bad; k++)
		printf("%s events %ld origin %.17g %.17g v_offset %.17g impacts %.17g e0 %.17g\n",
		       m->methods[k].name, sims[k].stats.events, sims[k].origin[0], sims[k].origin[1],
		       sims[k].v_offset, sims[k].impact_work, d.e0[k]);
	for (int k = 0; k < 2; k++)
		rt_sim_free(&sims[k]);
	rt_unload(&ld);
	return fclose(f) || bad;
}
