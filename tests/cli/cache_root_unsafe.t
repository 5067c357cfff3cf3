# A cache folder writable by group and others (chmod 777), or another user's (chown nobody; the case runs as root), is not used: a warning names it and the reason, and the run goes on as with --no-cache (it compiles afresh, adds nothing to the folder and succeeds)
# setup: sed -n '/^model osc/,$p' $CASE >$W/mine.model
# setup: printf '#!/bin/sh\ncase " $* " in *" -shared "*) echo x >>%s/count ;; esac\nexec cc "$@"\n' $W >$W/cc.sh && chmod +x $W/cc.sh
# run: export XDG_CACHE_HOME=$(realpath $W)/cache; C=$XDG_CACHE_HOME/eomgen; s="$EOMSIM $W/mine.model --cc $W/cc.sh --t-end 0.1"; $s >/dev/null && [ "$(stat -c %a $C)" = 700 ] && echo "made 0700" && chmod 777 $C && ls $C >$W/before && $s >$W/open && echo "open: $(wc -l <$W/count)" && chmod 700 $C && chown nobody $C && $s >$W/other && echo "other: $(wc -l <$W/count)" && ls $C | cmp - $W/before && echo unchanged
# stdout: made 0700
# stdout: open: 2
# stdout: other: 3
# stdout: unchanged
# stderr: eomsim: warning: the compile cache is not used: '
# stderr: /eomgen' is writable by group and others (mode 0777); 
# stderr: /eomgen' belongs to uid 65534, not to this user (uid 0); 
# no-stderr: error
# then: grep -q 'final state' $W/open && grep -q 'final state' $W/other && ! grep -q 'cached in' $W/open && ! grep -q 'cached in' $W/other
model osc
coordinates s=0.5
parameters m=2 k=8
body b mass m
  x = s
  y = 0
force s -k*s
