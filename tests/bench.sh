#!/bin/sh
# bench.sh: generation time (both derivations, canonical form, cross-check, emission) against the
# targets, the operation counts of the emitted code per model; the emitted code at run time (ns
# per call of dynamics, mass + forces and accel of both method files for the biped, 10-, 20- and
# 50-link chains, and 20- and 50-link chains of identical links) against SymPy's KanesMethod +
# cse for the same chains (tests/bench/sympy_peer.py, when python3 with SymPy is installed; its
# files are kept in build/bench/peer and reused), the forces' growth from 20 to 50 links, sin/cos calls,
# operators and cc -O2 compile time per file; the method file of 80 independent point masses
# (its size and compile time: structural zeros) and the generation of a 100-link chain (time,
# peak memory, the sizes per phase); the cc -O2 time of chains' files against n and eomsim's
# first run of the 50-link chain (cold cache); a spatial chain of rods on universal joints
# against SymPy (generation time, memory, operators, ns per call) and the three ways of writing
# one orientation; the Whipple bicycle (generation, operators, compile time, ns per right-hand
# side, against SymPy's and PyDy's published figures); and the firmware loop's size on a Cortex-M4.
# Times are thread CPU time, so that other work on the machine counts little; nothing else
# depends on them.  BENCH_SYMPY_MAX: seconds SymPy may take for one chain (default 600).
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
	mib=$("$B/eomgen" -d "$1" -o "$D/out" 2>&1 | awk '$2 == "after" && $3 == "emit" && $4 ~ /^[0-9]+$/ { print $(NF - 1) }')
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
echo "structural zeros: 80 independent point masses (tests/masses_model.sh 80: M diagonal)"
sh tests/masses_model.sh 80 >"$D/masses80.model"
mkdir -p "$D/masses"
if "$B/eomgen" "$D/masses80.model" -o "$D/masses"; then
	bytes=$(wc -c <"$D/masses/masses80_lagrange.c" | tr -d ' ')
	/usr/bin/time -f '%U %S' -o "$D/masses/time" cc -O2 -c "$D/masses/masses80_lagrange.c" \
		-o "$D/masses/m.o" 2>/dev/null
	ct=$(awk '{ printf "%.2f", $1 + $2 }' "$D/masses/time")
	awk -v b="$bytes" -v ct="$ct" 'BEGIN {
		printf "  masses80_lagrange.c %7.1f KB   target < 100 KB   %-4s   cc -O2 %6.2f s CPU   target < 10 s   %s\n",
			b / 1000, b < 100000 ? "ok" : "BIG", ct, ct < 10 ? "ok" : "SLOW" }'
fi

echo
echo "a 100-link chain, Jacobians included (tests/chain_model.sh 100; one run: wall time, peak RSS)"
sh tests/chain_model.sh 100 >"$D/chain100.model"
mkdir -p "$D/chain100"
if /usr/bin/time -f '%e %U %S %M' -o "$D/chain100/time" "$B/eomgen" -d --time-limit 600 \
	"$D/chain100.model" -o "$D/chain100" 2>"$D/chain100/phases"; then
	awk '{ printf "  chain100 generation %7.2f s wall (%.2f s CPU)   target < 2 s   %-4s   peak %5.0f MB   target < 300 MB   %s\n",
		$1, $2 + $3, $1 < 2 ? "ok" : "SLOW", $4 / 1024, $4 / 1024 < 300 ? "ok" : "BIG" }' "$D/chain100/time"
	grep 'after' "$D/chain100/phases" | sed 's/^eomgen: /    /'
	big=$(awk '/^(void|int|static void|static int) / { b = 0 } { b += length($0) + 1 }
		/^}/ { if (b > m) m = b } END { print m }' "$D/chain100"/*.c)
	echo "    largest function of its files: $big bytes of C (split past 4096; limit 1048576)"
else
	echo "  chain100: $(grep -v after "$D/chain100/phases" | head -n 1)"
fi

