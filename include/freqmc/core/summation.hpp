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

class CompensatedSum {
 public:
  constexpr CompensatedSum() noexcept = default;
  explicit constexpr CompensatedSum(double value) noexcept : sum_(value) {}

  void add(double x) noexcept {
    const double t = sum_ + x;
    // The rounding error of sum_ + x, exactly (Fast2Sum on the larger operand).
    correction_ += std::abs(sum_) >= std::abs(x) ? (sum_ - t) + x : (x - t) + sum_;
    sum_ = t;
  }
  void merge(const CompensatedSum& other) noexcept {
    add(other.sum_);
    add(other.correction_);
  }
  CompensatedSum& operator+=(double x) noexcept {
    add(x);
    return *this;
  }
  double value() const noexcept { return sum_ + correction_; }

 private:
  double sum_ = 0.0;
  double correction_ = 0.0;
};

/// Compensated sum of complex numbers (real and imaginary parts apart).
class CompensatedComplexSum {
 public:
  void add(std::complex<double> z) noexcept {
    real_.add(z.real());
    imag_.add(z.imag());
  }
  void merge(const CompensatedComplexSum& other) noexcept {
    real_.merge(other.real_);
    imag_.merge(other.imag_);
  }
  std::complex<double> value() const noexcept { return {real_.value(), imag_.value()}; }

 private:
  CompensatedSum real_, imag_;
};

/// Compensated sum of x[0..n).
inline double compensated_sum(const double* x, std::size_t n) noexcept {
  CompensatedSum s;
  for (std::size_t i = 0; i < n; ++i) s.add(x[i]);
  return s.value();
}

}  // namespace freqmc
