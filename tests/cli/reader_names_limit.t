# 101 000 parameters with defaults meet the names limit (a mark array per default used to
# exhaust the 3 GiB memory limit first)
# run: awk 'BEGIN { print "model big"; print "coordinates q"; for (i = 0; i < 101; i++) { s = "parameters"; for (j = 0; j < 1000; j++) s = s " p" (i * 1000 + j) "=1"; print s }; print "body b mass 1"; print "  x = q"; print "  y = 0" }' >$W/big.model && $EOMGEN $W/big.model -o $W
# status: 1
# stderr: :102:
# stderr: error: more than 100000 names
# no-stderr: model too large
