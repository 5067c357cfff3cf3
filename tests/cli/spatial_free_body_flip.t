# A free asymmetric body in zero gravity (tests/spatial/free_body.model, I1 < I2 < I3, angles z-y-x) spun nearly about its intermediate axis, w = (0.01, 2, 0.01) in body axes: over 100 s its energy and its world-frame angular momentum L = R I w (both from the CSV's q and qd by the program below) stay within 1e-9 relative, and its body-y rate w2 flips sign every 2 K(k) / lambda (Landau-Lifshitz sec. 37, K by the arithmetic-geometric mean), measured from the interpolated sign changes, within 1e-4 relative; the start (roll c = pi/2, the spin axis near the world's z) keeps the pitch b within [-0.4, 0.6], far from the angles' singularity at b = pi/2 that a spin about the world's y would cross
# setup: sed -n '/^# start.awk/,/^# end start.awk/p' $CASE >$W/start.awk && sed -n '/^# check.awk/,$p' $CASE >$W/check.awk && awk -f $W/start.awk >$W/start
# run: set -- $(cat $W/start) && $EOMSIM tests/spatial/free_body.model --method both --q0 0,0,0,0,0.1,1.5707963267948966 --qd0 0,0,0,$1,$2,$3 --t-end 100 --every 0.01 --rtol 1e-12 --atol 1e-14 --csv $W/f.csv --quiet
# then: for f in $W/f.csv $W/f_tmt.csv; do awk -F, -v I1=0.1 -v I2=0.2 -v I3=0.25 -v m=1.5 -v flip=$(cut -d' ' -f4 $W/start) -f $W/check.awk $f || exit 1; done

# start.awk: the angle rates for the body rates w at a = 0, b = 0.1, c = pi/2, and the closed
# form's flip interval.  R = rotz(a) roty(b) rotx(c), so w (body axes) = Rx(c)^T (Ry(b)^T (0, 0,
# a_dot) + (0, b_dot, 0)) + (c_dot, 0, 0), that is
#   w1 = c_dot - sin b a_dot,  w2 = cos c b_dot + sin c cos b a_dot,  w3 = -sin c b_dot + cos c cos b a_dot,
# inverted: b_dot = cos c w2 - sin c w3, a_dot = (sin c w2 + cos c w3) / cos b, c_dot = w1 + sin b a_dot.
# E = 1/2 sum I_i w_i^2, L^2 = sum (I_i w_i)^2; for L^2 > 2 E I2 (else I1 and I3 swap)
# lambda = sqrt((I3 - I2)(L^2 - 2 E I1) / (I1 I2 I3)), k^2 = (I2 - I1)(2 E I3 - L^2) / ((I3 - I2)(L^2 - 2 E I1)),
# and w2 ~ sn(lambda t, k) changes sign every 2 K(k) / lambda, K(k) = pi / (2 agm(1, sqrt(1 - k^2))).
# Prints a_dot, b_dot, c_dot, the flip interval, E, |L|, lambda, k^2 (the last five as in
# tests/spatial/closed_forms.txt: free_flip_2K = 16.0435554192).
function agm(x, y,  t, i) { for (i = 0; i < 60; i++) { t = (x + y) / 2; y = sqrt(x * y); x = t } return x }
BEGIN {
	I1 = 0.1; I2 = 0.2; I3 = 0.25; w1 = 0.01; w2 = 2; w3 = 0.01; b = 0.1; c = 1.5707963267948966
	cb = cos(b); sb = sin(b); cc = cos(c); sc = sin(c)
	bd = cc * w2 - sc * w3; ad = (sc * w2 + cc * w3) / cb; cd = w1 + sb * ad
	E = (I1 * w1 * w1 + I2 * w2 * w2 + I3 * w3 * w3) / 2
	L2 = (I1 * w1)^2 + (I2 * w2)^2 + (I3 * w3)^2
	if (L2 < 2 * E * I2) { t = I1; I1 = I3; I3 = t }
	lam = sqrt((I3 - I2) * (L2 - 2 * E * I1) / (I1 * I2 * I3))
	k2 = (I2 - I1) * (2 * E * I3 - L2) / ((I3 - I2) * (L2 - 2 * E * I1))
	K = 3.141592653589793 / (2 * agm(1, sqrt(1 - k2)))
	printf "%.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n", ad, bd, cd, 2 * K / lam, E, sqrt(L2), lam, k2
}
# end start.awk

# check.awk: per row of the CSV (t, x, y, z, a, b, c, their rates, T, V), w from q and qd as
# above, E = 1/2 sum I_i w_i^2 + 1/2 m |v|^2 and L = Rz(a) Ry(b) Rx(c) (I1 w1, I2 w2, I3 w3)
# against the first row's; the interpolated times where w2 changes sign, their mean interval
# against flip; the pitch b within [-0.4, 0.6].
function abs(v) { return v < 0 ? -v : v }
NR > 1 {
	if ($6 < bmin) bmin = $6; if ($6 > bmax) bmax = $6
	a = $5; b = $6; c = $7; ad = $11; bd = $12; cd = $13
	sa = sin(a); ca = cos(a); sb = sin(b); cb = cos(b); sc = sin(c); cc = cos(c)
	w1 = cd - sb * ad; w2 = cc * bd + sc * cb * ad; w3 = -sc * bd + cc * cb * ad
	e = (I1 * w1 * w1 + I2 * w2 * w2 + I3 * w3 * w3 + m * ($8 * $8 + $9 * $9 + $10 * $10)) / 2
	v1 = I1 * w1; v2 = I2 * w2; v3 = I3 * w3
	u1 = v1; u2 = cc * v2 - sc * v3; u3 = sc * v2 + cc * v3
	r1 = cb * u1 + sb * u3; r2 = u2; r3 = -sb * u1 + cb * u3
	L1 = ca * r1 - sa * r2; L2 = sa * r1 + ca * r2; L3 = r3
	if (NR == 2) { e0 = e; M1 = L1; M2 = L2; M3 = L3; n0 = sqrt(L1 * L1 + L2 * L2 + L3 * L3) }
	de = abs(e / e0 - 1); if (de > mde) mde = de
	dl = sqrt((L1 - M1)^2 + (L2 - M2)^2 + (L3 - M3)^2) / n0; if (dl > mdl) mdl = dl
	if (NR > 2 && (pw < 0) != (w2 < 0)) { tc = pt + ($1 - pt) * pw / (pw - w2); if (!k) first = tc; last = tc; k++ }
	pw = w2; pt = $1; rows++
}
END {
	T = (last - first) / (k - 1); ef = abs(T / flip - 1)
	printf "  %s: over %g s |E/E0 - 1| <= %.3g, |L - L0|/|L0| <= %.3g; %d flips of w2, every %.10g s, closed form 2K(k)/lambda %.10g, relative %.3g; b within [%.3g, %.3g]\n", FILENAME, $1, mde, mdl, k, T, flip, ef, bmin, bmax > "/dev/stderr"
	exit !(bmin > -0.4 && bmax < 0.6 && rows == 10001 && $1 == 100 && mde < 1e-9 && mdl < 1e-9 && k >= 5 && ef < 1e-4)
}
