# The rolling disk's steady circular motion against its closed form: at lean theta = 0.3 and turning rate Omega = 3 rad/s the spin that the hand derivation below gives (the velocities line sets psi_dot, theta_dot and phi_dot, the centre's rates solved from the constraints) keeps theta constant to 1e-8 and the centre on its circle of radius r w3 / Omega (about (0, r w3 / Omega)) to 1e-6 over 10 s; the normal force lambda_coin is m g, the forward friction lambda_coin_1 is 0 and the friction across lambda_coin_2 is m Omega V (the centripetal force); the contact height and the no-slip rows hold to 1e-10 at the end
# run: set -- $(awk 'BEGIN { r = 0.1; g = 9.81; th = 0.3; W = 3; w3 = (r/4*W*W*sin(th)*cos(th) - g*sin(th)) / (1.5*r*W*cos(th)); printf "%.17g %.17g %.17g\n", w3 - W*sin(th), r*cos(th), w3 }'); echo "$3" >$W/w3; $EOMSIM rolling_disk --q0 0,0,$2,0,0.3,0 --set Omega=3,spin=$1 --t-end 10 --rtol 1e-12 --atol 1e-14 --csv $W/d.csv
# stdout: constraint coin at the end: lagrange |phi| = 
# stdout: constraint coin_1 at the end: lagrange |A qd| = 
# stdout: constraint coin_2 at the end: lagrange |A qd| = 
# then: awk -F' = |, |; ' '/^constraint coin / { if (!($2 + 0 < 1e-10 && $4 + 0 < 1e-10 && $6 + 0 < 1e-10 && $8 + 0 < 1e-10 && NF == 8)) bad = 1; n++ } /^constraint coin_/ { if (!($2 + 0 < 1e-10 && $4 + 0 < 1e-10 && NF == 4)) bad = 1; n++ } END { exit bad || n != 3 }' $W/stdout
# then: head -1 $W/d.csv | grep -qx 't,x,y,z,psi,theta,phi,x_dot,y_dot,z_dot,psi_dot,theta_dot,phi_dot,T,V,lambda_coin,lambda_coin_1,lambda_coin_2'
# then: awk -F, -v w3="$(cat $W/w3)" 'function abs(v) { return v < 0 ? -v : v } BEGIN { r = 0.1; W = 3; m = 0.01; g = 9.81; rho = r * w3 / W } NR > 1 { d = abs(sqrt($2^2 + ($3 - rho)^2) - abs(rho)); if (d > md) md = d; t = abs($6 - 0.3); if (t > mt) mt = t; l = abs($16 - m*g) + abs($17) + abs($18 - m*W*r*w3); if (l > ml) ml = l } END { exit !(NR == 1002 && $1 == 10 && md < 1e-6 && mt < 1e-8 && ml < 1e-9) }' $W/d.csv

The closed form, by hand.  Frame: e3 up, e1 = rotz(psi) x (forward), e2 = rotz(psi) y.  The model's
R = rotz(psi) rotx(theta) roty(phi) puts the axis at a = cos(theta) e2 + sin(theta) e3; the unit
vector towards the ground's side in the disk's plane is u = cos(theta) e3 - sin(theta) e2, the
contact is G - r u, and the angular velocity is w = psi_dot e3 + theta_dot e1 + phi_dot a.
Steady motion: theta_dot = 0, psi_dot = Omega and phi_dot constant.  With a x u = e1 and
e3 x u = sin(theta) e1, rolling gives v_G = r w x u = r w3 e1, w3 = w.a = phi_dot + Omega sin(theta):
the centre moves at V = r w3 along e1, which turns at Omega, so on a circle of radius V / Omega
about G + (V / Omega) e2, with acceleration Omega V e2.  Forces at the contact: N e3 + f, with
N = m g (the height is constant) and f = m Omega V e2.  Angular momentum about G:
H = I_a w3 a + I_d Omega cos(theta) u (w - w3 a = Omega (e3 - sin(theta) a) = Omega cos(theta) u),
fixed in the turning frame, so dH/dt = Omega e3 x H = (-I_a w3 Omega cos(theta)
+ I_d Omega^2 sin(theta) cos(theta)) e1, and the moment (-r u) x (N e3 + f) = m r (g sin(theta)
+ Omega V cos(theta)) e1.  Equal, with I_a = m r^2/2, I_d = m r^2/4 and V = r w3:
    (r/4) Omega^2 sin(theta) cos(theta) - (3/2) r Omega w3 cos(theta) = g sin(theta),
so w3 = ((r/4) Omega^2 sin(theta) cos(theta) - g sin(theta)) / ((3/2) r Omega cos(theta)) and
phi_dot = w3 - Omega sin(theta); the initial height is z = r cos(theta).
