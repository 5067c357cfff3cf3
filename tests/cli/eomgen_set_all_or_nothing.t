# A set that cannot be completed (one target is a folder) leaves every old file as it was, and
# no temporary behind
# run: $EOMGEN models/biped.model -o $W/o && cp -r $W/o $W/keep && rm $W/o/biped_model.c && mkdir $W/o/biped_model.c && $EOMGEN --real float models/biped.model -o $W/o
# status: 1
# stderr: error: cannot write '
# stderr: biped_model.c': Is a directory
# then: for f in biped_lagrange.c biped_lagrange.h biped_tmt.c biped_tmt.h biped_model.h; do cmp $W/o/$f $W/keep/$f || exit 1; done
# then: [ "$(ls -A $W/o | wc -l)" = 6 ]
