# A rod falling onto a tilted plane ground (tests/models/tumble.model, normal (0, -s, 1)): at the impact its tip is on the plane, and the tip's velocity along the unit normal after is -e times the one before (e = 0.5), each computed here from the CSV's rows around the event by the rod's own geometry, tip = (x, y, z) - l/2 R(:, 3), R = Rz(a) Ry(b) Rx(c), differentiated along qd
# setup: sed -n '/^#!awk/,$p' $CASE >$W/check.awk
# run: XDG_CACHE_HOME=$(realpath $W)/cache $EOMSIM tests/models/tumble.model --t-end 0.5 --method lagrange --quiet --csv $W/t.csv
# then: awk -F, -f $W/check.awk $W/t.csv
# then: head -1 $W/t.csv | grep -q ',event,origin_x,origin_y,origin_z$'
#!awk
# columns: 1 t, 2-7 x y z a b c, 8-13 their rates, 14 T, 15 V, 16 event, 17-19 the origin
function tip(q, c,    ca, sa, cb, sb, cc, sc, col) {
	ca = cos(q[4]); sa = sin(q[4]); cb = cos(q[5]); sb = sin(q[5]); cc = cos(q[6]); sc = sin(q[6])
	col[1] = ca * sb * cc + sa * sc; col[2] = sa * sb * cc - ca * sc; col[3] = cb * cc
	return q[c] - 0.25 * col[c]                    # l/2 = 0.25
}
# the tip's velocity along the unit normal (0, -s, 1)/sqrt(1 + s^2), s = 0.2, by central differences along qd
function vn(    h, i, qp, qm, n2, n3) {
	h = 1e-6
	for (i = 1; i <= 6; i++) { qp[i] = $(i + 1) + h * $(i + 7); qm[i] = $(i + 1) - h * $(i + 7) }
	n2 = -0.2 / sqrt(1.04); n3 = 1 / sqrt(1.04)
	return (n2 * (tip(qp, 2) - tip(qm, 2)) + n3 * (tip(qp, 3) - tip(qm, 3))) / (2 * h)
}
function height(    i, q) { for (i = 1; i <= 6; i++) q[i] = $(i + 1); return (-0.2 * tip(q, 2) + tip(q, 3)) / sqrt(1.04) }
NR > 1 && $16 == "land" { k++; v[k] = vn(); hgt[k] = height() }
END {
	if (k != 2) { print k " rows of event land, not 2"; exit 1 }
	if (!(v[1] < -0.5)) { print "the tip does not hit the ground: " v[1]; exit 1 }
	if (!(hgt[1] < 1e-8 && hgt[1] > -1e-8)) { print "the tip is not on the plane at the impact: " hgt[1]; exit 1 }
	d = v[2] + 0.5 * v[1]
	if (!(d < 1e-6 && d > -1e-6)) { print "normal velocity " v[1] " before, " v[2] " after: not -e times"; exit 1 }
}
