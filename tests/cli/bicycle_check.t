# eomgen --check proves the shipped bicycle's Lagrange and TMT equations equal, every cell of M and F and of the residual's Jacobians, by exact arithmetic modulo 2^61-1 (its front frame composes five moving rotations: the structured form), its contact constraints' biases equal (numerically: the contact point's normalisation is a square root), and its two wheels' contact constraints hold at the initial coordinates (the reference configuration) to rounding
# run: $EOMGEN --check models/bicycle.model
# stdout: all 90 cells agree by exact arithmetic modulo 2^61-1
# stdout: jacobians: all 162 cells of dR/dq, dR/dqd, dR/du agree by exact arithmetic modulo 2^61-1
# stdout: constraint rear_wheel: bias equal numerically; phi at the initial coordinates 0
# stdout: constraint front_wheel: bias equal numerically
# then: awk '/^constraint front_wheel/ { v = $NF; ok = v < 1e-15 && v > -1e-15 } END { exit !ok }' $W/stdout
