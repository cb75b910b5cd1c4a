// SPDX-License-Identifier: MIT
// freqmc/integrands/trigonometric.hpp — trigonometric polynomials, band-limited
// integrands with exact spectra: f(x) = Σ_k f̂(k) e^{2πi k·x} over finitely many k,
// real-valued (f̂(−k) = conj f̂(k)). Their truncation tail is exact and vanishes once
// the grid covers the band. Also: random ones (seeded) and the power-law spectra
// |f̂(k)| ∝ |k|^{−α} of "natural signals" (Durand 2011 §2.6).
#pragma once

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "freqmc/core/error.hpp"
#include "freqmc/core/frequency.hpp"
#include "freqmc/core/pattern.hpp"
#include "freqmc/core/random.hpp"
#include "freqmc/core/summation.hpp"
#include "freqmc/integrands/detail.hpp"

namespace freqmc {
namespace integrands {

/// A real trigonometric polynomial f(x) = Σ_k f̂(k) e^{2πi k·x} over finitely many k,
/// f̂(−k) = conj f̂(k): exact spectrum, exact tail.
/// @tparam Dim the dimension.
template <int Dim>
class TrigonometricPolynomial {
 public:
  /// The dimension, Dim.
  static constexpr int dimension = Dim;

  /// One frequency k ≠ 0 with its coefficient f̂(k); f̂(−k) = conj f̂(k) is implied.
  struct Term {
    /// The frequency k.
    Frequency<Dim> k;
    /// f̂(k).
    std::complex<double> coefficient;
  };

  /// f(x) = mean + Σ_terms 2 Re(f̂(k) e^{2πi k·x}). A frequency given twice (as k or
  /// −k) has its coefficients added.
  /// @param mean f̂(0) = I.
  /// @param terms the frequencies k ≠ 0 with their f̂(k).
  /// @pre mean finite; every term's k ≠ 0 with ‖k‖∞ < 2^48 and a finite coefficient
  ///      (throws freqmc::invalid_argument).
  /// @pre Σ_k |f̂(k)| and Σ_k |f̂(k)|² finite after merging (throws freqmc::invalid_argument).
  TrigonometricPolynomial(double mean, const std::vector<Term>& terms) : mean_(mean) {
    if (!std::isfinite(mean)) detail::fail("trigonometric polynomial mean ", mean, " is not finite");
    terms_.reserve(terms.size());
    for (std::size_t i = 0; i < terms.size(); ++i) {
      const Term& t = terms[i];
      const std::uint64_t norm = detail::max_magnitude<Dim>(t.k);
      if (norm == 0) detail::fail("term ", i, "'s frequency must be non-zero (the mean is f̂(0))");
      if (norm >= static_cast<std::uint64_t>(FrequencyGrid<Dim>::max_bound))
        detail::fail("term ", i, "'s frequency k = ", detail::text<Dim>(t.k), " has ‖k‖∞ = ", norm,
                     ": it must be below 2^48");
      if (!std::isfinite(t.coefficient.real()) || !std::isfinite(t.coefficient.imag()))
        detail::fail("term ", i, "'s coefficient (", t.coefficient.real(), ", ", t.coefficient.imag(),
                     ") is not finite");
      terms_.push_back(canonical(t));
    }
    std::sort(terms_.begin(), terms_.end(), [](const Term& a, const Term& b) { return a.k < b.k; });
    std::vector<Term> merged;
    for (const Term& t : terms_) {
      if (!merged.empty() && merged.back().k == t.k)
        merged.back().coefficient += t.coefficient;
      else
        merged.push_back(t);
    }
    terms_ = std::move(merged);
    // |f̂| by ‖k‖∞, for tail bounds: Σ_{‖k‖∞ > K} |f̂(k)| = 2 Σ_{terms with ‖k‖∞ > K} |f̂(k)|.
    for (const Term& t : terms_) by_norm_.push_back({max_norm<Dim>(t.k), 2.0 * std::abs(t.coefficient)});
    std::sort(by_norm_.begin(), by_norm_.end());
    suffix_.assign(by_norm_.size() + 1, 0.0);
    CompensatedSum s;
    for (std::size_t i = by_norm_.size(); i-- > 0;) {
      s.add(by_norm_[i].second);
      suffix_[i] = s.value();
    }
    // |f| ≤ Σ|f̂(k)| and ∫f² = Σ|f̂(k)|²: both must be doubles for values, tails and
    // norms to be (merged coefficients can overflow too).
    if (!std::isfinite(l1_norm()) || !std::isfinite(squared_norm()))
      detail::fail("trigonometric polynomial with mean ", mean_, " and Σ_{k≠0} |f̂(k)| = ", suffix_[0],
                   ": its ℓ1 norm Σ|f̂(k)| or its ∫f² = Σ|f̂(k)|² overflows a double");
  }

