// SPDX-License-Identifier: MIT
// freqmc/sequences/halton.hpp — the Halton sequence, per index, and its randomizations
// (J. H. Halton, "On the efficiency of certain quasi-random sequences of points in
// evaluating multi-dimensional integrals", Numer. Math. 2:84–90, 1960).
//
// Coordinate j of point i is the radical inverse of i in the j-th prime base b = p_j
// (2, 3, 5, …; the first 1024 primes, 2 … 8161): with i = Σ_k a_k b^k,
//   φ_b(i) = Σ_k a_k b^{−k−1}      (J. G. van der Corput, 1935, in base 2).
// The sequence is progressive: point i does not depend on how many are drawn.
//
// Randomizations (each replaces digit a_k by a permuted digit π(a_k)):
// - none: φ_b(i) itself.
// - permutation: one random permutation π_{j,k} per dimension j and digit position
//   k, the same for every point — the "random permutation" scrambling of the
//   Faure / Braaten–Weller family of generalized Halton sequences (E. Braaten and
//   G. Weller, J. Comput. Phys. 33, 1979; H. Faure, J. Number Theory 13, 1981, with
//   random in place of chosen permutations: G. Ökten, "Generalized von Neumann–Kakutani
//   transformation and random-start scrambled Halton sequences", J. Complexity 25, 2009).
// - owen: nested uniform scrambling (A. B. Owen, "Randomly permuted (t,m,s)-nets and
//   (t,s)-sequences", 1995): the permutation of digit k depends on the digits
//   a_0 … a_{k−1} above it, a fresh one for every node of the b-ary tree of prefixes.
//   Each point is then uniform on [0,1)^Dim, and every elementary interval keeps its
//   points.
// Every permutation is drawn from a hash of (seed, dimension, level, prefix) — a random
// oracle standing in for the tree of independent permutations — made of the 64-bit
// finalizer of SplitMix64 (G. L. Steele, D. Lea, C. H. Flood, "Fast splittable
// pseudorandom number generators", OOPSLA 2014; its constants are D. Stafford's
// "Mix13", "Better bit mixing — improving on MurmurHash3's 64-bit finalizer", 2011):
// a key per (seed, dimension) from two rounds, then Mix13(key ⊕ node·γ) per node, as
// SplitMix64 draws value `node` of its stream `key` (γ the golden-ratio increment).
// Nodes are numbered b^k + (index mod b^k), unique over all levels k.
// In odd bases the permutations are random affine maps of Z_b, π(a) = (h·a + g) mod b,
// h uniform on {1, …, b−1} and g on {0, …, b−1} (b is prime: each is a bijection).
// π(a) is uniform for every a, and any two distinct digits go to a pair of distinct
// digits uniform over all such pairs: the two properties on which the uniformity of
// scrambled points and Owen's variance formulas rest (J. Matoušek, "On the
// L2-discrepancy for anchored boxes", J. Complexity 14, 1998, introduced these "random
// linear" scramblings; A. B. Owen, "Variance with alternative scramblings of digital
// nets", ACM TOMACS 13(4), 2003). For b = 2 and 3 every permutation is affine, so
// there they are uniformly random permutations. In base 2 a permutation is a ↦ a ⊕ s:
// the 53 permutations of a dimension are the bits of one hash (a random digital
// shift), and Owen's node bits come 63 at a time from one hash per depth-6 subtree.
//
// Precision. Digit positions k < K_b are used, K_b the largest with b^K ≤ 2^53
// (53 in base 2, 33 in base 3, 4 in base 8161), so that the K_b-digit value R/b^K
// (R an integer < b^K ≤ 2^53) is computed exactly in integers and converted once;
// indices i and i + b^K (b^K ≥ 2^50) share their K digits. The conversion rounds
// upward: the double is the smallest one ≥ R/b^K (rounding to nearest would put
// φ_3(1) = 1/3 just below 1/3, into the wrong third), so every point lies in its exact
// elementary interval [m/b^k, (m+1)/b^k), k ≤ K_b, and the stratification holds in
// exact arithmetic on the doubles (in base 2 the values are exact). The randomized
// sequences add the digits below b^{−K}, which are uniform given the K digits above
// them: one uniform draw per (seed, dimension, index) for Owen's scrambling (for
// indices below b^K their nodes are the index's own, so these digits are independent
// across indices, exactly as one draw each), one per (seed, dimension) for the
// permutations (the permuted zeros π_k(0) do not depend on the index), so that
// randomized values are uniform on [0, 1) as doubles — and still inside their interval
// (in base 2 the 53 digits fill the double already).
//
// Per-value API (namespace freqmc::detail), for per-pixel samplers; `dimension` < 1024
// (FREQMC_ASSERT; in a build without assertions a larger one reads dimension mod 1024,
// never memory outside the tables),
// any 64-bit index and seed, a double in [0, 1):
//   double halton_value(std::uint64_t index, std::uint32_t dimension);               // none
//   double halton_permuted_value(std::uint64_t index, std::uint32_t dimension, std::uint64_t seed);
//   double halton_owen_value(std::uint64_t index, std::uint32_t dimension, std::uint64_t seed);
//   double halton_value(std::uint64_t index, std::uint32_t dimension,
//                       patterns::HaltonRandomization randomization, std::uint64_t seed);
//   std::uint32_t halton_base(std::uint32_t dimension);  // 2, 3, 5, …, 8161
// The seed is hashed with the dimension inside, so one seed serves every dimension.
// These functions are what a per-pixel sampler calls:
// constant time (at most 53 digit steps), no allocation, no table built per call
// (the table of bases is a compile-time constant), thread-safe, bit-identical on every
// machine. A fused multiply-add (bits.hpp) is used for the exact rounding checks: one instruction where the
// target has FMA (-mfma, -march=native), a slower library call where it has not.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "freqmc/sequences/bits.hpp"
#include "freqmc/sequences/config.hpp"
#include "freqmc/sequences/hash.hpp"

