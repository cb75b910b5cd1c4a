// SPDX-License-Identifier: MIT
// freqmc/patterns/sobol.hpp — the Sobol' sequence and its randomizations.
//
// I. M. Sobol', "On the distribution of points in a cube and the approximate
// evaluation of integrals", USSR Comput. Math. Math. Phys. 7 (1967), with the
// direction numbers of S. Joe and F. Y. Kuo (2008, new-joe-kuo-6.21201; see
// sobol_direction_numbers.hpp) for 1024 dimensions, 32 bits, 2^32 points.
//
// Point i, dimension d is the XOR of the direction numbers v_{d,b} of the set bits b
// of i (natural order, not Gray-code order), as a 32-bit binary fraction. Every
// aligned block of 2^m consecutive indices is a (t, m, s)-net; dimensions 0 and 1
// form a (0, 2)-sequence: each block of 2^m points puts exactly one point in every
// elementary interval 2^-a × 2^-(m−a). The randomizations (scramble.hpp) keep that.
//
// Direction numbers (Joe and Kuo's recurrence, their eq. (2.2)): for a primitive
// polynomial x^s + a_1 x^{s−1} + … + a_{s−1} x + 1 and initial odd m_k < 2^k,
//   m_k = 2^s m_{k−s} ⊕ m_{k−s} ⊕ (⊕_{j=1}^{s−1} 2^j a_j m_{k−j})   for k > s,
// and v_k = m_k / 2^k; dimension 0 has v_k = 2^-k (van der Corput).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "freqmc/core/error.hpp"
#include "freqmc/core/pattern.hpp"
#include "freqmc/core/random.hpp"
#include "freqmc/patterns/detail.hpp"
#include "freqmc/patterns/scramble.hpp"
#include "freqmc/patterns/sobol_direction_numbers.hpp"

namespace freqmc {
namespace detail {

/// The 32 direction numbers of each of the kSobolDimensions dimensions, as 32-bit
/// fractions: v[d][b] for bit b of the index.
struct SobolMatrices {
  std::vector<std::array<std::uint32_t, 32>> v;

  SobolMatrices() : v(kSobolDimensions) {
    for (int b = 0; b < 32; ++b) v[0][b] = 1u << (31 - b);
    for (int d = 1; d < kSobolDimensions; ++d) {
      const SobolPolynomial& p = kSobolPolynomials[d - 1];
      const int s = p.degree;
      std::array<std::uint64_t, 33> m{};  // m[1..32]: the direction integers
      for (int k = 1; k <= s && k <= 32; ++k) m[k] = kSobolInitialNumbers[p.first + k - 1];
      for (int k = s + 1; k <= 32; ++k) {
        std::uint64_t mk = (m[k - s] << s) ^ m[k - s];
        for (int j = 1; j < s; ++j)
          if ((p.coefficients >> (s - 1 - j)) & 1u) mk ^= m[k - j] << j;
        m[k] = mk;
      }
      for (int b = 0; b < 32; ++b) v[d][b] = static_cast<std::uint32_t>(m[b + 1] << (31 - b));
    }
  }
};

/// Built on first use, once per process (thread-safe static initialization), never
/// destroyed.
inline const SobolMatrices& sobol_matrices() {
  static const SobolMatrices* const matrices = new SobolMatrices;
  return *matrices;
}

/// Point `index`, dimension `dimension` < kSobolDimensions, as a 32-bit fraction.
inline std::uint32_t sobol_bits(std::uint32_t index, const std::array<std::uint32_t, 32>& v) noexcept {
  std::uint32_t x = 0;
  for (int b = 0; index != 0; ++b, index >>= 1)
    if (index & 1u) x ^= v[b];
  return x;
}

/// Dimension 1 of Sobol', bit-reversed, at index j: its generator matrix is Pascal's
/// triangle mod 2 (m_k = (x + 1)^(k−1)), so digit k is the XOR of the bits b ⊇ k of j
/// (Lucas: C(b, k) is odd iff the bits of k are among those of b), a superset sum
/// over GF(2) done in five shift-and-mask steps. reverse_bits() of it is x_1(j).
constexpr std::uint32_t sobol_second_dimension_reversed(std::uint32_t j) noexcept {
  j ^= (j >> 1) & 0x55555555u;
  j ^= (j >> 2) & 0x33333333u;
  j ^= (j >> 4) & 0x0F0F0F0Fu;
  j ^= (j >> 8) & 0x00FF00FFu;
  j ^= (j >> 16) & 0x0000FFFFu;
  return j;
}

/// B. Burley's shuffled index (2020, §4): an Owen scramble of the index itself. It
/// maps every aligned block of 2^m indices onto an aligned block of 2^m indices, so a
/// power-of-two prefix of the shuffled sequence is still a net, while dimension pairs
/// with independent shuffles are decorrelated from each other.
inline std::uint32_t shuffled_index(std::uint32_t index, std::uint32_t seed) noexcept {
  return owen_scramble_fast(index, seed);
}

}  // namespace detail

namespace patterns {

/// How a Sobol' (or other base-2 digital) sequence is randomized.
enum class SobolRandomization {
  none,           ///< the deterministic sequence: x = 0.x_1 … x_32 exactly
  digital_shift,  ///< x XOR s with a random s per dimension (Cranley–Patterson in base 2)
  owen,           ///< Owen's nested uniform scrambling, an independent bit per tree node
  owen_fast,      ///< Burley's hash-based Owen scrambling (Laine–Karras permutation)
};

/// Dimensions [first_dimension, first_dimension + Dim) of the Sobol' sequence, points
/// 0 … N − 1 (progressive: the first M points do not depend on N), N ≤ 2^32.
/// Realization r of `seed` draws dimension j's randomization from the stream
/// (seed, r, first_dimension + j); `none` ignores seed and realization.
template <int Dim>
struct Sobol {
  static_assert(Dim >= 1, "freqmc: a Sobol' pattern needs a positive dimension");
  static_assert(Dim <= detail::kSobolDimensions,
                "freqmc: the Sobol' sequence has 1024 dimensions (Joe and Kuo's direction numbers)");
  static constexpr int dimension = Dim;
  static constexpr std::uint64_t max_points = std::uint64_t{1} << 32;
  std::uint64_t seed = 0;
  SobolRandomization randomization = SobolRandomization::owen_fast;
  unsigned first_dimension = 0;

