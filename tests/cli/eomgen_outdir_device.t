# eomgen -o: a file of the folder that is a FIFO, or a link of the user's to /dev/null, is written through and stays what it was (the FIFO's reader gets the file a fresh folder gets); one that is a link to /dev/full fails with the path and ENOSPC before any other file of the set is moved in
# run: export TMPDIR=$W/tmp; mkdir $TMPDIR $W/o $W/x; mkfifo $W/o/pendulum_tmt.c; ln -s /dev/null $W/o/pendulum_lagrange.h; timeout 60 cat $W/o/pendulum_tmt.c >$W/got.c & c=$!; $EOMGEN models/pendulum.model -o $W/o; echo "through $?"; [ -p $W/o/pendulum_tmt.c ] || kill $c; wait $c; $EOMGEN models/pendulum.model -o $W/fresh; ln -s /dev/full $W/x/pendulum_model.h; $EOMGEN models/pendulum.model -o $W/x; echo "full $?"
# stdout: through 0
# stdout: full 1
# stderr: /x/pendulum_model.h': No space left on device
# then: [ -p $W/o/pendulum_tmt.c ] && [ -L $W/o/pendulum_lagrange.h ] && [ -c /dev/null ] && cmp $W/got.c $W/fresh/pendulum_tmt.c && cmp $W/o/pendulum_lagrange.c $W/fresh/pendulum_lagrange.c
# then: [ "$(ls -A $W/x)" = pendulum_model.h ] && [ -L $W/x/pendulum_model.h ] && [ -c /dev/full ] && [ -z "$(ls -A $W/tmp)" ] && [ -z "$(ls -A $W/o | grep '^\.')" ]
