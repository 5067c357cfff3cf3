# The slider-crank (3 coordinates, 2 constraints) linearized about its hanging rest state th = -pi/2: A is 2 x 2 in th, th_dot and its eigenvalues agree with the hand reduction to th (M_eff = mr r^2/3 + (ml + ms) r^2, V'' = g r (mr + ml)/2, damping c r^2) to 1e-6, for both methods; with c = 0 the period measured from simulations at two amplitudes, extrapolated to zero amplitude, agrees with 2 pi / omega to 1e-6
# run: sed -n '/^@@ script$/,/^@@ end$/{/^@@/d;p}' $CASE >$W/s.sh && sh $W/s.sh
# stdout: ok A 2x2 lagrange
# stdout: ok A 2x2 tmt
# stdout: ok eigenvalues lagrange
# stdout: ok eigenvalues tmt
# stdout: ok states tmt
# stdout: ok period
# stdout: ok omega c=0
# no-stderr: error
# then: ! grep -q 'not ok' $W/stdout

At th = -pi/2 the crank hangs straight down: sin ph = r/L, the rod's rate is 0 there
(r cos th thd + L cos ph phd = 0) and its centre and the slider move with r thd, so
M_eff = mr r^2/3 + (ml + ms) r^2; V = g (mr + ml) r/2 sin th (the rod's centre is at height
r/2 sin th), V'' = g r (mr + ml)/2; the slider's friction -c sdot is -c r^2 thd.  Then
lambda = -c r^2/(2 M_eff) +- i sqrt(V''/M_eff - (c r^2/(2 M_eff))^2).

@@ script
set -e
P=$(awk '/^parameters/ { for (i = 2; i <= NF; i++) printf "%s ", $i }' models/slider_crank.model)
ref=$(awk -v P="$P" 'BEGIN { n = split(P, f, " "); for (i = 1; i <= n; i++) { split(f[i], kv, "="); p[kv[1]] = kv[2] + 0 }
	r = p["r"]; L = p["L"]; mr = p["mr"]; ml = p["ml"]; ms = p["ms"]; g = p["g"]; c = p["c"]
	M = mr * r ^ 2 / 3 + (ml + ms) * r ^ 2; K = g * r * (mr + ml) / 2; sig = c * r ^ 2 / (2 * M)
	ph = atan2(r / L, sqrt(1 - (r / L) ^ 2))
	printf "%.17g %.17g %.17g %.17g %.17g", -1.5707963267948966, ph, L * cos(ph), -sig, sqrt(K / M - sig ^ 2) }')
set -- $ref
th=$1 ph=$2 s=$3 re=$4 im=$5
for m in lagrange tmt; do
	$EOMSIM slider_crank --linearize --method $m --q0 $th,$ph,$s --json $W/$m.json >$W/$m.txt
	tr -d '\n ' <$W/$m.json >$W/$m.flat
	grep -q '"A":\[\[[^]]*\],\[[^]]*\]\],' $W/$m.flat && echo "ok A 2x2 $m"
	sed 's/.*"eigenvalues":\[\(.*\)\],"equilibrium".*/\1/' $W/$m.flat | tr -d '[]' | tr ',' '\n' >$W/$m.eig
	awk -v re=$re -v im=$im 'function abs(x) { return x < 0 ? -x : x }
		NR % 2 == 1 { r = $1 } NR % 2 == 0 { e = (abs(r - re) + abs(abs($1) - im)) / im; if (e > worst) worst = e; n++ }
		END { printf "eigenvalues %.17g +- %.17gi, relative difference %.2g\n", re, im, worst
		      print (n == 2 && worst < 1e-6 ? "ok" : "not ok") " eigenvalues '$m'" }' $W/$m.eig
done
grep -q '"states":\["th","th_dot"\]' $W/tmt.flat && echo "ok states tmt"
# c = 0: the undamped period; the rest state's V, then two amplitudes of th
w0=$(awk -v P="$P" 'BEGIN { n = split(P, f, " "); for (i = 1; i <= n; i++) { split(f[i], kv, "="); p[kv[1]] = kv[2] + 0 }
	r = p["r"]; M = p["mr"] * r ^ 2 / 3 + (p["ml"] + p["ms"]) * r ^ 2; printf "%.17g", sqrt(p["g"] * r * (p["mr"] + p["ml"]) / 2 / M) }')
$EOMSIM slider_crank --set c=0 --linearize --method lagrange --q0 $th,$ph,$s --json $W/c0.json >/dev/null
$EOMSIM slider_crank --set c=0 --method lagrange --q0 $th,$ph,$s --t-end 0.01 --csv $W/rest.csv >/dev/null
vstar=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i } NR == 2 { printf "%.17g", $(c["V"]) }' $W/rest.csv)
for amp in 0.01 0.02; do
	q1=$(awk -v t=$th -v a=$amp 'BEGIN { printf "%.17g", t + a }')
	$EOMSIM slider_crank --set c=0 --method lagrange --q0 $q1,$ph,$s --t-end 6 --every 0.0005 --csv $W/a$amp.csv >/dev/null
	awk -F, -v c0=$th 'NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next }
		{ t = $1; x = $2 - c0; if (NR == 2) E = $(col["T"]) + $(col["V"])
		  if (NR > 2 && px < 0 && x >= 0) { tc = pt + (t - pt) * (-px) / (x - px); if (!n++) first = tc; last = tc }
		  pt = t; px = x }
		END { printf "%.17g %.17g %d\n", (last - first) / (n - 1), E, n }' $W/a$amp.csv >$W/p$amp
done
awk -v w=$w0 -v vs=$vstar 'FNR == 1 { T[NR] = $1; E[NR] = $2 - vs }
	END { T0 = (E[2] * T[1] - E[1] * T[2]) / (E[2] - E[1]); ref = 2 * 3.14159265358979323846 / w
	      r = (T0 - ref) / ref; printf "period %.12g, from the hand reduction %.12g, relative %.2g\n", T0, ref, r
	      print (r < 1e-6 && r > -1e-6 ? "ok" : "not ok") " period" }' $W/p0.01 $W/p0.02
tr -d '\n ' <$W/c0.json | sed 's/.*"eigenvalues":\[\[[^,]*,\([^]]*\)\].*/\1/' | awk -v w=$w0 '{ e = ($1 < 0 ? -$1 : $1) / w - 1; printf "c = 0: omega from --linearize, relative difference %.2g\n", e; print (e < 1e-6 && e > -1e-6 ? "ok" : "not ok") " omega c=0" }'
@@ end
