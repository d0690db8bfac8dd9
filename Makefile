# rrtbench: `make reproduce` and `make test` each install missing Debian packages, configure
# (Release), build and run. See README.md.
BUILD ?= build
JOBS  ?= $(shell nproc)
EXE   := $(BUILD)/runner/rrtbench

.PHONY: all deps configure build reproduce transfer calibration decisive sensitivity sensitivity-sample samplers samplers-sample figures report-sample baseline test slurm-test bench asan clean compare-ompl

all: build

# WITH_OMPL=1 also installs OMPL, so the build adds rrtbench-ompl and its tests (CI does this).
WITH_OMPL ?=
# WITH_SLURM=1 also installs Slurm and munge (make slurm-test sets it).
WITH_SLURM ?=
deps:
	@bash scripts/install-deps.sh $(if $(WITH_OMPL),--with-ompl) $(if $(WITH_SLURM),--with-slurm)

configure: deps
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release -DRRTBENCH_SANITIZE=OFF -DRRTBENCH_BUILD_TESTS=ON -DRRTBENCH_BUILD_BENCH=ON >/dev/null

build: configure
	@cmake --build $(BUILD) -j $(JOBS)

# The paper's experiments end to end (scenarios/experiments/paper.json) into results/latest/,
# then its figures and REPORT.md (`make figures`), then the comparison with the paper's tables.
# A rerun after an interruption resumes.
reproduce: build
	@$(EXE) validate scenarios/*.json >/dev/null
	@$(EXE) reproduce --plan scenarios/experiments/paper.json --out results/latest
	@$(MAKE) --no-print-directory figures RUN_DIR=results/latest
	@column -s, -t < results/latest/comparison.csv 2>/dev/null || cat results/latest/comparison.csv

# The paper's transfer claim tested (scenarios/experiments/transfer.json): its experiments planned
# with rrt and sst into results/transfer/, then the figures (trees of both planners) and
# REPORT.md, whose transfer section says task by task whether the method transfers to SST.
TRANSFER_DIR ?= results/transfer
transfer: build
	@$(EXE) reproduce --plan scenarios/experiments/transfer.json --out $(TRANSFER_DIR)
	@$(MAKE) --no-print-directory figures RUN_DIR=$(TRANSFER_DIR) FIGURE_PLANNERS="rrt sst"
	@cut -d, -f1-15 $(TRANSFER_DIR)/transfer_claims.csv | column -s, -t

# Redraws a finished run's figures into $(RUN_DIR)/figures/ from its files, without planning again:
# distribution_taskN.png (plot_distribution.py; --joint for JOINT_TASKS), trees_taskN.png
# (plot_trees.py; trees_taskN_PLANNER.png for every other planner of FIGURE_PLANNERS), growth_task4.png
# (plot_trees.py --growth), metrics_taskN.png (plot_metrics.py),
# then $(RUN_DIR)/REPORT.md (make_report.py). A figure script that does not exist is skipped with
# a message; one that exists and fails is reported, the others still run, and the target fails.
# The figures are independent, so up to FIGURE_JOBS figure scripts run at once (default JOBS, the
# number of cores; xargs -P), the list above started from its end (plot_metrics.py, the longest,
# first). The messages of each are held until all are done, then printed in the order of the list
# (a script's stdout, then its stderr) as if they had run one after the other; then REPORT.md.
RUN_DIR ?= results/latest
GROWTH_TASKS ?= 4
FIGURE_PLANNERS ?= rrt
FIGURE_JOBS ?= $(JOBS)
PY := /usr/bin/python3
figures: build
	@test -d $(RUN_DIR) || { echo "figures: no run directory $(RUN_DIR)" >&2; exit 2; }
	@[ "$(FIGURE_JOBS)" -ge 1 ] 2>/dev/null || { echo "figures: FIGURE_JOBS=$(FIGURE_JOBS) is not a number >= 1" >&2; exit 2; }
	@mkdir -p $(RUN_DIR)/figures
	@failed=0; fig=$(RUN_DIR)/figures; tmp=$$(mktemp -d); trap 'rm -rf "$$tmp"' EXIT; trap 'exit 130' INT TERM; \
	tasks=$$(for d in $(RUN_DIR)/distributions/task*.json; do [ -e "$$d" ] && basename "$$d" .json | sed 's/^task//'; done); \
	: > $$tmp/jobs; i=100; job() { i=$$((i + 1)); echo "$$i $$*" >> $$tmp/jobs; }; \
	if [ -f scripts/plot_distribution.py ]; then for n in $$tasks; do job distribution $$n; done; \
	else job skip plot_distribution.py distribution; fi; \
	if [ -f scripts/plot_trees.py ]; then \
	  for n in $$tasks; do for p in $(FIGURE_PLANNERS); do job trees $$n $$p; done; done; \
	  for n in $(GROWTH_TASKS); do [ -f $(RUN_DIR)/distributions/task$$n.json ] || continue; job growth $$n; done; \
	else job skip plot_trees.py tree; fi; \
	if [ -f scripts/plot_metrics.py ]; then job metrics; else job skip plot_metrics.py metrics; fi; \
	sort -r $$tmp/jobs | xargs -r -P $(FIGURE_JOBS) -L 1 sh -c ' \
	  tmp=$$0 id=$$1 n=$$3 p=$$4 fig=$(RUN_DIR)/figures; \
	  trap "echo \$$? > $$tmp/$$id.rc" EXIT; exec < /dev/null > $$tmp/$$id.out 2> $$tmp/$$id.err; \
	  case $$2 in \
	  distribution) \
	    joint=; case " $(JOINT_TASKS) " in *" task$$n "*) joint=--joint;; esac; \
	    if $(PY) scripts/plot_distribution.py --rrtbench $(EXE) --scenario scenarios/task$$n.json $$joint \
	         $(RUN_DIR)/distributions/task$$n.json $$fig/distribution_task$$n.png; \
	    then echo "$$fig/distribution_task$$n.png"; else echo "figures: plot_distribution.py failed for task $$n" >&2; exit 1; fi;; \
	  trees) \
	    png=$$fig/trees_task$$n.png; [ "$$p" = rrt ] || png=$$fig/trees_task$${n}_$$p.png; \
	    $(PY) scripts/plot_trees.py --rrtbench $(EXE) --run-dir $(RUN_DIR) --task $$n --planner $$p --out $$png \
	    || { echo "figures: plot_trees.py failed for task $$n, planner $$p" >&2; exit 1; };; \
	  growth) \
	    $(PY) scripts/plot_trees.py --rrtbench $(EXE) --run-dir $(RUN_DIR) --task $$n --out $$fig/growth_task$$n.png --growth \
	    || { echo "figures: plot_trees.py --growth failed for task $$n" >&2; exit 1; };; \
	  metrics) \
	    $(PY) scripts/plot_metrics.py --table $(RUN_DIR)/table.csv --paper results/paper --out-dir $$fig \
	    || { echo "figures: plot_metrics.py failed" >&2; exit 1; };; \
	  skip) echo "figures: scripts/$$3 does not exist yet; skipping $$4 figures";; \
	  esac' $$tmp; \
	while read id job; do \
	  cat $$tmp/$$id.out; cat $$tmp/$$id.err >&2; [ "$$(cat $$tmp/$$id.rc 2>/dev/null)" = 0 ] || failed=1; \
	done < $$tmp/jobs; \
	$(PY) scripts/make_report.py $(RUN_DIR) --figures-dir $$fig || failed=1; \
	exit $$failed

# docs/FIDELITY.md's calibration (scenarios/experiments/calibration.json: U-PDF on every task's
# random queries) into $(CALIBRATION_DIR)/; its table.csv becomes docs/calibration/table.csv, from
# which scripts/fidelity.py regenerates FIDELITY.md's calibration table (ctest checks both); then
# the run's figures and REPORT.md.
CALIBRATION_DIR ?= results/calibration
calibration: build
	@$(EXE) reproduce --plan scenarios/experiments/calibration.json --out $(CALIBRATION_DIR)
	@mkdir -p docs/calibration
	@cp $(CALIBRATION_DIR)/table.csv docs/calibration/table.csv
	@$(PY) scripts/fidelity.py update
	@$(MAKE) --no-print-directory figures RUN_DIR=$(CALIBRATION_DIR)

# The paper's claims decided (scenarios/experiments/decisive.json: the paper's experiments with as
# many random queries as claims.csv's queries_to_decide asked for, on a seed of its own) into
# $(DECISIVE_DIR)/, then its
# figures and REPORT.md, which counts the text claims decided and says why each other one is not.
DECISIVE_DIR ?= results/decisive
decisive: build
	@$(EXE) reproduce --plan scenarios/experiments/decisive.json --out $(DECISIVE_DIR)
	@$(MAKE) --no-print-directory figures RUN_DIR=$(DECISIVE_DIR)
	@grep -m1 "Text claims decided" $(DECISIVE_DIR)/REPORT.md

# Which open choice moves which number (scenarios/experiments/sensitivity.json): one-at-a-time
# sweeps around every open value of docs/FIDELITY.md, every sampler, 200 runs a cell, into
# $(SENSITIVITY_DIR)/; then scripts/sensitivity.py (sensitivity.csv, fit.csv, SENSITIVITY.md,
# figures/sensitivity_taskN.png) and the run's figures and REPORT.md, which includes SENSITIVITY.md.
# A rerun after an interruption resumes. `make sensitivity-sample` copies the study's tables,
# report and figures into docs/sensitivity/, the committed sample FIDELITY.md's generated tables
# are made from (scripts/fidelity.py update).
SENSITIVITY_DIR ?= results/sensitivity
sensitivity: build
	@$(EXE) reproduce --plan scenarios/experiments/sensitivity.json --out $(SENSITIVITY_DIR)
	@$(PY) scripts/sensitivity.py --run-dir $(SENSITIVITY_DIR) --paper results/paper
	@$(MAKE) --no-print-directory figures RUN_DIR=$(SENSITIVITY_DIR)
	@echo $(SENSITIVITY_DIR)/SENSITIVITY.md

sensitivity-sample:
	@test -f $(SENSITIVITY_DIR)/SENSITIVITY.md || { echo "sensitivity-sample: no $(SENSITIVITY_DIR)/SENSITIVITY.md (run make sensitivity)" >&2; exit 2; }
	@mkdir -p docs/sensitivity/figures
	@cp $(SENSITIVITY_DIR)/SENSITIVITY.md $(SENSITIVITY_DIR)/sensitivity.csv $(SENSITIVITY_DIR)/fit.csv \
	  $(SENSITIVITY_DIR)/table.csv $(SENSITIVITY_DIR)/run_config.json $(SENSITIVITY_DIR)/manifest.json docs/sensitivity/
	@cp $(SENSITIVITY_DIR)/figures/sensitivity_task*.png docs/sensitivity/figures/
	@$(PY) scripts/fidelity.py update
	@echo docs/sensitivity/SENSITIVITY.md

# Learned samplers the paper did not try (scenarios/experiments/samplers.json): every task with
# U-PDF, GB-PDF, Halton, C-PDF, C*-PDF, gmm and kde at the paper's queries and trials, and the
# learned ones' learning curve over 5/10/20/40 collection runs per construction query, into
# $(SAMPLERS_DIR)/; then scripts/learning_curve.py (learning_curve.csv, learning_pairs.csv, LEARNING.md,
# figures/learning_curve_*.png), the run's figures and REPORT.md (with sampler_claims.csv's
# verdicts and LEARNING.md). A rerun after an interruption resumes. `make samplers-sample` copies
# the study's tables, report and figures into docs/samplers/, the committed sample the README cites.
SAMPLERS_DIR ?= results/samplers
samplers: build
	@$(EXE) reproduce --plan scenarios/experiments/samplers.json --out $(SAMPLERS_DIR)
	@$(PY) scripts/learning_curve.py --run-dir $(SAMPLERS_DIR)
	@$(MAKE) --no-print-directory figures RUN_DIR=$(SAMPLERS_DIR)
	@cut -d, -f1,12-15 $(SAMPLERS_DIR)/sampler_claims.csv | column -s, -t
	@echo $(SAMPLERS_DIR)/LEARNING.md

samplers-sample:
	@test -f $(SAMPLERS_DIR)/LEARNING.md || { echo "samplers-sample: no $(SAMPLERS_DIR)/LEARNING.md (run make samplers)" >&2; exit 2; }
	@mkdir -p docs/samplers/figures
	@cp $(SAMPLERS_DIR)/LEARNING.md $(SAMPLERS_DIR)/learning_curve.csv $(SAMPLERS_DIR)/learning_pairs.csv $(SAMPLERS_DIR)/sampler_claims.csv \
	  $(SAMPLERS_DIR)/table.csv $(SAMPLERS_DIR)/run_config.json $(SAMPLERS_DIR)/manifest.json docs/samplers/
	@cp $(SAMPLERS_DIR)/figures/learning_curve_*.png docs/samplers/figures/
	@echo docs/samplers/LEARNING.md

# Copies $(RUN_DIR)/REPORT.md and $(RUN_DIR)/figures/ into docs/report/ as the committed sample.
report-sample:
	@test -f $(RUN_DIR)/REPORT.md || { echo "report-sample: no $(RUN_DIR)/REPORT.md (run make figures)" >&2; exit 2; }
	@mkdir -p docs/report/figures
	@cp $(RUN_DIR)/REPORT.md docs/report/REPORT.md
	@if [ -d $(RUN_DIR)/figures ]; then cp -R $(RUN_DIR)/figures/. docs/report/figures/; fi
	@echo docs/report/REPORT.md

# Regenerates CI's regression baseline (results/baseline/) from the quick plan, on purpose.
baseline: build
	@rm -rf $(BUILD)/baseline-run
	@$(EXE) reproduce --plan scenarios/experiments/quick.json --out $(BUILD)/baseline-run
	@/usr/bin/python3 scripts/check_baseline.py make results/baseline $(BUILD)/baseline-run

# rrtbench and OMPL's control::RRT side by side on the five tasks (U-PDF, COMPARE_TRIALS seeds
# each, the planners alternating in one process): results/ompl/ (summary.md, summary.csv,
# runs.csv, manifest.json). docs/ompl-comparison.md discusses a run of it.
COMPARE_TRIALS ?= 200
COMPARE_OUT ?= results/ompl
compare-ompl: WITH_OMPL := 1
compare-ompl: build
	@test -x $(BUILD)/ompl_bridge/rrtbench-ompl || { echo "compare-ompl: rrtbench-ompl was not built (see cmake's message above)" >&2; exit 2; }
	@$(BUILD)/ompl_bridge/rrtbench-ompl compare scenarios/task1.json scenarios/task2.json \
	  scenarios/task3.json scenarios/task4.json scenarios/task5.json --trials $(COMPARE_TRIALS) --out $(COMPARE_OUT)

test: build
	@cd $(BUILD) && ctest --output-on-failure -j $(JOBS) -LE long

# One report of where an iteration's time goes (nearest, propagation, collision, rest) on trees of
# 1k/10k/100k vertices for tasks 1, 4 and 5, the whole-run iterations/s, and with WITH_OMPL=1
# the same runs and nearest queries under OMPL in the same process (scripts/bench_table.py;
# docs/PERFORMANCE.md discusses one). Every other micro-benchmark:
# $(BUILD)/tests/bench/rrtbench_bench.
BENCH_REPETITIONS ?= 3
bench: build
	@$(PY) scripts/bench_table.py $(BUILD) --repetitions $(BENCH_REPETITIONS)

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

# scripts/slurm/reproduce.sbatch run by a real Slurm 22.05 on a throwaway one-node cluster in a
# temporary directory (scripts/slurm/cluster_test.sh says how): a 4-shard job array over the quick
# plan, resubmitted for its missing shard, merged, and compared with a one-machine run. Installs
# Slurm and munge if missing. Fails when jobs do not run or the tables differ; when the cluster
# cannot start here it prints SKIPPED with the reason and fails; SLURM_SKIP_OK=1 (CI) lets only a
# skip for Slurm or munge not being installed exit 0.
SLURM_SKIP_OK ?=
slurm-test: WITH_SLURM=1
slurm-test: build
	@SLURM_SKIP_OK=$(SLURM_SKIP_OK) bash scripts/slurm/cluster_test.sh $(EXE)

# Debug build with AddressSanitizer and UndefinedBehaviorSanitizer, running the same tests (leaks
# inside OMPL itself are suppressed by tests/lsan.supp, which says which and why).
asan: deps
	@cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Debug -DRRTBENCH_SANITIZE=ON -DRRTBENCH_BUILD_BENCH=OFF >/dev/null
	@cmake --build build-asan -j $(JOBS)
	@cd build-asan && ASAN_OPTIONS=fast_unwind_on_malloc=0 LSAN_OPTIONS=suppressions=$(CURDIR)/tests/lsan.supp ctest --output-on-failure -j $(JOBS) -LE "long|regression"

clean:
	@rm -rf $(BUILD) build-asan $(FUZZ_BUILD)

# libFuzzer targets (tests/fuzz/) built with clang 14 in build-fuzz/ (-fsanitize=fuzzer,address,
# undefined) and run one after the other for FUZZ_S seconds each by scripts/fuzz.sh, which fails
# on any finding and names the target and the file holding the input; the working corpora stay in
# build-fuzz/corpus/TARGET. Needs clang 14 (scripts/install-deps.sh --with-fuzz installs it).
FUZZ_S ?= 60
FUZZ_BUILD ?= build-fuzz
FUZZ_TARGETS ?= scenario_fuzz distribution_fuzz experiment_plan_fuzz csv_fuzz plan_fuzz
.PHONY: fuzz fuzz-build
fuzz-build:
	@bash scripts/install-deps.sh --with-fuzz
	@CC=clang-14 CXX=clang++-14 cmake -S . -B $(FUZZ_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DRRTBENCH_BUILD_FUZZ=ON \
	  -DRRTBENCH_BUILD_TESTS=OFF -DRRTBENCH_BUILD_BENCH=OFF -DRRTBENCH_OMPL=OFF >/dev/null
	@cmake --build $(FUZZ_BUILD) -j $(JOBS) --target $(FUZZ_TARGETS)
fuzz: fuzz-build
	@bash scripts/fuzz.sh $(FUZZ_BUILD) $(FUZZ_S) $(FUZZ_TARGETS)
