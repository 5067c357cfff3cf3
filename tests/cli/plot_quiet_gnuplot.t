# --quiet keeps gnuplot's warnings (a flat curve's "empty y range") off stderr, and shows what gnuplot said when it fails
# needs: gnuplot apt-get install gnuplot-nox
# setup: mkdir $W/bin && printf '#!/bin/sh\ncat >/dev/null\necho "gnuplot: broken on purpose" >&2\nexit 3\n' >$W/bin/gnuplot && chmod +x $W/bin/gnuplot
# run: $EOMSIM pendulum --q0 0 --set g=0 --quiet --plot $W/p.png --strip $W/s.png --animate $W/a.gif --t-end 0.2
# no-stderr: Warning
# then: test ! -s $W/stderr && test -s $W/p.png && test -s $W/a.gif
# then: ! PATH=$W/bin:$PATH $EOMSIM pendulum --quiet --plot $W/q.png 2>$W/fail.txt && grep -qx 'gnuplot: broken on purpose' $W/fail.txt && grep -q 'gnuplot failed on' $W/fail.txt
# then: $EOMSIM pendulum --q0 0 --set g=0 --plot $W/v.png 2>$W/loud.txt >/dev/null; grep -q 'Warning: empty y range' $W/loud.txt
