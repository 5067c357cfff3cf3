# eomsim names the models it has when asked for one it lacks
# run: $EOMSIM bipd
# status: 2
# stderr: no model 'bipd' in this build
