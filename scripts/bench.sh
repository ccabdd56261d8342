#!/usr/bin/env bash
# hamilton's main job, as the README says: installs missing Debian packages, builds the
# benchmarks (Release, g++) in build-bench/ and runs the attitude-loop benchmark runner
# (benchmarks/attitude_loop).
# Arguments are passed to the program:
#   bash scripts/bench.sh                      # the default run
#   bash scripts/bench.sh --duration 2 --json out.json
# The figures (scripts/figures.sh; matplotlib is installed for them only):
#   bash scripts/bench.sh --plot [DIR] [attitude_loop options]       # the main job's three figures
#   bash scripts/bench.sh --plot-all [DIR] [--quick] [options]       # and the sampling and batch ones
# DIR defaults to build-bench/figures; --quick runs so3_sampling and bench_attitude_batch short.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"

plot=""
figures_dir="$HAMILTON_ROOT/build-bench/figures"
figures_args=()
if [[ "${1:-}" == "--plot" || "${1:-}" == "--plot-all" ]]; then
  plot="$1"
  shift
  if [[ $# -gt 0 && "$1" != -* ]]; then
    figures_dir="$1"
    shift
  fi
  if [[ "$plot" == "--plot-all" ]]; then
    figures_args+=(--all)
    if [[ "${1:-}" == "--quick" ]]; then
      figures_args+=(--quick)
      shift
    fi
  fi
fi

if [[ -n "$plot" ]]; then
  bash "$HAMILTON_ROOT/scripts/install-deps.sh" --plot
else
  bash "$HAMILTON_ROOT/scripts/install-deps.sh"
fi

targets=(attitude_loop)
[[ "$plot" != "--plot-all" ]] || targets+=(so3_sampling bench_attitude_batch)

build_dir="$HAMILTON_ROOT/build-bench"
hamilton_configure "$build_dir" g++ -DCMAKE_BUILD_TYPE=Release \
  -DHAMILTON_BUILD_BENCHMARKS=ON -DBUILD_TESTING=OFF -DHAMILTON_BUILD_EXAMPLES=OFF >&2
# The build's progress goes to stderr, so that stdout is the benchmark's output alone.
cmake --build "$build_dir" -j "$HAMILTON_JOBS" --target "${targets[@]}" >&2
if [[ -n "$plot" ]]; then
  echo "bench.sh: running benchmarks/attitude_loop${*:+ $*} and drawing the figures in $figures_dir" >&2
  exec bash "$HAMILTON_ROOT/scripts/figures.sh" "$build_dir/benchmarks" "$figures_dir" "${figures_args[@]}" -- "$@"
fi
echo "bench.sh: running benchmarks/${targets[0]} $*" >&2
exec "$build_dir/benchmarks/${targets[0]}" "$@"
