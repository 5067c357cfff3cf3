# The functions of 3-D models (rotx, roty, rotz, rot, cross) are names like any other in a planar
# model, which may have been written before there were 3-D models: a rotor's angle rot and a
# parameter cross generate, and the pendulum they make has the frequency sqrt(g/l) of its own.
# run: sed -n '/^model/,$p' $CASE >$W/m.model && $EOMGEN $W/m.model -o $W/out && $EOMGEN --check $W/m.model && $EOMSIM $W/m.model --linearize --q0 0 --method lagrange
# stdout: agree symbolically
# stdout: 0 + 3.1320919526731652i
model names
coordinates rot
parameters cross=1 rotx=9.81
body bob mass 1
  x = cross*sin(rot)
  y = -cross*cos(rot)
gravity 0, -rotx
