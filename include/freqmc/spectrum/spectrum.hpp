// SPDX-License-Identifier: MIT
// freqmc/spectrum/spectrum.hpp — one entry point for Ŝ on a grid: it chooses the exact
// evaluator (direct.hpp) or the non-uniform FFT (fast.hpp) from the sizes and the
// requested accuracy.
//   spectrum(pattern, grid)       exact (direct), ~1e-17·Σ|w_i|
//   spectrum(pattern, grid, tol)  |error| ≤ tol·Σ|w_i|, whichever is faster; exact
//                                 when tol is 0 or below what the fast path reaches
#pragma once

#include <cstddef>
#include <cstdint>

#include "freqmc/spectrum/direct.hpp"
#include "freqmc/spectrum/fast.hpp"

namespace freqmc {
namespace detail {

/// The direct evaluator's speed in point-frequency terms per nanosecond, measured
/// (bench_direct_spectrum, one thread, AVX-512): 1-D, 2-D, 3-D.
inline constexpr double kDirectTermsPerNanosecond[3] = {8.0, 20.0, 13.0};

}  // namespace detail

template <class Pattern, int Dim = std::decay_t<Pattern>::dimension>
Spectrum<Dim> spectrum(const Pattern& pattern, const FrequencyGrid<Dim>& grid) {
  return direct_spectrum(pattern, grid);
}

template <class Pattern, int Dim = std::decay_t<Pattern>::dimension>
Spectrum<Dim> spectrum(const Pattern& pattern, const FrequencyGrid<Dim>& grid, double tolerance) {
  if (!(tolerance >= 0.0)) detail::fail("spectrum tolerance ", tolerance, " must be ≥ 0 (0: exact)");
  if constexpr (Dim <= 3) {
    if (tolerance >= 1e-14) {
      const std::size_t n = detail::as_view(pattern).size();
      const double direct = static_cast<double>(n) * static_cast<double>(grid.size()) /
                            detail::kDirectTermsPerNanosecond[Dim - 1];
      const detail::SpreadParameters fast =
          detail::choose_spread_parameters(Dim, grid.bound(), n, std::min(tolerance, 1e-2));
      if (fast.error_bound <= tolerance && fast.cost < direct) return fast_spectrum(pattern, grid, std::min(tolerance, 1e-2));
    }
  }
  return direct_spectrum(pattern, grid);
}

}  // namespace freqmc
