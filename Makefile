# firegimbal: the few commands an operator or a developer types.
# Every target first installs missing Debian packages (scripts/install-deps.sh).

BUILD_DIR   ?= build
FUZZ_DIR    ?= build-fuzz
ASAN_DIR    ?= build-asan
BUILD_TYPE  ?= RelWithDebInfo
JOBS        ?= $(shell nproc)
FG_WERROR   ?= OFF
FUZZ_SECONDS ?= 30

CMAKE_FLAGS = -DCMAKE_BUILD_TYPE=$(BUILD_TYPE) -DFG_WERROR=$(FG_WERROR) \
              -DCMAKE_EXPORT_COMPILE_COMMANDS=ON

.PHONY: all deps build test sanitize fuzz demo bench format format-check clean

all: build

deps:
	@sh scripts/install-deps.sh

$(BUILD_DIR)/CMakeCache.txt: | deps
	cmake -S . -B $(BUILD_DIR) $(CMAKE_FLAGS)

build: deps $(BUILD_DIR)/CMakeCache.txt
	cmake --build $(BUILD_DIR) -j $(JOBS)

# Every test: format check, unit, integration and black-box tests (CTest),
# then each fuzz target for a bounded time.
test: build format-check
	cd $(BUILD_DIR) && ctest --output-on-failure --timeout 600
	$(MAKE) fuzz

# The test suite again under AddressSanitizer and UndefinedBehaviorSanitizer.
sanitize: deps
	cmake -S . -B $(ASAN_DIR) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFG_SANITIZE=ON -DFG_WERROR=$(FG_WERROR)
	cmake --build $(ASAN_DIR) -j $(JOBS)
	cd $(ASAN_DIR) && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
	    ctest --output-on-failure --timeout 900

fuzz: deps
	cmake -S . -B $(FUZZ_DIR) -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	      -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DFG_FUZZ_ONLY=ON \
	      -DFG_WERROR=$(FG_WERROR)
	cmake --build $(FUZZ_DIR) -j $(JOBS)
	sh scripts/run-fuzzers.sh $(FUZZ_DIR) $(FUZZ_SECONDS)

# Builds only the three programs the demo runs (not the test suite).
DEMO_TARGETS = firegimbal firegimbal-sim firegimbalctl

demo: deps $(BUILD_DIR)/CMakeCache.txt
	cmake --build $(BUILD_DIR) -j $(JOBS) --target $(DEMO_TARGETS)
	sh scripts/demo.sh $(BUILD_DIR)

bench: build
	sh scripts/run-benchmarks.sh $(BUILD_DIR)

format:
	clang-format -i $$(git ls-files '*.cpp' '*.hpp')

format-check: deps
	clang-format --dry-run --Werror $$(git ls-files '*.cpp' '*.hpp')

clean:
	rm -rf $(BUILD_DIR) $(FUZZ_DIR) $(ASAN_DIR)

# The Debian package (docs/operations.md, "Install, upgrade and the service"):
# builds only what the package holds in $(BUILD_DIR), then CPack packs it into
# $(PACKAGE_DIR). It packs that tree as configured (RelWithDebInfo by default,
# stripped by CPack): not a sanitizer tree.
PACKAGE_DIR ?= $(BUILD_DIR)/package
PACKAGE_TARGETS = firegimbal firegimbal-sim firegimbalctl fg_man_pages fg_changelog

.PHONY: package
package: deps $(BUILD_DIR)/CMakeCache.txt
	cmake --build $(BUILD_DIR) -j $(JOBS) --target $(PACKAGE_TARGETS)
	cd $(BUILD_DIR) && cpack -G DEB -B $(abspath $(PACKAGE_DIR))
	@ls $(abspath $(PACKAGE_DIR))/*.deb
