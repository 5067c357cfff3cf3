# eomsim biped --sweep gamma=0.08:0.08:0.001 from a start whose brute force reaches a heel strike at the scuff, after which the legs scissor through beta = -alpha with beta' = -alpha' (the heel strike's guard cos(alpha) - cos(beta) within rounding of zero along the motion): the sweep finishes (it crept on by 1e-20 s a root for ever before), finds the gait at 0.08 with the step length of its own state (2 l sin|alpha|), and gives the brute force's outcome at the value.
# The step length's reference is the heel strike's geometry: just after the strike the feet are
# the two legs' ends with alpha = beta, l = 1 apart, 2 l sin|alpha|; checked from the JSON's q
# and step_length, and alpha = beta to 1e-9 (the strike is at cos(alpha) = cos(beta)).
# run: timeout 120 $EOMSIM biped --sweep gamma=0.08:0.08:0.001 --q0 -0.3421173675246762,-0.34211736752467625 --qd0 1.2082391679153659,-0.27430222806831145 --json $W/s.json
# stdout: 1 values of gamma on
# then: grep -Eq '^ +0\.08 +(stable|unstable) ' $W/stdout
# then: tr -d '\n' <$W/s.json | sed 's/.*"points": \[ *{\([^}]*\)}.*/\1/' >$W/p && grep -q '"found": true' $W/p && q=$(sed 's/.*"q": \[\([^]]*\)\].*/\1/' $W/p) && L=$(sed 's/.*"step_length": \([^,]*\),.*/\1/' $W/p) && echo "$q $L" | tr -d ',' | awk '{ d = $1 - $2; if (d < 0) d = -d; s = 2 * sin($1 < 0 ? -$1 : $1); e = s - $3; if (e < 0) e = -e; printf "alpha - beta %.3g, step length %.12g against 2 sin|alpha| %.12g\n", d, $3, s >"/dev/stderr"; exit !(d < 1e-9 && e < 1e-9) }'
# then: grep -Eq '^  \{"value": 0.08[0-9]*, "fell": (null|[1-9][0-9]*, "reason": "[^"]+", "stopped": (true|false)), "period": ' $W/s.json
