// SPDX-License-Identifier: MIT
// freqmc/sequences/philox.hpp — Philox4x32-10, the counter-based generator every
// random stream of freqmc draws from, and the unbiased bounded draw.
//
// Philox4x32-10 (J. K. Salmon, M. A. Moraes, R. O. Dror, D. E. Shaw, "Parallel random
// numbers: as easy as 1, 2, 3", SC 2011) is a keyed bijection of 128-bit counters. A
// stream is named by (seed, realization, dimension, domain): the key is the seed, the
// counter holds the value's index (40 bits), the realization (48 bits), the dimension
// (32 bits) and the domain (8 bits). Value i of a stream is a pure function of these
// numbers: the same bits on any machine, compiler and thread count, in any order.
// core/random.hpp wraps it in checked classes (RandomStream, RandomSequence).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "freqmc/sequences/bits.hpp"
#include "freqmc/sequences/config.hpp"

namespace freqmc {

/// What a stream is for. Streams of different domains never share bits, whatever
/// their seeds: a random shift drawn for realization r is independent of the pattern
/// it shifts even when both use the same seed.
enum class StreamDomain : std::uint8_t {
  pattern = 0,    ///< point coordinates, permutations, jitter
  shift = 1,      ///< toroidal (Cranley–Patterson) shifts
  integrand = 2,  ///< random integrands (coefficients, phases)
};

namespace detail {

/// Philox4x32's multipliers and Weyl increments (Salmon et al. 2011, table 2).
inline constexpr std::uint32_t kPhiloxMul0 = 0xD2511F53u, kPhiloxMul1 = 0xCD9E8D57u;
inline constexpr std::uint32_t kPhiloxWeyl0 = 0x9E3779B9u, kPhiloxWeyl1 = 0xBB67AE85u;

/// One Philox4x32 block: 10 rounds on `counter` under `key`.
FREQMC_HOST_DEVICE inline std::array<std::uint32_t, 4> philox4x32_10(std::array<std::uint32_t, 4> counter,
                                                                     std::array<std::uint32_t, 2> key) noexcept {
  for (int round = 0; round < 10; ++round) {
    if (round > 0) {
      key[0] += kPhiloxWeyl0;
      key[1] += kPhiloxWeyl1;
    }
    const std::uint64_t p0 = std::uint64_t{kPhiloxMul0} * counter[0];
    const std::uint64_t p1 = std::uint64_t{kPhiloxMul1} * counter[2];
    counter = {static_cast<std::uint32_t>(p1 >> 32) ^ counter[1] ^ key[0],
               static_cast<std::uint32_t>(p1),
               static_cast<std::uint32_t>(p0 >> 32) ^ counter[3] ^ key[1],
               static_cast<std::uint32_t>(p0)};
  }
  return counter;
}

/// The largest realization and value index a stream can name (48 and 40 bits).
inline constexpr std::uint64_t kMaxStreamRealization = (std::uint64_t{1} << 48) - 1;
inline constexpr std::uint64_t kMaxStreamIndex = (std::uint64_t{1} << 40) - 1;

/// Word 3 of block `block`'s counter: the realization's high 16 bits, the block's bits
/// 32 … 38 and the domain.
FREQMC_HOST_DEVICE inline std::uint32_t stream_high_word(std::uint64_t realization, StreamDomain domain,
                                                         std::uint64_t block) noexcept {
  return static_cast<std::uint32_t>((realization >> 32) & 0xFFFFu) |
         static_cast<std::uint32_t>(((block >> 32) & 0x7Fu) << 16) | (static_cast<std::uint32_t>(domain) << 24);
}

/// The four 32-bit words of block `block` ≤ 2^39 − 1 of the stream (seed, realization ≤
/// 2^48 − 1, dimension, domain): value 2·block is words 0 and 1, value 2·block + 1
/// words 2 and 3.
FREQMC_HOST_DEVICE inline std::array<std::uint32_t, 4> stream_words(std::uint64_t seed, std::uint64_t realization,
                                                                    std::uint32_t dimension, StreamDomain domain,
                                                                    std::uint64_t block) noexcept {
  return philox4x32_10({static_cast<std::uint32_t>(block), dimension, static_cast<std::uint32_t>(realization),
                        stream_high_word(realization, domain, block)},
                       {static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32)});
}

/// 64 random bits: value `index` ≤ 2^40 − 1 of the stream (seed, realization ≤ 2^48 − 1,
/// dimension, domain). Higher bits of index and realization are not part of the
/// counter (FREQMC_ASSERT): callers check them where they come from user input.
FREQMC_HOST_DEVICE inline std::uint64_t stream_bits(std::uint64_t seed, std::uint64_t realization,
                                                    std::uint32_t dimension, StreamDomain domain,
                                                    std::uint64_t index) FREQMC_NOEXCEPT {
  FREQMC_ASSERT(index <= kMaxStreamIndex && realization <= kMaxStreamRealization);
  const auto out = stream_words(seed, realization, dimension, domain, index >> 1);
  const std::size_t half = static_cast<std::size_t>(index & 1u) * 2;
  return (std::uint64_t{out[half]} << 32) | out[half + 1];
}

/// Values 2·block and 2·block + 1 of a stream (stream_bits), from one Philox call.
struct StreamBlock {
  std::uint64_t even;  ///< value 2·block
  std::uint64_t odd;   ///< value 2·block + 1
};
FREQMC_HOST_DEVICE inline StreamBlock stream_block(std::uint64_t seed, std::uint64_t realization, std::uint32_t dimension,
                                                   StreamDomain domain, std::uint64_t block) FREQMC_NOEXCEPT {
  FREQMC_ASSERT(block <= (kMaxStreamIndex >> 1) && realization <= kMaxStreamRealization);
  const auto out = stream_words(seed, realization, dimension, domain, block);
  return {(std::uint64_t{out[0]} << 32) | out[1], (std::uint64_t{out[2]} << 32) | out[3]};
}

/// A double uniform on [0, 1): the top 53 bits of a 64-bit word times 2^-53.
FREQMC_HOST_DEVICE constexpr double uniform_from_bits(std::uint64_t bits) noexcept {
  return static_cast<double>(bits >> 11) * 0x1.0p-53;
}

/// An integer uniform on [0, n), n ≥ 1, without bias, from the 64-bit words `next()`
/// returns: Lemire's multiply-shift with rejection (D. Lemire, "Fast random integer
/// generation in an interval", ACM TOMACS 29(1), 2019). Expected draws < 2.
template <class Next>
FREQMC_HOST_DEVICE std::uint64_t bounded_draw(std::uint64_t n, Next&& next) noexcept(noexcept(next())) {
  FREQMC_ASSERT(n >= 1);
  const std::uint64_t threshold = (0 - n) % n;  // 2^64 mod n
  for (;;) {
    std::uint64_t low = 0;
    const std::uint64_t high = multiply_high(next(), n, low);
    if (low >= threshold) return high;
  }
}

/// A stream read in order, for algorithms that consume a variable number of values
/// (rejection): at(i) is value i of stream (seed, realization, dimension, pattern),
/// bits() the next one. Unchecked (FREQMC_ASSERT): callers bound how many they read.
struct StreamCursor {
  std::uint64_t seed = 0;
  std::uint64_t realization = 0;
  std::uint32_t dimension = 0;
  std::uint64_t next = 0;

  FREQMC_HOST_DEVICE std::uint64_t at(std::uint64_t index) const FREQMC_NOEXCEPT {
    return stream_bits(seed, realization, dimension, StreamDomain::pattern, index);
  }
  FREQMC_HOST_DEVICE std::uint64_t bits() FREQMC_NOEXCEPT { return at(next++); }
  /// Uniform on [0, n), n ≥ 1 (bounded_draw).
  FREQMC_HOST_DEVICE std::uint64_t below(std::uint64_t n) FREQMC_NOEXCEPT {
    return bounded_draw(n, [this]() FREQMC_NOEXCEPT { return bits(); });
  }
};

}  // namespace detail
}  // namespace freqmc
