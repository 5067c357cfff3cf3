# --bake l=--1 
# run: $EOMGEN models/biped.model --bake 'l=--1' -o $W
# status: 2
# stderr-first: eomgen: --bake takes NAME=NUMBER[,NAME=NUMBER...], not 'l=--1' (no digits)
