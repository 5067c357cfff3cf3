# Flags with which the compiler succeeds but makes no loadable object (--cflags -Wl,--version: the linker prints its version and links nothing; -Wl,--version with -o elsewhere is the same) end in a clear error naming --cc and --cflags, not in a cache error; and a model.so that is not a shared object (a --cc that writes text there and exits 0) is an error that says it cannot be loaded and names them too
# setup: sed -n '/^model osc/,$p' $CASE >$W/mine.model
# setup: printf '#!/bin/sh\nwhile [ "$1" != -o ]; do shift; done\necho text >"$2"\n' >$W/fake.sh && chmod +x $W/fake.sh
# run: export XDG_CACHE_HOME=$(realpath $W)/cache; $EOMSIM $W/mine.model --t-end 0.1 --cflags -Wl,--version >/dev/null 2>$W/version; echo "version $?"; $EOMSIM $W/mine.model --t-end 0.1 --no-cache --cc $W/fake.sh >/dev/null 2>$W/reloc; echo "reloc $?"
# stdout: version 1
# stdout: reloc 1
# then: grep -q "^eomsim: error: the C compiler (cc -Wl,--version) succeeded on model 'osc' but made no loadable object '.*/model.so' (No such file or directory): its --cc and --cflags must compile and link a shared object" $W/version && ! grep -q 'cache entry' $W/version
# then: grep -q "^eomsim: error: cannot load the compiled model '.*/model.so': .*: the compiler's --cc and --cflags must make a shared object" $W/reloc
model osc
coordinates s=0.5
parameters m=2 k=8
body b mass m
  x = s
  y = 0
force s -k*s
