# A template that is a FIFO (or any file that is not a regular one) is refused at once with its path and the reason; it was opened and read, waiting for a writer for ever, and a template that could not be read was reported without the reason
# setup: mkdir -p $W/t && cp templates/*.in $W/t/ && rm $W/t/model.c.in && mkfifo $W/t/model.c.in && mkdir $W/t2 && cp templates/*.in $W/t2/ && rm $W/t2/model.c.in && mkdir $W/t2/model.c.in
# run: timeout 20 $EOMGEN --templates $W/t models/pendulum.model -o $W/o; echo "fifo: $?"; timeout 20 $EOMGEN --templates $W/t2 models/pendulum.model -o $W/o2; echo "folder: $?"
# stderr: eomgen: error: cannot read template '
# stdout: fifo: 1
# stdout: folder: 1
# stderr: /t/model.c.in': it is not a regular file (a FIFO, device or socket)
# stderr: /t2/model.c.in': it is a folder, not a regular file
# then: [ ! -e $W/o/pendulum_model.c ] && [ -p $W/t/model.c.in ]
