// SPDX-License-Identifier: MIT
// freqmc/analysis/convergence.hpp — variance sweeps and convergence rates.
//
// A sweep runs samplers × integrands × N × realizations and keeps, for every cell
// (sampler, integrand, N), the error I_N − I of each realization r. Statistics are
// computed from the errors in realization order, so a sweep split into realization
// ranges (shards, in as many processes or machines) and merged gives the same bits as
// one run: merging concatenates and sorts, it never adds floating-point partial sums.
// Results serialize to JSON through freqmc/analysis/convergence_json.hpp (target
// freqmc::json, nlohmann-json; not included here, so that this header stays light).
//
// The rate: Var ∝ N^−α fitted by weighted least squares of log v̂ on log N over the
// asymptotic range. The weights are the delta-method variances of log v̂,
// (SE(v̂)/v̂)², SE from the sample's fourth moment (RunningMoments); α's confidence
// interval is ±z·SE(α̂), z the two-sided normal quantile, SE(α̂) widened by
// √(χ²/dof) when the points scatter more than their errors allow (a curve that is not
// yet a power law shows as a wide interval, not as a false precision).
//
// Integrands of a sweep may be random families: realization r of a cell then
// integrates member r of the family (error averaged over patterns and integrands,
// E_f E_S (I_N − I)²).
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "freqmc/analysis/aliasing.hpp"
#include "freqmc/core/error.hpp"
#include "freqmc/core/pattern.hpp"
#include "freqmc/core/statistics.hpp"

namespace freqmc {
namespace detail {

/// Sweep names become JSON strings, plot labels and benchmark names: non-empty, valid
/// UTF-8, and no quote, backslash or control character.
inline void check_sweep_name(const std::string& name) {
  if (name.empty()) fail("a sweep's sampler and integrand names must not be empty");
  for (const char c : name)
    if (c == '"' || c == '\\' || static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
      fail("sweep name \"", name, "\" holds a quote, backslash or control character");
  // UTF-8 (RFC 3629): a lead byte and its continuations, shortest form, no surrogates,
  // at most U+10FFFF.
  for (std::size_t i = 0; i < name.size();) {
    const auto byte = [&](std::size_t j) { return j < name.size() ? static_cast<unsigned char>(name[j]) : 0u; };
    const unsigned lead = byte(i);
    const int extra = lead < 0x80 ? 0 : lead >= 0xC2 && lead <= 0xDF ? 1 : lead >= 0xE0 && lead <= 0xEF ? 2
                                                     : lead >= 0xF0 && lead <= 0xF4 ? 3 : -1;
    bool valid = extra >= 0;
    for (int j = 1; valid && j <= extra; ++j) valid = (byte(i + static_cast<std::size_t>(j)) & 0xC0) == 0x80;
    if (valid && extra >= 2) {
      const unsigned second = byte(i + 1);
      valid = !(lead == 0xE0 && second < 0xA0) && !(lead == 0xED && second >= 0xA0) && !(lead == 0xF0 && second < 0x90) &&
              !(lead == 0xF4 && second >= 0x90);
    }
    if (!valid) fail("sweep name \"", name, "\" is not valid UTF-8 (byte ", i, ")");
    i += static_cast<std::size_t>(extra) + 1;
  }
}

/// A cell's invariants: as many errors as realizations, realizations strictly
/// increasing, finite errors and a finite time ≥ 0. `where` names the cell.
template <class Cell>
void check_sweep_cell(const Cell& c, const std::string& where) {
  if (c.errors.size() != c.realizations.size())
    fail(where, " has ", c.realizations.size(), " realizations but ", c.errors.size(), " errors");
  for (std::size_t i = 1; i < c.realizations.size(); ++i)
    if (!(c.realizations[i - 1] < c.realizations[i]))
      fail(where, ": realizations[", i, "] = ", c.realizations[i], " after ", c.realizations[i - 1],
           ": realizations must increase strictly");
  for (std::size_t i = 0; i < c.errors.size(); ++i)
    if (!std::isfinite(c.errors[i])) fail(where, ": errors[", i, "] = ", c.errors[i], " is not finite");
  if (!(c.seconds >= 0.0 && std::isfinite(c.seconds))) fail(where, ": seconds = ", c.seconds, " must be finite and ≥ 0");
}

}  // namespace detail

/// A sampler of a sweep: a name and a generator (N, realization) → pattern.
template <int Dim>
struct SweepSampler {
  std::string name;
  std::function<SamplingPattern<Dim>(std::size_t, std::uint64_t)> draw;
};

/// An integrand of a sweep: a name and the error of a pattern for realization r
/// (a fixed integrand ignores r; a random family integrates its member r).
template <int Dim>
struct SweepIntegrand {
  std::string name;
  std::function<double(const SamplingPattern<Dim>&, std::uint64_t)> error;
};

template <class Generator>
SweepSampler<Generator::dimension> sweep_sampler(std::string name, Generator generator) {
  return {std::move(name), [generator](std::size_t N, std::uint64_t r) { return generator(N, r); }};
}
/// A fixed integrand, which must know its integral.
template <class F>
SweepIntegrand<F::dimension> sweep_integrand(std::string name, F f) {
  detail::require_integral<F>();
  return {std::move(name), [f](const SamplingPattern<F::dimension>& p, std::uint64_t) { return integration_error(p, f); }};
}
/// A random family: `family(r)` is the member integrated in realization r.
template <class Family>
auto sweep_family(std::string name, Family family) {
  using F = std::decay_t<decltype(family(std::uint64_t{}))>;
  detail::require_integral<F>();
  return SweepIntegrand<F::dimension>{std::move(name), [family](const SamplingPattern<F::dimension>& p, std::uint64_t r) {
                                        return integration_error(p, family(r));
                                      }};
}

/// One cell of a sweep: the errors of its realizations, in increasing realization.
struct SweepCell {
  std::string sampler, integrand;
  std::uint64_t N = 0;
  std::vector<std::uint64_t> realizations;
  std::vector<double> errors;
  double seconds = 0;  // generation and evaluation of its estimates, summed over shards (not
                       // part of the bit-for-bit equality of shards: times differ run to run)

