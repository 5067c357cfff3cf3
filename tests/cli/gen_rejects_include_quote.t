# --include takes a plain header name, no quote; nothing is written
# setup: mkdir $W/out
# run: $EOMGEN models/biped.model --include 'a"b.h' -o $W/out
# status: 2
# stderr-first: eomgen: --include: 'a"b.h' is not a plain header name
# then: [ -z "$(ls -A $W/out)" ]