echo
echo "compile time against n: chains of n links (cc -O2 CPU seconds per file; functions split into"
echo "pieces past 4 KB of C; the 50-link chain's method file took 113 s in pieces of 256 KB)"
printf '  %-8s %9s %9s %9s %9s\n' chain lagrange tmt model total
mkdir -p "$D/ct"
for n in 10 20 30 50; do
	sh tests/chain_model.sh "$n" >"$D/ct/chain$n.model"
	"$B/eomgen" "$D/ct/chain$n.model" -o "$D/ct" || continue
	row=""
	for f in lagrange tmt model; do
		/usr/bin/time -f '%U %S' -o "$D/ct/time" cc -O2 -c "$D/ct/chain${n}_$f.c" \
			-o "$D/ct/$f.o" 2>/dev/null
		row="$row $(awk '{ printf "%.2f", $1 + $2 }' "$D/ct/time")"
	done
	echo "$n$row" | awk '{ t = $2 + $3 + $4; printf "  %-8s %9.2f %9.2f %9.2f %9.2f", "chain" $1, $2, $3, $4, t
		if ($1 == 50) printf "   method file target < 20 s   %s", $2 < 20 ? "ok" : "SLOW"
		printf "\n" }'
done
echo "  (time grows about as n^2 here: the files' C grows so, from M's n^2 cells and the"
echo "  Jacobians' 2 n^2)"
if [ -x "$B/eomsim" ]; then
	cache=$(mktemp -d)
	if XDG_CACHE_HOME=$cache /usr/bin/time -f '%e %U %S' -o "$D/ct/sim.time" "$B/eomsim" \
		"$D/ct/chain50.model" --t-end 1 --quiet >"$D/ct/sim.log" 2>&1; then
		awk '{ printf "  eomsim chain50.model --t-end 1, cold cache: %6.1f s wall (%.1f s CPU, generation and cc included)   target < 30 s   %s\n",
			$1, $2 + $3, $1 < 30 ? "ok" : "SLOW" }' "$D/ct/sim.time"
	else
		echo "  eomsim chain50.model --t-end 1: $(head -n 1 "$D/ct/sim.log")"
	fi
	rm -rf "$cache"
fi

echo
echo "operations of the emitted code"
for m in models/*.model "$D/chain20.model" "$D/chain50.model"; do ops "$m"; done

echo
echo "emitted code at run time (gcc -O2; ns per call; SymPy: KanesMethod + cse + ccode, sym dyn = its"
echo "mass and forcing through one cse, sym m+f = each through its own, sym acc = the latter then a plain"
echo "loop L D L' solve; calls: sin and cos in the text; ops: + - * / in the text (pow(x, N): N - 1) of dynamics and of"
echo "SymPy's one cse; compile: cc -O2 CPU"
echo "seconds of the whole file, measured when it last changed); chainN: a length and a mass per link,"
echo "ichainN: one l and one m for all (tests/chain_model.sh N same); each method's file"
S=$D/speed
mkdir -p "$S" "$D/peer"
if python3 -c 'import sympy' 2>/dev/null; then peer=1; else
	peer=0; echo "  SymPy columns skipped: python3 with sympy not installed"; fi
cpu() { # command...: its user + system CPU seconds
	/usr/bin/time -f '%U %S' -o "$S/time" "$@" >/dev/null 2>&1 || { echo fail; return; }
	awk '{ printf "%.2f", $1 + $2 }' "$S/time"
}
fn_text() { # file function: the function's text
	awk -v f="_$2(" -v g="_$2_part" '(index($0, f) || index($0, g)) && /^(static )?(void|int) / {
		on = 1 } on && /^}/ { on = 0 } on' "$1"
}
# timed BIN MODEL HEADER OURS.o [PEER.o]: harness.c's line, linked twice when there is a peer, its
# object before ours and after: where code falls in memory moves a function's time by up to a half,
# so each time is the better of the two layouts (the difference the larger)
timed() {
	set -- "$1" "$2" "$(echo "$2" | tr 'a-z' 'A-Z')" "$3" "$4" "${5:-}"
	if [ -z "$6" ]; then
		cc -O2 -DMODEL="$2" -DMODEL_UPPER="$3" -include "$4" tests/bench/harness.c "$5" -lm -o "$1" &&
			"$1"
		return
	fi
	cc -O2 -DMODEL="$2" -DMODEL_UPPER="$3" -DPEER -include "$4" tests/bench/harness.c "$5" "$6" -lm -o "$1" &&
		cc -O2 -DMODEL="$2" -DMODEL_UPPER="$3" -DPEER -include "$4" tests/bench/harness.c "$6" "$5" -lm -o "$1.b" &&
		{ "$1"; "$1.b"; } | awk 'NR == 1 { for (i = 1; i <= NF; i++) v[i] = $i; next }
			{ for (i = 1; i <= NF; i++) v[i] = (i == 6) ? (($i > v[i]) ? $i : v[i]) : (($i < v[i]) ? $i : v[i]) }
			END { print v[1], v[2], v[3], v[4], v[5], v[6], v[7] }'
}
calls() { grep -oE '(^|[^a-z_])(sin|cos)\(' | wc -l | tr -d ' '; }
# the + - * / of a function's statements, and pow(X, N) as the N - 1 multiplications it is
# (SymPy prints x^2 as pow(x, 2), which compilers make x*x; eomgen prints x*x)
opers() {
	grep -E '^	' | sed 's/^[^=]*=//' | awk '{ s = $0; n += gsub(/[-+*\/]/, "", s); t = $0
		while (match(t, /pow\([^,()]*, [0-9]+\)/)) {
			e = substr(t, RSTART, RLENGTH); sub(/.*, /, "", e); sub(/\)/, "", e)
			n += e - 1; t = substr(t, RSTART + RLENGTH) } } END { print n + 0 }'
}
fops() { # file: the + - * / and calls of its forces, as its comment states them
	sed -n 's|^/\* forces: \([0-9]*\) additions, \([0-9]*\) multiplications, \([0-9]*\) divisions, \([0-9]*\) function calls \*/$|\1 \2 \3 \4|p' "$1" |
		awk '{ print $1 + $2 + $3 + $4 }'
}
printf '  %-8s %-8s %9s %9s %9s %9s %9s %9s   %-17s %-13s %-11s %s\n' model file dynamics "mass+frc" accel \
	"sym dyn" "sym m+f" "sym acc" "calls dyn/m+f/sym" "ops dyn/sym" "compile/sym" verdict
