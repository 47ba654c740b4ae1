# Thin wrapper: make demo | make test | make bench (= bench-render + bench-farm).
# Each installs what is missing (deploy/install-deps.sh, Debian packages) and
# builds with CMake.
JOBS ?= $(shell nproc)

.PHONY: all deps configure build test demo bench bench-render bench-farm clean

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

bench: bench-render bench-farm

bench-render: build
	python3 tests/bench/render_benchmark.py

# Single process vs the farm at 1, 2, 4, 8 local servers (out/bench/farm_efficiency.md).
bench-farm: build
	python3 tests/bench/farm_efficiency.py

clean:
	rm -rf build out
