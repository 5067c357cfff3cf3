# A restitution written with a parameter, given out of [0, 1] by --set: refused before the run, naming the event and the value, before any output; below 0 as well.
# setup: sed -n '/^model/,$p' $CASE >$W/bouncy.model
# run: export XDG_CACHE_HOME=$(realpath $W)/cache; $EOMSIM $W/bouncy.model --t-end 1 --quiet --set e=1.5; echo "status $?" >&2; $EOMSIM $W/bouncy.model --t-end 1 --quiet --set e=-0.25
# status: 1
# stderr: eomsim: error: the restitution of event bounce is 1.5 at these parameters, outside [0, 1]: above 1 the impact would create energy
# stderr: status 1
# stderr: eomsim: error: the restitution of event bounce is -0.25 at these parameters, outside [0, 1]: below 0 the point's constrained velocity would keep its sign
# then: [ ! -s $W/stdout ]
model bouncy
coordinates px=0 py=1
parameters  m=1 g=9.81 e=0.5
body ball mass m
  x = px
  y = py
gravity 0, -g
event bounce when py falling
  impact ball normal 0, 1 restitution e
