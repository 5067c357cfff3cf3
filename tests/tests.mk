# tests.mk: included by the Makefile.

test: $(B)/eomgen $(B)/libeomgen.a $(B)/eomsim $(B)/libeomrt.a
	@CC="$(CC)" CFLAGS="-std=c11 -O1 -g -D_POSIX_C_SOURCE=200809L $(SAN)" RT_LIBS="$(RT_LIBS)" \
		SUNDIALS=$(SUNDIALS) B=$(B) sh tests/run.sh

bench: $(B)/eomgen
	@B=$(B) sh tests/bench.sh
