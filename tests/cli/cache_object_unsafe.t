# A model.so that is writable by its group, or an entry another user owns (chown -R nobody; the case runs as root), is never loaded even when the key records that object's own hash (a planted object whose constructor writes a marker): a warning names the file or folder and the reason, the run compiles afresh as with --no-cache and leaves the entry as it was
# setup: sed -n '/^model osc/,$p' $CASE >$W/mine.model
# setup: printf '#include <stdio.h>\n#include <stdlib.h>\n__attribute__((constructor)) static void planted(void) { FILE *f = fopen(getenv("EOM_MARK"), "w"); if (f) fclose(f); }\n' >$W/planted.c && $CC -shared -fPIC $W/planted.c -o $W/planted.so
# setup: EOM_MARK=$W/proof LD_PRELOAD=$(realpath $W)/planted.so /bin/true && [ -e $W/proof ]
# run: export XDG_CACHE_HOME=$(realpath $W)/cache EOM_MARK=$W/marker; s="$EOMSIM $W/mine.model --t-end 0.1"; $s >/dev/null && e=$(ls -d $XDG_CACHE_HOME/eomgen/*) && cp $W/planted.so $e/model.so && sed -i "s/^model.so sha256 .*/model.so sha256 $(sha256sum <$W/planted.so | cut -c1-64)/" $e/key && chmod g+w $e/model.so && $s >$W/group && echo group ran && chmod g-w $e/model.so && chown -R nobody $e && $s >$W/other && echo other ran && cmp $e/model.so $W/planted.so && [ "$(stat -c %U $e)" = nobody ] && echo "entry left alone"
# stdout: group ran
# stdout: other ran
# stdout: entry left alone
# stderr: eomsim: warning: the compile cache is not used: '
# stderr: /model.so' is writable by its group (mode 0775); 
# stderr: ' belongs to uid 65534, not to this user (uid 0); 
# no-stderr: error
# then: [ ! -e $W/marker ]
# then: grep -q 'final state' $W/group && grep -q 'final state' $W/other && ! grep -q 'cached in' $W/group
model osc
coordinates s=0.5
parameters m=2 k=8
body b mass m
  x = s
  y = 0
force s -k*s
