# Two runs on the same model write the same files, byte for byte
# setup: mkdir $W/a $W/b && $EOMGEN models/biped.model -o $W/a
# run: $EOMGEN models/biped.model -o $W/b
# then: [ "$(ls $W/a)" = "$(ls $W/b)" ] && [ -n "$(ls $W/a)" ]
# then: for f in $W/a/*; do cmp $f $W/b/${f##*/} || exit 1; done
