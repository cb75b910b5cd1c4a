// SPDX-License-Identifier: MIT
// freqmc/integrands/detail.hpp — helpers shared by the integrand families.
#pragma once

#include <cmath>
#include <complex>
#include <cstddef>
#include <cstdint>

#include "freqmc/core/frequency.hpp"
#include "freqmc/core/phase.hpp"
#include "freqmc/core/pattern.hpp"
#include "freqmc/core/summation.hpp"

namespace freqmc {
namespace detail {

inline constexpr double pi = 3.14159265358979323846;

/// e^{−2πi t} for a phase t in turns.
inline std::complex<double> unit_phasor(double t) noexcept {
  double s, c;
  sincos_turn(t, s, c);
  return {c, -s};
}

/// e^{−2πi k·x}, the phase k·x mod 1 computed without lost digits.
template <int Dim>
std::complex<double> fourier_phasor(const Frequency<Dim>& k, const Point<Dim>& x) noexcept {
  double kd[Dim], xd[Dim];
  for (int j = 0; j < Dim; ++j) {
    kd[j] = static_cast<double>(k[j]);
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

/// Rigorous upper bound on Σ_{‖k‖∞>K} Π_j g_j(k_j) for non-negative g_j, given
/// inner[j] = Σ_{|n|≤K} g_j(n) and outer[j] ≥ Σ_{|n|>K} g_j(n): the expansion of
/// Π_j(inner + outer) − Π_j inner over the non-empty subsets of axes (no cancellation).
template <int Dim>
double box_complement_bound(const double (&inner)[Dim], const double (&outer)[Dim]) noexcept {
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
