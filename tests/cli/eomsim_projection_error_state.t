# A start no state near which satisfies the constraints (the four-bar's loop cannot close when the ground link d = 5 is longer than the other three together) is an error naming the state it started from: positions and velocities as given (at rest: every velocity 0)
# run: $EOMSIM fourbar --set d=5 --t-end 0.1
# status: 1
# stderr: no state near this one satisfies the constraints
# then: grep -q 'at t = 0, th1 = 1, th2 = 0.57944293792002632, th3 = 1.5722232082426175, th1_dot = 0, th2_dot = 0, th3_dot = 0$' $W/stderr
# then: $EOMSIM fourbar --set d=5 --qd0 0.5,-0.25,2 --t-end 0.1 2>&1 | grep -q 'th1_dot = 0.5, th2_dot = -0.25, th3_dot = 2$'
