# rrtbench: `make reproduce` and `make test` each install missing Debian packages, configure
# (Release), build and run. See README.md.
BUILD ?= build
JOBS  ?= $(shell nproc)
EXE   := $(BUILD)/runner/rrtbench

.PHONY: all deps configure build reproduce test bench asan clean

all: build

deps:
	@bash scripts/install-deps.sh

configure: deps
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release -DRRTBENCH_SANITIZE=OFF -DRRTBENCH_BUILD_TESTS=ON -DRRTBENCH_BUILD_BENCH=ON >/dev/null

build: configure
	@cmake --build $(BUILD) -j $(JOBS)

# For now: validate every scenario and plan each one once with U-PDF, printing its record.
reproduce: build
	@$(EXE) validate scenarios/*.json
	@for f in scenarios/task*.json; do $(EXE) plan --scenario "$$f" --sampler uniform --seed 1 || exit 1; done

test: build
	@cd $(BUILD) && ctest --output-on-failure -j $(JOBS) -LE long

bench: build
	@$(BUILD)/tests/bench/rrtbench_bench --benchmark_min_time=0.2

# One picture per scenario file: docs/scenarios/NAME.png from scenarios/NAME.json, drawn with
# Debian's python3 (python3-matplotlib); the python3 on PATH may be another interpreter.
.PHONY: pictures
pictures: build
	@mkdir -p docs/scenarios
	@failed=0; for f in scenarios/*.json; do \
	  out=docs/scenarios/$$(basename "$$f" .json).png; \
	  if /usr/bin/python3 scripts/render_scenario.py --rrtbench $(EXE) "$$f" "$$out"; then echo "$$out"; \
	  else echo "pictures: cannot draw $$f" >&2; failed=1; fi; \
	done; exit $$failed

# Debug build with AddressSanitizer and UndefinedBehaviorSanitizer, running the same tests.
asan: deps
	@cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Debug -DRRTBENCH_SANITIZE=ON -DRRTBENCH_BUILD_BENCH=OFF >/dev/null
	@cmake --build build-asan -j $(JOBS)
	@cd build-asan && ctest --output-on-failure -j $(JOBS) -LE long

clean:
	@rm -rf $(BUILD) build-asan
