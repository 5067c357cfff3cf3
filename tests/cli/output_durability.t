# Durability (as git and SQLite do it): every file of an output set is fsync'ed before its rename, and its folder after the renames; the sequence read from strace -y of eomgen -o and eomsim --csv
# needs: strace the system calls are read from strace (apt-get install strace)
# run: mkdir $W/o; strace -f -y -qq -o $W/gen.trace -e trace=fsync,rename,renameat,renameat2 $EOMGEN models/pendulum.model -o $W/o; echo "eomgen $?"; strace -f -y -qq -o $W/sim.trace -e trace=fsync,rename,renameat,renameat2 $EOMSIM pendulum --t-end 0.1 --csv $W/o/p.csv --quiet; echo "eomsim $?"
# stdout: eomgen 0
# stdout: eomsim 0
# setup: printf '%s\n' '{ sub(/^[0-9]+ +/, "") }' '/^fsync\(/ { p = $0; sub(/^fsync\([0-9]+</, "", p); sub(/>\).*/, "", p); n = split(p, c, "/"); if (substr(c[n], 1, 1) == ".") synced[c[n]] = 1; else if (renamed) folder = 1; next }' '/^rename/ { if (folder) bad = bad " rename after the folder sync"; t = $0; sub(/^rename[a-z0-9]*\(/, "", t); sub(/^AT_FDCWD, /, "", t); s = t; sub(/",.*/, "", s); n = split(s, c, "/"); if (!(c[n] in synced)) bad = bad " " c[n] " not synced before its rename"; renamed++ }' 'END { if (renamed < WANT) bad = bad " " renamed " renames"; if (!folder) bad = bad " no folder sync after the renames"; if (bad != "") { print bad; exit 1 } }' >$W/order.awk
# then: awk -v WANT=5 -f $W/order.awk $W/gen.trace && awk -v WANT=2 -f $W/order.awk $W/sim.trace
