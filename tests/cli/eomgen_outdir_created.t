# A missing output folder is created, with its parents
# run: $EOMGEN models/pendulum.model -o $W/a/b/c
# then: [ -f $W/a/b/c/pendulum_lagrange.c ] && [ -f $W/a/b/c/pendulum_model.h ]
