// SPDX-License-Identifier: MIT
// freqmc/core/summation.hpp — sums whose error does not grow with their length.
//
// CompensatedSum is Neumaier's variant of Kahan summation (A. Neumaier, "Rundungs-
// fehleranalyse einiger Verfahren zur Summation endlicher Summen", ZAMM 54, 1974):
// |computed − exact| ≤ (2u + O(n u²)) Σ|x_i|, u = 2^-53 (Higham, Accuracy and
// Stability of Numerical Algorithms, §4.3), against γ_{n−1} Σ|x_i| ≈ n u Σ|x_i| for
// the plain loop. Accumulators merge, so shards summed apart combine into one sum;
// a fixed merge order gives the same bits for any thread count.
#pragma once

#include <cmath>
#include <complex>
#include <cstddef>

namespace freqmc {
namespace detail {

/// The Neumaier step: the rounding error of t = s + x (t the sum as rounded), exactly,
/// whatever the operands' order (Fast2Sum on the larger operand), for finite s, x and t:
/// what every compensated accumulator of the library adds to its correction.
inline double sum_rounding_error(double s, double x, double t) noexcept {
  return std::abs(s) >= std::abs(x) ? (s - t) + x : (x - t) + s;
}

}  // namespace detail

/// A sum of doubles by Neumaier's compensated summation: the running sum and the sum
/// of its rounding errors, kept apart.
class CompensatedSum {
 public:
  /// The empty sum, 0.
  constexpr CompensatedSum() noexcept = default;
  /// A sum that starts at `value`.
  /// @param value the first term.
  explicit constexpr CompensatedSum(double value) noexcept : sum_(value) {}

  /// Adds a term.
  /// @param x the term.
  void add(double x) noexcept {
    const double t = sum_ + x;
    // The rounding error of sum_ + x, exactly (Fast2Sum on the larger operand). When
    // t overflows or an operand is infinite there is no rounding error to keep (the
    // formula would give ∞ − ∞ = NaN): the sum is then ±∞ or NaN as in plain IEEE
    // arithmetic.
    const double e = detail::sum_rounding_error(sum_, x, t);
    correction_ += std::isfinite(t) ? e : 0.0;
    sum_ = t;
  }
  /// This sum becomes the sum of both: other's running sum, then its correction, added.
  /// @param other another sum.
  void merge(const CompensatedSum& other) noexcept {
    add(other.sum_);
    add(other.correction_);
  }
  /// add(x).
  /// @param x the term.
  /// @return this sum.
  CompensatedSum& operator+=(double x) noexcept {
    add(x);
    return *this;
  }
  /// @return the running sum plus its correction.
  double value() const noexcept { return sum_ + correction_; }

 private:
  double sum_ = 0.0;
  double correction_ = 0.0;
};

/// Compensated sum of complex numbers (real and imaginary parts apart).
class CompensatedComplexSum {
 public:
  /// Adds a term.
  /// @param z the term.
  void add(std::complex<double> z) noexcept {
    real_.add(z.real());
    imag_.add(z.imag());
  }
  /// This sum becomes the sum of both (CompensatedSum::merge on each part).
  /// @param other another sum.
  void merge(const CompensatedComplexSum& other) noexcept {
    real_.merge(other.real_);
    imag_.merge(other.imag_);
  }
  /// @return the sum.
  std::complex<double> value() const noexcept { return {real_.value(), imag_.value()}; }

 private:
  CompensatedSum real_, imag_;
};

namespace detail {

/// Inflates a non-negative bound computed from non-negative terms with at most
/// `operations` roundings (each within a factor 1 ± u, u = 2^-53, libm's exp, erfc and
/// hypot within 2u) so that it stays an upper bound: (1 + 2u)^n ≤ 1 + 4nu for nu ≤ 1/4.
/// The absolute 2^-1000 covers underflow.
inline double rounded_up(double bound, double operations) noexcept {
  return bound * (1.0 + 4.0 * (operations + 8.0) * 0x1.0p-53) + 0x1.0p-1000;
}

}  // namespace detail

/// Compensated sum of x[0..n).
/// @param x n doubles (may be null when n = 0).
/// @param n the number of terms.
/// @return Σ_i x_i by CompensatedSum.
inline double compensated_sum(const double* x, std::size_t n) noexcept {
  CompensatedSum s;
  for (std::size_t i = 0; i < n; ++i) s.add(x[i]);
  return s.value();
}

}  // namespace freqmc
