#!/usr/bin/env bash
# Installs the Debian packages hamilton's build, tests, benchmarks and CI need (Debian 12).
# Idempotent and quiet: a package that is already installed is not touched, `apt-get update`
# runs only when something is missing and the package lists cannot provide it.
# Runs apt-get as root, or through sudo otherwise.
#
#   bash scripts/install-deps.sh                   # the required packages
#   bash scripts/install-deps.sh --ci              # and those of the CI stages (.ci/run)
#   bash scripts/install-deps.sh --plot            # and Debian's matplotlib, for the figures only
#   bash scripts/install-deps.sh --optional ccache # also try these; never fails because of them
set -euo pipefail

required=(
  g++ clang cmake make ninja-build pkg-config
  libeigen3-dev libgtest-dev libbenchmark-dev
  libceres-dev  # ceres/jet.h for the autodiff tests; the library for the Ceres manifold's solves
  colcon python3-colcon-cmake python3-colcon-ros python3-colcon-test-result
  python3-colcon-package-selection python3-colcon-package-information python3-colcon-recursive-crawl python3-colcon-parallel-executor
  python3-colcon-output python3-colcon-bash python3-colcon-defaults
)
# What only the CI stages need beyond the build and the tests: GLM for the peer benchmark,
# Doxygen for the API reference, the aarch64 cross compiler and qemu-user for the NEON stage,
# clang's runtime (libFuzzer, the sanitizers) for the fuzz stage.
ci_only=(libglm-dev doxygen g++-aarch64-linux-gnu qemu-user-static libclang-rt-14-dev)
# What only the figures need (scripts/plot_runner.py, run by /usr/bin/python3): nothing else
# depends on matplotlib.
plot_only=(python3-matplotlib)
optional=()
plot=0
while [[ "${1:-}" == "--ci" || "${1:-}" == "--plot" ]]; do
  case "$1" in
    --ci) required+=("${ci_only[@]}") ;;
    --plot) required+=("${plot_only[@]}") plot=1 ;;
  esac
  shift
done
if [[ "${1:-}" == "--optional" ]]; then
  shift
  optional=("$@")
fi

log() { echo "install-deps: $*" >&2; }

installed() { [[ "$(dpkg-query -W -f='${Status}' "$1" 2>/dev/null)" == "install ok installed" ]]; }

missing_of() {
  local p
  for p in "$@"; do installed "$p" || echo "$p"; done
}

if ! command -v dpkg-query >/dev/null 2>&1 || ! command -v apt-get >/dev/null 2>&1; then
  log "this script needs Debian's apt-get (Debian 12 or a derivative); install the packages by hand: ${required[*]}"
  exit 1
fi

sudo_cmd=()
if [[ "$(id -u)" -ne 0 ]]; then
  if command -v sudo >/dev/null 2>&1; then
    sudo_cmd=(sudo)
  fi
fi

apt_lists_empty() { ! compgen -G '/var/lib/apt/lists/*_Packages*' >/dev/null; }

# True when apt knows an installable candidate for every package given.
have_candidates() {
  local p
  for p in "$@"; do
    # (captured first: `apt-cache | grep -q` can fail with SIGPIPE under pipefail)
    [[ "$(apt-cache policy "$p" 2>/dev/null)" =~ Candidate:\ [^\(] ]] || return 1
  done
}

# quietly CMD...: runs CMD with its output kept back, and shown only if it fails.
quietly() {
  local out rc=0
  out="$(mktemp)"
  "$@" >"$out" 2>&1 || rc=$?
  if [[ $rc -ne 0 ]]; then cat "$out" >&2; fi
  rm -f "$out"
  return $rc
}

updated=0
apt_update() {
  if [[ "$updated" -eq 0 ]]; then
    log "apt-get update"
    quietly "${sudo_cmd[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update -qq
    updated=1
  fi
}

apt_install() {
  quietly "${sudo_cmd[@]}" env DEBIAN_FRONTEND=noninteractive \
    apt-get -o DPkg::Lock::Timeout=600 install -y -qq --no-install-recommends "$@"
}

need_root_or_sudo() {
  if [[ "$(id -u)" -ne 0 && ${#sudo_cmd[@]} -eq 0 ]]; then
    log "missing packages: $*"
    log "not root and no sudo: install them as root with: apt-get install $*"
    exit 1
  fi
}

# --- Required packages -------------------------------------------------------------------
mapfile -t missing < <(missing_of "${required[@]}")
if [[ ${#missing[@]} -gt 0 ]]; then
  need_root_or_sudo "${missing[@]}"
  if apt_lists_empty || ! have_candidates "${missing[@]}"; then apt_update; fi
  log "installing ${missing[*]}"
  if ! apt_install "${missing[@]}"; then
    # Stale package lists (a mirror moved on): refresh once and retry.
    if [[ "$updated" -eq 0 ]]; then
      apt_update
      apt_install "${missing[@]}"
    else
      log "apt-get install failed"
      exit 1
    fi
  fi
fi

# --- Optional packages: best effort ------------------------------------------------------
if [[ ${#optional[@]} -gt 0 ]]; then
  mapfile -t missing < <(missing_of "${optional[@]}")
  if [[ ${#missing[@]} -gt 0 ]] && [[ "$(id -u)" -eq 0 || ${#sudo_cmd[@]} -gt 0 ]]; then
    if apt_lists_empty || ! have_candidates "${missing[@]}"; then apt_update || true; fi
    if have_candidates "${missing[@]}"; then
      log "installing (optional) ${missing[*]}"
      apt_install "${missing[@]}" || log "optional packages not installed: ${missing[*]}"
    else
      log "optional packages not available: ${missing[*]}"
    fi
  fi
fi

# --- colcon must run with Debian's Python ------------------------------------------------
# /usr/bin/colcon starts /usr/bin/python3, whatever `python3` is first on PATH (pyenv, venv):
# the extensions above live in Debian's dist-packages. Check that colcon and them load.
colcon_bin=/usr/bin/colcon
if [[ ! -x "$colcon_bin" ]]; then
  log "expected $colcon_bin from Debian's colcon package"
  exit 1
fi
if ! /usr/bin/python3 -c 'import colcon_core, colcon_cmake, colcon_ros, colcon_test_result' 2>/dev/null; then
  log "colcon's extensions do not import with /usr/bin/python3"
  exit 1
fi
# The figures are drawn by Debian's Python, whatever python3 is first on PATH (pyenv lacks matplotlib).
if [[ "$plot" -eq 1 ]] && ! /usr/bin/python3 -c 'import matplotlib' 2>/dev/null; then
  log "matplotlib does not import with /usr/bin/python3"
  exit 1
fi
