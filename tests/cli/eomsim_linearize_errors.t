# The options of --linearize are refused where they make no sense, each with one usage line
# run: $EOMSIM cartpole --json $W/x.json; s1=$?; $EOMSIM cartpole --linearize --lqr-q 1,1,1 --lqr-r 1; s2=$?; $EOMSIM cartpole --linearize --lqr-q 1,1,1,1; s3=$?; $EOMSIM cartpole --jacobian exact; s4=$?; $EOMSIM pendulum --linearize --lqr-q 1,1 --lqr-r 1; s5=$?; $EOMSIM cartpole --lqr-q 1,1,1,1 --lqr-r 1; s6=$?; echo "$s1 $s2 $s3 $s4 $s5 $s6"; [ ! -e $W/x.json ]
# stderr-first: eomsim: error: --json goes with --linearize, --gait or --sweep
# stderr: eomsim: error: --lqr-q: expected 4 values, one for each of the state (q then qd)
# stderr: eomsim: error: --lqr-q and --lqr-r go together
# stderr: eomsim: error: --jacobian takes analytic or fd, not 'exact'
# stderr: eomsim: error: --lqr-q and --lqr-r: model 'pendulum' has no inputs (no `inputs` line), so there is no LQR gain to compute
# stderr: eomsim: error: --lqr-q and --lqr-r go with --linearize
# no-stderr: expected 0 values
# stdout: 2 2 2 2 2 2
