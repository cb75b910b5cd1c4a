// SPDX-License-Identifier: MIT
// freqmc/integrands/callable.hpp — any callable of a point becomes an integrand.
// It has no spectrum: analyses that need Fourier coefficients refuse it at compile
// time (spectra of arbitrary integrands come from sampling them, see the FFT-based
// `sampled` integrand). Give the exact integral when known, to measure errors.
#pragma once

#include <utility>

#include "freqmc/core/pattern.hpp"

namespace freqmc {
namespace integrands {

template <int Dim, class F>
class Callable {
 public:
  static constexpr int dimension = Dim;
  explicit Callable(F f) : f_(std::move(f)) {}
  double operator()(const Point<Dim>& x) const { return f_(x); }

 private:
  F f_;
};

template <int Dim, class F>
class CallableWithIntegral : public Callable<Dim, F> {
 public:
  CallableWithIntegral(F f, double integral) : Callable<Dim, F>(std::move(f)), integral_(integral) {}
  double integral() const noexcept { return integral_; }

 private:
  double integral_;
};

/// f as a Dim-dimensional integrand.
template <int Dim, class F>
Callable<Dim, F> callable(F f) {
  return Callable<Dim, F>(std::move(f));
}

/// f as a Dim-dimensional integrand whose exact integral is `integral`.
template <int Dim, class F>
CallableWithIntegral<Dim, F> callable(F f, double integral) {
  return CallableWithIntegral<Dim, F>(std::move(f), integral);
}

}  // namespace integrands
}  // namespace freqmc
