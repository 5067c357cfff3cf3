# The same start without the law: the pole falls (so the PD case above can fail).
# run: $EOMSIM cartpole --t-end 3 --q0 0,3.241592653589793 --csv $W/free.csv --method lagrange
# then: awk -F, 'NR > 1 { d = $3 - 3.141592653589793; if (d < 0) d = -d; if (d > m) m = d } END { exit !(m > 1) }' $W/free.csv
