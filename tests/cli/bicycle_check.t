# eomgen --check proves the shipped bicycle's Lagrange and TMT equations equal, every cell of M and F and of the residual's Jacobians by canonical form, and its two wheels' contact constraints hold at the initial coordinates (the reference configuration)
# run: $EOMGEN --check models/bicycle.model
# stdout: all 90 cells agree symbolically
# stdout: jacobians: all 162 cells of dR/dq, dR/dqd, dR/du agree symbolically
# stdout: constraint rear_wheel: bias equal (canonical form); phi at the initial coordinates 0
# stdout: constraint front_wheel: bias equal (canonical form)
