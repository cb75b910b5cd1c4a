// SPDX-License-Identifier: MIT
// freqmc/sequences/lattice.hpp — rank-1 lattices and the extensible lattice sequence,
// per index (the rules, their theory and their generators: patterns/lattice.hpp).
//
// A rank-1 lattice of N points with generating vector g is x_i = frac(i·g/N), computed
// in integers ((i·g_j mod N)/N, N ≤ 2^32, divided once). The lattice sequence of Cools,
// Kuo and Nuyens (2006; the generating vector z of lattice_vectors.hpp, 3600
// dimensions) is x_i = frac(φ_2(i)·z), computed as the 64-bit wrapping product
// rev(i)·z_j, exact, of which the top 53 bits are kept. A shift Δ is added in the same
// fixed point, so shifted values are exact too. Dimensions are below 3600
// (FREQMC_ASSERT; in a build without assertions a larger one reads dimension mod 3600,
// never memory outside the vector).
#pragma once

#include <cstdint>

#include "freqmc/sequences/bits.hpp"
#include "freqmc/sequences/config.hpp"
#include "freqmc/sequences/hash.hpp"
#include "freqmc/sequences/lattice_vectors.hpp"

namespace freqmc {
namespace detail {

/// The largest N of a fixed-N lattice rule: i, g < N ≤ 2^32 keep i·g below 2^64.
inline constexpr std::uint64_t kMaxLatticePoints = std::uint64_t{1} << 32;


/// Coordinate (index·g mod N)/N of a rank-1 lattice of N ≤ 2^32 points, for any index
/// and g (both reduced mod N first): the exact residue, divided once (correctly rounded).
FREQMC_HOST_DEVICE inline double rank1_lattice_value(std::uint64_t index, std::uint64_t g, std::uint64_t N) FREQMC_NOEXCEPT {
  FREQMC_ASSERT(N >= 1 && N <= kMaxLatticePoints);
  const std::uint64_t i = index < N ? index : index % N, h = g < N ? g : g % N;
  return static_cast<double>(i * h % N) / static_cast<double>(N);  // i·h < 2^64
}

/// The same, shifted on the torus by `shift` ∈ [0, 1): frac(value + shift), computed as
/// patterns::cranley_patterson does (x + Δ < 2, and x − 1 is exact).
FREQMC_HOST_DEVICE inline double rank1_lattice_value(std::uint64_t index, std::uint64_t g, std::uint64_t N, double shift) FREQMC_NOEXCEPT {
  const double x = rank1_lattice_value(index, g, N) + shift;
  return x >= 1.0 ? x - 1.0 : x;
}

/// Component j of a Korobov generating vector, a^j mod N (N ≤ 2^32), by repeated
/// squaring: O(log j) multiplications.
FREQMC_HOST_DEVICE inline std::uint64_t korobov_component(std::uint64_t a, std::uint32_t j, std::uint64_t N) FREQMC_NOEXCEPT {
  FREQMC_ASSERT(N >= 1 && N <= kMaxLatticePoints);
  std::uint64_t result = 1 % N, base = a % N;
  for (; j != 0; j >>= 1) {
    if (j & 1u) result = result * base % N;
    base = base * base % N;
  }
  return result;
}

/// The number of dimensions of the lattice sequence (of its generating vector).
inline constexpr std::uint32_t kLatticeSequenceDimensions = kEmbeddedLatticeDimensions;

/// Coordinate `dimension` < 3600 of point `index` of the extensible lattice sequence,
/// shifted by the 64-bit fixed-point Δ = shift·2^-64: the top 53 bits of
/// rev(index)·z_dimension + shift (mod 2^64), times 2^-53. Exact; in [0, 1).
FREQMC_HOST_DEVICE inline double lattice_sequence_shifted(std::uint64_t index, std::uint32_t dimension, std::uint64_t shift) FREQMC_NOEXCEPT {
  FREQMC_ASSERT(dimension < kLatticeSequenceDimensions);
  const std::uint64_t x = reverse_bits(index) * kEmbeddedLatticeVector[dimension % kLatticeSequenceDimensions] + shift;
  return static_cast<double>(x >> 11) * 0x1.0p-53;
}

/// The unshifted lattice sequence: frac(φ_2(index)·z_dimension), exactly.
FREQMC_HOST_DEVICE inline double lattice_sequence_value(std::uint64_t index, std::uint32_t dimension) FREQMC_NOEXCEPT {
  return lattice_sequence_shifted(index, dimension, 0);
}

/// The lattice sequence under a random shift keyed by (seed, dimension): Δ is a 64-bit
/// hash of both (SplitMix64's finalizer, applied twice).
FREQMC_HOST_DEVICE inline double lattice_sequence_value(std::uint64_t index, std::uint32_t dimension, std::uint64_t seed) FREQMC_NOEXCEPT {
  const std::uint64_t shift = mix64(mix64(seed) ^ (dimension + 0x9E3779B97F4A7C15ull));
  return lattice_sequence_shifted(index, dimension, shift);
}

}  // namespace detail
}  // namespace freqmc
