# rideq — GNU Makefile.
# Settings ---------------------------------------------------------------
PREFIX   ?= /usr/local
DESTDIR  ?=
BINDIR   ?= $(PREFIX)/bin
LIBDIR   ?= $(PREFIX)/lib
INCDIR   ?= $(PREFIX)/include
DATADIR  ?= $(PREFIX)/share
MANDIR   ?= $(DATADIR)/man
DOCDIR   ?= $(DATADIR)/doc/rideq
CC       ?= cc
OPT      ?= -O2 -g
SANITIZE ?=
# the Python package (python/rideq) goes where Debian's python3 finds it
PYTHON   ?= /usr/bin/python3
PYVER     = $(shell $(PYTHON) -c 'import sys; print("%d.%d" % sys.version_info[:2])' 2>/dev/null)
PYTHONDIR ?= $(if $(filter /usr,$(PREFIX)),$(PREFIX)/lib/python3/dist-packages,$(PREFIX)/lib/python$(PYVER)/dist-packages)
VERSION  := $(shell sed -n 's/^\#define RIDEQ_VERSION "\(.*\)"/\1/p' rideq.h)
comma    := ,

ifeq ($(SANITIZE),)
BUILD    ?= build
else
BUILD    ?= build/sanitize-$(subst $(comma),-,$(SANITIZE))
SANFLAGS := -fsanitize=$(SANITIZE) -fno-omit-frame-pointer -fno-sanitize-recover=all
endif

WARN     := -std=c11 -Wall -Wextra -Wpedantic -Wshadow -Wstrict-prototypes \
            -Wmissing-prototypes -Wconversion -Wformat=2
PKGS     := yaml-0.1 openblas lapacke matio nlopt
# Recursive (=) so pkg-config runs after tools/deps.sh has installed packages.
PKG_CFLAGS = $(shell pkg-config --cflags $(PKGS) 2>/dev/null)
PKG_LIBS   = $(shell pkg-config --libs $(PKGS) 2>/dev/null)
CFLAGS   ?=
LDFLAGS  ?=
BASE_CFLAGS = $(WARN) $(OPT) -fPIC -pthread -D_XOPEN_SOURCE=700 $(PKG_CFLAGS) $(SANFLAGS) $(CFLAGS) -MMD -MP
# Tests and benchmarks see every internal header; each layer of the library
# sees only its own and the ones below (docs/architecture.md), and its
# objects export only what rideq.h marks RQ_API.
ALL_CFLAGS  = $(BASE_CFLAGS) -I. -Ibatch -Icompiler -Iruntime -I$(BUILD)/gen
LIB_FLAGS   = -fvisibility=hidden -DRQ_BUILDING_LIBRARY
RUNTIME_CFLAGS  = $(BASE_CFLAGS) $(LIB_FLAGS) -I. -Iruntime
COMPILER_CFLAGS = $(BASE_CFLAGS) $(LIB_FLAGS) -I. -Icompiler -Iruntime -I$(BUILD)/gen
BATCH_CFLAGS    = $(BASE_CFLAGS) $(LIB_FLAGS) -I. -Ibatch -Icompiler -Iruntime
# The command: rideq.h and nothing else (a copy in a directory of its own).
CLI_CFLAGS      = $(BASE_CFLAGS) -I$(BUILD)/include
ALL_LDFLAGS = $(SANFLAGS) -pthread $(LDFLAGS)
# SuiteSparse (UMFPACK, runtime/sparse.c) has no pkg-config file in Debian
SPARSE_LIBS := -lumfpack -lamd -lsuitesparseconfig
LIBS        = $(PKG_LIBS) $(SPARSE_LIBS) -lm

