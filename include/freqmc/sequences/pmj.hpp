// SPDX-License-Identifier: MIT
// freqmc/sequences/pmj.hpp — the construction of the progressive multi-jittered sequences,
// PMJ and PMJ02 (the patterns: patterns/pmj.hpp; per-pixel PMJ02: samplers/pmj02.hpp)
// (P. Christensen, A. Kensler, C. Kilpatrick, "Progressive Multi-Jittered Sample
// Sequences", Computer Graphics Forum 37(4), EGSR 2018).
//
// Both are sequences: point i does not depend on how many points are asked for, so
// the first M points of a pattern of N are the pattern of M, for any M ≤ N.
//
// Construction (the paper's diagonally alternating strategy). Point 0 is uniform in
// the unit square. The prefix of 2^(L−1) points is extended to 2^L, level by level,
// with c = ⌈L/2⌉ and the 2^c × 2^c grid of subquadrants:
//   - L odd (4^j → 2·4^j points): new point 4^j + t goes to the subquadrant
//     diagonally opposite point t's, in the same cell of the 2^j × 2^j grid;
//   - L even (2·4^j → 4^(j+1)): cell t of the 2^j × 2^j grid holds points t and
//     4^j + t in diagonal subquadrants; new points 2·4^j + t and 3·4^j + t fill the two
//     others. PMJ draws per cell which one 2·4^j + t gets. PMJ02 draws it once per
//     level for all cells (x neighbour of point t for every t, or y neighbour): the
//     paper's balanced choice, which keeps the points from 2·4^j on stratified too.
// In its subquadrant a point takes 1-D strata of width 2^−L on both axes, then a
// uniform offset inside them (53-bit fixed point):
//   - PMJ: a stratum drawn uniformly among the free ones of the subquadrant's column
//     (x) and one among the free ones of its row (y); occupied strata are bit arrays.
//   - PMJ02: strata that put the point in a free elementary interval
//     [a/2^i, (a+1)/2^i) × [b/2^(L−i), (b+1)/2^(L−i)) of every shape i = 0 … L. The
//     subquadrant fixes the leading c bits of both coordinates, hence every shape
//     but those with i > c (which involve only more bits of x) and i < L − c (more
//     bits of y): the valid set is a product, found by two walks down binary trees of
//     intervals (as in M. Pharr, "Efficient Generation of Points that Satisfy
//     Two-Dimensional Elementary Intervals", JCGT 8(1), 2019) — refining x while
//     coarsening y, then y while coarsening x. At each node exactly one child is
//     free: the two children make up one elementary interval of the prefix's level
//     L − 1; the prefix, a (0, L−1, 2)-net, has exactly one point there; and no point
//     of level L can be there (it would share a level-L interval with that point, or
//     lie in the parent, free by induction from the free subquadrant). So the walks
//     never dead-end, the strata are determined by the subquadrant and the prefix,
//     and the occupancy the walks read comes from the prefix alone: it is kept as one
//     bit per elementary interval of level L − 1 saying which half its point occupies
//     (OccupiedHalves below), rebuilt once per level. O(L) per point.
// Guarantees, for every L:
//   - PMJ: the prefix of 2^L points has one point in each of the 2^L strata of width
//     2^−L on either axis, and one in each cell of the 2^(L/2) × 2^(L/2) grid (L even)
//     or of the 2^((L+1)/2) × 2^((L−1)/2) and 2^((L−1)/2) × 2^((L+1)/2) grids (L odd).
//   - PMJ02: the prefix of 2^L points is a (0, L, 2)-net in base 2: one point in each
//     elementary interval of area 2^−L (by the walks above). So is its second half at
//     level L − 1 (an interval of area 2^−(L−1) holds two points of the prefix and one
//     of its first half). With the balanced choice every aligned block
//     [q·2^m, (q+1)·2^m) is a (0, m, 2)-net, i.e. the sequence is a (0,2)-sequence in
//     base 2; beyond prefixes and halves this is verified, not proved here
//     (tests/test_multi_jittered.cpp checks all of it by brute force).
// Coordinates are multiples of 2^−53 computed in integers, so a point lies exactly
// inside its strata (never rounded onto a boundary).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "freqmc/sequences/bits.hpp"
#include "freqmc/sequences/config.hpp"
#include "freqmc/sequences/philox.hpp"

