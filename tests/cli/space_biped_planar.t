# The 3-D biped (models/biped3d.model) with no hip width and no lean is the planar biped: eomsim biped3d --gait at w = 0, gamma = 0.03 from the lean 0 finds the planar model's gait (models/biped.model, --gait at the same slope: the independent reference) in alpha, beta and their rates, period and step length to 1e-8, the lean and its rate 0, and the planar model's three eigenvalues among its five to 1e-8 (the other two are the lean's); both derivations of the 3-D model agree
# setup: sed -n '/^#!awk/,$p' $CASE | sed 1d >$W/same.awk
# run: $EOMSIM biped --set gamma=0.03 --gait --method lagrange --q0 -0.2,-0.2 --qd0 0.8,-0.6 --json $W/planar.json && $EOMSIM biped3d --set w=0,gamma=0.03 --gait --q0 -0.2,-0.2,0 --qd0 0.8,-0.6,0 --json $W/space.json
# stdout: model biped (lagrange), event heelstrike
# stdout: model biped3d (lagrange), event heelstrike
# stdout: Lagrange-TMT difference at the gait
# then: awk -f $W/same.awk $W/planar.json $W/space.json
#!awk
# Reads the two gaits' JSON objects (planar first); compares as the first line says.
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
	printf "%s: planar %.15g, 3-D %.15g, off by %.3g\n", what, a, b, abs(a - b)
	if (!(abs(a - b) <= tol)) bad = 1
}
FNR == 1 { f++ }
{ s[f] = s[f] $0 }
END {
	split(field(s[1], "q"), pq, /, */); split(field(s[2], "q"), sq, /, */)
	split(field(s[1], "qd"), pv, /, */); split(field(s[2], "qd"), sv, /, */)
	for (i = 1; i <= 2; i++) { near("q" i, pq[i], sq[i], 1e-8); near("qd" i, pv[i], sv[i], 1e-8) }
	near("lean", 0, sq[3], 1e-12); near("lean'", 0, sv[3], 1e-12)
	near("period", field(s[1], "period"), field(s[2], "period"), 1e-8)
	near("step length", field(s[1], "step_length"), field(s[2], "step_length"), 1e-8)
	n = split(field(s[1], "eigenvalues"), pe, /\], *\[/)
	m = split(field(s[2], "eigenvalues"), se, /\], *\[/)
	if (n != 3 || m != 5) { print n " planar and " m " 3-D eigenvalues, want 3 and 5"; bad = 1 }
	for (i = 1; i <= n; i++) {
		split(pe[i], a, /, */); best = -1
		for (j = 1; j <= m; j++) {
			split(se[j], b, /, */); d = sqrt((a[1] - b[1]) ^ 2 + (a[2] - b[2]) ^ 2)
			if (best < 0 || d < best) best = d
		}
		printf "planar eigenvalue %.10g%+.10gi: nearest 3-D one off by %.3g\n", a[1], a[2], best
		if (!(best <= 1e-8)) bad = 1
	}
	if (field(s[1], "stable") != "true") { print "the planar gait at gamma = 0.03 is stable"; bad = 1 }
	exit bad
}
