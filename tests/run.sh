#!/bin/sh
# tests/run.sh: the whole suite, run by `make test` from the top of the tree.
#
# Every case prints "ok NAME" or "not ok NAME" (the reason on stderr); the last line counts them
# as "N passed, N failed[, N skipped]".  Programs under test that report several cases print the
# same lines themselves.
set -u
B=${B:-build}
CC=${CC:-cc}
CFLAGS=${CFLAGS:--std=c11 -O2}
T=$B/tests
rm -rf "$T"
mkdir -p "$T/gen" "$T/bin"
pass=0
fail=0
skip=0

result() { # status name [reason]
	if [ "$1" = 0 ]; then
		echo "ok $2"
		pass=$((pass + 1))
	else
		echo "not ok $2"
		[ $# -gt 2 ] && echo "  $3" >&2
		fail=$((fail + 1))
	fi
}

skipped() { # name reason
	echo "skipped $1 ($2)"
	skip=$((skip + 1))
}

# Run a program that prints its own ok/not ok lines, and count them.
cases() { # name command...
	name=$1
	shift
	out=$("$@")
	st=$?
	printf '%s\n' "$out"
	p=$(printf '%s\n' "$out" | grep -c '^ok ')
	f=$(printf '%s\n' "$out" | grep -c '^not ok ')
	pass=$((pass + p))
	fail=$((fail + f))
	if [ "$st" != 0 ] && [ "$f" = 0 ]; then
		result 1 "$name" "exit status $st"
	fi
}

upper() { echo "$1" | tr 'a-z' 'A-Z'; }

# A command-line case: tests/cli/NAME.t, its header lines say what to run and what must hold.
#   # run: COMMAND          run by sh from the top of the tree; $EOMGEN, $EOMSIM, $B, $CC, the
#                          case's scratch folder $W and the case file itself $CASE are set
#   # status: N            the exit status (default 0)
#   # stderr-first: TEXT   the exact first line of stderr
#   # stderr: TEXT         a line of stderr contains TEXT (repeatable)
#   # stdout: TEXT         a line of stdout contains TEXT (repeatable)
#   # no-stderr: TEXT      no line of stderr contains TEXT (repeatable)
#   # then: COMMAND        run after, must exit 0 (repeatable): checks on the files it wrote
# The rest of the file is free: a model, for example, read as $CASE.
cli_case() { # file
	n=$(basename "$1" .t)
	W=$T/cli/$n
	rm -rf "$W" && mkdir -p "$W"
	hdr() { sed -n "s/^# $1: //p" "$2"; }
	want=$(hdr status "$1")
	want=${want:-0}
	EOMGEN=$B/eomgen EOMSIM=$B/eomsim W=$W CASE=$1 B=$B CC=$CC \
		sh -c "$(hdr run "$1")" >"$W/stdout" 2>"$W/stderr" </dev/null
	st=$?
	why=""
	[ "$st" = "$want" ] || why="exit $st, want $want"
	first=$(hdr stderr-first "$1")
	[ -z "$first" ] || [ "$(head -n 1 "$W/stderr")" = "$first" ] || why="$why; first line of stderr is not: $first"
	while IFS= read -r t; do
		[ -z "$t" ] || grep -qF -- "$t" "$W/stderr" || why="$why; stderr lacks: $t"
	done <<-EOF
	$(hdr stderr "$1")
	EOF
	while IFS= read -r t; do
		[ -z "$t" ] || grep -qF -- "$t" "$W/stdout" || why="$why; stdout lacks: $t"
	done <<-EOF
	$(hdr stdout "$1")
	EOF
	while IFS= read -r t; do
		[ -z "$t" ] || ! grep -qF -- "$t" "$W/stderr" || why="$why; stderr has: $t"
	done <<-EOF
	$(hdr no-stderr "$1")
	EOF
	while IFS= read -r t; do
		[ -z "$t" ] || EOMGEN=$B/eomgen EOMSIM=$B/eomsim W=$W CASE=$1 B=$B CC=$CC sh -c "$t" \
			>>"$W/then.log" 2>&1 </dev/null || why="$why; failed: $t"
	done <<-EOF
	$(hdr then "$1")
	EOF
	[ -z "$why" ]
	result $? "cli-$n" "${why#; } ($(head -n 1 "$W/stderr"))"
}

STRICT="-std=c99 -Wall -Wextra -Wpedantic -Wconversion -Wdouble-promotion -Wshadow -Wcast-qual -Werror"
M4="-mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16"
ARMCC=arm-none-eabi-gcc

# ---- the expression engine ----
if $CC $CFLAGS tests/unit.c "$B/libeomgen.a" -lm -o "$T/bin/unit"; then
	cases unit "$T/bin/unit"
else
	result 1 unit-build
fi

# ---- every model: generate, check, compile strictly, compare with the numeric reference ----
for m in models/*.model tests/models/*.model; do
	n=$(basename "$m" .model)
	if ! "$B/eomgen" "$m" -o "$T/gen" >"$T/$n.gen.log" 2>&1; then
		result 1 "generate-$n" "$(head -n 3 "$T/$n.gen.log")"
		continue
	fi
	"$B/eomgen" --check "$m" >"$T/$n.check" 2>&1
	result $? "symbolic-check-$n" "$(tail -n 1 "$T/$n.check")"

	# Strict builds of everything eomgen emits, double and float, with gcc and clang.
	mkdir -p "$T/float"
	"$B/eomgen" --real float "$m" -o "$T/float" >/dev/null 2>&1
	st=0
	for cc in gcc clang; do
		command -v $cc >/dev/null 2>&1 || continue
		for dir in "$T/gen" "$T/float"; do
			for f in lagrange tmt model; do
				$cc $STRICT -c "$dir/${n}_$f.c" -o "$T/${n}_$f.$cc.o" 2>>"$T/$n.strict.log" || st=1
			done
		done
	done
	result $st "strict-builds-$n" "$(head -n 5 "$T/$n.strict.log" 2>/dev/null)"

	# The two files differ only where the method is named.
	for f in c h; do
		sed -e 's/_lagrange/_METHOD/g; s/LAGRANGE_H/METHOD_H/g; s/by Lagrange.s equations/by METHOD/g' \
			"$T/gen/${n}_lagrange.$f" >"$T/$n.lag.$f"
		sed -e 's/_tmt/_METHOD/g; s/TMT_H/METHOD_H/g; s/by the TMT method (virtual power)/by METHOD/g' \
			"$T/gen/${n}_tmt.$f" >"$T/$n.tmt.$f"
	done
	cmp -s "$T/$n.lag.c" "$T/$n.tmt.c" && cmp -s "$T/$n.lag.h" "$T/$n.tmt.h"
	result $? "methods-differ-only-in-name-$n" "diff $T/gen/${n}_lagrange.c $T/gen/${n}_tmt.c"

	if $CC $CFLAGS -DMODEL="$n" -DMODEL_UPPER="$(upper "$n")" -include "$T/gen/${n}_lagrange.h" \
		-include "$T/gen/${n}_tmt.h" tests/numeric.c "$T/gen/${n}_lagrange.c" "$T/gen/${n}_tmt.c" \
		"$B/libeomgen.a" -lm -o "$T/bin/numeric_$n" 2>"$T/$n.numeric.log"; then
		"$T/bin/numeric_$n" "$m" 100 >>"$T/$n.numeric.log" 2>&1
		result $? "independent-derivation-$n" "$(tail -n 3 "$T/$n.numeric.log")"
	else
		result 1 "independent-derivation-$n" "$(head -n 5 "$T/$n.numeric.log")"
	fi
done

# ---- firmware: float against double, the Cortex-M4, the firmware-style loop ----
for m in models/*.model; do
	n=$(basename "$m" .model)
	R=""
	for f in lagrange_mass lagrange_forces lagrange_dynamics lagrange_accel tmt_mass tmt_forces tmt_dynamics tmt_accel; do R="$R -D${n}_$f=f_${n}_$f"; done
	if $CC $CFLAGS $R -c "$T/float/${n}_lagrange.c" -o "$T/f_${n}_l.o" &&
		$CC $CFLAGS $R -c "$T/float/${n}_tmt.c" -o "$T/f_${n}_t.o" &&
		$CC $CFLAGS -DMODEL="$n" -DMODEL_UPPER="$(upper "$n")" -DMODEL_STR="\"$n\"" \
			-include "$T/gen/${n}_lagrange.h" -include "$T/gen/${n}_tmt.h" tests/float_check.c \
			"$T/gen/${n}_lagrange.c" "$T/gen/${n}_tmt.c" "$T/f_${n}_l.o" "$T/f_${n}_t.o" -lm \
			-o "$T/bin/float_$n" 2>"$T/$n.float.log"; then
		"$T/bin/float_$n" >>"$T/$n.float.log" 2>&1
		st=$?
		sed 's/^/  /' "$T/$n.float.log" >&2
		result $st "float-agrees-with-double-$n" "$(tail -n 2 "$T/$n.float.log")"
	else
		result 1 "float-agrees-with-double-$n" "$(head -n 5 "$T/$n.float.log")"
	fi
done

if command -v $ARMCC >/dev/null 2>&1; then
	mkdir -p "$T/m4"
	# Objects may reference math functions and, for double on a single-precision FPU, the
	# compiler's own arithmetic helpers (__aeabi_d*); no writable data at all.
	allowed='^(sinf?|cosf?|tanf?|expf?|logf?|sqrtf?|powf?|__aeabi_[a-z0-9]+)$'
	for m in models/*.model; do
		n=$(basename "$m" .model)
		st=0
		for dir in "$T/gen" "$T/float"; do
			for f in lagrange tmt model; do
				o="$T/m4/${n}_$f.$(basename "$dir").o"
				if ! $ARMCC $STRICT $M4 -O2 -c "$dir/${n}_$f.c" -o "$o" 2>>"$T/m4/$n.log"; then
					st=1
					continue
				fi
				bad=$(arm-none-eabi-nm -u "$o" | awk '{print $2}' | grep -Ev "$allowed")
				[ -z "$bad" ] || { st=1; echo "  $o references: $bad" >&2; }
				data=$(arm-none-eabi-nm "$o" | awk '$2 ~ /^[DdBbCc]$/')
				[ -z "$data" ] || { st=1; echo "  $o has writable data: $data" >&2; }
				set -- $(arm-none-eabi-size "$o" | tail -n 1)
				[ "$2" = 0 ] && [ "$3" = 0 ] || { st=1; echo "  $o: .data $2, .bss $3" >&2; }
			done
		done
		result $st "cortex-m4-$n" "$(head -n 5 "$T/m4/$n.log" 2>/dev/null)"
	done
	st=0
	for dir in "$T/gen" "$T/float"; do
		$ARMCC $STRICT $M4 -O2 -I"$dir" -c runtime/firmware/fw_step.c -o "$T/m4/fw_step.o" \
			2>>"$T/m4/fw.log" || st=1
		bad=$(arm-none-eabi-nm -u "$T/m4/fw_step.o" | awk '{print $2}' |
			grep -Ev "$allowed|^biped_lagrange_(mass|forces|dynamics|accel)$")
		[ -z "$bad" ] || { st=1; echo "  fw_step.o references: $bad" >&2; }
	done
	result $st cortex-m4-firmware-loop "$(head -n 5 "$T/m4/fw.log" 2>/dev/null)"
else
	skipped cortex-m4 "arm-none-eabi-gcc not installed: apt-get install gcc-arm-none-eabi libnewlib-arm-none-eabi"
fi

# The firmware loop on the host, double and float, against CVODE.
"$B/eomsim" biped --q0 0.05,-0.1 --qd0 0.2,-0.3 --method lagrange --rtol 1e-12 --atol 1e-14 \
	--csv "$T/fw_cvode.csv" --quiet >/dev/null
for v in gen float; do
	tol=1e-8
	[ $v = float ] && tol=1e-4
	if $CC $CFLAGS -I"$T/$v" runtime/firmware/fw_step.c runtime/firmware/host_main.c \
		"$T/$v/biped_lagrange.c" -lm -o "$T/bin/fw_host_$v" 2>"$T/fw_$v.log" &&
		"$T/bin/fw_host_$v" 1 0.001 0.05 -0.1 0.2 -0.3 >"$T/fw_$v.out" 2>>"$T/fw_$v.log"; then
		tail -n 1 "$T/fw_cvode.csv" | tr ',' ' ' | cut -d' ' -f2-5 | paste -d' ' - "$T/fw_$v.out" |
			awk -v tol=$tol -v v=$v '{ m = 0; for (i = 1; i <= 4; i++) { d = $i - $(i + 4); if (d < 0) d = -d; if (d > m) m = d }
				printf "  firmware loop (%s) against CVODE at t = 1: %.3g\n", v, m > "/dev/stderr"; exit !(m < tol) }'
		result $? "firmware-loop-vs-cvode-$v"
	else
		result 1 "firmware-loop-vs-cvode-$v" "$(head -n 5 "$T/fw_$v.log")"
	fi
done

# ---- hand derivations: the seed's printed cells, the elastic pendulum ----
if $CC $CFLAGS -I"$T/gen" tests/closed_form.c "$T/gen/biped_seed_lagrange.c" \
	"$T/gen/biped_seed_tmt.c" "$T/gen/elastic_lagrange.c" "$T/gen/elastic_tmt.c" -lm \
	-o "$T/bin/closed_form"; then
	cases closed-form "$T/bin/closed_form"
else
	result 1 closed-form-build
fi

# ---- golden files, determinism, generated/ in sync ----
st=0
for f in biped_lagrange.c biped_lagrange.h biped_tmt.c biped_tmt.h; do
	diff -u "tests/golden/$f" "$T/gen/$f" >&2 || st=1
done
result $st golden-biped

mkdir -p "$T/again"
"$B/eomgen" models/biped.model -o "$T/again" && cmp -s "$T/again/biped_tmt.c" "$T/gen/biped_tmt.c" &&
	cmp -s "$T/again/biped_lagrange.c" "$T/gen/biped_lagrange.c"
result $? deterministic-output

st=0
mkdir -p "$T/reg"
"$B/eomgen" --registry -o "$T/reg" models/*.model && cp "$T/reg/eom_models.c" "$T/gen/"
expected=""
for m in models/*.model; do
	n=$(basename "$m" .model)
	for f in lagrange.c lagrange.h tmt.c tmt.h model.c model.h; do expected="$expected ${n}_$f"; done
done
for f in $expected eom_models.c; do
	cmp -s "$T/gen/$f" "generated/$f" || { st=1; echo "  generated/$f is stale or missing: run make gen" >&2; }
done
for f in generated/*; do
	case " $expected eom_models.c " in *" $(basename "$f") "*) ;; *) st=1; echo "  $f belongs to no model" >&2 ;; esac
done
result $st generated-in-sync

# In CI the tree is a fresh clone: generated/ must be committed as make leaves it.
if [ "${CI:-}" = true ] && git rev-parse --git-dir >/dev/null 2>&1; then
	[ -z "$(git status --porcelain -- generated/)" ]
	result $? generated-committed "$(git status --porcelain -- generated/ | head -n 5)"
fi

# ---- bad models: exact first line of stderr, exit status 1, the output folder untouched ----
snapshot() { (cd "$1" && ls -A && cat ./*) | md5sum; }
mkdir -p "$T/keep"
cp "$T/gen/biped_lagrange.c" "$T/gen/biped_tmt.h" "$T/keep/"
snapshot "$T/keep" >"$T/keep.sum"
for m in tests/bad/*.model; do
	n=$(basename "$m" .model)
	if [ -f "tests/bad/$n.err" ]; then
		want=$(head -n 1 "tests/bad/$n.err")
	else
		want=$(sed -n '1s/^# expect: //p' "$m")
	fi
	"$B/eomgen" "$m" -o "$T/keep" 2>"$T/bad.$n.err" >/dev/null
	st=$?
	got=$(head -n 1 "$T/bad.$n.err")
	ok=0
	[ "$st" = 1 ] || ok=1
	[ "$got" = "$want" ] || ok=1
	snapshot "$T/keep" | cmp -s - "$T/keep.sum" || ok=1
	result $ok "bad-model-$n" "exit $st; want: $want; got: $got"
done

# ---- the fuzzing corpus, replayed: no crash, no sanitizer report, no leak ----
if $CC $CFLAGS -DFUZZ_REPLAY tests/fuzz/fuzz.c "$B/libeomgen.a" -lm -o "$T/bin/fuzz_replay" 2>"$T/fuzz.log"; then
	"$T/bin/fuzz_replay" tests/fuzz/corpus/* >>"$T/fuzz.log" 2>&1
	result $? fuzz-corpus-replay "$(tail -n 5 "$T/fuzz.log")"
else
	result 1 fuzz-corpus-replay "$(head -n 5 "$T/fuzz.log")"
fi

# ---- the runtime ----
if $CC $CFLAGS -Iruntime tests/runtime.c "$B/libeomrt.a" ${RT_LIBS:-} -lm -o "$T/bin/runtime"; then
	cases runtime "$T/bin/runtime"
else
	result 1 runtime-build
fi

# eomsim: the CSV's rows, bad options with exit status 2
sim=$B/eomsim
"$sim" biped --t-end 0.25 --every 0.1 --csv "$T/b.csv" --set gamma=0.1,Qa=0 --q0 0.1,0 >"$T/sim.log" 2>&1
st=$?
[ "$st" = 0 ] && [ "$(head -n 1 "$T/b.csv")" = "t,alpha,beta,alpha_dot,beta_dot,T,V" ] &&
	[ "$(wc -l <"$T/b.csv")" = 5 ] && [ "$(tail -n 1 "$T/b.csv" | cut -d, -f1)" = 0.25 ] &&
	[ -f "$T/b_tmt.csv" ] && [ "$(sed -n 2p "$T/b.csv" | cut -d, -f2)" = 0.10000000000000001 ]
result $? eomsim-csv "exit $st; $(head -n 3 "$T/b.csv" 2>/dev/null)"

bad_option() { # name expected-message args...
	name=$1
	want=$2
	shift 2
	"$sim" "$@" >/dev/null 2>"$T/opt.err"
	st=$?
	[ "$st" = 2 ] && grep -qF -- "$want" "$T/opt.err"
	result $? "eomsim-rejects-$name" "exit $st: $(tail -n 1 "$T/opt.err")"
}
# Pictures, where gnuplot is installed: PNG files that gnuplot wrote.
if command -v gnuplot >/dev/null 2>&1; then
	rm -f "$T/p.png" "$T/s.png"
	"$sim" biped --t-end 0.5 --plot "$T/p.png" --strip "$T/s.png" --quiet >"$T/plot.log" 2>&1 &&
		[ "$(head -c 4 "$T/p.png" | tail -c 3)" = PNG ] && [ "$(head -c 4 "$T/s.png" | tail -c 3)" = PNG ]
	result $? eomsim-pictures "$(tail -n 2 "$T/plot.log")"
else
	skipped eomsim-pictures "gnuplot not installed: apt-get install gnuplot-nox"
fi

for c in tests/cli/*.t; do
	[ -f "$c" ] && cli_case "$c"
done

bad_option unknown-model "no model 'bipd' in this build" bipd
bad_option unknown-option "unknown option '--frobnicate'" biped --frobnicate
bad_option unknown-name "no parameter or input 'lx'" biped --set lx=2
bad_option set-syntax "expected name=value" biped --set l
bad_option q0-count "expected one value for each of alpha,beta" biped --q0 1,2,3
bad_option qd0-count "expected one value for each of alpha_dot,beta_dot" biped --qd0 1
bad_option bad-number "'1x' is not a finite number" biped --t-end 1x
bad_option nan "'nan' is not a finite number" biped --q0 nan,0
bad_option method "--method takes lagrange, tmt or both" biped --method euler
bad_option integrator "--integrator takes cvode or rk4" biped --integrator euler
bad_option every "--every must be positive" biped --every 0
bad_option missing-value "--csv needs a value" biped --csv

# RK4 alone, in a build without SUNDIALS: no CVODE symbol, and the same trajectory as CVODE's
if make -s B="$T/nosun" SUNDIALS=0 "$T/nosun/eomsim" >"$T/nosun.log" 2>&1; then
	! nm "$T/nosun/eomsim" | grep -q CVode &&
		"$T/nosun/eomsim" biped --integrator rk4 --step 1e-3 --csv "$T/rk4.csv" --method lagrange >/dev/null &&
		"$sim" biped --csv "$T/cv.csv" --method lagrange >/dev/null &&
		awk -F, 'NR == FNR { a[FNR] = $2 } NR != FNR && FNR > 1 { d = $2 - a[FNR]; if (d < 0) d = -d; if (d > m) m = d }
			END { exit !(m < 1e-9) }' "$T/rk4.csv" "$T/cv.csv"
	result $? rk4-without-sundials
else
	result 1 rk4-without-sundials "$(tail -n 5 "$T/nosun.log")"
fi

# A model copied into models/ is simulated after make, with no other step.
rm -rf "$T/tree" && mkdir -p "$T/tree"
cp -r Makefile gen runtime templates models generated tests "$T/tree/" 2>/dev/null
sed -e 's/^model pendulum/model newpend/' models/pendulum.model >"$T/tree/models/newpend.model"
if make -s -C "$T/tree" >"$T/tree.log" 2>&1 && "$T/tree/$B/eomsim" newpend --quiet >>"$T/tree.log" 2>&1; then
	result 0 new-model-needs-only-make
else
	result 1 new-model-needs-only-make "$(tail -n 5 "$T/tree.log")"
fi

# ---- valgrind: the generator and eomsim on every shipped model (not under the sanitizers) ----
if [ -n "${SANITIZE:-}" ] && [ "${SANITIZE:-}" != 0 ]; then
	skipped valgrind "the sanitized build is checked by its own sanitizers"
elif command -v valgrind >/dev/null 2>&1; then
	st=0
	vg="valgrind -q --error-exitcode=9 --leak-check=full --errors-for-leak-kinds=definite,indirect"
	mkdir -p "$T/vg"
	for m in models/*.model; do
		n=$(basename "$m" .model)
		$vg "$B/eomgen" "$m" -o "$T/vg" >"$T/vg/$n.log" 2>&1 || { st=1; echo "  valgrind: eomgen $m" >&2; }
		$vg "$sim" "$n" --t-end 0.1 --quiet >>"$T/vg/$n.log" 2>&1 || { st=1; echo "  valgrind: eomsim $n" >&2; }
	done
	result $st valgrind-clean
else
	skipped valgrind "valgrind not installed"
fi

# ---- a template that fails after other files were staged leaves the folder as it was ----
rm -rf "$T/tmpl" && cp -r templates "$T/tmpl" && printf '{{NO_SUCH_PLACEHOLDER}}\n' >>"$T/tmpl/method.c.in"
"$B/eomgen" models/biped.model -o "$T/keep" --templates "$T/tmpl" 2>"$T/tmpl.err"
st=$?
[ "$st" = 1 ] && grep -q "unknown placeholder '{{NO_SUCH_PLACEHOLDER}}'" "$T/tmpl.err" &&
	snapshot "$T/keep" | cmp -s - "$T/keep.sum"
result $? failed-emission-keeps-folder "exit $st: $(head -n 1 "$T/tmpl.err")"

# ---- user templates: their own banner and a naming prefix, without touching the generator ----
rm -rf "$T/mytmpl" "$T/myout" && cp -r templates "$T/mytmpl" && mkdir -p "$T/myout"
for f in method.h.in method.c.in; do
	sed -e 's|{{BANNER}}|/* Copyright ACME Robotics. Licensed under the ACME firmware license. */|' \
		-e 's/{{PREFIX}}_mass/acme_{{PREFIX}}_mass/; s/{{PREFIX}}_forces/acme_{{PREFIX}}_forces/' \
		"templates/$f" >"$T/mytmpl/$f"
done
"$B/eomgen" models/biped.model -o "$T/myout" --templates "$T/mytmpl" --include stdint.h >"$T/myout.log" 2>&1 &&
	grep -q "Copyright ACME Robotics" "$T/myout/biped_tmt.c" &&
	grep -q "^void acme_biped_lagrange_mass(const double \*q" "$T/myout/biped_lagrange.c" &&
	grep -q '#include "stdint.h"' "$T/myout/biped_lagrange.h" &&
	! grep -q "Generated by eomgen" "$T/myout/biped_lagrange.c" &&
	$CC $STRICT -c "$T/myout/biped_lagrange.c" -o "$T/myout/l.o" 2>>"$T/myout.log"
result $? user-templates "$(tail -n 3 "$T/myout.log")"

# ---- baked parameters: fewer parameters, fewer operations, the same values ----
mkdir -p "$T/baked"
"$B/eomgen" models/biped.model --bake l=1,m=5 -o "$T/baked" >"$T/baked.log" 2>&1 &&
	grep -q '#define BIPED_NP 3' "$T/baked/biped_lagrange.h" &&
	grep -q '#define BIPED_P_NAMES { "M", "g", "gamma" }' "$T/baked/biped_lagrange.h" &&
	grep -q '#define BIPED_BAKED "l=1,m=5"' "$T/baked/biped_lagrange.h" &&
	grep -q 'Baked parameters (constants in the code, not in p): l = 1, m = 5' "$T/baked/biped_tmt.h"
st=$?
if [ $st = 0 ]; then
	R=""
	for f in lagrange_mass lagrange_forces lagrange_dynamics lagrange_accel tmt_mass tmt_forces tmt_dynamics tmt_accel; do R="$R -Dbiped_$f=baked_biped_$f"; done
	$CC $CFLAGS $R -c "$T/baked/biped_lagrange.c" -o "$T/baked/l.o" &&
		$CC $CFLAGS -Iruntime -I"$T/gen" tests/baked_check.c "$T/gen/biped_lagrange.c" \
			"$T/baked/l.o" -lm -o "$T/bin/baked_check" 2>>"$T/baked.log" &&
		"$T/bin/baked_check" >>"$T/baked.log" 2>&1
	st=$?
	sed 's/^/  /' "$T/baked.log" >&2
fi
result $st baked-parameters "$(tail -n 3 "$T/baked.log")"
bad_bake() { # name args...
	name=$1
	shift
	"$B/eomgen" models/biped.model "$@" -o "$T/baked" >/dev/null 2>"$T/bake.err"
	result $([ $? = 2 ] && echo 0 || echo 1) "eomgen-rejects-$name" "$(head -n 1 "$T/bake.err")"
}
bad_bake bake-unknown --bake lx=1
bad_bake bake-syntax --bake l
bad_bake bake-number --bake l=1x
bad_bake include-quote --include 'a"b.h'

# ---- make gen with one bad model among several: says which, keeps every generated file ----
cp tests/bad/unknown_name.model "$T/tree/models/aa_bad.model"
snapshot "$T/tree/generated" >"$T/tree.sum"
make -s -C "$T/tree" gen >"$T/tree.gen.log" 2>&1
st=$?
[ "$st" != 0 ] && grep -q "models/aa_bad.model failed" "$T/tree.gen.log" &&
	snapshot "$T/tree/generated" | cmp -s - "$T/tree.sum"
result $? make-gen-keeps-files-of-good-models "exit $st: $(tail -n 3 "$T/tree.gen.log")"

# ---- optional: SymPy ----
if python3 -c 'import sympy' 2>/dev/null; then
	python3 tests/sympy_check.py "$T/gen" models/biped.model tests/models/elastic.model \
		tests/models/chain5.model >"$T/sympy.log" 2>&1
	result $? sympy-cross-check "$(tail -n 3 "$T/sympy.log")"
else
	skipped sympy-cross-check "python3 with sympy not installed"
fi

if [ "$skip" -gt 0 ]; then
	echo "$pass passed, $fail failed, $skip skipped"
else
	echo "$pass passed, $fail failed"
fi
[ "$fail" = 0 ]
