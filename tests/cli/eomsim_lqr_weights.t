# LQR weights far apart: a double integrator s'' = f (m = 1), whose gain has the closed form K = (sqrt(q1/r), sqrt(q2/r + 2 sqrt(q1/r))) (the Riccati equation solved by hand); well scaled, K to 1e-12 and a residual below 1e-12, no warning; q1 = 1e12, r = 1e-6, K still within 1e-6 but its error (1e-8) is named by a warning with the residual; q1 = 1e20, the Hamiltonian's stable eigenvalues lost to rounding: refused as the arithmetic's failure with the weights' spread, not as "not stabilisable", and no gain printed
# setup: sed -n '/^model dint/,$p' $CASE >$W/d.model
# run: export XDG_CACHE_HOME=$(realpath $W)/cache; $EOMSIM $W/d.model --linearize --lqr-q 1,1 --lqr-r 1 >$W/a.out 2>$W/a.err; echo "a $?"; $EOMSIM $W/d.model --linearize --lqr-q 1e12,1 --lqr-r 1e-6 >$W/b.out 2>$W/b.err; echo "b $?"; $EOMSIM $W/d.model --linearize --lqr-q 1e20,1 --lqr-r 1
# status: 1
# stdout: a 0
# stdout: b 0
# stderr: eomsim: error: --lqr-q and --lqr-r: the Hamiltonian's eigenvalues did not split into 2 stable ones in double precision (it has 1): (A, B) is stabilisable and the weights positive, so the gain exists, but the weights (Q 1 to 1e+20, R 1) are too far apart
# no-stderr: not stabilisable
# then: ! grep -q 'LQR gain' $W/stdout
# then: ! grep -q warning $W/a.err && awk '/^Riccati residual:/ { r = $3 } END { exit !(r + 0 < 1e-12) }' $W/a.out
# then: awk -v q1=1 -v q2=1 -v r=1 -v tol=1e-12 -f tests/lqr_gain.awk $W/a.out
# then: grep -q 'warning: --lqr-q and --lqr-r: the gain is inaccurate: the Riccati equation.s relative residual is [0-9.]*e-0[5-8]' $W/b.err
# then: awk -v q1=1e12 -v q2=1 -v r=1e-6 -v tol=1e-6 -f tests/lqr_gain.awk $W/b.out
model dint
coordinates s
parameters m=1
inputs f
body b mass m
  x = s
  y = 0
force s f