for m in models/biped.model 10 20 50 i20 i50; do
	case $m in
	*.model) n=$(basename "$m" .model); f=$m ;;
	i*) n=ichain${m#i}; f=$S/$n.model; sh tests/chain_model.sh "${m#i}" same >"$f" ;;
	*) n=chain$m; f=$S/$n.model; sh tests/chain_model.sh "$m" >"$f" ;;
	esac
	N=$(echo "$n" | tr 'a-z' 'A-Z')
	"$B/eomgen" "$f" -o "$S" || continue
	pc=$D/peer/$n.c
	have=0
	if [ $peer = 1 ] && [ "$n" != biped ]; then
		if [ ! -s "$pc" ] || [ "$pc" -ot tests/bench/sympy_peer.py ]; then
			timeout "${BENCH_SYMPY_MAX:-600}" python3 tests/bench/sympy_peer.py "${m}" "$pc.tmp" >"$S/sympy.log" 2>&1 &&
				mv "$pc.tmp" "$pc" || { rm -f "$pc" "$pc.tmp"; echo "  $n: SymPy did not finish in ${BENCH_SYMPY_MAX:-600} s"; }
		fi
		[ -s "$pc" ] && have=1
	fi
	pt=-; pcalls=-; pops=-
	if [ $have = 1 ]; then
		pt=$(cat "$pc.ct" 2>/dev/null)
		[ -n "$pt" ] && [ ! "$pc.ct" -ot "$pc" ] || { pt=$(cpu cc -O2 -c "$pc" -o "$S/$n.peer.o"); echo "$pt" >"$pc.ct"; }
		[ -s "$S/$n.peer.o" ] && [ ! "$S/$n.peer.o" -ot "$pc" ] || cc -O2 -c "$pc" -o "$S/$n.peer.o"
		pcalls=$(calls <"$pc")
		pops=$(awk '/^void peer_dynamics\(.*\)$/ { on = 1 } on' "$pc" | opers)
	fi
	for meth in lagrange tmt; do
		M=$(echo "$meth" | tr 'a-z' 'A-Z')
		c=$S/${n}_$meth.c
		# the harness calls NAME_lagrange_...: the TMT file's functions renamed to those
		sed "s/${n}_${meth}_/${n}_lagrange_/g; s/${N}_${M}_/${N}_LAGRANGE_/g" "$c" >"$S/h_$meth.c"
		sed "s/${n}_${meth}_/${n}_lagrange_/g; s/${N}_${M}_/${N}_LAGRANGE_/g" "$S/${n}_$meth.h" >"$S/h_$meth.h"
		# the object of an unchanged file is kept, with its compile time (chain50: 15 s)
		o=$S/${n}_$meth.o
		sum=$(md5sum <"$S/h_$meth.c")
		if [ -s "$o" ] && [ -s "$o.ct" ] && [ "$(cat "$o.sum" 2>/dev/null)" = "$sum" ]; then
			ct=$(cat "$o.ct")
		else
			ct=$(cpu cc -O2 -include "$S/h_$meth.h" -c "$S/h_$meth.c" -o "$o")
			rm -f "$o.sum"
			[ "$ct" = fail ] || { echo "$sum" >"$o.sum"; echo "$ct" >"$o.ct"; }
		fi
		if [ $have = 1 ]; then
			set -- $(timed "$S/h_$n" "$n" "$S/h_$meth.h" "$o" "$S/$n.peer.o") || continue
		else
			set -- $(timed "$S/h_$n" "$n" "$S/h_$meth.h" "$o") || continue
		fi
		dc=$(fn_text "$c" dynamics | calls)
		mc=$(( $(fn_text "$c" mass | calls) + $(fn_text "$c" forces | calls) ))
		dops=$(fn_text "$c" dynamics | opers)
		verdict=$(awk -v d="$1" -v mf="$2" -v a="$3" -v pm="$4" -v pa="$5" -v pd="$7" -v ct="$ct" -v pt="$pt" \
			-v n="$n" -v calls="$dc" 'BEGIN {
			v = ""
			if (n == "chain20" && calls > 40) v = v " calls>40"
			if (n == "biped" && calls > 4) v = v " calls>4"
			if (n ~ /^chain50/ && a >= 8000) v = v " accel>=8us"
			if (pm != "-") {
				if (n ~ /^ichain/) {
					# identical links: against the one cse over M and F
					if (pd / d < 1.5) v = v " dyn<1.5x"
					if (mf > pd) v = v " m+f>sympy"
				} else {
					if (pm / d < 1.5) v = v " dyn<1.5x"
					if (mf > pm) v = v " m+f>sympy"
				}
				if (pa / a < 1.5) v = v " accel<1.5x"
				if (n ~ /chain50/ && ct >= pt) v = v " compile"
				printf "%.1fx/%.1fx/%.1fx%s", (n ~ /^ichain/ ? pd : pm) / d, (n ~ /^ichain/ ? pd : pm) / mf,
					pa / a, v == "" ? " ok" : v
			} else {
				if (n ~ /chain50/ && ct >= 5) v = v " compile>=5s"
				printf "%s", v == "" ? "ok" : v
			}
		}')
		printf '  %-8s %-8s %9s %9s %9s %9s %9s %9s   %-17s %-13s %-11s %s\n' "$n" "$meth" "$1" "$2" "$3" \
			"${7:--}" "$4" "$5" "$dc/$mc/$pcalls" "$dops/$pops" "$ct/$pt" "$verdict"
		[ "$6" = - ] || awk -v d="$6" 'BEGIN { if (d > 1e-9) print "  (the peer differs from eomgen by " d ")" }'
		[ "$n" = biped ] && break   # its two files are one text
	done
