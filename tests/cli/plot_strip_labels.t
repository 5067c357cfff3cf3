# Each snapshot of the strip is drawn and labelled once, at its own place: 8 labels, 8 distinct positions, the ground and the origin as a joint only where the first body hangs on it
# needs: gnuplot apt-get install gnuplot-nox
# run: $EOMSIM chain4 --every 0.5 --quiet --strip $W/s.png --plot-script $W/s.gp && $EOMSIM cartpole --quiet --strip $W/c.png --plot-script $W/c.gp
# then: [ "$(grep -c "^set label [0-9]* 't = " $W/s.gp)" = 8 ] && [ "$(grep "^set label" $W/s.gp | sed 's/.* at first \([^,]*\),.*/\1/' | sort -u | wc -l)" = 8 ]
# then: grep -q "dots: centres of mass; lines: between bodies at fixed distances" $W/s.gp
# then: [ "$(sed -n '/^plot /,$p' $W/s.gp | awk '/^e$/ { n++; next } n == 3' | grep -vc NaN)" = 8 ] && [ "$(sed -n '/^plot /,$p' $W/c.gp | awk '/^e$/ { n++; next } n == 3' | grep -c NaN)" = 1 ]
