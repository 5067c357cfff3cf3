# A relabelling nearly singular where it is applied stops the run: a free point mass on a line from x = 0 at speed 1 reaches the event at x = 1 at t = 1, where `set x = cos(pi*x) - 1` has dS/dx = -pi sin(pi) = -3.8e-16 (the map folds there) and would set x_dot to -3.8e-16 (T from 0.5 to 7e-32); the 1 x 1 Jacobian scaled by max(|x|, 1) / (|S| + max(|x|, 1)) = 1/3 is -1.3e-16, below 1e-12, so the run stops at the event naming it and the time, whatever the Jacobian's own size.
# setup: sed -n '/^model/,$p' $CASE >$W/fold.model
# run: export XDG_CACHE_HOME=$(realpath $W)/cache; $EOMSIM $W/fold.model --t-end 1.5 --quiet --method lagrange --q0 0 --qd0 1 --csv $W/f.csv
# status: 1
# stderr: the relabelling of event wall (its set line) is not invertible here
# stderr: (lagrange) at t = 1, x = 1, x_dot = 1
# then: ! grep -q wall $W/f.csv
model fold
coordinates x=0
parameters  m=1
body ball mass m
  x = x
  y = 0
event wall when x - 1 rising
  set x = cos(pi*x) - 1
