# --bake l=+2 bakes 2 (it used to bake 0): the same code as l=2 and as l=20e-1
# run: mkdir -p $W/a $W/b $W/c && $EOMGEN models/biped.model --bake l=+2 -o $W/a && $EOMGEN models/biped.model --bake l=2 -o $W/b && $EOMGEN models/biped.model --bake l=20e-1 -o $W/c
# then: cmp $W/a/biped_lagrange.c $W/b/biped_lagrange.c && cmp $W/a/biped_tmt.c $W/b/biped_tmt.c
# then: cmp $W/c/biped_lagrange.c $W/b/biped_lagrange.c
# then: grep -q '#define BIPED_BAKED "l=+2"' $W/a/biped_lagrange.h
