# --input NAME=FILE.csv: t,value rows (a header line allowed) interpolated linearly; a table
# that does not cover [0, t_end] or whose times do not increase is refused before the run.  A
# constant push of 0.5 from a table gives the same CSV as --set push=0.5.
# setup: printf 't,push\n0,0.5\n1,0.5\n2,0.5\n' >$W/c.csv && printf '0,1\n0.5,1\n' >$W/short.csv && printf '0,1\n1,2\n1,3\n' >$W/back.csv
# run: $EOMSIM cartpole --t-end 2 --input push=$W/c.csv --csv $W/a.csv --method tmt
# then: $EOMSIM cartpole --t-end 2 --set push=0.5 --csv $W/b.csv --method tmt >/dev/null && cmp $W/a.csv $W/b.csv
# then: ! $EOMSIM cartpole --t-end 2 --input push=$W/short.csv 2>$W/e1 && grep -q "must cover the run, t from 0 to 2" $W/e1
# then: ! $EOMSIM cartpole --input push=$W/back.csv 2>$W/e2 && grep -q "back.csv:3: the times must increase" $W/e2
# then: ! $EOMSIM cartpole --input push=$W/missing.csv 2>$W/e3 && grep -q "cannot read.*No such file" $W/e3
