# The time limit ends a long derivation through the ordinary error path: one line in the
# documented form, exit 1, and nothing written (a 150-link chain takes several seconds)
# setup: sh tests/chain_model.sh 150 >$W/chain150.model && mkdir $W/out
# run: $EOMGEN --time-limit 1 $W/chain150.model -o $W/out
# status: 1
# stderr-first: eomgen: error: the model took longer than the time limit of 1 s (--time-limit SECONDS)
# then: [ -z "$(ls -A $W/out)" ]
