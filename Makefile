# firegimbal: the few commands an operator or a developer types.
# Every target first installs missing Debian packages (scripts/install-deps.sh).

BUILD_DIR   ?= build
FUZZ_DIR    ?= build-fuzz
BUILD_TYPE  ?= RelWithDebInfo
JOBS        ?= $(shell nproc)
FG_WERROR   ?= OFF
FUZZ_SECONDS ?= 30

CMAKE_FLAGS = -DCMAKE_BUILD_TYPE=$(BUILD_TYPE) -DFG_WERROR=$(FG_WERROR) \
              -DCMAKE_EXPORT_COMPILE_COMMANDS=ON

.PHONY: all deps build test unit fuzz demo bench format format-check clean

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

fuzz: deps
	cmake -S . -B $(FUZZ_DIR) -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	      -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DFG_FUZZ_ONLY=ON
	cmake --build $(FUZZ_DIR) -j $(JOBS)
	sh scripts/run-fuzzers.sh $(FUZZ_DIR) $(FUZZ_SECONDS)

demo: build
	sh scripts/demo.sh $(BUILD_DIR)

bench: build
	sh scripts/run-benchmarks.sh $(BUILD_DIR)

format:
	clang-format -i $$(git ls-files '*.cpp' '*.hpp')

format-check: deps
	clang-format --dry-run --Werror $$(git ls-files '*.cpp' '*.hpp')

clean:
	rm -rf $(BUILD_DIR) $(FUZZ_DIR)