  /// The moments of the errors, accumulated in realization order.
  RunningMoments moments() const {
    RunningMoments m;
    for (double e : errors) m.add(e);
    return m;
  }
  /// Mean squared error (bias² + variance) and its standard error.
  double mse() const {
    double s = 0;
    for (double e : errors) s += e * e;
    return errors.empty() ? 0.0 : s / static_cast<double>(errors.size());
  }
  double mse_standard_error() const {
    if (errors.size() < 2) return HUGE_VAL;
    RunningMoments squares;
    try {
      for (double e : errors) squares.add(e * e);
    } catch (const invalid_argument& e) {
      detail::rethrow_with(e, "the squared errors of ", describe());
    }
    return squares.standard_error();
  }
  bool same_key(const SweepCell& o) const { return sampler == o.sampler && integrand == o.integrand && N == o.N; }
  /// "cell (sampler × integrand, N = …)", for messages.
  std::string describe() const {
    return "cell (" + sampler + " × " + integrand + ", N = " + std::to_string(N) + ")";
  }
};

/// A power law Var ≈ c·N^−α fitted on log–log axes.
struct RateFit {
  double alpha = 0;            // the rate
  double alpha_error = 0;      // half-width of its confidence interval
  double log_c = 0;            // log of the prefactor c (natural log)
  double chi2_per_dof = 0;     // scatter about the line relative to the points' errors
  double confidence = 0.95;
  std::size_t points = 0;
  bool contains(double a) const noexcept { return std::abs(a - alpha) <= alpha_error; }
};

/// Fits v_i ≈ c·N_i^−α by weighted least squares on (log N_i, log v_i), weights
/// (v_i/se_i)². Every N_i must be finite and > 0, every v_i finite and ≥ 0, every se_i
/// ≥ 0 (+∞ allowed); the fit uses the points with v_i > 0 and finite se_i > 0 (a cell
/// integrated exactly, or with too few realizations for an error, carries no weight),
/// and needs at least 3 of them.
inline RateFit fit_rate(const std::vector<double>& N, const std::vector<double>& v, const std::vector<double>& se,
                        double confidence = 0.95) {
  if (N.size() != v.size() || N.size() != se.size())
    detail::fail("fit_rate: N, values and errors differ in length (", N.size(), ", ", v.size(), ", ", se.size(), ")");
  const double alpha_level = 1 - confidence;
  if (!(confidence > 0 && confidence < 1 && alpha_level >= 1e-300))
    detail::fail("fit_rate: confidence ", confidence, " must lie in (0, 1), with 1 − confidence ≥ 1e-300");
  std::vector<double> x, y, sigma;
  for (std::size_t i = 0; i < N.size(); ++i) {
    if (!(N[i] > 0 && std::isfinite(N[i]))) detail::fail("fit_rate: N[", i, "] = ", N[i], " must be finite and > 0");
    if (!(v[i] >= 0 && std::isfinite(v[i]))) detail::fail("fit_rate: values[", i, "] = ", v[i], " must be finite and ≥ 0");
    if (!(se[i] >= 0)) detail::fail("fit_rate: errors[", i, "] = ", se[i], " must be ≥ 0");
    const double s = se[i] / v[i];  // SD of log v̂ (delta method)
    if (!(v[i] > 0 && s > 0 && std::isfinite(s))) continue;
    x.push_back(std::log(N[i]));
    y.push_back(std::log(v[i]));
    sigma.push_back(s);
  }
  if (x.size() < 3) detail::fail("fit_rate needs 3 points with positive values and finite errors; it has ", x.size());
  // Weights 1/σ_i² relative to the smallest σ (the fit does not change when they are all
  // scaled), so that none overflows: w_i = (σ_min/σ_i)² ∈ (0, 1].
  const double smallest = *std::min_element(sigma.begin(), sigma.end());
  std::vector<double> w;
  for (const double s : sigma) w.push_back((smallest / s) * (smallest / s));
  double sw = 0, sx = 0, sy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) sw += w[i], sx += w[i] * x[i], sy += w[i] * y[i];
  const double mx = sx / sw, my = sy / sw;
  double sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) sxx += w[i] * (x[i] - mx) * (x[i] - mx), sxy += w[i] * (x[i] - mx) * (y[i] - my);
  if (!(sxx > 0)) detail::fail("fit_rate needs at least two distinct N");
  RateFit fit;
  const double slope = sxy / sxx;
  fit.alpha = -slope;
  fit.log_c = my - slope * mx;
  double chi2 = 0;  // relative to σ_min²: the true χ² is chi2/σ_min²
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double r = y[i] - (fit.log_c + slope * x[i]);
    chi2 += w[i] * r * r;
  }
  const double dof = static_cast<double>(x.size()) - 2;
  const double spread = chi2 / dof;
  fit.chi2_per_dof = spread / smallest / smallest;
  fit.points = x.size();
  fit.confidence = confidence;
  // SE(α̂)² = max(1, χ²/dof)/Σ_i (x_i − x̄)²/σ_i², which in the relative weights is
  // max(σ_min², spread)/sxx (σ_min² may underflow where spread does not).
  fit.alpha_error = normal_quantile(alpha_level) *
                    (spread > smallest * smallest ? std::sqrt(spread / sxx) : smallest / std::sqrt(sxx));
  return fit;
}

