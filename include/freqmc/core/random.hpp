// SPDX-License-Identifier: MIT
// freqmc/core/random.hpp — a counter-based, splittable random number generator.
//
// Philox4x32-10 (J. K. Salmon, M. A. Moraes, R. O. Dror, D. E. Shaw, "Parallel
// random numbers: as easy as 1, 2, 3", SC 2011): a keyed bijection of 128-bit
// counters. A stream is named by (seed, realization, dimension, domain); value i of a
// stream is a pure function of those numbers, so realization 7 of a sweep
// is the same bits on any machine, compiler and thread count, and values can be
// drawn in any order. No std::*_distribution is used anywhere in freqmc (their
// output is implementation-defined).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "freqmc/core/error.hpp"

namespace freqmc {
namespace detail {

/// One Philox4x32 block: 10 rounds on `counter` under `key`.
inline std::array<std::uint32_t, 4> philox4x32_10(std::array<std::uint32_t, 4> counter,
                                                  std::array<std::uint32_t, 2> key) noexcept {
  // Multipliers and Weyl increments from Salmon et al. (2011), table 2.
  constexpr std::uint64_t kMul0 = 0xD2511F53u, kMul1 = 0xCD9E8D57u;
  constexpr std::uint32_t kWeyl0 = 0x9E3779B9u, kWeyl1 = 0xBB67AE85u;
  for (int round = 0; round < 10; ++round) {
    if (round > 0) {
      key[0] += kWeyl0;
      key[1] += kWeyl1;
    }
    const std::uint64_t p0 = kMul0 * counter[0];
    const std::uint64_t p1 = kMul1 * counter[2];
    counter = {static_cast<std::uint32_t>(p1 >> 32) ^ counter[1] ^ key[0],
               static_cast<std::uint32_t>(p1),
               static_cast<std::uint32_t>(p0 >> 32) ^ counter[3] ^ key[1],
               static_cast<std::uint32_t>(p0)};
  }
  return counter;
}

/// The high 64 bits of the 128-bit product a·b; the low ones go to `low`.
inline std::uint64_t multiply_high(std::uint64_t a, std::uint64_t b, std::uint64_t& low) noexcept {
#if defined(__SIZEOF_INT128__)
  __extension__ typedef unsigned __int128 uint128;
  const uint128 product = static_cast<uint128>(a) * b;
  low = static_cast<std::uint64_t>(product);
  return static_cast<std::uint64_t>(product >> 64);
#else
  const std::uint64_t a0 = a & 0xFFFFFFFFu, a1 = a >> 32, b0 = b & 0xFFFFFFFFu, b1 = b >> 32;
  const std::uint64_t p00 = a0 * b0, p01 = a0 * b1, p10 = a1 * b0, p11 = a1 * b1;
  const std::uint64_t middle = (p00 >> 32) + (p01 & 0xFFFFFFFFu) + (p10 & 0xFFFFFFFFu);
  low = (middle << 32) | (p00 & 0xFFFFFFFFu);
  return p11 + (p01 >> 32) + (p10 >> 32) + (middle >> 32);
#endif
}

}  // namespace detail

/// What a stream is for. Streams of different domains never share bits, whatever
/// their seeds: a random shift drawn for realization r is independent of the pattern
/// it shifts even when both use the same seed.
enum class StreamDomain : std::uint8_t {
  pattern = 0,    ///< point coordinates, permutations, jitter
  shift = 1,      ///< toroidal (Cranley–Patterson) shifts
  integrand = 2,  ///< random integrands (coefficients, phases)
};

/// The random stream named by (seed, realization, dimension, domain). Value `index`
/// is random access: `bits(index)` depends on nothing but these numbers. Philox's key
/// is the seed; its 128-bit counter holds the index (40 bits: 2^40 values per
/// stream), the realization (48 bits), the dimension (32 bits) and the domain (8 bits).
class RandomStream {
 public:
  static constexpr std::uint64_t max_realization = (std::uint64_t{1} << 48) - 1;
  static constexpr std::uint64_t max_index = (std::uint64_t{1} << 40) - 1;

  RandomStream(std::uint64_t seed, std::uint64_t realization, std::uint32_t dimension = 0,
               StreamDomain domain = StreamDomain::pattern)
      : seed_(seed), realization_(realization), dimension_(dimension), domain_(domain) {
    if (realization > max_realization) fail_realization(realization);
  }

  /// 64 random bits, value `index` ≤ max_index of the stream (unchecked, FREQMC_ASSERT:
  /// past max_index the counter wraps; checked_bits() throws instead).
  std::uint64_t bits(std::uint64_t index) const {
    FREQMC_ASSERT(index <= max_index);
    const std::uint64_t block = index >> 1;
    const auto high = static_cast<std::uint32_t>((realization_ >> 32) & 0xFFFFu) |
                      static_cast<std::uint32_t>(((block >> 32) & 0x7Fu) << 16) |
                      (static_cast<std::uint32_t>(domain_) << 24);
    const auto out = detail::philox4x32_10(
        {static_cast<std::uint32_t>(block), dimension_, static_cast<std::uint32_t>(realization_), high},
        {static_cast<std::uint32_t>(seed_), static_cast<std::uint32_t>(seed_ >> 32)});
    const std::size_t half = static_cast<std::size_t>(index & 1u) * 2;
    return (std::uint64_t{out[half]} << 32) | out[half + 1];
  }

  /// bits(index); throws for index > max_index.
  std::uint64_t checked_bits(std::uint64_t index) const {
    if (index > max_index) detail::fail("random stream value index ", index, " is past the stream's last, 2^40 − 1");
    return bits(index);
  }

  /// A double uniform on [0, 1): the top 53 bits of `bits(index)` times 2^-53.
  double uniform(std::uint64_t index) const {
    return static_cast<double>(bits(index) >> 11) * 0x1.0p-53;
  }

  std::uint64_t seed() const noexcept { return seed_; }
  std::uint64_t realization() const noexcept { return realization_; }
  std::uint32_t dimension() const noexcept { return dimension_; }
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
  explicit RandomSequence(RandomStream stream, std::uint64_t first = 0) : stream_(stream), next_(first) {
    if (first > RandomStream::max_index)
      detail::fail("a random sequence's first value ", first, " is past the stream's last, 2^40 − 1");
  }

  std::uint64_t bits() { return stream_.bits(take()); }
  double uniform() { return stream_.uniform(take()); }

  /// An integer uniform on [0, n), n ≥ 1, without bias: Lemire's multiply-shift
  /// with rejection (D. Lemire, "Fast random integer generation in an interval",
  /// ACM TOMACS 29(1), 2019).
  std::uint64_t below(std::uint64_t n) {
    if (n == 0) detail::fail("below(n) draws from [0, n), which is empty for n = 0");
    const std::uint64_t threshold = (0 - n) % n;  // 2^64 mod n
    for (;;) {
      std::uint64_t low = 0;
      const std::uint64_t high = detail::multiply_high(bits(), n, low);
      if (low >= threshold) return high;
    }
  }

  /// The index of the next value to be read (max_index + 1 once the stream is used up).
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
