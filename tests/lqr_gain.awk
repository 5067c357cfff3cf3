# lqr_gain.awk: with -v q1, q2, r, tol, succeeds when the gain eomsim printed after "LQR gain K"
# is the double integrator's closed form K = (sqrt(q1/r), sqrt(q2/r + 2 sqrt(q1/r))) to a
# relative tol (used by eomsim_lqr_weights.t).
function rel(x, y) { return (x > y ? x - y : y - x) / (y > 0 ? y : -y) }
next_k { k1 = $1; k2 = $2; next_k = 0; seen = 1 }
/^LQR gain K/ { next_k = 1 }
END {
	e1 = sqrt(q1 / r); e2 = sqrt(q2 / r + 2 * e1)
	printf "K = %.17g %.17g, closed form %.17g %.17g\n", k1, k2, e1, e2 >"/dev/stderr"
	exit !(seen && rel(k1, e1) <= tol && rel(k2, e2) <= tol)
}
