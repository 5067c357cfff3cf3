# A template that fails after other files were staged leaves the output folder as it was
# setup: cp -r templates $W/tmpl && printf '{{NO_SUCH_PLACEHOLDER}}\n' >>$W/tmpl/method.c.in
# setup: mkdir $W/keep && cp generated/biped_lagrange.c generated/biped_tmt.h $W/keep/
# setup: cp -r $W/keep $W/before
# run: $EOMGEN models/biped.model -o $W/keep --templates $W/tmpl
# status: 1
# stderr: unknown placeholder '{{NO_SUCH_PLACEHOLDER}}'
# then: diff -r $W/before $W/keep
