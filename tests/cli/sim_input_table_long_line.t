# --input NAME=FILE.csv reads lines of any length: a row of 10 000 bytes (the time padded with
# 5000 blanks, the value 0.5 written with 5000 zeros) is one row, and the run is the one of
# --set push=0.5; a line of 4096 bytes and more that is not a row is an error at its line, never
# cut into two rows (here: 0,0 then blanks then 1,5000 would be a push of 5000 at t = 1).
# setup: z=$(head -c 5000 /dev/zero | tr '\0' 0) && b=$(head -c 5000 /dev/zero | tr '\0' ' ') && printf 't,push\n%s0,0.5%s\n%s2 , 0.5%s\n' "$b" "$z" "$b" "$z" >$W/long.csv && [ $(wc -c <$W/long.csv) -gt 20000 ]
# setup: b=$(head -c 4092 /dev/zero | tr '\0' ' ') && printf 't,push\n0,0%s1,5000\n2,0\n' "$b" >$W/split.csv
# run: $EOMSIM cartpole --t-end 2 --input push=$W/long.csv --csv $W/a.csv --method tmt
# then: $EOMSIM cartpole --t-end 2 --set push=0.5 --csv $W/b.csv --method tmt >/dev/null && cmp $W/a.csv $W/b.csv
# then: $EOMSIM cartpole --t-end 2 --input push=$W/split.csv --method tmt >/dev/null 2>$W/e1; [ $? = 2 ] && [ "$(cat $W/e1)" = "eomsim: error: --input push: $W/split.csv:2: expected a row 't,value' of two numbers" ]
