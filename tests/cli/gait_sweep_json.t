# eomsim rimless --sweep gamma=0.06:0.1:0.01 --json: one JSON object whose points at 0.07 ... 0.1 hold the rimless wheel's closed-form gait (theta, theta_dot, step length, eigenvalue 1/2, period) and at 0.06, where no gait exists, "found": false, a reason and no numbers; the diagram's 32 recorded periods at each found value are the gait's, and the wheel falls at 0.06, the diagram saying why (its reason, not stopped by the budget)
# The closed forms, as in gait_rimless.t (a point-mass hub on massless spokes, a = alpha0 =
# pi/8, l = 1, g = 9.81): just after an impact theta = -a and theta_dot = w* = cot(2a) sqrt(K),
# K = 4 (g/l) sin(a) sin(gamma); the return map's eigenvalue is cos(2a)^2 = 1/2 and the step
# 2 l sin(a).  The period: energy gives theta_dot^2 = w*^2 + 2 (g/l) (cos(gamma - a) -
# cos(theta + gamma)) between theta = -a and a (the hub at height l cos(theta + gamma)), so
# T = integral of dtheta / theta_dot from -a to a, by Simpson's rule on 4000 intervals below.
# The wheel vaults over its stance foot only when w*^2 > 2 (g/l) (1 - cos(a - gamma)): 1.050 >
# 1.013 at gamma = 0.07, but 0.900 < 1.076 at 0.06, where no gait exists.
# setup: awk 'BEGIN { a = atan2(1, 1) / 2; g = 9.81; for (k = 7; k <= 10; k++) { gm = k / 100; K = 4 * g * sin(a) * sin(gm); w = cos(2 * a) / sin(2 * a) * sqrt(K); N = 4000; h = 2 * a / N; S = 0; for (i = 0; i <= N; i++) { th = -a + i * h; S += (i == 0 || i == N ? 1 : i % 2 ? 4 : 2) / sqrt(w * w + 2 * g * (cos(gm - a) - cos(th + gm))) } printf "%.17g -v q=%.17g -v qd=%.17g -v period=%.17g -v step=%.17g -v eig=%.17g,0\n", gm, -a, w, S * h / 3, 2 * sin(a), cos(2 * a) ^ 2 } }' >$W/ref
# run: $EOMSIM rimless --sweep gamma=0.06:0.1:0.01 --q0 -0.39269908169872414 --qd0 1.1 --method tmt --json $W/s.json
# stdout: 5 values of gamma on
# stderr: eomsim: the gait is lost at gamma = 0.06
# then: head -c 60 $W/s.json | grep -q '^{"model": "rimless", "event": "step", "parameter": "gamma",'
# then: [ "$(grep -c '"found": true' $W/s.json)" = 4 ] && grep '"found": true' $W/s.json >$W/found && i=0 && while read -r gm ref; do i=$((i + 1)); sed -n "${i}p" $W/found >$W/p$i && sed 's/^  {"value": \([^,]*\), "found": true, .*/\1/' $W/p$i | awk -v gm=$gm '{ d = $1 - gm; exit !(d * d < 1e-24) }' && awk -f tests/gait_json.awk $ref -v tq=1e-8 -v tp=1e-9 -v ts=1e-12 -v te=1e-8 -v stable=true $W/p$i || exit 1; done <$W/ref && [ $i = 4 ]
# then: grep -q '^  {"value": 0.059999999999999998, "found": false, "reason": "[^"]*"}' $W/s.json && ! grep '"found": false' $W/s.json | grep -q '"q"\|"period"\|"eigenvalues"'
# then: ! grep -Eqi '[:,[] *-?(nan|inf)' $W/s.json
# then: grep -q '"diagram": {"steps": 300, "recorded": 32, "values": \[' $W/s.json && grep -q '^  {"value": 0.059999999999999998, "fell": [1-9][0-9]*, "reason": "the walker fell: [^"]*", "stopped": false, "period": \[\], "x0": \[\]}' $W/s.json
# then: grep '^  {"value": [^,]*, "fell": null, "period": \[' $W/s.json >$W/kept && [ $(wc -l <$W/kept) = 4 ] && i=0 && while read -r gm ref; do i=$((i + 1)); T=$(echo "$ref" | sed 's/.*period=\([^ ]*\).*/\1/'); sed -n "${i}p" $W/kept | sed 's/.*"period": \[\([^]]*\)\].*/\1/' | tr ',' '\n' | awk -v T=$T '{ n++; d = $1 - T; if (d < 0) d = -d; if (d > 1e-9) bad = 1 } END { printf "%d periods against %s\n", n, T >"/dev/stderr"; exit bad || n != 32 }' || exit 1; done <$W/ref
