# Thin wrapper: make demo | make test | make bench | make bench-error. Each installs what is
# missing (deploy/install-deps.sh, Debian packages) and builds with CMake.
JOBS ?= $(shell nproc)

.PHONY: all deps configure build test demo bench bench-error clean

all: build

deps:
	bash deploy/install-deps.sh

configure: deps
	cmake --preset release

build: configure
	cmake --build --preset release -j $(JOBS)

test: build
	ctest --preset release -j $(JOBS)

demo: build
	mkdir -p out
	build/bin/reyes scenes/demo.rib --progress --stats out/demo-stats.json

bench: build
	python3 tests/bench/render_benchmark.py

# Error against time over PixelSamples x ShadingRate, sample patterns and
# filters (about 10 minutes): out/bench/error_vs_time.{csv,md,png},
# docs/images/error_vs_time.png. BENCH_ARGS=--quick for a short run.
bench-error: build
	python3 tests/bench/error_vs_time.py --build build $(BENCH_ARGS)

clean:
	rm -rf build out
