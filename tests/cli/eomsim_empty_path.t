# An empty output path is refused before anything runs
# run: $EOMSIM biped --csv ''
# status: 2
# stderr-first: eomsim: error: --csv: the file name is empty
