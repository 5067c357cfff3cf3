# A rimless wheel rolling in a vertical plane turned by psi about z, on a slope whose 3-D normal is (sin g cos psi, sin g sin psi, cos g): every step releases the origin to the landing foot, so after k steps the origin is k times the chord 2 l sin(alpha0) along the downhill direction (cos g cos psi, cos g sin psi, -sin g), x, y and z, in the CSV's origin columns and the summary
# setup: sed -n '/^model/,$p' $CASE >$W/wheel3.model
# setup: sed -n '/^#!awk/,$p' $CASE | sed -n '/^#!awk/,/^#!model/p' >$W/check.awk
# run: XDG_CACHE_HOME=$(realpath $W)/cache $EOMSIM $W/wheel3.model --steps 4 --t-end 20 --method lagrange --csv $W/w.csv
# stdout: steps (lagrange): 4
# stdout: origin at (
# then: awk -F, -f $W/check.awk $W/w.csv
#!awk
# columns: t, theta, theta_dot, T, V, event, origin_x, origin_y, origin_z; l = 1, alpha0 = pi/8, g = 0.1, psi = 0.7
NR == 1 { if ($7 != "origin_x" || $9 != "origin_z") { print "header " $0; exit 1 } next }
$6 == "step" { n++; if (n % 2 == 0) { k++; ox[k] = $7; oy[k] = $8; oz[k] = $9 } }
END {
	if (k != 4) { print k " steps"; exit 1 }
	c = 2 * sin(atan2(1, 1) / 2); g = 0.1; p = 0.7
	for (i = 1; i <= k; i++) {
		ex = i * c * cos(g) * cos(p); ey = i * c * cos(g) * sin(p); ez = -i * c * sin(g)
		d = (ox[i] - ex) ^ 2 + (oy[i] - ey) ^ 2 + (oz[i] - ez) ^ 2
		if (!(d < 1e-16)) { print "step " i ": origin (" ox[i] ", " oy[i] ", " oz[i] "), expected (" ex ", " ey ", " ez ")"; exit 1 }
	}
}
#!model
model wheel3
coordinates theta=0
parameters m=1 l=1 g=9.81 gamma=0.1 alpha0=pi/8 psi=0.7
body hub mass m
  pos = (l*sin(theta + gamma)*cos(psi), l*sin(theta + gamma)*sin(psi), l*cos(theta + gamma))
point foot
  pos = hub.pos + l*(sin(2*alpha0 - theta - gamma)*cos(psi), sin(2*alpha0 - theta - gamma)*sin(psi), -cos(2*alpha0 - theta - gamma))
gravity 0, 0, -g
ground sin(gamma)*cos(psi), sin(gamma)*sin(psi), cos(gamma)
event step when cos(theta) - cos(2*alpha0 - theta) falling
  impact foot release
  set theta = theta - 2*alpha0
