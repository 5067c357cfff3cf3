# --input NAME=FILE.csv: a header is a first line with a field that is not a number, so a first
# row -1,nan is data and its nan an error (not a header skipped); nan, inf, a value beyond a
# double, hexadecimal and a NUL byte (0,1 NUL junk) are errors naming FILE:LINE; a UTF-8 byte
# order mark before a first row of numbers leaves it data.
# setup: printf -- '-1,nan\n0,1\n2,1\n' >$W/nan.csv && printf '0,1\n1,-inf\n2,1\n' >$W/inf.csv && printf '0,1\n1,1e999\n2,1\n' >$W/big.csv && printf '0x0,1\n2,1\n' >$W/hex.csv
# setup: printf '0,1\000junk\n2,1\n' >$W/nul.csv && [ $(wc -c <$W/nul.csv) = 13 ] && printf '\357\273\2770,0.5\n2,0.5\n' >$W/bom.csv
# run: $EOMSIM cartpole --t-end 2 --input push=$W/nan.csv
# status: 2
# stderr: nan.csv:1: the value 'nan' is not a finite number
# then: ! $EOMSIM cartpole --t-end 2 --input push=$W/inf.csv 2>$W/e1 && grep -q "inf.csv:2: the value '-inf' is not a finite number" $W/e1
# then: ! $EOMSIM cartpole --t-end 2 --input push=$W/big.csv 2>$W/e2 && grep -q "big.csv:2: the value '1e999' is not a finite number" $W/e2
# then: ! $EOMSIM cartpole --t-end 2 --input push=$W/hex.csv 2>$W/e3 && grep -q "hex.csv:1: the time '0x0' is not a decimal number" $W/e3
# then: ! $EOMSIM cartpole --t-end 2 --input push=$W/nul.csv 2>$W/e4 && grep -q "nul.csv:1: a NUL byte: a table is text" $W/e4
# then: $EOMSIM cartpole --t-end 2 --input push=$W/bom.csv --csv $W/a.csv --method tmt >/dev/null && $EOMSIM cartpole --t-end 2 --set push=0.5 --csv $W/b.csv --method tmt >/dev/null && cmp $W/a.csv $W/b.csv
