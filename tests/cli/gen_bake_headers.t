# --bake l=1,m=5: the headers count, name and list the parameters that are left
# run: $EOMGEN models/biped.model --bake l=1,m=5 -o $W
# then: grep -q '#define BIPED_NP 3' $W/biped_lagrange.h
# then: grep -q '#define BIPED_P_NAMES { "M", "g", "gamma" }' $W/biped_lagrange.h
# then: grep -q '#define BIPED_BAKED "l=1,m=5"' $W/biped_lagrange.h
# then: grep -q 'Baked parameters (constants in the code, not in p): l = 1, m = 5' $W/biped_tmt.h
