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
//     bit per elementary interval of level L − 1 saying which half its point occupies,
//     rebuilt once per level, and read bucket by bucket so that it stays in the L1
//     cache (Pmj02Walks below). O(L) per point.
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

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "freqmc/sequences/bits.hpp"
#include "freqmc/sequences/config.hpp"
#include "freqmc/sequences/large_pages.hpp"
#include "freqmc/sequences/philox.hpp"
#include "freqmc/sequences/philox_blocks.hpp"

#if defined(__AVX2__)
#include <immintrin.h>
#endif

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

/// Arrays of coordinates (and the rankings of them): large, and stored to at random
/// places, so on huge pages where the OS gives them (large_pages.hpp).
using PmjCoordinates = std::vector<std::uint64_t, LargePageAllocator<std::uint64_t>>;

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

/// PMJ02's strata at level L (M = L − 1, subquadrants of 2^c × 2^c): the walks of the
/// header comment for the new points [size, end), size = 2^M, whose partners are the
/// prefix points t < size (L odd: point size + t is diagonally opposite t) or t < size/2
/// (L even: points size + t and size + size/2 + t in the two other subquadrants of t's
/// cell, `swap_x` saying which takes t's x neighbour).
///
/// Each walk step reads one bit per elementary interval [a/2^s, (a+1)/2^s) ×
/// [b/2^(M−s), (b+1)/2^(M−s)) of level M: which half (along x for the shapes s ∈ [c, M]
/// of the x walk, along y for s ∈ [0, M − c] of the y walk) its one prefix point
/// occupies, i.e. that point's digit s + 1 of X or M − s + 1 of Y. The walk then takes
/// the other half. All the intervals the x walk of a point reads share the top c bits
/// of x with its subquadrant, so with the prefix sorted by x and cut into 2^p buckets
/// by the top p < c bits of x, a bucket's points (recorded) and its partners' new
/// points (walked) use only that bucket's share of the bits, 2^(M−p) per shape: with
/// p = M − 13 the shares of all shapes fit in the L1 cache (up to L = 29; beyond, p
/// stays below c and the shares, 2^(M−c+1) bits per shape, fit in L2), where one table
/// over all of [0, 1)² (M + 1 shapes of 2^M bits: 5.5 MiB at M = 21) misses L2 on
/// nearly every bit from M ≈ 18 on. Likewise for y. The bits read are those of the
/// one table; the strata are the same. The sort is free: the prefix, a (0, M, 2)-net,
/// has one point per x stratum of width 2^−M, whose index is the point's rank.
/// O(L) per point, and the working set of each bucket stays in L1.
class Pmj02Walks {
 public:
  /// The x strata (L bits) of the new points into X[size … end), the y strata into
  /// Y[size … end); X[0 … size), Y[0 … size) are the prefix (kPmjBits-bit integers).
  void run(int L, bool swap_x, std::size_t size, std::size_t end, PmjCoordinates& X,
           PmjCoordinates& Y) {
    M_ = L - 1;
    c_ = (L + 1) / 2;
    int p = M_ - kSpan;
    if (p > c_ - 1) p = c_ - 1;
    if (p < 0) p = 0;
    p_ = p;
    size_ = size;
    end_ = end;
    swap_x_ = swap_x;
    odd_ = L % 2 == 1;
    ranked_.resize(size);
    const int shapes = M_ - c_ + 1;  // either walk's shape count
    words_ = M_ - p_ < 5 ? 1 : std::size_t{1} << (M_ - p_ - 5);
    table_.resize(static_cast<std::size_t>(shapes) * words_);
    walk_axis(0, X, Y);
    walk_axis(1, X, Y);
  }

 private:
  // The shares of a bucket: 2^kSpan bits per shape (16 KiB for the M − c + 1 ≤ 16
  // shapes of a walk), below the 32 KiB of a typical L1 data cache.
  static constexpr int kSpan = 13;
  // Points walked together, shape after shape.
  static constexpr std::size_t kBatch = 256;
  // How far ahead the ranking asks for the lines it will store to.
  static constexpr std::size_t kAhead = 32;
  static void prefetch_for_write(const void* address) noexcept {
#if defined(__GNUC__) || defined(__clang__)
    __builtin_prefetch(address, 1);
#else
    (void)address;
#endif
  }

