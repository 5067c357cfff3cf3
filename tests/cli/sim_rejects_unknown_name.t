# --set names a parameter or input of the model
# run: $EOMSIM biped --set lx=2
# status: 2
# stderr: no parameter or input 'lx'
