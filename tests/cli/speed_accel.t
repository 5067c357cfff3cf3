# dynamics is mass and forces, accel solves M qdd = F (against a Cholesky solve of mass and
# forces) and returns the first pivot when M is not positive definite; shipped models and a
# 12-link chain
# run: set -e; sh tests/chain_model.sh 12 >$W/chain12.model; for m in models/*.model $W/chain12.model; do n=$(basename $m .model); N=$(echo $n | tr a-z A-Z); $EOMGEN $m -o $W; $CC -std=c99 -O1 -Wall -Wextra -Werror -Itests -DMODEL=$n -DMODEL_UPPER=$N -include $W/${n}_lagrange.h -include $W/${n}_tmt.h tests/accel_check.c $W/${n}_lagrange.c $W/${n}_tmt.c -lm -o $W/accel_$n; $W/accel_$n 100; done
# stdout: ok accel-solves-biped-lagrange
# stdout: ok accel-solves-chain12-tmt
# stdout: ok dynamics-is-mass-and-forces-chain12-lagrange
# stdout: ok accel-not-positive-definite-pendulum-tmt
# then: ! grep -q '^not ok' $W/stdout
