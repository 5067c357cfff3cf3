# --animate: one frame every 0.04 s from 0 to t_end (t_end/dt + 1 of them), played at 4/100 s a frame; a long run takes a longer interval in whole hundredths, still in real time
# needs: gnuplot apt-get install gnuplot-nox
# run: $EOMSIM pendulum --animate $W/a.gif --plot-script $W/a.gp && $EOMSIM pendulum --t-end 0.5 --every 0.25 --animate $W/b.gif && $EOMSIM pendulum --t-end 40 --every 1 --animate $W/c.gif --plot-script $W/c.gp
# stdout: a.gif (26 frames every 0.04 s)
# stdout: b.gif (13 frames every 0.04 s)
# stdout: c.gif (667 frames every 0.06 s)
# then: [ "$(grep -c '^# frame ' $W/a.gp)" = 26 ] && grep -q '^set terminal gif animate delay 4 ' $W/a.gp && grep -q '^set terminal gif animate delay 6 ' $W/c.gp && [ "$(grep -c '^# frame ' $W/c.gp)" = 667 ]
# then: ! command -v identify >/dev/null || { [ "$(identify $W/a.gif | wc -l)" = 26 ] && [ "$(identify $W/b.gif | wc -l)" = 13 ]; }
