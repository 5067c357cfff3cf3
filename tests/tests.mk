# tests.mk: included by the Makefile.

test: $(B)/eomgen $(B)/libeomgen.a
	@CC="$(CC)" CFLAGS="-std=c11 -O1 -g -D_POSIX_C_SOURCE=200809L $(SAN)" B=$(B) sh tests/run.sh

bench: $(B)/eomgen
	@B=$(B) sh tests/bench.sh
