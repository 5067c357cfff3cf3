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
	mib=$("$B/eomgen" -d "$1" -o "$D/out" 2>&1 | awk '/after emit/ { print $(NF - 1) }')
	printf '%-24s %8.3f s   target < %2s s   %-4s   %7s MiB of expressions\n' "$(basename "$1")" \
		"$best" "$2" "$verdict" "$mib"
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

echo
echo "firmware loop (runtime/firmware/fw_step.c with the biped) for a Cortex-M4, -O2"
if command -v arm-none-eabi-gcc >/dev/null 2>&1; then
	M4="-mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16"
	for real in float double; do
		d=$D/fw_$real
		mkdir -p "$d"
		"$B/eomgen" --real $real models/biped.model -o "$d" >/dev/null
		(cd "$d" && arm-none-eabi-gcc -std=c99 -O2 $M4 -fstack-usage -I. -c "$OLDPWD/runtime/firmware/fw_step.c" biped_lagrange.c) || continue
		set -- $(arm-none-eabi-size "$d/fw_step.o" "$d/biped_lagrange.o" | awk 'NR > 1 { t += $1; dd += $2; b += $3 } END { print t, dd, b }')
		# the deepest call chain: fw_step -> accel -> the larger of mass and forces
		stack=$(awk -F'\t' '{ split($1, a, ":"); s[a[4]] = $2 }
			END { m = s["biped_lagrange_mass"]; f = s["biped_lagrange_forces"];
			      print s["fw_step"] + s["accel"] + (m > f ? m : f) }' "$d"/*.su)
		printf '  %-6s .text %5d  .data %d  .bss %d   worst stack %d bytes (fw_step + accel + forces)\n' \
			"$real" "$1" "$2" "$3" "$stack"
	done
else
	echo "  skipped: arm-none-eabi-gcc not installed (apt-get install gcc-arm-none-eabi libnewlib-arm-none-eabi)"
fi
