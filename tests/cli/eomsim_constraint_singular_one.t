# A model with one constraint whose Jacobian vanishes at the start is told so in the singular: "the constraint 'ring' is redundant or singular"
# run: $EOMSIM $CASE --q0 0,0 --t-end 0.1
# status: 1
# stderr-first: eomsim: error: the constraint 'ring' is redundant or singular: Phi_q has no full row rank ('ring' does not change with q here) (lagrange) at t = 0, x = 0, y = 0, x_dot = 0, y_dot = 0
model bead
coordinates x=1 y=0
parameters m=1 g=9.81 r=1
body b mass m
  x = x
  y = y
gravity 0, -g
constraint ring x^2 + y^2 - r^2
