# --set takes name=value
# run: $EOMSIM biped --set l
# status: 2
# stderr: expected name=value
