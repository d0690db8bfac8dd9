#!/usr/bin/env bash
# Runs the libFuzzer targets of tests/fuzz/ (built in BUILD_DIR by `make fuzz`) one after the
# other, SECONDS each, and exits 1 when any of them found something (a crash, a sanitizer report,
# an uncaught exception, an input slower than 10 s or a process past 2 GB), naming the target, its
# log and the file holding the input. Nothing is written into the source tree: each target's
# working corpus is BUILD_DIR/corpus/TARGET (the committed inputs it starts from are read in
# place), its findings go to BUILD_DIR/findings/TARGET/ and its output to BUILD_DIR/logs/TARGET.log.
#   scripts/fuzz.sh BUILD_DIR SECONDS TARGET...
#   scripts/fuzz.sh --check   exit 0 when clang++-14 and libFuzzer's runtime are installed, else
#                             say what is missing and exit 1 (CI skips the fuzz run then)
set -euo pipefail
cd "$(dirname "$0")/.."

if [[ "${1:-}" == "--check" ]]; then
  command -v clang++-14 >/dev/null || { echo "fuzz: clang++-14 is not installed (scripts/install-deps.sh --with-fuzz)"; exit 1; }
  compgen -G "/usr/lib/llvm-14/lib/clang/14*/lib/linux/libclang_rt.fuzzer-x86_64.a" >/dev/null ||
    { echo "fuzz: libFuzzer's runtime (libclang-rt-14-dev) is not installed (scripts/install-deps.sh --with-fuzz)"; exit 1; }
  exit 0
fi
[[ $# -ge 3 ]] || { echo "usage: scripts/fuzz.sh BUILD_DIR SECONDS TARGET... | --check" >&2; exit 2; }
build=$1 seconds=$2
shift 2
[[ "$seconds" =~ ^[1-9][0-9]*$ ]] || { echo "fuzz: FUZZ_S must be a whole number of seconds > 0, not '$seconds'" >&2; exit 2; }

# Seed inputs that are not whole files of the repository, made under BUILD_DIR/seeds/.
seeds=$build/seeds
rm -rf "$seeds"
mkdir -p "$seeds/distribution_fuzz" "$seeds/csv_fuzz" "$seeds/plan_fuzz"
# Merge patches plan_fuzz applies to a committed scenario (tests/fuzz/plan_fuzz.cpp).
for patch in '{"planner": {"step_s": 0.05}}' '{"planner": {"goal_bias": 1.0}}' \
             '{"metric": {"position_weight": 0, "heading_weight": 1}}' '{"world": {"obstacles": []}}' \
             '{"planner": {"goal_tolerance": {"x_m": 2, "y_m": 2}}}' '{"random_queries": {"count": 3}}'; do
  n=$((${n:-0} + 1))
  printf '%s' "$patch" > "$seeds/plan_fuzz/patch$n.json"
done
# The seed distribution (tests/fuzz/distribution_fuzz.cpp), and the same without its run list,
# so that mutations of the parts that are checked are cheaper.
cp tests/fuzz/distribution_seed.json "$seeds/distribution_fuzz/seed.json"
/usr/bin/python3 -c 'import json, sys
d = json.load(open(sys.argv[1])); d["collection"].pop("run_list", None)
json.dump(d, open(sys.argv[2], "w"), separators=(",", ":"))' \
  tests/fuzz/distribution_seed.json "$seeds/distribution_fuzz/seed_short.json" 2>/dev/null || true
# A few lines of runs.csv files: with their header, as a journal (no header), another CSV.
n=0
for f in results/*/runs.csv results/*/*/runs.csv results/*/table.csv; do
  [[ -f "$f" ]] || continue
  n=$((n + 1))
  head -n 4 "$f" > "$seeds/csv_fuzz/head$n.csv"
  sed -n '2,3p' "$f" > "$seeds/csv_fuzz/journal$n.csv"
done

corpora() {  # the committed inputs each target starts from
  case "$1" in
    scenario_fuzz) echo tests/data/bad tests/data/good scenarios ;;
    plan_fuzz) echo "$seeds/plan_fuzz" tests/data/good scenarios tests/data/bad ;;
    distribution_fuzz) echo "$seeds/distribution_fuzz" ;;
    experiment_plan_fuzz) echo scenarios/experiments ;;
    csv_fuzz) echo "$seeds/csv_fuzz" ;;
    *) echo "fuzz: no seed corpus for $1" >&2; return 1 ;;
  esac
}
dictionary() {
  case "$1" in
    csv_fuzz) echo tests/fuzz/csv.dict ;;
    *) echo tests/fuzz/json.dict ;;
  esac
}

# UBSan reports (which abort: -fno-sanitize-recover) with the stack that led to them.
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1}

failed=()
for target in "$@"; do
  exe=$build/tests/fuzz/$target
  [[ -x "$exe" ]] || { echo "fuzz: $exe was not built" >&2; exit 2; }
  corpus=$build/corpus/$target findings=$build/findings/$target log=$build/logs/$target.log
  mkdir -p "$corpus" "$findings" "$(dirname "$log")"
  before=$(ls -A "$findings" | wc -l)
  echo "fuzz: $target for ${seconds} s (log $log)"
  rc=0
  # shellcheck disable=SC2046  # corpora are words
  "$exe" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -dict="$(dictionary "$target")" \
    -artifact_prefix="$findings/" -print_final_stats=1 "$corpus" $(corpora "$target") >"$log" 2>&1 || rc=$?
  # The last status line (#N ... cov: ... ft: ... exec/s: ...) and the executions per second.
  status=$(grep -E '^#[0-9]+' "$log" | tail -n 1 || true)
  rate=$(grep -E '^stat::average_exec_per_sec' "$log" | awk '{print $2}' || true)
  echo "fuzz: $target: ${status:-no status line} (average ${rate:-?} exec/s)"
  if [[ $rc -ne 0 ]]; then
    new=$(ls -At "$findings" | head -n $(( $(ls -A "$findings" | wc -l) - before )) | sed "s|^|$findings/|" | tr '\n' ' ')
    echo "fuzz: FINDING in $target (exit $rc): ${new:-no input file written}" >&2
    grep -E '^(SUMMARY|==[0-9]+==ERROR)|^.*(deadly signal|timeout after|out-of-memory|terminate called)' "$log" | head -n 3 >&2 || true
    echo "fuzz: replay with: $exe ${new%% *}   (full report in $log)" >&2
    failed+=("$target")
  fi
done
if [[ ${#failed[@]} -gt 0 ]]; then
  echo "fuzz: findings in ${failed[*]}" >&2
  exit 1
fi
echo "fuzz: no findings in $* (${seconds} s each)"
