# scoursph -- top-level tasks.  Main job: `make study` (the default scour study); `make demo` (dam break + figure), `make test`.
# Every target that needs Python first runs scripts/bootstrap.sh (quick once done).

PY        := .venv/bin/python
DEMO_OUT  ?= results/dam_break
BENCH_ARGS ?=
ASAN_DETECT_LEAKS ?= 1

ifeq ($(origin CC),default)
CC := gcc
endif
HDF5_CFLAGS = $(shell pkg-config --cflags hdf5)
HDF5_LIBS   = $(shell pkg-config --libs hdf5)
comma := ,
HDF5_RPATH  = $(patsubst -L%,-Wl$(comma)-rpath$(comma)%,$(filter -L%,$(HDF5_LIBS)))
ASAN_FLAGS := -std=c99 -g -O1 -fsanitize=address,undefined -fno-omit-frame-pointer -fopenmp -Wall -Wextra
SELFTEST  := core/build/selftest
CORE_SRC  := $(wildcard core/*.c)
CORE_HDR  := $(wildcard core/*.h)

SNAKEMAKE := .venv/bin/snakemake

.PHONY: all setup demo test test-fast bench check-asan check-layers check-imports clean distclean study smoke bench-workflow

all: study

setup:
	bash scripts/bootstrap.sh

demo: setup
	$(PY) -m scoursph run config/dam_break.yaml --out $(DEMO_OUT)
	$(PY) -m scoursph.study.plots $(DEMO_OUT)/dam_break.h5 $(DEMO_OUT)/front.png

test: setup
	$(PY) -m pytest -q --durations=25 tests

# The development loop: everything but the modules marked slow (pytest -m "not slow").
test-fast: setup
	$(PY) -m pytest -q -m "not slow" tests

bench: setup
	$(PY) -m scoursph bench $(BENCH_ARGS)

# The Snakemake study pipeline (README, "Study workflow"): default study, smoke study, benchmark targets.
study: setup
	PATH=$(CURDIR)/.venv/bin:$$PATH $(SNAKEMAKE) --cores 2

smoke: setup
	PATH=$(CURDIR)/.venv/bin:$$PATH $(SNAKEMAKE) --cores 2 --configfile config/smoke.yaml

bench-workflow: setup
	PATH=$(CURDIR)/.venv/bin:$$PATH $(SNAKEMAKE) --cores 2 bench_speed bench_accuracy bench_stability

# The C core's layering: no core file in an include or call cycle (scripts/check_core_layers.py).
check-layers:
	python3 scripts/check_core_layers.py

# The Python package's import stack: scene -> engine -> measure -> study -> bench -> cli, no cycle,
# no private name of another module (scripts/check_python_imports.py).
check-imports:
	python3 scripts/check_python_imports.py

# The C core and its self-test under AddressSanitizer + UndefinedBehaviorSanitizer.
# UBSan findings are made fatal at run time (halt_on_error), so they fail the check.
check-asan: setup $(SELFTEST)
	OMP_NUM_THREADS=2 OMP_WAIT_POLICY=$${OMP_WAIT_POLICY:-PASSIVE} ASAN_OPTIONS=detect_leaks=$(ASAN_DETECT_LEAKS) \
	    UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 ./$(SELFTEST)

$(SELFTEST): $(CORE_SRC) $(CORE_HDR) core/tests/selftest.c core/tests/check.h
	@mkdir -p $(@D)
	$(CC) $(ASAN_FLAGS) -Icore $(HDF5_CFLAGS) -o $@ core/tests/selftest.c $(CORE_SRC) $(HDF5_LIBS) $(HDF5_RPATH) -lm

clean:
	rm -rf core/build build python/scoursph/_core.c python/scoursph/_core*.so results/dam_break results/bench
	rm -f .venv/.scoursph-bootstrap

distclean: clean
	rm -rf .venv python/*.egg-info .pytest_cache .hypothesis
