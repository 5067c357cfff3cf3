# '-' and /dev/stdout as --csv or --json put that file alone on standard output, the run's text on stderr; /dev/stderr is written through descriptor 2 (a file here), never replaced; a CSV that comes with a second (both methods) is refused there
# run: $EOMSIM pendulum --method lagrange --t-end 0.1 --csv - >$W/a.csv 2>$W/a.err; echo "dash $?"; $EOMSIM pendulum --method lagrange --t-end 0.1 --csv /dev/stdout >$W/b.csv 2>$W/b.err; echo "dev $?"; $EOMSIM cartpole --linearize --json - >$W/c.json 2>$W/c.err; echo "json $?"; $EOMSIM pendulum --method lagrange --t-end 0.1 --csv /dev/stderr --quiet 2>$W/e.csv; echo "stderr $?"; $EOMSIM pendulum --csv - >$W/d.csv; echo "both $?"
# stdout: dash 0
# stdout: dev 0
# stdout: json 0
# stdout: stderr 0
# stdout: both 2
# stderr: eomsim: error: --csv -: both methods write a CSV (FILE and FILE_tmt), standard output takes one: add --method lagrange or --method tmt
# then: [ "$(head -n 1 $W/a.csv)" = t,theta,theta_dot,T,V ] && [ "$(wc -l <$W/a.csv)" = 12 ] && [ "$(awk -F, 'NF != 5' $W/a.csv)" = "" ] && cmp $W/a.csv $W/b.csv
# then: grep -q '^wrote standard output (lagrange)' $W/a.err && grep -q '^wrote /dev/stdout (lagrange)' $W/b.err && grep -q '^eomsim pendulum' $W/a.err
# then: [ "$(head -c 11 $W/c.json)" = '{"model": "' ] && [ "$(tail -c 2 $W/c.json)" = "}" ] && grep -q "^eigenvalues of A:" $W/c.err && ! grep -q "^eigenvalues of A" $W/c.json && ! grep -q "^linearization of" $W/c.json
# then: [ -L /dev/stderr ] && cmp $W/a.csv $W/e.csv
# then: [ ! -s $W/d.csv ] && [ ! -e ./- ] && [ ! -e ./-_tmt ]
