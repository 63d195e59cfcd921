# Radiant's two everyday commands: `make render` and `make test`. Both install what they need.
BUILD ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=Release

.PHONY: all deps configure radiant build render test bench gallery clean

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

test: build
	@cd $(BUILD) && ctest --output-on-failure -j$(JOBS)

bench: build
	@$(BUILD)/bench/raster_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

# The README's gallery images.
gallery: radiant
	@scripts/make-gallery $(BUILD)/radiant docs/gallery

clean:
	rm -rf $(BUILD)
