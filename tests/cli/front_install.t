# make install PREFIX=...: both tools, templates, libeomrt.a, eom.h, eomrt.pc and man pages; the
# install moved elsewhere still finds its own templates (an edited installed template shows) and
# runs a model file; make uninstall removes every file it installed; DESTDIR stages the same
# setup: sed -n '/^model osc/,$p' $CASE >$W/mine.model
# run: make -s install B=$B PREFIX=$W/p >$W/make.log && mv $W/p $W/q && $W/q/bin/eomgen --version && $W/q/bin/eomsim --version && XDG_CACHE_HOME=$(realpath $W)/cache $W/q/bin/eomsim $W/mine.model --t-end 2 --method lagrange && sed -i 's|{{BANNER}}|/* installed copy */|' $W/q/share/eomgen/templates/method.c.in && $W/q/bin/eomgen $W/mine.model -o $W/out && grep -q "installed copy" $W/out/osc_lagrange.c && echo "own templates" && (cd $W/q && find . -type f | sort) >$W/files && make -s uninstall B=$B PREFIX=$W/q && echo "left: $(find $W/q -type f | wc -l)" && make -s install B=$B DESTDIR=$W/d PREFIX=/opt/x >/dev/null && (cd $W/d/opt/x && find . -type f | sort) | cmp - $W/files && make -s uninstall B=$B DESTDIR=$W/d PREFIX=/opt/x && echo "staged left: $(find $W/d -type f | wc -l)"
# stdout: eomgen 0.1.0
# stdout: eomsim 0.1.0
# stdout: final state (lagrange): s = -0.3268218
# stdout: own templates
# stdout: left: 0
# stdout: staged left: 0
# then: for f in bin/eomgen bin/eomsim lib/libeomrt.a lib/pkgconfig/eomrt.pc include/eom.h share/eomgen/templates/method.c.in share/eomgen/templates/registry_model.c.in share/man/man1/eomgen.1 share/man/man1/eomsim.1; do grep -qx "./$f" $W/files || { echo "missing $f"; exit 1; }; done
# then: [ ! -d $W/q/share/eomgen ]
model osc
coordinates s=0.5
parameters m=2 k=8
body b mass m
  x = s
  y = 0
force s -k*s
