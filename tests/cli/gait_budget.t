# eomsim biped --gait --gait-budget 0.001: a gait search (about 270 steps of the map at rtol 1e-12, far more than a millisecond of CPU time on any machine) stops when its CPU time budget is spent, or when one map evaluation takes more than a tenth of it, and says so with the option to change; status 1, no JSON written.
# setup: echo old >$W/g.json
# run: $EOMSIM biped --gait --gait-budget 0.001 --q0 -0.2326,-0.2326 --qd0 0.8485,-0.5013 --json $W/g.json
# status: 1
# stderr: eomsim: error: --gait: the search stopped
# stderr: (--gait-budget)
# then: [ "$(cat $W/g.json)" = old ]
# then: $EOMSIM biped --gait --gait-budget 0 2>$W/e1; test $? = 2 && test "$(cat $W/e1)" = "eomsim: error: --gait-budget takes a positive number of CPU seconds, not '0'"
# then: $EOMSIM biped --gait --gait-evals 1.5 2>$W/e2; test $? = 2 && test "$(cat $W/e2)" = "eomsim: error: --gait-evals takes a whole number from 1 to 1e9, not '1.5'"
# then: $EOMSIM biped --gait-budget 5 2>$W/e3; test $? = 2 && test "$(cat $W/e3)" = "eomsim: error: --gait-budget and --gait-evals go with --gait or --sweep"
