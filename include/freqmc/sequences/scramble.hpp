// SPDX-License-Identifier: MIT
// freqmc/sequences/scramble.hpp — base-2 randomizations of digital sequences, and the
// shuffled index.
//
// A 32-bit value x stands for the binary fraction 0.x_1 x_2 … x_32 (x_1 the most
// significant bit). Randomizations that keep a (t, m, s)-net a net with the same t:
// - a digital shift (x XOR s, one s per dimension);
// - Owen's nested uniform scrambling (A. B. Owen, "Randomly permuted (t,m,s)-nets
//   and (t,s)-sequences", 1995): digit k is flipped by a random bit that depends on
//   the digits above it, a fresh bit for every node of the binary tree of prefixes.
//   owen_scramble_exact() draws every node's bit from a 64-bit hash of (seed, node):
//   the hash stands in for the tree of independent bits.
//   owen_scramble_fast() is the hash-based approximation of S. Laine and T. Karras
//   ("Stratified sampling for stochastic transparency", EGSR 2011) in the improved
//   form of B. Burley ("Practical hash-based Owen scrambling", JCGT 9(4), 2020):
//   applied to the bit-reversed value, each step of the hash changes a bit only as a
//   function of the bits below it, i.e. of the digits above it: a nested scramble,
//   though not one with fully independent node bits.
// Digits below 2^-32 are filled with bits drawn from the same tree (the scrambled
// leaves' subtrees), so that randomized values are uniform on [0, 1) as doubles.
#pragma once

#include <cstdint>

#include "freqmc/sequences/bits.hpp"
#include "freqmc/sequences/config.hpp"
#include "freqmc/sequences/hash.hpp"

namespace freqmc {
namespace detail {

/// Burley's (2020, listing 5) improvement of the Laine–Karras hash: each step changes
/// bit k of x only as a function of bits 0 … k (multiplications by even constants
/// and the addition carry upward), so on bit-reversed values it is a nested scramble.
FREQMC_HOST_DEVICE constexpr std::uint32_t laine_karras_permutation(std::uint32_t x, std::uint32_t seed) noexcept {
  x ^= x * 0x3D20ADEAu;
  x += seed;
  x *= (seed >> 16) | 1u;
  x ^= x * 0x05526C56u;
  x ^= x * 0x53A22864u;
  return x;
}

/// The fast hash-based Owen scramble of a 32-bit fraction.
FREQMC_HOST_DEVICE inline std::uint32_t owen_scramble_fast(std::uint32_t x, std::uint32_t seed) noexcept {
  return reverse_bits(laine_karras_permutation(reverse_bits(x), seed));
}

/// Owen's nested uniform scramble with a random bit per node of the prefix tree:
/// digit k (k = 0 the most significant) is flipped by bit 63 of the hash of the node
/// (k, the k digits above it). 32 hashes: the reference the fast scramble is held to.
FREQMC_HOST_DEVICE constexpr std::uint32_t owen_scramble_exact(std::uint32_t x, std::uint64_t seed) noexcept {
  std::uint32_t out = x;
  for (int k = 0; k < 32; ++k) {
    // The node: a 1 above the k-digit prefix numbers every node of every level once.
    const std::uint64_t node = (std::uint64_t{1} << k) | (std::uint64_t{x} >> (32 - k));
    out ^= static_cast<std::uint32_t>(hash_combine(seed, node) >> 63) << (31 - k);
  }
  return out;
}

/// The 21 digits below 2^-32 of a scrambled value: drawn from the node under the
/// 32-digit leaf `x` of the tree named by `seed`.
FREQMC_HOST_DEVICE constexpr std::uint64_t scrambled_low_digits(std::uint32_t x, std::uint64_t seed) noexcept {
  return mix64(seed + 0xA0761D6478BD642Full * (std::uint64_t{x} + 1)) >> 43;
}

/// B. Burley's shuffled index (2020, §4): an Owen scramble of the index itself. It
/// maps every aligned block of 2^m indices onto an aligned block of 2^m indices, so a
/// power-of-two prefix of the shuffled sequence is still a net, while dimension pairs
/// with independent shuffles are decorrelated from each other.
FREQMC_HOST_DEVICE inline std::uint32_t shuffled_index(std::uint32_t index, std::uint32_t seed) noexcept {
  return owen_scramble_fast(index, seed);
}

/// The same within [0, 2^m), 0 ≤ m ≤ 32: the nested scramble of the index's m digits,
/// a permutation of [0, 2^m) that maps aligned blocks onto aligned blocks.
FREQMC_HOST_DEVICE inline std::uint32_t shuffled_index(std::uint32_t index, std::uint32_t seed, int m) noexcept {
  return m == 0 ? 0 : owen_scramble_fast(index << (32 - m), seed) >> (32 - m);
}

}  // namespace detail
}  // namespace freqmc
