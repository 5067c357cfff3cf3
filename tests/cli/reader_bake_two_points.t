# --bake l=1.5.5 
# run: $EOMGEN models/biped.model --bake 'l=1.5.5' -o $W
# status: 2
# stderr-first: eomgen: --bake takes NAME=NUMBER[,NAME=NUMBER...], not 'l=1.5.5' (a second decimal point)
