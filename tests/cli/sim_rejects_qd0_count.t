# --qd0 takes one value per velocity
# run: $EOMSIM biped --qd0 1
# status: 2
# stderr: expected one value for each of alpha_dot,beta_dot
