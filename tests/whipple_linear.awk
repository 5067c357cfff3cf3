# whipple_linear.awk: the Whipple bicycle's linearized equations M q'' + v C1 q' + (g K0 + v^2 K2) q
# = 0, q = (roll phi, steer delta), from the closed-form expressions of Meijaard, Papadopoulos,
# Ruina & Schwab 2007 (Proc. R. Soc. A 463:1955), appendix A (eqs. A1-A24: the total mass and
# centre of mass, the whole bicycle's inertia about the rear contact, the front assembly's mass,
# centre of mass and inertia about the steering axis, the mechanical trail ratio mu = c cos(lam)
# / w, the gyroscopic coefficients S_R, S_F, S_T and the static moment S_A), independently of
# eomgen: no model is read.
#
# Requires: awk.  Parameters as -v NAME=VALUE (the benchmark's names; the defaults are its
#   table 1), v the speed (or vs="v1 v2 ...", several).
# Produces: with mode=matrices, the lines "M m11 m12 m21 m22", "C1 ...", "K0 ...", "K2 ..."; by
#   default one line per speed: "v re1 im1 re2 im2 re3 im3 re4 im4", the roots of det(M s^2 + v C1
#   s + g K0 + v^2 K2) = 0 (Durand-Kerner on the monic quartic, then Newton on it in complex
#   arithmetic), sorted by real part then imaginary, %.17g.
# Breaks: nothing (a double root, where the iteration converges slowly, is only good to about
#   sqrt(eps): choose speeds away from the bicycle's crossings).
function def(name, value) { if (!(name in P) || P[name] == "") P[name] = value }
function setup(   mT, xT, zT, ITxx, ITxz, ITzz, mA, xA, zA, IAxx, IAxz, IAzz, uA, IAll, IAlx,
                  IAlz, mu, SR, SF, ST, SA, sl, cl, w, c, rR, rF) {
	w = P["w"]; c = P["c"]; rR = P["rR"]; rF = P["rF"]; sl = sin(P["lam"]); cl = cos(P["lam"])
	mT = P["mR"] + P["mB"] + P["mH"] + P["mF"]                                    # (A1)
	xT = (P["xB"] * P["mB"] + P["xH"] * P["mH"] + w * P["mF"]) / mT               # (A2)
	zT = (-rR * P["mR"] + P["zB"] * P["mB"] + P["zH"] * P["mH"] - rF * P["mF"]) / mT
	ITxx = P["IRxx"] + P["IBxx"] + P["IHxx"] + P["IFxx"] + P["mR"] * rR^2 + P["mB"] * P["zB"]^2 \
	       + P["mH"] * P["zH"]^2 + P["mF"] * rF^2                                   # (A3)
	ITxz = P["IBxz"] + P["IHxz"] - P["mB"] * P["xB"] * P["zB"] - P["mH"] * P["xH"] * P["zH"] \
	       + P["mF"] * w * rF                                                       # (A4)
	# IRzz = IRxx, IFzz = IFxx (A5)
	ITzz = P["IRxx"] + P["IBzz"] + P["IHzz"] + P["IFxx"] + P["mB"] * P["xB"]^2 \
	       + P["mH"] * P["xH"]^2 + P["mF"] * w^2                                    # (A6)
	mA = P["mH"] + P["mF"]                                                          # (A7)
	xA = (P["xH"] * P["mH"] + w * P["mF"]) / mA
	zA = (P["zH"] * P["mH"] - rF * P["mF"]) / mA                                    # (A8)
	IAxx = P["IHxx"] + P["IFxx"] + P["mH"] * (P["zH"] - zA)^2 + P["mF"] * (rF + zA)^2   # (A9)
	IAxz = P["IHxz"] - P["mH"] * (P["xH"] - xA) * (P["zH"] - zA) + P["mF"] * (w - xA) * (rF + zA)
	IAzz = P["IHzz"] + P["IFxx"] + P["mH"] * (P["xH"] - xA)^2 + P["mF"] * (w - xA)^2
	uA = (xA - w - c) * cl - zA * sl                                                # (A10)
	IAll = mA * uA^2 + IAxx * sl^2 + 2 * IAxz * sl * cl + IAzz * cl^2               # (A11)
	IAlx = -mA * uA * zA + IAxx * sl + IAxz * cl
	IAlz = mA * uA * xA + IAxz * sl + IAzz * cl
	mu = c / w * cl                                                                 # (A12)
	SR = P["IRyy"] / rR; SF = P["IFyy"] / rF; ST = SR + SF                          # (A13)
	SA = mA * uA + mu * mT * xT                                                     # (A14)
	M11 = ITxx; M12 = IAlx + mu * ITxz; M21 = M12; M22 = IAll + 2 * mu * IAlz + mu^2 * ITzz
	K011 = mT * zT; K012 = -SA; K021 = -SA; K022 = -SA * sl                         # (A18-19)
	K211 = 0; K212 = (ST - mT * zT) / w * cl; K221 = 0; K222 = (SA + SF * sl) / w * cl
	C111 = 0; C112 = mu * ST + SF * cl + ITxz / w * cl - mu * mT * zT               # (A20-23)
	C121 = -(mu * ST + SF * cl); C122 = IAlz / w * cl + mu * (SA + ITzz / w * cl)
}
# p(x) = a(x) * b(x) for quadratics a, b (coefficients [0..2]) into the global r[0..4]
function mul(a0, a1, a2, b0, b1, b2, sign) {
	r[0] += sign * a0 * b0; r[1] += sign * (a0 * b1 + a1 * b0)
	r[2] += sign * (a0 * b2 + a1 * b1 + a2 * b0); r[3] += sign * (a1 * b2 + a2 * b1)
	r[4] += sign * a2 * b2
}
# the monic quartic's value at z = (x, y) into (PX, PY), its derivative into (DX, DY)
function horner(x, y,   k, t) {
	PX = 1; PY = 0; DX = 0; DY = 0
	for (k = 3; k >= 0; k--) {
		t = DX * x - DY * y + PX; DY = DX * y + DY * x + PY; DX = t
		t = PX * x - PY * y + a[k]; PY = PX * y + PY * x; PX = t
	}
}
function roots(v,   g, i, j, it, nx, ny, dx, dy, t, qx, qy, den, k) {
	g = P["g"]
	split("", r)
	for (k = 0; k <= 4; k++) r[k] = 0
	mul(g * K011 + v^2 * K211, v * C111, M11, g * K022 + v^2 * K222, v * C122, M22, 1)
	mul(g * K012 + v^2 * K212, v * C112, M12, g * K021 + v^2 * K221, v * C121, M21, -1)
	for (k = 0; k < 4; k++) a[k] = r[k] / r[4]
	for (i = 0; i < 4; i++) { zx[i] = (0.4 + 0.9 * i) * cos(0.7 + 1.3 * i) * 5; zy[i] = (0.4 + 0.9 * i) * sin(0.7 + 1.3 * i) * 5 }
	for (it = 0; it < 500; it++)
		for (i = 0; i < 4; i++) {
			horner(zx[i], zy[i]); qx = PX; qy = PY
			for (j = 0; j < 4; j++) if (j != i) {
				dx = zx[i] - zx[j]; dy = zy[i] - zy[j]; den = dx * dx + dy * dy
				t = (qx * dx + qy * dy) / den; qy = (qy * dx - qx * dy) / den; qx = t
			}
			zx[i] -= qx; zy[i] -= qy
		}
	for (i = 0; i < 4; i++)
		for (it = 0; it < 5; it++) {
			horner(zx[i], zy[i]); den = DX * DX + DY * DY
			if (den == 0) break
			zx[i] -= (PX * DX + PY * DY) / den; zy[i] -= (PY * DX - PX * DY) / den
		}
	for (i = 0; i < 4; i++) if (zy[i] * zy[i] < 1e-24 * (zx[i] * zx[i] + 1)) zy[i] = 0
	for (i = 0; i < 4; i++) for (j = i + 1; j < 4; j++)
		if (zx[j] < zx[i] || (zx[j] == zx[i] && zy[j] < zy[i])) {
			t = zx[i]; zx[i] = zx[j]; zx[j] = t; t = zy[i]; zy[i] = zy[j]; zy[j] = t
		}
	printf "%.17g", v
	for (i = 0; i < 4; i++) printf " %.17g %.17g", zx[i], zy[i]
	printf "\n"
}
BEGIN {
	P["w"] = w; P["c"] = c; P["lam"] = lam; P["g"] = g; P["rR"] = rR; P["mR"] = mR; P["IRxx"] = IRxx
	P["IRyy"] = IRyy; P["xB"] = xB; P["zB"] = zB; P["mB"] = mB; P["IBxx"] = IBxx; P["IByy"] = IByy
	P["IBzz"] = IBzz; P["IBxz"] = IBxz; P["xH"] = xH; P["zH"] = zH; P["mH"] = mH; P["IHxx"] = IHxx
	P["IHyy"] = IHyy; P["IHzz"] = IHzz; P["IHxz"] = IHxz; P["rF"] = rF; P["mF"] = mF
	P["IFxx"] = IFxx; P["IFyy"] = IFyy
	def("w", 1.02); def("c", 0.08); def("lam", atan2(0, -1) / 10); def("g", 9.81); def("rR", 0.3)
	def("mR", 2); def("IRxx", 0.0603); def("IRyy", 0.12); def("xB", 0.3); def("zB", -0.9)
	def("mB", 85); def("IBxx", 9.2); def("IByy", 11); def("IBzz", 2.8); def("IBxz", 2.4)
	def("xH", 0.9); def("zH", -0.7); def("mH", 4); def("IHxx", 0.05892); def("IHyy", 0.06)
	def("IHzz", 0.00708); def("IHxz", -0.00756); def("rF", 0.35); def("mF", 3); def("IFxx", 0.1405)
	def("IFyy", 0.28)
	setup()
	if (mode == "matrices") {
		printf "M %.17g %.17g %.17g %.17g\n", M11, M12, M21, M22
		printf "C1 %.17g %.17g %.17g %.17g\n", C111, C112, C121, C122
		printf "K0 %.17g %.17g %.17g %.17g\n", K011, K012, K021, K022
		printf "K2 %.17g %.17g %.17g %.17g\n", K211, K212, K221, K222
		exit
	}
	if (vs == "") vs = v
	n = split(vs, list, " ")
	for (k = 1; k <= n; k++) roots(list[k] + 0)
}
