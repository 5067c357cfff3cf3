# Output files that cannot be written are named, with the reason and escaped bytes, before the run
# run: mkdir $W/d; $EOMSIM biped --csv $W/d; echo "dir $?"; $EOMSIM biped --csv $W/no/a.csv; echo "missing $?"; $EOMSIM biped --strip "$(printf "$W/a\033b.png")"; echo "control $?"
# stdout: dir 1
# stdout: missing 1
# stdout: control 2
# stderr: /d': Is a directory
# stderr: /no/a.csv': No such file or directory
# stderr: --strip: '
# stderr: a\x1bb.png' has a control character, which gnuplot cannot take
