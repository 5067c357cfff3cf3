# Outputs onto a character device are written through it, never renamed over: /dev/null (and, where mknod is allowed, a device node of the case's own) stays a character device after --json and --csv, no temporary is left, and /dev/full says the path and ENOSPC
# run: export TMPDIR=$W/tmp; mkdir $TMPDIR; D=/dev/null; mknod $W/null c 1 3 2>/dev/null && D=$W/null; for d in /dev/null $D; do $EOMSIM cartpole --linearize --json $d --quiet; echo "json $?"; $EOMSIM pendulum --method lagrange --t-end 0.05 --csv $d --quiet; echo "csv $?"; [ -c $d ] && echo "still a device"; done; $EOMSIM cartpole --linearize --json /dev/full --quiet; echo "full $?"; [ -c /dev/full ] && echo "full still a device"
# stdout: json 0
# stdout: csv 0
# stdout: still a device
# stdout: full 1
# stdout: full still a device
# stderr: eomsim: error: cannot write '/dev/full': No space left on device
# then: [ -c /dev/null ] && [ -c /dev/full ] && ! grep -q 'csv 1\|json 1' $W/stdout && [ "$(grep -c 'still a device' $W/stdout)" = 3 ]
# then: [ -z "$(ls -A $W/tmp)" ] && [ -z "$(ls -A $W | grep '^\.')" ]
