// SPDX-License-Identifier: MIT
// freqmc/integrands/separable.hpp — products of 1-D integrands, f(x) = Π_j f_j(x_j):
//   I = Π_j I_j,   f̂(k) = Π_j f̂_j(k_j),
//   Σ_{‖k‖∞>K} |f̂(k)| = Π_j (B_j + T_j) − Π_j B_j,  B_j = Σ_{|n|≤K} |f̂_j(n)|, T_j the tail of f_j,
// which is finite only when every factor has a finite tail. Each capability exists
// exactly when every factor has it (a step factor removes the tail bound).
#pragma once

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

template <class... Factors>
class Separable {
  static_assert(sizeof...(Factors) >= 1, "freqmc: a separable integrand needs at least one factor");
  static_assert(((Factors::dimension == 1) && ...), "freqmc: the factors of a separable integrand are 1-D integrands");

 public:
  static constexpr int dimension = static_cast<int>(sizeof...(Factors));

  explicit Separable(Factors... factors) : factors_(std::move(factors)...) {}

  double operator()(const Point<dimension>& x) const {
    return apply([&](const auto& f, int j) { return f(Point<1>(x[j])); }, 1.0);
  }

  template <bool B = (has_integral_v<Factors> && ...), std::enable_if_t<B, int> = 0>
  double integral() const {
    return apply([](const auto& f, int) { return static_cast<double>(f.integral()); }, 1.0);
  }

  template <bool B = (has_fourier_coefficients_v<Factors> && ...), std::enable_if_t<B, int> = 0>
  std::complex<double> coefficient(const Frequency<dimension>& k) const {
    return apply([&](const auto& f, int j) { return std::complex<double>(f.coefficient(Frequency<1>{k[j]})); },
                 std::complex<double>(1.0, 0.0));
  }

  template <bool B = (has_tail_bound_v<Factors> && ...) && (has_fourier_coefficients_v<Factors> && ...),
            std::enable_if_t<B, int> = 0>
  double tail_bound(std::int64_t K) const {
    double inner[dimension], outer[dimension];
    std::size_t j = 0;
    std::apply(
        [&](const auto&... f) {
          ((inner[j] = inner_l1(f, K), outer[j] = f.tail_bound(K), ++j), ...);
        },
        factors_);
    // Each inner sum adds 2K + 1 moduli; the expansion has 2^Dim products of Dim factors.
    return detail::rounded_up(detail::box_complement_bound<dimension>(inner, outer),
                              2.0 * static_cast<double>(K) + 2.0 + (1u << dimension) + dimension);
  }

  template <bool B = (has_squared_norm_v<Factors> && ...), std::enable_if_t<B, int> = 0>
  double squared_norm() const {
    return apply([](const auto& f, int) { return static_cast<double>(f.squared_norm()); }, 1.0);
  }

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
  static double inner_l1(const F& f, std::int64_t K) {
    double s = 0.0;
    for (std::int64_t n = -K; n <= K; ++n) s += std::abs(std::complex<double>(f.coefficient(Frequency<1>{n})));
    return s;
  }

  std::tuple<Factors...> factors_;
};

template <class... Factors>
Separable<Factors...> separable(Factors... factors) {
  return Separable<Factors...>(std::move(factors)...);
}

}  // namespace integrands
}  // namespace freqmc
