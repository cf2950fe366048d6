# SPDX-License-Identifier: GPL-3.0-or-later
# Copyright (C) 2026 The rollab developers
# rollab - GNU Makefile.  Objects under build/ (build/asan/ for the sanitizer
# build); the program is build/rollab.  Every dependency through pkg-config.

PREFIX     ?= /usr/local
BINDIR     ?= $(PREFIX)/bin
MANDIR     ?= $(PREFIX)/share/man
PKG_CONFIG ?= pkg-config
CC         ?= cc

VERSION := 0.1.0
# the date the manual pages carry (ISO 8601): the release's, set with VERSION
MANDATE := 2026-12-17

BUILD ?= build
ifeq ($(SAN),1)
override BUILD := build/asan
SANFLAGS := -fsanitize=address,undefined,float-cast-overflow -fno-omit-frame-pointer \
            -fno-sanitize-recover=all
endif
# FUZZ=1: the libraries built with clang for libFuzzer (make fuzz)
ifeq ($(FUZZ),1)
override BUILD := build/fuzz
CC := clang
SANFLAGS := -fsanitize=address,undefined,fuzzer-no-link -fno-omit-frame-pointer \
            -fno-sanitize-recover=all
endif

PKGS      := ncursesw cairo pangocairo libpng libdeflate gsl inih
# the binary links only these; cairo, pango and libpng live in the renderer
# module rollab-cairo.so, opened when something is drawn (app/render_loader.c)
CORE_PKGS   := ncursesw gsl inih
RENDER_PKGS := cairo pangocairo libpng libdeflate
TEST_PKGS := cmocka vterm zlib
# terminal images (figures/render_image.c): in the renderer module only
PKGS        += chafa
RENDER_PKGS += chafa
# chafa's headers as system headers: they trip -Wpedantic (an empty variadic argument)
CHAFA_SYSINC = $(patsubst -I%,-isystem %,$(shell $(PKG_CONFIG) --cflags-only-I chafa 2>/dev/null))
$(BUILD)/figures/render_image.o $(BUILD)/pic/figures/render_image.o: ROLLAB_CFLAGS += $(CHAFA_SYSINC)
# the PNG writer's row loops vectorised: at -O2 GCC 12 leaves them scalar, twice as slow
$(BUILD)/figures/png_write.o $(BUILD)/pic/figures/png_write.o: ROLLAB_CFLAGS += -ftree-vectorize

OPT        ?= -O2 -g
WARN       := -Wall -Wextra -Wshadow -Wpedantic
ifeq ($(WERROR),1)
WARN += -Werror
endif
ROLLAB_CFLAGS := -std=c11 $(WARN) $(OPT) $(SANFLAGS) -MMD -MP \
                 -D_DEFAULT_SOURCE -DROLLAB_VERSION='"$(VERSION)"' \
                 -Imodel -Ifigures -Ilessons -Iapp
PKG_CFLAGS = $(shell $(PKG_CONFIG) --cflags $(PKGS) 2>/dev/null)
PKG_LIBS   = $(shell $(PKG_CONFIG) --libs $(PKGS) 2>/dev/null)
CORE_LIBS  = $(shell $(PKG_CONFIG) --libs $(CORE_PKGS) 2>/dev/null)
RENDER_LIBS = $(shell $(PKG_CONFIG) --libs $(RENDER_PKGS) 2>/dev/null)
# giflib has no pkg-config file in Debian 12
GIF_LIBS   := -lgif
RENDER_LIBS += $(GIF_LIBS)
TEST_CFLAGS = $(shell $(PKG_CONFIG) --cflags $(TEST_PKGS) 2>/dev/null)
TEST_LIBS   = $(shell $(PKG_CONFIG) --libs $(TEST_PKGS) 2>/dev/null) -lutil

ALL_CFLAGS = $(ROLLAB_CFLAGS) $(PKG_CFLAGS) $(CPPFLAGS) $(CFLAGS)
ALL_LDFLAGS = $(SANFLAGS) $(LDFLAGS)
LIBS_M = -lm

