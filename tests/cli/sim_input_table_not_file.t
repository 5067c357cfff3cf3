# --input NAME=FILE.csv reads a regular file or a pipe of at most 64 MiB: a device (/dev/zero,
# which never ends) and a folder are refused by what they are, a larger file by its size before
# it is read, an endless pipe once 64 MiB have come; a FIFO that a writer fills is read.
# setup: ln -s /dev/zero $W/zero.csv && mkdir $W/dir.csv && truncate -s 65M $W/huge.csv && mkfifo $W/yes.csv $W/fifo.csv
# run: timeout 20 $EOMSIM cartpole --input push=$W/zero.csv
# status: 2
# stderr: zero.csv' is a character device: a table is read from a regular file or a pipe
# then: ! timeout 20 $EOMSIM cartpole --input push=$W/dir.csv 2>$W/e1 && grep -q "dir.csv' is a folder: a table is read from a regular file or a pipe" $W/e1
# then: ! timeout 20 $EOMSIM cartpole --input push=$W/huge.csv 2>$W/e2 && grep -q "huge.csv' has 68157440 bytes, more than a table's limit of 64 MiB" $W/e2
# then: (yes 0,0 >$W/yes.csv 2>/dev/null &) && ! timeout 20 $EOMSIM cartpole --input push=$W/yes.csv 2>$W/e3 && grep -q "yes.csv' has more than a table's limit of 64 MiB" $W/e3
# then: (printf 't,push\n0,0.5\n1,0.5\n' >$W/fifo.csv &) && timeout 20 $EOMSIM cartpole --input push=$W/fifo.csv --csv $W/a.csv --method tmt >/dev/null && $EOMSIM cartpole --set push=0.5 --csv $W/b.csv --method tmt >/dev/null && cmp $W/a.csv $W/b.csv
