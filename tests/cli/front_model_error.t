# A model file with an error: eomsim prints exactly what eomgen prints for it and exits 1,
# and nothing is cached
# setup: sed -n '/^model broken/,$p' $CASE >$W/broken.model
# run: $EOMGEN $W/broken.model -o $W/out 2>$W/gen.err; echo "eomgen $?"; XDG_CACHE_HOME=$(realpath $W)/cache $EOMSIM $W/broken.model --t-end 0.1 2>$W/sim.err; echo "eomsim $?"; cmp $W/gen.err $W/sim.err && echo same
# stdout: eomgen 1
# stdout: eomsim 1
# stdout: same
# then: grep -q "broken.model:5:11: error: unknown name 'q'" $W/sim.err
# then: [ -z "$(ls -A $W/cache/eomgen)" ]
model broken
coordinates s
parameters m=2
body b mass m
  x = s + q
  y = 0
