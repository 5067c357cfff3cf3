# A cache entry is trusted only whole: a truncated object, a key that does not match and a
# leftover tmp- folder are rebuilt or ignored, never loaded; two runs building the same new
# entry at once both succeed
# setup: sed -n '/^model osc/,$p' $CASE >$W/mine.model
# setup: printf '#!/bin/sh\ncase " $* " in *" -shared "*) echo x >>%s/count ;; esac\nexec cc "$@"\n' $W >$W/cc.sh && chmod +x $W/cc.sh
# run: export XDG_CACHE_HOME=$(realpath $W)/cache; s="$EOMSIM $W/mine.model --cc $W/cc.sh --t-end 0.1 --quiet"; $s && e=$(ls -d $W/cache/eomgen/*) && : >$e/model.so && $s && echo "truncated $(wc -l <$W/count)" && echo tampered >>$e/key && $s && echo "bad key $(wc -l <$W/count)" && mkdir $W/cache/eomgen/tmp-half && : >$W/cache/eomgen/tmp-half/model.so && $s && echo "half $(wc -l <$W/count)" && sed 's/k=8/k=7/' $W/mine.model >$W/b.model && { $EOMSIM $W/b.model --t-end 0.1 --quiet & p1=$!; $EOMSIM $W/b.model --t-end 0.1 --quiet & p2=$!; $EOMSIM $W/b.model --t-end 0.1 --quiet; a=$?; wait $p1 && wait $p2 && [ $a = 0 ]; } && echo "together ok"
# stdout: truncated 2
# stdout: bad key 3
# stdout: half 3
# stdout: together ok
# no-stderr: error
# then: [ "$(ls $W/cache/eomgen | grep -vc '^tmp-')" = 2 ]
model osc
coordinates s=0.5
parameters m=2 k=8
body b mass m
  x = s
  y = 0
force s -k*s