# Sources ----------------------------------------------------------------
LIB_SRC   := $(sort $(wildcard runtime/*.c compiler/*.c batch/*.c))
CLI_SRC   := $(sort $(wildcard cli/*.c))
SCHEMAS   := $(sort $(wildcard schemas/*.json))
TEST_SRC  := $(sort $(wildcard tests/unit/test_*.c))
BENCH_SRC := $(sort $(wildcard bench/bench_*.c))

LIB_OBJ   := $(LIB_SRC:%.c=$(BUILD)/obj/%.o) $(BUILD)/obj/gen/schemas.o
CLI_OBJ   := $(CLI_SRC:%.c=$(BUILD)/obj/%.o)
TEST_BIN  := $(TEST_SRC:tests/unit/%.c=$(BUILD)/tests/%)
BENCH_BIN := $(BENCH_SRC:bench/%.c=$(BUILD)/bench/%)
DEPS_OK   := $(BUILD)/.deps-ok

.PHONY: all check demo install uninstall clean bench deps
all: $(BUILD)/rideq $(BUILD)/librideq.a $(BUILD)/librideq.so

deps: $(DEPS_OK)
$(DEPS_OK): tools/deps.sh
	@mkdir -p $(@D)
	@tools/deps.sh all
	@touch $@

$(BUILD)/obj/runtime/%.o: runtime/%.c | $(DEPS_OK)
	@mkdir -p $(@D)
	$(CC) $(RUNTIME_CFLAGS) -c $< -o $@

$(BUILD)/obj/compiler/%.o: compiler/%.c | $(DEPS_OK)
	@mkdir -p $(@D)
	$(CC) $(COMPILER_CFLAGS) -c $< -o $@

$(BUILD)/obj/batch/%.o: batch/%.c | $(DEPS_OK)
	@mkdir -p $(@D)
	$(CC) $(BATCH_CFLAGS) -c $< -o $@

$(BUILD)/include/rideq.h: rideq.h
	@mkdir -p $(@D)
	cp rideq.h $@

$(BUILD)/obj/cli/%.o: cli/%.c $(BUILD)/include/rideq.h | $(DEPS_OK)
	@mkdir -p $(@D)
	$(CC) $(CLI_CFLAGS) -c $< -o $@

$(BUILD)/gen/schemas.c: $(SCHEMAS) tools/embed.sh
	@mkdir -p $(@D)
	tools/embed.sh $(SCHEMAS) > $@.tmp && mv $@.tmp $@

$(BUILD)/obj/gen/schemas.o: $(BUILD)/gen/schemas.c | $(DEPS_OK)
	@mkdir -p $(@D)
	$(CC) $(COMPILER_CFLAGS) -c $< -o $@

$(BUILD)/librideq.a: $(LIB_OBJ)
	@rm -f $@
	ar rcs $@ $^

$(BUILD)/librideq.so: $(LIB_OBJ)
	$(CC) -shared -Wl,-soname,librideq.so.0 -Wl,--no-undefined $(ALL_LDFLAGS) -o $@ $^ $(LIBS)
	ln -sf librideq.so $(BUILD)/librideq.so.0

# The command links the shared library, so it can call only what the .so
# exports; it finds it beside itself (the build) or in ../lib (installed).
$(BUILD)/rideq: $(CLI_OBJ) $(BUILD)/librideq.so
	$(CC) $(ALL_LDFLAGS) -o $@ $(CLI_OBJ) -L$(BUILD) -lrideq '-Wl,-rpath,$$ORIGIN:$$ORIGIN/../lib' -lm

$(BUILD)/tests/%: tests/unit/%.c $(BUILD)/librideq.a | $(DEPS_OK)
	@mkdir -p $(@D)
	$(CC) $(ALL_CFLAGS) -o $@ $< $(BUILD)/librideq.a $(ALL_LDFLAGS) $(LIBS) -lcmocka

$(BUILD)/bench/%: bench/%.c $(BUILD)/librideq.a | $(DEPS_OK)
	@mkdir -p $(@D)
	$(CC) $(ALL_CFLAGS) -o $@ $< $(BUILD)/librideq.a $(ALL_LDFLAGS) $(LIBS)

check: all $(TEST_BIN)
	@BUILD=$(BUILD) SANITIZE=$(SANITIZE) tests/run.sh

demo: all
	@tools/demo.sh $(BUILD)/rideq

# the comparison with Octave and NumPy/SciPy needs them (smoke: no Octave)
bench: all $(BENCH_BIN)
	@tools/deps.sh $(if $(filter smoke,$(BENCH)),bench-smoke,bench)
	@BUILD=$(BUILD) bench/run.sh

# Robustness (docs/robustness.md) ------------------------------------------
# `make fuzz`: libFuzzer targets tests/fuzz/fuzz_*.c, each run FUZZ_SECONDS,
# linked against the library rebuilt by clang with ASan + UBSan into
# build/fuzz (the default gcc build is untouched), then the
# allocation-failure sweep tests/fuzz/allocfail.c.  `make leakcheck`: the
# unit tests and the whole suite (through a valgrind wrapper of rideq) under
# valgrind memcheck; any leak or memory error fails (tests/fuzz/leakcheck.sh).
FUZZ_SECONDS ?= 60
FUZZ_CC      ?= clang
FUZZ_BUILD   := build/fuzz
FUZZ_BIN     := $(patsubst tests/fuzz/%.c,$(FUZZ_BUILD)/%,$(sort $(wildcard tests/fuzz/fuzz_*.c))) \
                $(FUZZ_BUILD)/allocfail
# glibc defines C11's CMPLX only for GCC >= 4.7; clang has the builtin
FUZZ_CFLAGS  := '-DCMPLX(x,y)=__builtin_complex((double)(x),(double)(y))'
.PHONY: fuzz fuzz-build leakcheck

fuzz: fuzz-build
	@FUZZ_SECONDS=$(FUZZ_SECONDS) tests/fuzz/run.sh $(FUZZ_BUILD)

fuzz-build:
	@tools/deps.sh fuzz
	@$(MAKE) --no-print-directory CC=$(FUZZ_CC) BUILD=$(FUZZ_BUILD) OPT='-O1 -g' \
	  SANITIZE=fuzzer-no-link,address,undefined CFLAGS="$(FUZZ_CFLAGS)" $(FUZZ_BIN)

$(FUZZ_BUILD)/fuzz_%: tests/fuzz/fuzz_%.c tests/fuzz/fuzz.h $(BUILD)/librideq.a
	$(CC) $(ALL_CFLAGS) -DRQ_SRC_DIR='"$(CURDIR)"' -o $@ $< $(BUILD)/librideq.a \
	  $(ALL_LDFLAGS) -fsanitize=fuzzer $(LIBS)

$(FUZZ_BUILD)/allocfail: tests/fuzz/allocfail.c $(BUILD)/librideq.a
	$(CC) $(ALL_CFLAGS) -o $@ $< $(BUILD)/librideq.a $(ALL_LDFLAGS) $(LIBS)

leakcheck: all $(TEST_BIN)
	@tools/deps.sh leak
	@BUILD=$(BUILD) tests/fuzz/leakcheck.sh

# rideq.pc names the prefix it is installed for, so it is written again
# whenever PREFIX, LIBDIR or INCDIR differ from the ones it holds (a .pc from
# an earlier `make check` or another prefix is never installed); it is only
# replaced when its text changes, so an unchanged prefix leaves it alone.
DOCS     := $(sort $(wildcard docs/*.md)) README.md
DOC_IMGS := $(sort $(wildcard docs/img/*.svg docs/img/*.png))
DOC_PAPER_IMGS := $(sort $(wildcard docs/img/paper/*.svg docs/img/paper/*.png))
.PHONY: FORCE
FORCE:
$(BUILD)/rideq.pc: FORCE
	@mkdir -p $(@D)
	@printf 'prefix=%s\nlibdir=%s\nincludedir=%s\n\nName: rideq\nDescription: helicopter ride-quality compiler and runtime\nVersion: %s\nRequires.private: %s\nLibs: -L$${libdir} -lrideq\nLibs.private: $(SPARSE_LIBS) -lm -pthread\nCflags: -I$${includedir}\n' \
	  '$(PREFIX)' '$(LIBDIR)' '$(INCDIR)' '$(VERSION)' '$(PKGS)' > $@.tmp
	@if cmp -s $@.tmp $@; then rm -f $@.tmp; else mv $@.tmp $@; echo "wrote $@ for prefix $(PREFIX)"; fi

# the man page names the installed documentation (DOCDIR)
$(BUILD)/rideq.1: docs/rideq.1 FORCE
	@mkdir -p $(@D)
	@sed 's|@DOCDIR@|$(DOCDIR)|g; s|@DATADIR@|$(DATADIR)|g' docs/rideq.1 > $@.tmp
	@if cmp -s $@.tmp $@; then rm -f $@.tmp; else mv $@.tmp $@; fi

install: all $(BUILD)/rideq.pc $(BUILD)/rideq.1
	install -d $(DESTDIR)$(BINDIR) $(DESTDIR)$(LIBDIR)/pkgconfig $(DESTDIR)$(INCDIR) \
	  $(DESTDIR)$(DATADIR)/rideq/schemas $(DESTDIR)$(MANDIR)/man1 $(DESTDIR)$(DOCDIR)/docs/img
	install -m 755 $(BUILD)/rideq $(DESTDIR)$(BINDIR)/rideq
	install -m 644 $(BUILD)/librideq.a $(DESTDIR)$(LIBDIR)/librideq.a
	install -m 755 $(BUILD)/librideq.so $(DESTDIR)$(LIBDIR)/librideq.so.$(VERSION)
	ln -sf librideq.so.$(VERSION) $(DESTDIR)$(LIBDIR)/librideq.so.0
	ln -sf librideq.so.0 $(DESTDIR)$(LIBDIR)/librideq.so
	install -m 644 rideq.h $(DESTDIR)$(INCDIR)/rideq.h
	install -m 644 $(BUILD)/rideq.pc $(DESTDIR)$(LIBDIR)/pkgconfig/rideq.pc
	install -m 644 $(SCHEMAS) $(DESTDIR)$(DATADIR)/rideq/schemas/
	install -m 644 $(BUILD)/rideq.1 $(DESTDIR)$(MANDIR)/man1/rideq.1
	install -m 644 README.md $(DESTDIR)$(DOCDIR)/README.md
	install -m 644 $(filter docs/%,$(DOCS)) $(DESTDIR)$(DOCDIR)/docs/
	$(if $(DOC_IMGS),install -m 644 $(DOC_IMGS) $(DESTDIR)$(DOCDIR)/docs/img/)
	$(if $(DOC_PAPER_IMGS),install -d $(DESTDIR)$(DOCDIR)/docs/img/paper && install -m 644 $(DOC_PAPER_IMGS) $(DESTDIR)$(DOCDIR)/docs/img/paper/)
	install -d $(DESTDIR)$(PYTHONDIR)/rideq
	install -m 644 python/rideq/*.py $(DESTDIR)$(PYTHONDIR)/rideq/

uninstall:
	rm -f $(DESTDIR)$(BINDIR)/rideq $(DESTDIR)$(LIBDIR)/librideq.a $(DESTDIR)$(LIBDIR)/librideq.so* \
	  $(DESTDIR)$(INCDIR)/rideq.h $(DESTDIR)$(LIBDIR)/pkgconfig/rideq.pc $(DESTDIR)$(MANDIR)/man1/rideq.1
	rm -rf $(DESTDIR)$(DATADIR)/rideq $(DESTDIR)$(DOCDIR)
	rm -rf $(DESTDIR)$(PYTHONDIR)/rideq

clean:
	rm -rf build

-include $(shell find $(BUILD)/obj -name '*.d' 2>/dev/null)
