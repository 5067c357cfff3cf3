# A 3-D strip seen along y (--view xz) of a spherical pendulum (tests/models/spherical.model, l = 1) swinging round the vertical: each snapshot's one line, from the pivot to the bob, is l sin(the rod's angle to y) long, sqrt(1 - (sin th sin ph)^2), at th and ph of the CSV row at its time; the pivot at the origin, the bob at (x, z) = (-sin th cos ph, -cos th) of it
# needs: gnuplot apt-get install gnuplot-nox
# setup: sed -n '/^#!awk/,$p' $CASE >$W/check.awk
# run: XDG_CACHE_HOME=$(realpath $W)/cache $EOMSIM tests/models/spherical.model --qd0 0,2 --t-end 1 --every 0.05 --snapshots 5 --method lagrange --quiet --csv $W/s.csv --strip $W/s.png --view xz --plot-script $W/s.gp
# then: awk -f $W/check.awk $W/s.csv $W/s.gp
# then: grep -q 'view xz' $W/s.gp
#!awk
# the CSV: t, th, ph, ...; the strip's blocks: 0 the grid, 1 the lines, 2 the centres, 3 the origin
BEGIN { nt = nv = nc = ns = 0 }
FNR == NR { if (FNR > 1) { split($0, c, ","); key = sprintf("%.6f", c[1]); th[key] = c[2]; ph[key] = c[3] } next }
/^set label [0-9]+ 't = / { split($0, w, "'"); sub(/^t = /, "", w[2]); sub(/ s$/, "", w[2]); ts[nt++] = sprintf("%.6f", w[2]) }
/^plot / { on = 1; next }
!on { next }
/^e$/ { blk++; next }
/^$/ || /NaN/ { next }
blk == 1 { lx[nv] = $1; ly[nv++] = $2 }
blk == 2 { cx[nc] = $1; cy[nc++] = $2 }
blk == 3 { sx[ns] = $1; sy[ns++] = $2 }
END {
	if (nt != 5 || nv != 10 || nc != 5 || ns != 5) { print nt " times, " nv / 2 " lines, " nc " centres, " ns " squares"; exit 1 }
	for (f = 0; f < 5; f++) {
		k = ts[f]
		if (!(k in th)) { print "no CSV row at t = " k; exit 1 }
		a = th[k]; p = ph[k]
		len = sqrt((lx[2 * f + 1] - lx[2 * f]) ^ 2 + (ly[2 * f + 1] - ly[2 * f]) ^ 2)
		want = sqrt(1 - (sin(a) * sin(p)) ^ 2)
		if (!(len - want < 1e-6 && want - len < 1e-6)) { print "t = " k ": the line is " len " long, l sin of the angle to y is " want; bad = 1 }
		bx = cx[f] - sx[f]; bz = cy[f] - sy[f]
		if (!((bx + sin(a) * cos(p)) ^ 2 + (bz + cos(a)) ^ 2 < 1e-12)) { print "t = " k ": the bob at " bx ", " bz " from the pivot"; bad = 1 }
		if (p * p < 1e-4 && f > 0) { print "t = " k ": ph = " p ", the pendulum does not go round"; bad = 1 }
	}
	exit bad
}
