# eomgen --print of an impact with neither normal nor restitution (this file's model, lines 20-22):
# both of the point's components stop, and the restitution prints as the 0 it is by default; the
# default ground (no ground line) prints as 0, 1; a condition on a velocity prints it as
# x_dot, as F does; the relabelling of one coordinate of two names only that one (a mirror: a relabelling must be invertible).
# run: $EOMGEN --print text $CASE >$W/out.txt
# then: sed -n '/^# the ground/,$p' $W/out.txt >$W/ev.txt && printf '%s\n' '# the ground (through the origin, with this normal) and the events' 'ground 0, 1' 'event land when y falling if x_dot > 0' '  impact tip restitution 0' '  set x = -x' | cmp - $W/ev.txt
# then: $EOMGEN --print latex $CASE >$W/out.tex && grep -qxF '\text{impact of tip, both components}\text{, restitution } 0' $W/out.tex && grep -qxF '\text{ground: } n = \left(0, 1\right)' $W/out.tex
# then: grep -qxF '\text{event land: } y \text{ falls through } 0 \text{ while } \dot{x} > 0' $W/out.tex && grep -qxF 'x^{+} = -x' $W/out.tex
model plastic
coordinates x y
parameters  m=1 g=9.81
body ball mass m
  x = x
  y = y
point tip
  x = x
  y = y
gravity 0, -g

event land when y falling if dot(x) > 0
  impact tip
  set x = -x