  // An entry of the prefix ranked by one axis (its rank is its place): the point's
  // index (bits 32 …), its digit M + 1 on that axis (bit 31), and the top 31 bits of its
  // other coordinate (bits 0 … 30), of which the level reads at most c ≤ 16.
  static std::uint64_t other_head(std::uint64_t entry, int k) noexcept { return (entry & 0x7FFFFFFFu) >> (31 - k); }
  static std::uint64_t own_digit(std::uint64_t entry) noexcept { return (entry >> 31) & 1u; }

  // axis 0: the x walk, buckets by x; axis 1: the y walk, buckets by y.
  void walk_axis(int axis, PmjCoordinates& X, PmjCoordinates& Y) {
    const PmjCoordinates& key_axis = axis == 0 ? X : Y;
    // The prefix sorted by that axis: a (0, M, 2)-net has one point in each of the 2^M
    // strata of width 2^−M, so point i goes to the rank of its stratum, and bucket k
    // (the top p bits) is ranks [k·2^(M−p), (k+1)·2^(M−p)).
    const PmjCoordinates& other_axis = axis == 0 ? Y : X;
    const int rank_shift = kPmjBits - M_;
    for (std::size_t i = 0; i < size_; ++i) {
      // The ranks are a permutation: random stores, their lines asked for ahead.
      if (i + kAhead < size_) prefetch_for_write(&ranked_[static_cast<std::size_t>(key_axis[i + kAhead] >> rank_shift)]);
      const auto at = static_cast<std::size_t>(key_axis[i] >> rank_shift);
      ranked_[at] = (static_cast<std::uint64_t>(i) << 32) | (((key_axis[i] >> (rank_shift - 1)) & 1u) << 31) |
                    (other_axis[i] >> (kPmjBits - 31));
    }
    const std::size_t buckets = std::size_t{1} << p_, span = size_ >> p_;
    const std::size_t partners = odd_ ? size_ : size_ / 2;
    for (std::size_t k = 0; k < buckets; ++k) {
      std::fill(table_.begin(), table_.end(), std::uint32_t{0});
      const std::size_t first = k * span, last = first + span;
      axis == 0 ? record_x(first, last) : record_y(first, last);
      // The new points of the bucket's partners, walked kBatch at a time.
      std::size_t n = 0;
      for (std::size_t e = first; e < last; ++e) {
        const auto t = static_cast<std::size_t>(ranked_[e] >> 32);
        if (t >= partners) continue;
        // The subquadrant of t: the top c ≤ M + 1 bits of rank and digit M + 1, and of the other.
        const std::uint64_t own = ((static_cast<std::uint64_t>(e) << 1) | own_digit(ranked_[e])) >> (M_ + 1 - c_);
        const std::uint64_t other = other_head(ranked_[e], c_);
        const std::uint64_t qx = axis == 0 ? own : other, qy = axis == 0 ? other : own;
        if (odd_) {
          n = push(n, size_ + t, qx ^ 1u, qy ^ 1u, axis, X, Y);
        } else {
          // The two free subquadrants of t's cell: (qx ^ 1, qy) and (qx, qy ^ 1).
          const std::uint64_t fx = swap_x_ ? 1u : 0u;
          n = push(n, size_ + t, qx ^ fx, qy ^ (fx ^ 1u), axis, X, Y);
          n = push(n, size_ + partners + t, qx ^ (fx ^ 1u), qy ^ fx, axis, X, Y);
        }
      }
      flush(n, axis, X, Y);
    }
  }

