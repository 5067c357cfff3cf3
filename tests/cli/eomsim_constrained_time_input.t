# A constrained model's forces get the time and the --input laws as a free model's do: a pendulum written as a bob at (x, y) on the constraint x^2 + y^2 = l^2, driven by F0*sin(w*t) and an input F on x, follows the same pendulum in one coordinate th (x = l sin th, y = -l cos th, the drive's generalized force (F0 sin(w t) + F) l cos th) to 1e-8, with CVODE (projected) and with RK4, by both methods.
# setup: sed -n '/^model pend_xy/,/^# end/p' $CASE >$W/pend_xy.model && sed -n '/^model pend_th/,/^# end/p' $CASE >$W/pend_th.model && sed -n '/^#!/,$p' $CASE >$W/same.sh
# run: $EOMSIM $W/pend_xy.model --no-cache --t-end 2 --rtol 1e-12 --atol 1e-14 --csv $W/c.csv
# stdout: integrator CVODE (BDF projected onto the constraints
# then: $EOMSIM $W/pend_th.model --no-cache --t-end 2 --rtol 1e-12 --atol 1e-14 --csv $W/u.csv >/dev/null && sh $W/same.sh $W/c.csv $W/u.csv && sh $W/same.sh $W/c_tmt.csv $W/u_tmt.csv
# then: $EOMSIM $W/pend_xy.model --no-cache --t-end 2 --integrator rk4 --step 1e-3 --csv $W/cr.csv >/dev/null && $EOMSIM $W/pend_th.model --no-cache --t-end 2 --integrator rk4 --step 1e-3 --csv $W/ur.csv >/dev/null && sh $W/same.sh $W/cr.csv $W/ur.csv && sh $W/same.sh $W/cr_tmt.csv $W/ur_tmt.csv
# then: $EOMSIM $W/pend_xy.model --no-cache --t-end 2 --rtol 1e-12 --atol 1e-14 --set F0=0 --input 'F=1.5*cos(2*t) - 0.4*t' --csv $W/ci.csv >/dev/null && $EOMSIM $W/pend_th.model --no-cache --t-end 2 --rtol 1e-12 --atol 1e-14 --set F0=0 --input 'F=1.5*cos(2*t) - 0.4*t' --csv $W/ui.csv >/dev/null && sh $W/same.sh $W/ci.csv $W/ui.csv && sh $W/same.sh $W/ci_tmt.csv $W/ui_tmt.csv
# then: $EOMSIM $W/pend_xy.model --no-cache --t-end 2 --integrator rk4 --step 1e-3 --set F0=0 --input 'F=1.5*cos(2*t) - 0.4*t' --csv $W/cri.csv >/dev/null && $EOMSIM $W/pend_th.model --no-cache --t-end 2 --integrator rk4 --step 1e-3 --set F0=0 --input 'F=1.5*cos(2*t) - 0.4*t' --csv $W/uri.csv >/dev/null && sh $W/same.sh $W/cri.csv $W/uri.csv
# then: $EOMSIM $W/pend_th.model --no-cache --t-end 2 --rtol 1e-12 --atol 1e-14 --set F0=0 --csv $W/un.csv >/dev/null && ! sh $W/same.sh $W/c.csv $W/un.csv 2>/dev/null && ! sh $W/same.sh $W/ci.csv $W/un.csv 2>/dev/null

model pend_xy
coordinates x=0.5 y=-0.8660254037844386
parameters m=1.3 l=1 g=9.81 F0=2 w=3
inputs F
body bob mass m
  x = x
  y = y
gravity 0, -g
force x F0*sin(w*t) + F
constraint rod x^2 + y^2 - l^2
# end

model pend_th
coordinates th=0.5235987755982988
parameters m=1.3 l=1 g=9.81 F0=2 w=3
inputs F
body bob mass m
  x = l*sin(th)
  y = -l*cos(th)
gravity 0, -g
force th (F0*sin(w*t) + F)*l*cos(th)
# end

#!/bin/sh
# same.sh C.csv U.csv: the rows of pend_xy (t,x,y,x_dot,y_dot,T,V,lambda_rod) against those of
# pend_th (t,th,th_dot,T,V) mapped through x = l sin th, y = -l cos th (l = 1): every column to
# 1e-8, over more than 100 rows of the same times.
paste -d, "$1" "$2" | awk -F, '
function a(v) { return v < 0 ? -v : v }
function d(u, v) { if (a(u - v) > m) m = a(u - v) }
NR == 1 { if ($1 != "t" || $2 != "x" || $10 != "th") bad = 1; next }
{
	th = $10; w = $11
	if (a($1 - $9) > 1e-12) bad = 1
	d($2, sin(th)); d($3, -cos(th)); d($4, cos(th) * w); d($5, sin(th) * w)
	d($6, $12); d($7, $13)
}
END {
	printf "largest difference %g over %d rows\n", m, NR - 1 >"/dev/stderr"
	exit !(!bad && NR > 100 && m < 1e-8)
}'
