#!/bin/sh
# tests/run.sh: the whole suite, run by `make test` from the top of the tree.
#
# Every case prints "ok NAME" or "not ok NAME" (the reason on stderr); the last line counts them
# as "N passed, N failed[, N skipped]".  The C test programs print the same lines themselves,
# through tests/check.h, and are counted by `cases`.  To add a case, prefer a file:
#   tests/cli/NAME.t        a command line and what must hold (see cli_case below);
#   tests/bad/NAME.model    a bad model, "# expect: " and the exact first line of stderr;
#   tests/models/NAME.model a model run through every per-model check;
#   tests/golden/FILE       a reviewed generated file, compared with the fresh one.
# What is left here are the loops over those folders and the cases that need a build.
#
# The cases are grouped into jobs, the functions job_NAME below, run JOBS at a time (default:
# one per processor) by the driver at the end; their output is printed in the order of the
# list, whatever order they finish in.
set -u
B=${B:-build}
CC=${CC:-cc}
CFLAGS=${CFLAGS:--std=c11 -O2}
T=$B/tests
JOBS=${JOBS:-$(nproc 2>/dev/null || echo 2)}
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

# -DNAME=PREFIXNAME for every function the generated headers declare (mass, forces, dynamics,
# accel, jacobians, every event's guard, enabled and reset map, whatever comes next): two builds
# of one model, double and float or full and baked, then link into one program.
renames() { # prefix header...
	pre=$1
	shift
	sed -n "s/^[a-z][a-z ]* \**\([a-z][a-z0-9_]*\)(.*/-D\1=$pre\1/p" "$@"
}

# A command-line case: tests/cli/NAME.t, reported as cli-NAME; its header lines say what to run
# and what must hold.  Every command is run by sh from the top of the tree, stdin empty, with
# $EOMGEN, $EOMSIM, $B, $CC, $STRICT (the strict C flags), the case's empty scratch folder $W
# and the case file itself $CASE set.
#   # needs: COMMAND HINT  skip the case unless COMMAND is installed; HINT says how to get it
#   # setup: COMMAND       run first, must exit 0 (repeatable): the files the case starts from
#   # run: COMMAND         the command under test, whose status and output are checked
#   # status: N            its exit status (default 0)
#   # stderr-first: TEXT   the exact first line of its stderr
#   # stderr: TEXT         a line of its stderr contains TEXT (repeatable)
#   # stdout: TEXT         a line of its stdout contains TEXT (repeatable)
#   # no-stderr: TEXT      no line of its stderr contains TEXT (repeatable)
#   # then: COMMAND        run after, must exit 0 (repeatable): checks on the files it wrote
# The first line is a comment saying what the case shows.  The rest of the file is free: a
# model, for example, read as $CASE.
cli_case() { # file
	CASE=$1
	n=$(basename "$CASE" .t)
	W=$T/cli/$n
	rm -rf "$W" && mkdir -p "$W"
	need=$(hdr needs "$CASE")
	if [ -n "$need" ] && ! command -v "${need%% *}" >/dev/null 2>&1; then
		skipped "cli-$n" "${need%% *} not installed: ${need#* }"
		return
	fi
	why=""
	each setup "setup failed:"
	if [ -n "$why" ]; then
		result 1 "cli-$n" "${why#; } ($(tail -n 1 "$W/setup.log"))"
		return
	fi
	[ -n "$(hdr run "$CASE")" ] || why="no # run: line"
	want=$(hdr status "$CASE")
	want=${want:-0}
	in_case "$(hdr run "$CASE")" >"$W/stdout" 2>"$W/stderr" </dev/null
	st=$?
	[ "$st" = "$want" ] || why="$why; exit $st, want $want"
	first=$(hdr stderr-first "$CASE")
	[ -z "$first" ] || [ "$(head -n 1 "$W/stderr")" = "$first" ] || why="$why; first line of stderr is not: $first"
	contains stderr "$W/stderr" "stderr lacks:"
	contains stdout "$W/stdout" "stdout lacks:"
	contains no-stderr "$W/stderr" "stderr has:" not
	each then "failed:"
	[ -z "$why" ]
	result $? "cli-$n" "${why#; } ($(head -n 1 "$W/stderr"))"
}

