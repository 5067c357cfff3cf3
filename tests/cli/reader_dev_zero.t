# /dev/zero meets the file-size limit, read in bounded chunks, not the memory limit after 3 GiB
# run: $EOMGEN /dev/zero -o $W
# status: 1
# stderr-first: /dev/zero:1:1: error: file larger than 16777216 bytes
