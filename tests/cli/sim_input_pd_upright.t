# A PD law through --input holds the shipped cart-pole upright for 10 s from a 0.1 rad offset.
# The gains by hand, linearised about theta = pi (phi = theta - pi; mc 1, mp 0.2, l 0.6, so
# M = [1.2 -0.06; -0.06 0.024] and the pole's gravity stiffness mp g l/2 = 0.5886):
#   1.2 s'' - 0.06 phi''  = u - 0.1 s'
#  -0.06 s'' + 0.024 phi'' = 0.5886 phi - 0.01 phi'
# eliminating s'': 0.021 phi'' = 0.5886 phi - 0.01 phi' + 0.05 u - 0.005 s', so
#   phi'' = 28.03 phi - 0.476 phi' + 2.381 u - 0.238 s'.
# u = -40 phi - 8 phi' gives phi'' = -67.2 phi - 19.5 phi' - 0.238 s': omega = 8.2 rad/s,
# damping ratio 1.19 (a stiffness needs Kp < -28.03/2.381 = -11.8).  The law leaves the cart free:
# its speed v makes phi settle at 0.238 v / 67.2 (0.0015 rad at v = 0.42 m/s) and grows slowly
# (about 0.035/s), so |theta - pi| stays below the initial 0.1 and, after 2 s, below 0.005.
# run: $EOMSIM cartpole --t-end 10 --q0 0,3.241592653589793 --input 'push=-40*(theta - pi) - 8*theta_dot' --csv $W/pd.csv --method lagrange
# then: awk -F, 'NR > 1 { d = $3 - 3.141592653589793; if (d < 0) d = -d; if (d > m) m = d; if ($1 >= 2 && d > late) late = d; last = d; t = $1 } END { exit !(m <= 0.1000001 && late < 0.005 && last < 0.005 && t == 10) }' $W/pd.csv
# then: awk -F, 'NR == 2 && $3 == 3.241592653589793 { ok = 1 } END { exit !ok }' $W/pd.csv
