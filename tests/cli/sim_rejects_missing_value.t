# an option that takes a value, given none
# run: $EOMSIM biped --csv
# status: 2
# stderr: --csv needs a value