  // Adds new point j in subquadrant (qx, qy) to the batch of n; a full batch is walked.
  std::size_t push(std::size_t n, std::size_t j, std::uint64_t qx, std::uint64_t qy, int axis,
                   PmjCoordinates& X, PmjCoordinates& Y) {
    if (j >= end_) return n;
    // Its stratum is stored at X[j] or Y[j] after the batch's walks: a random store
    // whose line is asked for now.
    prefetch_for_write(axis == 0 ? &X[j] : &Y[j]);
    point_[n] = j;
    walked_[n] = static_cast<std::uint32_t>(axis == 0 ? qx : qy);  // the walk's value, c bits to L
    fixed_[n] = static_cast<std::uint32_t>(axis == 0 ? qy : qx);   // the other coordinate's c bits
    if (++n < kBatch) return n;
    flush(n, axis, X, Y);
    return 0;
  }

  // Walks the batch, shape after shape (the points' steps are independent, so the
  // loads of one shape overlap), then stores the strata.
  void flush(std::size_t n, int axis, PmjCoordinates& X, PmjCoordinates& Y) {
    const std::size_t whole = std::min(kBatch, (n + 7) / 8 * 8);  // whole vectors of 8
    for (std::size_t i = n; i < whole; ++i) walked_[i] = fixed_[i] = 0;
    if (axis == 0) {
      // x walk: refining x through shapes c … M while y coarsens to its top M − s bits.
      for (int s = c_; s <= M_; ++s)
        walk_shape(n, &table_[static_cast<std::size_t>(s - c_) * words_], c_ - (M_ - s), s - p_);
      for (std::size_t i = 0; i < n; ++i) X[point_[i]] = walked_[i];
    } else {
      // y walk: refining y through shapes M − c … 0 while x coarsens to its top s bits.
      for (int s = M_ - c_; s >= 0; --s)
        walk_shape(n, &table_[static_cast<std::size_t>(s) * words_], c_ - s, M_ - s - p_);
      for (std::size_t i = 0; i < n; ++i) Y[point_[i]] = walked_[i];
    }
  }

  // One step of n walks through a shape's share: v (the walked coordinate) and w (the
  // other one's c bits, coarsened by `coarse`) name the interval, bit (w >> coarse) <<
  // low | (v mod 2^low); v becomes 2v + 1 − bit, its free half.
  void walk_shape(std::size_t n, const std::uint32_t* shape, int coarse, int low) noexcept {
    const std::uint32_t mask = (std::uint32_t{1} << low) - 1;
#if defined(__AVX2__)
    // Eight walks per gather of their words.
    const __m256i vmask = _mm256_set1_epi32(static_cast<int>(mask)), one = _mm256_set1_epi32(1),
                  thirty_one = _mm256_set1_epi32(31);
    const __m128i vcoarse = _mm_cvtsi32_si128(coarse), vlow = _mm_cvtsi32_si128(low);
    const int* words = reinterpret_cast<const int*>(shape);
    for (std::size_t i = 0; i < n; i += 8) {
      __m256i v = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(walked_ + i));
      const __m256i w = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(fixed_ + i));
      const __m256i local =
          _mm256_or_si256(_mm256_sll_epi32(_mm256_srl_epi32(w, vcoarse), vlow), _mm256_and_si256(v, vmask));
      const __m256i word = _mm256_i32gather_epi32(words, _mm256_srli_epi32(local, 5), 4);
      const __m256i bit = _mm256_and_si256(_mm256_srlv_epi32(word, _mm256_and_si256(local, thirty_one)), one);
      v = _mm256_add_epi32(_mm256_add_epi32(v, v), _mm256_xor_si256(bit, one));
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(walked_ + i), v);
    }
#else
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint32_t v = walked_[i], local = ((fixed_[i] >> coarse) << low) | (v & mask);
      walked_[i] = 2 * v + (1u ^ ((shape[local >> 5] >> (local & 31)) & 1u));
    }
