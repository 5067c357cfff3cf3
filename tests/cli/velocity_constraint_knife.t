# A knife edge on the plane (a velocity constraint: no sideways slip, -sin(th) dot(x) + cos(th) dot(y) = 0) started by its velocities line at forward speed v = 1 and turning rate w = 2 (y's rate left out and solved: 0) runs on the circle x = (v/w) sin(w t), y = (v/w) (1 - cos(w t)) with th = w t (its multiplier acts at the centre of mass: no torque, no work): both methods within 1e-8 of it at t = 10, the constraint held to 1e-10, and eomgen --check agrees on every cell
# run: $EOMGEN --check $CASE >$W/check.out && $EOMSIM $CASE --t-end 10 --rtol 1e-12 --atol 1e-14 --csv $W/k.csv
# stdout: constraint knife at the end: lagrange |A qd| = 
# then: grep -q '^all 12 cells agree symbolically' $W/check.out
# then: awk -F' = |; ' '/^constraint knife / { if (!($2 + 0 < 1e-10 && $4 + 0 < 1e-10)) bad = 1; n++ } END { exit bad || n != 1 }' $W/stdout
# then: head -1 $W/k.csv | grep -qx 't,x,y,th,x_dot,y_dot,th_dot,T,V,lambda_knife'
# then: for f in $W/k.csv $W/k_tmt.csv; do awk -F, 'function abs(v) { return v < 0 ? -v : v } NR == 2 { if (!($2 == 0 && $3 == 0 && $5 == 1 && abs($6) < 1e-15 && $7 == 2)) exit 1 } END { exit !(NR == 1002 && $1 == 10 && abs($2 - sin(20) / 2) < 1e-8 && abs($3 - (1 - cos(20)) / 2) < 1e-8 && abs($4 - 20) < 1e-8) }' $f || exit 1; done
model knife
coordinates x y th
parameters m=2 J=0.1 v=1 w=2
body b mass m inertia J
  x = x
  y = y
  phi = th
constraint knife velocity -sin(th) * dot(x) + cos(th) * dot(y)
velocities x = v, th = w
