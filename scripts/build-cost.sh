#!/usr/bin/env bash
# What a build's translation units cost, slowest first.
#   bash scripts/build-cost.sh [BUILD_DIR] [--top N] [--warn-test-seconds W] [--max-test-seconds S]
# BUILD_DIR (default build/) is a build folder configured by scripts/lib.sh (scripts/test.sh,
# .ci/run), whose compiler launcher scripts/timed-compile.sh records the CPU seconds (user +
# system) of every compile in BUILD_DIR/compile-cost.tsv. Without that file, the Ninja log's wall seconds
# are printed instead (on a busy machine they include waiting). With --warn-test-seconds W, lists
# the test units (tests/...) over W; with --max-test-seconds S, exits 1 when one is over S.
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"

dir="$HAMILTON_ROOT/build"
top=0
max=""
warn=""
while [[ $# -gt 0 ]]; do
  case "$1" in
    --top) top="$2"; shift 2 ;;
    --max-test-seconds) max="$2"; shift 2 ;;
    --warn-test-seconds) warn="$2"; shift 2 ;;
    -h | --help) sed -n '2,10p' "$0"; exit 0 ;;
    *) dir="$1"; shift ;;
  esac
done

table="$(mktemp)"
trap 'rm -f "$table"' EXIT
if [[ -s "$dir/compile-cost.tsv" ]]; then
  unit="CPU s"
  # The last record of each output (a rebuilt unit replaces its earlier cost), relative to the build folder.
  root="$(cd "$dir" && pwd -P)/"
  awk -F'\t' -v root="$root" '{ o = $3; if (index(o, root) == 1) o = substr(o, length(root) + 1); cost[o] = $1 }
    END { for (o in cost) printf "%.1f\t%s\n", cost[o], o }' "$dir/compile-cost.tsv" >"$table"
elif [[ -s "$dir/.ninja_log" ]]; then
  unit="wall s"
  awk -F'\t' 'NR > 1 && $4 ~ /\.o$|\.gch$/ { cost[$4] = ($2 - $1) / 1000 } END { for (o in cost) printf "%.1f\t%s\n", cost[o], o }' \
    "$dir/.ninja_log" >"$table"
else
  echo "build-cost: no compile-cost.tsv or .ninja_log in $dir (configure it with scripts/lib.sh, or use Ninja)" >&2
  exit 1
fi
sort -t$'\t' -k1,1 -rn -o "$table" "$table"
count="$(wc -l <"$table")"
total="$(awk -F'\t' '{ s += $1 } END { printf "%.0f", s }' "$table")"
tests_total="$(awk -F'\t' '$2 ~ /(^|\/)tests\// { s += $1 } END { printf "%.0f", s }' "$table")"
printf '%8s  %s\n' "$unit" "translation unit"
if [[ "$top" -gt 0 ]]; then head -n "$top" "$table"; else cat "$table"; fi | awk -F'\t' '{ printf "%8.1f  %s\n", $1, $2 }'
printf 'build-cost: %d units, %s %s in all (%s in tests/)\n' "$count" "$total" "$unit" "$tests_total"
test_units_over() {
  awk -F'\t' -v m="$1" '$2 ~ /(^|\/)tests\// && $2 !~ /compile_fail/ && $1 > m' "$table"
}
if [[ -n "$warn" ]]; then
  over="$(test_units_over "$warn")"
  if [[ -n "$over" ]]; then
    echo "build-cost: test units over the $warn $unit target:"
    echo "$over"
  else
    echo "build-cost: every test unit within the $warn $unit target"
  fi
fi
if [[ -n "$max" ]]; then
  over="$(test_units_over "$max")"
  if [[ -n "$over" ]]; then
    echo "build-cost: test units over $max $unit:" >&2
    echo "$over" >&2
    exit 1
  fi
  echo "build-cost: every test unit within $max $unit"
fi
