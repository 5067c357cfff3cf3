# -d's sizes are held back like warnings: with a bad model the error is still the first line
# run: $EOMGEN -d tests/bad/potential_overflow.model -o $W
# status: 1
# stderr-first: tests/bad/potential_overflow.model:9:11: error: coefficient overflow: an exact rational exceeds 64 bits
