# sin and cos calls in the emitted code: chain20's dynamics at most 2 per coordinate (40), the
# biped's no more than its direct calls (4), double and float; a function split into pieces
# (chain20's, past 4 KB) is counted with its pieces
# run: set -e; sh tests/chain_model.sh 20 >$W/chain20.model; $EOMGEN $W/chain20.model -o $W; $EOMGEN models/biped.model -o $W; mkdir -p $W/f; $EOMGEN --real float $W/chain20.model -o $W/f; $EOMGEN --real float models/biped.model -o $W/f; for f in $W/chain20_lagrange.c $W/chain20_tmt.c $W/biped_lagrange.c $W/f/chain20_tmt.c $W/f/biped_tmt.c; do for fn in mass forces dynamics; do printf '%s %s %s\n' $(basename $(dirname $f)) $(basename $f .c) $fn; awk -v f="_$fn(" -v g="_${fn}_part" '(index($0, f) || index($0, g)) && /^(static )?(void|int) / { on = 1 } on && /^}/ { on = 0 } on' $f | grep -oE '(^|[^a-z_])(sin|cos)f?\(' | wc -l; done; done | paste - - >$W/calls
# then: awk '$2 ~ /chain20/ && $4 > 40 { bad = 1 } $2 ~ /biped/ && $3 == "dynamics" && $4 > 4 { bad = 1 } END { exit bad }' $W/calls
# then: [ "$(grep -c . $W/calls)" = 15 ] && awk '$4 == 0 && $2 ~ /chain20/ { bad = 1 } END { exit bad }' $W/calls
