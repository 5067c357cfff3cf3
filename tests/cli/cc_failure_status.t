# A compiler that fails is reported by its exit code (a wrapper exiting 3: "exited with status 3", never the raw wait status 768) or by the signal that killed it (TERM: signal 15), with the flags and where the C is kept
# setup: sed -n '/^model osc/,$p' $CASE >$W/mine.model
# setup: printf '#!/bin/sh\nexit 3\n' >$W/three.sh && printf '#!/bin/sh\nkill -TERM $$\n' >$W/killed.sh && chmod +x $W/three.sh $W/killed.sh
# run: export XDG_CACHE_HOME=$(realpath $W)/cache; $EOMSIM $W/mine.model --cc $W/three.sh --cflags -O1 --t-end 0.1 2>$W/three; echo "three $?"; $EOMSIM $W/mine.model --cc $W/killed.sh --t-end 0.1 2>$W/killed; echo "killed $?"
# stdout: three 1
# stdout: killed 1
# then: grep -q "^eomsim: error: the C compiler (.*three.sh -O1) exited with status 3 on model 'osc'; its C is in .*/eomgen/tmp-" $W/three && [ "$(wc -l <$W/three)" = 1 ]
# then: grep -q "^eomsim: error: the C compiler (.*killed.sh -O2) was killed by signal 15 (Terminated) on model 'osc'" $W/killed
model osc
coordinates s=0.5
parameters m=2 k=8
body b mass m
  x = s
  y = 0
force s -k*s
