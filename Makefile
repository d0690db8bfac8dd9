# rrtbench: `make reproduce` and `make test` each install missing Debian packages, configure
# (Release), build and run. See README.md.
BUILD ?= build
JOBS  ?= $(shell nproc)
EXE   := $(BUILD)/runner/rrtbench

.PHONY: all deps configure build reproduce baseline test bench asan clean

all: build

deps:
	@bash scripts/install-deps.sh

configure: deps
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release -DRRTBENCH_SANITIZE=OFF -DRRTBENCH_BUILD_TESTS=ON -DRRTBENCH_BUILD_BENCH=ON >/dev/null

build: configure
	@cmake --build $(BUILD) -j $(JOBS)

# The paper's experiments end to end (scenarios/experiments/paper.json) into results/latest/,
# then the comparison with the paper's tables. A rerun after an interruption resumes.
reproduce: build
	@$(EXE) validate scenarios/*.json >/dev/null
	@$(EXE) reproduce --plan scenarios/experiments/paper.json --out results/latest
	@column -s, -t < results/latest/comparison.csv 2>/dev/null || cat results/latest/comparison.csv

# Regenerates CI's regression baseline (results/baseline/) from the quick plan, on purpose.
baseline: build
	@rm -rf $(BUILD)/baseline-run
	@$(EXE) reproduce --plan scenarios/experiments/quick.json --out $(BUILD)/baseline-run
	@/usr/bin/python3 scripts/check_baseline.py make results/baseline $(BUILD)/baseline-run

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

# The collected set S of every scenarios/taskN.json (Algorithm 1, `rrtbench collect`, which prints
# the successes / runs and m) as results/distributions/taskN.json, drawn by
# scripts/plot_distribution.py as docs/distributions/taskN.png (paper Figs. 6, 7, 10); the tasks
# in JOINT_TASKS also get the joint (C*-PDF) histogram. A task that fails is reported, the others
# still run, and the target fails at the end.
JOINT_TASKS ?= task4
.PHONY: distributions
distributions: build
	@mkdir -p results/distributions docs/distributions
	@failed=0; for f in scenarios/task*.json; do \
	  name=$$(basename "$$f" .json); dist=results/distributions/$$name.json; png=docs/distributions/$$name.png; \
	  joint=; case " $(JOINT_TASKS) " in *" $$name "*) joint=--joint;; esac; \
	  if ! $(EXE) collect --scenario "$$f" --out "$$dist"; then \
	    echo "distributions: cannot collect $$f" >&2; failed=1; continue; fi; \
	  if /usr/bin/python3 scripts/plot_distribution.py --rrtbench $(EXE) --scenario "$$f" $$joint "$$dist" "$$png"; \
	  then echo "$$png"; else echo "distributions: cannot draw $$dist" >&2; failed=1; fi; \
	done; \
	/usr/bin/python3 scripts/collection_table.py results/paper/table1.csv results/collection.csv \
	  results/distributions/task*.json && echo results/collection.csv || failed=1; \
	exit $$failed

# Debug build with AddressSanitizer and UndefinedBehaviorSanitizer, running the same tests.
asan: deps
	@cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Debug -DRRTBENCH_SANITIZE=ON -DRRTBENCH_BUILD_BENCH=OFF >/dev/null
	@cmake --build build-asan -j $(JOBS)
	@cd build-asan && ctest --output-on-failure -j $(JOBS) -LE "long|regression"

clean:
	@rm -rf $(BUILD) build-asan
