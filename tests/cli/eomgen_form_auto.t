# --form auto: a 3-D model whose last body composes more than four moving rotations takes the structured form, whose cells are proven equal by exact arithmetic modulo 2^61-1 (the four-rod chain's expanded form took 6 s and 730 MB; the three-rod chain, of six, is shorter structured: 2389 operations against 4719); the double pendulum on universal joints, of four, keeps the canonical form; --form canonical expands the three-rod chain all the same
# run: $EOMGEN --check tests/models/uchain4.model && $EOMGEN --check tests/spatial/chain_ux3.model && $EOMGEN --check tests/models/udouble.model && $EOMGEN --check --form canonical tests/spatial/chain_ux3.model
# stdout: all 72 cells agree by exact arithmetic modulo 2^61-1 at 3 random points
# stdout: jacobians: all 128 cells of dR/dq, dR/dqd, dR/du agree by exact arithmetic modulo 2^61-1
# stdout: all 42 cells agree by exact arithmetic modulo 2^61-1 at 3 random points
# stdout: all 20 cells agree symbolically
# stdout: all 42 cells agree symbolically