  /// f(x), periodic: any finite x, reduced to [0, 1)^Dim first (x itself there), so
  /// that the phases k·x stay exact.
  /// @param x the point.
  /// @return mean + Σ_terms 2 Re(f̂(k) e^{2πi k·x}), by a compensated sum.
  double operator()(const Point<Dim>& x) const {
    const Point<Dim> y = detail::wrap_point<Dim>(x);
    CompensatedSum sum(mean_);
    for (const Term& t : terms_) {
      const std::complex<double> e = std::conj(detail::fourier_phasor<Dim>(t.k, y));  // e^{+2πi k·y}
      sum.add(2.0 * (t.coefficient.real() * e.real() - t.coefficient.imag() * e.imag()));
    }
    return sum.value();
  }

  /// @return I = mean.
  double integral() const noexcept { return mean_; }

  /// f̂(k), exact for every k (0 off the terms, INT64_MIN included).
  /// @param k any frequency.
  /// @return f̂(k): the term's coefficient, its conjugate at −k, the mean at 0, else 0.
  std::complex<double> coefficient(const Frequency<Dim>& k) const {
    const std::uint64_t norm = detail::max_magnitude<Dim>(k);
    if (norm == 0) return mean_;
    if (norm >= static_cast<std::uint64_t>(FrequencyGrid<Dim>::max_bound)) return 0.0;  // no term there
    const bool flipped = !is_canonical(k);
    const Frequency<Dim> key = flipped ? negated(k) : k;
    const auto it = std::lower_bound(terms_.begin(), terms_.end(), key,
                                     [](const Term& a, const Frequency<Dim>& b) { return a.k < b; });
    if (it == terms_.end() || it->k != key) return 0.0;
    return flipped ? std::conj(it->coefficient) : it->coefficient;
  }

  /// Σ_{‖k‖∞>K} |f̂(k)| for K ≥ 0, rounded up (moduli within 2u, a compensated sum);
  /// exactly 0 once K ≥ band().
  /// @param K the band.
  /// @pre K ≥ 0 (throws freqmc::invalid_argument).
  /// @return an upper bound on Σ_{‖k‖∞>K} |f̂(k)| = 2 Σ_{terms, ‖k‖∞>K} |f̂(k)|.
  double tail_bound(std::int64_t K) const {
    detail::check_tail_band(K, "trigonometric polynomial");
    const auto it = std::upper_bound(by_norm_.begin(), by_norm_.end(), std::pair<std::int64_t, double>(K, HUGE_VAL));
    const double tail = suffix_[static_cast<std::size_t>(it - by_norm_.begin())];
    return tail == 0.0 ? 0.0 : detail::rounded_up(tail, 4);
  }

  /// ∫ f² = mean² + 2 Σ_terms |f̂(k)|².
  /// @return ∫ f² (Parseval), by a compensated sum.
  double squared_norm() const noexcept {
    CompensatedSum s(mean_ * mean_);
    for (const Term& t : terms_) s.add(2.0 * std::norm(t.coefficient));
    return s.value();
  }

