// SPDX-License-Identifier: MIT
// freqmc/analysis/power.hpp — the spectral analyzer: power spectra of patterns.
//
//   periodogram          P(k) = |Ŝ(k)|² / Σ_i w_i² of one pattern (DESIGN §3: independent
//                        uniform points have E P(k) = 1 for k ≠ 0, white noise is flat at 1)
//   ExpectedPower        E P(k) over realizations, streamed (one spectrum in memory at a
//                        time), per-frequency running moments that merge exactly, so a
//                        sweep splits into realization ranges run in different processes
//                        (realization r of a generator is the same pattern everywhere)
//   radial_average       means over rings |k| ∈ [r, r + width), with counts, and the
//                        anisotropy 10·log10(ring variance / ring mean²) in dB (M. Schlömer,
//                        O. Deussen, "Accurate spectral analysis of two-dimensional point
//                        sets", J. Graphics, GPU, and Game Tools 15(3), 2011): white noise
//                        averaged over M realizations sits at −10·log10(M) dB
//   write_csv            the spectrum or the profile as CSV
#pragma once

#include <cmath>
#include <complex>
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <limits>
#include <ostream>
#include <string>
#include <vector>

#include "freqmc/core/concepts.hpp"
#include "freqmc/core/error.hpp"
#include "freqmc/core/frequency.hpp"
#include "freqmc/core/statistics.hpp"
#include "freqmc/core/summation.hpp"
#include "freqmc/spectrum/spectrum.hpp"

namespace freqmc {

/// Real values on a FrequencyGrid (axis 0 fastest), e.g. a power spectrum.
template <int Dim>
class PowerSpectrum {
 public:
  static constexpr int dimension = Dim;
  explicit PowerSpectrum(const FrequencyGrid<Dim>& grid) : grid_(grid) {
    detail::check_allocation(grid.size(), sizeof(double), "a power spectrum");
    values_.assign(grid.size(), 0.0);
  }
  const FrequencyGrid<Dim>& grid() const noexcept { return grid_; }
  std::size_t size() const noexcept { return values_.size(); }
  double& operator[](std::size_t flat) { return values_[flat]; }
  double operator[](std::size_t flat) const { return values_[flat]; }
  double operator()(const Frequency<Dim>& k) const { return values_[grid_.index(k)]; }
  const double* data() const noexcept { return values_.data(); }

 private:
  FrequencyGrid<Dim> grid_;
  std::vector<double> values_;
};

namespace detail {
template <class View>
double squared_weight_sum(const View& pattern) {
  CompensatedSum s;
  for (std::size_t i = 0; i < pattern.size(); ++i) s.add(pattern.weight(i) * pattern.weight(i));
  if (!(s.value() > 0.0)) fail("the pattern's weights are all zero: its power spectrum is undefined");
  return s.value();
}
}  // namespace detail

/// The periodogram P(k) = |Ŝ(k)|²/Σ_i w_i² on the grid, Ŝ to within tol·Σ|w_i| (tol = 0:
/// exact; see spectrum()).
template <class Pattern, int Dim = std::decay_t<Pattern>::dimension>
PowerSpectrum<Dim> periodogram(const Pattern& pattern, const FrequencyGrid<Dim>& grid, double tolerance = 0.0) {
  detail::require_pattern<Pattern>();
  const double norm = detail::squared_weight_sum(detail::as_view(pattern));
  const Spectrum<Dim> s = spectrum(pattern, grid, tolerance);
  PowerSpectrum<Dim> p(grid);
  for (std::size_t f = 0; f < grid.size(); ++f) p[f] = std::norm(s[f]) / norm;
  return p;
}

/// The expected power spectrum E P(k), accumulated one periodogram at a time.
template <int Dim>
class ExpectedPower {
 public:
  static constexpr int dimension = Dim;
  explicit ExpectedPower(const FrequencyGrid<Dim>& grid) : grid_(grid) {
    detail::check_allocation(grid.size(), sizeof(RunningMoments), "an expected power spectrum");
    moments_.assign(grid.size(), RunningMoments{});
  }

  void add(const PowerSpectrum<Dim>& p) {
    if (p.grid() != grid_) detail::fail("a periodogram on grid K = ", p.grid().bound(), " added to K = ", grid_.bound());
    for (std::size_t f = 0; f < moments_.size(); ++f) moments_[f].add(p[f]);
  }
  /// This becomes the accumulation of both (another shard of realizations).
  void merge(const ExpectedPower& other) {
    if (other.grid_ != grid_) detail::fail("merging expected power spectra of different grids");
    for (std::size_t f = 0; f < moments_.size(); ++f) moments_[f].merge(other.moments_[f]);
  }

  const FrequencyGrid<Dim>& grid() const noexcept { return grid_; }
  std::uint64_t realizations() const noexcept { return moments_.empty() ? 0 : moments_[0].count(); }
  /// E P(k) estimated, and its standard error over the realizations.
  double mean(const Frequency<Dim>& k) const { return moments_[grid_.index(k)].mean(); }
  double standard_error(const Frequency<Dim>& k) const { return moments_[grid_.index(k)].standard_error(); }
  const RunningMoments& moments(std::size_t flat) const { return moments_[flat]; }
  PowerSpectrum<Dim> mean() const {
    PowerSpectrum<Dim> p(grid_);
    for (std::size_t f = 0; f < moments_.size(); ++f) p[f] = moments_[f].mean();
    return p;
  }

