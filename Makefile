# The two commands a newcomer needs, and a few more. Every target installs missing Debian packages
# first (idempotent), then configures and builds with the CMake presets in CMakePresets.json.
.PHONY: run test deps build test-asan build-asan bench format clean

JOBS ?= $(shell nproc)

run: build
	./build/release/runtime/apps/rapteam run

test: build
	ctest --preset release -j $(JOBS)

deps:
	./scripts/install-deps.sh

build: deps
	cmake --preset release
	cmake --build --preset release -j $(JOBS)

build-asan: deps
	cmake --preset asan
	cmake --build --preset asan -j $(JOBS)

test-asan: build-asan
	ctest --preset asan -j $(JOBS)

bench: build
	./scripts/run-benchmarks.sh

format:
	git ls-files '*.hpp' '*.cpp' | xargs clang-format -i

clean:
	rm -rf build
