# eomgen --bake and eomsim's --set, --q0 and --t-end read numbers with one parser: the same texts
# are refused with the same reason, the same texts accepted
# run: for v in 1e1- --1 1.5.5 . 0x10 inf 1e 1x; do a=$($EOMGEN models/biped.model --bake l=$v -o $W 2>&1 >/dev/null | sed -n "s/.*(\(.*\))$/\1/p"); b=$($EOMSIM biped --set l=$v --t-end 0.01 2>&1 >/dev/null | sed -n "s/.*(\(.*\))$/\1/p"); c=$($EOMSIM biped --q0 $v,0 --t-end 0.01 2>&1 >/dev/null | sed -n "s/.*(\(.*\))$/\1/p"); echo "$v: $a / $b / $c"; [ -n "$a" ] && [ "$a" = "$b" ] && [ "$b" = "$c" ] || exit 1; done
# then: for v in +2 2 0.5 .25 2.5e-1 1E+1; do $EOMGEN models/biped.model --bake l=$v -o $W/ok >/dev/null 2>&1 && $EOMSIM biped --set l=$v --t-end 0.01 --quiet || { echo "refused $v" >&2; exit 1; }; done
# stdout: 1.5.5: a second decimal point / a second decimal point / a second decimal point
