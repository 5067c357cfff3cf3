# a number with trailing text is refused
# run: $EOMSIM biped --t-end 1x
# status: 2
# stderr: '1x' is not a finite number
