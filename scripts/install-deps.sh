#!/usr/bin/env bash
# Installs, with apt-get, the Debian packages rrtbench needs that are missing. Idempotent and
# silent when everything is there; uses sudo only when not root.
#   --with-ompl  also OMPL 1.5 for rrtbench-ompl (the side-by-side comparison), with the Boost
#                libraries its CMake config links by path without depending on them, and
#                ompl-demos (ompl_benchmark_statistics, which reads rrtbench's benchmark logs).
#   --with-fuzz  also clang 14 and its libFuzzer runtime (libclang_rt.fuzzer-x86_64.a, shipped by
#                libclang-rt-14-dev) for `make fuzz` (tests/fuzz/).
#   --with-slurm also Slurm 22.05 (slurmctld, slurmd, the client commands) and munge, for
#                `make slurm-test` (scripts/slurm/cluster_test.sh), which runs its own throwaway
#                cluster; installing them starts no daemon this project uses.
set -euo pipefail

with_ompl=0
with_fuzz=0
with_slurm=0
for arg in "$@"; do
  case "$arg" in
    --with-ompl) with_ompl=1 ;;
    --with-fuzz) with_fuzz=1 ;;
    --with-slurm) with_slurm=1 ;;
    *) echo "install-deps: unknown option $arg (known: --with-ompl, --with-fuzz, --with-slurm)" >&2; exit 2 ;;
  esac
done

packages=(cmake make g++ libbox2d-dev libeigen3-dev nlohmann-json3-dev libgtest-dev libbenchmark-dev)
# Student-t and normal quantiles (core/stats.cpp; header-only).
packages+=(libboost-math-dev)
# scripts/render_scenario.py (make pictures) runs on Debian's /usr/bin/python3.
packages+=(python3-matplotlib python3-numpy)
# The learned densities' oracle tests fit the same data with scikit-learn; scripts/sensitivity.py
# takes its t quantiles from SciPy.
packages+=(python3-sklearn python3-scipy)
# `make reproduce` prints the comparison table aligned with column(1).
packages+=(bsdextrautils)
# The tests fake a filesystem without flock(2) (Lustre, some NFS) with strace's error injection.
packages+=(strace)
if [[ $with_ompl -eq 1 ]]; then
  packages+=(libompl-dev libboost-serialization-dev libboost-filesystem-dev libboost-system-dev)
  # ompl_benchmark_statistics, which the ompl_export test feeds rrtbench's benchmark logs.
  packages+=(ompl-demos)
fi
if [[ $with_fuzz -eq 1 ]]; then
  packages+=(clang-14 libclang-rt-14-dev)
fi
if [[ $with_slurm -eq 1 ]]; then
  packages+=(slurmctld slurmd slurm-client munge)
fi

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$p")
done
[[ ${#missing[@]} -eq 0 ]] && exit 0

sudo=()
if [[ $(id -u) -ne 0 ]]; then
  command -v sudo >/dev/null || { echo "install-deps: need root or sudo to install: ${missing[*]}" >&2; exit 1; }
  sudo=(sudo)
fi
echo "install-deps: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
"${sudo[@]}" apt-get update -qq
"${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
