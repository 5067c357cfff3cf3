# An error in an --input expression is said of the expression, at --input NAME:LINE:COL with the
# text and a caret, never of "the model file": a control byte, a byte of UTF-8, an empty text.
# run: $EOMSIM cartpole --input "$(printf 'push=1\001')"
# status: 2
# stderr-first: --input push:1:2: error: non-text byte 0x01 in the expression
# no-stderr: model file
# then: ! $EOMSIM cartpole --input "$(printf 'push=\303\251')" 2>$W/e1 && [ "$(head -n 1 $W/e1)" = "--input push:1:1: error: non-text byte 0xc3 in the expression" ]
# then: ! $EOMSIM cartpole --input 'push=  ' 2>$W/e2 && [ "$(head -n 1 $W/e2)" = "--input push:1:1: error: the expression is empty" ]
# then: ! grep -q "model file" $W/e1 $W/e2
