# The line limit holds for a line's last token too (it used to be counted only at its start)
# run: { printf 'model t\ncoordinates q\nbody b mass 1\n  x = q*'; head -c 4194300 /dev/zero | tr '\0' 1; printf '\n  y = 0\n'; } >$W/long.model && $EOMGEN $W/long.model -o $W
# status: 1
# stderr: long.model:4:4194305: error: line longer than 4194304 characters
