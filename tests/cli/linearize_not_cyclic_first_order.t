# A coordinate whose column of A vanishes only at the state is not cyclic: the pendulum swinging
# through theta = pi/2 has dF/dtheta = -(g/L) cos(theta) = 0 there, yet its equations depend on
# theta, so x keeps (theta, theta_dot) and no coordinate is said to be left out (the column is
# checked again at a second state, where it is -(g/L) cos(pi/2 + 0.16) = -1.57 for g = 9.81, L = 1).
# run: $EOMSIM pendulum --linearize --q0 1.5707963267948966 --qd0 1 --json $W/lin.json
# stdout: state x = (theta, theta_dot)
# no-stderr: left out
# then: tr -d ' \n' <$W/lin.json | grep -q '"states":\["theta","theta_dot"\]'
