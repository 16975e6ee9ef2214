#pragma once
// How many random instances the analytic sub-solvers' tests draw. Under AddressSanitizer
// (scripts/sanitize.sh) a sub-solver and its dense reference scan run 10 to 15 times slower than
// in Release, so these tests draw the first quarter of the same random sequence there: the
// sanitizers look for memory errors and undefined behaviour along the same code paths. The
// Release suite (the README's test command) draws and asserts every instance.

#include <algorithm>

namespace rrsim::analytic::testing {

#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kUnderAddressSanitizer = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr bool kUnderAddressSanitizer = true;
#else
inline constexpr bool kUnderAddressSanitizer = false;
#endif
#else
inline constexpr bool kUnderAddressSanitizer = false;
#endif

/// `n` in a normal build; a quarter of it (at least 1) under AddressSanitizer.
constexpr int instance_count(int n) { return kUnderAddressSanitizer ? std::max(1, n / 4) : n; }

}  // namespace rrsim::analytic::testing
