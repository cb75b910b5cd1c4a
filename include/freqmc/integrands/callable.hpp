// SPDX-License-Identifier: MIT
// freqmc/integrands/callable.hpp — any callable of a point becomes an integrand.
// It has no spectrum: analyses that need Fourier coefficients refuse it at compile
// time (spectra of arbitrary integrands come from sampling them, see the FFT-based
// `sampled` integrand). Give the exact integral when known, to measure errors.
//
// The callable is evaluated where the caller asks (no reduction to [0, 1)^Dim: the
// library's patterns only hold points there). An empty std::function or a null
// function pointer is refused at construction, and a value that is not finite is
// refused where it occurs, naming the point: an integral estimate must not turn NaN.
#pragma once

#include <cmath>
#include <utility>

#include "freqmc/core/error.hpp"
#include "freqmc/core/pattern.hpp"
#include "freqmc/integrands/detail.hpp"

namespace freqmc {
namespace integrands {

template <int Dim, class F>
class Callable {
  static_assert(Dim >= 1, "freqmc: a callable integrand needs a positive dimension");

 public:
  static constexpr int dimension = Dim;
  explicit Callable(F f) : f_(std::move(f)) {
    if (detail::is_null_callable(f_)) detail::fail("callable integrand: the function is empty (null)");
  }
  /// f(x); throws when f(x) is not finite.
  double operator()(const Point<Dim>& x) const {
    const double v = static_cast<double>(f_(x));
    if (!std::isfinite(v)) detail::fail("callable integrand: f(x) = ", v, " at x = ", detail::text<Dim>(x), " is not finite");
    return v;
  }

 private:
  F f_;
};

template <int Dim, class F>
class CallableWithIntegral : public Callable<Dim, F> {
 public:
  CallableWithIntegral(F f, double integral) : Callable<Dim, F>(std::move(f)), integral_(integral) {
    if (!std::isfinite(integral)) detail::fail("callable integrand: its integral ", integral, " is not finite");
  }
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
