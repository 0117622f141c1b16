# Entry points. Each target installs missing Debian packages first
# (scripts/install-deps.sh is idempotent and silent when nothing is missing).
# docs/reliability.md describes test-sanitize and fuzz.
BUILD_DIR ?= build
SAN_DIR   ?= build-sanitize
FUZZ_DIR  ?= build-fuzz
JOBS      ?= $(shell nproc)
PROFILE   ?= quick
RUN_OUT   ?= out/reproduce-$(PROFILE)
CLANGXX   ?= clang++-14
# The interpreter of the Python module: Debian's, where python3-numpy and
# python3-torch are (python/CMakeLists.txt picks the same one).
PYTHON    ?= $(shell test -x /usr/bin/python3 && echo /usr/bin/python3 || echo python3)
# Seconds each fuzzer runs in `make fuzz` (CI passes 10).
FUZZ_SECONDS ?= 30

# Sanitizer runtime options. Any report fails the run: UBSan stops at the
# first finding (-fno-sanitize-recover in CMakeLists.txt), ASan always does.
# The symbolizer turns reports into file:line.
SAN_ENV = ASAN_OPTIONS=detect_leaks=1:strict_string_checks=1:check_initialization_order=1:detect_stack_use_after_return=1 \
          UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
          ASAN_SYMBOLIZER_PATH=/usr/lib/llvm-14/bin/llvm-symbolizer

.PHONY: deps configure build dtec run test test-sanitize fuzz test-slurm bench clean

deps:
	@bash scripts/install-deps.sh

# Everything: the library, the dtec binary, the tests and the benchmarks.
build: configure
	@cmake --build $(BUILD_DIR) -j $(JOBS)

configure: deps
	@cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release >/dev/null

# The dtec binary alone (what `make run` needs; no test binaries).
dtec: configure
	@cmake --build $(BUILD_DIR) -j $(JOBS) --target dtec

# The default job: the paper's figures and Table IV at reduced scale
# (configs/reproduce/quick.toml, under 15 minutes on 2 cores), with plots and
# $(RUN_OUT)/REPORT.md. `make run PROFILE=smoke` takes a minute; PROFILE=full
# is the paper's scale (docs/cluster.md). Rerunning resumes: finished runs
# are not repeated.
run: dtec
	@$(BUILD_DIR)/dtec reproduce --profile $(PROFILE) --out $(RUN_OUT)

test: build
	@cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS)

# The sharded smoke reproduction as a 2-task job array on a real local
# single-node Slurm (scripts/slurm-local.sh), merged, must equal an unsharded
# run byte for byte (docs/cluster.md). Installs slurm-wlm if missing.
test-slurm: dtec
	@bash scripts/test-slurm.sh $(BUILD_DIR)

# The whole test suite built with clang and AddressSanitizer +
# UndefinedBehaviorSanitizer (the dtec binary the CLI tests run included).
# RelWithDebInfo: optimised like the tests expect, with line numbers.
test-sanitize: deps
	@cmake -S . -B $(SAN_DIR) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=$(CLANGXX) \
	  -DDTEC_SANITIZE=ON -DDTEC_BUILD_PYTHON=OFF >/dev/null
	@cmake --build $(SAN_DIR) -j $(JOBS)
	@cd $(SAN_DIR) && $(SAN_ENV) ctest --output-on-failure -j $(JOBS)

# libFuzzer targets (fuzz/), each for FUZZ_SECONDS from its committed seed
# corpus. New inputs go to a scratch corpus in $(FUZZ_DIR), never into
# fuzz/corpus; a crashing input is written to $(FUZZ_DIR)/findings/.
fuzz: deps
	@cmake -S . -B $(FUZZ_DIR) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=$(CLANGXX) \
	  -DDTEC_FUZZ=ON -DDTEC_BUILD_PYTHON=OFF >/dev/null
	@cmake --build $(FUZZ_DIR) -j $(JOBS) --target dtec-fuzzers
	@$(SAN_ENV) bash fuzz/run-fuzzers.sh $(FUZZ_DIR) $(FUZZ_SECONDS)

# The C++ benchmarks, the serving load (bench/serve_load.cpp: a dtec serve
# started in the load generator's process, 5 s each: open loop at 100 slots/s,
# the same reports decided in-process, 64 sessions closed loop; the pinned
# two-process measurements are scripts/serve-bench.sh), then the Python
# module's overhead (bench/python_bench.py).
bench: build
	@$(BUILD_DIR)/dtec-bench
	@$(BUILD_DIR)/dtec-serve-load --duration-s 5
	@$(BUILD_DIR)/dtec-serve-load --duration-s 5 --in-process
	@$(BUILD_DIR)/dtec-serve-load --duration-s 5 --closed --sessions 64
	@PYTHONPATH=$(BUILD_DIR)/python $(PYTHON) bench/python_bench.py

clean:
	rm -rf $(BUILD_DIR) $(SAN_DIR) $(FUZZ_DIR)
