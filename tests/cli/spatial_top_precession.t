# The heavy symmetric top (tests/spatial/top.model) started in steady precession at the slow root of m g d = Omega (C w3 - A' Omega cos theta), A' = A + m d^2 (theta = 0.4, w3 = 300, theta_dot = 0) keeps theta within 1e-6 of 0.4 over 3 s (more than a precession period) and psi turning at Omega within 1e-9 relative; started with psi_dot 0.05 rad/s off, theta nutates at the exact small-oscillation frequency sqrt(U''(theta_e) / A') of the Routh potential (U'' at the new equilibrium, by the awk program below), measured from its upward crossings of its mean, within 1e-4 relative (the fast-top limit C w3 / A' is 5 % off)
# setup: sed -n '/^# top.awk/,$p' $CASE >$W/top.awk && awk -v dpsi=0 -f $W/top.awk >$W/steady && awk -v dpsi=0.05 -f $W/top.awk >$W/nut
# run: set -- $(cat $W/steady) && $EOMSIM tests/spatial/top.model --method both --q0 0,0.4,0 --qd0 $1,0,$3 --t-end 3 --every 0.001 --rtol 1e-12 --atol 1e-14 --csv $W/s.csv --quiet && set -- $(cat $W/nut) && $EOMSIM tests/spatial/top.model --method both --q0 0,0.4,0 --qd0 $2,0,$3 --t-end 1.5 --every 0.0001 --rtol 1e-12 --atol 1e-14 --csv $W/n.csv --quiet
# then: for f in $W/s.csv $W/s_tmt.csv; do awk -F, -v w=$(cut -d' ' -f1 $W/steady) 'function abs(v) { return v < 0 ? -v : v } NR > 1 { d = abs($3 - 0.4); if (d > dt) dt = d; r = abs($5 / w - 1); if (r > dr) dr = r; n++ } END { rt = abs($2 / ($1 * w) - 1); printf "  %s: steady precession at Omega = %.12g: |theta - 0.4| <= %.3g, psi_dot relative %.3g, psi(T)/T relative %.3g\n", FILENAME, w, dt, dr, rt > "/dev/stderr"; exit !(n == 3001 && $1 == 3 && dt < 1e-6 && dr < 1e-9 && rt < 1e-9) }' $f || exit 1; done
# then: for f in $W/n.csv $W/n_tmt.csv; do awk -F, -v wn=$(cut -d' ' -f4 $W/nut) 'NR == FNR { if (FNR > 1) { s += $3; n++ } next } FNR == 2 { mean = s / n } FNR > 1 { y = $3 - mean; if (FNR > 2 && py < 0 && y >= 0) { tc = pt + ($1 - pt) * (-py) / (y - py); if (!k) first = tc; last = tc; k++ } py = y; pt = $1 } END { w = 2 * 3.141592653589793 * (k - 1) / (last - first); e = w / wn - 1; if (e < 0) e = -e; printf "  %s: nutation %.9g rad/s over %d periods, closed form %.9g, relative %.3g\n", FILENAME, w, k - 1, wn, e > "/dev/stderr"; exit !(k >= 15 && e < 1e-4) }' $f $f || exit 1; done

# top.awk: with -v dpsi=D, the start psi_dot = Omega + D (Omega: the slow steady precession at
# theta0 = 0.4, w3 = 300, the model's parameters) and phi_dot = w3 - psi_dot cos theta0 (so that
# the spin w3 = phi_dot + psi_dot cos theta of the z-x-z angles stays 300); prints Omega,
# psi_dot, phi_dot, the nutation frequency and theta_e.  p_phi = C w3 and p_psi = A' psi_dot
# sin^2 theta0 + C w3 cos theta0 are conserved; Routh's potential is U(theta) = (p_psi - p_phi
# cos theta)^2 / (2 A' sin^2 theta) + m g d cos theta, with theta_e its minimum (Newton on U')
# and w_n^2 = U''(theta_e) / A' (U'' by a central difference of U').  At dpsi = 0 it gives
# tests/spatial/closed_forms.txt's top_nutation_exact, 85.8947384204.
function up(th,  s, f) { s = sin(th); f = pp - pf * cos(th); return f * pf / (Ap * s) - f * f * cos(th) / (Ap * s * s * s) - mgd * s }
BEGIN {
	m = 0.5; g = 9.81; d = 0.04; A = 2e-4; C = 3e-4; th0 = 0.4; w3 = 300
	Ap = A + m * d * d; mgd = m * g * d; c0 = cos(th0)
	Om = (C * w3 - sqrt(C * C * w3 * w3 - 4 * Ap * c0 * mgd)) / (2 * Ap * c0)
	psid = Om + dpsi
	pf = C * w3; pp = Ap * psid * sin(th0)^2 + C * w3 * c0
	th = th0; h = 1e-5
	for (i = 0; i < 50; i++) { u2 = (up(th + h) - up(th - h)) / (2 * h); th -= up(th) / u2 }
	u2 = (up(th + h) - up(th - h)) / (2 * h)
	printf "%.17g %.17g %.17g %.17g %.17g\n", Om, psid, w3 - psid * c0, sqrt(u2 / Ap), th
}
