# nan is not a finite number
# run: $EOMSIM biped --q0 nan,0
# status: 2
# stderr: 'nan' is not a finite number