namespace freqmc {
namespace detail {

// The construction is sequential and fills arrays (it allocates, once per table or
// pattern); the per-index queries of PMJ02 read its output (samplers/pmj02.hpp).

/// Coordinates of progressive multi-jittered points are integers X in [0, 2^53): the
/// point is X·2^−53, exact in a double.
inline constexpr int kPmjBits = 53;
/// The longest sequence generated: 2^32 points (a coordinate then keeps 21 random
/// bits below its 1-D stratum).
inline constexpr int kPmjMaxLevel = 32;

/// Position of the r-th set bit (from 0) of w, which has more than r set bits.
inline int select_bit64(std::uint64_t w, int r) noexcept {
  for (; r > 0; --r) w &= w - 1;
  return trailing_zeros64(w);
}

/// PMJ's bookkeeping at level L: which of the 2^L strata of width 2^−L on each axis
/// hold a point.
class OccupiedStrata {
 public:
  void reset(int level) {
    words_ = level < 6 ? 1 : (std::size_t{1} << level) / 64;
    x_.assign(words_, 0);
    y_.assign(words_, 0);
    level_ = level;
  }
  /// Marks the strata of point (X, Y) (kPmjBits-bit integers).
  void occupy(std::uint64_t X, std::uint64_t Y) noexcept {
    set(x_, X >> (kPmjBits - level_));
    set(y_, Y >> (kPmjBits - level_));
  }
  /// A stratum drawn uniformly among the free ones of [first, first + count) on axis
  /// 0 (x) or 1 (y); count is a power of two and first a multiple of it.
  std::uint64_t draw_free(int axis, std::uint64_t first, std::uint64_t count, StreamCursor& random) const {
    const std::vector<std::uint64_t>& bits = axis == 0 ? x_ : y_;
    if (count < 64) {
      const std::uint64_t mask = ((std::uint64_t{1} << count) - 1) << (first & 63);
      const std::uint64_t free = ~bits[first >> 6] & mask;
      const int r = static_cast<int>(random.below(static_cast<std::uint64_t>(popcount64(free))));
      return (first & ~std::uint64_t{63}) + static_cast<std::uint64_t>(select_bit64(free, r));
    }
    const std::size_t w0 = static_cast<std::size_t>(first >> 6), nw = static_cast<std::size_t>(count >> 6);
    std::uint64_t total = 0;
    for (std::size_t w = 0; w < nw; ++w) total += static_cast<std::uint64_t>(popcount64(~bits[w0 + w]));
    std::uint64_t r = random.below(total);
    for (std::size_t w = w0;; ++w) {
      const std::uint64_t free = ~bits[w];
      const auto c = static_cast<std::uint64_t>(popcount64(free));
      if (r < c) return 64 * static_cast<std::uint64_t>(w) + static_cast<std::uint64_t>(select_bit64(free, static_cast<int>(r)));
      r -= c;
    }
  }

 private:
  static void set(std::vector<std::uint64_t>& bits, std::uint64_t s) noexcept {
    bits[static_cast<std::size_t>(s >> 6)] |= std::uint64_t{1} << (s & 63);
  }
  int level_ = 0;
  std::size_t words_ = 1;
  std::vector<std::uint64_t> x_, y_;
};

/// PMJ02's bookkeeping at level L: the occupied elementary intervals of level L, kept
/// as one bit per elementary interval [a/2^s, (a+1)/2^s) × [b/2^(M−s), (b+1)/2^(M−s)) of
/// the prefix's level M = L − 1, saying which of its two halves — split along x for
/// the shapes the x walk reads, along y for those the y walk reads — its one prefix
/// point occupies (bit = the point's next binary digit on that axis). The prefix is a
/// (0, M, 2)-net, so every interval of level M has exactly one point, and the points
/// of level L never lie in an interval a walk reads (header comment): this is the
/// whole of the occupancy the walks consult.
class OccupiedHalves {
 public:
  /// Level L = M + 1 with subquadrants of 2^c × 2^c: the x walk reads shapes s ∈ [c, M]
  /// (stored a fastest), the y walk shapes s ∈ [0, M − c] (stored b fastest).
  void reset(int level, int c) {
    M_ = level - 1;
    c_ = c;
    words_ = M_ < 6 ? 1 : (std::size_t{1} << M_) / 64;
    bits_.assign(words_ * static_cast<std::size_t>(M_ + 1), 0);
  }