  /// The largest ‖k‖∞ among the terms (0 for a constant).
  /// @return max ‖k‖∞.
  std::int64_t band() const noexcept { return by_norm_.empty() ? 0 : by_norm_.back().first; }
  /// Σ_k |f̂(k)|, which bounds |f| everywhere.
  /// @return |mean| + 2 Σ_terms |f̂(k)|.
  double l1_norm() const noexcept { return std::abs(mean_) + suffix_[0]; }
  /// @return the merged terms, one of each pair ±k (first non-zero component positive),
  ///         in increasing order of k.
  const std::vector<Term>& terms() const noexcept { return terms_; }

  /// Every k ≠ 0 with ‖k‖∞ ≤ band gets a coefficient with uniform random modulus
  /// and phase (stream (seed, 0, 0) of the integrand domain), scaled so that Σ_{k≠0} |f̂(k)| = 1 (hence
  /// |f − mean| ≤ 1).
  /// @param band the band: every k ≠ 0 with ‖k‖∞ ≤ band.
  /// @param seed names the stream.
  /// @param mean f̂(0).
  /// @pre 1 ≤ band < 2^48, and ((2 band + 1)^Dim − 1)/2 terms fit in this machine's memory
  ///      (throws freqmc::invalid_argument).
  /// @pre mean finite (throws freqmc::invalid_argument).
  /// @return the polynomial.
  static TrigonometricPolynomial random(std::int64_t band, std::uint64_t seed, double mean = 0.0) {
    if (band < 1) detail::fail("a random trigonometric polynomial needs band ≥ 1; band = ", band);
    check_enumeration(band, "a random trigonometric polynomial's band");
    RandomSequence rng(RandomStream(seed, 0, 0, StreamDomain::integrand));
    std::vector<Term> terms;
    double total = 0.0;
    for_each_half_space_frequency(band, [&](const Frequency<Dim>& k) {
      const double modulus = 0.25 + rng.uniform();
      const std::complex<double> c = modulus * std::conj(detail::unit_phasor(rng.uniform()));
      terms.push_back({k, c});
      total += 2.0 * modulus;
    });
    for (Term& t : terms) t.coefficient /= total;
    return TrigonometricPolynomial(mean, terms);
  }

  /// Calls visit(k) for every k with ‖k‖∞ ≤ band in the half space whose first
  /// non-zero component is positive (one of each pair ±k); 0 ≤ band < 2^48.
  /// @param band the band.
  /// @param visit called with each such k, axis 0 fastest.
  /// @pre 0 ≤ band < 2^48 (throws freqmc::invalid_argument).
  template <class Visit>
  static void for_each_half_space_frequency(std::int64_t band, Visit&& visit) {
    if (band < 0 || band >= FrequencyGrid<Dim>::max_bound)
      detail::fail("half-space frequency band ", band, " must lie in [0, 2^48)");
    Frequency<Dim> k;
    k.fill(-band);
    for (;;) {
      if (max_norm<Dim>(k) != 0 && is_canonical(k)) visit(k);
      std::size_t j = 0;
      while (j < Dim && k[j] == band) k[j++] = -band;
      if (j == Dim) return;
      ++k[j];
    }
  }

  /// Refuses, before enumerating anything, a band whose ((2 band + 1)^Dim − 1)/2 terms
  /// (held about three times while the polynomial is built) exceed this machine's
  /// memory. `what` names the parameter.
  /// @param band the band.
  /// @param what the parameter's name in the message.
  /// @pre band < 2^48, and the terms' bytes below 2^63 and this machine's memory (throws
  ///      freqmc::invalid_argument).
  static void check_enumeration(std::int64_t band, const char* what) {
    if (band >= FrequencyGrid<Dim>::max_bound) detail::fail(what, " = ", band, " must be below 2^48");
    const double terms = 0.5 * std::pow(2.0 * static_cast<double>(band) + 1.0, Dim);  // within rounding
    const double bytes = terms * static_cast<double>(3 * sizeof(Term) + sizeof(std::pair<std::int64_t, double>) +
                                                     sizeof(double));
    const std::size_t memory = detail::physical_memory();
    if (bytes >= 0x1.0p63 || (memory != 0 && bytes > static_cast<double>(memory)))
      detail::fail(what, " = ", band, " gives ((2·", band, " + 1)^", Dim, " − 1)/2 ≈ ", terms, " terms, ", bytes,
                   " bytes to build: more than this machine's ", memory, " bytes of memory");
  }