  /// A shard on disk: "freqmc-expected-power Dim K" then, per frequency, n mean M2 M3 M4
  /// in 17 significant digits (exact for doubles).
  void save(const std::string& path) const {
    std::ofstream out(path);
    out.precision(17);
    out << "freqmc-expected-power " << Dim << ' ' << grid_.bound() << '\n';
    for (const auto& m : moments_) {
      const auto s = m.state();
      out << s.n << ' ' << s.mean << ' ' << s.m2 << ' ' << s.m3 << ' ' << s.m4 << '\n';
    }
    if (!out) detail::fail("could not write ", path);
  }
  static ExpectedPower load(const std::string& path) {
    std::ifstream in(path);
    std::string tag;
    int dim = 0;
    std::int64_t K = -1;
    in >> tag >> dim >> K;
    if (!in || tag != "freqmc-expected-power" || dim != Dim || K < 0) detail::fail(path, " is not a ", Dim, "-D expected power spectrum");
    ExpectedPower e{FrequencyGrid<Dim>(K)};
    for (auto& m : e.moments_) {
      RunningMoments::State s{};
      in >> s.n >> s.mean >> s.m2 >> s.m3 >> s.m4;
      if (!in) detail::fail(path, " is truncated");
      m = RunningMoments::from_state(s);
    }
    return e;
  }

 private:
  FrequencyGrid<Dim> grid_;
  std::vector<RunningMoments> moments_;
};

/// E P(k) over realizations [first, first + count) of a generator's N-point patterns,
/// each periodogram to tolerance tol (see spectrum()).
template <class Generator, int Dim = Generator::dimension>
ExpectedPower<Dim> expected_power(const Generator& generator, std::size_t N, const FrequencyGrid<Dim>& grid,
                                  std::uint64_t first, std::uint64_t count, double tolerance = 0.0) {
  static_assert(is_pattern_generator_v<Generator>, "freqmc: expected_power needs a pattern generator G(N, realization)");
  ExpectedPower<Dim> e(grid);
  for (std::uint64_t r = first; r < first + count; ++r) e.add(periodogram(generator(N, r), grid, tolerance));
  return e;
}

/// A radial profile: ring m holds the frequencies k ≠ 0 with m·width ≤ |k|₂ < (m+1)·width.
struct RadialProfile {
  double width = 1.0;
  std::vector<double> radius;      // ring centers, (m + 1/2)·width
  std::vector<double> mean;        // mean of the values over the ring
  std::vector<double> anisotropy;  // 10·log10(variance / mean²) over the ring, dB (−∞ if constant)
  std::vector<std::size_t> count;  // frequencies in the ring
};

/// The radial average of a power spectrum over rings of `width`, out to the largest
/// radius the grid covers completely (|k|₂ ≤ K). DC is left out.
template <int Dim>
RadialProfile radial_average(const PowerSpectrum<Dim>& p, double width = 1.0) {
  if (!(width > 0.0 && std::isfinite(width))) detail::fail("ring width ", width, " must be positive");
  const double K = static_cast<double>(p.grid().bound());
  const std::size_t rings = static_cast<std::size_t>(std::floor(K / width));
  std::vector<RunningMoments> ring(rings);
  for (std::size_t f = 0; f < p.size(); ++f) {
    const Frequency<Dim> k = p.grid().frequency(f);
    double r2 = 0.0;
    for (auto kj : k) r2 += static_cast<double>(kj) * static_cast<double>(kj);
    if (r2 == 0.0) continue;
    const auto m = static_cast<std::size_t>(std::sqrt(r2) / width);
    if (m < rings) ring[m].add(p[f]);
  }
  RadialProfile out;
  out.width = width;
  for (std::size_t m = 0; m < rings; ++m) {
    out.radius.push_back((static_cast<double>(m) + 0.5) * width);
    out.mean.push_back(ring[m].mean());
    out.count.push_back(static_cast<std::size_t>(ring[m].count()));
    const double v = ring[m].variance(), mu = ring[m].mean();
    out.anisotropy.push_back(v > 0.0 && mu != 0.0 ? 10.0 * std::log10(v / (mu * mu)) : -HUGE_VAL);
  }
  return out;
}

/// CSV of a power spectrum: k_0, …, k_{Dim−1}, value.
template <int Dim>
void write_csv(std::ostream& out, const PowerSpectrum<Dim>& p) {
  out.precision(17);
  for (int j = 0; j < Dim; ++j) out << 'k' << j << ',';
  out << "power\n";
  for (std::size_t f = 0; f < p.size(); ++f) {
    const Frequency<Dim> k = p.grid().frequency(f);
    for (int j = 0; j < Dim; ++j) out << k[j] << ',';
    out << p[f] << '\n';
  }
}

/// CSV of a radial profile: radius, mean, anisotropy_db, count.
inline void write_csv(std::ostream& out, const RadialProfile& r) {
  out.precision(17);
  out << "radius,mean,anisotropy_db,count\n";
  for (std::size_t m = 0; m < r.radius.size(); ++m)
    out << r.radius[m] << ',' << r.mean[m] << ',' << r.anisotropy[m] << ',' << r.count[m] << '\n';
}

}  // namespace freqmc
