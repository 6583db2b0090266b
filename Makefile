# Thin wrapper around CMake + Ninja. `make demo` and `make test` are the two
# commands of the quick start; both install missing Debian packages first.
BUILD ?= build
CMAKE_FLAGS ?=

.PHONY: all deps configure build test demo install clean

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

demo: deps
	$(MAKE) build
	./scripts/demo.sh $(BUILD)

install: build
	cmake --install $(BUILD) $(if $(PREFIX),--prefix $(PREFIX),)

clean:
	rm -rf $(BUILD)
