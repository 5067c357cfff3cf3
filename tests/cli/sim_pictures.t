# --plot and --strip: PNG files that gnuplot wrote
# needs: gnuplot apt-get install gnuplot-nox
# run: $EOMSIM biped --t-end 0.5 --plot $W/p.png --strip $W/s.png --quiet
# then: [ "$(head -c 4 $W/p.png | tail -c 3)" = PNG ]
# then: [ "$(head -c 4 $W/s.png | tail -c 3)" = PNG ]
