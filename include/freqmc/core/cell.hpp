// SPDX-License-Identifier: MIT
// freqmc/core/cell.hpp — integers from floating point, computed one way only.
//
// GCC contracts a·b + c into one fused multiply-add wherever FMA instructions are
// enabled (-march=native, -mfma: its default is -ffp-contract=fast), and it does so
// per use: where a product feeds only an addition it is fused, where it is also needed
// on its own it is rounded first. An index computed from x·n in two places can then
// differ by one when x·n lies within an ulp of an integer (x = m/n, the library's own
// grids): ⌈fl(x·n) − c⌉ ≠ ⌈x·n − c⌉. Every index freqmc derives from a product goes
// through rounded_product(), whose result the compiler cannot fuse into what follows.
#pragma once

#include <cstdint>

namespace freqmc {
namespace detail {

/// fl(a·b), the product rounded once to a double, never fused into a later addition.
inline double rounded_product(double a, double b) noexcept {
  double p = a * b;
#if defined(__GNUC__) && (defined(__x86_64__) || (defined(__i386__) && defined(__SSE2_MATH__)))
  __asm__("" : "+x"(p));  // an empty statement the compiler must assume changes p
#elif defined(__GNUC__) && defined(__aarch64__)
  __asm__("" : "+w"(p));
#elif defined(__GNUC__)
  __asm__("" : "+m"(p));
#else
  volatile double opaque = p;  // compilers without GNU asm: a store the optimizer keeps
  p = opaque;
#endif
  return p;
}

/// The cell ⌊x·n⌋ of x ∈ [0, 1) on a grid of n ≥ 1 cells, in [0, n) (fl(x·n) < n for
/// x < 1 and n ≤ 2^53; the clamp covers larger n).
inline std::int64_t cell_of(double x, std::int64_t n) noexcept {
  const auto c = static_cast<std::int64_t>(rounded_product(x, static_cast<double>(n)));
  return c < n ? c : n - 1;
}

}  // namespace detail
}  // namespace freqmc
