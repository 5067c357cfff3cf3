# The drift line says when the drift is expected: the damped cart-pole's forces do work, the
# pendulum's none
# run: $EOMSIM cartpole --t-end 0.5 >$W/c.out && $EOMSIM pendulum --t-end 0.5 >$W/p.out
# then: grep '^energy drift' $W/c.out | grep -qF "(expected: the model's damping, forces or inputs do work"
# then: grep -q '^energy drift' $W/p.out && ! grep '^energy drift' $W/p.out | grep -qF expected
