# A restitution written with a parameter is checked before the run starts: at its default e = 2 the run is refused, naming the event and the value, before any output (no table, no CSV); at e = 1 and e = 0.5 the ball runs through its first bounce.
# setup: sed -n '/^model/,$p' $CASE >$W/bouncy.model
# run: export XDG_CACHE_HOME=$(realpath $W)/cache; $EOMSIM $W/bouncy.model --t-end 1 --quiet --csv $W/b.csv
# status: 1
# stderr: eomsim: error: the restitution of event bounce is 2 at these parameters, outside [0, 1]: above 1 the impact would create energy
# then: [ ! -s $W/stdout ] && [ ! -e $W/b.csv ] && [ ! -e $W/b_tmt.csv ]
# then: export XDG_CACHE_HOME=$(realpath $W)/cache; $EOMSIM $W/bouncy.model --t-end 0.6 --quiet --set e=1 >/dev/null && $EOMSIM $W/bouncy.model --t-end 0.6 --quiet --set e=0.5 >/dev/null
model bouncy
coordinates px=0 py=1
parameters  m=1 g=9.81 e=2
body ball mass m
  x = px
  y = py
gravity 0, -g
event bounce when py falling
  impact ball normal 0, 1 restitution e
