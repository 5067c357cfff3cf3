# -o '' is refused before any work, rather than writing into /
# run: $EOMGEN models/pendulum.model -o ''
# status: 1
# stderr-first: eomgen: error: -o needs a folder name, not an empty one
