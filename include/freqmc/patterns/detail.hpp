// SPDX-License-Identifier: MIT
// freqmc/patterns/detail.hpp — small helpers shared by the pattern generators.
//
// The pattern generators and samplers take every stratum or cell of a coordinate from
// stratum_of() and inside_stratum() (sequences/cell.hpp); counts (exact roots) are computed
// in integers.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>

#include "freqmc/sequences/bits.hpp"
#include "freqmc/sequences/cell.hpp"
#include "freqmc/core/error.hpp"
#include "freqmc/core/frequency.hpp"
#include "freqmc/core/pattern.hpp"
#include "freqmc/core/random.hpp"

namespace freqmc {
namespace detail {

/// A copy of `generator` with one setting changed: what the generators' named
/// construction (with_seed(…), with_randomization(…), from_dimension(…)) calls.
template <class Generator, class Field, class Value>
constexpr Generator with_member(const Generator& generator, Field Generator::*member, Value value) noexcept {
  Generator copy = generator;
  copy.*member = value;
  return copy;
}

/// The largest double below 1.
inline constexpr double kBelowOne = 1.0 - 0x1.0p-53;

/// n with n^dim = count (dim ≥ 1), or an error naming `what`; in integers, by
/// bisection on n with products that cannot overflow.
inline std::size_t exact_root(std::size_t count, int dim, const char* what) {
  if (count == 0) fail(what, " needs N > 0");
  if (dim < 1) fail(what, ": the dimension must be positive; got ", dim);
  // Compares n^dim with count: −1, 0 or 1.
  const auto compare = [&](std::size_t n) {
    std::size_t power = 1;
    for (int j = 0; j < dim; ++j) {
      if (power > count / n) return 1;  // power·n > count
      power *= n;
    }
    return power < count ? -1 : power == count ? 0 : 1;
  };
  std::size_t low = 1, high = count;  // low^dim ≤ count < (high + 1)^dim
  while (low < high) {
    const std::size_t mid = low + (high - low + 1) / 2;
    if (compare(mid) <= 0)
      low = mid;
    else
      high = mid - 1;
  }
  if (compare(low) != 0) fail(what, " in ", dim, " dimensions needs N = n^", dim, " points; N = ", count, " is not");
  return low;
}

/// Refuses a pattern of N points before anything is allocated: N = 0, or N points of
/// Dim coordinates and a weight (and `extra_bytes` more per point, for the generator's
/// own arrays) beyond the address space or this machine's memory.
inline void check_pattern_size(std::size_t N, int dim, std::size_t extra_bytes, const char* what) {
  if (N == 0) fail(what, " needs N > 0 points (N = 0)");
  check_allocation(N, (static_cast<std::size_t>(dim) + 1) * sizeof(double) + extra_bytes, what);
}

/// Refuses dimensions [first, first + dim) of a sequence of `available` dimensions (no
/// wrap-around); `sequence` names it in the message ("the Sobol' sequence").
inline void check_dimension_range(unsigned first, int dim, std::uint64_t available, const char* sequence) {
  if (std::uint64_t{first} + static_cast<std::uint64_t>(dim) > available)
    fail(sequence, " has ", available, " dimensions; dimensions ", first, " … ",
         std::uint64_t{first} + static_cast<std::uint64_t>(dim) - 1, " were asked for");
}

/// Refuses N values of one random stream (N ≤ 2^40 = RandomStream::max_index + 1).
inline void check_stream_count(std::size_t N, const char* what) {
  if (static_cast<std::uint64_t>(N) > RandomStream::max_index + 1)
    fail(what, " draws one value of a random stream per point, at most 2^40 of them; N = ", N);
}

}  // namespace detail
}  // namespace freqmc