#endif
  }

  // The bucket's share of shape s is words_ 32-bit words, bit (b << (s − p)) | (a mod
  // 2^(s−p)) for interval (a, b) of an x shape s ∈ [c, M] (from c), bit (a << (M − s −
  // p)) | (b mod 2^(M−s−p)) for a y shape s ∈ [0, M − c].
  //
  // The prefix points of ranks [first, last) (a bucket) by x. Shape s ∈ [c, M] groups
  // 2^(M−s) consecutive ranks by their top s bits of x, and the group's digit s + 1 of x
  // is 0 in its first half and 1 in its second (bit M − s − 1 of the rank): only the
  // second half's bits are set. Shape M's digit, M + 1, is below the rank: from X.
  void record_x(std::size_t first, std::size_t last) noexcept {
    for (int s = c_; s <= M_; ++s) {
      const int low = s - p_;
      const std::uint64_t mask = (std::uint64_t{1} << low) - 1;
      std::uint32_t* shape = &table_[static_cast<std::size_t>(s - c_) * words_];
      if (s == M_) {
        for (std::size_t r = first; r < last; ++r) {
          const std::uint64_t local = r & mask;
          shape[local >> 5] |= static_cast<std::uint32_t>(own_digit(ranked_[r]) << (local & 31));
        }
        continue;
      }
      record_second_halves(first, last, M_ - s - 1, low, shape);
    }
  }
  // By y: shape s ∈ [0, M − c] groups 2^s ranks by their top M − s bits of y, digit
  // M − s + 1 being bit s − 1 of the rank; shape 0's, M + 1, from Y.
  void record_y(std::size_t first, std::size_t last) noexcept {
    for (int s = 0; s <= M_ - c_; ++s) {
      const int low = M_ - s - p_;
      const std::uint64_t mask = (std::uint64_t{1} << low) - 1;
      std::uint32_t* shape = &table_[static_cast<std::size_t>(s) * words_];
      if (s == 0) {
        for (std::size_t r = first; r < last; ++r) {
          const std::uint64_t local = r & mask;
          shape[local >> 5] |= static_cast<std::uint32_t>(own_digit(ranked_[r]) << (local & 31));
        }
        continue;
      }
      record_second_halves(first, last, s - 1, low, shape);
    }
  }
  // Both: the ranks of [first, last) in groups of 2^(k+1) (the group of rank r is its
  // bits above k; first is a multiple of the group), the second half of each group (bit
  // k of the rank set) setting bit (the top k + 1 bits of the other coordinate) << low
  // | (the group mod 2^low). One loop over the second halves' ranks, q → r (no loop
  // per group, which is one rank long for k = 0).
  void record_second_halves(std::size_t first, std::size_t last, int k, int low, std::uint32_t* shape) noexcept {
    const std::uint64_t mask = (std::uint64_t{1} << low) - 1;
    const std::size_t half = std::size_t{1} << k;
    for (std::size_t q = 0; q < (last - first) / 2; ++q) {
      const std::size_t r = first + ((q >> k) << (k + 1)) + half + (q & (half - 1));
      const std::uint64_t local = (other_head(ranked_[r], k + 1) << low) | ((r >> (k + 1)) & mask);
      shape[local >> 5] |= std::uint32_t{1} << (local & 31);
    }
  }

  int M_ = 0, c_ = 0, p_ = 0;
  bool odd_ = true, swap_x_ = false;
  std::size_t size_ = 0, end_ = 0, words_ = 1;
  PmjCoordinates ranked_;   // the prefix ranked by the walk's axis (other_head)
  std::vector<std::uint32_t> table_;    // a bucket's share of every shape of the walk
  std::size_t point_[kBatch] = {};      // the batch: new points' indices,
  std::uint32_t walked_[kBatch] = {}, fixed_[kBatch] = {};  // walk values, other coordinates
};

