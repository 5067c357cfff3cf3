# A restitution of the coordinates (0.5 + px) is checked where the impact happens: the ball dropped from py = 1 at px = 1 meets the ground at t = sqrt(2/9.81) = 0.45152, where the restitution is 1.5, and the run stops there naming the event and the value (the start, where it is 1.5 too, is not an impact: the run starts, its rows to t = 0.4 printed, py = 1 - 9.81 0.4^2/2 = 0.2152); from px = 0.25 (restitution 0.75) it bounces up at 0.75 sqrt(2 g).
# setup: sed -n '/^model/,$p' $CASE >$W/ballx.model
# run: export XDG_CACHE_HOME=$(realpath $W)/cache; $EOMSIM $W/ballx.model --t-end 1 --method lagrange --q0 1,1
# status: 1
# stderr: the restitution of event bounce is 1.5 here, outside [0, 1]
# stderr: at t = 0.45152
# stdout:     0.4000             1        0.2152
# then: export XDG_CACHE_HOME=$(realpath $W)/cache; $EOMSIM $W/ballx.model --quiet --method lagrange --q0 0.25,1 --t-end 0.6 --csv $W/b.csv && awk -F, '$8 == "bounce" { n++; v = $5 } END { w = 0.75 * sqrt(2 * 9.81); exit !(n == 2 && v - w < 1e-6 && w - v < 1e-6) }' $W/b.csv
model ballx
coordinates px py
parameters  m=1 g=9.81
body ball mass m
  x = px
  y = py
gravity 0, -g
event bounce when py falling
  impact ball normal 0, 1 restitution 0.5 + px
