# A target that is a symbolic link is replaced by the new file, never written through
# run: mkdir -p $W/o && echo outside >$W/outside && ln -s $W/outside $W/o/pendulum_tmt.h && $EOMGEN models/pendulum.model -o $W/o
# then: [ "$(cat $W/outside)" = outside ]
# then: [ -f $W/o/pendulum_tmt.h ] && [ ! -L $W/o/pendulum_tmt.h ] && grep -q pendulum_tmt_mass $W/o/pendulum_tmt.h