/// PMJ02's construction, kept between calls: the points of (seed, realization) built
/// level by level as far as they are asked for — what a sweep's one pass over a
/// realization reads chunk by chunk (patterns::Pmj02Stream), in O(N) rather than one
/// construction per chunk. Point i does not depend on how far the sequence is built
/// (the header comment), so every extension gives the same points as one construction
/// of them all: those of pmj_generate(zero_two, seed, realization, …).
class Pmj02Sequence {
 public:
  /// @param seed the sequence's seed.
  /// @param realization its realization, ≤ 2^48 − 1.
  /// @param x_storage arrays whose memory the coordinates take (their contents are
  ///        dropped): a caller's buffers, reused.
  /// @param y_storage the same for y.
  Pmj02Sequence(std::uint64_t seed, std::uint64_t realization, PmjCoordinates x_storage = {},
                PmjCoordinates y_storage = {}) noexcept
      : offsets_{seed, realization, 0}, choices_{seed, realization, 1}, X_(std::move(x_storage)), Y_(std::move(y_storage)) {
    X_.clear();
    Y_.clear();
  }

  /// How many points extend(count) builds in whole levels: the power of two ≥ count.
  static std::size_t whole_levels_of(std::size_t count) noexcept {
    std::size_t n = count;
    while ((n & (n - 1)) != 0) n += n & (0 - n);  // its lowest set bit added, until one is left
    return n;
  }

  /// Builds the points up to index count − 1, 1 ≤ count ≤ 2^32, if they are not built yet:
  /// level after level, whole levels (the sequence then holds whole_levels_of(count)),
  /// or with whole_levels false the last level only as far as count.
  void extend(std::size_t count, bool whole_levels = true) {
    FREQMC_ASSERT(count >= 1 && count <= (std::size_t{1} << kPmjMaxLevel));
    if (count <= X_.size()) return;
    const std::size_t target = whole_levels ? whole_levels_of(count) : count;
    X_.reserve(target);
    Y_.reserve(target);
    if (X_.empty()) {
      X_.assign(1, offsets_.at(0) >> (64 - kPmjBits));
      Y_.assign(1, offsets_.at(1) >> (64 - kPmjBits));
    }
    for (std::size_t size = X_.size(); size < count; size = X_.size()) {
      // A level never resumes: a partial one (whole_levels false) is the last. The
      // prefix of 2^(L−1) points is extended to level L.
      FREQMC_ASSERT((size & (size - 1)) == 0);
      const int L = trailing_zeros64(size) + 1;
      const std::size_t end = whole_levels || count >= 2 * size ? 2 * size : count;
      X_.resize(end);
      Y_.resize(end);
      // The balanced choice, once per even level: x neighbour of t for every t, or y.
      const bool swap_x = L % 2 == 0 && (choices_.at(static_cast<std::uint64_t>(L)) >> 63) != 0;
      walks_.run(L, swap_x, size, end, X_, Y_);
      // Then the offsets inside the strata: values 2i and 2i + 1 of stream 0, block i,
      // made in SIMD lanes a chunk at a time (philox_blocks.hpp).
      const int jitter = kPmjBits - L;
      constexpr std::size_t kOffsetChunk = 256;
      std::uint64_t even[kOffsetChunk], odd[kOffsetChunk];
      for (std::size_t i = size; i < end; i += kOffsetChunk) {
        const std::size_t n = std::min(kOffsetChunk, end - i);
        stream_blocks(offsets_.seed, offsets_.realization, offsets_.dimension, StreamDomain::pattern, i, n, even, odd);
        for (std::size_t j = 0; j < n; ++j) {
          X_[i + j] = (X_[i + j] << jitter) | (even[j] >> (64 - jitter));
          Y_[i + j] = (Y_[i + j] << jitter) | (odd[j] >> (64 - jitter));
        }
      }
    }
  }
  /// Starts over with (seed, realization), nothing built, keeping the memory (the
  /// coordinates' and the walks' arrays).
  void restart(std::uint64_t seed, std::uint64_t realization) noexcept {
    offsets_ = {seed, realization, 0};
    choices_ = {seed, realization, 1};
    X_.clear();
    Y_.clear();
  }
  /// The points built so far.
  std::size_t size() const noexcept { return X_.size(); }
  /// Point i < size() as kPmjBits-bit integers: (x(i), y(i))·2^−53.
  std::uint64_t x(std::size_t i) const noexcept { return X_[i]; }
  std::uint64_t y(std::size_t i) const noexcept { return Y_[i]; }
  /// The coordinates, moved out into X and Y; the sequence is then empty.
  void take(PmjCoordinates& X, PmjCoordinates& Y) noexcept {
    X = std::move(X_);
    Y = std::move(Y_);
    X_.clear();
    Y_.clear();
  }

