# Models of 70 and 200 coordinates with long names: every wrong --q0, --qd0 and --set gives the
# usage error with the whole list of names (once a 256-byte buffer: an overflow, a garbled list,
# a crash past 64 coordinates).  eomsim is built here with a registry of two synthetic models
# (M = diag(1 + p^2), F = -q) written by the script below, with $CFLAGS (the sanitizers under
# SANITIZE=1, LeakSanitizer on every exit).
# run: sed -n '/^#!/,$p' $CASE >$W/many.sh && sh $W/many.sh $W >$W/many.c && $CC $CFLAGS -O0 -DRT_NO_CVODE -Iruntime -Iruntime/eomsim -Igen runtime/*.c runtime/eomsim/*.c gen/outset.c $W/many.c $B/libeomgen.a -llapack -lm -ldl -pthread -o $W/eomsim && sh $W/many.sh $W check
#!/bin/sh
# many.sh DIR: the registry on stdout; many.sh DIR check: the cases, each a line on stderr
# when it fails, exit 1 if any did.
W=$1
names() { # n prefix suffix sep
	i=1; while [ "$i" -le "$1" ]; do [ "$i" = 1 ] || printf '%s' "$4"; printf '%s%d%s' "$2" "$i" "$3"; i=$((i + 1)); done
}
if [ "${2:-}" = check ]; then
	export ASAN_OPTIONS=detect_leaks=1
	bad=0
	expect() { # want args...
		want=$1; shift
		"$W/eomsim" "$@" >/dev/null 2>"$W/err"; st=$?
		if [ "$st" != 2 ] || [ "$(head -n 1 "$W/err")" != "$want" ] || [ "$(wc -l <"$W/err")" != 1 ]; then
			echo "eomsim $1 $2 $3: exit $st: $(head -c 300 "$W/err")" >&2; bad=1
		fi
	}
	for n in 70 200; do
		q=$(names $n coordinate_number_ "" ,)
		qd=$(names $n coordinate_number_ _dot ,)
		p=$(names $n mass_of_body_ "" " ")
		expect "eomsim: error: --q0: expected one value for each of $q" many$n --q0 1
		expect "eomsim: error: --q0: expected one value for each of $q" many$n --q0 "$(names $((n + 1)) "" "" ,)"
		expect "eomsim: error: --qd0: expected one value for each of $qd" many$n --qd0 1
		expect "eomsim: error: --qd0: expected one value for each of $qd" many$n --qd0 "$(names $((n - 1)) "" "" ,)"
		expect "eomsim: error: --set: no parameter or input 'x'; the model has: $p" many$n --set x=1
		expect "eomsim: error: --set: no parameter or input 'x'; the model has: $p" many$n --set mass_of_body_1=2,x=1
		expect "eomsim: error: --set: expected name=value, not 'mass_of_body_$n'" many$n --set mass_of_body_$n
		expect "eomsim: error: --set: 'y' is not a finite number (no digits)" many$n --set mass_of_body_$n=y
		expect "eomsim: error: --q0: 'x' is not a finite number (no digits)" many$n --q0 "$(names $((n - 1)) "" "" ,),x"
	done
	"$W/eomsim" many200 --integrator rk4 --t-end 0.1 --every 0.05 --q0 "$(names 200 "" "" ,)" >"$W/out" 2>&1 &&
		grep -q "final state (tmt): .*coordinate_number_200_dot = " "$W/out" || { echo "many200 did not run: $(tail -n 2 "$W/out")" >&2; bad=1; }
	exit $bad
fi
echo '#include "eom.h"'
for n in 70 200; do
	cat <<EOC
static const char *const q$n[] = {"$(names $n coordinate_number_ "" '", "')"};
static const char *const p$n[] = {"$(names $n mass_of_body_ "" '", "')"};
static const double zero$n[$n], one$n[$n] = {1};
static void mass$n(const double *q, const double *p, double *M)
{
	(void)q;
	for (int i = 0; i < $n; i++)
		for (int j = 0; j < $n; j++)
			M[i * $n + j] = i == j ? 1 + p[i] * p[i] : 0;
}
static void forces$n(const double *q, const double *qd, const double *p, const double *u, double *F)
{
	(void)qd, (void)p, (void)u;
	for (int i = 0; i < $n; i++)
		F[i] = -q[i];
}
static void energy$n(const double *q, const double *qd, const double *p, double *TV)
{
	TV[0] = TV[1] = 0;
	for (int i = 0; i < $n; i++)
		TV[0] += (1 + p[i] * p[i]) * qd[i] * qd[i] / 2, TV[1] += q[i] * q[i] / 2;
}
static void positions$n(const double *q, const double *p, double *xy)
{
	(void)p;
	for (int i = 0; i < $n; i++)
		xy[2 * i] = q[i], xy[2 * i + 1] = 0;
}
static const RtModel many$n = {"many$n", $n, $n, 0, q$n, p$n, (void *)0, zero$n, one$n, zero$n,
	{{"lagrange", mass$n, forces$n}, {"tmt", mass$n, forces$n}}, energy$n, $n, q$n, positions$n};
EOC
done
echo 'const RtModel *const rt_models[] = {&many70, &many200, (void *)0};'
