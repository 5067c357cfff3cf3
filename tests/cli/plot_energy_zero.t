# E0 = 0 (a pendulum at rest without gravity): the drift is absolute, in J, and said so
# needs: gnuplot apt-get install gnuplot-nox
# run: $EOMSIM pendulum --q0 0 --set g=0 --quiet --plot $W/p.png --plot-script $W/p.gp
# then: grep -qF "set ylabel 'T+V-E0 (J)'" $W/p.gp && grep -qF "E0 = 0 J: absolute drift" $W/p.gp
