#!/usr/bin/env bash
# Cross-compiles hamilton's algebra tests for aarch64 (Debian's g++-aarch64-linux-gnu) and runs
# them under qemu-user (qemu-aarch64-static), twice: with the NEON fast path for float
# (HAMILTON_SIMD_FLOAT, on by default on ARM64) and with it off (-DHAMILTON_NO_SIMD). Static
# binaries, so qemu needs no aarch64 sysroot. GoogleTest is built from Debian's sources in
# /usr/src/googletest. long double is IEEE quad in software on aarch64 (slow under qemu): its
# typed cases are filtered out, and the property tests draw 5000 random cases instead of 10⁵
# (HAMILTON_TEST_RANDOM_CASES); the references they compare against are still long double.
#   bash scripts/cross-aarch64.sh [BUILD_DIR]        (default build-aarch64/)
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"

out="${1:-$HAMILTON_ROOT/build-aarch64}"
cxx=aarch64-linux-gnu-g++
qemu=qemu-aarch64-static
for tool in "$cxx" "$qemu"; do
  command -v "$tool" >/dev/null || { echo "cross-aarch64: $tool not found (apt-get install g++-aarch64-linux-gnu qemu-user-static)" >&2; exit 1; }
done
launcher=()
if command -v ccache >/dev/null 2>&1; then launcher=(ccache); fi

# The tests that exercise the float fast paths (product, conjugate, inverse, normalisation,
# division) and the views and conversions built on them.
tests=(test_algebra test_map test_interop test_constexpr)
flags=(-std=c++17 -O2 -DNDEBUG -DHAMILTON_TEST_RANDOM_CASES=5000 -I"$HAMILTON_ROOT/include" -I"$HAMILTON_ROOT/tests" -I"$HAMILTON_ROOT/tests/support" -isystem /usr/include/eigen3
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wsign-conversion -Wdouble-promotion -Wundef -Werror
  -Wno-psabi)  # GCC notes that the aarch64 ABI of passing these structs changed in GCC 10.1: no issue here
gtest=/usr/src/googletest/googletest
mkdir -p "$out"

if [[ ! -f "$out/libgtest.a" ]]; then
  echo "cross-aarch64: building GoogleTest for aarch64"
  "${launcher[@]}" "$cxx" -std=c++17 -O2 -isystem "$gtest/include" -I"$gtest" -c "$gtest/src/gtest-all.cc" -o "$out/gtest-all.o"
  "${launcher[@]}" "$cxx" -std=c++17 -O2 -isystem "$gtest/include" -I"$gtest" -c "$gtest/src/gtest_main.cc" -o "$out/gtest_main.o"
  aarch64-linux-gnu-ar rcs "$out/libgtest.a" "$out/gtest-all.o" "$out/gtest_main.o"
fi

# The tests' shared registration (tests/support/light_test_registration.cpp), compiled once.
support="$out/light_test_registration.o"
"${launcher[@]}" "$cxx" "${flags[@]}" -isystem "$gtest/include" -c "$HAMILTON_ROOT/tests/support/light_test_registration.cpp" -o "$support"

# The NEON path must really be compiled in the default variant and out in the other.
probe='#include "hamilton/quaternion.hpp"
#if !defined(HAMILTON_SIMD_FLOAT)
#error no SIMD
#endif
int main() {}'
if ! "$cxx" "${flags[@]}" -x c++ - -fsyntax-only <<<"$probe"; then
  echo "cross-aarch64: HAMILTON_SIMD_FLOAT is not defined for aarch64" >&2
  exit 1
fi
if "$cxx" "${flags[@]}" -DHAMILTON_NO_SIMD -x c++ - -fsyntax-only <<<"$probe" 2>/dev/null; then
  echo "cross-aarch64: HAMILTON_NO_SIMD does not turn the SIMD path off" >&2
  exit 1
fi

passed=0
failed=0
for variant in simd no_simd; do
  extra=()
  [[ "$variant" == no_simd ]] && extra=(-DHAMILTON_NO_SIMD)
  for t in "${tests[@]}"; do
    bin="$out/$t-$variant"
    "${launcher[@]}" "$cxx" "${flags[@]}" "${extra[@]}" -isystem "$gtest/include" -c "$HAMILTON_ROOT/tests/$t.cpp" -o "$bin.o"
    # (the static link warns that GoogleTest's unused socket code calls getaddrinfo: kept in a log)
    "$cxx" -static "$bin.o" "$support" "$out/libgtest.a" -pthread -o "$bin" 2>"$bin.link.log" || { cat "$bin.link.log"; exit 1; }
    echo "--- $t ($variant) under $qemu"
    if "$qemu" "$bin" --gtest_filter='-*long_double*:*LongDouble*' --gtest_brief=1 >"$bin.log" 2>&1; then
      passed=$((passed + 1))
      tail -n 3 "$bin.log"
    else
      failed=$((failed + 1))
      cat "$bin.log"
    fi
  done
done
echo "aarch64: $passed passed, $failed failed"
[[ "$failed" -eq 0 ]]
