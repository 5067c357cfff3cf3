# --bake takes a number after the =; nothing is written
# setup: mkdir $W/out
# run: $EOMGEN models/biped.model --bake l=1x -o $W/out
# status: 2
# stderr-first: eomgen: --bake takes NAME=NUMBER[,NAME=NUMBER...], not 'l=1x' (characters after the number)
# then: [ -z "$(ls -A $W/out)" ]
