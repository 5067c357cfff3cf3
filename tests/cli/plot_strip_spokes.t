# The rimless wheel's strip draws what the model joins, the hub's two spokes, and no line between the two feet: per snapshot the stance foot S (the origin, a square), the hub H at l = 1 from it, the next foot F = H + l (sin(2 alpha0 - theta - gamma), -cos(2 alpha0 - theta - gamma)) with alpha0 = pi/8, gamma = 0.1 and theta + gamma = atan2 of H - S (theta = 0 at t = 0), 2 l sin(alpha0) from S; the lines are S-H and H-F, two a snapshot, none S-F
# needs: gnuplot apt-get install gnuplot-nox
# setup: sed -n '/^#!awk/,$p' $CASE >$W/check.awk
# run: $EOMSIM rimless --t-end 0.5 --quiet --strip $W/r.png --plot-script $W/r.gp
# then: awk -f $W/check.awk $W/r.gp
# then: [ "$(head -c 4 $W/r.png | tail -c 3)" = PNG ]

The strip's plot: blocks 0 ground, 1 lines (pairs of vertices), 2 centres of mass (the hub), 3
squares (the origin: the stance foot), 4 named points (the next foot); per snapshot in order.
#!awk
BEGIN { nv = nh = ns = np = 0 }
/^plot / { on = 1; next }
!on { next }
/^e$/ { blk++; next }
/^$/ || /NaN/ { next }
blk == 1 { vx[nv] = $1; vy[nv++] = $2 }
blk == 2 { hx[nh] = $1; hy[nh++] = $2 }
blk == 3 { sx[ns] = $1; sy[ns++] = $2 }
blk == 4 { px[np] = $1; py[np++] = $2 }
function near(a, b) { return a - b < 1e-6 && b - a < 1e-6 }
function fail(what) { print what " in snapshot " f; bad = 1 }
function same(i, x, y) { return near(vx[i], x) && near(vy[i], y) }
# the number of lines from (x1, y1) to (x2, y2), either way round
function lines(x1, y1, x2, y2,    i, k) {
	k = 0
	for (i = 0; i + 1 < nv; i += 2)
		k += (same(i, x1, y1) && same(i + 1, x2, y2)) || (same(i, x2, y2) && same(i + 1, x1, y1))
	return k
}
END {
	pi = atan2(0, -1); l = 1; gamma = 0.1; a0 = pi / 8
	if (nh != 8 || ns != 8 || np != 8) { print nh " hubs, " ns " squares, " np " feet, " nv / 2 " lines"; exit 1 }
	for (f = 0; f < 8; f++) {
		dx = hx[f] - sx[f]; dy = hy[f] - sy[f]
		if (!near(dx * dx + dy * dy, l * l)) fail("the hub not at l from the stance foot")
		tg = atan2(dx, dy)              # theta + gamma
		if (f == 0 && !near(tg, gamma)) fail("theta not 0 at t = 0")
		fx = hx[f] + l * sin(2 * a0 - tg); fy = hy[f] - l * cos(2 * a0 - tg)
		if (!near(px[f], fx) || !near(py[f], fy)) fail("the next foot at " px[f] " " py[f] ", want " fx " " fy)
		if (!near((fx - sx[f]) ^ 2 + (fy - sy[f]) ^ 2, (2 * l * sin(a0)) ^ 2)) fail("the feet not 2 l sin(alpha0) apart")
		if (lines(sx[f], sy[f], fx, fy)) fail("a line between the two feet")
		if (lines(sx[f], sy[f], hx[f], hy[f]) != 1) fail("no spoke from the hub to the stance foot")
		if (lines(hx[f], hy[f], fx, fy) != 1) fail("no spoke from the hub to the next foot")
	}
	if (nv != 2 * 2 * 8) { print "lines: " nv / 2 ", want 16"; bad = 1 }
	exit bad
}
