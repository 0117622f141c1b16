# Entry points. Each target installs missing Debian packages first
# (scripts/install-deps.sh is idempotent and silent when nothing is missing).
BUILD_DIR ?= build
SAN_DIR   ?= build-sanitize
JOBS      ?= $(shell nproc)
PROFILE   ?= quick
RUN_OUT   ?= out/reproduce-$(PROFILE)

.PHONY: deps build run test test-slurm bench clean

deps:
	@bash scripts/install-deps.sh

build: deps
	@cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release >/dev/null
	@cmake --build $(BUILD_DIR) -j $(JOBS)

# The default job: the paper's figures and Table IV at reduced scale
# (configs/reproduce/quick.toml, under 15 minutes on 2 cores), with plots and
# $(RUN_OUT)/REPORT.md. `make run PROFILE=smoke` takes a minute; PROFILE=full
# is the paper's scale (docs/cluster.md). Rerunning resumes: finished runs
# are not repeated.
run: build
	@$(BUILD_DIR)/dtec reproduce --profile $(PROFILE) --out $(RUN_OUT)

test: build
	@cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS)

# The sharded smoke reproduction as a 2-task job array on a real local
# single-node Slurm (scripts/slurm-local.sh), merged, must equal an unsharded
# run byte for byte (docs/cluster.md). Installs slurm-wlm if missing.
test-slurm: build
	@bash scripts/test-slurm.sh $(BUILD_DIR)

bench: build
	@$(BUILD_DIR)/dtec-bench

clean:
	rm -rf $(BUILD_DIR) $(SAN_DIR)
