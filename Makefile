# The two set-up commands of the README.  Both install missing Debian
# packages, configure and build; `demo` then runs the main job, `test` the
# whole test suite through ctest.
BUILD ?= build
JOBS  ?= 2
MAKEFLAGS += --no-print-directory

.PHONY: all deps configure build demo test bench clean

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

bench: build
	@$(BUILD)/bench/ascat_bench

clean:
	rm -rf $(BUILD)
