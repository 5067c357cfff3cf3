# eomgen: equations of motion of planar multibody models, derived twice, emitted as flat C.
#
#   make            build build/eomgen, regenerate what models/ changed, build build/eomsim
#                   and the man pages build/eomgen.1, build/eomsim.1
#   make run        the biped's stable gait and 20 steps of it down the slope, both derivations: build/run
#   make test       run the test suite (last line: N passed, N failed)
#   make gen        regenerate all of generated/ from models/*.model
#   make bench      generation times and operation counts
#   make install    install under $(DESTDIR)$(PREFIX); make uninstall removes it again
#   make help       the targets and options
#
# Options: SANITIZE=1 (AddressSanitizer and UBSan), SUNDIALS=0 (eomsim with RK4 only),
#   PREFIX=/usr/local and DESTDIR= (install, uninstall).

# The one version of eomgen, eomsim and the runtime (gen/home.c, eomrt.pc).
VERSION   = 0.1.0
PREFIX   ?= /usr/local
DESTDIR  ?=

CC       ?= cc
OPT      ?= -O2
CFLAGS   ?= $(OPT) -g
WARN      = -Wall -Wextra -Wshadow -Wconversion -Wstrict-prototypes -Wmissing-prototypes
ALL_CFLAGS = -std=c11 -D_POSIX_C_SOURCE=200809L $(WARN) $(CFLAGS) $(SAN)
LDLIBS    = -lm -pthread
B         = build
SUNDIALS ?= 1

ifeq ($(SANITIZE),1)
SAN = -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined
B   = build/san
endif

