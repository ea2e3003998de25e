# The two commands a newcomer needs, and a few more. Every target installs missing Debian packages
# first (idempotent), then configures and builds with the CMake presets in CMakePresets.json.
.PHONY: run test deps build test-asan build-asan test-tsan build-tsan bench fuzz format tidy clean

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

# ThreadSanitizer over the tests that use threads (the frame selector's worker pool, one schema
# shared by parsers on several threads); only those test programs are built.
build-tsan: deps
	cmake --preset tsan
	cmake --build --preset tsan -j $(JOBS)

test-tsan: build-tsan
	ctest --preset tsan -j $(JOBS)

bench: build
	./scripts/run-benchmarks.sh

# Every fuzz target for FUZZ_SECONDS each (default 60): libFuzzer under ASan and UBSan when clang
# has it, else the replay driver's random mutations; prints executions and crashes per target
# (scripts/run-fuzz.sh, docs/fuzzing.md).
fuzz: deps
	FUZZ_SECONDS=$(or $(FUZZ_SECONDS),60) JOBS=$(JOBS) ./scripts/run-fuzz.sh

# clang-tidy with the checks in .clang-tidy over our sources (needs the release build's
# compile_commands.json).
tidy: build
	./scripts/run-clang-tidy.sh

format:
	git ls-files '*.hpp' '*.cpp' | xargs clang-format -i

clean:
	rm -rf build
