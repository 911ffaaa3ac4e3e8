# Thin wrapper around CMake. `make demo` and `make test` work from a fresh clone on Debian 12
# (as root, or with sudo): missing Debian packages are installed first (scripts/install-deps.sh).
#
#   make deps          install missing Debian packages
#   make build         configure BUILD_DIR (Release) and build everything
#   make test          build, check formatting, run the tests (all but the `long` label)
#   make demo          build the `trady` tool and simulate the default mission into BUILD_DIR/demo
#   make format-check  clang-format --dry-run --Werror over tracked *.cpp / *.hpp
#   make format        apply clang-format to them
#   make clean         remove BUILD_DIR
#
# Variables: BUILD_DIR (default build), JOBS (default 2), BUILD_TYPE (default Release),
#            CMAKE_ARGS (extra configure arguments), CTEST_ARGS (extra ctest arguments).

BUILD_DIR  ?= build
JOBS       ?= 2
BUILD_TYPE ?= Release
CMAKE      ?= cmake
CTEST      ?= ctest
CMAKE_ARGS ?=
CTEST_ARGS ?=

.DEFAULT_GOAL := build
.PHONY: deps configure build test demo format-check format clean

deps:
	@bash scripts/install-deps.sh

configure: deps
	$(CMAKE) -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=$(BUILD_TYPE) $(CMAKE_ARGS)

build: configure
	$(CMAKE) --build $(BUILD_DIR) -j$(JOBS)

test: deps build format-check
	$(CTEST) --test-dir $(BUILD_DIR) --output-on-failure -j$(JOBS) -LE long $(CTEST_ARGS)

demo: configure
	$(CMAKE) --build $(BUILD_DIR) -j$(JOBS) --target trady
	$(BUILD_DIR)/apps/trady simulate --out $(BUILD_DIR)/demo

format-check: deps
	@bash scripts/format.sh check

format: deps
	@bash scripts/format.sh fix

clean:
	@test -n "$(strip $(BUILD_DIR))" && test "$(abspath $(BUILD_DIR))" != "$(abspath .)" \
	  || { echo "refusing to remove BUILD_DIR='$(BUILD_DIR)'" >&2; exit 1; }
	rm -rf $(BUILD_DIR)
