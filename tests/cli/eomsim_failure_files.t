# A failed integration: the CSVs hold the trajectory so far and say so, no plot is written, no
# temporary is left, and (under SANITIZE=1) LeakSanitizer finds nothing on this or any other
# failure exit (once sim.c's and eomsim.c's buffers on every one); the time of the blow-up
# depends on rounding, so only the messages' form is checked
# run: export ASAN_OPTIONS=detect_leaks=1; $EOMSIM chain4 --qd0 50,-50,50,-50 --integrator rk4 --step 0.5 --every 0.5 --t-end 1000 --csv $W/f.csv --plot $W/f.png --strip $W/s.png --quiet; echo "run $?"; $EOMSIM pendulum --set m=0 --csv $W/g.csv; echo "init $?"; $EOMSIM biped --q0 1 --csv $W/g.csv; echo "option $?"; $EOMSIM biped --csv $W/f.csv --plot $W/f.csv; echo "twice $?"
# stdout: run 1
# stdout: init 1
# stdout: option 2
# stdout: twice 1
# stderr: the mass matrix is not positive definite (pivot
# stderr: f.csv is incomplete: it holds the trajectory up to t =
# stderr: f_tmt.csv is incomplete: it holds the trajectory up to t =
# stderr: f.csv' is written twice
# no-stderr: LeakSanitizer
# then: [ "$(wc -l <$W/f.csv)" = 3 ] && [ ! -e $W/f.png ] && [ ! -e $W/s.png ] && [ ! -e $W/g.csv ]
# then: [ -z "$(ls -A $W | grep '^\.')" ]
