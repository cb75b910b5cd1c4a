// SPDX-License-Identifier: MIT
// freqmc/integrands/separable.hpp — products of 1-D integrands, f(x) = Π_j f_j(x_j):
//   I = Π_j I_j,   f̂(k) = Π_j f̂_j(k_j),
//   Σ_{‖k‖∞>K} |f̂(k)| = Π_j (B_j + T_j) − Π_j B_j,  B_j = Σ_{|n|≤K} |f̂_j(n)|, T_j the tail of f_j,
// which is finite only when every factor has a finite tail. Each capability exists
// exactly when every factor has it (a step factor removes the tail bound).
#pragma once

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstddef>
#include <cstdint>
#include <tuple>
#include <utility>

#include "freqmc/core/concepts.hpp"
#include "freqmc/core/frequency.hpp"
#include "freqmc/core/pattern.hpp"
#include "freqmc/integrands/detail.hpp"

namespace freqmc {
namespace integrands {

/// The product f(x) = Π_j f_j(x_j) of 1-D integrands: I = Π_j I_j, f̂(k) = Π_j f̂_j(k_j);
/// each capability exists when every factor has it.
/// @tparam Factors the 1-D integrands f_0 … f_{Dim−1}.
template <class... Factors>
class Separable {
  static_assert(sizeof...(Factors) >= 1, "freqmc: a separable integrand needs at least one factor");
  static_assert(((Factors::dimension == 1) && ...), "freqmc: the factors of a separable integrand are 1-D integrands");

 public:
  /// The dimension, the number of factors.
  static constexpr int dimension = static_cast<int>(sizeof...(Factors));

  /// Refuses factors whose product integral or ∫f² overflows a double (the values and
  /// coefficients are then products beyond the double range too).
  /// @param factors f_0 … f_{Dim−1}.
  /// @pre Π_j I_j finite when every factor has an integral, and Π_j ∫f_j² finite when
  ///      every factor has a squared norm (throws freqmc::invalid_argument).
  explicit Separable(Factors... factors) : factors_(std::move(factors)...) {
    if constexpr ((has_integral_v<Factors> && ...)) {
      const double I = integral();
      if (!std::isfinite(I)) detail::fail("the product of a separable integrand's factor integrals is ", I, ": it overflows a double");
    }
    if constexpr ((has_squared_norm_v<Factors> && ...)) {
      const double n2 = squared_norm();
      if (!std::isfinite(n2)) detail::fail("the product of a separable integrand's factor norms ∫f_j² is ", n2, ": it overflows a double");
    }
  }

  /// @param x the point.
  /// @return Π_j f_j(x_j).
  double operator()(const Point<dimension>& x) const {
    return apply([&](const auto& f, int j) { return f(Point<1>(x[j])); }, 1.0);
  }

  /// When every factor has an integral.
  /// @return I = Π_j I_j.
  template <bool B = (has_integral_v<Factors> && ...), std::enable_if_t<B, int> = 0>
  double integral() const {
    return apply([](const auto& f, int) { return static_cast<double>(f.integral()); }, 1.0);
  }

  /// When every factor has Fourier coefficients.
  /// @param k the frequency.
  /// @pre each factor's preconditions on k_j (they throw).
  /// @return f̂(k) = Π_j f̂_j(k_j).
  template <bool B = (has_fourier_coefficients_v<Factors> && ...), std::enable_if_t<B, int> = 0>
  std::complex<double> coefficient(const Frequency<dimension>& k) const {
    return apply(
        [&](const auto& f, int j) {
          return std::complex<double>(f.coefficient(Frequency<1>{k[static_cast<std::size_t>(j)]}));
        },
        std::complex<double>(1.0, 0.0));
  }

  /// ≥ Σ_{‖k‖∞>K} |f̂(k)| for K ≥ 0, from each factor's tail bound (refused when a factor's
  /// is not a non-negative number). The inner sums B_j run over |n| ≤ min(K, 2^16) and,
  /// beyond, are bounded by the factor's tail there (an upper bound of B_j keeps the
  /// expansion an upper bound: it increases with each B_j).
  /// @param K the band.
  /// @pre K ≥ 0, and every factor's tail bound a number ≥ 0 (throws freqmc::invalid_argument).
  /// @return Π_j (B_j + T_j) − Π_j B_j rounded up, B_j = Σ_{|n|≤K} |f̂_j(n)|, T_j ≥ factor
  ///         j's tail; +∞ where that is NaN.
  template <bool B = (has_tail_bound_v<Factors> && ...) && (has_fourier_coefficients_v<Factors> && ...),
            std::enable_if_t<B, int> = 0>
  double tail_bound(std::int64_t K) const {
    detail::check_tail_band(K, "separable integrand");
    constexpr std::int64_t kSummed = std::int64_t{1} << 16;
    const std::int64_t summed = std::min(K, kSummed);
    double inner[std::size_t{dimension}], outer[std::size_t{dimension}];
    std::size_t j = 0;
    std::apply(
        [&](const auto&... f) {
          ((inner[j] = inner_l1(f, summed), outer[j] = factor_tail(f, K, j),
            inner[j] += K > summed ? factor_tail(f, summed, j) : 0.0, ++j),
           ...);
        },
        factors_);
    // Each inner sum adds 2 min(K, 2^16) + 2 moduli; the expansion has 2^Dim products of Dim factors.
    const double bound = detail::rounded_up(detail::box_complement_bound<dimension>(inner, outer),
                                            2.0 * static_cast<double>(summed) + 3.0 + (1u << dimension) + dimension);
    return std::isnan(bound) ? HUGE_VAL : bound;  // 0·∞ from a zero factor beside an infinite tail
  }

  /// When every factor has a squared norm.
  /// @return ∫ f² = Π_j ∫ f_j².
  template <bool B = (has_squared_norm_v<Factors> && ...), std::enable_if_t<B, int> = 0>
  double squared_norm() const {
    return apply([](const auto& f, int) { return static_cast<double>(f.squared_norm()); }, 1.0);
  }

  /// @return the factors.
  const std::tuple<Factors...>& factors() const noexcept { return factors_; }

 private:
  // Product over factors of op(factor, axis).
  template <class Op, class T>
  T apply(Op&& op, T init) const {
    int j = 0;
    std::apply([&](const auto&... f) { ((init *= op(f, j++)), ...); }, factors_);
    return init;
  }
  template <class F>
  static double factor_tail(const F& f, std::int64_t K, std::size_t axis) {
    const double t = static_cast<double>(f.tail_bound(K));
    if (!(t >= 0.0))
      detail::fail("factor ", axis, " of a separable integrand gives tail bound ", t, " at K = ", K,
                   ": a tail bound must be a non-negative number");
    return t;
  }
  template <class F>
  static double inner_l1(const F& f, std::int64_t K) {
    double s = 0.0;
    for (std::int64_t n = -K; n <= K; ++n) s += std::abs(std::complex<double>(f.coefficient(Frequency<1>{n})));
    return s;
  }

  std::tuple<Factors...> factors_;
};

/// The product of 1-D integrands.
/// @param factors f_0 … f_{Dim−1}.
/// @pre as Separable's constructor (throws freqmc::invalid_argument).
/// @return Separable<Factors...>(factors...).
template <class... Factors>
Separable<Factors...> separable(Factors... factors) {
  return Separable<Factors...>(std::move(factors)...);
}

}  // namespace integrands
}  // namespace freqmc
