# Shared by scripts/test.sh, scripts/bench.sh and .ci/run (source it; it defines functions only).

HAMILTON_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
HAMILTON_JOBS="${HAMILTON_JOBS:-$(nproc 2>/dev/null || echo 2)}"

# ccache, when installed, shares objects between build folders of the same tree and between
# clones: paths under the source root are hashed relative to it.
if command -v ccache >/dev/null 2>&1; then
  export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$HAMILTON_ROOT}"
  export CCACHE_NOHASHDIR="${CCACHE_NOHASHDIR:-1}"
  # The tests' precompiled header (tests/CMakeLists.txt): ccache caches its users only with
  # these (the header's text is hashed all the same; none of hamilton's code reads __TIME__).
  export CCACHE_SLOPPINESS="${CCACHE_SLOPPINESS:-pch_defines,time_macros,include_file_mtime,include_file_ctime}"
fi

# hamilton_configure BUILD_DIR CXX_COMPILER [cmake args...]
# Configures BUILD_DIR, a new one with the generator HAMILTON_GENERATOR if set (CMake's default
# otherwise). An existing build folder keeps its generator; one configured for another compiler
# is reconfigured from scratch.
hamilton_configure() {
  local build_dir="$1" cxx="$2"
  shift 2
  local args=()
  local cxx_path
  cxx_path="$(command -v "$cxx")" || { echo "hamilton: compiler $cxx not found" >&2; return 1; }
  if [[ -f "$build_dir/CMakeCache.txt" ]]; then
    local cached
    cached="$(sed -n 's/^CMAKE_CXX_COMPILER:[A-Z]*=//p' "$build_dir/CMakeCache.txt")"
    if [[ -z "$cached" || "$(readlink -f "$cached")" != "$(readlink -f "$cxx_path")" ]]; then
      rm -rf "$build_dir/CMakeCache.txt" "$build_dir/CMakeFiles"
    else
      cxx_path="$cached"  # same compiler under another name: keep the cache as it is
    fi
  fi
  if [[ ! -f "$build_dir/CMakeCache.txt" && -n "${HAMILTON_GENERATOR:-}" ]]; then
    args+=(-G "$HAMILTON_GENERATOR")
  fi
  # Every compile through scripts/timed-compile.sh, which records its CPU seconds for
  # scripts/build-cost.sh; then through ccache when installed.
  local log="$build_dir/compile-cost.tsv"
  [[ "$log" == /* ]] || log="$PWD/$log"
  local launcher="$HAMILTON_ROOT/scripts/timed-compile.sh;--log;$log"
  if command -v ccache >/dev/null 2>&1; then launcher+=";ccache"; fi
  args+=("-DCMAKE_CXX_COMPILER_LAUNCHER=$launcher")
  cmake -S "$HAMILTON_ROOT" -B "$build_dir" "${args[@]}" -DCMAKE_CXX_COMPILER="$cxx_path" "$@"
}

# hamilton_cpu_seconds: sets HAMILTON_CPU to the CPU seconds (user + system) of this shell's
# finished children so far. `times` must run in the calling shell, not in a $(...) subshell.
hamilton_cpu_seconds() {
  local f
  f="$(mktemp)"
  times >"$f"  # second line, the children: "XmY.YYYs XmY.YYYs"
  HAMILTON_CPU="$(awk 'NR == 2 { n = 0; for (i = 1; i <= 2; i++) { split($i, a, /[ms]/); n += a[1] * 60 + a[2] } printf "%d", n }' "$f")"
  rm -f "$f"
}
