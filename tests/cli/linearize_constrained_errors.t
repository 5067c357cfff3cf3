# --independent and --states are checked: a name that is not a coordinate, the wrong number of independent coordinates, independent coordinates whose complement leaves Phi_q singular (the slider-crank at its dead centre, th = ph = 0, with s independent: the error names the dependent th, ph), a state that is a dependent coordinate, --independent on a model without constraints, and either option without --linearize; each an error naming the option, no output file
# run: E=$EOMSIM; $E fourbar --linearize --independent bogus; echo "s1 $?"; $E fourbar --linearize --independent th1,th2; echo "s2 $?"; $E slider_crank --linearize --q0 0,0,0.9 --independent s --json $W/x.json; echo "s3 $?"; $E fourbar --linearize --states th2; echo "s4 $?"; $E cartpole --linearize --independent s; echo "s5 $?"; $E fourbar --states th1; echo "s6 $?"; $E fourbar --linearize --states th1,th1; echo "s7 $?"
# stdout: s1 2
# stdout: s2 1
# stdout: s3 1
# stdout: s4 1
# stdout: s5 1
# stdout: s6 2
# stdout: s7 2
# stderr: eomsim: error: --independent: model fourbar has no coordinate 'bogus'; its coordinates are th1, th2, th3
# stderr: eomsim: error: --independent: model 'fourbar' has 1 degree of freedom (3 coordinates, 2 constraints): name 1 different independent coordinate, not 2
# stderr: eomsim: error: --independent: Phi_q restricted to the dependent coordinates (th, ph) is singular at this state
# stderr: the constraints do not determine them from s; name other independent coordinates
# stderr: eomsim: error: --states: th2 is a dependent coordinate at this state (the independent ones are th1): name it with --independent
# stderr: eomsim: error: --independent: model 'cartpole' has no constraints: every coordinate is independent
# stderr: eomsim: error: --independent and --states go with --linearize
# stderr: eomsim: error: --states: 'th1' is named twice
# then: [ ! -e $W/x.json ]
