# A relabelling whose Jacobian depends on q is checked when its event fires: `set y = x*y` at y = 0 has S_q's row (y, x), singular where x = 0, so from x = 0 the run stops at the event (t = sqrt(2/9.81) = 0.45152 after a fall from y = 1), naming it; from x = 0.5 it maps the velocity through the Jacobian (y_dot becomes 0.5 y_dot).
# setup: sed -n '/^model/,$p' $CASE >$W/relab.model
# run: export XDG_CACHE_HOME=$(realpath $W)/cache; $EOMSIM $W/relab.model --t-end 0.6 --quiet --method lagrange --q0 0,1
# status: 1
# stderr: the relabelling of event level (its set line) is not invertible here
# stderr: at t = 0.45152
# then: export XDG_CACHE_HOME=$(realpath $W)/cache; $EOMSIM $W/relab.model --t-end 0.6 --quiet --method lagrange --q0 0.5,1 --csv $W/r.csv && awk -F, '$8 == "level" { n++; v = $5 } END { w = -sqrt(2 * 9.81) / 2; exit !(n == 2 && v - w < 1e-6 && w - v < 1e-6) }' $W/r.csv
model relab
coordinates x y
parameters  m=1 g=9.81
body ball mass m
  x = x
  y = y + 10
gravity 0, -g
event level when y falling
  set y = x*y
