// SPDX-License-Identifier: MIT
// freqmc/core/random.hpp — a counter-based, splittable random number generator.
//
// Philox4x32-10 (sequences/philox.hpp: J. K. Salmon, M. A. Moraes, R. O. Dror,
// D. E. Shaw, "Parallel random numbers: as easy as 1, 2, 3", SC 2011), with checked
// arguments. A stream is named by (seed, realization, dimension, domain); value i of
// a stream is a pure function of those numbers, so realization 7 of a sweep is the
// same bits on any machine, compiler and thread count, and values can be drawn in any
// order. No std::*_distribution is used anywhere in freqmc (their
// output is implementation-defined).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "freqmc/core/error.hpp"
#include "freqmc/sequences/philox.hpp"

namespace freqmc {

/// The random stream named by (seed, realization, dimension, domain). Value `index`
/// is random access: `bits(index)` depends on nothing but these numbers. Philox's key
/// is the seed; its 128-bit counter holds the index (40 bits: 2^40 values per
/// stream), the realization (48 bits), the dimension (32 bits) and the domain (8 bits).
class RandomStream {
 public:
/// The largest realization a stream can name, 2^48 − 1.
  static constexpr std::uint64_t max_realization = detail::kMaxStreamRealization;
/// The last value index of a stream, 2^40 − 1.
  static constexpr std::uint64_t max_index = detail::kMaxStreamIndex;

/// The stream (seed, realization, dimension, domain).
/// @param seed Philox's key.
/// @param realization the realization r of a sweep.
/// @param dimension the dimension (or any other use) the stream is for.
/// @param domain what the stream is for; streams of different domains share no bits.
/// @pre realization ≤ max_realization = 2^48 − 1 (throws freqmc::invalid_argument).
  RandomStream(std::uint64_t seed, std::uint64_t realization, std::uint32_t dimension = 0,
               StreamDomain domain = StreamDomain::pattern)
      : seed_(seed), realization_(realization), dimension_(dimension), domain_(domain) {
    if (realization > max_realization) fail_realization(realization);
  }

  /// 64 random bits, value `index` ≤ max_index of the stream (unchecked, FREQMC_ASSERT:
  /// past max_index the counter wraps; checked_bits() throws instead).
  /// @param index the value's index i.
  /// @pre index ≤ max_index (FREQMC_ASSERT).
  /// @return value i of the stream.
  std::uint64_t bits(std::uint64_t index) const FREQMC_NOEXCEPT {
    return detail::stream_bits(seed_, realization_, dimension_, domain_, index);
  }

  /// bits(index); throws for index > max_index.
  /// @param index the value's index i.
  /// @pre index ≤ max_index (throws freqmc::invalid_argument).
  /// @return value i of the stream.
  std::uint64_t checked_bits(std::uint64_t index) const {
    if (index > max_index) detail::fail("random stream value index ", index, " is past the stream's last, 2^40 − 1");
    return bits(index);
  }

  /// A double uniform on [0, 1): the top 53 bits of `bits(index)` times 2^-53.
  /// @param index the value's index i.
  /// @pre index ≤ max_index (FREQMC_ASSERT).
  /// @return ⌊bits(i) / 2^11⌋ · 2^−53.
  double uniform(std::uint64_t index) const FREQMC_NOEXCEPT { return detail::uniform_from_bits(bits(index)); }

  /// @return the seed.
  std::uint64_t seed() const noexcept { return seed_; }
  /// @return the realization.
  std::uint64_t realization() const noexcept { return realization_; }
  /// @return the dimension.
  std::uint32_t dimension() const noexcept { return dimension_; }
  /// @return the domain.
  StreamDomain domain() const noexcept { return domain_; }

 private:
  [[noreturn]] static void fail_realization(std::uint64_t realization);

  std::uint64_t seed_;
  std::uint64_t realization_;
  std::uint32_t dimension_;
  StreamDomain domain_;
};

inline void RandomStream::fail_realization(std::uint64_t realization) {
  detail::fail("realization ", realization, " exceeds the largest a stream can name, 2^48 − 1");
}

/// Sequential reader of a RandomStream, for algorithms that consume a variable
/// number of values (rejection). Deterministic: the same stream gives the same
/// sequence. It reads values first, first + 1, … up to RandomStream::max_index and
/// refuses to read past it (the counter would wrap to value 0).
class RandomSequence {
 public:
  /// @param stream the stream read.
  /// @param first the index of the first value read.
  /// @pre first ≤ RandomStream::max_index (throws freqmc::invalid_argument).
  explicit RandomSequence(RandomStream stream, std::uint64_t first = 0) : stream_(stream), next_(first) {
    if (first > RandomStream::max_index)
      detail::fail("a random sequence's first value ", first, " is past the stream's last, 2^40 − 1");
  }

  /// The next value's 64 bits.
  /// @pre position() ≤ RandomStream::max_index (throws freqmc::invalid_argument).
  /// @return the stream's bits(position()); position() advances by one.
  std::uint64_t bits() { return stream_.bits(take()); }
  /// The next value as a double uniform on [0, 1).
  /// @pre position() ≤ RandomStream::max_index (throws freqmc::invalid_argument).
  /// @return the stream's uniform(position()); position() advances by one.
  double uniform() { return stream_.uniform(take()); }

  /// An integer uniform on [0, n), n ≥ 1, without bias: Lemire's multiply-shift
  /// with rejection (D. Lemire, "Fast random integer generation in an interval",
  /// ACM TOMACS 29(1), 2019).
  /// @param n the number of outcomes.
  /// @pre n ≥ 1 (throws freqmc::invalid_argument).
  /// @pre the stream has values left for the draws it takes, fewer than 2 expected
  ///      (throws freqmc::invalid_argument).
  /// @return an integer in [0, n).
  std::uint64_t below(std::uint64_t n) {
    if (n == 0) detail::fail("below(n) draws from [0, n), which is empty for n = 0");
    return detail::bounded_draw(n, [this] { return bits(); });
  }

  /// The index of the next value to be read (max_index + 1 once the stream is used up).
  /// @return the index.
  std::uint64_t position() const noexcept { return next_; }

 private:
  std::uint64_t take() {
    if (next_ > RandomStream::max_index)
      detail::fail("a random sequence read past its stream's last value, 2^40 − 1 (stream seed ", stream_.seed(),
                   ", realization ", stream_.realization(), ", dimension ", stream_.dimension(), ")");
    return next_++;
  }

  RandomStream stream_;
  std::uint64_t next_;
};

}  // namespace freqmc
