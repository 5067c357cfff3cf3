# eomsim rejects an option it does not know
# run: $EOMSIM biped --frobnicate
# status: 2
# stderr: unknown option '--frobnicate'