GEN_SRC   = $(wildcard gen/*.c)
GEN_OBJ   = $(GEN_SRC:gen/%.c=$(B)/gen/%.o)
LIB_OBJ   = $(filter-out $(B)/gen/main.o,$(GEN_OBJ))
LIB_SRC   = $(filter-out gen/main.c,$(GEN_SRC))
TEMPLATES = $(wildcard templates/*.in)
MODELS    = $(wildcard models/*.model)
NAMES     = $(MODELS:models/%.model=%)
GEN_C     = $(foreach n,$(NAMES),generated/$(n)_lagrange.c generated/$(n)_tmt.c generated/$(n)_model.c)
GEN_OUT   = $(GEN_C) generated/eom_models.c
MANS      = $(B)/eomgen.1 $(B)/eomsim.1

RT_SRC    = runtime/dense.c runtime/rhs.c runtime/rk4.c runtime/cvode_core.c runtime/cvode.c runtime/constrained.c runtime/cvode_proj.c runtime/sim.c \
            runtime/linear.c runtime/walk.c runtime/gait.c runtime/walkmap.c
RT_HDR    = runtime/eom.h
RT_OBJ    = $(RT_SRC:runtime/%.c=$(B)/rt/%.o) $(GEN_OUT:generated/%.c=$(B)/rt/gen/%.o)
ifeq ($(SUNDIALS),1)
RT_LIBS   = -lsundials_cvode
RT_DEFS   =
RT_NEED   = $(B)/sundials.ok
else
RT_LIBS   =
RT_DEFS   = -DRT_NO_CVODE
RT_NEED   =
endif
RT_LIBS  += -llapack
RT_CFLAGS = -std=c99 -D_POSIX_C_SOURCE=200809L $(WARN) $(CFLAGS) $(SAN) \
            -Iruntime -Igenerated -Igen $(RT_DEFS)

.PHONY: all gen run test bench fuzz clean install uninstall help
# The generated files are sources of their own (committed), never intermediates to delete.
.SECONDARY: $(GEN_OUT) $(GEN_OUT:.c=.h)
all: $(B)/eomgen $(B)/eomsim $(MANS)

$(B)/gen/%.o: gen/%.c gen/eomgen.h
	@mkdir -p $(dir $@)
	$(CC) $(ALL_CFLAGS) -DEOMGEN_TEMPLATES='"$(CURDIR)/templates"' \
		-DEOMGEN_VERSION='"$(VERSION)"' -MMD -MP -c $< -o $@

$(B)/gen/home.o $(B)/gen/main.o: gen/home.h
$(B)/gen/home.o: Makefile

$(B)/eomgen: $(GEN_OBJ)
	$(CC) $(ALL_CFLAGS) $^ -o $@ $(LDLIBS)

$(B)/libeomgen.a: $(LIB_OBJ)
	rm -f $@
	ar rcs $@ $^

# One model's files, when it or the generator changed.  A failing model keeps its old files.
generated/%_lagrange.c generated/%_lagrange.h generated/%_tmt.c generated/%_tmt.h \
generated/%_model.c generated/%_model.h: models/%.model $(B)/eomgen $(TEMPLATES)
	$(B)/eomgen $< -o generated

generated/eom_models.c: $(MODELS) $(B)/eomgen $(TEMPLATES)
	$(B)/eomgen --registry -o generated $(MODELS)

# Everything, and the files of models that are gone removed.
gen: $(B)/eomgen
	@status=0; for m in $(MODELS); do \
		$(B)/eomgen $$m -o generated || { echo "make gen: $$m failed; its files are kept as they were" >&2; status=1; }; \
	done; \
	for f in generated/*_lagrange.c; do \
		n=$$(basename $$f _lagrange.c); [ -f models/$$n.model ] || \
		rm -f generated/$${n}_lagrange.[ch] generated/$${n}_tmt.[ch] generated/$${n}_model.[ch]; \
	done; \
	$(B)/eomgen --registry -o generated $(MODELS) || status=1; exit $$status

# CVODE's headers, installed with apt-get when missing and possible.
$(B)/sundials.ok:
	@mkdir -p $(B)
	@if ! printf '#include <cvode/cvode.h>\n' | $(CC) -E -x c - >/dev/null 2>&1; then \
		echo "SUNDIALS (CVODE) headers not found: installing libsundials-dev"; \
		if [ "$$(id -u)" = 0 ]; then \
			DEBIAN_FRONTEND=noninteractive apt-get update -qq && \
			DEBIAN_FRONTEND=noninteractive apt-get install -y -qq libsundials-dev; \
		elif command -v sudo >/dev/null 2>&1 && sudo -n true 2>/dev/null; then \
			sudo DEBIAN_FRONTEND=noninteractive apt-get install -y -qq libsundials-dev; \
		else \
			echo "Run: sudo apt-get install libsundials-dev   (or build without CVODE: make SUNDIALS=0)"; \
			exit 1; \
		fi; \
	fi
	@touch $@

# LAPACK (the linearization's eigenvalues and the LQR gain), installed the same way.
$(B)/lapack.ok:
	@mkdir -p $(B)
	@if ! printf 'int main(void) { return 0; }\n' | $(CC) -x c - -llapack -o $(B)/lapack.probe 2>/dev/null; then \
		echo "LAPACK not found: installing liblapack-dev"; \
		if [ "$$(id -u)" = 0 ]; then \
			DEBIAN_FRONTEND=noninteractive apt-get update -qq && \
			DEBIAN_FRONTEND=noninteractive apt-get install -y -qq liblapack-dev; \
		elif command -v sudo >/dev/null 2>&1 && sudo -n true 2>/dev/null; then \
			sudo DEBIAN_FRONTEND=noninteractive apt-get install -y -qq liblapack-dev; \
		else \
			echo "Run: sudo apt-get install liblapack-dev"; \
			exit 1; \
		fi; \
	fi
	@rm -f $(B)/lapack.probe
	@touch $@

$(B)/rt/%.o: runtime/%.c runtime/eom.h $(RT_NEED) $(B)/lapack.ok
	@mkdir -p $(dir $@)
	$(CC) $(RT_CFLAGS) -MMD -MP -c $< -o $@

$(B)/rt/cvode_core.o $(B)/rt/cvode.o $(B)/rt/constrained.o: runtime/cvode_core.h

$(B)/rt/gen/%.o: generated/%.c runtime/eom.h
	@mkdir -p $(dir $@)
	$(CC) $(RT_CFLAGS) -c $< -o $@

$(B)/libeomrt.a: $(RT_OBJ)
	rm -f $@
	ar rcs $@ $^

# The program eomsim: runtime/eomsim/, on libeomrt.a and libeomgen.a.  Its output files go
# through the generator's output-set writer (plain POSIX); a model file is generated in-process
# and --input's expressions are read and evaluated by the generator's engine; a model file is
# compiled by cc -shared and dlopened.
SIM_SRC   = $(wildcard runtime/eomsim/*.c)
SIM_OBJ   = $(SIM_SRC:runtime/eomsim/%.c=$(B)/sim/%.o) $(B)/sim/outset.o

$(B)/sim/%.o: runtime/eomsim/%.c runtime/eom.h $(RT_NEED) $(B)/lapack.ok
	@mkdir -p $(dir $@)
	$(CC) $(RT_CFLAGS) -Iruntime/eomsim -DEOMRT_INCLUDE='"$(CURDIR)/runtime"' -MMD -MP -c $< -o $@

$(B)/sim/outset.o: gen/outset.c
	@mkdir -p $(dir $@)
	$(CC) $(RT_CFLAGS) -MMD -MP -c $< -o $@

$(B)/eomsim: $(SIM_OBJ) $(B)/libeomrt.a $(B)/libeomgen.a
	$(CC) $(RT_CFLAGS) $^ -o $@ $(RT_LIBS) $(LDLIBS) -ldl

# The biped walking down gamma = 0.03, where its period-one gait is stable (at the seed's 0.05 it
# is not: an eigenvalue -1.61): the gait found by --gait from a rough guess, its q and qd read
# back from the JSON, then 20 steps from it (16 snapshots: 4/3 of a step apart, so that the strip
# shows the legs at three phases of the step rather than the same one 20 times).
run: $(B)/eomsim
	@mkdir -p $(B)/run
	$(B)/eomsim biped --set gamma=0.03 --gait --q0 -0.2,-0.2 --qd0 0.8,-0.6 --json $(B)/run/gait.json
	q=$$(tr -d '\n ' <$(B)/run/gait.json | sed 's/.*"q":\[\([^]]*\)\].*/\1/') && \
	qd=$$(tr -d '\n ' <$(B)/run/gait.json | sed 's/.*"qd":\[\([^]]*\)\].*/\1/') && \
	$(B)/eomsim biped --set gamma=0.03 --q0 $$q --qd0 $$qd --steps 20 --csv $(B)/run/biped.csv \
		--plot $(B)/run/biped.png --strip $(B)/run/biped_strip.png --snapshots 16

