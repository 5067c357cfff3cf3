# A write that fails (a file size limit: the same path as a full disk, EFBIG instead of ENOSPC) names the file and the reason, for eomgen -o and eomsim --csv, and changes no file
# run: (trap '' XFSZ; ulimit -f 8; $EOMGEN models/biped.model -o $W/o; echo "eomgen $?"; $EOMSIM pendulum --method lagrange --t-end 100 --csv $W/big.csv --quiet; echo "eomsim $?")
# stdout: eomgen 1
# stdout: eomsim 1
# stderr: eomgen: error: cannot write '
# stderr: /o/biped_
# stderr: ': File too large
# stderr: eomsim: error: cannot write '
# stderr: /big.csv': File too large
# no-stderr: cannot write the output
# then: [ -z "$(ls -A $W/o)" ] && [ ! -e $W/big.csv ] && [ -z "$(ls -A $W | grep '^\.')" ]
