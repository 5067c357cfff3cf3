# The line limit holds for a comment too (comments used to be skipped by it)
# run: { printf 'model t\n#'; head -c 4194304 /dev/zero | tr '\0' a; printf '\ncoordinates q\nbody b mass 1\n  x = q\n  y = 0\n'; } >$W/long.model && $EOMGEN $W/long.model -o $W
# status: 1
# stderr: long.model:2:4194305: error: line longer than 4194304 characters
