# The 3-D biped with a hip width (models/biped3d.model, w = 0.1, gamma = 0.03; Kuo 1999's passive walker without feet) walks, but not for long: eomsim biped3d --gait from the planar biped's stable gait with a small lean finds a period-one gait (with the mirroring relabelling one step is the map) that rocks, lean 5e-3 rad after the strike, and says `stable: no`: exactly one eigenvalue is outside the unit circle, real and below -10 (the lean falling to one side, multiplied by its modulus every step: in the model's mirrored frame a flip), the other four inside.  Checked against the hand-derived geometry, the strike state being the fixed point relabelled back, (alpha, beta, lean) = (-beta0, -alpha0, -lean0): there the toe, l (sin a - sin b, w cos(lean)/l - sin(lean) (cos a - cos b), cos(lean) (cos a - cos b) + w sin(lean)/l) with a = alpha + gamma, b = gamma - beta, is on the slope, and its length is the step length (1e-9); a run of one step from the fixed point (the plain integrator) strikes at that state, lean -lean0 (1e-9), with its origin moved by that toe vector (1e-9); and the instability is the eigenvalue's: a run of three steps from the gait with the lean moved by 1e-8 has the lean's deviation after each strike, d1, d2, d3, in the ratio d3/d2 of the unstable eigenvalue to 1 % (the other modes, below 0.46, have died out by (0.46/18)^2)
# setup: sed -n '/^#!awk/,$p' $CASE | sed 1d >$W/lateral.awk
# run: $EOMSIM biped3d --gait --q0 -0.2447,-0.2447,0.01 --qd0 0.952,-0.68,0.1 --json $W/g.json && q=$(tr -d '\n ' <$W/g.json | sed 's/.*"q":\[\([^]]*\)\].*/\1/') && qd=$(tr -d '\n ' <$W/g.json | sed 's/.*"qd":\[\([^]]*\)\].*/\1/') && $EOMSIM biped3d --q0 $q --qd0 $qd --steps 1 --t-end 2 --rtol 1e-12 --atol 1e-14 --method lagrange --csv $W/s.csv && l3=$(echo $q | awk -F, '{printf "%s,%s,%.17g", $1, $2, $3 + 1e-8}') && $EOMSIM biped3d --q0 $l3 --qd0 $qd --steps 3 --t-end 5 --rtol 1e-12 --atol 1e-14 --method lagrange --csv $W/p.csv
# stdout: model biped3d (lagrange), event heelstrike
# stdout: stable: no
# stdout: Lagrange-TMT difference at the gait
# stdout: steps (lagrange): 1
# then: awk -F, -f $W/lateral.awk $W/g.json $W/s.csv $W/p.csv
#!awk
# Reads the gait's JSON, then the one step's CSV (t, alpha, beta, lean, rates, T, V, event,
# origin_x, origin_y, origin_z); l = 1, w = 0.1, gamma = 0.03 (the model's defaults).
function field(s, name,    i, r) {
	i = index(s, "\"" name "\": ")
	if (i == 0) { print "no field " name; bad = 1; return "" }
	r = substr(s, i + length(name) + 4)
	if (substr(r, 1, 2) == "[[") { sub(/\]\].*/, "", r); return substr(r, 3) }
	if (substr(r, 1, 1) == "[") { sub(/\].*/, "", r); return substr(r, 2) }
	sub(/[,}].*/, "", r)
	return r
}
function abs(x) { return x < 0 ? -x : x }
function near(what, a, b, tol) {
	printf "%s: %.15g, expected %.15g, off by %.3g\n", what, a, b, abs(a - b)
	if (!(abs(a - b) <= tol)) bad = 1
}
FNR == 1 { f++ }
f == 1 { s = s $0; next }
f == 3 && FNR > 1 && $10 == "heelstrike" { j++; if (j % 2 == 0) d[j / 2] = $4; next }
f == 2 && FNR > 1 && $10 == "heelstrike" { k++; if (k == 1) { sa = $2; sb = $3; sl = $4 } else { ox = $11; oy = $12; oz = $13 } }
END {
	l = 1; w = 0.1; gam = 0.03
	split(field(s, "q"), q, /, */); split(field(s, "qd"), qd, /, */)
	if (!(q[3] > 3e-3 && q[3] < 1e-2 && qd[3] > 0)) { print "lean " q[3] ", rate " qd[3] ": not rocking"; bad = 1 }
	al = -q[2]; be = -q[1]; le = -q[3]
	a = al + gam; b = gam - be
	tx = l * (sin(a) - sin(b)); ty = w * cos(le) - l * sin(le) * (cos(a) - cos(b))
	tz = l * cos(le) * (cos(a) - cos(b)) + w * sin(le)
	near("toe height at the strike", tx * sin(gam) + tz * cos(gam), 0, 1e-9)
	near("step length", field(s, "step_length"), sqrt(tx ^ 2 + ty ^ 2 + tz ^ 2), 1e-9)
	if (k != 2) { print k " heelstrike rows, want 2"; bad = 1 }
	near("alpha at the strike", sa, al, 1e-9); near("beta at the strike", sb, be, 1e-9)
	near("lean at the strike", sl, le, 1e-9)
	near("origin x", ox, tx, 1e-9); near("origin y", oy, ty, 1e-9); near("origin z", oz, tz, 1e-9)
	n = split(field(s, "eigenvalues"), e, /\], *\[/)
	if (n != 5) { print n " eigenvalues, want 5"; bad = 1 }
	for (i = 1; i <= n; i++) {
		split(e[i], c, /, */); r = sqrt(c[1] ^ 2 + c[2] ^ 2)
		printf "eigenvalue %.10g%+.10gi, |lambda| %.10g\n", c[1], c[2], r
		if (r > 1) { out++; if (!(c[2] == 0 && c[1] < -10)) { print "the unstable one is not real below -10"; bad = 1 } }
		if (i == 1 || r > big) { big = r; lam = c[1] }
	}
	if (j != 6) { print j " heelstrike rows in the perturbed run, want 6"; bad = 1 }
	printf "lean deviations after the strikes: %.6g %.6g %.6g\n", d[1] - q[3], d[2] - q[3], d[3] - q[3]
	near("their ratio d3/d2 against the eigenvalue", (d[3] - q[3]) / (d[2] - q[3]) / lam, 1, 1e-2)
	if (out != 1) { print out + 0 " eigenvalues outside the unit circle, want 1"; bad = 1 }
	if (field(s, "stable") != "false") { print "stable is not false"; bad = 1 }
	exit bad
}
