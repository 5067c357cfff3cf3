#!/bin/sh
# bench.sh: generation time (both derivations, canonical form, cross-check, emission) against the
# targets, and the operation counts of the emitted code, per model.
set -u
B=${B:-build}
D=$B/bench
mkdir -p "$D/out"
now() { date +%s.%N; }

# time_gen MODEL TARGET_SECONDS: the best of three runs
time_gen() {
	best=
	for _ in 1 2 3; do
		t0=$(now)
		"$B/eomgen" "$1" -o "$D/out" || return 1
		t1=$(now)
		best=$(awk -v a="$t0" -v b="$t1" -v best="$best" \
			'BEGIN { t = b - a; if (best == "" || t < best) best = t; print best }')
	done
	verdict=$(awk -v t="$best" -v lim="$2" 'BEGIN { print (t < lim) ? "ok" : "SLOW" }')
	printf '%-28s %8.3f s   target < %s s   %s\n' "$(basename "$1")" "$best" "$2" "$verdict"
}

ops() { # the operation counts that the generated files state
	n=$(sed -n 's/^model \([A-Za-z_0-9]*\).*/\1/p' "$1" | head -n 1)
	for f in lagrange tmt; do
		awk -v f="${n}_$f" '/^\/\* (mass matrix|forces): / {
			sub(/^\/\* /, ""); sub(/ \*\/$/, ""); printf "  %-22s %s\n", f, $0 }' "$D/out/${n}_$f.c"
	done
}

echo "generation time (best of 3)"
sh tests/chain_model.sh 20 >"$D/chain20.model"
sh tests/chain_model.sh 50 >"$D/chain50.model"
for m in models/*.model; do time_gen "$m" 1; done
time_gen "$D/chain20.model" 1
time_gen "$D/chain50.model" 10
echo
echo "operations of the emitted code"
for m in models/*.model "$D/chain20.model" "$D/chain50.model"; do ops "$m"; done
