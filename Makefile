# Radiant's two everyday commands: `make render` and `make test`. Both install what they need.
BUILD ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=Release

.PHONY: all deps configure radiant build render view test bench gallery fuzz clean

all: build

deps:
	@scripts/install-deps

configure: deps
	@test -f $(BUILD)/CMakeCache.txt || cmake -S . -B $(BUILD) $(CMAKE_FLAGS) >/dev/null

radiant: configure
	@cmake --build $(BUILD) --target radiant -j$(JOBS)

build: configure
	@cmake --build $(BUILD) -j$(JOBS)

# Renders the built-in Cornell box with the rasterizer and prints where the image went.
render: radiant
	@$(BUILD)/radiant render cornell -o cornell.png
	@echo "$(CURDIR)/cornell.png"

# The built-in Cornell box in a window, live (docs/viewer.md); SCENE=file.json for another.
SCENE ?= cornell
view: radiant
	@$(BUILD)/radiant view $(SCENE)

test: build
	@cd $(BUILD) && ctest --output-on-failure -j$(JOBS)

bench: build
	@$(BUILD)/bench/raster_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

# The README's gallery images.
gallery: radiant
	@scripts/make-gallery $(BUILD)/radiant docs/gallery

# libFuzzer targets of the scene parsers, with ASan and UBSan (clang only; docs/fuzzing.md).
# Not part of `build` or CI; run them with scripts/run-fuzzers.
FUZZ_BUILD ?= build-fuzz
fuzz:
	@scripts/install-deps clang libclang-rt-14-dev
	@test -f $(FUZZ_BUILD)/CMakeCache.txt || CC=clang CXX=clang++ cmake -S . -B $(FUZZ_BUILD) -DRADIANT_FUZZ=ON \
	  -DRADIANT_BUILD_TESTS=OFF -DRADIANT_BUILD_BENCH=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g" >/dev/null
	@cmake --build $(FUZZ_BUILD) --target fuzzers -j$(JOBS)

clean:
	rm -rf $(BUILD)
