# eomgen --check warns at a guard whose canonical form has no coordinate (it never crosses zero):
# 'one' is sin^2 + cos^2 = 1 whatever px (the canonical form, not the text, decides), 'two' is
# of parameters only; 'three' moves and is not warned about.  A warning leaves the status 0, and
# generation warns the same.  The line and column are those of each guard in this file.
# run: $EOMGEN --check $CASE
# status: 0
# stderr-first: tests/cli/check_guard_constant.t:20:16: warning: the guard of event 'one' is the constant 1: it never crosses zero, so the event never happens
# stderr: tests/cli/check_guard_constant.t:22:16: warning: the guard of event 'two' does not depend on the coordinates: it is constant during a run, so the event never happens
# no-stderr: 'three'
# then: $EOMGEN $CASE -o $W/out 2>$W/gen.err && grep -c 'warning: the guard of event' $W/gen.err | grep -qx 2
model guards
coordinates px py
parameters  m=1 g=9.81 h=2
body ball mass m
  x = px
  y = py
gravity 0, -g

# the events
event one when sin(px)^2 + cos(px)^2 falling
  impact ball normal 0, 1
event two when h - 1 rising
  set px = -px
event three when py - h falling
  set py = 2*h - py
