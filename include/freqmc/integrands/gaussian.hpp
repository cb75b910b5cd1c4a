// SPDX-License-Identifier: MIT
// freqmc/integrands/gaussian.hpp — the periodized Gaussian, a smooth integrand with
// a closed-form spectrum and a rigorous closed-form tail:
//   f(x) = Σ_{n ∈ Z^Dim} exp(−½ (x − c − n)ᵀ Σ⁻¹ (x − c − n)),
//   I = f̂(0) = (2π)^{Dim/2} √det Σ,   f̂(k) = I · exp(−2π² kᵀΣk) · e^{−2πi k·c}.
// Tail: kᵀΣk ≥ Σ_j a_j k_j² (a_j = Σ_jj when Σ is diagonal, else λ_min(Σ)), so the
// tail is a product-form sum bounded through Σ_{n>K} e^{−b n²} ≤ e^{−b(K+1)²} +
// ∫_{K+1}^∞ e^{−b t²} dt, the integral being √π erfc(√b (K+1))/(2√b), b = 2π² a_j.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdint>

#include "freqmc/core/error.hpp"
#include "freqmc/core/frequency.hpp"
#include "freqmc/core/pattern.hpp"
#include "freqmc/integrands/detail.hpp"

namespace freqmc {
namespace integrands {

template <int Dim>
class Gaussian {
 public:
  static constexpr int dimension = Dim;
  using Matrix = Eigen::Matrix<double, Dim, Dim>;

  /// Center c ∈ [0,1)^Dim and a symmetric positive-definite covariance Σ.
  Gaussian(const Point<Dim>& center, const Matrix& covariance) : center_(center), covariance_(covariance) {
    for (int j = 0; j < Dim; ++j)
      if (!(center[j] >= 0.0 && center[j] < 1.0))
        detail::fail("Gaussian center component ", j, " is ", center[j], ": it must lie in [0, 1)");
    if (!covariance.allFinite() || (covariance - covariance.transpose()).cwiseAbs().maxCoeff() >
                                       1e-15 * covariance.cwiseAbs().maxCoeff())
      detail::fail("a Gaussian's covariance must be finite and symmetric");
    const Eigen::SelfAdjointEigenSolver<Matrix> eigen(covariance);
    const double lmin = eigen.eigenvalues().minCoeff(), lmax = eigen.eigenvalues().maxCoeff();
    if (!(lmin > 0.0)) detail::fail("a Gaussian's covariance must be positive definite; its least eigenvalue is ", lmin);
    precision_ = covariance.inverse();
    integral_ = std::pow(2.0 * detail::pi, 0.5 * Dim) * std::sqrt(covariance.determinant());
    const bool diagonal = (covariance - Matrix(covariance.diagonal().asDiagonal())).cwiseAbs().maxCoeff() == 0.0;
    for (int j = 0; j < Dim; ++j)
      // λ_min from the solver is within a few ulps of ‖Σ‖: shrink it by far more.
      decay_[j] = 2.0 * detail::pi * detail::pi * (diagonal ? covariance(j, j) : lmin * (1.0 - 1e-12) - 1e-15 * lmax);
    if (!diagonal && !(decay_[0] > 0.0)) detail::fail("the Gaussian's covariance is too ill-conditioned for a tail bound");
    // Evaluate by images or by the Fourier series, whichever needs fewer terms
    // for 10^-17 of the peak: images |n_j| ≤ 1 + √(80 λ_max), modes |k_j| ≤ √(41/(2π² λ_min)).
    images_ = 1 + static_cast<int>(std::ceil(std::sqrt(80.0 * lmax)));
    modes_ = static_cast<int>(std::ceil(std::sqrt(41.0 / (2.0 * detail::pi * detail::pi * lmin))));
  }

  /// The isotropic Gaussian of standard deviation sigma on every axis.
  static Gaussian isotropic(const Point<Dim>& center, double sigma) {
    if (!(sigma > 0.0 && std::isfinite(sigma))) detail::fail("Gaussian sigma ", sigma, " must be positive and finite");
    return Gaussian(center, Matrix::Identity() * (sigma * sigma));
  }

  double operator()(const Point<Dim>& x) const {
    if (std::pow(2.0 * images_ + 1.0, Dim) <= std::pow(2.0 * modes_ + 1.0, Dim)) return by_images(x);
    return by_series(x);
  }

  double integral() const noexcept { return integral_; }

  std::complex<double> coefficient(const Frequency<Dim>& k) const {
    Eigen::Matrix<double, Dim, 1> kv;
    for (int j = 0; j < Dim; ++j) kv[j] = static_cast<double>(k[j]);
    const double quadratic = kv.dot(covariance_ * kv);
    return integral_ * std::exp(-2.0 * detail::pi * detail::pi * quadratic) * detail::fourier_phasor<Dim>(k, center_);
  }

  /// ≥ Σ_{‖k‖∞>K} |f̂(k)|, rigorous.
  double tail_bound(std::int64_t K) const {
    double inner[Dim], outer[Dim];
    double operations = 0.0;  // the longest chain of roundings, for rounded_up
    for (int j = 0; j < Dim; ++j) {
      const double b = decay_[j];
      double s = 1.0;
      std::int64_t n = 1;
      for (; n <= K; ++n) {
        const double term = std::exp(-b * static_cast<double>(n) * static_cast<double>(n));
        if (term < 1e-300) break;
        s += 2.0 * term;
      }
      operations = std::max(operations, static_cast<double>(n) + 4.0);
      inner[j] = s;
      // Σ_{|n|>K} e^{−bn²} ≤ 2(e^{−b(K+1)²} + ∫_{K+1}^∞ e^{−bt²} dt): the first term
      // exactly, the rest under the decreasing integrand.
      const double first = static_cast<double>(K) + 1.0;
      outer[j] = 2.0 * std::exp(-b * first * first) + std::sqrt(detail::pi / b) * std::erfc(std::sqrt(b) * first);
    }
    return detail::rounded_up(integral_ * detail::box_complement_bound<Dim>(inner, outer),
                              operations + 2.0 * Dim + 8.0);
  }

  const Point<Dim>& center() const noexcept { return center_; }
  const Matrix& covariance() const noexcept { return covariance_; }

 private:
  double by_images(const Point<Dim>& x) const {
    Point<Dim> d;
    for (int j = 0; j < Dim; ++j) d[j] = detail::torus_offset(x[j], center_[j]);
    Eigen::Matrix<int, Dim, 1> n = Eigen::Matrix<int, Dim, 1>::Constant(-images_);
    double sum = 0.0;
    for (;;) {
      const Point<Dim> y = d - n.template cast<double>();
      sum += std::exp(-0.5 * y.dot(precision_ * y));
      int j = 0;
      while (j < Dim && n[j] == images_) n[j++] = -images_;
      if (j == Dim) return sum;
      ++n[j];
    }
  }
  double by_series(const Point<Dim>& x) const {
    Frequency<Dim> k;
    k.fill(-modes_);
    double sum = 0.0;
    for (;;) {
      const std::complex<double> c = coefficient(k), e = std::conj(detail::fourier_phasor<Dim>(k, x));
      sum += c.real() * e.real() - c.imag() * e.imag();
      int j = 0;
      while (j < Dim && k[j] == modes_) k[j++] = -modes_;
      if (j == Dim) return sum;
      ++k[j];
    }
  }

  Point<Dim> center_;
  Matrix covariance_, precision_;
  double integral_ = 0.0;
  double decay_[Dim] = {};
  int images_ = 1, modes_ = 1;
};

}  // namespace integrands
}  // namespace freqmc
