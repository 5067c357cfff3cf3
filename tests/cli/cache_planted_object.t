# An entry whose model.so was replaced by another object (one whose constructor writes a marker file) is never loaded: its bytes do not match the SHA-256 the key recorded at build time (checked against sha256sum), a warning says so, and the entry is built again
# setup: sed -n '/^model osc/,$p' $CASE >$W/mine.model
# setup: printf '#include <stdio.h>\n#include <stdlib.h>\n__attribute__((constructor)) static void planted(void) { FILE *f = fopen(getenv("EOM_MARK"), "w"); if (f) fclose(f); }\n' >$W/planted.c && $CC -shared -fPIC $W/planted.c -o $W/planted.so
# setup: EOM_MARK=$W/proof LD_PRELOAD=$(realpath $W)/planted.so /bin/true && [ -e $W/proof ]
# run: export XDG_CACHE_HOME=$(realpath $W)/cache EOM_MARK=$W/marker; s="$EOMSIM $W/mine.model --t-end 0.1"; $s >/dev/null && e=$(ls -d $XDG_CACHE_HOME/eomgen/*) && cp $W/planted.so $e/model.so && $s >$W/out && echo ran && $s >$W/again
# stdout: ran
# stderr: eomsim: warning: '
# stderr: /model.so' does not match the SHA-256 its key records: never loaded, the entry is built again
# no-stderr: error
# then: [ ! -e $W/marker ]
# then: grep -q 'final state' $W/out && grep -q 'generated and compiled' $W/out && ! grep -q generated $W/again
# then: e=$(ls -d $W/cache/eomgen/*) && ! cmp -s $e/model.so $W/planted.so && [ "$(tail -n 1 $e/key)" = "model.so sha256 $(sha256sum <$e/model.so | cut -c1-64)" ]
model osc
coordinates s=0.5
parameters m=2 k=8
body b mass m
  x = s
  y = 0
force s -k*s
