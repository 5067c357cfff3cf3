# The installed eomrt.pc answers from wherever the install was moved, and its flags build and
# link a program against the installed runtime (the built-in pendulum's table, 1 coordinate)
# needs: pkg-config apt-get install pkgconf
# setup: make -s install B=$B PREFIX=$W/p >$W/make.log && mv $W/p $W/q
# setup: printf '#include "eom.h"\n#include <stdio.h>\nint main(void) { const RtModel *m = rt_find_model("pendulum"); printf("nq %%d\\n", m ? m->nq : -1); return 0; }\n' >$W/use.c
# run: export PKG_CONFIG_PATH=$W/q/lib/pkgconfig; pkg-config --modversion eomrt && pkg-config --libs eomrt && $CC $CFLAGS $(pkg-config --cflags eomrt) $W/use.c $(pkg-config --libs eomrt) -o $W/use && $W/use
# stdout: 0.1.0
# stdout: -leomrt
# stdout: nq 1
