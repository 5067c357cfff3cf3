# A --csv onto a FIFO (or a device, a socket) takes one table: with both methods or a sweep the run is refused before any work, as standard output is, instead of writing the first table through and leaving the second as a new regular file beside it (--csv /dev/null made /dev/null_tmt and /dev/null_bif)
# setup: mkfifo $W/f
# run: timeout 20 $EOMSIM pendulum --t-end 0.1 --csv $W/f; echo "both: $?"; timeout 20 $EOMSIM biped --method lagrange --sweep gamma=0.04:0.045:0.005 --q0 -0.245,-0.245 --qd0 0.95,-0.68 --csv $W/f; echo "sweep: $?"
# stdout: both: 2
# stdout: sweep: 2
# stderr: both methods write a CSV (FILE and FILE_tmt), and '
# stderr: /f' is not a regular file (a device, FIFO or socket takes one; FILE_tmt would be a new file beside it): add --method lagrange or --method tmt
# stderr: a sweep writes two tables (FILE and FILE_bif), and '
# then: [ -p $W/f ] && [ ! -e $W/f_tmt ] && [ ! -e $W/f_bif ]
