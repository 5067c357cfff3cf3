# --states on a model with velocity constraints: the bicycle has 3 independent speeds, so of four coordinates named the fourth's speed is dependent and the error names it and the independent ones (the rates of the states named are kept independent first), with exit status 1 and no JSON
# run: $EOMSIM bicycle --linearize --states phi,delta,thetaR,x --json $W/lin.json
# status: 1
# stderr-first: eomsim: error: --states: x_dot is a dependent speed at this state (the independent ones are the rates of phi, delta, thetaR)
# then: [ ! -e $W/lin.json ]
