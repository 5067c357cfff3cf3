# --q0 takes one value per coordinate
# run: $EOMSIM biped --q0 1,2,3
# status: 2
# stderr: expected one value for each of alpha,beta
