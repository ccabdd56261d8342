#!/usr/bin/env bash
# A compiler launcher that records what each compile cost:
#   CMAKE_CXX_COMPILER_LAUNCHER="scripts/timed-compile.sh;--log;<build>/compile-cost.tsv;ccache"
# (scripts/lib.sh sets it). It runs the command that follows the log file and appends one line,
# "<user+system CPU s>\t<wall s>\t<output file, absolute>", to the log.
# scripts/build-cost.sh prints the table, slowest first.
log="$(pwd -P)/compile-cost.tsv"
if [[ "${1:-}" == "--log" ]]; then
  log="$2"
  shift 2
fi
start=$(date +%s.%N)
"$@"
rc=$?
end=$(date +%s.%N)
out=""
prev=""
for arg in "$@"; do
  if [[ "$prev" == "-o" ]]; then out="$arg"; fi
  prev="$arg"
done
[[ -z "$out" || "$out" == /* ]] || out="$(pwd -P)/$out"
# `times` (in this shell, not a subshell): its second line holds the children's user and system
# time, as "XmY.YYYs XmY.YYYs".
times_file="$(mktemp)"
times >"$times_file"
cpu="$(awk 'NR == 2 { s = 0; for (i = 1; i <= 2; i++) { split($i, a, /[ms]/); s += a[1] * 60 + a[2] } printf "%.2f", s }' "$times_file")"
rm -f "$times_file"
wall="$(awk -v a="$start" -v b="$end" 'BEGIN { printf "%.2f", b - a }')"
printf '%s\t%s\t%s\n' "$cpu" "$wall" "${out:-?}" >>"$log"
exit "$rc"
