# --form auto: a 3-D model whose last body composes eight moving rotations takes the structured form, whose cells are proven equal by exact arithmetic modulo 2^61-1 (the expanded form of this chain took 6 s and 730 MB); one of six rotations (the three-rod chain) keeps the canonical form; --form structured proves the same chain's cells that way too
# run: $EOMGEN --check tests/models/uchain4.model && $EOMGEN --check tests/spatial/chain_ux3.model && $EOMGEN --check --form structured tests/spatial/chain_ux3.model
# stdout: all 72 cells agree by exact arithmetic modulo 2^61-1 at 3 random points
# stdout: jacobians: all 128 cells of dR/dq, dR/dqd, dR/du agree by exact arithmetic modulo 2^61-1
# stdout: all 42 cells agree symbolically
# stdout: all 42 cells agree by exact arithmetic modulo 2^61-1 at 3 random points
