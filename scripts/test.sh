#!/usr/bin/env bash
# hamilton's tests, as the README says: installs missing Debian packages, configures a Release
# build with g++ and -Werror in build/, builds it and runs every test with CTest. Prints what the
# build and the run cost ("test.sh: build ... CPU s ..., ctest ... s wall") and the five costliest
# translation units (scripts/build-cost.sh prints them all).
#   bash scripts/test.sh
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"

bash "$HAMILTON_ROOT/scripts/install-deps.sh"

build_dir="$HAMILTON_ROOT/build"
# The header check (every public header compiled alone) is CI's own stage, for both compilers
# and standards; here it would only repeat one of its four builds.
hamilton_configure "$build_dir" g++ -DCMAKE_BUILD_TYPE=Release -DHAMILTON_WERROR=ON -DBUILD_TESTING=ON \
  -DHAMILTON_HEADER_CHECK=OFF
rm -f "$build_dir/compile-cost.tsv"
build_start=$SECONDS
hamilton_cpu_seconds
build_cpu_start=$HAMILTON_CPU
cmake --build "$build_dir" -j "$HAMILTON_JOBS"
hamilton_cpu_seconds
build_cpu=$((HAMILTON_CPU - build_cpu_start))
build_wall=$((SECONDS - build_start))
bash "$HAMILTON_ROOT/scripts/build-cost.sh" "$build_dir" --top 5 || true
cd "$build_dir"
ctest_start=$SECONDS
ctest_rc=0
ctest --output-on-failure -j "$HAMILTON_JOBS" || ctest_rc=$?
printf 'test.sh: build %d s wall, %d CPU s (user + system, %d jobs); ctest %d s wall\n' \
  "$build_wall" "$build_cpu" "$HAMILTON_JOBS" $((SECONDS - ctest_start))
exit "$ctest_rc"
