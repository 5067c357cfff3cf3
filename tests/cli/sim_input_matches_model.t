# A drive written in the model (force s 0.5*sin(3*t), tests/models/drivencart.model) and the
# same drive given to the shipped cart-pole through --input give the same trajectory, to 1e-9;
# and a ramp from a two-row table matches the expression 0.5*t.  eomsim is built here with a
# registry of both models (RK4: no SUNDIALS needed).
# setup: $EOMGEN models/cartpole.model -o $W/gen >/dev/null && $EOMGEN tests/models/drivencart.model -o $W/gen >/dev/null && $EOMGEN --registry -o $W/gen models/cartpole.model tests/models/drivencart.model
# setup: $CC $CFLAGS -O1 -DRT_NO_CVODE -D_POSIX_C_SOURCE=200809L -Iruntime -Iruntime/eomsim -Igen -I$W/gen runtime/*.c runtime/eomsim/*.c gen/outset.c $W/gen/*.c $B/libeomgen.a -llapack -lm -ldl -pthread -o $W/eomsim
# setup: printf '0,0\n10,5\n' >$W/ramp.csv && printf '%s\n' 'paste -d, "$1" "$2" | awk -F, -v n=$(($(head -n 1 "$1" | tr , "\n" | wc -l))) '"'"'NR > 1 { for (i = 1; i <= n; i++) { d = $i - $(i + n); if (d < 0) d = -d; if (d > m) m = d } } END { printf "largest difference %g over %d rows\n", m, NR - 1 >"/dev/stderr"; exit !(NR > 100 && m < 1e-9) }'"'"'' >$W/same.sh
# run: $W/eomsim drivencart --integrator rk4 --t-end 3 --q0 0,3 --csv $W/model.csv --method lagrange
# then: $W/eomsim cartpole --integrator rk4 --t-end 3 --q0 0,3 --input 'push=0.5*sin(3*t)' --csv $W/input.csv --method lagrange >/dev/null && sh $W/same.sh $W/model.csv $W/input.csv
# then: $W/eomsim cartpole --integrator rk4 --t-end 3 --q0 0,3 --csv $W/none.csv --method lagrange >/dev/null && ! sh $W/same.sh $W/model.csv $W/none.csv
# then: $W/eomsim cartpole --integrator rk4 --t-end 3 --input push=$W/ramp.csv --csv $W/r1.csv >/dev/null && $W/eomsim cartpole --integrator rk4 --t-end 3 --input 'push=0.5*t' --csv $W/r2.csv >/dev/null && sh $W/same.sh $W/r1.csv $W/r2.csv && sh $W/same.sh $W/r1_tmt.csv $W/r2_tmt.csv
