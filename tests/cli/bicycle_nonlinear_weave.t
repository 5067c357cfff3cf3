# The nonlinear bicycle at 5 m/s, from a roll of 0.01 rad, returns upright: its roll is, to 1e-3 of its amplitude, a sum of the benchmark's four modes at 5 m/s (capsize, castor and the weave, Meijaard et al. 2007 table 2), the weave's decay rate and frequency that fit it best are the published -0.7753 and 4.4649 rad/s to 0.005 and 0.01 (the amplitude's own nonlinearity: -0.7765, 4.4675 here), and after 10 s the roll is below 0.001 rad
# run: $EOMSIM bicycle --set v=5 --q0 0,0,0,0,0.01,0,0,0,0 --t-end 10 --method tmt --csv $W/v5.csv --quiet && awk -f tests/bicycle_modes.awk $W/v5.csv >$W/fit
# then: awk '/^residual/ { r = $2 } END { exit !(r > 0 && r < 1e-3) }' $W/fit
# then: awk '/^weave/ { d = $2 + 0.775341882196; e = $3 - 4.464867713788; ok = d < 0.005 && d > -0.005 && e < 0.01 && e > -0.01 } END { exit !ok }' $W/fit
# then: awk -F, 'NR > 1 { t = $1; p = $6 < 0 ? -$6 : $6 } END { exit !(t == 10 && p < 0.001) }' $W/v5.csv
