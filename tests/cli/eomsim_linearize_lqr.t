# --linearize with --lqr-q/--lqr-r prints A, B, the controllability rank with its tolerance, K,
# the closed loop's eigenvalues and K as a C array; the JSON holds exactly the ten fields
# run: $EOMSIM cartpole --linearize --q0 0,3.141592653589793 --lqr-q 10,10,1,1 --lqr-r 1 --json $W/lin.json
# stdout: equilibrium: true
# stdout: controllability: rank 4 of 4 (singular values of [B, AB, ..., A^3 B] above
# stdout: closed-loop eigenvalues of A - B K (all stable):
# stdout: static const double cartpole_K[1][4] = {
# no-stderr: error
# then: [ "$(grep -o '"[A-Za-z]*":' $W/lin.json | paste -sd, -)" = '"model":,"method":,"q":,"qd":,"u":,"states":,"A":,"B":,"eigenvalues":,"equilibrium":' ]