/// The results of a sweep or of a shard: cells sorted by (sampler, integrand, N).
class SweepResult {
 public:
  std::vector<SweepCell> cells;

  /// Merges another shard: cells of the same key concatenate their realizations
  /// (which must not overlap), new cells are added. Exact: the result equals the
  /// sweep run in one piece. Refuses cells that break a cell's invariants (as many
  /// errors as realizations, realizations increasing, finite values) and leaves this
  /// result as it was when it refuses.
  void merge(const SweepResult& other) {
    for (std::size_t i = 0; i < other.cells.size(); ++i)
      detail::check_sweep_cell(other.cells[i], "the merged shard's " + other.cells[i].describe());
    std::vector<SweepCell> merged = cells;
    for (std::size_t i = 0; i < merged.size(); ++i) detail::check_sweep_cell(merged[i], merged[i].describe());
    for (const SweepCell& c : other.cells) {
      auto it = std::find_if(merged.begin(), merged.end(), [&](const SweepCell& d) { return d.same_key(c); });
      if (it == merged.end()) {
        merged.push_back(c);
        continue;
      }
      std::vector<std::pair<std::uint64_t, double>> all;
      for (std::size_t i = 0; i < it->errors.size(); ++i) all.emplace_back(it->realizations[i], it->errors[i]);
      for (std::size_t i = 0; i < c.errors.size(); ++i) all.emplace_back(c.realizations[i], c.errors[i]);
      std::sort(all.begin(), all.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
      for (std::size_t i = 1; i < all.size(); ++i)
        if (all[i].first == all[i - 1].first)
          detail::fail("merging sweep shards that share realization ", all[i].first, " of ", c.sampler, " × ",
                       c.integrand, " at N = ", c.N);
      it->realizations.clear();
      it->errors.clear();
      for (const auto& [r, e] : all) it->realizations.push_back(r), it->errors.push_back(e);
      it->seconds += c.seconds;
    }
    sort(merged);
    for (std::size_t i = 1; i < merged.size(); ++i)
      if (merged[i].same_key(merged[i - 1])) detail::fail("merging sweep results that hold ", merged[i].describe(), " twice");
    cells = std::move(merged);
  }

  /// The cell of a key, or null.
  const SweepCell* find(const std::string& sampler, const std::string& integrand, std::uint64_t N) const {
    for (const SweepCell& c : cells)
      if (c.sampler == sampler && c.integrand == integrand && c.N == N) return &c;
    return nullptr;
  }

  /// The rate of a (sampler, integrand) pair from its variances at N ≥ N_min.
  RateFit rate(const std::string& sampler, const std::string& integrand, std::uint64_t N_min = 0,
               double confidence = 0.95) const {
    std::vector<double> n, v, se;
    for (const SweepCell& c : cells)
      if (c.sampler == sampler && c.integrand == integrand && c.N >= N_min) {
        const RunningMoments m = c.moments();
        n.push_back(static_cast<double>(c.N));
        v.push_back(m.variance());
        se.push_back(m.variance_standard_error());
      }
    if (n.empty()) detail::fail("rate: no cell of sampler \"", sampler, "\" × integrand \"", integrand, "\" at N ≥ ", N_min);
    try {
      return fit_rate(n, v, se, confidence);
    } catch (const invalid_argument& e) {
      detail::rethrow_with(e, "rate of ", sampler, " × ", integrand);
    }
  }

  void sort() { sort(cells); }

 private:
  static void sort(std::vector<SweepCell>& cells) {
    std::sort(cells.begin(), cells.end(), [](const SweepCell& a, const SweepCell& b) {
      return std::tie(a.sampler, a.integrand, a.N) < std::tie(b.sampler, b.integrand, b.N);
    });
  }
};

/// Runs every sampler × integrand × N over realizations [first, first + count).
/// Each realization draws one pattern per (sampler, N) and evaluates every integrand
/// on it. `progress` (e.g. stderr) gets a line per (sampler, N). Refuses, before any
/// work: empty lists, names that are empty, repeated or not JSON-safe, samplers or
/// integrands without a function, N = 0 or repeated, no realizations, a range past
/// 2^64 − 1, and results that would not fit in memory. An error that is not finite is
/// refused, naming the sampler, integrand, N and realization; so is any refusal from
/// the sampler or the integrand (the context is put in front of its message).
template <int Dim>
SweepResult run_sweep(const std::vector<SweepSampler<Dim>>& samplers, const std::vector<SweepIntegrand<Dim>>& integrands,
                      const std::vector<std::uint64_t>& Ns, std::uint64_t first, std::uint64_t count,
                      std::FILE* progress = nullptr) {
  if (samplers.empty()) detail::fail("run_sweep: no samplers");
  if (integrands.empty()) detail::fail("run_sweep: no integrands");
  if (Ns.empty()) detail::fail("run_sweep: no N");
  detail::check_realizations(first, count, "run_sweep");
  for (std::size_t i = 0; i < samplers.size(); ++i) {
    detail::check_sweep_name(samplers[i].name);
    if (!samplers[i].draw) detail::fail("run_sweep: sampler \"", samplers[i].name, "\" has no generator (empty draw)");
    for (std::size_t j = 0; j < i; ++j)
      if (samplers[j].name == samplers[i].name) detail::fail("run_sweep: two samplers are named \"", samplers[i].name, "\"");
  }
  for (std::size_t i = 0; i < integrands.size(); ++i) {
    detail::check_sweep_name(integrands[i].name);
    if (!integrands[i].error)
      detail::fail("run_sweep: integrand \"", integrands[i].name, "\" has no error function (empty error)");
    for (std::size_t j = 0; j < i; ++j)
      if (integrands[j].name == integrands[i].name)
        detail::fail("run_sweep: two integrands are named \"", integrands[i].name, "\"");
  }
  for (std::size_t i = 0; i < Ns.size(); ++i) {
    if (Ns[i] == 0) detail::fail("run_sweep: N[", i, "] = 0 (a pattern needs at least one point)");
    if constexpr (sizeof(std::size_t) < sizeof(std::uint64_t))
      if (Ns[i] > std::numeric_limits<std::size_t>::max()) detail::fail("run_sweep: N[", i, "] = ", Ns[i], " exceeds size_t");
    for (std::size_t j = 0; j < i; ++j)
      if (Ns[j] == Ns[i]) detail::fail("run_sweep: N = ", Ns[i], " appears twice (N[", j, "] and N[", i, "])");
  }
  // Every cell keeps a realization index and an error per realization.
  const std::size_t per_realization = sizeof(std::uint64_t) + sizeof(double);
  const std::size_t cells = samplers.size() * integrands.size() * Ns.size();
  if (count > std::numeric_limits<std::size_t>::max() / cells)
    detail::fail("run_sweep: ", count, " realizations × ", cells, " cells overflow the address space");
  detail::check_allocation(static_cast<std::size_t>(count) * cells, per_realization, "run_sweep: the table of errors");
  SweepResult result;
  for (const auto& s : samplers)
    for (const std::uint64_t N : Ns) {
      const std::size_t base = result.cells.size();
      for (const auto& f : integrands) {
        SweepCell c;
        c.sampler = s.name;
        c.integrand = f.name;
        c.N = N;
        c.realizations.reserve(static_cast<std::size_t>(count));
        c.errors.reserve(static_cast<std::size_t>(count));
        result.cells.push_back(std::move(c));
      }
      using clock = std::chrono::steady_clock;
      double generation = 0;
      std::vector<double> evaluation(integrands.size(), 0.0);
      for (std::uint64_t r = first; r - first < count; ++r) {
        const auto t0 = clock::now();
        std::optional<SamplingPattern<Dim>> pattern;
        try {
          pattern.emplace(s.draw(static_cast<std::size_t>(N), r));
        } catch (const invalid_argument& e) {
          detail::rethrow_with(e, "run_sweep: sampler \"", s.name, "\" at N = ", N, ", realization ", r);
        }
        auto t = clock::now();
        generation += std::chrono::duration<double>(t - t0).count();
        for (std::size_t j = 0; j < integrands.size(); ++j) {
          SweepCell& cell = result.cells[base + j];
          double error = 0;
          try {
            error = integrands[j].error(*pattern, r);
          } catch (const invalid_argument& e) {
            detail::rethrow_with(e, "run_sweep: ", cell.describe(), ", realization ", r);
          }
          if (!std::isfinite(error))
            detail::fail("run_sweep: ", cell.describe(), ", realization ", r, ": the error is ", error);
          cell.realizations.push_back(r);
          cell.errors.push_back(error);
          const auto t1 = clock::now();
          evaluation[j] += std::chrono::duration<double>(t1 - t).count();
          t = t1;
        }
      }
      // A cell's time is that of its estimates: the patterns' generation and its own
      // integrand's evaluations.
      double seconds = generation;
      for (std::size_t j = 0; j < integrands.size(); ++j) {
        result.cells[base + j].seconds = generation + evaluation[j];
        seconds += evaluation[j];
      }
      if (progress)
        std::fprintf(progress, "sweep: %s N = %llu, realizations %llu…%llu: %.2f s\n", s.name.c_str(),
                     static_cast<unsigned long long>(N), static_cast<unsigned long long>(first),
                     static_cast<unsigned long long>(first + count - 1), seconds);
    }
  result.sort();
  return result;
}

}  // namespace freqmc