  /// Records point (X, Y) (kPmjBits-bit integers) of the prefix.
  void record(std::uint64_t X, std::uint64_t Y) noexcept {
    for (int s = 0; s <= M_ - c_; ++s) {  // y halves: digit M − s + 1 of Y
      const std::uint64_t b = Y >> (kPmjBits - (M_ - s));
      set(y_bit(s, X >> (kPmjBits - s), b), (Y >> (kPmjBits - (M_ - s) - 1)) & 1u);
    }
    for (int s = c_; s <= M_; ++s) {  // x halves: digit s + 1 of X
      const std::uint64_t b = Y >> (kPmjBits - (M_ - s));
      set(x_bit(s, X >> (kPmjBits - s), b), (X >> (kPmjBits - s - 1)) & 1u);
    }
  }

  /// The x walk from subquadrant (qx, qy) (c bits each): the L-bit x stratum of the
  /// only free interval chain, refining x through shapes c … M.
  std::uint64_t walk_x(std::uint64_t qx, std::uint64_t qy) const noexcept {
    std::uint64_t a = qx;
    if (c_ < 6) {
      for (int s = c_; s <= M_; ++s) a = 2 * a + (1u ^ bit(x_bit(s, a, qy >> (c_ - (M_ - s)))));
      return a;
    }
    // s ≥ 6: the word of (a, b) is s·W + b·2^(s−6) + a/64. a/64 is the walk's value six
    // shapes earlier (or a prefix of qx), so the loads do not wait for one another.
    std::uint64_t history[kPmjMaxLevel + 1];
    for (int s = c_; s <= M_; ++s) {
      const std::uint64_t high = s - 6 >= c_ ? history[s - 6] : qx >> (c_ - (s - 6));
      const std::uint64_t word = bits_[static_cast<std::size_t>(s) * words_ +
                                       static_cast<std::size_t>(((qy >> (c_ - (M_ - s))) << (s - 6)) + high)];
      history[s] = a;
      a = 2 * a + (1u ^ ((word >> (a & 63)) & 1u));
    }
    return a;
  }

  /// The y walk: the L-bit y stratum, refining y through shapes M − c … 0.
  std::uint64_t walk_y(std::uint64_t qx, std::uint64_t qy) const noexcept {
    std::uint64_t b = qy;
    if (c_ < 6) {
      for (int s = M_ - c_; s >= 0; --s) b = 2 * b + (1u ^ bit(y_bit(s, qx >> (c_ - s), b)));
      return b;
    }
    // b has M − s ≥ c ≥ 6 bits: the word of (a, b) is s·W + a·2^(M−s−6) + b/64, b/64
    // being the walk's value six shapes earlier (or a prefix of qy).
    std::uint64_t history[kPmjMaxLevel + 1];
    for (int s = M_ - c_; s >= 0; --s) {
      const std::uint64_t high = s + 6 <= M_ - c_ ? history[s + 6] : qy >> (c_ - (M_ - s - 6));
      const std::uint64_t word = bits_[static_cast<std::size_t>(s) * words_ +
                                       static_cast<std::size_t>(((qx >> (c_ - s)) << (M_ - s - 6)) + high)];
      history[s] = b;
      b = 2 * b + (1u ^ ((word >> (b & 63)) & 1u));
    }
    return b;
  }

 private:
  std::size_t x_bit(int s, std::uint64_t a, std::uint64_t b) const noexcept {
    return static_cast<std::size_t>(s) * words_ * 64 + static_cast<std::size_t>((b << s) | a);
  }
  std::size_t y_bit(int s, std::uint64_t a, std::uint64_t b) const noexcept {
    return static_cast<std::size_t>(s) * words_ * 64 + static_cast<std::size_t>((a << (M_ - s)) | b);
  }
  std::uint64_t bit(std::size_t i) const noexcept { return (bits_[i >> 6] >> (i & 63)) & 1u; }
  void set(std::size_t i, std::uint64_t value) noexcept { bits_[i >> 6] |= value << (i & 63); }