namespace freqmc {

/// How a Halton sequence is randomized (see the file comment).
enum class HaltonRandomization {
  none,         ///< the radical inverses φ_b(i) themselves
  permutation,  ///< one random digit permutation per dimension and digit position
  owen,         ///< Owen's nested scrambling: one random permutation per tree node
};

namespace detail {

/// The number of dimensions of the Halton sequence: one per prime 2 … 8161.
inline constexpr std::uint32_t kHaltonDimensions = 1024;

namespace halton_impl {

/// What the digit loop needs of base b.
struct Base {
  std::uint64_t base;    ///< the prime b
  std::uint64_t magic;   ///< ⌈2^64 / b⌉: n / b = mulhi(n, magic) for n < 2^51 (see divide())
  std::uint64_t power;   ///< b^K ≤ 2^53
  std::uint32_t digits;  ///< K, the number of digit positions used
};

/// The largest base, the kHaltonDimensions-th prime (checked below).
inline constexpr std::uint64_t kLargestBase = 8161;

/// The first kHaltonDimensions primes, by the sieve of Eratosthenes on [2, 8161], with
/// their constants. (A sieve: trial division by the primes found so far cost half a
/// second of compile time in every program that includes this header.)
constexpr std::array<Base, kHaltonDimensions> make_bases() {
  std::array<Base, kHaltonDimensions> bases{};
  bool composite[kLargestBase + 1] = {};
  std::uint32_t count = 0;
  for (std::uint64_t candidate = 2; candidate <= kLargestBase && count < kHaltonDimensions; ++candidate) {
    if (composite[candidate]) continue;
    for (std::uint64_t multiple = candidate * candidate; multiple <= kLargestBase; multiple += candidate)
      composite[multiple] = true;
    Base b{candidate, ~std::uint64_t{0} / candidate + 1, 1, 0};
    while (b.power <= (std::uint64_t{1} << 53) / candidate) {
      b.power *= candidate;
      ++b.digits;
    }
    bases[count++] = b;
  }
  return bases;
}

inline constexpr std::array<Base, kHaltonDimensions> kBases = make_bases();

/// The hash of `word` under a random 64-bit `key`, as SplitMix64 draws its output
/// `word` from its state: Mix13 (mix64, scramble.hpp) of the key combined with word·γ
/// (γ the golden-ratio Weyl increment). A bijection of the word for each key, so the nodes of one
/// dimension never share a hash.
FREQMC_HOST_DEVICE constexpr std::uint64_t hash(std::uint64_t key, std::uint64_t word) noexcept {
  return mix64(key ^ (word * 0x9E3779B97F4A7C15ull));
}

// Salts that keep the keys of the two randomizations and of Owen's tail apart.
inline constexpr std::uint64_t kPermutationSalt = 0x243F6A8885A308D3ull;
inline constexpr std::uint64_t kOwenSalt = 0x13198A2E03707344ull;
inline constexpr std::uint64_t kTailSalt = 0xA4093822299F31D0ull;

/// The key of dimension `dimension` under `seed` for one randomization: two rounds of
/// Mix13, so that nearby seeds and dimensions give unrelated keys.
FREQMC_HOST_DEVICE constexpr std::uint64_t dimension_key(std::uint64_t seed, std::uint32_t dimension, std::uint64_t salt) noexcept {
  return mix64(mix64(seed ^ salt) ^ ((std::uint64_t{dimension} + 1) * 0xD1B54A32D192ED03ull));
}


/// The largest number of digit positions (53, base 2), and of any other base (33, base 3).
inline constexpr std::uint32_t kMaxDigits = 53;
inline constexpr std::uint32_t kMaxOddDigits = 33;

constexpr bool digit_counts_fit() {
  for (std::uint32_t d = 1; d < kHaltonDimensions; ++d)
    if (kBases[d].digits > kMaxOddDigits || kBases[d].digits < 4) return false;
  return kBases[0].base == 2 && kBases[0].digits == kMaxDigits && kBases[kHaltonDimensions - 1].base == 8161;
}
static_assert(digit_counts_fit(), "freqmc: the Halton base table is not what the digit loops assume");

/// q = n / b, and the digit n mod b. Exact: with M = ⌈2^64/b⌉ = 2^64/b + e, 0 ≤ e < 1,
/// n·M/2^64 = n/b + n·e/2^64, and n·e/2^64 < 1/b when n < 2^64/b, which holds for
/// n < 2^51 and every base here (b ≤ 8161 < 2^13); larger n take a hardware division.
FREQMC_HOST_DEVICE inline std::uint64_t divide(std::uint64_t n, const Base& b, std::uint64_t& digit) noexcept {
  std::uint64_t q;
  if (n >> 51) {
    q = n / b.base;
  } else {
    std::uint64_t low = 0;
    q = multiply_high(n, b.magic, low);
  }
  digit = n - q * b.base;
  return q;
}

/// The random affine permutation of Z_b (b odd) named by the 64-bit hash h, applied to
/// a: g = ⌊h·b/2^64⌋ is uniform on Z_b, and the low half of that product, again uniform
/// (b is odd, so h ↦ h·b mod 2^64 is a bijection), gives the multiplier
/// 1 + ⌊low·(b−1)/2^64⌋, uniform on {1, …, b−1}. Biases are below b²/2^64.
FREQMC_HOST_DEVICE inline std::uint64_t permute(std::uint64_t a, std::uint64_t h, const Base& b) noexcept {
  std::uint64_t low = 0, unused = 0;
  const std::uint64_t g = multiply_high(h, b.base, low);
  const std::uint64_t multiplier = 1 + multiply_high(low, b.base - 1, unused);
  std::uint64_t digit = 0;
  divide(multiplier * a + g, b, digit);  // < b² < 2^27
  return digit;
}

/// permute(0, h, b): the image of the digit 0, g = ⌊h·b/2^64⌋.
FREQMC_HOST_DEVICE inline std::uint64_t permute_zero(std::uint64_t h, const Base& b) noexcept {
  std::uint64_t low = 0;
  return multiply_high(h, b.base, low);
}

/// The double that follows x > 0 (x finite, positive).
FREQMC_HOST_DEVICE inline double next_up(double x) noexcept {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &x, sizeof bits);
  ++bits;
  std::memcpy(&x, &bits, sizeof bits);
  return x;
}

/// (R + u)/b^K as a double x with R/b^K ≤ x < (R + 1)/b^K exactly, for an integer
/// R < b^K ≤ 2^53 and u ∈ [0, 1): the nearest double to (R + u)/b^K when it lies in
/// that range, else the smallest double ≥ R/b^K. The bounds are checked exactly:
/// fma(x, P, −R) is x·P − R rounded once, whose sign is that of x·P − R.
FREQMC_HOST_DEVICE inline double to_unit(std::uint64_t R, double u, const Base& b) noexcept {
  const double r = static_cast<double>(R), p = static_cast<double>(b.power);  // both exact
  double x = (r + u) / p;
  if (fused_multiply_add(x, p, -(r + 1.0)) >= 0.0) x = r / p;  // r + u rounded up to R + 1, or x did
  if (fused_multiply_add(x, p, -r) < 0.0) x = next_up(x);      // below R/b^K: one double up suffices,
  return x;                                          // as 1/b^K ≥ 2^-53 ≥ ulp(x)
}

/// A uniform double on [0, 1) from the top 53 bits of h.
FREQMC_HOST_DEVICE constexpr double unit(std::uint64_t h) noexcept { return static_cast<double>(h >> 11) * 0x1.0p-53; }

/// The 53 digits of index in base 2, a_0 at bit 52 (the value's first binary digit).
FREQMC_HOST_DEVICE constexpr std::uint64_t binary_digits(std::uint64_t index) noexcept { return reverse_bits(index) >> 11; }

}  // namespace halton_impl

/// The prime base of Halton dimension `dimension` < 1024 (2, 3, 5, …, 8161).
FREQMC_HOST_DEVICE inline std::uint32_t halton_base(std::uint32_t dimension) FREQMC_NOEXCEPT {
  FREQMC_ASSERT(dimension < kHaltonDimensions);
  return static_cast<std::uint32_t>(halton_impl::kBases[dimension % kHaltonDimensions].base);
}

/// The radical inverse φ_b(index) in the base b of Halton dimension `dimension` < 1024,
/// rounded up to a double (see the file comment; index taken modulo b^K ≥ 2^50).
FREQMC_HOST_DEVICE inline double halton_value(std::uint64_t index, std::uint32_t dimension) FREQMC_NOEXCEPT {
  FREQMC_ASSERT(dimension < kHaltonDimensions);
  if (dimension == 0) return static_cast<double>(halton_impl::binary_digits(index)) * 0x1.0p-53;  // exact
  const halton_impl::Base& b = halton_impl::kBases[dimension % kHaltonDimensions];
  // Digits from the least significant: reversed = a_0 b^{m−1} + … + a_{m−1}, and
  // φ = reversed / b^m; digits at positions ≥ K are dropped.
  std::uint64_t n = index, reversed = 0, power = 1;
  for (std::uint32_t k = 0; k < b.digits && n != 0; ++k) {
    std::uint64_t digit = 0;
    n = halton_impl::divide(n, b, digit);
    reversed = reversed * b.base + digit;
    power *= b.base;
  }
  const double r = static_cast<double>(reversed), p = static_cast<double>(power);
  const double x = r / p;
  return fused_multiply_add(x, p, -r) < 0.0 ? halton_impl::next_up(x) : x;
}

/// Halton with random digit permutations: digit k of dimension `dimension` < 1024
/// goes through the permutation of (seed, dimension, k), the same for every index.
/// In base 2 the 53 permutations a ↦ a ⊕ s_k are the bits of one hash (a digital shift).
FREQMC_HOST_DEVICE inline double halton_permuted_value(std::uint64_t index, std::uint32_t dimension, std::uint64_t seed) FREQMC_NOEXCEPT {
  FREQMC_ASSERT(dimension < kHaltonDimensions);
  const std::uint64_t key = halton_impl::dimension_key(seed, dimension, halton_impl::kPermutationSalt);
  if (dimension == 0)
    return static_cast<double>(halton_impl::binary_digits(index) ^ (halton_impl::hash(key, 0) >> 11)) * 0x1.0p-53;
  const halton_impl::Base& b = halton_impl::kBases[dimension % kHaltonDimensions];
  // The index's m digits; positions m … K − 1 hold zeros, whose images need no product.
  std::uint64_t digit[halton_impl::kMaxOddDigits], n = index;
  std::uint32_t m = 0;
  for (; m < b.digits && n != 0; ++m) n = halton_impl::divide(n, b, digit[m]);
  std::uint64_t reversed = 0;
  for (std::uint32_t k = 0; k < m; ++k)
    reversed = reversed * b.base + halton_impl::permute(digit[k], halton_impl::hash(key, k), b);
  for (std::uint32_t k = m; k < b.digits; ++k)
    reversed = reversed * b.base + halton_impl::permute_zero(halton_impl::hash(key, k), b);
  // Positions ≥ K hold permuted zeros π_{j,k}(0): independent uniform digits, one
  // uniform fraction for the dimension.
  return halton_impl::to_unit(reversed, halton_impl::unit(halton_impl::hash(key, b.digits)), b);
}

/// Owen-scrambled Halton: digit k of dimension `dimension` < 1024 goes through the
/// permutation of the tree node (seed, dimension, k, a_0 … a_{k−1}); the node is
/// numbered b^k + (index mod b^k), unique over all levels. Digits below b^{−K} are
/// one uniform draw keyed by (seed, dimension, index) (none in base 2: K = 53 digits
/// fill the double).
FREQMC_HOST_DEVICE inline double halton_owen_value(std::uint64_t index, std::uint32_t dimension, std::uint64_t seed) FREQMC_NOEXCEPT {
  FREQMC_ASSERT(dimension < kHaltonDimensions);
  const std::uint64_t key = halton_impl::dimension_key(seed, dimension, halton_impl::kOwenSalt);
  if (dimension == 0) {
    // In base 2 the permutation of a node is a ↦ a ⊕ (a random bit of the node). One
    // hash of the node at level k0 = 6g gives 64 bits, which serve the 63 nodes of the
    // depth-6 subtree below it in heap order: the node at depth t < 6 whose path is the
    // t digits p = a_{k0} … a_{k0+t−1} takes bit 2^t − 1 + p. Every node of the binary
    // tree thus has a bit of its own, and 53 levels need 9 hashes.
    std::uint64_t flips = 0;
    for (std::uint32_t k0 = 0; k0 < halton_impl::kMaxDigits; k0 += 6) {
      const std::uint64_t level = std::uint64_t{1} << k0;
      const std::uint64_t bits = halton_impl::hash(key, level | (index & (level - 1))), path = index >> k0;
      for (std::uint32_t t = 0; t < 6 && k0 + t < halton_impl::kMaxDigits; ++t) {
        const std::uint64_t bit = bits >> (((1u << t) - 1) + (path & ((1u << t) - 1)));
        flips |= (bit & 1u) << (halton_impl::kMaxDigits - 1 - k0 - t);
      }
    }
    return static_cast<double>(halton_impl::binary_digits(index) ^ flips) * 0x1.0p-53;
  }
  const halton_impl::Base& b = halton_impl::kBases[dimension % kHaltonDimensions];
  // The index's m digits and their nodes; at positions m … K − 1 the digits are zeros
  // and the prefix is the whole index (reduced mod b^K).
  std::uint64_t digit[halton_impl::kMaxOddDigits], node[halton_impl::kMaxOddDigits];
  std::uint64_t n = index, prefix = 0, power = 1;
  std::uint32_t m = 0;
  for (; m < b.digits && n != 0; ++m) {
    node[m] = power + prefix;  // prefix = index mod b^m
    n = halton_impl::divide(n, b, digit[m]);
    prefix += digit[m] * power;
    power *= b.base;
  }
  std::uint64_t reversed = 0;
  for (std::uint32_t k = 0; k < m; ++k)
    reversed = reversed * b.base + halton_impl::permute(digit[k], halton_impl::hash(key, node[k]), b);
  for (std::uint32_t k = m; k < b.digits; ++k, power *= b.base)
    reversed = reversed * b.base + halton_impl::permute_zero(halton_impl::hash(key, power + prefix), b);
  const std::uint64_t tail = halton_impl::hash(mix64(key ^ halton_impl::kTailSalt), index);
  return halton_impl::to_unit(reversed, halton_impl::unit(tail), b);
}

/// Coordinate `dimension` < 1024 of Halton point `index` under a randomization and
/// its 64-bit seed (ignored by `none`); a double in [0, 1).
FREQMC_HOST_DEVICE inline double halton_value(std::uint64_t index, std::uint32_t dimension, HaltonRandomization randomization,
                           std::uint64_t seed) FREQMC_NOEXCEPT {
  switch (randomization) {
    case HaltonRandomization::permutation:
      return halton_permuted_value(index, dimension, seed);
    case HaltonRandomization::owen:
      return halton_owen_value(index, dimension, seed);
    case HaltonRandomization::none:
      break;
  }
  return halton_value(index, dimension);
}

}  // namespace detail

}  // namespace freqmc
