# --bake takes NAME=NUMBER pairs; nothing is written
# setup: mkdir $W/out
# run: $EOMGEN models/biped.model --bake l -o $W/out
# status: 2
# stderr-first: eomgen: --bake takes NAME=NUMBER[,NAME=NUMBER...], not 'l' (no '=' between a name and a number)
# then: [ -z "$(ls -A $W/out)" ]
