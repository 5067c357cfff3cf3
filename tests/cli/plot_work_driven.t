# The energy panel's W is the work of the forces as applied: a spring-mass driven by F0*sin(w*t) and by an --input law of t balances T+V-E0-W to 1e-6 of E0 over the run
# setup: sed -n '/^model drive/,$p' $CASE >$W/drive.model
# setup: mkdir $W/bin && printf '#!/bin/sh\ncat >%s/script\ncp "$(sed -n "s/^plot .\\([^'"'"']*\\).*/\\1/p" %s/script | head -n 1)" %s/data\necho png >"$(sed -n "s/^set output .\\(.*\\).$/\\1/p" %s/script)"\n' $W $W $W $W >$W/bin/gnuplot && chmod +x $W/bin/gnuplot
# run: PATH=$W/bin:$PATH $EOMSIM $W/drive.model --t-end 10 --quiet --input 'Fin=10*sin(4*t)' --plot $W/p.png
# then: test -s $W/data && awk 'NF != 11 { exit 1 } { n++; for (c = 6; c <= 11; c += 5) if ($c > 1e-6 || $c < -1e-6) exit 1 } END { exit n < 100 }' $W/data
# then: awk '{ a = $5 < 0 ? -$5 : $5; if (a > w) w = a } END { exit !(w > 1) }' $W/data
model drive
coordinates s=1
parameters m=1 k=4 F0=2 w=3 c=0.1
inputs Fin
body b mass m
  x = s
  y = 0
potential k/2*s^2
force s F0*sin(w*t) + Fin - c*dot(s)
