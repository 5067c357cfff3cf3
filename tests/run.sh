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

	st=0
	for cc in gcc clang; do
		command -v $cc >/dev/null 2>&1 || continue
		for f in lagrange tmt; do
			$cc -std=c99 -Wall -Wextra -pedantic -Werror -c "$T/gen/${n}_$f.c" \
				-o "$T/${n}_$f.$cc.o" 2>>"$T/$n.strict.log" || st=1
		done
	done
	result $st "strict-c99-$n" "$(head -n 5 "$T/$n.strict.log" 2>/dev/null)"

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
for m in models/*.model; do
	n=$(basename "$m" .model)
	for f in lagrange.c lagrange.h tmt.c tmt.h; do
		cmp -s "$T/gen/${n}_$f" "generated/${n}_$f" || { st=1; echo "  generated/${n}_$f is stale: run make gen" >&2; }
	done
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
