# --method names one of the methods or both
# run: $EOMSIM biped --method euler
# status: 2
# stderr: --method takes lagrange, tmt or both
