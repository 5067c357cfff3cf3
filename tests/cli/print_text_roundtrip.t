# eomgen --print text writes expressions the model language reads back: each printed F[q], with
# q_dot written dot(q), subtracted from the model as a force line, leaves F = 0 in the model's
# canonical form (checked for every cell of chain4, whose forces group many trig terms)
# run: $EOMGEN --print text models/chain4.model >$W/out.txt
# then: cp models/chain4.model $W/zero.model && sed -n 's/^F\[\([a-z0-9_]*\)\] = \(.*\)$/force \1 -(\2)/p' $W/out.txt | sed 's/\([a-z0-9]*\)_dot/dot(\1)/g' >>$W/zero.model && $EOMGEN --print text $W/zero.model >$W/zero.txt
# then: [ "$(grep -c '^F\[' $W/zero.txt)" = 4 ] && ! grep '^F\[' $W/zero.txt | grep -v ' = 0$'
# then: grep -q '^M\[th1,th2\] = ' $W/out.txt && grep -q 'th2_dot^2' $W/out.txt
