# --accel recursion: the TMT file's accel by the articulated-body recursion (gen/aba.c) on planar and 3-D models that are trees of bodies (relative and absolute angles, a prismatic cart, a branch, point masses, welded bodies, a point mass moved by two coordinates (the spring pendulum), universal and spherical joints, a free body, a top, the bicycle and the rolling disk with their constraints left to the runtime), each against a Cholesky solve of its mass and forces at 100 random states (tests/accel_check.c: to 1e-9 relative) and returning the first pivot when M is not positive definite; --check says the recursion is taken; the 12-link chain takes it by itself (--accel auto), and --accel solve keeps the solve
# run: set -e; for m in models/biped.model models/cartpole.model models/chain4.model models/fourbar.model models/pendulum.model models/rimless.model models/slider_crank.model tests/models/tree5.model tests/models/chain12.model  tests/models/slider.model tests/models/rod_hinged.model tests/spatial/top.model tests/spatial/chain_ux3.model tests/spatial/double_pendulum3d.model tests/spatial/free_body.model tests/spatial/spherical_pendulum.model tests/models/uchain4.model tests/models/tumble.model models/bicycle.model models/rolling_disk.model tests/models/stiff_spring.model; do n=$(basename $m .model); N=$(echo $n | tr a-z A-Z); $EOMGEN --accel recursion $m -o $W; $EOMGEN --accel recursion --check $m | grep -q "accel is the articulated-body recursion"; grep -q '^/\* the articulated-body recursion: ' $W/${n}_tmt.c; $CC -std=c99 -O1 -Wall -Wextra -Werror -Itests -DMODEL=$n -DMODEL_UPPER=$N -include $W/${n}_lagrange.h -include $W/${n}_tmt.h tests/accel_check.c $W/${n}_lagrange.c $W/${n}_tmt.c -lm -o $W/accel_$n; $W/accel_$n 100; done; $EOMGEN --check tests/models/chain12.model | grep -c "accel is the articulated-body recursion"; $EOMGEN --check --accel solve tests/models/chain12.model | grep -c "accel is the articulated" || true
# stdout: ok accel-solves-tree5-tmt
# stdout: ok accel-not-positive-definite-tree5-tmt
# stdout: ok accel-solves-chain12-tmt
# stdout: ok accel-solves-fourbar-tmt
# stdout: ok accel-solves-slider-tmt
# stdout: ok accel-solves-chain_ux3-tmt
# stdout: ok accel-solves-bicycle-tmt
# stdout: ok accel-solves-free_body-tmt
# then: ! grep -q '^not ok' $W/stdout
# then: [ "$(tail -n 2 $W/stdout | tr '\n' ' ')" = "1 0 " ]
