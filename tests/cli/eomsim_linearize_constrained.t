# --linearize on a model with constraints (slider-crank: 3 coordinates, 2 constraints) linearizes its reduced dynamics in the independent coordinate th chosen by pivoting, so that --lqr-q takes the weights of (th, th_dot): six weights (of the unconnected bodies' q, qd) are an error naming the two states, two give a gain; the text names the independent coordinates and the difference quotients' error estimate, the JSON's states are th, th_dot
# run: $EOMSIM slider_crank --linearize --method lagrange --lqr-q 1,1,1,1,1,1 --lqr-r 1 --json $W/s.json >$W/out1 2>$W/err1; echo "status $?"; $EOMSIM slider_crank --linearize --method lagrange --lqr-q 1,1 --lqr-r 1 --json $W/f.json
# stdout: status 2
# stdout: independent coordinates: th (of 3, under 2 constraints); A and B by Ridders' extrapolation of central differences, estimated error
# stdout: static const double slider_crank_K[1][2] = {
# stdout: closed-loop eigenvalues of A - B K (all stable):
# no-stderr: error
# then: [ ! -e $W/s.json ] && [ ! -s $W/out1 ] && grep -q '"states": \["th", "th_dot"\]' $W/f.json
# then: [ "$(cat $W/err1)" = "eomsim: error: --lqr-q: expected 2 values, one for each of the state (th, th_dot)" ]
