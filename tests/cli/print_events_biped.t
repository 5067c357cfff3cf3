# eomgen --print shows the ground and the events in the model's own lines, each expression in its
# canonical form.  The expected lines are models/biped.model's ground line (31) and its event
# (lines 42-44) as written there, comments dropped: their canonical forms print as written.  The
# printed lines are model text that means the same: the biped with its ground and event lines
# replaced by them generates the same files byte for byte.  LaTeX: the same, by hand in its
# notation.  A model without a ground line or events (the pendulum) prints neither.
# run: $EOMGEN --print text models/biped.model >$W/out.txt
# then: sed -n '/^# the ground/,$p' $W/out.txt >$W/ev.txt && printf '%s\n' '# the ground (through the origin, with this normal) and the events' 'ground sin(gamma), cos(gamma)' 'event heelstrike when cos(alpha) - cos(beta) falling if -1/50 + sin(alpha) + sin(beta) > 0' '  impact toe release' '  set alpha = -beta, beta = -alpha' | cmp - $W/ev.txt
# then: grep -v '^ground \|^event \|^  impact \|^  set ' models/biped.model >$W/b.model && sed 1d $W/ev.txt >>$W/b.model && mkdir $W/a $W/b && $EOMGEN models/biped.model -o $W/a && $EOMGEN $W/b.model -o $W/b && for f in $W/a/*; do cmp $f $W/b/${f##*/} || exit 1; done
# then: $EOMGEN --print latex models/biped.model >$W/out.tex && grep -qxF '\text{ground: } n = \left(\sin\left(\gamma\right), \cos\left(\gamma\right)\right)' $W/out.tex
# then: grep -qxF '\text{event heelstrike: } \cos\left(\alpha\right) - \cos\left(\beta\right) \text{ falls through } 0 \text{ while } -\frac{1}{50} + \sin\left(\alpha\right) + \sin\left(\beta\right) > 0' $W/out.tex
# then: grep -qxF '\text{impact of toe, released (it stops and becomes the origin)}' $W/out.tex && grep -qxF '\alpha^{+} = -\beta, \quad \beta^{+} = -\alpha' $W/out.tex
# then: $EOMGEN --print text models/pendulum.model >$W/pend.txt && ! grep -q '^ground\|^event\|the events' $W/pend.txt && grep -q '^M\[' $W/pend.txt
