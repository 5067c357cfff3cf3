# The nonlinear bicycle at 3 m/s, below the weave speed (4.29 m/s), falls from a roll of 0.01 rad: its weave grows (at 3 m/s it is 1.707 +- 2.316i, eomsim --linearize), the roll passes 0.1 rad by 2 s and 1 rad by 3.5 s
# run: $EOMSIM bicycle --set v=3 --q0 0,0,0,0,0.01,0,0,0,0 --t-end 3.5 --method tmt --csv $W/v3.csv --quiet
# then: awk -F, 'function abs(x) { return x < 0 ? -x : x } NR > 1 && $1 <= 2 { if (abs($6) > a) a = abs($6) } NR > 1 { t = $1; p = abs($6) } END { exit !(a > 0.1 && t == 3.5 && p > 1) }' $W/v3.csv
