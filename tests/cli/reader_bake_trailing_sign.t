# --bake l=1e1- 
# run: $EOMGEN models/biped.model --bake 'l=1e1-' -o $W
# status: 2
# stderr-first: eomgen: --bake takes NAME=NUMBER[,NAME=NUMBER...], not 'l=1e1-' (characters after the number)