done
echo "  verdict: SymPy's mass+forcing (ichainN: SymPy's dynamics, one cse) over dynamics, over"
echo "  mass+forces, SymPy's accel over accel; targets: 1.5x, 1x, 1.5x, chain50 accel under 8 us"
for meth in lagrange tmt; do
	a=$(fops "$S/chain20_$meth.c"); b=$(fops "$S/chain50_$meth.c")
	awk -v m="$meth" -v a="$a" -v b="$b" 'BEGIN { if (a > 0) printf "  forces of chain50 over chain20, %-8s %6d / %5d operations = %.1f   target at most 3   %s\n",
		m, b, a, b / a, b / a <= 3 ? "ok" : "GROWS" }'
done

echo
echo "spatial chain of n rods on universal joints, about x then the rotated y (tests/spatial_chain_model.sh n,"
echo "2n coordinates): eomgen's CPU seconds and peak memory for the whole generation (limits:"
echo "BENCH_SPATIAL_LIMIT s, default 60, and 2048 MiB; after a failure the larger n are not tried),"
echo "SymPy's KanesMethod with frames chained by orient_axis + cse + ccode (CPU seconds; n in"
echo "BENCH_SPATIAL_SYMPY, default 2 3 4 5; its files kept in build/bench/peer), and the operators"
echo "(+ - * / in the text, pow(x, N) as N - 1) of eomgen's dynamics (Lagrange's file / TMT's) and of SymPy's mass + forcing;"
echo "from 3 rods on (6 moving rotations, more than four) eomgen takes the structured form (--form auto)"
P3=$D/spatial
mkdir -p "$P3"
printf '  %-3s %4s %9s %9s %9s %9s   %s\n' n nq "eomgen s" "MiB" "SymPy s" "x faster" "ops lagrange/tmt/SymPy"
fail3=
for k in 2 3 4 5 6 7 8 9 10; do
	f=$P3/schain$k.model
	sh tests/spatial_chain_model.sh "$k" >"$f"
	c=$P3/schain${k}_lagrange.c
	if [ -n "$fail3" ]; then
		gt=-; mem=-; rm -f "$c"
	elif /usr/bin/time -f '%U %S %M' -o "$P3/time" "$B/eomgen" --time-limit "${BENCH_SPATIAL_LIMIT:-60}" \
		--max-memory 2048 "$f" -o "$P3" >"$P3/gen.log" 2>&1; then
		gt=$(awk '{ printf "%.2f", $1 + $2 }' "$P3/time")
		mem=$(awk '{ printf "%.0f", $3 / 1024 }' "$P3/time")
	else
		gt=fail; mem=-; rm -f "$c"
		fail3="$k: $(grep -m 1 error "$P3/gen.log")"
	fi
	pc=$D/peer/schain$k.c
	pt=-
	if [ $peer = 1 ] && echo " ${BENCH_SPATIAL_SYMPY:-2 3 4 5} " | grep -q " $k "; then
		if [ ! -s "$pc" ] || [ ! -s "$pc.time" ] || [ "$pc" -ot tests/bench/sympy_peer.py ]; then
			rm -f "$pc.time"
			timeout "${BENCH_SYMPY_MAX:-600}" python3 tests/bench/sympy_peer.py "s$k" "$pc.tmp" >"$P3/sympy.log" 2>&1 &&
				mv "$pc.tmp" "$pc" && sed -n 's/.* s wall, \([0-9.]*\) s CPU$/\1/p' "$P3/sympy.log" >"$pc.time" ||
				{ rm -f "$pc" "$pc.tmp"; echo "  schain$k: SymPy did not finish in ${BENCH_SYMPY_MAX:-600} s"; }
		fi
		[ -s "$pc.time" ] && pt=$(cat "$pc.time")
	fi
	ours=-; theirs=-
	[ -s "$c" ] && ours=$(fn_text "$c" dynamics | opers)/$(fn_text "$P3/schain${k}_tmt.c" dynamics | opers)
	# mass + forcing: the peer's file up to its third function, M and F through one cse
	[ "$pt" != - ] && [ -s "$pc" ] && theirs=$(awk '/^void peer_dynamics\(.*\)$/ { exit } { print }' "$pc" | opers)
	x=$(awk -v a="$gt" -v b="$pt" 'BEGIN { if (a + 0 > 0 && b + 0 > 0) printf "%.0f", b / a; else print "-" }')
	printf '  %-3s %4s %9s %9s %9s %9s   %s/%s\n' "$k" $((2 * k)) "$gt" "$mem" "$pt" "$x" "$ours" "$theirs"
