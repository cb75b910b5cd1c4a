// SPDX-License-Identifier: MIT
// freqmc/integrands/detail.hpp — helpers shared by the integrand families.
#pragma once

#include <cmath>
#include <complex>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <type_traits>

#include "freqmc/core/error.hpp"
#include "freqmc/core/frequency.hpp"
#include "freqmc/core/phase.hpp"
#include "freqmc/core/constants.hpp"
#include "freqmc/core/pattern.hpp"
#include "freqmc/core/summation.hpp"

namespace freqmc {
namespace detail {

/// e^{−2πi t} for a phase t in turns.
inline std::complex<double> unit_phasor(double t) noexcept {
  double s, c;
  sincos_turn(t, s, c);
  return {c, -s};
}

/// e^{−2πi k·x}, the phase k·x mod 1 computed without lost digits.
template <int Dim>
std::complex<double> fourier_phasor(const Frequency<Dim>& k, const Point<Dim>& x) noexcept {
  double kd[std::size_t{Dim}], xd[std::size_t{Dim}];
  for (int j = 0; j < Dim; ++j) {
    kd[j] = static_cast<double>(k[static_cast<std::size_t>(j)]);
    xd[j] = x[j];
  }
  return unit_phasor(phase<Dim>(kd, xd));
}

/// x − c wrapped to [−1/2, 1/2): the signed toroidal offset of x from c.
inline double torus_offset(double x, double c) noexcept {
  double d = x - c;
  d -= std::floor(d + 0.5);
  return d;
}

/// Refuses a frequency beyond ‖k‖∞ ≤ 2^48 (FrequencyGrid::max_bound), where a
/// coefficient's phases k·x are no longer exact (core/phase.hpp). `what` names the
/// integrand.
template <int Dim>
void check_coefficient_frequency(const Frequency<Dim>& k, const char* what) {
  if (max_magnitude<Dim>(k) > static_cast<std::uint64_t>(FrequencyGrid<Dim>::max_bound))
    fail(what, " coefficient at k = ", text<Dim>(k), ": ‖k‖∞ = ", max_magnitude<Dim>(k),
         " is beyond 2^48, where the phases k·x are exact");
}

/// Refuses a negative band in tail_bound(K): the tail Σ_{‖k‖∞>K} is over K ≥ 0.
inline void check_tail_band(std::int64_t K, const char* what) {
  if (K < 0) fail(what, " tail bound needs a band K ≥ 0; K = ", K);
}

/// x reduced to [0, 1): the periodic extension's argument (x itself on [0, 1); a
/// tiny negative x whose x + 1 rounds to 1 gives 0, its neighbour on the torus).
inline double wrap_unit(double x) noexcept {
  const double t = x - std::floor(x);
  return t < 1.0 ? t : 0.0;
}

/// Each coordinate of x reduced to [0, 1) by wrap_unit.
template <int Dim>
Point<Dim> wrap_point(const Point<Dim>& x) noexcept {
  Point<Dim> y;
  for (int j = 0; j < Dim; ++j) y[j] = wrap_unit(x[j]);
  return y;
}

template <class F>
struct is_std_function : std::false_type {};
template <class R, class... A>
struct is_std_function<std::function<R(A...)>> : std::true_type {};

/// True for a callable that would throw or crash when called: an empty std::function
/// or a null function pointer.
template <class F>
bool is_null_callable(const F& f) noexcept {
  if constexpr (std::is_pointer_v<F> || std::is_member_pointer_v<F>)
    return f == nullptr;
  else if constexpr (is_std_function<F>::value)
    return !static_cast<bool>(f);
  else
    return false;
}

/// Rigorous upper bound on Σ_{‖k‖∞>K} Π_j g_j(k_j) for non-negative g_j, given
/// inner[j] = Σ_{|n|≤K} g_j(n) and outer[j] ≥ Σ_{|n|>K} g_j(n): the expansion of
/// Π_j(inner + outer) − Π_j inner over the non-empty subsets of axes (no cancellation).
template <int Dim>
double box_complement_bound(const double (&inner)[std::size_t{Dim}], const double (&outer)[std::size_t{Dim}]) noexcept {
  double bound = 0.0;
  for (unsigned subset = 1; subset < (1u << Dim); ++subset) {
    double term = 1.0;
    for (int j = 0; j < Dim; ++j) term *= ((subset >> j) & 1u) ? outer[j] : inner[j];
    bound += term;
  }
  return bound;
}

}  // namespace detail
}  // namespace freqmc
