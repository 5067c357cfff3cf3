# '-' is the model on standard input, for eomgen and eomsim alike; its errors name <stdin>
# setup: sed -n '/^model osc/,$p' $CASE >$W/mine.model
# setup: printf 'model bad\ncoordinates s\n  x = s\n' >$W/bad.model
# run: $EOMGEN - -o $W/out <$W/mine.model && ls $W/out && XDG_CACHE_HOME=$(realpath $W)/cache $EOMSIM - --t-end 2 --method tmt <$W/mine.model && $EOMGEN - -o $W/bad <$W/bad.model; echo "bad $?"
# stdout: osc_lagrange.c
# stdout: osc_model.h
# stdout: final state (tmt):      s = -0.3268218
# stdout: bad 1
# stderr-first: <stdin>:3:3: error: 'x =' outside a body
model osc
coordinates s=0.5
parameters m=2 k=8
body b mass m
  x = s
  y = 0
force s -k*s
