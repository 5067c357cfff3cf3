# Two hanging pendulums with the torque on the first only: the second's undamped mode, +-i sqrt(g/L2), cannot be moved, so --lqr-q/--lqr-r refuse with that eigenvalue and the combination of the second's state, print no gain and write no JSON; --linearize alone says "stabilisable: no"; the pair is refused with equal lengths (a double eigenvalue) and with L2 = 0.3
# (|A|_1 = g/L2 = 32.7, the coefficient of th2_dot 1/sqrt(g/L2): the left eigenvector by hand)
# setup: sed -n '/^model pendulums/,$p' $CASE >$W/p.model
# run: export XDG_CACHE_HOME=$(realpath $W)/cache; $EOMSIM $W/p.model --linearize --q0 0,0 --lqr-q 1,1,1,1 --lqr-r 1 --json $W/p.json >$W/out1 2>$W/err1; s1=$?; $EOMSIM $W/p.model --linearize --q0 0,0 --quiet >$W/out2; s2=$?; echo "status $s1 $s2"; $EOMSIM $W/p.model --linearize --q0 0,0 --set L2=0.3 --lqr-q 1,1,1,1 --lqr-r 1
# status: 1
# stdout: status 1 0
# stderr: eomsim: error: --lqr-q and --lqr-r: (A, B) is not stabilisable, no LQR gain: the eigenvalue
# stderr: of A (real part not below -1e-07 |A|_1 = -3.27e-06) cannot be moved by the inputs: rank [A - lambda I, B] = 3 of 4; the combination th2 - 0.175i th2_dot moves as exp(lambda t) whatever the inputs
# then: grep -q " +- $(awk 'BEGIN { printf "%.6g", sqrt(9.81 / 0.3) }')i of A" $W/stderr
# then: w=$(awk 'BEGIN { printf "%.6g", sqrt(9.81 / 1) }'); grep -q "is not stabilisable, no LQR gain: the eigenvalue [-0-9.e]* +- ${w}i of A" $W/err1
# then: c=$(awk 'BEGIN { printf "%.3g", 1 / sqrt(9.81 / 1) }'); grep -q "the combination th2 - ${c}i th2_dot moves" $W/err1
# then: [ ! -e $W/p.json ] && ! grep -q 'LQR gain K' $W/out1 $W/stdout && ! grep -q 'all stable' $W/out1 $W/stdout
# then: $EOMSIM $W/p.model --linearize --q0 0,0 | grep -q "^stabilisable: no: the eigenvalue [-0-9.e]* +- $(awk 'BEGIN { printf "%.6g", sqrt(9.81) }')i of A"
model pendulums
coordinates th1 th2
parameters m1=1 L1=1 m2=1 L2=1 g=9.81
inputs tau

body bob1 mass m1
  x = L1*sin(th1)
  y = -L1*cos(th1)

body bob2 mass m2
  x = 2 + L2*sin(th2)
  y = -L2*cos(th2)

gravity 0, -g
force th1 tau