done
[ -n "$fail3" ] && echo "  eomgen failed at n = $fail3"
echo "  targets: n = 5 at least 50x faster than SymPy, n = 10 under 2 s, fewer operations than SymPy"
echo "  ns per call (harness.c): eomgen's dynamics by each method's file, SymPy's mass + forcing, the"
echo "  ratio, SymPy's mass and forcing through one cse, and the largest relative difference"
for k in 2 3 4 5; do
	n=schain$k
	pc=$D/peer/$n.c
	for meth in lagrange tmt; do
		c=$P3/${n}_$meth.c
		if [ ! -s "$c" ] || [ ! -s "$pc" ]; then
			echo "  $n: skipped ($( [ -s "$c" ] || printf 'eomgen did not generate it' ; [ -s "$c" ] && printf 'no SymPy file'))"
			break
		fi
		N=$(echo "$n" | tr 'a-z' 'A-Z')
		# the harness calls NAME_lagrange_...: the TMT file's functions renamed to those
		M=$(echo "$meth" | tr 'a-z' 'A-Z')
		sed "s/${n}_${meth}_/${n}_lagrange_/g; s/${N}_${M}_/${N}_LAGRANGE_/g" "$c" >"$P3/h_$meth.c"
		sed "s/${n}_${meth}_/${n}_lagrange_/g; s/${N}_${M}_/${N}_LAGRANGE_/g" "$P3/${n}_$meth.h" >"$P3/h_$meth.h"
		cc -O2 -include "$P3/h_$meth.h" -c "$P3/h_$meth.c" -o "$P3/$n.o" && cc -O2 -c "$pc" -o "$P3/$n.peer.o" &&
			set -- $(timed "$P3/h_$n" "$n" "$P3/h_$meth.h" "$P3/$n.o" "$P3/$n.peer.o") || continue
		awk -v n="$n" -v meth="$meth" -v d="$1" -v pm="$4" -v diff="$6" -v pd="$7" 'BEGIN {
			v = (pm / d >= 1.5) ? "ok" : "target 1.5x"
			printf "  %-8s %-8s dynamics %7s ns   SymPy %7s ns   %.2fx %-11s (one cse: %s ns, %.2fx)   difference %s\n",
				n, meth, d, pm, pm / d, v, pd, pd / d, diff }'
	done
