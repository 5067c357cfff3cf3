# --bake l=1e30 
# run: $EOMGEN models/biped.model --bake 'l=1e30' -o $W
# status: 2
# stderr-first: eomgen: --bake takes NAME=NUMBER[,NAME=NUMBER...], not 'l=1e30' (the number does not fit an exact 64-bit rational)