# The man pages: each template with its tool's option table (--man) in place of @OPTIONS@,
# the one table that its parser and --help read too.
$(B)/eomgen.1: gen/eomgen.1.in $(B)/eomgen
$(B)/eomsim.1: runtime/eomsim/eomsim.1.in $(B)/eomsim
$(MANS): Makefile
	$(B)/$(basename $(notdir $@)) --man >$@.options
	sed -e 's|@VERSION@|$(VERSION)|' -e '/^@OPTIONS@$$/r $@.options' -e '/^@OPTIONS@$$/d' \
		$(filter %.1.in,$^) >$@.tmp
	rm -f $@.options && mv $@.tmp $@

clean:
	rm -rf $(B)

# ---- install ----
# Every path is quoted in the recipes, so that a DESTDIR or PREFIX with spaces installs there and
# nowhere else; one with a quote, a backslash, a dollar or a newline, which no quoting in make
# survives, is refused before anything is written.
BINDIR  = $(DESTDIR)$(PREFIX)/bin
LIBDIR  = $(DESTDIR)$(PREFIX)/lib
INCDIR  = $(DESTDIR)$(PREFIX)/include
DATADIR = $(DESTDIR)$(PREFIX)/share/eomgen
MANDIR  = $(DESTDIR)$(PREFIX)/share/man/man1
PCDIR   = $(LIBDIR)/pkgconfig
define NL


