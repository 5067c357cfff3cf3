# The biped's strip still draws its two legs: per snapshot the stance foot S (the origin, a square) to the stance leg's centre C1 at the midpoint of S and the hip H, l = 1 from S, on to H, and the hip to the swing leg's centre C2 at the midpoint of H and the toe T, l from H, on to T; four lines a snapshot, none from foot to hip, hip to toe or foot to toe
# needs: gnuplot apt-get install gnuplot-nox
# setup: sed -n '/^#!awk/,$p' $CASE >$W/check.awk
# run: $EOMSIM biped --set gamma=0.03 --q0 -0.2,-0.2 --qd0 0.8,-0.6 --t-end 0.5 --quiet --strip $W/b.png --plot-script $W/b.gp
# then: awk -f $W/check.awk $W/b.gp
# then: ! grep -q 'not to each other' $W/b.gp

The strip's plot: blocks 0 ground, 1 lines (pairs of vertices), 2 centres of mass (stance, hip,
swing), 3 squares (the origin: the stance foot), 4 named points (the toe); per snapshot in order.
#!awk
BEGIN { nv = nc = ns = np = 0 }
/^plot / { on = 1; next }
!on { next }
/^e$/ { blk++; next }
/^$/ || /NaN/ { next }
blk == 1 { vx[nv] = $1; vy[nv++] = $2 }
blk == 2 { cx[nc] = $1; cy[nc++] = $2 }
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
	if (nc != 24 || ns != 8 || np != 8 || nv != 2 * 4 * 8) { print nc " centres, " ns " squares, " np " toes, " nv / 2 " lines"; exit 1 }
	for (f = 0; f < 8; f++) {
		s1 = sx[f]; s2 = sy[f]; a1 = cx[3 * f]; a2 = cy[3 * f]; h1 = cx[3 * f + 1]; h2 = cy[3 * f + 1]
		b1 = cx[3 * f + 2]; b2 = cy[3 * f + 2]; t1 = px[f]; t2 = py[f]
		if (!near((h1 - s1) ^ 2 + (h2 - s2) ^ 2, 1)) fail("the hip not at l from the stance foot")
		if (!near((t1 - h1) ^ 2 + (t2 - h2) ^ 2, 1)) fail("the toe not at l from the hip")
		if (!near(a1, (s1 + h1) / 2) || !near(a2, (s2 + h2) / 2)) fail("the stance centre off the leg's middle")
		if (!near(b1, (h1 + t1) / 2) || !near(b2, (h2 + t2) / 2)) fail("the swing centre off the leg's middle")
		if (lines(s1, s2, a1, a2) != 1 || lines(a1, a2, h1, h2) != 1) fail("no stance leg")
		if (lines(h1, h2, b1, b2) != 1 || lines(b1, b2, t1, t2) != 1) fail("no swing leg")
		if (lines(s1, s2, h1, h2) || lines(h1, h2, t1, t2) || lines(s1, s2, t1, t2)) fail("a line across a leg or between the feet")
	}
	exit bad
}
