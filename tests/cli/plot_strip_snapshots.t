# The strip has its N snapshots evenly over the whole run whatever --every is (once --every 0.2 gave 2 and --t-end 0.6 --every 0.1 stopped at t = 0.3); times k*T/(N-1) by hand
# needs: gnuplot apt-get install gnuplot-nox
# run: $EOMSIM biped --every 0.2 --strip $W/a.png && $EOMSIM biped --t-end 0.6 --every 0.1 --strip $W/b.png && $EOMSIM pendulum --every 0.7 --snapshots 5 --strip $W/c.png && $EOMSIM pendulum --t-end 2 --every 2 --snapshots 3 --integrator rk4 --strip $W/d.png
# stdout: a.png (8 snapshots at t = 0 0.142857 0.285714 0.428571 0.571429 0.714286 0.857143 1)
# stdout: b.png (8 snapshots at t = 0 0.0857143 0.171429 0.257143 0.342857 0.428571 0.514286 0.6)
# stdout: c.png (5 snapshots at t = 0 0.25 0.5 0.75 1)
# stdout: d.png (3 snapshots at t = 0 1 2)