endef
BADPATH = $(or $(findstring $$,$(value DESTDIR)$(value PREFIX)),$(findstring ',$(DESTDIR)$(PREFIX)),$(findstring ",$(DESTDIR)$(PREFIX)),$(findstring \,$(DESTDIR)$(PREFIX)),$(findstring $(NL),$(DESTDIR)$(PREFIX)))
# A relative PREFIX after a DESTDIR would be glued to its last name (DESTDIR=/tmp/d PREFIX=usr
# is /tmp/dusr, beside DESTDIR, not in it).
RELPREFIX = $(and $(DESTDIR),$(PREFIX),$(if $(filter /%,$(firstword $(PREFIX))),,relative))
CHECK_PATHS = $(if $(BADPATH),@echo "make: DESTDIR and PREFIX may not contain a quote or backslash or dollar or newline" >&2; exit 2,$(if $(RELPREFIX),@echo "make: PREFIX must be an absolute path when DESTDIR is set (it is '$(PREFIX)')" >&2; exit 2))

# A dollar is refused before the recipe is expanded: make expands every line of a recipe before it
# runs the first, so a DESTDIR of '$$(shell ...)' would run its command before CHECK_PATHS.
ifneq ($(filter install uninstall,$(MAKECMDGOALS)),)
ifneq ($(findstring $$,$(value DESTDIR)$(value PREFIX)),)
$(error DESTDIR and PREFIX may not contain a quote or backslash or dollar or newline)
endif
endif

# Relative to its own folder (${pcfiledir}), so that a moved install still answers.
$(B)/eomrt.pc: runtime/eomrt.pc.in Makefile
	@mkdir -p $(B)
	sed -e 's|@VERSION@|$(VERSION)|' -e 's|@LIBS@|$(RT_LIBS) -lm|' runtime/eomrt.pc.in >$@

install: $(B)/eomgen $(B)/eomsim $(B)/libeomrt.a $(B)/eomrt.pc $(MANS)
	$(CHECK_PATHS)
	install -d '$(BINDIR)' '$(LIBDIR)' '$(PCDIR)' '$(INCDIR)' '$(DATADIR)/templates' '$(MANDIR)'
	install -m 755 $(B)/eomgen $(B)/eomsim '$(BINDIR)/'
	install -m 644 $(B)/libeomrt.a '$(LIBDIR)/'
	install -m 644 $(B)/eomrt.pc '$(PCDIR)/'
	install -m 644 $(RT_HDR) '$(INCDIR)/'
	install -m 644 $(TEMPLATES) '$(DATADIR)/templates/'
	install -m 644 $(MANS) '$(MANDIR)/'

# Every file install puts there, and the folders of eomgen's own that are left empty.
uninstall:
	$(CHECK_PATHS)
	rm -f '$(BINDIR)/eomgen' '$(BINDIR)/eomsim' '$(LIBDIR)/libeomrt.a' '$(PCDIR)/eomrt.pc'
	for f in $(notdir $(RT_HDR)); do rm -f '$(INCDIR)'/$$f || exit 1; done
	for f in $(notdir $(TEMPLATES)); do rm -f '$(DATADIR)/templates'/$$f || exit 1; done
	for f in $(notdir $(MANS)); do rm -f '$(MANDIR)'/$$f || exit 1; done
	-rmdir '$(DATADIR)/templates' '$(DATADIR)' 2>/dev/null

help:
	@echo 'make              build build/eomgen and build/eomsim (regenerating what models/ changed)'
	@echo 'make run          the biped walking 20 steps of its stable gait: CSV and plots in build/run'
	@echo 'make test         the test suite (last line: N passed, N failed)'
	@echo 'make gen          regenerate all of generated/ from models/*.model'
	@echo 'make bench        generation times and operation counts'
	@echo 'make fuzz         libFuzzer on the generator (FUZZ_TIME=seconds)'
	@echo 'make install      bin/, lib/ (libeomrt.a, pkgconfig/eomrt.pc), include/, share/eomgen/,'
	@echo '                  share/man/man1/ under $$(DESTDIR)$$(PREFIX) (PREFIX=$(PREFIX))'
	@echo 'make uninstall    remove every file make install put there'
	@echo 'make clean        remove $(B)'
	@echo 'options: SANITIZE=1 SUNDIALS=0 PREFIX=DIR DESTDIR=DIR CC=... CFLAGS=...'

# Every object's headers, as the compiler found them (-MMD): a changed header rebuilds what
# includes it.
-include $(wildcard $(B)/gen/*.d $(B)/rt/*.d $(B)/sim/*.d)

include tests/tests.mk
