# -d prints the size of the DAG after each phase, -dd every canonical cell with velocities by name
# run: $EOMGEN -dd models/cartpole.model -o $W
# stderr: eomgen: after read
# stderr: eomgen: after canon
# stderr: eomgen: after emit
# stderr: s_dot
# no-stderr: dot(
