#!/usr/bin/env bash
# hamilton's tests, as the README says: installs missing Debian packages, configures a Release
# build with g++ and -Werror in build/, builds it and runs every test with CTest.
#   bash scripts/test.sh
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"

bash "$HAMILTON_ROOT/scripts/install-deps.sh"

build_dir="$HAMILTON_ROOT/build"
hamilton_configure "$build_dir" g++ -DCMAKE_BUILD_TYPE=Release -DHAMILTON_WERROR=ON -DBUILD_TESTING=ON
cmake --build "$build_dir" -j "$HAMILTON_JOBS"
cd "$build_dir"
ctest --output-on-failure -j "$HAMILTON_JOBS"
