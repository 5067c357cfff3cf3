# A set of constraints without full row rank at the initial state is an error naming them and the state.
# run: $EOMSIM fourbar --q0 0,0,0 --t-end 0.1
# status: 1
# stderr-first: eomsim: error: the constraints 'loop_x', 'loop_y' are redundant or singular: Phi_q has no full row rank ('loop_x' does not change with q here) (lagrange) at t = 0, th1 = 0, th2 = 0, th3 = 0, th1_dot = 0, th2_dot = 0, th3_dot = 0