  SamplingPattern<Dim> operator()(std::size_t N, std::uint64_t realization = 0) const {
    check(N);
    const auto& matrices = detail::sobol_matrices();
    PointMatrix<Dim> points(Dim, static_cast<Eigen::Index>(N));
    std::vector<std::uint32_t> digits(N);
    for (int j = 0; j < Dim; ++j) {
      const unsigned d = first_dimension + static_cast<unsigned>(j);
      const std::uint64_t key =
          randomization == SobolRandomization::none ? 0 : RandomStream(seed, realization, d).bits(0);
      const auto& v = matrices.v[d];
      // Natural order in O(1) per point: i and i + 1 differ in their trailing ones and
      // the zero above, so x_{i+1} = x_i XOR (v_0 ⊕ … ⊕ v_t), t = ctz(i + 1).
      std::array<std::uint32_t, 32> step{};
      std::uint32_t running = 0;
      for (int b = 0; b < 32; ++b) step[b] = running ^= v[b];
      std::uint32_t x = 0;
      for (std::size_t i = 0; i < N; ++i) {
        if (i > 0) x ^= step[__builtin_ctzll(static_cast<unsigned long long>(i))];
        digits[i] = x;
      }
      // Then the randomization, one loop per kind (branch-free bodies vectorize).
      double* out = points.row(j).data();
      switch (randomization) {
        case SobolRandomization::none:
          for (std::size_t i = 0; i < N; ++i) out[i] = detail::fraction_from_bits(digits[i], 0);
          break;
        case SobolRandomization::digital_shift:
          for (std::size_t i = 0; i < N; ++i) out[i] = randomize<SobolRandomization::digital_shift>(digits[i], key);
          break;
        case SobolRandomization::owen:
          for (std::size_t i = 0; i < N; ++i) out[i] = randomize<SobolRandomization::owen>(digits[i], key);
          break;
        case SobolRandomization::owen_fast:
          for (std::size_t i = 0; i < N; ++i) out[i] = randomize<SobolRandomization::owen_fast>(digits[i], key);
          break;
      }
    }
    return SamplingPattern<Dim>(std::move(points));
  }

  /// One randomized coordinate from the unrandomized digits x and the dimension's key.
  template <SobolRandomization R>
  static double randomize(std::uint32_t x, std::uint64_t key) noexcept {
    if constexpr (R == SobolRandomization::none) {
      return detail::fraction_from_bits(x, 0);
    } else if constexpr (R == SobolRandomization::digital_shift) {
      return detail::fraction_from_bits(x ^ static_cast<std::uint32_t>(key >> 32), key);
    } else if constexpr (R == SobolRandomization::owen) {
      return detail::fraction_from_bits(detail::owen_scramble_exact(x, key), detail::scrambled_low_digits(x, key));
    } else {
      return detail::fraction_from_bits(detail::owen_scramble_fast(x, static_cast<std::uint32_t>(key)),
                                        detail::scrambled_low_digits(x, key));
    }
  }

 private:
  void check(std::size_t N) const {
    detail::check_enum(randomization, 4, "the Sobol' randomization");
    if (static_cast<std::uint64_t>(N) > max_points) detail::fail("the Sobol' sequence has 2^32 points; N = ", N, " asked for more");
    detail::check_pattern_size(N, Dim, sizeof(std::uint32_t), "a Sobol' pattern");
    if (first_dimension > static_cast<unsigned>(detail::kSobolDimensions - Dim))  // no wrap-around
      detail::fail("the Sobol' sequence has ", detail::kSobolDimensions, " dimensions; dimensions ", first_dimension,
                   " … ", std::uint64_t{first_dimension} + Dim - 1, " were asked for");
  }
};

}  // namespace patterns
}  // namespace freqmc
