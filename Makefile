# firegimbal: the few commands an operator or a developer types.
# Every target first installs missing Debian packages (scripts/install-deps.sh).

# Build folders, compilers and sanitizer flags are CMakePresets.json's: normal (build/),
# asan (build-asan/), tsan (build-tsan/), fuzz (build-fuzz/). Each target below runs the
# preset's configure step every time (a second or two when nothing changed), so an option
# given here (FG_WERROR=ON, FUZZ_SECONDS=60) always reaches the cache instead of being
# ignored by an old one. docs/development.md: what each stage costs, one stage alone.
JOBS         ?= $(shell nproc)
FG_WERROR    ?= OFF
FUZZ_SECONDS ?= 30
# ctest -j: the test presets run 2 at once; TEST_JOBS=N overrides.
TEST_JOBS    ?=
# The normal preset's folder, for the scripts that take one (demo, benchmarks).
BUILD_DIR    := build

CONFIGURE = cmake --preset $(1) -DFG_WERROR=$(FG_WERROR)
CTEST     = ctest --preset $(1) $(if $(TEST_JOBS),-j $(TEST_JOBS))

.PHONY: all deps build test test-normal sanitize tsan fuzz soak demo bench format format-check clean

all: build

deps:
	@sh scripts/install-deps.sh

build: deps
	$(call CONFIGURE,normal)
	cmake --build --preset normal -j $(JOBS)

# Every test, as CI runs it (.ci/run): format check, the normal build and its whole
# suite, the fuzzers, the 5-minute soak (its report printed), the whole suite again under
# ASan+UBSan (sanitize, last: the longest). One stage after the other, stopping at the
# first that fails; each one's wall time is printed after it and all of them at the end.
# `make tsan` (label concurrency under TSan) is not a stage yet: it has not been run
# green to its end with the cheaper sanitizer flags, and by estimate it takes the run
# further past 45 min (docs/development.md, What each stage costs).
# make test TEST_STAGES="$(TEST_STAGES) tsan" adds it.
TEST_STAGES = format-check test-normal fuzz soak sanitize

test:
	@times=""; for stage in $(TEST_STAGES); do \
	    start=$$(date +%s); \
	    $(MAKE) --no-print-directory $$stage || { echo "== make $$stage FAILED"; exit 1; }; \
	    took=$$(( $$(date +%s) - start )); \
	    echo "== make $$stage: $${took} s"; times="$$times $$stage=$${took}s"; \
	done; echo "== make test: every stage passed:$$times"

# The normal build's whole suite (CTest: unit, integration, e2e).
test-normal: build
	$(call CTEST,normal)

# The whole suite again under AddressSanitizer and UndefinedBehaviorSanitizer.
sanitize: deps
	$(call CONFIGURE,asan)
	cmake --build --preset asan -j $(JOBS)
	$(call CTEST,asan)

# The tests with threads or several processes (CTest label `concurrency`) under
# ThreadSanitizer; the build makes only those test programs and the programs they start.
tsan: deps
	$(call CONFIGURE,tsan)
	cmake --build --preset tsan -j $(JOBS)
	$(call CTEST,tsan)

# The libFuzzer targets (clang, core only), each for FUZZ_SECONDS, two at once.
fuzz: deps
	$(call CONFIGURE,fuzz) -DFG_FUZZ_SECONDS=$(FUZZ_SECONDS)
	cmake --build --preset fuzz -j $(JOBS)
	$(call CTEST,fuzz)

# The accelerated soak (docs/reliability.md, "Soak"): firegimbal --sim against a private
# mosquitto for DURATION (90s, 5m, 2h) with faults from SEED (chosen and printed when
# unset); the report goes to build/soak/report.md (printed) and report.json. Needs root.
DURATION ?= 5m
SEED     ?=
soak: deps
	$(call CONFIGURE,normal)
	cmake --build --preset normal -j $(JOBS) --target fg-soak firegimbal
	$(BUILD_DIR)/bin/fg-soak --duration $(DURATION) $(if $(SEED),--seed $(SEED)) --out $(BUILD_DIR)/soak

# Builds only the three programs the demo runs (not the test suite).
DEMO_TARGETS = firegimbal firegimbal-sim firegimbalctl

demo: deps
	$(call CONFIGURE,normal)
	cmake --build --preset normal -j $(JOBS) --target $(DEMO_TARGETS)
	sh scripts/demo.sh $(BUILD_DIR)

bench: build
	sh scripts/run-benchmarks.sh $(BUILD_DIR)

format:
	clang-format -i $$(git ls-files '*.cpp' '*.hpp')

format-check: deps
	clang-format --dry-run --Werror $$(git ls-files '*.cpp' '*.hpp')

clean:
	rm -rf build build-asan build-tsan build-fuzz

# The Debian package (docs/operations.md, "Install, upgrade and the service"):
# builds only what the package holds in $(BUILD_DIR) (the normal preset), then CPack
# packs it into $(PACKAGE_DIR). It packs that tree as configured (RelWithDebInfo,
# stripped by CPack): not a sanitizer tree.
PACKAGE_DIR ?= $(BUILD_DIR)/package
PACKAGE_TARGETS = firegimbal firegimbal-sim firegimbalctl fg_man_pages fg_changelog

.PHONY: package
package: deps
	$(call CONFIGURE,normal)
	cmake --build --preset normal -j $(JOBS) --target $(PACKAGE_TARGETS)
	cd $(BUILD_DIR) && cpack -G DEB -B $(abspath $(PACKAGE_DIR))
	@ls $(abspath $(PACKAGE_DIR))/*.deb
