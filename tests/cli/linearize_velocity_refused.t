# --linearize refuses a model with velocity constraints (the rolling disk) instead of linearizing
# its speeds as if they were free, and writes no JSON.
# run: $EOMSIM rolling_disk --linearize --json $W/lin.json
# status: 1
# stderr: --linearize: model 'rolling_disk' has velocity constraints
# then: [ ! -e $W/lin.json ]
