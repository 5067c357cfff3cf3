# --print takes text or latex
# run: $EOMGEN --print html models/biped.model
# status: 2
# stderr-first: eomgen: --print takes text or latex, not 'html'
