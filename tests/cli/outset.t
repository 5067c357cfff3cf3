# gen/outset.c's unit test (tests/outset_test.c), compiled with its fault hooks: all-or-nothing
# commits, rollback after a failed rename, no .part after a signal, escaped paths, FIFOs, devices
# and descriptors written through, a failed write's reason, fsync before rename and of the folder
# run: $CC -std=c11 -D_POSIX_C_SOURCE=200809L -DOUTSET_FAULTS -O1 -g -Wall -Wextra -Wshadow -Wconversion -Wstrict-prototypes -Wmissing-prototypes -Werror -Igen -Itests tests/outset_test.c gen/outset.c -o $W/outset_test && $W/outset_test $W/d
# stdout: ok outset-failed-rename-restores
# stdout: ok outset-signal
# stdout: ok outset-fifo-through
# stdout: ok outset-fifo-nowait
# stdout: ok outset-devices-through
# stdout: ok outset-descriptor-through
# stdout: ok outset-write-reason
# stdout: ok outset-sync-order
# no-stderr: not ok
