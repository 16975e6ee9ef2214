#pragma once
// Counts operator new calls so that a test can show a computation makes none: the global
// operator new (plain and nothrow) is replaced by one that counts and forwards to malloc, and
// every delete frees. Include it in exactly one source file of a test binary.

#include <atomic>
#include <cstdlib>
#include <new>

namespace rrsim::test {
inline std::atomic<long> allocation_count{0};
}  // namespace rrsim::test

[[gnu::noinline]] void* operator new(std::size_t size) {
  ++rrsim::test::allocation_count;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
[[gnu::noinline]] void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  ++rrsim::test::allocation_count;
  return std::malloc(size == 0 ? 1 : size);
}
[[gnu::noinline]] void operator delete(void* p) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, std::size_t) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