# cli_case's helpers.  The values of the header lines "# KEY: " of a file.
hdr() { sed -n "s/^# $1: //p" "$2"; } # key file
# Run each "# KEY:" line of the case by sh with the case's variables, output to $W/KEY.log; add
# "LABEL COMMAND" to $why for each that fails.
# The lines go through a file, not a here-document, so that backslashes reach sh as written.
each() { # key label
	hdr "$1" "$CASE" >"$W.$1"
	while IFS= read -r t; do
		[ -z "$t" ] || in_case "$t" >>"$W/$1.log" 2>&1 </dev/null || why="$why; $2 $t"
	done <"$W.$1"
}
# Each "# KEY: TEXT" line of the case: TEXT must be (with "not", must not be) in FILE.
contains() { # key file label [not]
	hdr "$1" "$CASE" >"$W.$1"
	while IFS= read -r t; do
		[ -z "$t" ] && continue
		if grep -qF -- "$t" "$2"; then [ $# = 3 ]; else [ $# = 4 ]; fi || why="$why; $3 $t"
	done <"$W.$1"
}
in_case() { # command: run by sh with the case's variables, from the top of the tree
	EOMGEN=$B/eomgen EOMSIM=$B/eomsim W=$W CASE=$CASE B=$B CC=$CC STRICT=$STRICT sh -c "$1"
}

# The names and contents of a folder's files, as one checksum.
snapshot() { (cd "$1" && ls -A && cat ./*) | md5sum; }

STRICT="-std=c99 -Wall -Wextra -Wpedantic -Wconversion -Wdouble-promotion -Wshadow -Wcast-qual -Werror"
M4="-mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16"
ARMCC=arm-none-eabi-gcc

# ---- the expression engine: tests/unit.c ----
job_unit() {
	if $CC $CFLAGS tests/unit.c "$B/libeomgen.a" -lm -o "$T/bin/unit"; then
		cases unit "$T/bin/unit"
	else
		result 1 unit-build
	fi
}

# ---- every model: generate, check, compile strictly, compare with the numeric reference ----
job_model() { # model file
	m=$1
	n=$(basename "$m" .model)
	if ! "$B/eomgen" "$m" -o "$T/gen" >"$T/$n.gen.log" 2>&1; then
		result 1 "generate-$n" "$(head -n 3 "$T/$n.gen.log")"
		return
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

	# The two files differ only where the method is named (when every cell has one canonical
	# form: cells decided numerically may legitimately print differently).
	for f in c h; do
		sed -e 's/_lagrange/_METHOD/g; s/LAGRANGE_H/METHOD_H/g; s/LAGRANGE_EVENTS/METHOD_EVENTS/g; s/by Lagrange.s equations/by METHOD/g' \
			"$T/gen/${n}_lagrange.$f" >"$T/$n.lag.$f"
		sed -e 's/_tmt/_METHOD/g; s/TMT_H/METHOD_H/g; s/TMT_EVENTS/METHOD_EVENTS/g; s/by the TMT method (virtual power)/by METHOD/g' \
			"$T/gen/${n}_tmt.$f" >"$T/$n.tmt.$f"
	done
	# Where the TMT file prints its forces as derived or its accel by the articulated-body
	# recursion (--check says so), the functions that print them (forces, dynamics, accel, their
	# pieces and their operation counts) are set aside from both files, and the rest must still
	# be one text.
	if grep -qE "prints its forces as derived|accel is the articulated-body recursion" "$T/$n.check"; then
		for f in lag.c tmt.c lag.h tmt.h; do
			awk '/^(static )?(void|int) [A-Za-z0-9_]*_(forces|dynamics|accel)(_part[0-9]+)?\(/ && !/;$/ { skip = 1 }
				/^\/\* (forces|mass matrix and forces|the L D L. solve|the articulated-body recursion|part [0-9]+ of [0-9]+ of [A-Za-z0-9_]*_(forces|dynamics|accel))[: ]/ { next }
				/^\/\* qdd = M\^-1 F/ { doc = 1 } doc { if (/\*\/$/) doc = 0; next }
				!skip && NF { print } skip && /^}/ { skip = 0 }' "$T/$n.$f" >"$T/$n.rest.$f"
		done
		cmp -s "$T/$n.rest.lag.c" "$T/$n.rest.tmt.c" && cmp -s "$T/$n.rest.lag.h" "$T/$n.rest.tmt.h" &&
			! cmp -s "$T/$n.lag.c" "$T/$n.tmt.c"
		result $? "methods-differ-only-in-name-and-forces-$n" \
			"diff $T/$n.rest.lag.c $T/$n.rest.tmt.c; diff $T/$n.rest.lag.h $T/$n.rest.tmt.h"
	elif grep -q "agree symbolically" "$T/$n.check"; then
		cmp -s "$T/$n.lag.c" "$T/$n.tmt.c" && cmp -s "$T/$n.lag.h" "$T/$n.tmt.h"
		result $? "methods-differ-only-in-name-$n" "diff $T/gen/${n}_lagrange.c $T/gen/${n}_tmt.c"
	fi

	# With the float objects (functions renamed f_NAME_...): their Jacobians against the reference.
	R=$(renames f_ "$T/float/${n}_lagrange.h" "$T/float/${n}_tmt.h")
	# shellcheck disable=SC2086
	if $CC $CFLAGS $R -c "$T/float/${n}_lagrange.c" -o "$T/f_${n}_l.o" 2>"$T/$n.numeric.log" &&
		$CC $CFLAGS $R -c "$T/float/${n}_tmt.c" -o "$T/f_${n}_t.o" 2>>"$T/$n.numeric.log" &&
		$CC $CFLAGS -DMODEL="$n" -DMODEL_UPPER="$(upper "$n")" -DWITH_FLOAT -include "$T/gen/${n}_lagrange.h" \
		-include "$T/gen/${n}_tmt.h" tests/numeric.c "$T/gen/${n}_lagrange.c" "$T/gen/${n}_tmt.c" \
		"$T/f_${n}_l.o" "$T/f_${n}_t.o" "$B/libeomgen.a" -lm -o "$T/bin/numeric_$n" 2>>"$T/$n.numeric.log"; then
		cases "independent-derivation-$n" "$T/bin/numeric_$n" "$m" 100
	else
		result 1 "independent-derivation-$n" "$(head -n 5 "$T/$n.numeric.log")"
	fi
}

# ---- float against double, every shipped model: tests/float_check.c ----
job_float() { # model file
	m=$1
	n=$(basename "$m" .model)
	R=$(renames f_ "$T/float/${n}_lagrange.h" "$T/float/${n}_tmt.h")
	# shellcheck disable=SC2086
	if $CC $CFLAGS $R -c "$T/float/${n}_lagrange.c" -o "$T/f_${n}_l.o" &&
		$CC $CFLAGS $R -c "$T/float/${n}_tmt.c" -o "$T/f_${n}_t.o" &&
		$CC $CFLAGS -DMODEL="$n" -DMODEL_UPPER="$(upper "$n")" -DMODEL_STR="\"$n\"" \
			-include "$T/gen/${n}_lagrange.h" -include "$T/gen/${n}_tmt.h" tests/float_check.c \
			"$T/gen/${n}_lagrange.c" "$T/gen/${n}_tmt.c" "$T/f_${n}_l.o" "$T/f_${n}_t.o" -lm \
			-o "$T/bin/float_$n" 2>"$T/$n.float.log"; then
		cases "float-agrees-with-double-$n" "$T/bin/float_$n"
	else
		result 1 "float-agrees-with-double-$n" "$(head -n 5 "$T/$n.float.log")"
	fi
}

# ---- the Cortex-M4: every file eomgen emits and the firmware loop, no writable data ----
job_cortex() {
	if command -v $ARMCC >/dev/null 2>&1; then
		mkdir -p "$T/m4"
		# Objects may reference math functions, for double on a single-precision FPU the
		# compiler's own arithmetic helpers (__aeabi_d*), and memset, which gcc makes of the loop
		# that writes an array's zero cells (gcc requires memset of every freestanding
		# environment); no writable data at all.
		allowed='^(sinf?|cosf?|tanf?|expf?|logf?|sqrtf?|powf?|fabsf?|fminf?|fmaxf?|atan2f?|memset|__aeabi_[a-z0-9]+)$'
		for m in models/*.model tests/models/functions.model tests/models/driven.model tests/models/arm3.model tests/models/tumble.model; do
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
}

# ---- the firmware loop on the host, double and float, against CVODE ----
# The firmware loop knows no events: from this state the stance leg leans back (alpha < 0, where
# the heel strike is disabled) while the swing leg swings through and back, both legs moving fast
# by t = 1, and no heel strike or fall ends CVODE's run earlier (eomsim's status and the CSV's
# last row, t = 1 without an event, say so).
job_firmware() {
	"$B/eomsim" biped --q0 -0.2,0.5 --qd0 0.4,-2.5 --method lagrange --rtol 1e-12 --atol 1e-14 \
		--csv "$T/fw_cvode.csv" --quiet >"$T/fw_cvode.log" 2>&1 &&
		tail -n +2 "$T/fw_cvode.csv" | awk -F, '$8 != "" { e = 1 } END { exit e || $1 != 1 }'
	cvst=$?
	[ $cvst = 0 ] || echo "  eomsim's run of the biped is not 0 .. 1 without events: $(head -n 3 "$T/fw_cvode.log")" >&2
	for v in gen float; do
		tol=1e-8
		[ $v = float ] && tol=1e-4
		if $CC $CFLAGS -I"$T/$v" runtime/firmware/fw_step.c runtime/firmware/host_main.c \
			"$T/$v/biped_lagrange.c" -lm -o "$T/bin/fw_host_$v" 2>"$T/fw_$v.log" &&
			"$T/bin/fw_host_$v" 1 0.001 -0.2 0.5 0.4 -2.5 >"$T/fw_$v.out" 2>>"$T/fw_$v.log"; then
			tail -n 1 "$T/fw_cvode.csv" | tr ',' ' ' | cut -d' ' -f2-5 | paste -d' ' - "$T/fw_$v.out" |
				awk -v tol=$tol -v v=$v '{ m = 0; for (i = 1; i <= 4; i++) { d = $i - $(i + 4); if (d < 0) d = -d; if (d > m) m = d }
					printf "  firmware loop (%s) against CVODE at t = 1: %.3g\n", v, m > "/dev/stderr"; exit !(m < tol) }' &&
				[ $cvst = 0 ]
			result $? "firmware-loop-vs-cvode-$v"
		else
			result 1 "firmware-loop-vs-cvode-$v" "$(head -n 5 "$T/fw_$v.log")"
		fi
	done
}

# ---- hand derivations, the seed's printed cells and the elastic pendulum: tests/closed_form.c ----
job_closed_form() {
	if $CC $CFLAGS -I"$T/gen" tests/closed_form.c "$T/gen/biped_seed_lagrange.c" \
		"$T/gen/biped_seed_tmt.c" "$T/gen/elastic_lagrange.c" "$T/gen/elastic_tmt.c" -lm \
		-o "$T/bin/closed_form"; then
		cases closed-form "$T/bin/closed_form"
	else
		result 1 closed-form-build
	fi
}

# ---- the events' reset maps against closed forms: tests/event_check.c ----
job_event_check() {
	if $CC $CFLAGS -I"$T/gen" tests/event_check.c "$T/gen/biped_lagrange.c" "$T/gen/biped_tmt.c" \
		"$T/gen/rimless_lagrange.c" "$T/gen/rimless_tmt.c" "$T/gen/bounce_lagrange.c" \
		"$T/gen/bounce_tmt.c" -lm -o "$T/bin/event_check"; then
		cases event-check "$T/bin/event_check"
	else
		result 1 event-check-build
	fi
}

# ---- golden files: every file of tests/golden/ against the same file freshly generated ----
# A golden file is named like the generator's output, MODEL_lagrange.c, MODEL_tmt.h,
# MODEL_model.c and so on, and is compared (case golden-FILE) with that file as generated above
# from models/MODEL.model or tests/models/MODEL.model.  A golden file whose name fits no model
# is a failure, not a skip.  Golden files are reviewed by hand, never refreshed blindly.
job_golden() {
	for g in tests/golden/*; do
		[ -f "$g" ] || continue
		f=$(basename "$g")
		n=""
		for s in _lagrange.c _lagrange.h _tmt.c _tmt.h _model.c _model.h; do
			case $f in *"$s") n=${f%"$s"} ;; esac
		done
		if [ -z "$n" ] || { [ ! -f "models/$n.model" ] && [ ! -f "tests/models/$n.model" ]; }; then
			result 1 "golden-$f" "tests/golden/$f: named like no output of models/ or tests/models/"
			continue
		fi
		diff -u "$g" "$T/gen/$f" >&2
		result $? "golden-$f" "tests/golden/$f differs from $T/gen/$f"
	done
}

# ---- generated/ in sync with models/, and committed in CI ----
job_sync() {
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
}

# ---- bad models: exact first line of stderr, exit status 1, the output folder untouched ----
job_bad() {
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
}

# ---- the fuzzing corpus and every bad model, replayed in one process through the pipeline's
# error path: no crash, no sanitizer report; under SANITIZE=1 LeakSanitizer checks that no error
# leaves memory behind ----
job_fuzz() {
	if $CC $CFLAGS -DFUZZ_REPLAY tests/fuzz/fuzz.c "$B/libeomgen.a" -lm -o "$T/bin/fuzz_replay" 2>"$T/fuzz.log"; then
		mkdir -p "$T/fuzz-out"
		ASAN_OPTIONS=detect_leaks=1 FUZZ_COMPILE_DIR="$T/fuzz-out" FUZZ_TEMPLATES=templates FUZZ_CC=gcc \
			"$T/bin/fuzz_replay" tests/fuzz/corpus/* >>"$T/fuzz.log" 2>&1
		result $? fuzz-corpus-replay "$(tail -n 5 "$T/fuzz.log")"
		ASAN_OPTIONS=detect_leaks=1 "$T/bin/fuzz_replay" tests/bad/*.model >"$T/bad-replay.log" 2>&1
		result $? bad-models-replay-leak-free "$(tail -n 5 "$T/bad-replay.log")"
	else
		result 1 fuzz-corpus-replay "$(head -n 5 "$T/fuzz.log")"
	fi
}

# ---- the runtime: tests/runtime.c ----
job_runtime() {
	if $CC $CFLAGS -Iruntime tests/runtime.c "$B/libeomrt.a" ${RT_LIBS:-} -lm -o "$T/bin/runtime"; then
		cases runtime "$T/bin/runtime"
	else
		result 1 runtime-build
	fi
}

# ---- points and constraints: tests/constrained.c, over models/ and tests/models/rod_*.model ----
job_constrained() {
	mkdir -p "$T/cons"
	if (for m in models/*.model tests/models/rod_*.model; do "$B/eomgen" "$m" -o "$T/cons" >/dev/null || exit 1; done) &&
		"$B/eomgen" --registry -o "$T/cons" models/*.model tests/models/rod_*.model &&
		$CC $CFLAGS -Iruntime -I"$T/cons" tests/constrained.c "$T/cons"/*.c "$B/libeomrt.a" ${RT_LIBS:-} \
			-lm -o "$T/bin/constrained" 2>"$T/cons.log"; then
		cases constrained "$T/bin/constrained"
	else
		result 1 constrained-build "$(head -n 5 "$T/cons.log")"
	fi
}

# ---- linearization, LQR and CVODE's Jacobian: eomsim --linearize --json, tests/linear_check.c ----
job_linear() {
	if "$B/eomsim" cartpole --linearize --q0 0,3.141592653589793 --method lagrange \
			--json "$T/cartpole_lin.json" >"$T/linear.log" 2>&1 &&
		"$B/eomsim" pendulum --linearize --q0 0 --method tmt --json "$T/pendulum_lin.json" \
			>>"$T/linear.log" 2>&1 &&
		$CC $CFLAGS -Iruntime tests/linear_check.c "$B/libeomrt.a" ${RT_LIBS:-} -lm \
			-o "$T/bin/linear_check" 2>>"$T/linear.log"; then
		cases linear "$T/bin/linear_check" "$T/cartpole_lin.json" "$T/pendulum_lin.json"
	else
		result 1 linear-build "$(tail -n 5 "$T/linear.log")"
	fi
}

# ---- gaits of step maps known in closed form: tests/gait_check.c (gait.o alone, with the
# program's writers of the JSON, the CSV and the diagram) ----
job_gait() {
	mkdir -p "$T/gait"
	if $CC $CFLAGS -D_POSIX_C_SOURCE=200809L -Iruntime -Iruntime/eomsim tests/gait_check.c \
		runtime/eomsim/gaitcmd.c runtime/eomsim/json.c runtime/eomsim/csv.c \
		runtime/eomsim/gnuplot.c "$B/libeomrt.a" ${RT_LIBS:-} -lm -pthread \
		-o "$T/bin/gait_check" 2>"$T/gait.log"; then
		cases gait "$T/bin/gait_check" "$T/gait"
	else
		result 1 gait-build "$(head -n 5 "$T/gait.log")"
	fi
}

# ---- RK4 alone, in a build without SUNDIALS: no CVODE symbol, the same trajectory as CVODE's ----
# (-o: its own eomgen, newer than generated/, must not make that build regenerate generated/,
# which would make the install cases running beside it relink build/eomsim under their feet)
job_nosun() {
	if make -s B="$T/nosun" SUNDIALS=0 -o "$T/nosun/eomgen" "$T/nosun/eomsim" >"$T/nosun.log" 2>&1; then
		! nm "$T/nosun/eomsim" | grep -q CVode &&
			"$T/nosun/eomsim" biped --integrator rk4 --step 1e-3 --csv "$T/rk4.csv" --method lagrange >/dev/null &&
			"$B/eomsim" biped --csv "$T/cv.csv" --method lagrange >/dev/null &&
			awk -F, 'NR == FNR { a[FNR] = $2 } NR != FNR && FNR > 1 { d = $2 - a[FNR]; if (d < 0) d = -d; if (d > m) m = d }
				END { exit !(m < 1e-9) }' "$T/rk4.csv" "$T/cv.csv"
		result $? rk4-without-sundials
	else
		result 1 rk4-without-sundials "$(tail -n 5 "$T/nosun.log")"
	fi
}

# ---- the Jacobians of every model against difference quotients: tests/jacobian_check.c (the
# exact reference and the float Jacobians: tests/numeric.c, above) ----
job_jacobian() { # model file
	m=$1
	n=$(basename "$m" .model)
	if $CC $CFLAGS -DMODEL="$n" -DMODEL_UPPER="$(upper "$n")" -DMODEL_STR="\"$n\"" \
		-include "$T/gen/${n}_lagrange.h" -include "$T/gen/${n}_tmt.h" tests/jacobian_check.c \
		"$T/gen/${n}_lagrange.c" "$T/gen/${n}_tmt.c" -lm -o "$T/bin/jacobian_$n" \
		2>"$T/$n.jacobian.log"; then
		cases "jacobians-$n" "$T/bin/jacobian_$n" 50
	else
		result 1 "jacobians-$n" "$(head -n 5 "$T/$n.jacobian.log")"
	fi
}

# ---- baked parameters: the same values as the full model (the headers: tests/cli/gen_bake_headers.t) ----
job_baked() {
	mkdir -p "$T/baked"
	if "$B/eomgen" models/biped.model --bake l=1,m=5 -o "$T/baked" >"$T/baked.log" 2>&1 &&
		R=$(renames baked_ "$T/baked/biped_lagrange.h" "$T/baked/biped_tmt.h") &&
		$CC $CFLAGS $R -c "$T/baked/biped_lagrange.c" -o "$T/baked/l.o" 2>>"$T/baked.log" &&
		$CC $CFLAGS $R -c "$T/baked/biped_tmt.c" -o "$T/baked/t.o" 2>>"$T/baked.log" &&
		$CC $CFLAGS -I"$T/gen" tests/baked_check.c "$T/gen/biped_lagrange.c" "$T/gen/biped_tmt.c" \
			"$T/baked/l.o" "$T/baked/t.o" -lm -o "$T/bin/baked_check" 2>>"$T/baked.log"; then
		cases baked-parameters "$T/bin/baked_check"
	else
		result 1 baked-parameters "$(tail -n 3 "$T/baked.log")"
	fi
}

# ---- command-line cases: tests/cli/*.t (see cli_case), one job each ----
job_cli() { # case file
	cli_case "$1"
}

# ---- a copy of the tree: a model added to models/ needs only make; make gen with a bad one ----
job_tree() {
	rm -rf "$T/tree" && mkdir -p "$T/tree"
	cp -r Makefile gen runtime templates models generated tests "$T/tree/" 2>/dev/null
	sed -e 's/^model pendulum/model newpend/' models/pendulum.model >"$T/tree/models/newpend.model"
	if make -s -C "$T/tree" >"$T/tree.log" 2>&1 && "$T/tree/$B/eomsim" newpend --quiet >>"$T/tree.log" 2>&1; then
		result 0 new-model-needs-only-make
	else
		result 1 new-model-needs-only-make "$(tail -n 5 "$T/tree.log")"
	fi

	cp tests/bad/unknown_name.model "$T/tree/models/aa_bad.model"
	snapshot "$T/tree/generated" >"$T/tree.sum"
	make -s -C "$T/tree" gen >"$T/tree.gen.log" 2>&1
	st=$?
	[ "$st" != 0 ] && grep -q "models/aa_bad.model failed" "$T/tree.gen.log" &&
		snapshot "$T/tree/generated" | cmp -s - "$T/tree.sum"
	result $? make-gen-keeps-files-of-good-models "exit $st: $(tail -n 3 "$T/tree.gen.log")"
}

# ---- valgrind: the generator and eomsim on every shipped model (not under the sanitizers) ----
job_valgrind() {
	if [ -n "${SANITIZE:-}" ] && [ "${SANITIZE:-}" != 0 ]; then
		skipped valgrind "the sanitized build is checked by its own sanitizers"
	elif command -v valgrind >/dev/null 2>&1; then
		st=0
		vg="valgrind -q --error-exitcode=9 --leak-check=full --errors-for-leak-kinds=definite,indirect"
		mkdir -p "$T/vg"
		for m in models/*.model; do
			n=$(basename "$m" .model)
			$vg "$B/eomgen" "$m" -o "$T/vg" >"$T/vg/$n.log" 2>&1 || { st=1; echo "  valgrind: eomgen $m" >&2; }
			$vg "$B/eomsim" "$n" --t-end 0.1 --quiet >>"$T/vg/$n.log" 2>&1 || { st=1; echo "  valgrind: eomsim $n" >&2; }
		done
		result $st valgrind-clean
	else
		skipped valgrind "valgrind not installed"
	fi
}

# ---- optional: SymPy ----
job_sympy() {
	if python3 -c 'import sympy' 2>/dev/null; then
		python3 tests/sympy_check.py "$T/gen" models/biped.model tests/models/elastic.model \
			tests/models/chain5.model >"$T/sympy.log" 2>&1
		result $? sympy-cross-check "$(tail -n 3 "$T/sympy.log")"
	else
		skipped sympy-cross-check "python3 with sympy not installed"
	fi
}

# ---- the structured form (eomgen --form structured) on every 3-D model and a few planar ones ----
# The cells stay as derived and are compared by exact arithmetic modulo a prime (gen/identity.c):
# --check must prove them all equal that way, and the code generated from them must agree with
# the independent numeric derivation (tests/numeric.c) as the canonical form's does.
job_structured() {
	D=$T/structured
	mkdir -p "$D"
	# past 10 coordinates Lagrange's gradients are reverse sweeps, past 16 the Jacobians too
	sh tests/spatial_chain_model.sh 6 >"$D/schain6.model"
	sh tests/chain_model.sh 17 >"$D/chain17.model"
	for m in $(grep -lE '^[[:space:]]*(R|pos|z)[[:space:]]*=' models/*.model tests/models/*.model) \
		models/fourbar.model models/cartpole.model tests/models/chain5.model \
		"$D/schain6.model" "$D/chain17.model"; do
		n=$(basename "$m" .model)
		"$B/eomgen" --form structured --check "$m" >"$D/$n.check" 2>&1
		st=$?
		[ $st = 0 ] && grep -q "^all [0-9]* cells agree" "$D/$n.check" || st=1
		result $st "structured-check-$n" "$(tail -n 2 "$D/$n.check")"
		if "$B/eomgen" --form structured "$m" -o "$D" >"$D/$n.gen.log" 2>&1 &&
			$CC $CFLAGS -DMODEL="$n" -DMODEL_UPPER="$(upper "$n")" -include "$D/${n}_lagrange.h" \
			-include "$D/${n}_tmt.h" tests/numeric.c "$D/${n}_lagrange.c" "$D/${n}_tmt.c" \
			"$B/libeomgen.a" -lm -o "$T/bin/structured_$n" 2>"$D/$n.build.log"; then
			# its cases named structured-..., apart from the canonical form's of job_model
			cases "structured-$n" sh -c 'out=$("$1" "$2" 20); st=$?
				printf "%s\n" "$out" | sed "s/^\(not \)\{0,1\}ok /&structured-/"; exit $st' \
				sh "$T/bin/structured_$n" "$m"
		else
			result 1 "structured-$n" "$(head -n 3 "$D/$n.gen.log" "$D/$n.build.log")"
		fi
	done
}

# ---- optional: SymPy on the 3-D models, tests/sympy_spatial.py ----
# tests/spatial/*.model and the 3-D models of tests/models (those with an R, pos or z line), each
# generated into a scratch folder of its own set (the two sets share model names), then derived
# twice by SymPy (KanesMethod and Lagrange) and compared with both generated methods.  A model
# that does not generate is a failure of its own; the others are still compared.
job_sympy_spatial() {
	if ! python3 -c 'import sympy' 2>/dev/null; then
		skipped sympy-spatial "python3 with sympy not installed"
		return
	fi
	for set in spatial models; do
		D=$T/spatial/$set
		mkdir -p "$D"
		if [ $set = spatial ]; then
			list=$(ls tests/spatial/*.model)
		else
			list=$(grep -lE '^[[:space:]]*(R|pos|z)[[:space:]]*=' tests/models/*.model)
		fi
		ok=""
		for m in $list; do
			n=$(basename "$m" .model)
			if "$B/eomgen" "$m" -o "$D" >"$D/$n.gen.log" 2>&1; then
				ok="$ok $m"
			else
				result 1 "sympy-spatial-generate-$set-$n" "$(head -n 1 "$D/$n.gen.log")"
			fi
		done
		# shellcheck disable=SC2086
		cases "sympy-spatial-$set" python3 tests/sympy_spatial.py "$D" $ok
	done
}

# ---- the driver ----
# One job: the function job_NAME with its argument, in a process of its own (so its counters are
# its own), its output kept in $T/jobs/K.log and its counts in $T/jobs/K.count.
if [ "${1:-}" = --job ]; then
	k=$2
	shift 2
	if command -v "job_$1" >/dev/null 2>&1; then
		"job_$@" >"$T/jobs/$k.log" 2>&1
	else
		result 1 "job-$1" "tests/run.sh has no function job_$1" >"$T/jobs/$k.log" 2>&1
	fi
	echo "$pass $fail $skip" >"$T/jobs/$k.count"
	exit 0
fi

# Every job, a line each in the order their output is printed: its phase (every job of phase 1
# ends before phase 2 starts: phase 2 reads the files that the model jobs of phase 1 generate
# into $T/gen and $T/float), its weight (the heaviest start first, so that no long job is left
# to run alone at the end), the function and its argument.
plan() {
	echo "1 3 unit"
	for m in models/*.model tests/models/*.model; do echo "1 5 model $m"; done
	for m in models/*.model; do echo "2 3 float $m"; done
	echo "2 7 cortex"
	echo "2 4 firmware"
	echo "2 3 closed_form"
	echo "2 3 event_check"
	echo "2 1 golden"
	echo "2 4 sync"
	echo "2 6 bad"
	echo "1 6 fuzz"
	echo "1 3 runtime"
	echo "1 6 constrained"
	echo "1 3 linear"
	echo "1 4 gait"
	echo "1 8 nosun"
	for m in models/*.model tests/models/*.model; do echo "2 3 jacobian $m"; done
	echo "2 4 baked"
	for c in tests/cli/*.t; do [ -f "$c" ] && echo "1 2 cli $c"; done
	echo "1 9 tree"
	echo "1 9 valgrind"
	echo "2 8 sympy"
	echo "1 9 sympy_spatial"
	echo "1 5 structured"
}

rm -rf "$T"
mkdir -p "$T/gen" "$T/bin" "$T/jobs"
plan | awk '{ printf "%04d %s\n", NR, $0 }' >"$T/jobs/plan"
for phase in 1 2; do
	awk -v p=$phase '$2 == p { print $3, $0 }' "$T/jobs/plan" | sort -s -k1,1nr |
		cut -d' ' -f2,5- | xargs -P "$JOBS" -L 1 sh "$0" --job
done
while read -r k _ _ _; do
	if [ -f "$T/jobs/$k.count" ]; then
		cat "$T/jobs/$k.log"
		read -r p f s <"$T/jobs/$k.count"
		pass=$((pass + p))
		fail=$((fail + f))
		skip=$((skip + s))
	else
		cat "$T/jobs/$k.log" 2>/dev/null
		result 1 "job-$k" "the job $(sed -n "s/^$k [0-9]* [0-9]* //p" "$T/jobs/plan") did not finish"
	fi
done <"$T/jobs/plan"

if [ "$skip" -gt 0 ]; then
	echo "$pass passed, $fail failed, $skip skipped"
else
	echo "$pass passed, $fail failed"
fi
[ "$fail" = 0 ]
