// SPDX-License-Identifier: MIT
// freqmc/sequences/cell.hpp — integers from floating point, computed one way only.
//
// GCC contracts a·b + c into one fused multiply-add wherever FMA instructions are
// enabled (-march=native, -mfma: its default is -ffp-contract=fast), and it does so
// per use: where a product feeds only an addition it is fused, where it is also needed
// on its own it is rounded first. An index computed from x·n in two places can then
// differ by one when x·n lies within an ulp of an integer (x = m/n, the library's own
// grids): ⌈fl(x·n) − c⌉ ≠ ⌈x·n − c⌉. So every integer freqmc takes from a product
// comes from one of these functions, the same whether or not the compiler contracts:
//   rounded_product(a, b)   fl(a·b), opaque to contraction (the fast spectrum's taps,
//                           which split x·n = fl(x·n) + e exactly);
//   stratum_of(x, n)        the exact ⌊x·n⌋, decided by the sign of an fma (strata and
//                           grid cells of the pattern generators and samplers);
//   inside_stratum(c, u, n) (c + u)/n rounded into its stratum.
#pragma once

#include <cstddef>
#include <cstdint>

#include "freqmc/sequences/bits.hpp"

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

/// The largest number of cells a stratum function handles: up to 2^52 cells, every
/// stratum [c/n, (c+1)/n) ⊂ [0, 1) holds at least two doubles.
inline constexpr std::size_t kMaxStrata = std::size_t{1} << 52;

/// The exact ⌊x·n⌋ for x ∈ [0, 1) and 1 ≤ n ≤ kMaxStrata, clamped to [0, n). Rounding
/// to nearest is monotone and integers up to 2^53 are doubles, so p = fl(x·n) lies
/// strictly between two integers only if x·n does, and ⌊p⌋ is ⌊x·n⌋ unless p is an
/// integer c above x·n: the sign of the exact x·n − c (fma) settles that case.
inline std::size_t stratum_of(double x, std::size_t n) noexcept {
  const double cells = static_cast<double>(n), p = x * cells;
  auto c = static_cast<std::size_t>(p);
  if (c >= n) c = n - 1;
  if (c > 0 && static_cast<double>(c) >= p && fused_multiply_add(x, cells, -static_cast<double>(c)) < 0.0) --c;
  return c;
}

/// (cell + u)/cells for u ∈ [0, 1), rounded so that cell ≤ x·cells < cell + 1 holds
/// exactly (so stratum_of(x, cells) = cell, and x < 1): plain rounding may leave the
/// stratum (1/3 rounds below 1/3; cell + u may round up to cell + 1). As in stratum_of,
/// fl(x·cells) strictly inside (cell, cell + 1) proves it; otherwise fma signs decide.
/// cells ≤ kMaxStrata.
inline double inside_stratum(std::size_t cell, double u, std::size_t cells) noexcept {
  const double c = static_cast<double>(cell), n = static_cast<double>(cells);
  double x = (c + u) / n;
  const double p = x * n;
  if (p > c && p < c + 1.0) return x;
  while (fused_multiply_add(x, n, -(c + 1.0)) >= 0.0) x = next_after(x, 0.0);
  while (fused_multiply_add(x, n, -c) < 0.0) x = next_after(x, 1.0);
  return x;
}

}  // namespace detail
}  // namespace freqmc
