# --cc and --cflags are split at white space into the compiler's arguments and never given to a shell: a ';', '$(...)', backquotes or '#' in them run nothing (no marker file), the run fails with the compiler's own error; several spaces or tabs between flags are one separator, and a program name with a relative path is found from the caller's folder
# setup: sed -n '/^model osc/,$p' $CASE >$W/mine.model
# setup: printf '#!/bin/sh\nfor a; do echo "[$a]"; done >%s/args\nexec cc "$@"\n' $(realpath $W) >$W/cc.sh && chmod +x $W/cc.sh
# run: export XDG_CACHE_HOME=$(realpath $W)/cache; $EOMSIM $W/mine.model --t-end 0.1 --cflags "-O2; touch $W/pwned #" 2>$W/semi; echo "semi $?"; $EOMSIM $W/mine.model --t-end 0.1 --cflags '-O2 $(touch pwned2) `touch pwned3`' 2>$W/subst; echo "subst $?"; $EOMSIM $W/mine.model --t-end 0.1 --cc $W/cc.sh --cflags "  -O1	 -DEOM_UNUSED=1  " >$W/ok; echo "words $?"
# stdout: semi 1
# stdout: subst 1
# stdout: words 0
# then: [ ! -e $W/pwned ] && [ ! -e pwned2 ] && [ ! -e pwned3 ] && [ ! -e '$(touch' ]
# then: grep -q "^eomsim: error: the C compiler (cc -O2; touch .*/pwned #) exited with status 1 on model 'osc'" $W/semi
# then: [ "$(sed -n '1,3p' $W/args | tr -d '\n')" = "[-O1][-DEOM_UNUSED=1][-fPIC]" ] && grep -q 'final state' $W/ok
model osc
coordinates s=0.5
parameters m=2 k=8
body b mass m
  x = s
  y = 0
force s -k*s
