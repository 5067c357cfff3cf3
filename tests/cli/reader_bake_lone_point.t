# --bake l=. 
# run: $EOMGEN models/biped.model --bake 'l=.' -o $W
# status: 2
# stderr-first: eomgen: --bake takes NAME=NUMBER[,NAME=NUMBER...], not 'l=.' (no digits)
