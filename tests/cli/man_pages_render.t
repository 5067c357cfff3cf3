# The built man pages render without a single warning of groff's (-ww: every warning on), hold no control character but newline and tab (a C string's "\fB" for "\\fB" is a form feed, which groff passes silently), and their OPTIONS items read as the option table has them: two options of one line, an alias, choices
# needs: groff apt-get install groff-base
# run: for m in $B/eomsim.1 $B/eomgen.1; do groff -man -Tutf8 -ww -z $m 2>&1; done >$W/warnings; cat $W/warnings; test ! -s $W/warnings && echo clean && groff -man -Tascii -P-cbou $B/eomsim.1 >$W/sim.txt && groff -man -Tascii -P-cbou $B/eomgen.1 >$W/gen.txt
# stdout: clean
# then: grep -qx '       --q0 v,v,..., --qd0 v,v,...' $W/sim.txt
# then: grep -qx '       -h, --help' $W/sim.txt
# then: grep -qx '       --sweep NAME=FROM:TO:STEP' $W/sim.txt
# then: grep -qx '       --print text|latex' $W/gen.txt
# then: for m in $B/eomsim.1 $B/eomgen.1; do LC_ALL=C tr -d '\n\t' <$m | LC_ALL=C grep -q '[[:cntrl:]]' && exit 1; done; true
# then: grep -q 'eomsim --man prints' $W/sim.txt && grep -q 'eomgen --man prints' $W/gen.txt
