// SPDX-License-Identifier: MIT
// freqmc/analysis/fast_power.hpp — periodograms and expected power spectra to a
// tolerance: Ŝ by spectrum(pattern, grid, tol), the non-uniform FFT where it is faster
// (part of the FFT module, freqmc/fft.hpp; the exact ones are in power.hpp).
#pragma once

#include <cstddef>
#include <cstdint>

#include "freqmc/analysis/power.hpp"
#include "freqmc/spectrum/spectrum.hpp"

namespace freqmc {

/// The periodogram with Ŝ to within tol·Σ|w_i| (tol = 0: exact; see spectrum()).
/// @tparam Pattern a SamplingPattern<Dim> or a SamplingPatternView<Dim> (a static_assert says so).
/// @param pattern the pattern.
/// @param grid the frequencies ‖k‖∞ ≤ K.
/// @param tolerance tol, as spectrum(pattern, grid, tol) takes it.
/// @pre some weight is not zero, tolerance ≥ 0, and spectrum()'s arrays and the power
///      spectrum fit in memory (throws freqmc::invalid_argument).
/// @return P(k) = |Ŝ(k)|²/Σ_i w_i² on the grid.
template <class Pattern, int Dim = std::decay_t<Pattern>::dimension>
PowerSpectrum<Dim> periodogram(const Pattern& pattern, const FrequencyGrid<Dim>& grid, double tolerance) {
  return detail::periodogram_by(pattern, grid, [tolerance](const auto& p, const FrequencyGrid<Dim>& g) {
    return spectrum(p, g, tolerance);
  });
}

/// E P(k) over realizations [first, first + count), each periodogram to tolerance tol.
/// @tparam Generator a pattern generator G(N, realization) (a static_assert says so).
/// @param generator the generator.
/// @param N the number of points of each pattern.
/// @param grid the frequencies ‖k‖∞ ≤ K.
/// @param first the first realization.
/// @param count the number of realizations.
/// @param tolerance tol, as spectrum(pattern, grid, tol) takes it.
/// @pre count ≥ 1 and first + count ≤ 2^64 − 1 (throws freqmc::invalid_argument).
/// @pre the generator's and periodogram()'s preconditions for each realization (throws
///      freqmc::invalid_argument, naming the realization).
/// @return the accumulated E P(k).
template <class Generator, int Dim = Generator::dimension>
ExpectedPower<Dim> expected_power(const Generator& generator, std::size_t N, const FrequencyGrid<Dim>& grid,
                                  std::uint64_t first, std::uint64_t count, double tolerance) {
  return detail::expected_power_by(generator, N, grid, first, count, [&grid, tolerance](const auto& pattern) {
    return periodogram(pattern, grid, tolerance);
  });
}

}  // namespace freqmc