done
echo "  one orientation written three ways (tests/models/ways_*.model): the operations of M and F"
w3=
for w in product chain axis; do
	"$B/eomgen" "tests/models/ways_$w.model" -o "$P3" >/dev/null 2>&1 || { echo "  ways_$w: failed"; continue; }
	o=$(awk '/^\/\* (mass matrix|forces): / { sub(/^\/\* /, ""); sub(/ \*\/$/, ""); printf "%s%s", s, $0; s = "; " }' "$P3/ways_${w}_lagrange.c")
	printf '  %-13s %s\n' "ways_$w" "$o"
	w3="$w3$o
"
done
[ "$(printf '%s' "$w3" | sort -u | wc -l)" = 1 ] && echo "  the three are equal: ok" || echo "  the three DIFFER"
echo
echo "the Whipple bicycle (models/bicycle.model: 9 coordinates, 2 constraints on positions and 4 on"
echo "velocities; the structured form): eomgen's whole generation (CPU s, peak MiB; target under"
echo "0.5 s; SymPy's: 530 s in its test, sympy#15547, 3.5 s at its best, symbrim#104), the operators"
echo "of each method's dynamics after CSE (target at most 2000, for the TMT file, the faster; SymPy's best: 2198, symbrim#104), cc"
echo "-O2 of each method's file (CPU s; target under 5 s) and the right-hand side with the constraints"
echo "solved, rt_rhs at the initial state (tests/bench/rhs_ns.c; PyDy's Cython: 8.34 us, pydy#122)"
P4=$D/bicycle
mkdir -p "$P4"
if /usr/bin/time -f '%U %S %M' -o "$P4/time" "$B/eomgen" models/bicycle.model -o "$P4" >"$P4/gen.log" 2>&1; then
	awk '{ v = ($1 + $2 < 0.5) ? "ok" : "target 0.5 s"; printf "  generation %.2f s CPU, %.0f MiB   %s\n", $1 + $2, $3 / 1024, v }' "$P4/time"
	for meth in lagrange tmt; do
		ops=$(fn_text "$P4/bicycle_$meth.c" dynamics | opers)
		/usr/bin/time -f '%U %S' -o "$P4/cc.time" cc -O2 -c "$P4/bicycle_$meth.c" -o "$P4/$meth.o" || continue
		# the target is the bicycle's, met by its faster file: the other is shown beside it
		awk -v m="$meth" -v ops="$ops" '{ c = $1 + $2; printf "  %-8s dynamics %5d operators (%s)   cc -O2 %.2f s (%s)\n", m, ops,
			m == "tmt" ? (ops <= 2000 ? "ok" : "target 2000") : "beside it", c, c < 5 ? "ok" : "target 5 s" }' "$P4/cc.time"
	done
