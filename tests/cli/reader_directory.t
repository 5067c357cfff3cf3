# A folder given as the model is refused with the reason
# run: $EOMGEN $W -o $W
# status: 1
# stderr: error: cannot read
# stderr: Is a directory
