# About a steady motion that is not an equilibrium (the cart-pole without friction, the cart rolling at 1 m/s, the pole hanging) --linearize leaves out the cyclic coordinate s (a warning names it): x = (theta, s_dot, theta_dot), steady in the states kept, eigenvalues 0 and +-i omega of a rod on a free cart, omega^2 = mp g a (mc + mp) / ((mc + mp)(I + mp a^2) - (mp a)^2), a = l/2, I = mp l^2/12, to 1e-9; --states theta keeps theta and theta_dot only, with the same +-i omega; at an equilibrium nothing is left out (x has four states)
# run: sed -n '/^@@ script$/,/^@@ end$/{/^@@/d;p}' $CASE >$W/s.sh && sh $W/s.sh
# stdout: ok steady states
# stdout: ok steady eigenvalues
# stdout: ok states theta
# stdout: ok equilibrium keeps s
# stdout: steady in the states kept: true
# stderr: eomsim: warning: --linearize: not an equilibrium: the cyclic coordinates (the equations do not depend on them) s are left out of x
# no-stderr: error
# then: ! grep -q 'not ok' $W/stdout

@@ script
set -e
w=$(awk 'BEGIN { mc = 1; mp = 0.2; l = 0.6; g = 9.81; a = l / 2; I = mp * l ^ 2 / 12
	printf "%.17g", sqrt(mp * g * a * (mc + mp) / ((mc + mp) * (I + mp * a ^ 2) - (mp * a) ^ 2)) }')
check() { # file label count: the eigenvalues against 0 (when count is 3) and +-i w
	tr -d '\n ' <$1 | sed 's/.*"eigenvalues":\[\(.*\)\],"equilibrium".*/\1/' | tr -d '[]' | tr ',' '\n' |
	awk -v w=$w -v n=$3 -v what="$2" 'function abs(x) { return x < 0 ? -x : x }
		NR % 2 == 1 { re = $1 } NR % 2 == 0 { k++; if (abs($1) < 0.5 * w) zero += abs(re) + abs($1) < 1e-9 * w
		  else { e = (abs(abs($1) - w) + abs(re)) / w; osc++; if (e > worst) worst = e } }
		END { printf "%s: omega %.17g, relative difference %.2g\n", what, w, worst
		      print (k == n && osc == 2 && zero == n - 2 && worst < 1e-9 ? "ok" : "not ok") " " what }'
}
$EOMSIM cartpole --linearize --method lagrange --set b=0,c=0 --q0 0,0 --qd0 1,0 --json $W/a.json
grep -q '"states": \["theta", "s_dot", "theta_dot"\]' $W/a.json && echo "ok steady states"
check $W/a.json "steady eigenvalues" 3
$EOMSIM cartpole --linearize --method tmt --set b=0,c=0 --q0 0,0 --qd0 1,0 --states theta --json $W/b.json >/dev/null
grep -q '"states": \["theta", "theta_dot"\]' $W/b.json && check $W/b.json "states theta" 2
$EOMSIM cartpole --linearize --method lagrange --q0 0,0 --json $W/c.json >/dev/null
grep -q '"states": \["s", "theta", "s_dot", "theta_dot"\]' $W/c.json && echo "ok equilibrium keeps s"
@@ end
