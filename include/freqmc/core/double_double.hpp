// SPDX-License-Identifier: MIT
// freqmc/core/double_double.hpp — double-double arithmetic (T. J. Dekker, "A
// floating-point technique for extending the available precision", Numer. Math. 18,
// 1971): a value hi + lo with |lo| ≤ ulp(hi)/2, what the Gauss–Legendre recurrence needs.
#pragma once

#include <cmath>

namespace freqmc {
namespace detail {

/// A double-double number hi + lo, |lo| ≤ ulp(hi)/2 (T. J. Dekker, Numer. Math. 18,
/// 1971): enough of it for the three-term recurrence below.
struct DoubleDouble {
  double hi = 0.0, lo = 0.0;
};
inline DoubleDouble dd_normalize(double s, double e) noexcept {  // Fast2Sum, |s| ≥ |e|
  const double t = s + e;
  return {t, e - (t - s)};
}
inline DoubleDouble dd_sum(DoubleDouble a, DoubleDouble b) noexcept {
  const double s = a.hi + b.hi, v = s - a.hi;
  const double e = (a.hi - (s - v)) + (b.hi - v);  // TwoSum
  return dd_normalize(s, e + a.lo + b.lo);
}
inline DoubleDouble dd_product(DoubleDouble a, DoubleDouble b) noexcept {
  const double p = a.hi * b.hi;
  return dd_normalize(p, std::fma(a.hi, b.hi, -p) + (a.hi * b.lo + a.lo * b.hi));
}
inline DoubleDouble dd_product(DoubleDouble a, double b) noexcept {
  const double p = a.hi * b;
  return dd_normalize(p, std::fma(a.hi, b, -p) + a.lo * b);
}
inline DoubleDouble dd_quotient(DoubleDouble a, double b) noexcept {
  const double q = a.hi / b;
  const double p = q * b, e = std::fma(q, b, -p);
  return dd_normalize(q, ((a.hi - p) - e + a.lo) / b);
}
inline DoubleDouble dd_from(long double x) noexcept {
  const double hi = static_cast<double>(x);
  return {hi, static_cast<double>(x - hi)};
}
inline long double dd_to_long(DoubleDouble a) noexcept { return static_cast<long double>(a.hi) + a.lo; }

}  // namespace detail
}  // namespace freqmc