 private:
  static bool is_canonical(const Frequency<Dim>& k) noexcept {
    for (std::size_t j = 0; j < Dim; ++j)
      if (k[j] != 0) return k[j] > 0;
    return true;
  }
  static Frequency<Dim> negated(Frequency<Dim> k) noexcept {
    for (auto& kj : k) kj = -kj;
    return k;
  }
  static Term canonical(const Term& t) noexcept {
    return is_canonical(t.k) ? t : Term{negated(t.k), std::conj(t.coefficient)};
  }

  double mean_;
  std::vector<Term> terms_;
  std::vector<std::pair<std::int64_t, double>> by_norm_;
  std::vector<double> suffix_;
};

/// A band-limited natural-signal model: |f̂(k)| = amplitude·|k|₂^{−α} for
/// 0 < |k|₂ ≤ cutoff, with uniform random phases (stream (seed, 0, 0) of the
/// integrand domain).
/// Its ℓ1 norm Σ|f̂(k)| grows without bound with the cutoff when α ≤ Dim (like
/// cutoff^{Dim−α}, or log cutoff at α = Dim) and converges when α > Dim: only then
/// does the unlimited signal have a finite truncation bound.
/// @param alpha the exponent α.
/// @param cutoff the largest |k|₂.
/// @param seed names the stream of the phases.
/// @param amplitude the amplitude.
/// @param mean f̂(0).
/// @pre α finite and ≥ 0, cutoff ≥ 1, amplitude finite (throws freqmc::invalid_argument).
/// @pre cutoff < 2^48, and the ((2 cutoff + 1)^Dim − 1)/2 frequencies enumerated fit in
///      this machine's memory (throws freqmc::invalid_argument).
/// @pre mean finite, and the norms finite as for TrigonometricPolynomial (throws
///      freqmc::invalid_argument).
/// @return the polynomial of f̂(k) = amplitude·|k|₂^{−α} e^{2πi φ_k}, φ_k uniform
///         (Durand 2011 §2.6).
template <int Dim>
TrigonometricPolynomial<Dim> power_law(double alpha, std::int64_t cutoff, std::uint64_t seed,
                                       double amplitude = 1.0, double mean = 0.0) {
  if (!std::isfinite(alpha) || alpha < 0) detail::fail("power-law exponent α = ", alpha, " must be finite and ≥ 0");
  if (cutoff < 1) detail::fail("power-law cutoff ", cutoff, " must be ≥ 1");
  if (!std::isfinite(amplitude)) detail::fail("power-law amplitude ", amplitude, " is not finite");
  using Poly = TrigonometricPolynomial<Dim>;
  Poly::check_enumeration(cutoff, "power-law cutoff");
  RandomSequence rng(RandomStream(seed, 0, 0, StreamDomain::integrand));
  std::vector<typename Poly::Term> terms;
  const double c2 = static_cast<double>(cutoff) * static_cast<double>(cutoff);
  Poly::for_each_half_space_frequency(cutoff, [&](const Frequency<Dim>& k) {
    double r2 = 0.0;
    for (auto kj : k) r2 += static_cast<double>(kj) * static_cast<double>(kj);
    const double phase = rng.uniform();
    if (r2 <= c2) terms.push_back({k, amplitude * std::pow(r2, -0.5 * alpha) * std::conj(detail::unit_phasor(phase))});
  });
  return Poly(mean, terms);
}

}  // namespace integrands
}  // namespace freqmc
