# A model that cannot be read says why, in the documented form
# run: $EOMGEN tests/cli/no_such.model -o $W
# status: 1
# stderr-first: eomgen: error: cannot read 'tests/cli/no_such.model': No such file or directory
