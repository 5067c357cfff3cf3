# eomgen: equations of motion of planar multibody models, derived twice, emitted as flat C.
#
#   make            build build/eomgen
#   make gen        regenerate generated/ from every models/*.model
#   make test       run the test suite (last line: N passed, N failed)
#   make bench      generation times and operation counts

CC      ?= cc
OPT     ?= -O2
WARN     = -Wall -Wextra -Wshadow -Wconversion -Wstrict-prototypes -Wmissing-prototypes
CFLAGS  ?= $(OPT) -g
ALL_CFLAGS = -std=c11 -D_POSIX_C_SOURCE=200809L $(WARN) $(CFLAGS) $(SAN)
LDLIBS   = -lm
B        = build

ifeq ($(SANITIZE),1)
SAN = -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined
endif

GEN_SRC  = $(wildcard gen/*.c)
GEN_OBJ  = $(GEN_SRC:gen/%.c=$(B)/gen/%.o)
LIB_OBJ  = $(filter-out $(B)/gen/main.o,$(GEN_OBJ))
MODELS   = $(wildcard models/*.model)
NAMES    = $(MODELS:models/%.model=%)

.PHONY: all gen test bench clean
all: $(B)/eomgen

$(B)/gen/%.o: gen/%.c gen/eomgen.h
	@mkdir -p $(dir $@)
	$(CC) $(ALL_CFLAGS) -DEOMGEN_TEMPLATES='"$(CURDIR)/templates"' -c $< -o $@

$(B)/eomgen: $(GEN_OBJ)
	$(CC) $(ALL_CFLAGS) $^ -o $@ $(LDLIBS)

$(B)/libeomgen.a: $(LIB_OBJ)
	rm -f $@
	ar rcs $@ $^

gen: $(B)/eomgen
	@status=0; for m in $(MODELS); do \
		$(B)/eomgen $$m -o generated || { echo "make gen: $$m failed; its files are kept as they were" >&2; status=1; }; \
	done; exit $$status

clean:
	rm -rf $(B)

include tests/tests.mk
