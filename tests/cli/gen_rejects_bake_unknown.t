# --bake names a parameter of the model; nothing is written
# setup: mkdir $W/out
# run: $EOMGEN models/biped.model --bake lx=1 -o $W/out
# status: 2
# stderr-first: eomgen: --bake: model 'biped' has no parameter 'lx'
# then: [ -z "$(ls -A $W/out)" ]
