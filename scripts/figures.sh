#!/usr/bin/env bash
# The benchmark figures from built benchmark programs: runs them with --json into OUT_DIR, then
# draws the figures there with scripts/plot_runner.py (Debian's /usr/bin/python3 and its
# matplotlib: `bash scripts/install-deps.sh --plot`). scripts/bench.sh --plot and .ci/run call it.
#
#   bash scripts/figures.sh BIN_DIR OUT_DIR [--all] [--quick] [-- attitude_loop options]
#
# BIN_DIR holds attitude_loop (and, with --all, so3_sampling and bench_attitude_batch), e.g.
# build-bench/benchmarks. Without --all: the main job's three figures (attitude error, compute
# time, paced run); --all adds the covering radius and batch-vs-scalar figures; --quick runs
# those two programs in their short modes. attitude_loop's table goes to stdout, the other
# programs' tables to OUT_DIR/*.txt; the last lines name the figures.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"

usage() { sed -n '2,12s/^# \{0,1\}//p' "${BASH_SOURCE[0]}" >&2; exit 2; }
[[ $# -ge 2 ]] || usage
bin_dir="$1" out_dir="$2"
shift 2
all=0 quick=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    --all) all=1 ;;
    --quick) quick=(--quick) ;;
    --) shift; break ;;
    *) usage ;;
  esac
  shift
done

python=/usr/bin/python3
if ! "$python" -c 'import matplotlib' 2>/dev/null; then
  echo "figures: $python cannot import matplotlib: bash scripts/install-deps.sh --plot" >&2
  exit 1
fi
mkdir -p "$out_dir"
out_dir="$(cd "$out_dir" && pwd)"

"$bin_dir/attitude_loop" "$@" --json "$out_dir/attitude_loop.json"
plot_args=(--loop "$out_dir/attitude_loop.json")
if [[ "$all" -eq 1 ]]; then
  echo "figures: so3_sampling${quick[*]:+ --quick} (table in $out_dir/so3_sampling.txt)" >&2
  "$bin_dir/so3_sampling" "${quick[@]}" --json "$out_dir/so3_sampling.json" >"$out_dir/so3_sampling.txt"
  echo "figures: bench_attitude_batch --sweep${quick[*]:+ --quick} (table in $out_dir/attitude_batch.txt)" >&2
  "$bin_dir/bench_attitude_batch" --sweep "${quick[@]}" --json "$out_dir/attitude_batch.json" >"$out_dir/attitude_batch.txt"
  plot_args+=(--sampling "$out_dir/so3_sampling.json" --batch "$out_dir/attitude_batch.json")
fi
echo
"$python" "$here/plot_runner.py" "$out_dir" "${plot_args[@]}" | sed 's/^plot_runner: wrote /figure: /'
echo "figures: in $out_dir (data: the .json files beside them)"
