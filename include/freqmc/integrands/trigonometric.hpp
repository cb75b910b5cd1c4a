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

template <int Dim>
class TrigonometricPolynomial {
 public:
  static constexpr int dimension = Dim;

  /// One frequency k ≠ 0 with its coefficient f̂(k); f̂(−k) = conj f̂(k) is implied.
  struct Term {
    Frequency<Dim> k;
    std::complex<double> coefficient;
  };

  /// f(x) = mean + Σ_terms 2 Re(f̂(k) e^{2πi k·x}). A frequency given twice (as k or
  /// −k) has its coefficients added.
  TrigonometricPolynomial(double mean, const std::vector<Term>& terms) : mean_(mean) {
    if (!std::isfinite(mean)) detail::fail("trigonometric polynomial mean ", mean, " is not finite");
    for (const Term& t : terms) {
      if (max_norm<Dim>(t.k) == 0) detail::fail("a term's frequency must be non-zero (the mean is f̂(0))");
      if (max_norm<Dim>(t.k) >= FrequencyGrid<Dim>::max_bound)
        detail::fail("a term's frequency ‖k‖∞ = ", max_norm<Dim>(t.k), " must be below 2^48");
      if (!std::isfinite(t.coefficient.real()) || !std::isfinite(t.coefficient.imag()))
        detail::fail("a term's coefficient is not finite");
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
  }

  double operator()(const Point<Dim>& x) const {
    CompensatedSum sum(mean_);
    for (const Term& t : terms_) {
      const std::complex<double> e = std::conj(detail::fourier_phasor<Dim>(t.k, x));  // e^{+2πi k·x}
      sum.add(2.0 * (t.coefficient.real() * e.real() - t.coefficient.imag() * e.imag()));
    }
    return sum.value();
  }

  double integral() const noexcept { return mean_; }

  std::complex<double> coefficient(const Frequency<Dim>& k) const {
    if (max_norm<Dim>(k) == 0) return mean_;
    const bool flipped = !is_canonical(k);
    const Frequency<Dim> key = flipped ? negated(k) : k;
    const auto it = std::lower_bound(terms_.begin(), terms_.end(), key,
                                     [](const Term& a, const Frequency<Dim>& b) { return a.k < b; });
    if (it == terms_.end() || it->k != key) return 0.0;
    return flipped ? std::conj(it->coefficient) : it->coefficient;
  }

  /// Σ_{‖k‖∞>K} |f̂(k)|, rounded up (moduli within 2u, a compensated sum); exactly 0
  /// once K ≥ band().
  double tail_bound(std::int64_t K) const {
    const auto it = std::upper_bound(by_norm_.begin(), by_norm_.end(), std::pair<std::int64_t, double>(K, HUGE_VAL));
    const double tail = suffix_[static_cast<std::size_t>(it - by_norm_.begin())];
    return tail == 0.0 ? 0.0 : detail::rounded_up(tail, 4);
  }

  /// ∫ f² = mean² + 2 Σ_terms |f̂(k)|².
  double squared_norm() const noexcept {
    CompensatedSum s(mean_ * mean_);
    for (const Term& t : terms_) s.add(2.0 * std::norm(t.coefficient));
    return s.value();
  }

  /// The largest ‖k‖∞ among the terms (0 for a constant).
  std::int64_t band() const noexcept { return by_norm_.empty() ? 0 : by_norm_.back().first; }
  /// Σ_k |f̂(k)|, which bounds |f| everywhere.
  double l1_norm() const noexcept { return std::abs(mean_) + suffix_[0]; }
  const std::vector<Term>& terms() const noexcept { return terms_; }

  /// Every k ≠ 0 with ‖k‖∞ ≤ band gets a coefficient with uniform random modulus
  /// and phase (stream (seed, 0, 0) of the integrand domain), scaled so that Σ_{k≠0} |f̂(k)| = 1 (hence
  /// |f − mean| ≤ 1).
  static TrigonometricPolynomial random(std::int64_t band, std::uint64_t seed, double mean = 0.0) {
    if (band < 1) detail::fail("a random trigonometric polynomial needs band ≥ 1; band = ", band);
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
  /// non-zero component is positive (one of each pair ±k).
  template <class Visit>
  static void for_each_half_space_frequency(std::int64_t band, Visit&& visit) {
    Frequency<Dim> k;
    k.fill(-band);
    for (;;) {
      if (max_norm<Dim>(k) != 0 && is_canonical(k)) visit(k);
      int j = 0;
      while (j < Dim && k[j] == band) k[j++] = -band;
      if (j == Dim) return;
      ++k[j];
    }
  }

 private:
  static bool is_canonical(const Frequency<Dim>& k) noexcept {
    for (int j = 0; j < Dim; ++j)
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
template <int Dim>
TrigonometricPolynomial<Dim> power_law(double alpha, std::int64_t cutoff, std::uint64_t seed,
                                       double amplitude = 1.0, double mean = 0.0) {
  if (!std::isfinite(alpha) || alpha < 0) detail::fail("power-law exponent α = ", alpha, " must be finite and ≥ 0");
  if (cutoff < 1) detail::fail("power-law cutoff ", cutoff, " must be ≥ 1");
  using Poly = TrigonometricPolynomial<Dim>;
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
