# --linearize --sweep on an inverted pendulum held by a torsional spring k and damper c (l^2 m th'' = m g l sin th - k th - c th'): the CSV's eigenvalues at every k match the closed form (-c +- sqrt(c^2 - 4 (k - m g l)))/2 (m = l = 1) to 1e-9, the JSON's sweep has values, eigenvalues and stable_intervals, and the stable interval starts at k* = m g l to 1e-9 and ends at the sweep's end; a sweep over c finds the damper's threshold c = 0 to 1e-9
# run: sed -n '/^@@ model$/,/^@@ end$/{/^@@/d;p}' $CASE >$W/sp.model && sed -n '/^@@ script$/,/^@@ end$/{/^@@/d;p}' $CASE >$W/s.sh && sh $W/s.sh
# stdout: ok csv header
# stdout: ok csv eigenvalues
# stdout: ok json keys
# stdout: ok stable interval k
# stdout: ok stable interval c
# stdout: stable intervals (every eigenvalue with a negative real part; inner ends by bisection to 1e-10):
# no-stderr: error
# then: ! grep -q 'not ok' $W/stdout

@@ model
model springpend
coordinates th=0
parameters m=1 l=1 g=9.81 k=5 c=0.5
body bob mass m
  x = l*sin(th)
  y = l*cos(th)
gravity 0, -g
force th -k*th - c*dot(th)
@@ end

@@ script
set -e
$EOMSIM $W/sp.model --linearize --method lagrange --sweep k=0:20:0.5 --csv $W/k.csv --json $W/k.json
[ "$(head -n 1 $W/k.csv)" = "k,re1,im1,re2,im2" ] && echo "ok csv header"
awk -F, 'function abs(x) { return x < 0 ? -x : x }
	NR > 1 { k = $1; c = 0.5; g = 9.81; D = c * c - 4 * (k - g)
	  if (D >= 0) { r1 = (-c - sqrt(D)) / 2; i1 = 0; r2 = (-c + sqrt(D)) / 2; i2 = 0 }
	  else { r1 = r2 = -c / 2; i1 = -sqrt(-D) / 2; i2 = -i1 }
	  e = abs($2 - r1) + abs($3 - i1) + abs($4 - r2) + abs($5 - i2); if (e > worst) worst = e; n++ }
	END { printf "largest eigenvalue difference over %d values: %.2g\n", n, worst; print (n == 41 && worst < 1e-9 ? "ok" : "not ok") " csv eigenvalues" }' $W/k.csv
tr -d '\n ' <$W/k.json >$W/k.flat
grep -q '"sweep":{"parameter":"k","values":\[0,0.5,' $W/k.flat && grep -q '"eigenvalues":\[\[\[' $W/k.flat && grep -q '"stable_intervals":\[\[' $W/k.flat && echo "ok json keys"
sed 's/.*"stable_intervals":\[\[\([^]]*\)\]\].*/\1/' $W/k.flat | awk -F, '{ e = $1 - 9.81; printf "stable from k = %.17g (k* = 9.81: %.2g), to %s\n", $1, e, $2
	print (e < 1e-9 && e > -1e-9 && $2 == 20 && NF == 2 ? "ok" : "not ok") " stable interval k" }'
$EOMSIM $W/sp.model --linearize --method lagrange --set k=15 --sweep c=-1:1:0.1 --json $W/c.json >/dev/null
tr -d '\n ' <$W/c.json | sed 's/.*"stable_intervals":\[\[\([^]]*\)\]\].*/\1/' | awk -F, '{ printf "stable from c = %.3g to %s\n", $1, $2
	print ($1 < 1e-9 && $1 > -1e-9 && $2 == 1 && NF == 2 ? "ok" : "not ok") " stable interval c" }'
@@ end
