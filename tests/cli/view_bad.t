# --view takes one of its four words, goes with --strip or --animate, and is refused for a planar model (drawn in its own plane), each before anything runs
# run: $EOMSIM tests/models/spherical.model --strip $W/s.png --view top 2>$W/a; echo "status $?" >>$W/a; $EOMSIM tests/models/spherical.model --view xz 2>>$W/a; echo "status $?" >>$W/a; $EOMSIM pendulum --strip $W/p.png --view xz
# status: 2
# stderr-first: eomsim: error: --view: model pendulum is planar: its pictures are drawn in its own plane
# then: grep -qx "eomsim: error: --view takes iso, xz, yz or xy, not 'top'" $W/a
# then: grep -qx "eomsim: error: --view goes with --strip or --animate" $W/a
# then: [ "$(grep -c '^status 2$' $W/a)" = 2 ]
# then: [ ! -e $W/s.png ] && [ ! -e $W/p.png ]
