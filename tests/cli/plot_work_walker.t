# W integrates an input's power across a walker's events (the integrator restarted at each): the biped with a torque law of t balances T+V_world-E0-W-impacts to 1e-6 of E0
# setup: mkdir $W/bin && printf '#!/bin/sh\ncat >%s/script\ncp "$(sed -n "s/^plot .\\([^'"'"']*\\).*/\\1/p" %s/script | head -n 1)" %s/data\necho png >"$(sed -n "s/^set output .\\(.*\\).$/\\1/p" %s/script)"\n' $W $W $W $W >$W/bin/gnuplot && chmod +x $W/bin/gnuplot
# run: PATH=$W/bin:$PATH $EOMSIM biped --method lagrange --q0 -0.2447,-0.2447 --qd0 0.952,-0.68 --set gamma=0.03 --t-end 3 --quiet --input 'Qb=sin(7*t)' --plot $W/p.png
# then: test -s $W/data && awk 'NF != 9 { exit 1 } { n++; if ($8 > 1e-6 || $8 < -1e-6) exit 1 } END { exit n < 100 }' $W/data
# then: awk '{ a = $7 < 0 ? -$7 : $7; if (a > w) w = a } END { exit !(w > 1e-3) }' $W/data
