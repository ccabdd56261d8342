#pragma once
// Counting replacements of every global allocation function (C++17 [new.delete]: plain, array,
// nothrow, sized, aligned), forwarding to malloc/free (so ASan, which intercepts those, still
// works), and allocations_in(f): the allocations made while f() runs. The replacements are
// definitions: include this header in one translation unit of an executable only.
#include <atomic>
#include <cstdlib>
#include <new>

#include <Eigen/Core>

#include "hamilton/quaternion.hpp"

namespace {
std::atomic<long> g_allocations{0};

void* counted_alloc(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(n == 0 ? 1 : n);
}
void* counted_aligned_alloc(std::size_t n, std::align_val_t al) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  std::size_t a = static_cast<std::size_t>(al);
  if (a < sizeof(void*)) a = sizeof(void*);
  void* p = nullptr;
  if (posix_memalign(&p, a, n == 0 ? 1 : n) != 0) return nullptr;
  return p;
}
// Out of line, so that g++ 12 does not pair the inlined free() with operator new
// (-Wmismatched-new-delete): every pointer freed here came from malloc or posix_memalign.
#if defined(__GNUC__)
__attribute__((noinline))
#endif
void counted_free(void* p) noexcept {
  std::free(p);
}
}  // namespace

// What a failed throwing allocation does: std::bad_alloc, or abort when the tests are built
// without exceptions (HAMILTON_TEST_NO_EXCEPTIONS).
[[noreturn]] inline void allocation_failed() {
#if defined(__cpp_exceptions)
  throw std::bad_alloc();
#else
  std::abort();
#endif
}

// Replacements of every global allocation function (C++17 [new.delete]).
void* operator new(std::size_t n) {
  if (void* p = counted_alloc(n)) return p;
  allocation_failed();
}
void* operator new[](std::size_t n) {
  if (void* p = counted_alloc(n)) return p;
  allocation_failed();
}
void* operator new(std::size_t n, const std::nothrow_t&) noexcept { return counted_alloc(n); }
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept { return counted_alloc(n); }
void* operator new(std::size_t n, std::align_val_t al) {
  if (void* p = counted_aligned_alloc(n, al)) return p;
  allocation_failed();
}
void* operator new[](std::size_t n, std::align_val_t al) {
  if (void* p = counted_aligned_alloc(n, al)) return p;
  allocation_failed();
}
void* operator new(std::size_t n, std::align_val_t al, const std::nothrow_t&) noexcept {
  return counted_aligned_alloc(n, al);
}
void* operator new[](std::size_t n, std::align_val_t al, const std::nothrow_t&) noexcept {
  return counted_aligned_alloc(n, al);
}
void operator delete(void* p) noexcept { counted_free(p); }
void operator delete[](void* p) noexcept { counted_free(p); }
void operator delete(void* p, std::size_t) noexcept { counted_free(p); }
void operator delete[](void* p, std::size_t) noexcept { counted_free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { counted_free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { counted_free(p); }
void operator delete(void* p, std::align_val_t) noexcept { counted_free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { counted_free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { counted_free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { counted_free(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept { counted_free(p); }
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept { counted_free(p); }

namespace hamilton::test {

/// Allocations made while f() runs.
template <class F>
long allocations_in(F&& f) {
  const long before = g_allocations.load(std::memory_order_relaxed);
  f();
  return g_allocations.load(std::memory_order_relaxed) - before;
}

/// Keeps a result alive (so the call is not optimised away) and checks it is finite at the end.
template <class T>
struct Sink {
  T sum = T(0);
  template <class D>
  void operator()(const Eigen::MatrixBase<D>& m) {
    sum += m.sum();
  }
  template <class A>
  void operator()(const QuaternionBase<A>& q) {
    sum += q.w() + q.x() + q.y() + q.z();
  }
  void operator()(const T& x) { sum += x; }
};

constexpr int kCases = 300;  // random inputs per function

}  // namespace hamilton::test