  int M_ = 0, c_ = 0;
  std::size_t words_ = 1;
  std::vector<std::uint64_t> bits_;
};

/// The two progressive multi-jittered families of Christensen et al. (2018).
enum class PmjVariant {
  multi_jittered,  ///< PMJ: stratified in 1-D and in the square (or 2:1) grids
  zero_two,        ///< PMJ02: stratified in every elementary interval of base 2
};

/// The first `count` points, 1 ≤ count ≤ 2^32 (checked by the callers, with the memory
/// the arrays take), of the sequence (seed, realization ≤ 2^48 − 1) of a variant, as
/// kPmjBits-bit integers: point i is (X[i], Y[i])·2^−53.
///
/// Streams (seed, realization, d, pattern): d = 0 gives the offsets inside the 1-D
/// strata (values 2i and 2i+1 for point i), d = 1 the structural choices (PMJ02: value L
/// for level L; PMJ: read in the order of the points, which is the order of generation,
/// so a point depends only on the points before it).
inline void pmj_generate(PmjVariant variant, std::uint64_t seed, std::uint64_t realization, std::size_t count,
                         std::vector<std::uint64_t>& X, std::vector<std::uint64_t>& Y) {
  FREQMC_ASSERT(count >= 1 && count <= (std::size_t{1} << kPmjMaxLevel));
  const StreamCursor offsets{seed, realization, 0}, choices_stream{seed, realization, 1};
  StreamCursor choices = choices_stream;
  X.assign(count, 0);
  Y.assign(count, 0);
  X[0] = offsets.at(0) >> (64 - kPmjBits);
  Y[0] = offsets.at(1) >> (64 - kPmjBits);

  OccupiedStrata strata;    // PMJ
  OccupiedHalves halves;    // PMJ02
  std::vector<std::uint8_t> swap_x;  // PMJ, even levels: per cell, 1 when point 2·4^j + t is t's x neighbour
  const bool zero_two = variant == PmjVariant::zero_two;

  // Point `index` in subquadrant (qx, qy) of the 2^c × 2^c grid of level L.
  auto place = [&](std::size_t index, std::uint64_t qx, std::uint64_t qy, int L, int c) {
    std::uint64_t sx = 0, sy = 0;  // its 1-D strata, L bits each
    if (zero_two) {
      sx = halves.walk_x(qx, qy);
      sy = halves.walk_y(qx, qy);
    } else {
      const int fine = L - c;  // the subquadrant spans 2^fine strata on each axis
      const std::uint64_t run = std::uint64_t{1} << fine;
      sx = strata.draw_free(0, qx << fine, run, choices);
      sy = strata.draw_free(1, qy << fine, run, choices);
    }
    const int jitter = kPmjBits - L;
    const std::uint64_t ux = offsets.at(2 * index), uy = offsets.at(2 * index + 1);
    X[index] = (sx << jitter) | (ux >> (64 - jitter));
    Y[index] = (sy << jitter) | (uy >> (64 - jitter));
    if (!zero_two) strata.occupy(X[index], Y[index]);
  };

  std::size_t size = 1;  // points placed, 2^(L−1) at the start of level L
  for (int L = 1; size < count; ++L) {
    const int c = (L + 1) / 2;
    if (zero_two) {
      halves.reset(L, c);
      for (std::size_t i = 0; i < size; ++i) halves.record(X[i], Y[i]);
    } else {
      strata.reset(L);
      for (std::size_t i = 0; i < size; ++i) strata.occupy(X[i], Y[i]);
    }
    const int shift = kPmjBits - c;
    const std::size_t end = count < 2 * size ? count : 2 * size;
    if (L % 2 == 1) {
      // Diagonal step: 4^j + t opposite t in t's cell of the 2^(c−1) grid.
      for (std::size_t t = 0; size + t < end; ++t)
        place(size + t, (X[t] >> shift) ^ 1u, (Y[t] >> shift) ^ 1u, L, c);
    } else {
      // The two free subquadrants of cell t: (qx ^ 1, qy) and (qx, qy ^ 1), t's being (qx, qy).
      const std::size_t cells = size / 2;
      if (!zero_two) swap_x.assign(cells, 0);
      const bool level_swap_x = zero_two && (choices_stream.at(static_cast<std::uint64_t>(L)) >> 63) != 0;
      for (std::size_t t = 0; t < cells && size + t < end; ++t) {
        if (!zero_two) swap_x[t] = static_cast<std::uint8_t>(choices.bits() >> 63);
        const bool x = zero_two ? level_swap_x : swap_x[t] != 0;
        place(size + t, (X[t] >> shift) ^ (x ? 1u : 0u), (Y[t] >> shift) ^ (x ? 0u : 1u), L, c);
      }
      for (std::size_t t = 0; t < cells && size + cells + t < end; ++t) {
        const bool x = zero_two ? level_swap_x : swap_x[t] != 0;
        place(size + cells + t, (X[t] >> shift) ^ (x ? 0u : 1u), (Y[t] >> shift) ^ (x ? 1u : 0u), L, c);
      }
    }
    size = end;
  }
}

}  // namespace detail
}  // namespace freqmc
