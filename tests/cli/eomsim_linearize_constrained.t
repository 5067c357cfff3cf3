# --linearize refuses a model with constraints (four-bar, slider-crank) instead of linearizing its unconnected bodies: an error naming the option, the model and its constraints, exit 1, no gain on stdout and no JSON written, with or without --lqr-q/--lqr-r
# run: $EOMSIM slider_crank --linearize --lqr-q 1,1,1,1,1,1 --lqr-r 1 --json $W/s.json >$W/out1 2>$W/err1; echo "status $?"; $EOMSIM fourbar --linearize --json $W/f.json
# status: 1
# stdout: status 1
# stderr-first: eomsim: error: --linearize: model 'fourbar' has constraints (loop_x, loop_y); the linearization of constrained models is not supported yet (that of its unconnected bodies would be wrong)
# then: [ ! -e $W/s.json ] && [ ! -e $W/f.json ] && [ ! -s $W/out1 ] && ! grep -q 'eigenvalues' $W/stdout
# then: [ "$(cat $W/err1)" = "eomsim: error: --linearize: model 'slider_crank' has constraints (end_x, end_y); the linearization of constrained models is not supported yet (that of its unconnected bodies would be wrong)" ]