 private:
  StreamCursor offsets_, choices_;
  PmjCoordinates X_, Y_;  // the points built: a prefix of 2^level points, or (the last) part of a level
  Pmj02Walks walks_;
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
                         PmjCoordinates& X, PmjCoordinates& Y) {
  FREQMC_ASSERT(count >= 1 && count <= (std::size_t{1} << kPmjMaxLevel));
  if (variant == PmjVariant::zero_two) {
    Pmj02Sequence sequence(seed, realization, std::move(X), std::move(Y));
    sequence.extend(count, false);
    sequence.take(X, Y);
    return;
  }
  const StreamCursor offsets{seed, realization, 0};
  StreamCursor choices{seed, realization, 1};
  X.assign(count, 0);
  Y.assign(count, 0);
  X[0] = offsets.at(0) >> (64 - kPmjBits);
  Y[0] = offsets.at(1) >> (64 - kPmjBits);
  std::size_t size = 1;  // points placed, 2^(L−1) at the start of level L

  OccupiedStrata strata;
  std::vector<std::uint8_t> swap_x;  // even levels: per cell, 1 when point 2·4^j + t is t's x neighbour
  // Point `index` in subquadrant (qx, qy) of the 2^c × 2^c grid of level L.
  auto place = [&](std::size_t index, std::uint64_t qx, std::uint64_t qy, int L, int c) {
    const int fine = L - c;  // the subquadrant spans 2^fine strata on each axis
    const std::uint64_t run = std::uint64_t{1} << fine;
    const std::uint64_t sx = strata.draw_free(0, qx << fine, run, choices);
    const std::uint64_t sy = strata.draw_free(1, qy << fine, run, choices);
    const int jitter = kPmjBits - L;
    const std::uint64_t ux = offsets.at(2 * index), uy = offsets.at(2 * index + 1);
    X[index] = (sx << jitter) | (ux >> (64 - jitter));
    Y[index] = (sy << jitter) | (uy >> (64 - jitter));
    strata.occupy(X[index], Y[index]);
  };

  for (int L = 1; size < count; ++L) {
    const int c = (L + 1) / 2;
    strata.reset(L);
    for (std::size_t i = 0; i < size; ++i) strata.occupy(X[i], Y[i]);
    const int shift = kPmjBits - c;
    const std::size_t end = count < 2 * size ? count : 2 * size;
    if (L % 2 == 1) {
      // Diagonal step: 4^j + t opposite t in t's cell of the 2^(c−1) grid.
      for (std::size_t t = 0; size + t < end; ++t)
        place(size + t, (X[t] >> shift) ^ 1u, (Y[t] >> shift) ^ 1u, L, c);
    } else {
      // The two free subquadrants of cell t: (qx ^ 1, qy) and (qx, qy ^ 1), t's being (qx, qy).
      const std::size_t cells = size / 2;
      swap_x.assign(cells, 0);
      for (std::size_t t = 0; t < cells && size + t < end; ++t) {
        swap_x[t] = static_cast<std::uint8_t>(choices.bits() >> 63);
        const bool x = swap_x[t] != 0;
        place(size + t, (X[t] >> shift) ^ (x ? 1u : 0u), (Y[t] >> shift) ^ (x ? 0u : 1u), L, c);
      }
      for (std::size_t t = 0; t < cells && size + cells + t < end; ++t) {
        const bool x = swap_x[t] != 0;
        place(size + cells + t, (X[t] >> shift) ^ (x ? 0u : 1u), (Y[t] >> shift) ^ (x ? 1u : 0u), L, c);
      }
    }
    size = end;
  }
}

}  // namespace detail
}  // namespace freqmc