MODEL_SRC   := $(sort $(wildcard model/*.c))
FIGURES_SRC := $(sort $(wildcard figures/*.c))
LESSONS_SRC := $(sort $(wildcard lessons/*.c))
APP_SRC     := $(sort $(wildcard app/*.c))
TEST_SRC    := $(sort $(wildcard tests/test_*.c))
SUPPORT_SRC := $(sort $(filter-out tests/test_% tests/bench% tests/fuzz_%,$(wildcard tests/*.c)))
BENCH_SRC   := $(sort $(wildcard tests/bench_*.c))
FUZZ_SRC    := $(sort $(wildcard tests/fuzz_*.c))

obj = $(patsubst %.c,$(BUILD)/%.o,$(1))

MODEL_LIB   := $(BUILD)/libmodel.a
FIGURES_LIB := $(BUILD)/libfigures.a
LESSONS_LIB := $(BUILD)/liblessons.a
SUPPORT_LIB := $(BUILD)/libtestsupport.a
# app/ without main() and the renderer loader, for tests and benchmarks that drive
# the player's code in-process
APP_LIB     := $(BUILD)/libapp.a
APP_LIB_SRC := $(filter-out app/main.c app/render_loader.c,$(APP_SRC))
ROLLAB      := $(BUILD)/rollab
RENDER_SO   := $(BUILD)/rollab-cairo.so
LIBDIR      ?= $(PREFIX)/lib
RENDER_SRC  := figures/render_cairo.c figures/render_files.c figures/render_common.c figures/png_meta.c figures/png_write.c figures/png_deflate.c \
               figures/outfile.c figures/scene.c
RENDER_SRC  += figures/render_image.c
RENDER_SRC  += figures/render_gif.c
RENDER_SRC  += figures/render_handout.c
RENDER_SRC  += model/textsink.c
RENDER_SRC  += figures/render_clip.c figures/render_text.c
TESTS       := $(patsubst tests/%.c,$(BUILD)/tests/%,$(TEST_SRC))
BENCHES     := $(patsubst tests/%.c,$(BUILD)/tests/%,$(BENCH_SRC))
MANPAGES    := $(BUILD)/man/rollab.1 $(BUILD)/man/rollab-vehicle.5 $(BUILD)/man/rollab-lesson.5

# generated sources (e.g. the embedded lessons) add themselves here
GEN_LESSONS_OBJ :=
-include lessons/lessons.mk

LIB_ORDER = $(LESSONS_LIB) $(FIGURES_LIB) $(MODEL_LIB)

.PHONY: all run check check-asan bench figures deps need install uninstall clean tests fuzz \
        fuzz-build valgrind man lint
.DEFAULT_GOAL := all
.SECONDARY:

all: $(ROLLAB) $(RENDER_SO) $(MANPAGES)

# V=1 shows the full command lines
Q := $(if $(V),,@)

$(BUILD)/%.o: %.c
	@mkdir -p $(dir $@)
	@$(if $(V),,echo "  CC      $<")
	$(Q)$(CC) $(ALL_CFLAGS) -c $< -o $@

$(BUILD)/tests/%.o: tests/%.c
	@mkdir -p $(dir $@)
	@$(if $(V),,echo "  CC      $<")
	$(Q)$(CC) $(ALL_CFLAGS) $(TEST_CFLAGS) -Itests -DROLLAB_BIN='"$(abspath $(ROLLAB))"' \
	    -DROLLAB_SRCDIR='"$(CURDIR)"' -c $< -o $@

$(MODEL_LIB): $(call obj,$(MODEL_SRC))
	@mkdir -p $(dir $@)
	$(Q)rm -f $@ && $(AR) rcs $@ $^

$(FIGURES_LIB): $(call obj,$(FIGURES_SRC))
	@mkdir -p $(dir $@)
	$(Q)rm -f $@ && $(AR) rcs $@ $^

$(LESSONS_LIB): $(call obj,$(LESSONS_SRC)) $(GEN_LESSONS_OBJ)
	@mkdir -p $(dir $@)
	$(Q)rm -f $@ && $(AR) rcs $@ $^

$(APP_LIB): $(call obj,$(APP_LIB_SRC))
	@mkdir -p $(dir $@)
	$(Q)rm -f $@ && $(AR) rcs $@ $^

$(SUPPORT_LIB): $(call obj,$(SUPPORT_SRC))
	@mkdir -p $(dir $@)
	$(Q)rm -f $@ && $(AR) rcs $@ $^

$(BUILD)/app/render_loader.o: ROLLAB_CFLAGS += -DROLLAB_LIBDIR='"$(LIBDIR)/rollab"'

$(ROLLAB): $(call obj,$(APP_SRC)) $(LIB_ORDER)
	@$(if $(V),,echo "  LD      $@")
	$(Q)$(CC) $(ALL_LDFLAGS) -o $@ $(call obj,$(APP_SRC)) $(LIB_ORDER) $(CORE_LIBS) -ldl $(LIBS_M)

# the renderer module: position-independent copies of the page backend's objects
$(BUILD)/pic/%.o: %.c
	@mkdir -p $(dir $@)
	@$(if $(V),,echo "  CC      $< (pic)")
	$(Q)$(CC) $(ALL_CFLAGS) -fPIC -c $< -o $@

$(RENDER_SO): $(patsubst %.c,$(BUILD)/pic/%.o,$(RENDER_SRC))
	@$(if $(V),,echo "  LD      $@")
	$(Q)$(CC) $(ALL_LDFLAGS) -shared -Wl,-Bsymbolic -o $@ $^ $(RENDER_LIBS) $(LIBS_M)

# Every test program links the support code, the app library and the libraries.
$(BUILD)/tests/%: $(BUILD)/tests/%.o $(SUPPORT_LIB) $(APP_LIB) $(LIB_ORDER)
	@$(if $(V),,echo "  LD      $@")
	$(Q)$(CC) $(ALL_LDFLAGS) -o $@ $< $(SUPPORT_LIB) $(APP_LIB) $(LIB_ORDER) $(PKG_LIBS) \
	    $(GIF_LIBS) $(TEST_LIBS) $(LIBS_M)

tests: $(ROLLAB) $(RENDER_SO) $(MANPAGES) $(TESTS) $(BENCHES)

# libFuzzer targets: tests/fuzz_NAME.c, seed corpus tests/corpus/NAME/.  Each runs
# FUZZ_TIME seconds (default 60) on a copy of its corpus; a crash leaves its input
# in build/fuzz/crashes/ and fails the target.
FUZZ_TIME ?= 60
FUZZERS := $(patsubst tests/fuzz_%.c,build/fuzz/fuzz_%,$(FUZZ_SRC))

build/fuzz/fuzz_%: tests/fuzz_%.c $(LIB_ORDER)
	@$(if $(V),,echo "  FUZZ    $@")
	$(Q)$(CC) $(ALL_CFLAGS) -fsanitize=address,undefined,fuzzer -Itests $< $(LIB_ORDER) \
	    $(PKG_LIBS) $(LIBS_M) -o $@

fuzz-build: $(FUZZERS)

fuzz: deps
	@command -v clang >/dev/null || { echo "rollab: make fuzz needs clang (apt-get install clang libclang-rt-14-dev)" >&2; exit 1; }
	@$(MAKE) --no-print-directory FUZZ=1 fuzz-build
	@mkdir -p build/fuzz/crashes
	@for f in $(patsubst tests/fuzz_%.c,%,$(FUZZ_SRC)); do \
	    rm -rf build/fuzz/corpus-$$f; mkdir -p build/fuzz/corpus-$$f; \
	    cp tests/corpus/$$f/* build/fuzz/corpus-$$f/ 2>/dev/null; \
	    echo "fuzz $$f: $(FUZZ_TIME) s"; \
	    build/fuzz/fuzz_$$f -max_total_time=$(FUZZ_TIME) -timeout=10 -print_final_stats=1 \
	        -artifact_prefix=build/fuzz/crashes/$$f- build/fuzz/corpus-$$f \
	        2>build/fuzz/$$f.log || { tail -40 build/fuzz/$$f.log; exit 1; }; \
	    grep -E 'stat::number_of_executed_units|stat::peak_rss' build/fuzz/$$f.log; \
	done

# check installs nothing (a package build runs it without network or root): it says
# what is missing and stops; 'make deps' installs it
check: need
	@$(MAKE) --no-print-directory tests
	@sh tests/run-tests.sh $(TESTS)

check-asan: deps
	@$(MAKE) --no-print-directory SAN=1 tests
	@ASAN_OPTIONS=detect_leaks=1:abort_on_error=0 LSAN_OPTIONS=suppressions=$(CURDIR)/tests/lsan.supp:print_suppressions=0 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	    ROLLAB_SAN=1 sh tests/run-tests.sh $(patsubst tests/%.c,build/asan/tests/%,$(TEST_SRC))

# the house style checked: clang-format's view of every C file, and the size rule
# of docs/style.md (tests/function-lengths.sh)
LINT_SRC := $(sort $(wildcard app/*.[ch] lessons/*.[ch] figures/*.[ch] model/*.[ch] tests/*.[ch]))
lint:
	@sh tests/function-lengths.sh
	@clang-format --dry-run --Werror $(LINT_SRC) && echo "clang-format: $(words $(LINT_SRC)) files as formatted"

# memcheck over a full 'rollab figures', every command and a scripted lesson session
valgrind: deps
	@$(MAKE) --no-print-directory all
	@sh tests/valgrind.sh $(BUILD)

bench: deps
	@$(MAKE) --no-print-directory OPT="-O2 -g -DNDEBUG" $(ROLLAB) $(RENDER_SO) $(BENCHES)
	@for b in $(BENCHES); do $$b || exit 1; done

run: deps
	@$(MAKE) --no-print-directory all
	@./$(ROLLAB) $(RUN_ARGS)

figures: all
	./$(ROLLAB) figures --out figures-out

# The Debian 12 packages rollab builds and tests with: installed with apt-get when we are root,
# otherwise the exact command is printed and make stops.
DEB_PKGS := gcc make pkg-config libncurses-dev libcairo2-dev libpango1.0-dev libpng-dev \
            libgsl-dev libinih-dev libdeflate-dev fonts-cmu libcmocka-dev libvterm-dev \
            clang libclang-rt-14-dev valgrind tmux
# what single tests and benchmarks need, one line each
DEB_PKGS += locales
DEB_PKGS += pngcheck
DEB_PKGS += zlib1g-dev
DEB_PKGS += python3-matplotlib
DEB_PKGS += libchafa-dev
DEB_PKGS += xterm
DEB_PKGS += xvfb
DEB_PKGS += imagemagick
# make check's tools (the completion, manual page and JSON Schema tests), and the
# Debian package's (CI builds it and runs lintian on it)
DEB_PKGS += python3-jsonschema bash-completion zsh mandoc man-db
DEB_PKGS += debhelper lintian devscripts dpkg-dev fakeroot

# What make check needs, looked for without installing anything: pkg-config modules,
# then the commands and the Python module the tests run (with Debian's python3, as
# tests/test_schema.c does).
need:
	@missing=""; \
	for p in $(PKGS) $(TEST_PKGS) bash-completion; do \
	    $(PKG_CONFIG) --exists $$p 2>/dev/null || missing="$$missing $$p.pc"; \
	done; \
	for c in zsh mandoc man python3 pngcheck localedef; do \
	    command -v $$c >/dev/null 2>&1 || missing="$$missing $$c"; \
	done; \
	py=/usr/bin/python3; [ -x $$py ] || py=python3; \
	$$py -c 'import jsonschema' 2>/dev/null || missing="$$missing python3-jsonschema"; \
	if [ -n "$$missing" ]; then \
	    echo "rollab: make check needs:$$missing; 'make deps' installs them" >&2; exit 1; \
	fi
DEB_PKGS += libgif-dev
DEB_PKGS += poppler-utils
DEB_PKGS += clang-format

deps:
	@missing=""; \
	if command -v dpkg-query >/dev/null 2>&1; then \
	    for p in $(DEB_PKGS); do \
	        dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q 'ok installed' || missing="$$missing $$p"; \
	    done; \
	else \
	    for p in $(PKGS) $(TEST_PKGS); do \
	        $(PKG_CONFIG) --exists $$p || missing="$$missing $$p"; \
	    done; \
	    if [ -n "$$missing" ]; then echo "rollab: missing pkg-config packages:$$missing" >&2; exit 1; fi; \
	fi; \
	if [ -n "$$missing" ]; then \
	    if [ "$$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; then \
	        echo "make deps: installing$$missing"; \
	        export DEBIAN_FRONTEND=noninteractive; \
	        apt-get update -qq && apt-get install -y -qq --no-install-recommends $$missing >/dev/null || exit 1; \
	    else \
	        echo "rollab needs these Debian packages; run:" >&2; \
	        echo "    sudo apt-get install$$missing" >&2; \
	        exit 1; \
	    fi; \
	fi

# Manual pages, generated from the program's own tables (man/): rollab(1) from every
# command's --help and the key table, rollab-vehicle(5) from the parameter key table.
DATADIR     ?= $(PREFIX)/share
DOCDIR      ?= $(DATADIR)/doc/rollab
SCHEMADIR   ?= $(DATADIR)/rollab/schema
BASHCOMPDIR ?= $(shell $(PKG_CONFIG) --define-variable=prefix=$(PREFIX) \
                   --variable=completionsdir bash-completion 2>/dev/null || \
                   echo $(DATADIR)/bash-completion/completions)
# Debian's zsh reads /usr/share/zsh/vendor-completions for packages and
# /usr/local/share/zsh/site-functions for the rest
ZSHCOMPDIR  ?= $(if $(filter /usr,$(PREFIX)),$(DATADIR)/zsh/vendor-completions,$(DATADIR)/zsh/site-functions)
SCHEMAS     := $(sort $(wildcard schema/*.json))

man: $(MANPAGES)

$(BUILD)/man/rollab.1: man/rollab.1.in man/gen-rollab1.sh man/troff.awk man/help2man.awk \
                       man/keys2man.awk $(ROLLAB)
	@mkdir -p $(dir $@)
	@$(if $(V),,echo "  MAN     $@")
	$(Q)sh man/gen-rollab1.sh $(ROLLAB) man/rollab.1.in $(VERSION) $(MANDATE) \
	    $(LIBDIR)/rollab $(SCHEMADIR) $(DOCDIR) > $@.tmp && mv $@.tmp $@

$(BUILD)/man/vehicle_man: man/vehicle_man.c $(MODEL_LIB)
	@mkdir -p $(dir $@)
	@$(if $(V),,echo "  LD      $@")
	$(Q)$(CC) $(ALL_CFLAGS) $(ALL_LDFLAGS) -o $@ $< $(MODEL_LIB) $(CORE_LIBS) $(LIBS_M)

$(BUILD)/man/rollab-vehicle.5: $(BUILD)/man/vehicle_man
	@$(if $(V),,echo "  MAN     $@")
	$(Q)$< $(VERSION) $(MANDATE) > $@.tmp && mv $@.tmp $@

$(BUILD)/man/rollab-lesson.5: man/rollab-lesson.5.in
	@mkdir -p $(dir $@)
	@$(if $(V),,echo "  MAN     $@")
	$(Q)sed -e 's|@VERSION@|$(VERSION)|g' -e 's|@DATE@|$(MANDATE)|g' -e 's|@DOCDIR@|$(DOCDIR)|g' \
	    $< > $@.tmp && mv $@.tmp $@

install: all
	install -d $(DESTDIR)$(BINDIR) $(DESTDIR)$(MANDIR)/man1 $(DESTDIR)$(MANDIR)/man5 \
	    $(DESTDIR)$(LIBDIR)/rollab $(DESTDIR)$(DOCDIR) $(DESTDIR)$(SCHEMADIR) \
	    $(DESTDIR)$(BASHCOMPDIR) $(DESTDIR)$(ZSHCOMPDIR)
	install -m 755 $(ROLLAB) $(DESTDIR)$(BINDIR)/rollab
	install -m 644 $(RENDER_SO) $(DESTDIR)$(LIBDIR)/rollab/rollab-cairo.so
	install -m 644 $(BUILD)/man/rollab.1 $(DESTDIR)$(MANDIR)/man1/rollab.1
	install -m 644 $(BUILD)/man/rollab-vehicle.5 $(BUILD)/man/rollab-lesson.5 \
	    $(DESTDIR)$(MANDIR)/man5/
	install -m 644 README.md $(DESTDIR)$(DOCDIR)/README.md
	install -m 644 lessons/README.md $(DESTDIR)$(DOCDIR)/lesson-format.md
	install -m 644 $(SCHEMAS) $(DESTDIR)$(SCHEMADIR)/
	install -m 644 completions/rollab.bash $(DESTDIR)$(BASHCOMPDIR)/rollab
	install -m 644 completions/_rollab $(DESTDIR)$(ZSHCOMPDIR)/_rollab

uninstall:
	rm -f $(DESTDIR)$(BINDIR)/rollab $(DESTDIR)$(MANDIR)/man1/rollab.1 \
	    $(DESTDIR)$(MANDIR)/man5/rollab-vehicle.5 $(DESTDIR)$(MANDIR)/man5/rollab-lesson.5 \
	    $(DESTDIR)$(LIBDIR)/rollab/rollab-cairo.so \
	    $(DESTDIR)$(DOCDIR)/README.md $(DESTDIR)$(DOCDIR)/lesson-format.md \
	    $(addprefix $(DESTDIR)$(SCHEMADIR)/,$(notdir $(SCHEMAS))) \
	    $(DESTDIR)$(BASHCOMPDIR)/rollab $(DESTDIR)$(ZSHCOMPDIR)/_rollab
	-rmdir $(DESTDIR)$(LIBDIR)/rollab $(DESTDIR)$(DOCDIR) $(DESTDIR)$(SCHEMADIR) \
	    $(DESTDIR)$(DATADIR)/rollab 2>/dev/null

clean:
	rm -rf build figures-out

-include $(shell find $(BUILD) -name '*.d' 2>/dev/null)
