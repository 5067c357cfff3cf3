# The four-bar (a constrained model, 3 coordinates, 2 constraints) linearized about its hanging rest state: A is 2 x 2 in th1, th1_dot, and the small-oscillation frequency of both methods agrees with a hand reduction to th1 (omega^2 = V''/M_eff, closed form below) to 1e-6, and with the period measured from simulations at two amplitudes extrapolated to zero amplitude (linearly in the energy, quadratically in the amplitude) to 1e-6
# run: sed -n '/^@@ script$/,/^@@ end$/{/^@@/d;p}' $CASE >$W/s.sh && sed -n '/^@@ reduce$/,/^@@ end$/{/^@@/d;p}' $CASE >$W/reduce.awk && sed -n '/^@@ period$/,/^@@ end$/{/^@@/d;p}' $CASE >$W/period.awk && sh $W/s.sh
# stdout: ok A 2x2 lagrange
# stdout: ok A 2x2 tmt
# stdout: ok states lagrange
# stdout: ok omega lagrange
# stdout: ok omega tmt
# stdout: ok period
# no-stderr: error
# then: ! grep -q 'not ok' $W/stdout

The reduction: with th1 independent, the loop closure gives th2(th1), th3(th1) (the branch of
the model's initial state), their rates h2 = dth2/dth1 = a sin(th1 - th3) / (b sin(th3 - th2)),
h3 = a sin(th1 - th2) / (c sin(th3 - th2)), and their derivatives h2', h3' from differentiating
the velocity constraints once more (the same 2 x 2 matrix, by Cramer's rule).  Then
M_eff = ma a^2/3 + mb b^2/12 h2^2 + mb |v_coupler centre|^2 + mc c^2/3 h3^2 and
V = g (ma a/2 sin th1 + mb (a sin th1 + b/2 sin th2) + mc c/2 sin th3), V' = 0 found by
bisection, V'' in closed form: at rest, omega^2 = V''(th1*) / M_eff(th1*).

@@ script
set -e
read t1 t2 t3 w <<EOT
$(awk -f $W/reduce.awk models/fourbar.model)
EOT
for m in lagrange tmt; do
	$EOMSIM fourbar --linearize --method $m --q0 $t1,$t2,$t3 --json $W/$m.json >$W/$m.txt
	tr -d '\n ' <$W/$m.json >$W/$m.flat
	grep -q '"A":\[\[[^]]*\],\[[^]]*\]\],' $W/$m.flat && echo "ok A 2x2 $m"
	# the eigenvalues: [re, im] pairs; |im| against omega, re against 0 (relative to omega)
	sed 's/.*"eigenvalues":\[\(.*\)\],"equilibrium".*/\1/' $W/$m.flat | tr -d '[]' | tr ',' '\n' >$W/$m.eig
	awk -v w=$w 'NR % 2 == 1 { re = $1 } NR % 2 == 0 { e = abs(abs($1) - w) / w; if (e > 1e-6 || abs(re) > 1e-6 * w) bad = 1; if (e > worst) worst = e; n++ }
		function abs(x) { return x < 0 ? -x : x }
		END { printf "omega %.17g, relative difference %.2g\n", w, worst
		      if (n == 2 && !bad) print "ok omega '$m'"; else print "not ok omega '$m'" }' $W/$m.eig
done
grep -q '"states":\["th1","th1_dot"\]' $W/lagrange.flat && echo "ok states lagrange"
# the period: the rest state's V, then two amplitudes; T(E) = T0 + k (E - V*) + O((E - V*)^2)
$EOMSIM fourbar --method lagrange --q0 $t1,$t2,$t3 --t-end 0.01 --csv $W/rest.csv >/dev/null
vstar=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i } NR == 2 { printf "%.17g", $(c["V"]) }' $W/rest.csv)
for amp in 0.01 0.02; do
	q1=$(awk -v t=$t1 -v a=$amp 'BEGIN { printf "%.17g", t + a }')
	$EOMSIM fourbar --method lagrange --q0 $q1,$t2,$t3 --t-end 8 --every 0.0005 --csv $W/a$amp.csv >/dev/null
	awk -v c0=$t1 -f $W/period.awk $W/a$amp.csv >$W/p$amp
done
awk -v w=$w -v vs=$vstar 'FNR == 1 { T[NR] = $1; E[NR] = $2 - vs }
	END { T0 = (E[2] * T[1] - E[1] * T[2]) / (E[2] - E[1]); ref = 2 * 3.14159265358979323846 / w
	      r = (T0 - ref) / ref; printf "period %.12g, from omega %.12g, relative %.2g\n", T0, ref, r
	      print (r < 1e-6 && r > -1e-6 ? "ok" : "not ok") " period" }' $W/p0.01 $W/p0.02
@@ end

@@ reduce
function acos_(x) { return atan2(sqrt(1 - x * x), x) }
function loop(t1,   ex, ey, e, beta, gam) {
	ex = a * cos(t1) - d; ey = a * sin(t1); e = sqrt(ex * ex + ey * ey); beta = atan2(ey, ex)
	gam = acos_((c * c + e * e - b * b) / (2 * c * e)); T3 = beta - gam
	T2 = atan2(c * sin(T3) - a * sin(t1), d + c * cos(T3) - a * cos(t1))
}
function coeffs(t1) {
	loop(t1); s1 = sin(t1); c1 = cos(t1); s2 = sin(T2); c2 = cos(T2); s3 = sin(T3); c3 = cos(T3)
	H2 = a * sin(t1 - T3) / (b * sin(T3 - T2)); H3 = a * sin(t1 - T2) / (c * sin(T3 - T2))
}
function dV(t1) {
	coeffs(t1)
	return g * (ma * a / 2 * c1 + mb * (a * c1 + b / 2 * c2 * H2) + mc * c / 2 * c3 * H3)
}
/^parameters/ { for (i = 2; i <= NF; i++) { split($i, kv, "="); P[kv[1]] = kv[2] + 0 } }
END {
	a = P["a"]; b = P["b"]; c = P["c"]; d = P["d"]; ma = P["ma"]; mb = P["mb"]; mc = P["mc"]; g = P["g"]
	# the hanging rest state: V' = 0 between th1 = -2 and -1.7, by bisection
	lo = -2.0; hi = -1.7; flo = dV(lo)
	for (k = 0; k < 200; k++) { m = (lo + hi) / 2; fm = dV(m); if ((fm < 0) == (flo < 0)) { lo = m; flo = fm } else hi = m }
	t1 = (lo + hi) / 2; coeffs(t1)
	r1 = -a * c1 - b * c2 * H2 ^ 2 + c * c3 * H3 ^ 2; r2 = a * s1 + b * s2 * H2 ^ 2 - c * s3 * H3 ^ 2
	det = b * c * sin(T3 - T2); H2p = c * (s3 * r2 - c3 * r1) / det; H3p = b * (s2 * r2 - c2 * r1) / det
	V2 = g * (-ma * a / 2 * s1 + mb * (-a * s1 - b / 2 * s2 * H2 ^ 2 + b / 2 * c2 * H2p) + mc * c / 2 * (-s3 * H3 ^ 2 + c3 * H3p))
	Meff = ma * a ^ 2 / 3 + mb * b ^ 2 / 12 * H2 ^ 2 + mb * ((a * s1 + b / 2 * s2 * H2) ^ 2 + (a * c1 + b / 2 * c2 * H2) ^ 2) + mc * c ^ 2 / 3 * H3 ^ 2
	printf "%.17g %.17g %.17g %.17g\n", t1, T2, T3, sqrt(V2 / Meff)
}
@@ end

@@ period
# The mean time between upward crossings of column 2 through c0 (interpolated linearly), and
# the energy T + V of the first row.
BEGIN { FS = "," }
NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next }
{
	t = $1; x = $2 - c0
	if (NR == 2) E = $(col["T"]) + $(col["V"])
	if (NR > 2 && px < 0 && x >= 0) { tc = pt + (t - pt) * (-px) / (x - px); if (!n++) first = tc; last = tc }
	pt = t; px = x
}
END { printf "%.17g %.17g %d\n", (last - first) / (n - 1), E, n }
@@ end
