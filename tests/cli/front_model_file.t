# eomsim FILE.model: a model outside the tree generated, compiled, loaded and run in one command,
# the tree untouched; s(t) = 0.5 cos(2 t) for m = 2, k = 8 (closed form) at t = 2
# setup: sed -n '/^model osc/,$p' $CASE >$W/mine.model
# setup: git status --porcelain >$W/before
# run: XDG_CACHE_HOME=$(realpath $W)/cache $EOMSIM $W/mine.model --t-end 2 --csv $W/mine.csv
# stdout: eomsim: generated and compiled model osc
# stdout: eomsim osc: method both
# stdout: wrote
# then: git status --porcelain | cmp - $W/before
# then: tail -n 1 $W/mine.csv | awk -F, '{ d = $2 - 0.5 * cos(4); exit !($1 == 2 && d < 1e-6 && d > -1e-6) }'
# then: tail -n 1 $W/mine_tmt.csv | awk -F, '{ d = $2 - 0.5 * cos(4); exit !($1 == 2 && d < 1e-6 && d > -1e-6) }'
# then: [ "$(ls $W/cache/eomgen | wc -l)" = 1 ] && ls $W/cache/eomgen/*/model.so $W/cache/eomgen/*/osc_lagrange.c
model osc
coordinates s=0.5
parameters m=2 k=8
body b mass m
  x = s
  y = 0
force s -k*s
