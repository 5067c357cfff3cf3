# eomsim biped --sweep gamma=0.08:0.1:0.02 --gait-evals 200 from the gait at 0.08: the search at 0.08 converges within the budget (one Newton step and two Jacobians, about 90 map evaluations), the one at 0.1, five Newton steps away, does not (each Jacobian about 40 evaluations), so it is reported lost with the reason in the table, in the JSON (found: false and the reason) and on stderr one line per value (stderr is not a terminal here); the sweep still succeeds (one value found).
# run: $EOMSIM biped --sweep gamma=0.08:0.1:0.02 --gait-evals 200 --q0 -0.34079590639961371,-0.34079590639961388 --qd0 1.1435669388177119,-0.48897882274686444 --json $W/s.json
# stdout: lost: the search stopped (iteration
# stdout: the budget of 200 map evaluations is spent (--gait-evals)
# stderr: sweep: gait at gamma = 0.08 (1/2): found, unstable,
# stderr: sweep: gait at gamma = 0.1 (2/2): lost after 200 map evaluations
# stderr: sweep: brute force at gamma = 0.08 (
# stderr: sweep: brute force at gamma = 0.1 (
# then: grep -Eq '^ +0\.08 +unstable ' $W/stdout
# then: grep -q '^  {"value": 0.10000000000000001, "found": false, "reason": "the search stopped (iteration [0-9]*): the budget of 200 map evaluations is spent (--gait-evals)"}' $W/s.json
# then: $EOMSIM biped --sweep gamma=0.08:0.1:0.02 --gait-evals 200 --quiet --q0 -0.34079590639961371,-0.34079590639961388 --qd0 1.1435669388177119,-0.48897882274686444 >$W/q.out 2>$W/q.err; test $? = 0 && test ! -s $W/q.out && test ! -s $W/q.err
