# 80 independent point masses (tests/masses_model.sh): M is diagonal and dR/dq and dR/dqd are
# diagonal or zero, so the zero cells are one loop per array, not 6400 lines each, and the
# solve of accel is one division per mass with no elimination product at all: the method file
# stays under 100 KB (it was 2 MB of zeros and a dense 80 x 80 L D L'); the solve is split into
# pieces of 4 KB, so a pivot made at the end of one piece is read by the next from w[]
# setup: sh tests/masses_model.sh 80 >$W/m.model
# run: $EOMGEN $W/m.model -o $W/out
# then: [ "$(wc -c <$W/out/masses80_lagrange.c)" -lt 100000 ]
# then: [ "$(grep -c '= 1.0/\(d[0-9]*\|w\[[0-9]*\]\);' $W/out/masses80_lagrange.c)" = 80 ]
# then: ! grep -q 'e[0-9]*_[0-9]* = \|l[0-9]*_[0-9]\*' $W/out/masses80_lagrange.c
# then: ! grep -q '^	\(M\|Rq\|Rqd\|J\)\[[0-9]*\] = 0\.0;' $W/out/masses80_lagrange.c $W/out/masses80_model.c
# then: grep -q 'for (int i = 0; i < 6400; i++)' $W/out/masses80_lagrange.c
