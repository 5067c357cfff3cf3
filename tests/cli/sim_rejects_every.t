# --every is a positive interval
# run: $EOMSIM biped --every 0
# status: 2
# stderr: --every must be positive
