# bicycle_modes.awk: the roll of a simulated bicycle against the benchmark's eigenvalues.
#
# Reads eomsim's CSV (t in column 1, the roll phi in column COL, default 6) and fits, by linear
# least squares, phi(t) = a e^(capsize t) + b e^(castor t) + e^(s t) (c cos(w t) + d sin(w t)):
# the four modes of the linearized bicycle at 5 m/s, whose eigenvalues are Meijaard et al.
# 2007's (Proc. R. Soc. A 463:1955, table 2: capsize -0.322866429004, castor -14.0783896928,
# weave -0.775341882196 +- 4.464867713788i).  Prints the residual's RMS relative to the largest
# |phi| with the published weave, then the weave's decay rate s and frequency w that fit best
# (s scanned with w published, then w with that s).  A nonlinear run from a small roll is a sum
# of those modes to the order of its amplitude: its best s and w are the published ones.
function fit(s, w,    i, j, k, r, f, A, y, x, piv, t, m, res, sum) {
	for (i = 1; i <= 4; i++) { y[i] = 0; for (j = 1; j <= 4; j++) A[i, j] = 0 }
	for (k = 1; k <= n; k++) {
		t = T[k]
		f[1] = exp(-0.322866429004 * t); f[2] = exp(-14.0783896928 * t)
		f[3] = exp(s * t) * cos(w * t); f[4] = exp(s * t) * sin(w * t)
		for (i = 1; i <= 4; i++) {
			y[i] += f[i] * P[k]
			for (j = 1; j <= 4; j++) A[i, j] += f[i] * f[j]
		}
	}
	# Gaussian elimination with partial pivoting
	for (i = 1; i <= 4; i++) {
		piv = i
		for (r = i + 1; r <= 4; r++) if ((A[r, i] < 0 ? -A[r, i] : A[r, i]) > (A[piv, i] < 0 ? -A[piv, i] : A[piv, i])) piv = r
		for (j = 1; j <= 4; j++) { t = A[i, j]; A[i, j] = A[piv, j]; A[piv, j] = t }
		t = y[i]; y[i] = y[piv]; y[piv] = t
		for (r = i + 1; r <= 4; r++) {
			m = A[r, i] / A[i, i]
			for (j = i; j <= 4; j++) A[r, j] -= m * A[i, j]
			y[r] -= m * y[i]
		}
	}
	for (i = 4; i >= 1; i--) {
		x[i] = y[i]
		for (j = i + 1; j <= 4; j++) x[i] -= A[i, j] * x[j]
		x[i] /= A[i, i]
	}
	sum = 0
	for (k = 1; k <= n; k++) {
		t = T[k]
		res = P[k] - x[1] * exp(-0.322866429004 * t) - x[2] * exp(-14.0783896928 * t) \
			- exp(s * t) * (x[3] * cos(w * t) + x[4] * sin(w * t))
		sum += res * res
	}
	return sqrt(sum / n)
}
BEGIN { FS = ","; if (!COL) COL = 6 }
NR > 1 { n++; T[n] = $1; P[n] = $COL; a = $COL < 0 ? -$COL : $COL; if (a > big) big = a }
END {
	S = -0.775341882196; W = 4.464867713788
	printf "residual %.3g\n", fit(S, W) / big
	best = 1e300
	for (s = -0.900; s <= -0.650; s += 0.0005) { r = fit(s, W); if (r < best) { best = r; bs = s } }
	best = 1e300
	for (w = 4.35; w <= 4.58; w += 0.0005) { r = fit(bs, w); if (r < best) { best = r; bw = w } }
	printf "weave %.4f %.4f\n", bs, bw
}
