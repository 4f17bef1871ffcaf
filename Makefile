# The two set-up commands of the README.  Both install missing Debian
# packages, configure and build; `demo` then runs the main job, `test` the
# whole test suite through ctest.
BUILD ?= build
JOBS  ?= 2
MAKEFLAGS += --no-print-directory
# `make test-sanitize` and `make fuzz` (docs/reliability.md, "Fuzzing and
# sanitizers") use build directories of their own.  Both build at -O1 -g1
# (line tables: file and line in every sanitizer report, at a quarter less
# compile time than -g) with assertions on, and the sanitized test files at
# -O0 (tests/CMakeLists.txt); FUZZ_SECONDS is the libFuzzer time of each
# harness.
SANITIZE_BUILD ?= build-sanitize
FUZZ_BUILD     ?= build-fuzz
FUZZ_SECONDS   ?= 60
CHECKED_FLAGS  := -DCMAKE_BUILD_TYPE=Checked -DCMAKE_CXX_FLAGS_CHECKED="-O1 -g1"
SANITIZER_ENV  := ASAN_OPTIONS=detect_leaks=1:strict_init_order=1:detect_stack_use_after_return=1 \
                  LSAN_OPTIONS=suppressions=$(CURDIR)/tests/lsan.supp:print_suppressions=0 \
                  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1

.PHONY: all deps configure build demo test bench clean test-sanitize fuzz

all: build

deps:
	@./scripts/install-deps.sh

configure: deps
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DBUILD_TESTING=ON >/dev/null

build: configure
	@cmake --build $(BUILD) -j$(JOBS)

demo: build
	@./scripts/demo.sh $(BUILD)

test: build
	@cd $(BUILD) && ctest --output-on-failure --no-tests=error -j$(JOBS)

# The whole ctest suite, every target built with ASan + UBSan (g++), but
# for the three tests that hold the process to a resident size or an address
# space: ASan's shadow memory and quarantine make them meaningless (its
# shadow alone reserves terabytes of address space; a sanitized ascat with
# its embedded Python passed 256 MiB before it had explored anything), and
# the one that runs
# the whole of Table 1 (`ascat reproduce --quick`): six minutes of CPU under
# the sanitizers for searches that the search and CLI tests already run
# under them.  They run in the normal build only, and this target says so.
SANITIZE_EXCLUDED := LimitsCli\.ASmallMemoryLimitHolds|LimitsCli\.AnAllocationFailureIsTheMemoryLimit|LimitsCli\.AHugeTableIsRefusedByTheMemoryLimit|Reproduce\.QuickAgreesWithThePaperCellByCell
test-sanitize: deps
	@cmake -S . -B $(SANITIZE_BUILD) $(CHECKED_FLAGS) -DBUILD_TESTING=ON -DASCAT_SANITIZE=ON \
	  -DASCAT_TEST_COMPILE_OPTIONS="-O0;-g1" >/dev/null
	@cmake --build $(SANITIZE_BUILD) -j$(JOBS)
	@echo "test-sanitize: not run under ASan (memory limits; the whole Table 1): $(SANITIZE_EXCLUDED)"
	@cd $(SANITIZE_BUILD) && $(SANITIZER_ENV) ctest --output-on-failure --no-tests=error -j$(JOBS) \
	  -E '$(SANITIZE_EXCLUDED)'

# The libFuzzer harnesses of tests/fuzz (clang++), FUZZ_SECONDS each, on a
# copy of their seed corpus; findings are saved under $(FUZZ_BUILD)/fuzz-run.
fuzz:
	@./scripts/install-deps.sh fuzz
	@cmake -S . -B $(FUZZ_BUILD) -DCMAKE_CXX_COMPILER=clang++ $(CHECKED_FLAGS) -DBUILD_TESTING=ON \
	  -DASCAT_FUZZ=ON >/dev/null
	@cmake --build $(FUZZ_BUILD) -j$(JOBS) --target fuzz_harnesses
	@UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 ./tests/fuzz/run-fuzzers.sh $(FUZZ_BUILD) $(FUZZ_SECONDS)

bench: build
	@$(BUILD)/bench/ascat_bench

clean:
	rm -rf $(BUILD)
