# A free rigid body with products of inertia (tests/models/freebody.model: the full tensor J = [[I1, I12, I31], [I12, I2, I23], [I31, I23, I3]] in body axes, angles z-y-x, no gravity), tumbling from a generic state: over 100 s its energy 1/2 w.J w + 1/2 m |v|^2 and its world angular momentum R J w (from the CSV's q and qd by the program below, w as in spatial_free_body_flip.t) stay within 1e-9 relative and its centre of mass keeps its velocity; the start (mostly a yaw rate) keeps the pitch b within [-0.8, 0.8], away from the angles' singularity at b = pi/2
# setup: sed -n '/^# check.awk/,$p' $CASE >$W/check.awk
# run: $EOMSIM tests/models/freebody.model --method both --q0 0.1,-0.2,0.3,0,0.3,0.2 --qd0 0.5,-0.3,0.2,1.5,0.2,-0.3 --t-end 100 --every 0.01 --rtol 1e-12 --atol 1e-14 --csv $W/f.csv --quiet
# then: for f in $W/f.csv $W/f_tmt.csv; do awk -F, -v m=2 -v I1=0.1 -v I2=0.2 -v I3=0.25 -v I12=0.01 -v I23=-0.02 -v I31=0.015 -f $W/check.awk $f || exit 1; done

# check.awk: per row of the CSV (t, x, y, z, a, b, c, their rates, T, V), R = rotz(a) roty(b)
# rotx(c) and the body rates w1 = c_dot - sin b a_dot, w2 = cos c b_dot + sin c cos b a_dot,
# w3 = -sin c b_dot + cos c cos b a_dot; J w, E and L = Rz(a) Ry(b) Rx(c) J w against the first
# row's, the CoM velocity against the start's (0.5, -0.3, 0.2).
function abs(v) { return v < 0 ? -v : v }
NR > 1 {
	if ($6 < bmin) bmin = $6; if ($6 > bmax) bmax = $6
	a = $5; b = $6; c = $7; ad = $11; bd = $12; cd = $13
	sa = sin(a); ca = cos(a); sb = sin(b); cb = cos(b); sc = sin(c); cc = cos(c)
	w1 = cd - sb * ad; w2 = cc * bd + sc * cb * ad; w3 = -sc * bd + cc * cb * ad
	v1 = I1 * w1 + I12 * w2 + I31 * w3; v2 = I12 * w1 + I2 * w2 + I23 * w3; v3 = I31 * w1 + I23 * w2 + I3 * w3
	e = (w1 * v1 + w2 * v2 + w3 * v3 + m * ($8 * $8 + $9 * $9 + $10 * $10)) / 2
	u1 = v1; u2 = cc * v2 - sc * v3; u3 = sc * v2 + cc * v3
	r1 = cb * u1 + sb * u3; r2 = u2; r3 = -sb * u1 + cb * u3
	L1 = ca * r1 - sa * r2; L2 = sa * r1 + ca * r2; L3 = r3
	if (NR == 2) { e0 = e; M1 = L1; M2 = L2; M3 = L3; n0 = sqrt(L1 * L1 + L2 * L2 + L3 * L3) }
	de = abs(e / e0 - 1); if (de > mde) mde = de
	dl = sqrt((L1 - M1)^2 + (L2 - M2)^2 + (L3 - M3)^2) / n0; if (dl > mdl) mdl = dl
	dv = abs($8 - 0.5) + abs($9 + 0.3) + abs($10 - 0.2); if (dv > mdv) mdv = dv
	rows++
}
END {
	printf "  %s: over %g s |E/E0 - 1| <= %.3g, |L - L0|/|L0| <= %.3g, CoM velocity change %.3g; b within [%.3g, %.3g]\n", FILENAME, $1, mde, mdl, mdv, bmin, bmax > "/dev/stderr"
	exit !(bmin > -0.8 && bmax < 0.8 && rows == 10001 && $1 == 100 && mde < 1e-9 && mdl < 1e-9 && mdv < 1e-9)
}
