# A FIFO as --csv or --json gets the file through it and stays a FIFO (its reader gets what a regular file gets); after a failed run a FIFO nobody reads is not waited for: the run says so and ends
# run: mkfifo $W/f $W/j $W/g; timeout 60 cat $W/f >$W/got & c=$!; $EOMSIM pendulum --method lagrange --t-end 0.1 --csv $W/f --quiet; echo "csv $?"; [ -p $W/f ] || kill $c; wait $c; timeout 60 cat $W/j >$W/got.json & c=$!; $EOMSIM cartpole --linearize --json $W/j --quiet; echo "json $?"; [ -p $W/j ] || kill $c; wait $c; $EOMSIM pendulum --method lagrange --t-end 0.1 --csv $W/reg.csv --quiet; $EOMSIM cartpole --linearize --json $W/reg.json --quiet; timeout 60 $EOMSIM chain4 --qd0 50,-50,50,-50 --integrator rk4 --step 0.5 --every 0.5 --t-end 1000 --method lagrange --csv $W/g --quiet; echo "failed $?"
# stdout: csv 0
# stdout: json 0
# stdout: failed 1
# stderr: /g': no process is reading the FIFO
# then: [ -p $W/f ] && [ -p $W/j ] && [ -p $W/g ]
# then: cmp $W/got $W/reg.csv && cmp $W/got.json $W/reg.json && [ "$(head -n 1 $W/got)" = t,theta,theta_dot,T,V ] && [ "$(wc -l <$W/got)" = 12 ]
