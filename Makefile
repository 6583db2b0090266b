# Thin wrapper around CMake + Ninja. `make demo` and `make test` are the two
# commands of the quick start; both install missing Debian packages first.
BUILD ?= build
CMAKE_FLAGS ?=

.PHONY: all deps configure build test test-sanitize fuzz bench demo install clean

all: build

deps:
	./scripts/install-deps.sh

$(BUILD)/build.ninja:
	cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)

configure: $(BUILD)/build.ninja

build: configure
	cmake --build $(BUILD)

test: deps
	$(MAKE) build
	cd $(BUILD) && ctest --output-on-failure -j 2

# The whole suite under AddressSanitizer and UndefinedBehaviorSanitizer
# (leak checking on), in its own build folder.
SANITIZE_BUILD ?= build-sanitize
test-sanitize: deps
	$(MAKE) build BUILD=$(SANITIZE_BUILD) CMAKE_FLAGS="-DWALLSLAM_SANITIZE=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo"
	cd $(SANITIZE_BUILD) && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
	  ctest --output-on-failure -j 2

# Coverage-guided fuzzing (clang's libFuzzer, with ASan + UBSan) of every
# reader of user input, FUZZ_SECONDS per target; findings land in
# $(FUZZ_BUILD)/fuzz-findings/ and fail the target.
FUZZ_BUILD ?= build-fuzz
FUZZ_SECONDS ?= 300
FUZZ_TARGETS ?= rawlog carmen pipeline world tum
fuzz:
	./scripts/install-deps.sh --fuzz
	$(MAKE) configure BUILD=$(FUZZ_BUILD) CMAKE_FLAGS="-DWALLSLAM_FUZZ=ON -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo"
	cmake --build $(FUZZ_BUILD) --target $(addprefix fuzz_,$(FUZZ_TARGETS))
	./scripts/fuzz.sh $(FUZZ_BUILD) $(FUZZ_SECONDS) $(FUZZ_TARGETS)

# Every benchmark and the whole pipelines timed, into bench/results.json and
# docs/performance.md (with its plots). Needs a quiet machine.
bench:
	./scripts/install-deps.sh --bench
	$(MAKE) build
	./scripts/bench.sh $(BUILD)

demo: deps
	$(MAKE) build
	./scripts/demo.sh $(BUILD)

install: build
	cmake --install $(BUILD) $(if $(PREFIX),--prefix $(PREFIX),)

clean:
	rm -rf $(BUILD)
