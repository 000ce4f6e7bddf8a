# firegimbal: the few commands an operator or a developer types.
# Every target first installs missing Debian packages (scripts/install-deps.sh).

# Build folders, compilers and sanitizer flags are CMakePresets.json's: normal (build/),
# asan (build-asan/), tsan (build-tsan/), fuzz (build-fuzz/). Each target below runs the
# preset's configure step every time (a second or two when nothing changed), so an option
# given here (FG_WERROR=ON, FUZZ_SECONDS=60) always reaches the cache instead of being
# ignored by an old one. docs/development.md: what each stage costs, one stage alone.
JOBS         ?= $(shell nproc)
FG_WERROR    ?= OFF
FUZZ_SECONDS ?= 15
# ctest -j: the test presets run 2 at once (asan: 3); TEST_JOBS=N overrides.
TEST_JOBS    ?=
# The normal preset's folder, for the scripts that take one (demo, benchmarks).
BUILD_DIR    := build

CONFIGURE = cmake --preset $(1) -DFG_WERROR=$(FG_WERROR)
CTEST     = ctest --preset $(1) $(if $(TEST_JOBS),-j $(TEST_JOBS))

.PHONY: all deps build test test-normal sanitize sanitize-build sanitize-run tsan tsan-build \
        tsan-run fuzz soak soak-programs soak-start soak-wait soak-cancel demo bench format \
        format-check clean

all: build

deps:
	@sh scripts/install-deps.sh

build: deps
	$(call CONFIGURE,normal)
	cmake --build --preset normal -j $(JOBS)

# Every test, as CI runs it (.ci/run): format check, the normal build and its whole
# suite, the fuzzers, the 5-minute soak (its report printed), the whole suite again under
# ASan+UBSan and the concurrency tests under TSan. One stage after the other, stopping at
# the first that fails; each one's wall time is printed after it and all of them at the
# end. The soak is the one stage that overlaps others: it starts in the background
# (soak-start) while the two sanitizer trees build, and soak-wait prints its log and
# report and fails the run if it failed. Its tower is light (three 160 x 120 sim
# cameras) and waits on timers; the builds are minutes a CI machine would otherwise
# spend waiting on it (docs/development.md, "What each stage costs"). The sanitizer
# suites run after it, alone: their tests are the timing-sensitive ones.
TEST_STAGES = format-check test-normal fuzz soak-start sanitize-build tsan-build soak-wait \
              sanitize-run tsan-run

test:
	@times=""; for stage in $(TEST_STAGES); do \
	    start=$$(date +%s); \
	    $(MAKE) --no-print-directory $$stage || { echo "== make $$stage FAILED"; \
	        $(MAKE) --no-print-directory soak-cancel; exit 1; }; \
	    took=$$(( $$(date +%s) - start )); \
	    echo "== make $$stage: $${took} s"; times="$$times $$stage=$${took}s"; \
	done; echo "== make test: every stage passed:$$times"

# The normal build's whole suite (CTest: unit, integration, e2e).
test-normal: build
	$(call CTEST,normal)

# The whole suite again under AddressSanitizer and UndefinedBehaviorSanitizer.
sanitize: sanitize-build sanitize-run
sanitize-build: deps
	$(call CONFIGURE,asan)
	cmake --build --preset asan -j $(JOBS)
sanitize-run:
	$(call CTEST,asan)

# The tests with threads or several processes (CTest label `concurrency`) under
# ThreadSanitizer; the build makes only those test programs and the programs they start.
tsan: tsan-build tsan-run
tsan-build: deps
	$(call CONFIGURE,tsan)
	cmake --build --preset tsan -j $(JOBS)
tsan-run:
	$(call CTEST,tsan)

# The libFuzzer targets (clang, core only), each for FUZZ_SECONDS, two at once.
fuzz: deps
	$(call CONFIGURE,fuzz) -DFG_FUZZ_SECONDS=$(FUZZ_SECONDS)
	cmake --build --preset fuzz -j $(JOBS)
	$(call CTEST,fuzz)

# The accelerated soak (docs/reliability.md, "Soak"): firegimbal --sim against a private
# mosquitto for DURATION (90s, 5m, 2h) with faults from SEED (chosen and printed when
# unset); the report goes to build/soak/report.md (printed) and report.json. Needs root.
# soak-start/soak-wait: the same run in the background (make test), its output in
# build/soak/soak.log; soak-cancel stops it (make test, when a stage fails).
DURATION ?= 5m
SEED     ?=
SOAK_DIR := $(BUILD_DIR)/soak
SOAK_RUN  = $(BUILD_DIR)/bin/fg-soak --duration $(DURATION) $(if $(SEED),--seed $(SEED)) --out $(SOAK_DIR)
soak-programs: deps
	$(call CONFIGURE,normal)
	cmake --build --preset normal -j $(JOBS) --target fg-soak firegimbal
soak: soak-programs
	$(SOAK_RUN)
soak-start: soak-programs
	@mkdir -p $(SOAK_DIR) && rm -f $(SOAK_DIR)/soak.rc $(SOAK_DIR)/soak.log
	@( $(SOAK_RUN) > $(SOAK_DIR)/soak.log 2>&1; echo $$? > $(SOAK_DIR)/soak.rc ) \
	    < /dev/null > /dev/null 2>&1 & echo $$! > $(SOAK_DIR)/soak.pid
	@echo "soak: running in the background (pid $$(cat $(SOAK_DIR)/soak.pid)), log $(SOAK_DIR)/soak.log"
soak-wait:
	@test -f $(SOAK_DIR)/soak.pid || { echo "soak-wait: no soak started (make soak-start)"; exit 2; }
	@tail --pid=$$(cat $(SOAK_DIR)/soak.pid) -f /dev/null
	@rm -f $(SOAK_DIR)/soak.pid; cat $(SOAK_DIR)/soak.log
	@rc=$$(cat $(SOAK_DIR)/soak.rc 2>/dev/null || echo 2); \
	    [ "$$rc" = 0 ] || echo "soak: FAILED (fg-soak exit $$rc)"; exit $$rc
# fg-soak does not forward SIGTERM: its tower and broker (its children) are stopped first.
soak-cancel:
	@if [ -f $(SOAK_DIR)/soak.pid ]; then soak=$$(pgrep -P $$(cat $(SOAK_DIR)/soak.pid)); \
	    for p in $$(pgrep -P "$${soak:-0}") $$soak; do kill -TERM $$p 2>/dev/null; done; \
	    rm -f $(SOAK_DIR)/soak.pid; echo "soak: cancelled"; fi

# Builds only the three programs the demo runs (not the test suite).
DEMO_TARGETS = firegimbal firegimbal-sim firegimbalctl

demo: deps
	$(call CONFIGURE,normal)
	cmake --build --preset normal -j $(JOBS) --target $(DEMO_TARGETS)
	sh scripts/demo.sh $(BUILD_DIR)

# The bench table (build/bench/bench-table.md and .json; docs/performance.md) and every
# benchmark program (their JSON in build/bench/). BENCH_QUICK=1: the table's short mode.
BENCH_QUICK ?= 0
bench: build
	BENCH_QUICK=$(BENCH_QUICK) sh scripts/run-benchmarks.sh $(BUILD_DIR)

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
