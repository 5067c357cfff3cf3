# A path with a newline and an ESC is printed escaped, never raw
# run: $EOMGEN "$(printf 'x\nz\033.model')" -o $W
# status: 1
# stderr-first: eomgen: error: cannot read 'x\012z\033.model': No such file or directory
