# --input: an unknown input, a malformed spec, an expression error printed by the model's reader
# (with its line and caret), twice the same input.
# run: $EOMSIM cartpole --input 'push=-40*thet' ; st1=$?; $EOMSIM cartpole --input nopush=1 2>$W/e2; st2=$?; $EOMSIM cartpole --input push 2>$W/e3; st3=$?; $EOMSIM cartpole --input push=1 --input push=2 2>$W/e4; st4=$?; $EOMSIM cartpole --input 'push=dot(theta)' 2>$W/e5; st5=$?; [ $st1 = 2 ] && [ $st2 = 2 ] && [ $st3 = 2 ] && [ $st4 = 2 ] && [ $st5 = 2 ]
# stderr-first: --input push:1:5: error: unknown name 'thet'; did you mean 'theta'?
# then: [ "$(cat $W/e2)" = "eomsim: error: --input: model 'cartpole' has no input 'nopush'" ]
# then: [ "$(cat $W/e3)" = "eomsim: error: --input: expected NAME=EXPR or NAME=FILE.csv, not 'push'" ]
# then: [ "$(cat $W/e4)" = "eomsim: error: --input: 'push' is given twice" ]
# then: head -n 1 $W/e5 | grep -q "^--input push:1:1: error: dot() is allowed only in force and load lines"
