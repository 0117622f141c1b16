# Entry points. Each target installs missing Debian packages first
# (scripts/install-deps.sh is idempotent and silent when nothing is missing).
BUILD_DIR ?= build
SAN_DIR   ?= build-sanitize
JOBS      ?= $(shell nproc)
RUN_OUT   ?= out/default

.PHONY: deps build run test bench clean

deps:
	@bash scripts/install-deps.sh

build: deps
	@cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release >/dev/null
	@cmake --build $(BUILD_DIR) -j $(JOBS)

# The default job: the 2K baseline and the adaptive-resolution baseline on
# the paper's setting, 200 DT-update rounds each.
run: build
	@bash scripts/default-run.sh $(BUILD_DIR)/dtec $(RUN_OUT)

test: build
	@cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS)

bench: build
	@$(BUILD_DIR)/dtec-bench

clean:
	rm -rf $(BUILD_DIR) $(SAN_DIR)
