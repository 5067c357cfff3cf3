# README's "Using the runtime library" program, taken from README.md as it stands (the fenced c
# block after that heading), builds against an install with pkg-config and prints the pendulum
# of models/pendulum.model (theta0 = 0.1 at rest, L = 1, g = 9.81) at t = 0.1, ..., 1 with every
# theta within 1e-8 of the exact solution: sin(theta/2) = k cd(w t, k), k = sin(theta0/2),
# w = sqrt(g/L) (energy conservation; cd = cn/dn, Jacobi's functions by the arithmetic-geometric
# mean, Abramowitz and Stegun 16.4).  CVODE at the default rtol 1e-10 is within 4e-10; the
# small-angle solution theta0 cos(w t) is 2e-6 off at t = 1, so the test tells the two apart.
# needs: pkg-config apt-get install pkgconf
# setup: awk '/^## Using the runtime library$/ { s = 1; next } s && p && /^```$/ { exit } p { print } s && /^```c$/ { p = 1 }' README.md >$W/prog.c && [ "$(wc -l <$W/prog.c)" -ge 15 ]
# setup: make -s install B=$B PREFIX=$(realpath $W)/p >$W/make.log
# setup: sed -n '/^function asin/,$p' $CASE >$W/exact.awk
# run: export PKG_CONFIG_PATH=$(realpath $W)/p/lib/pkgconfig && $CC $STRICT $([ "${SANITIZE:-0}" = 1 ] && echo -fsanitize=address,undefined) $W/prog.c $(pkg-config --cflags --libs eomrt) -o $W/prog && $W/prog >$W/out && cat $W/out && awk -f $W/exact.awk $W/out
# stdout: t = 1.0  theta = -0.0999934
# stdout: 10 rows, t = 0.1 k, theta within 1e-8 of the exact solution
function asin(x) { return atan2(x, sqrt(1 - x * x)) }
# The exact theta(t): phi by the AGM's descending recurrence, then cn = cos(phi0),
# dn = cos(phi0) / cos(phi1 - phi0).
function theta(t,   k, m, u, a, b, c, n, N, phi, prev, an) {
	k = sin(0.1 / 2); m = k * k; u = sqrt(9.81 / 1) * t
	a[0] = 1; b = sqrt(1 - m); c[0] = sqrt(m)
	for (N = 0; c[N] > 1e-17 && N < 30; N++) {
		an = (a[N] + b) / 2; c[N + 1] = (a[N] - b) / 2; b = sqrt(a[N] * b); a[N + 1] = an
	}
	phi = 2 ^ N * a[N] * u
	for (n = N; n >= 1; n--) { prev = phi; phi = (phi + asin(c[n] / a[n] * sin(phi))) / 2 }
	return 2 * asin(k * cos(phi) / (cos(phi) / cos(prev - phi)))
}
function abs(x) { return x < 0 ? -x : x }
$1 == "t" && $2 == "=" && $4 == "theta" && $5 == "=" {
	rows++
	if (abs($3 - 0.1 * rows) > 1e-12 || abs($6 - theta($3)) > 1e-8) {
		printf "row %d: t = %s theta = %s, exact %.12f\n", rows, $3, $6, theta($3); bad = 1
	}
	next
}
{ printf "unexpected line: %s\n", $0; bad = 1 }
END { if (!bad && rows == 10) print "10 rows, t = 0.1 k, theta within 1e-8 of the exact solution" }
