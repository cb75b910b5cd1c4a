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
/// Integrands with their integral I = f̂(0), Fourier coefficients f̂(k) =
/// ∫ f(x) e^{−2πi k·x} dx and, where one exists, a rigorous bound on the spectral tail
/// Σ_{‖k‖∞>K} |f̂(k)| (core/concepts.hpp says what an analysis needs of each).
namespace integrands {

/// A callable of a point as a Dim-dimensional integrand, without a spectrum.
/// @tparam Dim the dimension, at least 1.
/// @tparam F the callable, double(const Point<Dim>&) or convertible to double.
template <int Dim, class F>
class Callable {
  static_assert(Dim >= 1, "freqmc: a callable integrand needs a positive dimension");

 public:
  /// The dimension, Dim.
  static constexpr int dimension = Dim;
  /// @param f the function.
  /// @pre f is not an empty std::function or a null pointer (throws freqmc::invalid_argument).
  explicit Callable(F f) : f_(std::move(f)) {
    if (detail::is_null_callable(f_)) detail::fail("callable integrand: the function is empty (null)");
  }
  /// f(x); throws when f(x) is not finite.
  /// @param x the point (not reduced to [0, 1)^Dim).
  /// @pre f(x) is finite (throws freqmc::invalid_argument).
  /// @return f(x).
  double operator()(const Point<Dim>& x) const {
    const double v = static_cast<double>(f_(x));
    if (!std::isfinite(v)) detail::fail("callable integrand: f(x) = ", v, " at x = ", detail::text<Dim>(x), " is not finite");
    return v;
  }

 private:
  F f_;
};

/// A Callable whose exact integral is known.
/// @tparam Dim the dimension, at least 1.
/// @tparam F the callable.
template <int Dim, class F>
class CallableWithIntegral : public Callable<Dim, F> {
 public:
  /// @param f the function.
  /// @param integral I = ∫ f over [0,1)^Dim.
  /// @pre f is not empty or null, and the integral is finite (throws freqmc::invalid_argument).
  CallableWithIntegral(F f, double integral) : Callable<Dim, F>(std::move(f)), integral_(integral) {
    if (!std::isfinite(integral)) detail::fail("callable integrand: its integral ", integral, " is not finite");
  }
  /// @return I.
  double integral() const noexcept { return integral_; }

 private:
  double integral_;
};

/// f as a Dim-dimensional integrand.
/// @param f the function.
/// @pre f is not an empty std::function or a null pointer (throws freqmc::invalid_argument).
/// @return Callable<Dim, F>(f).
template <int Dim, class F>
Callable<Dim, F> callable(F f) {
  return Callable<Dim, F>(std::move(f));
}

/// f as a Dim-dimensional integrand whose exact integral is `integral`.
/// @param f the function.
/// @param integral I = ∫ f over [0,1)^Dim.
/// @pre f is not empty or null, and the integral is finite (throws freqmc::invalid_argument).
/// @return CallableWithIntegral<Dim, F>(f, integral).
template <int Dim, class F>
CallableWithIntegral<Dim, F> callable(F f, double integral) {
  return CallableWithIntegral<Dim, F>(std::move(f), integral);
}

}  // namespace integrands
}  // namespace freqmc
