# --plot, --strip, --animate and --plot-script onto a FIFO, /dev/null and standard output: gnuplot writes into a temporary, which is copied through; the FIFO's reader gets a PNG, stdout the GIF alone, /dev/null stays a device, no temporary is left
# needs: gnuplot the pictures are drawn by gnuplot (apt-get install gnuplot-nox)
# run: export TMPDIR=$W/tmp; mkdir $TMPDIR; mkfifo $W/p; timeout 60 cat $W/p >$W/got.png & c=$!; $EOMSIM pendulum --method lagrange --t-end 0.2 --plot $W/p --strip /dev/null --animate - --plot-script $W/s.gp >$W/out.gif 2>$W/err; echo "pictures $?"; [ -p $W/p ] || kill $c; wait $c
# stdout: pictures 0
# then: [ -p $W/p ] && [ -c /dev/null ] && [ "$(head -c 4 $W/got.png | od -An -c | tr -d ' ')" = '211PNG' ] && [ "$(head -c 6 $W/out.gif)" = GIF89a ]
# then: grep -q '^wrote - (' $W/err && grep -q '^wrote /dev/null (' $W/err && [ -s $W/s.gp ] && [ -z "$(ls -A $W/tmp)" ] && [ -z "$(ls -A $W | grep '^\.')" ]