else
	echo "  generation failed: $(head -n 1 "$P4/gen.log")"
fi
# shellcheck disable=SC2086
if cc -O2 -Iruntime tests/bench/rhs_ns.c "$B/libeomrt.a" ${RT_LIBS:--lsundials_cvode -llapack} -lm -ldl -o "$P4/rhs_ns" 2>"$P4/rhs.log"; then
	"$P4/rhs_ns" bicycle | awk '/^difference/ { d = $2; next } { printf "  rhs %-8s %6d ns per call\n", $1, $2 } END { printf "  the methods differ by %s\n", d }'
else
	echo "  rhs: skipped ($(head -n 1 "$P4/rhs.log"))"
fi

echo
echo "CVODE with and without the analytic Jacobian (eomsim --jacobian analytic|fd, lagrange;"
echo "chains 10 s from 0.5 rad at rtol 1e-10, atol 1e-12; the stiff spring pendulum (k = 1e6) 100 s at"
echo "rtol 1e-6, atol 1e-8;"
echo "rhs: CVODE's own plus those of its difference quotients; time: user CPU of the whole run;"
echo "the model's first run compiles it into eomsim's cache (the 50-link chain: about 50 s of cc -O2"
echo "CPU), later runs of the bench load it from there)"
printf '  %-14s %-5s %-9s %8s %6s %9s %8s\n' model lmm jacobian steps jacs rhs "time s"
for f in "$D/chain20.model" "$D/chain50.model" tests/models/stiff_spring.model; do
	n=$(basename "$f" .model)
	nq=$(sed -n 's/^coordinates //p' "$f" | wc -w)
	# the chains from every link at 0.5 rad; the stiff model from its own state, for 100 s
	tol="--rtol 1e-10 --atol 1e-12 --t-end 10 --q0 $(awk -v n="$nq" 'BEGIN { for (i = 1; i <= n; i++) printf "%s0.5", (i > 1 ? "," : "") }')"
	[ "$n" = stiff_spring ] && tol="--rtol 1e-6 --atol 1e-8 --t-end 100"
	# compiled into the cache, or loaded from it
	if ! /usr/bin/time -f '%e %U %S' -o "$D/jac.time" "$B/eomsim" "$f" --t-end 0.01 --quiet >"$D/jac.log" 2>&1; then
		printf '  %-14s skipped: %s\n' "$n" "$(head -n 1 "$D/jac.log")"
		continue
	fi
	awk -v n="$n" '{ if ($2 + $3 > 1) printf "  %-14s compiled into the cache: %.0f s wall, %.0f s CPU\n", n, $1, $2 + $3 }' "$D/jac.time"
	for lmm in adams bdf; do
		for jac in analytic fd; do
			# shellcheck disable=SC2086
			/usr/bin/time -f '%U' -o "$D/jac.time" "$B/eomsim" "$f" --method lagrange \
				--lmm $lmm --jacobian $jac $tol >"$D/jac.out" 2>&1 || { echo "  $n $lmm $jac failed"; continue; }
			awk -v n="$n" -v l="$lmm" -v j="$jac" -v t="$(cat "$D/jac.time")" '/^CVODE statistics/ {
				steps = $4; rhs = $6; jacs = $9; lin = 0
				if (match($0, /\(([0-9]+) rhs for them\)/)) { s = substr($0, RSTART + 1); split(s, a, " "); lin = a[1] }
				printf "  %-14s %-5s %-9s %8d %6d %9d %8.2f\n", n, l, j, steps, jacs, rhs + lin, t }' "$D/jac.out"
		done
	done
done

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
		# the deepest call chain: fw_step -> deriv -> accel -> dynamics
		stack=$(awk -F'\t' '{ split($1, a, ":"); s[a[4]] = $2 }
			END { print s["fw_step"] + s["deriv"] + s["biped_lagrange_accel"] + s["biped_lagrange_dynamics"] }' "$d"/*.su)
		printf '  %-6s .text %5d  .data %d  .bss %d   worst stack %d bytes (fw_step + deriv + accel + dynamics)\n' \
			"$real" "$1" "$2" "$3" "$stack"
	done
else
	echo "  skipped: arm-none-eabi-gcc not installed (apt-get install gcc-arm-none-eabi libnewlib-arm-none-eabi)"
fi
