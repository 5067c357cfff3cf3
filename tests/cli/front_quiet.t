# --quiet prints nothing but errors: no table, no summary, no "wrote", no generation line, for a
# built-in model and a model file alike; an error still shows
# setup: sed -n '/^model osc/,$p' $CASE >$W/mine.model
# run: XDG_CACHE_HOME=$(realpath $W)/cache $EOMSIM $W/mine.model --t-end 0.5 --csv $W/a.csv --quiet && $EOMSIM pendulum --t-end 0.5 --csv $W/b.csv --quiet && $EOMSIM pendulum --t-end -1 --quiet
# status: 2
# stderr-first: eomsim: error: --t-end must be positive
# then: [ ! -s $W/stdout ] && [ -s $W/a.csv ] && [ -s $W/b.csv ]
model osc
coordinates s=0.5
parameters m=2 k=8
body b mass m
  x = s
  y = 0
force s -k*s
