# SPDX-License-Identifier: BSD-3-Clause
# The README's commands. Each target installs what is missing first, so a fresh machine needs nothing else.
BUILD ?= build
JOBS ?= $(shell nproc)

.PHONY: deps build test demo clean

deps:
	scripts/install-deps

build: deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release
	cmake --build $(BUILD) -j $(JOBS)

test: build
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

demo: build
	$(BUILD)/sph/surge run scenes/dam_break_obstacle_2d.toml --output results/demo/sph --overwrite

clean:
	rm -rf $(BUILD)
