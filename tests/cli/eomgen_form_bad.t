# --form takes one of its three words, and says which
# run: $EOMGEN --check --form expanded models/pendulum.model
# status: 2
# stderr-first: eomgen: --form takes auto, canonical or structured, not 'expanded'
