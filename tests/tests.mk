# tests.mk: included by the Makefile.

# the man pages too: cases read them, and cases that install would otherwise remake them at once
test: $(B)/eomgen $(B)/libeomgen.a $(B)/eomsim $(B)/libeomrt.a $(MANS)
	@CC="$(CC)" CFLAGS="-std=c11 -O1 -g -D_POSIX_C_SOURCE=200809L $(SAN)" RT_LIBS="$(RT_LIBS)" \
		SUNDIALS=$(SUNDIALS) SANITIZE=$(SANITIZE) B=$(B) sh tests/run.sh

bench: $(B)/eomgen $(B)/eomsim $(B)/libeomrt.a
	@B=$(B) RT_LIBS="$(RT_LIBS)" sh tests/bench.sh

# make fuzz [FUZZ_TIME=seconds]: libFuzzer on the whole generator, from the committed corpus;
# new inputs stay in build/fuzz/corpus, findings are written to build/fuzz/ as crash-* files.
FUZZ_TIME ?= 60
FUZZ_CC   ?= clang
$(B)/fuzz/fuzz_eomgen: tests/fuzz/fuzz.c $(LIB_SRC) gen/eomgen.h
	@mkdir -p $(dir $@)
	@printf 'int LLVMFuzzerTestOneInput(const char *d, unsigned long n) { return (int)(d[0] + n); }\n' | \
		$(FUZZ_CC) -fsanitize=fuzzer -x c - -o $(B)/fuzz/probe 2>/dev/null || { \
		echo "make fuzz needs clang with libFuzzer: apt-get install clang libclang-rt-14-dev" >&2; exit 1; }
	$(FUZZ_CC) -std=c11 -D_POSIX_C_SOURCE=200809L -g -O1 -fsanitize=fuzzer,address,undefined \
		-fno-sanitize-recover=undefined tests/fuzz/fuzz.c $(LIB_SRC) -lm -o $@

fuzz: $(B)/fuzz/fuzz_eomgen
	@mkdir -p $(B)/fuzz/corpus
	cp tests/fuzz/corpus/* $(B)/fuzz/corpus/
	cd $(B)/fuzz && ./fuzz_eomgen -max_total_time=$(FUZZ_TIME) -timeout=10 -rss_limit_mb=2048 \
		-max_len=4096 -dict=$(CURDIR)/tests/fuzz/model.dict corpus
