// SPDX-License-Identifier: MIT
// freqmc/patterns/torus_points.hpp — what the blue-noise generators share: points on the
// torus, their distances and steps, correctly rounded roots, random draws in pairs.
//
// The blue-noise patterns on the torus: Poisson-disk
// sampling by Bridson's method (R. Bridson, "Fast Poisson disk sampling in arbitrary
// dimensions", SIGGRAPH 2007 sketches) and best-candidate sampling (D. P. Mitchell,
// "Spectrally optimal sampling for distributed ray tracing", SIGGRAPH 1991).
//
// Both live on the unit torus [0,1)^Dim: every distance is toroidal (wrap-around), so
// the patterns have no boundary and their laws are invariant under toroidal shifts
// (stationary, DESIGN §3). Their expected power spectra are "blue": low inside a ring
// at |k| ≈ √N, flat at 1 (white) far outside it.
//
//
// Reproducibility. Randomness only from RandomStream (seed, realization, ·,
// StreamDomain::pattern), value i of a stream read in order as RandomSequence would.
// Squared distances and candidate coordinates use explicit std::fma, and no other
// product feeds a sum, so a compiler's contraction of a·b + c cannot change a rounding:
// a realization is the same bits with or without FMA instructions (std::fma is a
// library call where the target lacks them). No transcendental function is used:
// cos/sin by fixed polynomials, cube roots by Newton steps, binomial probabilities by
// products.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include "freqmc/core/error.hpp"
#include "freqmc/core/frequency.hpp"
#include "freqmc/core/pattern.hpp"
#include "freqmc/core/random.hpp"
#include "freqmc/patterns/detail.hpp"
#include "freqmc/sequences/philox.hpp"

namespace freqmc {
namespace detail {

template <int Dim>
using Coordinates = std::array<double, std::size_t{Dim}>;

/// |a − b| on the circle [0, 1), for a, b ∈ [0, 1): min(d, 1 − d) ≤ 1/2 with
/// d = |a − b| (1 − d is exact for d ≥ 1/2). Branch-free, so loops over it vectorize.
inline double torus_gap(double a, double b) noexcept {
  const double d = std::abs(a - b);
  return std::min(d, 1.0 - d);
}

/// Squared toroidal distance, summed with explicit fma (the same bits with or
/// without contraction by the compiler).
template <int Dim>
double torus_distance2(const Coordinates<Dim>& a, const Coordinates<Dim>& b) noexcept {
  double d = torus_gap(a[Dim - 1], b[Dim - 1]);
  double sum = d * d;
  for (std::size_t j = Dim - 1; j-- > 0;) {
    d = torus_gap(a[j], b[j]);
    sum = std::fma(d, d, sum);
  }
  return sum;
}

/// x + step·t wrapped into [0, 1), for x ∈ [0, 1) and |step·t| ≤ 1.
inline double wrap_step(double x, double step, double t) noexcept {
  double y = std::fma(step, t, x);
  if (y < 0.0) {
    y += 1.0;
    if (y >= 1.0) y = kBelowOne;  // −tiny + 1 rounds to 1
  } else if (y >= 1.0) {
    y -= 1.0;  // exact (Sterbenz)
  }
  return y;
}

/// x^{1/Dim} for x > 0, Dim = 2 or 3, by correctly rounded operations only (sqrt, or
/// a fixed number of Newton steps for the cube root), so that it is the same bits on
/// every machine (std::cbrt and std::pow are not correctly rounded).
template <int Dim>
double root(double x) {
  if (Dim == 2) return std::sqrt(x);
  int e = 0;
  const double mantissa = std::frexp(x, &e);  // x = mantissa·2^e exactly
  int rest = e % 3;
  if (rest < 0) rest += 3;
  const double a = std::ldexp(mantissa, rest);  // in [1/2, 4)
  double y = 1.0;
  for (int step = 0; step < 12; ++step) y = y - std::fma(y * y, y, -a) / (3.0 * y * y);
  return std::ldexp(y, (e - rest) / 3);
}

/// Points per r_pack^Dim in the densest packing: 2/√3 (hexagonal lattice, 2-D) and
/// √2 (face-centred cubic, 3-D).
template <int Dim>
double densest_packing() {
  return Dim == 2 ? 2.0 / std::sqrt(3.0) : std::sqrt(2.0);
}

/// A stream read in order, value i being RandomStream::bits(i) as RandomSequence
/// would give it; values 2m and 2m + 1 are taken together, so that the compiler
/// evaluates their shared Philox block once.
class PairedDraws {
 public:
  explicit PairedDraws(RandomStream stream) noexcept : stream_(stream) {}

  std::uint64_t bits() {
    if ((next_ & 1u) != 0 && cached_ == next_) return stream_value(second_);
    const std::uint64_t even = next_ & ~std::uint64_t{1};
    const std::uint64_t first = stream_.bits(even), second = stream_.bits(even | 1u);
    second_ = second;
    cached_ = even | 1u;
    return stream_value(next_ == even ? first : second);
  }
  double uniform() { return static_cast<double>(bits() >> 11) * 0x1.0p-53; }
  /// Uniform on [0, n), n ≥ 1, without bias (Lemire 2019, as RandomSequence::below).
  std::uint64_t below(std::uint64_t n) {
    return bounded_draw(n, [this] { return bits(); });
  }
  /// The index of the next value, and a return to an earlier one.
  std::uint64_t position() const noexcept { return next_; }
  void seek(std::uint64_t position) noexcept { next_ = position; }

 private:
  std::uint64_t stream_value(std::uint64_t value) noexcept {
    ++next_;
    return value;
  }
  RandomStream stream_;
  std::uint64_t next_ = 0, second_ = 0, cached_ = ~std::uint64_t{0};
};

template <int Dim>
PointMatrix<Dim> to_matrix(const std::vector<Coordinates<Dim>>& points, std::size_t count) {
  PointMatrix<Dim> m(Dim, static_cast<Eigen::Index>(count));
  for (std::size_t i = 0; i < count; ++i)
    for (int j = 0; j < Dim; ++j) m(j, static_cast<Eigen::Index>(i)) = points[i][static_cast<std::size_t>(j)];
  return m;
}

}  // namespace detail
}  // namespace freqmc
