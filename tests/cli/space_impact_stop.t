# An impact without a normal in 3-D (tests/models/tumble_stop.model): the rod's tip velocity after the impact is -e times the one before in all three world components (e = 0.5; the rod spinning, so that every component is far from 0), each computed here from the CSV's two rows of the event by the rod's geometry, tip = (x, y, z) - l/2 R(:, 3), R = Rz(a) Ry(b) Rx(c), differentiated along qd
# setup: sed -n '/^#!awk/,$p' $CASE >$W/check.awk
# run: XDG_CACHE_HOME=$(realpath $W)/cache $EOMSIM tests/models/tumble_stop.model --qd0 0.3,0.2,0,1,-1,2 --t-end 0.5 --method tmt --quiet --csv $W/t.csv
# then: awk -F, -f $W/check.awk $W/t.csv
#!awk
# columns: 1 t, 2-7 x y z a b c, 8-13 their rates, 14 T, 15 V, 16 event, 17-19 the origin
function tip(q, c,    ca, sa, cb, sb, cc, sc, col) {
	ca = cos(q[4]); sa = sin(q[4]); cb = cos(q[5]); sb = sin(q[5]); cc = cos(q[6]); sc = sin(q[6])
	col[1] = ca * sb * cc + sa * sc; col[2] = sa * sb * cc - ca * sc; col[3] = cb * cc
	return q[c] - 0.25 * col[c]                    # l/2 = 0.25
}
function vel(c,    h, i, qp, qm) {
	h = 1e-6
	for (i = 1; i <= 6; i++) { qp[i] = $(i + 1) + h * $(i + 7); qm[i] = $(i + 1) - h * $(i + 7) }
	return (tip(qp, c) - tip(qm, c)) / (2 * h)
}
NR > 1 && $16 == "land" { k++; for (c = 1; c <= 3; c++) v[k, c] = vel(c) }
END {
	if (k != 2) { print k " rows of event land, not 2"; exit 1 }
	if (!(v[1, 3] < -0.5)) { print "the tip does not fall onto the ground: " v[1, 3]; exit 1 }
	for (c = 1; c <= 3; c++) if (!(v[1, c] * v[1, c] > 0.01)) { print "component " c " of the tip velocity is " v[1, c] " before: too small to test"; exit 1 }
	for (c = 1; c <= 3; c++) {
		d = v[2, c] + 0.5 * v[1, c]
		if (!(d < 1e-6 && d > -1e-6)) { print "component " c ": " v[1, c] " before, " v[2, c] " after: not -e times"; bad = 1 }
	}
	exit bad
}
