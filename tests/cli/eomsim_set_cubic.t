# A relabelling that depends on q and is invertible where it is applied runs, the velocity through its Jacobian: a free point mass on a line from x = 0 at speed 1 reaches x = 1 at t = 1, where `set x = x^3 - 3` gives x = -2 and x_dot = 3 x^2 x_dot = 3 (T from 1/2 to 9/2); it then moves at 3, so at t = 1.5 x = -2 + 3/2 = -1/2, before it comes back to x = 1 (at t = 2).
# setup: sed -n '/^model/,$p' $CASE >$W/cubic.model
# run: export XDG_CACHE_HOME=$(realpath $W)/cache; $EOMSIM $W/cubic.model --t-end 1.5 --quiet --method lagrange --q0 0 --qd0 1 --csv $W/c.csv
# then: head -n 1 $W/c.csv | grep -qx 't,x,x_dot,T,V,event,origin_x,origin_y'
# then: awk -F, 'function d(a, b) { return a < b ? b - a : a - b } $6 == "wall" { n++; if (n == 1) ok1 = d($1, 1) < 1e-9 && d($2, 1) < 1e-9 && d($3, 1) < 1e-12; if (n == 2) ok2 = d($1, 1) < 1e-9 && d($2, -2) < 1e-8 && d($3, 3) < 1e-8 && d($4, 4.5) < 1e-7 } END { exit !(n == 2 && ok1 && ok2 && d($1, 1.5) < 1e-12 && d($2, -0.5) < 1e-8 && d($3, 3) < 1e-8) }' $W/c.csv
model cubic
coordinates x=0
parameters  m=1
body ball mass m
  x = x
  y = 0
event wall when x - 1 rising
  set x = x^3 - 3
