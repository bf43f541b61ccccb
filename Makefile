# SPDX-License-Identifier: BSD-3-Clause
# The README's commands. Each target installs what is missing first, so a fresh machine needs nothing else.
BUILD ?= build
JOBS ?= $(shell nproc)
# The CUDA sources are compiled where nvcc is on PATH (their tests skip without a GPU); CUDA=OFF to skip them.
CUDA ?= $(shell command -v nvcc >/dev/null 2>&1 && echo ON || echo OFF)

.PHONY: deps build test demo stability clean

deps:
	scripts/install-deps

build: deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release -DSURGE_CUDA=$(CUDA)
	cmake --build $(BUILD) -j $(JOBS)

test: build
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

# A small campaign of the default scene: SPH (baseline and modern) at 6 and 4 mm, interFoam at levels 1 and 2, then the
# comparison (results/demo/report.md). About 6 minutes on 2 cores; replaces results/demo/.
demo: build
	compare/campaign --preset demo --output results/demo --overwrite

# The stability hard cases under each model choice (long: an hour or more on 2 cores); the table goes
# to results/stability/report.md.
stability: build
	stability/run --output results/stability --overwrite

clean:
	rm -rf $(BUILD)
