# A --bake name the model lacks is a usage error (status 2), reported by main, not by the reader
# run: $EOMGEN models/biped.model --bake l=1,lx=1 -o $W
# status: 2
# stderr-first: eomgen: --bake: model 'biped' has no parameter 'lx'
# then: [ ! -e $W/biped_lagrange.c ]
