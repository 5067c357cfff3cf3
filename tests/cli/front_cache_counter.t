# The second run of a model file uses the cache: the compiler (a wrapper that counts its links: a build compiles each file, then links once)
# runs once for two runs, again for a changed text or flags, and --no-cache leaves the cache alone
# setup: sed -n '/^model osc/,$p' $CASE >$W/mine.model
# setup: printf '#!/bin/sh\ncase " $* " in *" -shared "*) echo x >>%s/count ;; esac\nexec cc "$@"\n' $W >$W/cc.sh && chmod +x $W/cc.sh
# run: export XDG_CACHE_HOME=$(realpath $W)/cache; s="$EOMSIM $W/mine.model --cc $W/cc.sh --t-end 0.1"; $s >$W/1 && $s >$W/2 && echo "after two $(wc -l <$W/count)" && sed 's/k=8/k=9/' $W/mine.model >$W/other.model && $s >/dev/null && $EOMSIM $W/other.model --cc $W/cc.sh --t-end 0.1 >/dev/null && $s --cflags -O1 >/dev/null && echo "after three $(wc -l <$W/count)" && ls $W/cache/eomgen >$W/entries && $s --no-cache >$W/3 && echo "no cache $(wc -l <$W/count)" && ls $W/cache/eomgen | cmp - $W/entries && echo "cache unchanged"
# stdout: after two 1
# stdout: after three 3
# stdout: no cache 4
# stdout: cache unchanged
# then: grep -q "generated and compiled" $W/1 && ! grep -q "generated" $W/2
# then: [ "$(grep -c 'final state' $W/2)" = 2 ]
# then: [ "$(ls $W/cache/eomgen | grep -c '^tmp-')" = 0 ] && [ "$(ls $W/cache/eomgen | wc -l)" = 3 ]
model osc
coordinates s=0.5
parameters m=2 k=8
body b mass m
  x = s
  y = 0
force s -k*s
